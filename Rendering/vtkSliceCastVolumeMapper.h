/**
 * @class   vtkSliceCastVolumeMapper
 * @brief   CPU volume mapper: object-order ray casting with 2D resampling
 *
 * vtkSliceCastVolumeMapper is a drop-in replacement for vtkFixedPointVolumeRayCastMapper.
 * It takes the same input (point scalars of a vtkImageData), the same vtkVolumeProperty and
 * the same camera, and renders by the method of Lee and Ihm (2000): a min-max octree
 * walked once per frame front to back, samples taken on the volume's slices (the voxel
 * planes perpendicular to the principal axis) with 2D interpolation, and early ray
 * termination kept in object order by a 2D range tree over the image's opaque pixels.
 *
 * What it honours: point or cell scalars of 1 to 4 components of every VTK type from char to
 * double; the property's colour transfer function (RGB, or gray when the property has one colour
 * channel), scalar opacity, ScalarOpacityUnitDistance and interpolation type (nearest or
 * linear: linear is bilinear on the slice); parallel and perspective cameras; the
 * vtkVolume's matrix; the image's origin, spacing and direction matrix (the fixed-point
 * mapper ignores the direction); any viewport size; ImageSampleDistance; level of detail
 * (AutoAdjustSampleDistances with Minimum and MaximumImageSampleDistance,
 * InteractiveSampleDistance) and FinalColorWindow / FinalColorLevel, as the fixed-point mapper
 * has them.
 *
 * Events and abort: each render (Render and RenderImage) invokes
 * vtkCommand::VolumeMapperRenderStartEvent, VolumeMapperRenderProgressEvent (call data: a
 * double* to the fraction done, increasing, about every hundredth of the frame and 1 at the
 * end of a frame that ran to completion) and VolumeMapperRenderEndEvent, the end always
 * paired with the start, all on the thread that called Render, as the fixed-point mapper
 * invokes them. Render asks the render window's CheckAbortStatus() before the frame and with
 * each progress report, so an AbortCheckEvent observer, or a progress observer that calls
 * SetAbortRender(1), stops the frame at the next octree node. An aborted frame draws nothing
 * and leaves nothing behind: the next frame is the frame it would have been, with
 * LastImageSampleDistance and the render time as they were before the aborted one.
 *
 * Cell scalars (where the ScalarMode picks cell data) are rendered as they are, not
 * converted to points and not copied: the engine's voxels are the cells, (dimensions - 1)
 * along each axis, each at its cell's centre (origin + (index + 1/2) spacing, through the
 * direction matrix). The image is that of point scalars at those centres (identical on
 * Colin27 in SliceCast.CellScalars), and all else applies as to point scalars: shading,
 * clipping, and cropping with its planes in the same data coordinates (the mapper shifts
 * them into the cells' index space). With nearest interpolation and FixedPointNearest off
 * each cell shows its constant value over its box; with FixedPointNearest on, the cell
 * whose centre is the lower corner (shifted by half a cell, as for points); linear
 * interpolation is between neighbouring cell centres (not vtkCellDataToPointData's averages
 * at the points). Limit: samples lie between the first and the last cell centres, so the
 * outer half of every boundary cell is not drawn: the drawn region is half a spacing inside
 * the input's bounds (the points') on every side, where vtkGPUVolumeRayCastMapper draws the
 * whole cells. Fewer than two cells (three points) along an axis is an error.
 *
 * Shading and gradient opacity, as the fixed-point mapper does them: gradients by central
 * differences in the data's coordinates (anisotropic spacing and direction honoured),
 * computed once per data change on first use and kept in three bytes a voxel (a 16-bit
 * normal code and an 8-bit magnitude); the property's ambient, diffuse, specular and
 * specular power, from every light of the renderer that is on, each taken as directional,
 * and the renderer's two-sided lighting (RenderImage lights with one headlight); a sample's
 * shading and gradient magnitude are those of its voxels on the slice, interpolated with
 * its own weights. The gradient opacity function is taken over magnitudes [0, range / 4].
 *
 * Sampling: a ray crosses the slices one slice spacing divided by the cosine of its angle to
 * the principal axis apart (up to 1.7 voxels). SampleDistance, as the fixed-point mapper's
 * (default 1, in the data's physical units, without the prop's matrix), is the most its
 * samples may lie apart: where the slices are further apart along a ray, it also samples
 * between them; where they are closer than half of it, it samples every k-th slice; from 0.6 of
 * it to all of it, still frames take the sample halfway between slices as well. Opacity
 * is corrected for the spacing each sample stands for, as the fixed-point mapper corrects
 * for its step.
 * The classification tables follow the fixed-point mapper's (one entry per integer value
 * for integer data spanning at most 32768 values, 32768 entries over the data range
 * otherwise), but a sample takes the nearest entry rather than truncating.
 *
 * Blend modes: composite; maximum and minimum intensity as the fixed-point mapper does them
 * (the extreme interpolated scalar, classified with the transfer function's opacity, not
 * corrected for the spacing), with octree nodes skipped whose scalars cannot go beyond
 * any pixel of their footprint; additive and average intensity as vtkVolumeMapper documents
 * them and vtkGPUVolumeRayCastMapper draws them (the fixed-point mapper has no average, and
 * its additive composites without the opacity correction): per ray the sum, or the mean
 * over the samples within AverageIPScalarRange, of opacity times the scalar scaled to
 * [0, 1] over the data range; the pixel is opaque gray, clamped to 1. Shading, gradient
 * opacity and MidSlices apply to composite only.
 *
 * Components, as the property's IndependentComponents says. Independent (1 to 4): each
 * component classified by its own colour and opacity functions, unit distance and
 * ComponentWeight, combined as the fixed-point mapper combines them (colour the sum of
 * colour times weighted opacity, opacity the sum of squared opacities over their sum);
 * octree nodes are skipped where every component is transparent. Dependent: two components
 * (colour of the first through colour function 0, opacity of the second through opacity
 * function 0, which the second's gradients shade), or four unsigned char components (the
 * colour the first three over 255, the opacity the fourth's); these match
 * vtkGPUVolumeRayCastMapper (the fixed-point mapper's dependent images show blocks).
 *
 * Independent components are shaded each with its own gradients and material (the
 * property's ambient, diffuse, specular and specular power of the component) and gradient
 * opacity function, as the fixed-point mapper shades them; dependent ones by the opacity
 * component's gradients.
 *
 * Maximum and minimum intensity of several components: independent ones each take their
 * own extreme, classified and weighted, and add up, as in the fixed-point mapper; dependent
 * ones take the opacity component's extreme and the colour of the tuple there.
 *
 * Not supported yet (each gives one warning or error, never a crash): additive and average
 * intensity with several components (error); the isosurface and slice blend modes (error);
 * clipping planes beyond the sixth (warning, ignored); a volume with fewer than two voxels
 * (points, or cells for cell scalars) along an axis (error). MidSlices and PreIntegration
 * are ignored, without a message, with several components and with the blend modes other
 * than composite (one sample per slice, classified at its point).
 *
 * Drawing in a window goes through vtkSliceCastImageDisplay, whose OpenGL implementation is
 * in VTK::RenderingSliceCastOpenGL2 (a texture of the image's size, texel on pixel): a program
 * initialises that module (vtk_module_autoinit; importing the slicecast Python package does).
 * Without it the mapper draws through vtkRayCastImageDisplayHelper, as
 * vtkFixedPointVolumeRayCastMapper does (VTK::RenderingVolumeOpenGL2; `import vtk` initialises
 * it), with a texture of twice the image's size to keep texel on pixel. RenderImage needs
 * neither OpenGL nor a window.
 *
 * Precision and threads: accumulation in float; NumberOfThreads threads (default: one per
 * hardware thread) render bands of image rows. The image does not depend on the thread
 * count, bit for bit, nor on anything but the input, property, camera and settings (and,
 * for window frames, whether the frame is interactive). The progress granularity is an
 * octree node, and with several threads the calling thread reports only while it renders
 * a band of its own, so the last bands of a frame may run to their end after an abort.
 *
 * @sa vtkFixedPointVolumeRayCastMapper
 */
#ifndef vtkSliceCastVolumeMapper_h
#define vtkSliceCastVolumeMapper_h

#include "vtkRenderingSliceCastModule.h" // For export macro
#include "vtkVolumeMapper.h"

#include <memory> // For std::unique_ptr
#include <string> // For GetLastCounterSummary

class vtkCamera;
class vtkImageData;
class vtkRayCastImageDisplayHelper;
class vtkSliceCastImageDisplay;
class vtkRenderWindow;

class VTKRENDERINGSLICECAST_EXPORT vtkSliceCastVolumeMapper : public vtkVolumeMapper
{
public:
  static vtkSliceCastVolumeMapper* New();
  vtkTypeMacro(vtkSliceCastVolumeMapper, vtkVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Edge of the octree's leaf blocks in voxels: 2, 4 or 8 (default, the fastest of the three
   * on the Colin27 and CT heads). Changing it rebuilds the octree on the next render.
   */
  vtkSetMacro(LeafSize, int);
  vtkGetMacro(LeafSize, int);
  ///@}

  ///@{
  /**
   * Early ray termination: a ray stops once its accumulated opacity reaches
   * TerminationOpacity. The default, 1 - 255/32767 (about 0.9922), is where
   * vtkFixedPointVolumeRayCastMapper stops.
   */
  vtkSetMacro(EarlyRayTermination, vtkTypeBool);
  vtkGetMacro(EarlyRayTermination, vtkTypeBool);
  vtkBooleanMacro(EarlyRayTermination, vtkTypeBool);
  vtkSetClampMacro(TerminationOpacity, double, 0.0, 1.0);
  vtkGetMacro(TerminationOpacity, double);
  ///@}

  ///@{
  /**
   * Threads rendering each frame; 0 (default) uses one per hardware thread, as
   * vtkFixedPointVolumeRayCastMapper does. The image does not depend on it.
   */
  vtkSetClampMacro(NumberOfThreads, int, 0, 256);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /**
   * Which voxel nearest-neighbour interpolation takes. On (default): the voxel at the lower
   * corner of the sample's cell, as vtkFixedPointVolumeRayCastMapper does (it truncates the
   * position, which shifts the image by half a voxel), so that the two mappers match. Off:
   * the truly nearest voxel, as vtkGPUVolumeRayCastMapper does.
   */
  vtkSetMacro(FixedPointNearest, vtkTypeBool);
  vtkGetMacro(FixedPointNearest, vtkTypeBool);
  vtkBooleanMacro(FixedPointNearest, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Opaque geometry in the same renderer (drawn before volumes) stops the rays at the depth
   * buffer, as in vtkFixedPointVolumeRayCastMapper: a surface inside the volume cuts it.
   * On by default, as there. Off: the image is drawn over the scene at the depth of the
   * volume's nearest corner.
   */
  vtkSetClampMacro(IntermixIntersectingGeometry, vtkTypeBool, 0, 1);
  vtkGetMacro(IntermixIntersectingGeometry, vtkTypeBool);
  vtkBooleanMacro(IntermixIntersectingGeometry, vtkTypeBool);
  ///@}

  ///@{
  /**
   * The most the samples of a ray lie apart, in the data's physical units (origin, spacing
   * and direction; not the vtkVolume's matrix), as vtkFixedPointVolumeRayCastMapper's
   * SampleDistance (default 1): used in still frames (see InteractiveSampleDistance). The
   * samples lie on the slices, which a ray crosses a slice spacing over the cosine of its
   * angle to the principal axis apart (up to 1.7 voxels). Where that spacing is more than
   * SampleDistance, each ray also samples between the slices: N = ceil(spacing /
   * SampleDistance) samples per spacing (at most 32), each trilinear at its own point, its
   * shading and gradient opacity too, so that a thin structure the ray passes between two
   * slices is not missed (composite blending of one component; the other blend modes and
   * several components take one sample per slice). Where the slices lie closer than half of it,
   * every k-th slice is sampled, k = floor(SampleDistance / spacing), as the fixed-point mapper
   * steps over voxels. Where the slices lie between 0.6 of SampleDistance and all of it apart, a
   * still frame takes N = 2, the sample halfway between slices as well: on the slices alone,
   * the samples sit at the data's grid phase, where a steep transfer function aliases more than
   * at the fixed-point mapper's steps, which drift against the grid; an interactive frame takes
   * one sample per slice there. Each sample's opacity is corrected for the spacing it
   * stands for. A value of
   * 0 or less: one sample per slice, as before SampleDistance was honoured. GetLastSamplesPerSlice
   * and GetLastSliceStride give the N and k of the last frame (for perspective, N is that of
   * the image's corners; each ray takes the N of its own spacing).
   */
  vtkSetMacro(SampleDistance, float);
  vtkGetMacro(SampleDistance, float);
  vtkGetMacro(LastSamplesPerSlice, int);
  vtkGetMacro(LastSliceStride, int);
  ///@}

  ///@{
  /**
   * As vtkFixedPointVolumeRayCastMapper's: the sample distance taken from the input's spacing
   * and size instead of SampleDistance, half the mean voxel spacing for volumes of a million
   * voxels or more and down to a hundredth of it for tiny ones (vtkVolumeMapper's
   * SpacingAdjustedSampleDistance), twice that in interactive frames. Off by default.
   * SampleDistance and InteractiveSampleDistance keep the values they were given.
   */
  vtkSetClampMacro(LockSampleDistanceToInputSpacing, vtkTypeBool, 0, 1);
  vtkGetMacro(LockSampleDistanceToInputSpacing, vtkTypeBool);
  vtkBooleanMacro(LockSampleDistanceToInputSpacing, vtkTypeBool);
  ///@}

  ///@{
  /**
   * At least two samples per slice spacing (the one halfway between slices), whatever
   * SampleDistance asks for, in still frames; off by default. The samples between slices are
   * better set with SampleDistance; this stays for programs that set it.
   */
  vtkSetMacro(MidSlices, vtkTypeBool);
  vtkGetMacro(MidSlices, vtkTypeBool);
  vtkBooleanMacro(MidSlices, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Pre-integrated classification (Engel, Kraus and Ertl 2001), off by default: each sample
   * stands for the segment of its ray back to the sample before, over which the scalar is
   * taken to run linearly, and adds what the transfer function integrates to along that
   * segment rather than what it is at the sample's point. Steep opacity ramps and thin shells
   * of the transfer function that a ray crosses between two samples still show, at the same
   * number of samples: one sample per slice (SampleDistance 0) pre-integrated is often closer
   * to a finely sampled image than SampleDistance 1 is without. Shading and gradient opacity
   * are taken at the segment's far end. Composite blending of one component, in every frame;
   * ignored where slices are skipped (a SampleDistance above the slice spacing, as in
   * interactive frames of a fine volume), whose samples stand for several slices.
   */
  vtkSetMacro(PreIntegration, vtkTypeBool);
  vtkGetMacro(PreIntegration, vtkTypeBool);
  vtkBooleanMacro(PreIntegration, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Image sample distance, as in vtkFixedPointVolumeRayCastMapper: the image is computed
   * at (viewport size / ImageSampleDistance) pixels and stretched over the viewport.
   * Default 1.
   */
  vtkSetClampMacro(ImageSampleDistance, double, 0.1, 100.0);
  vtkGetMacro(ImageSampleDistance, double);
  ///@}

  ///@{
  /**
   * Level of detail, as vtkFixedPointVolumeRayCastMapper's AutoAdjustSampleDistances (on by
   * default, as there). When the volume's allocated render time is below one second (an
   * interactor sets it from its desired update rate while the user drags), each frame's
   * image sample distance is the last one times sqrt(last frame's time / allocated time),
   * within [MinimumImageSampleDistance, MaximumImageSampleDistance] (defaults 1 and 10) and
   * at most a factor of 1.5 from the last, so that the resolution changes smoothly. Other
   * frames (a still render) use ImageSampleDistance, at full quality. Off: always
   * ImageSampleDistance. GetLastImageSampleDistance() gives what the last frame used.
   */
  vtkSetClampMacro(AutoAdjustSampleDistances, vtkTypeBool, 0, 1);
  vtkGetMacro(AutoAdjustSampleDistances, vtkTypeBool);
  vtkBooleanMacro(AutoAdjustSampleDistances, vtkTypeBool);
  vtkSetClampMacro(MinimumImageSampleDistance, double, 0.1, 100.0);
  vtkGetMacro(MinimumImageSampleDistance, double);
  vtkSetClampMacro(MaximumImageSampleDistance, double, 0.1, 100.0);
  vtkGetMacro(MaximumImageSampleDistance, double);
  vtkGetMacro(LastImageSampleDistance, double);

  /**
   * The display that draws the image in a window: VTK::RenderingSliceCastOpenGL2's
   * vtkOpenGLSliceCastImageDisplay, made as the first frame in a window starts (before its
   * VolumeMapperRenderStartEvent). nullptr before that frame, and where no module provides one (the
   * image then goes through vtkRayCastImageDisplayHelper, as the fixed-point mapper's does).
   */
  vtkSliceCastImageDisplay* GetImageDisplay() { return this->ImageDisplay; }
  ///@}

  ///@{
  /**
   * As vtkFixedPointVolumeRayCastMapper's: the image sample distance that would make the
   * next frame take `desiredTime` seconds, from the last frame's time (its time scales with
   * the pixels, 1 / distance^2), within [MinimumImageSampleDistance,
   * MaximumImageSampleDistance]; 1 before the first frame. The mapper keeps one time, of its
   * last frame, whichever renderer and volume it drew (the fixed-point mapper keeps one per
   * renderer and volume; use one mapper per volume, as it asks of the renderer-only form).
   */
  float ComputeRequiredImageSampleDistance(float desiredTime, vtkRenderer* ren);
  float ComputeRequiredImageSampleDistance(float desiredTime, vtkRenderer* ren, vtkVolume* vol);
  ///@}

  ///@{
  /**
   * The time in seconds of the last frame, as vtkFixedPointVolumeRayCastMapper's estimate of
   * the next (good while the view changes little); 0 before the first frame.
   */
  float GetEstimatedRenderTime(vtkRenderer* ren, vtkVolume* vol);
  float GetEstimatedRenderTime(vtkRenderer* ren);
  ///@}

  /**
   * Stops the frame being rendered at its next progress report (about every hundredth of the
   * frame), as the render window's abort flag does: the frame draws nothing and the next one
   * is the frame it would have been. For an observer of VolumeMapperRenderProgressEvent, or
   * another thread; a call between frames is forgotten when the next frame starts.
   */
  void AbortRender();

  ///@{
  /**
   * The sample distance of interactive frames, as vtkFixedPointVolumeRayCastMapper's
   * InteractiveSampleDistance (default 2), by SampleDistance's rule: used when
   * AutoAdjustSampleDistances is on and the volume's allocated render time is below one
   * second (the frames whose image sample distance follows the allocated time), without
   * MidSlices; other frames, and every frame with AutoAdjustSampleDistances off, use
   * SampleDistance.
   */
  vtkSetMacro(InteractiveSampleDistance, float);
  vtkGetMacro(InteractiveSampleDistance, float);
  ///@}

  ///@{
  /**
   * Window and level applied to the final image, as in vtkFixedPointVolumeRayCastMapper
   * (brightness and contrast; defaults 1 and 0.5, which change nothing and cost nothing).
   * Each colour channel c of a pixel of opacity a (premultiplied) becomes
   * clamp(c / window + (0.5 - level / window) a, 0, 1): the unpremultiplied colour mapped to
   * (colour - level) / window + 0.5 and premultiplied again, clamped as the fixed-point mapper
   * clamps it; alpha is unchanged. A negative window inverts the colours; a window of 0 is
   * ignored. Applied to the images of Render and RenderImage alike.
   */
  vtkSetMacro(FinalColorWindow, double);
  vtkGetMacro(FinalColorWindow, double);
  vtkSetMacro(FinalColorLevel, double);
  vtkGetMacro(FinalColorLevel, double);
  ///@}

  ///@{
  /**
   * What the accelerators did in the last frame: octree nodes entered, nodes skipped as
   * transparent, nodes skipped because their footprint was already opaque, resampling
   * points taken, rays terminated early.
   */
  vtkTypeUInt64 GetLastNodesVisited();
  vtkTypeUInt64 GetLastNodesSkippedEmpty();
  vtkTypeUInt64 GetLastNodesSkippedOpaque();
  vtkTypeUInt64 GetLastSampleCount();
  vtkTypeUInt64 GetLastPixelsTerminated();
  ///@}

  /**
   * Every counter of the last frame as `name=value` pairs separated by spaces (nodes,
   * leaves, slice segments, scanlines, samples and how many of each were wasted), for
   * profiling.
   */
  std::string GetLastCounterSummary();

  ///@{
  /**
   * How many times the caches were rebuilt: the octree (when the input's data change) and
   * the classification tables (when the property changes). For tests and profiling.
   */
  int GetOctreeBuildCount();
  int GetTransferFunctionBuildCount();
  ///@}

  /**
   * Renders the volume into the renderer's viewport. Called by vtkVolume.
   */
  void Render(vtkRenderer* ren, vtkVolume* vol) override;

  /**
   * Renders the volume as `camera` sees it into `output`, without any window or OpenGL:
   * width x height pixels of premultiplied RGBA unsigned char, rows bottom to top. For
   * servers and batch jobs with no display. Returns false (with an error) when the input,
   * property or view cannot be rendered.
   */
  bool RenderImage(vtkVolume* vol, vtkCamera* camera, int width, int height, vtkImageData* output);

  /**
   * Releases the display helper's texture.
   */
  void ReleaseGraphicsResources(vtkWindow*) override;

protected:
  vtkSliceCastVolumeMapper();
  ~vtkSliceCastVolumeMapper() override;

  int LeafSize;
  vtkTypeBool EarlyRayTermination = 1;
  double TerminationOpacity;
  double ImageSampleDistance = 1.0;
  vtkTypeBool FixedPointNearest = 1;
  vtkTypeBool MidSlices = 0;
  vtkTypeBool PreIntegration = 0;
  vtkTypeBool IntermixIntersectingGeometry = 1;
  vtkTypeBool AutoAdjustSampleDistances = 1;
  double MinimumImageSampleDistance = 1.0;
  double MaximumImageSampleDistance = 10.0;
  double LastImageSampleDistance = 1.0;
  float SampleDistance = 1.0f;
  float InteractiveSampleDistance = 2.0f;
  vtkTypeBool LockSampleDistanceToInputSpacing = 0;
  int LastSamplesPerSlice = 1;
  int LastSliceStride = 1;
  double FinalColorWindow = 1.0;
  double FinalColorLevel = 0.5;
  int NumberOfThreads = 0;
  vtkRayCastImageDisplayHelper* ImageDisplayHelper = nullptr;
  vtkSliceCastImageDisplay* ImageDisplay = nullptr;

private:
  friend class vtkSliceCastEngineAccess; // this repository's benchmark (not installed)
  vtkSliceCastVolumeMapper(const vtkSliceCastVolumeMapper&) = delete;
  void operator=(const vtkSliceCastVolumeMapper&) = delete;

  // Checks the input and property and updates the caches (octree, tables, prop matrix).
  bool UpdateScene(vtkVolume* vol);
  // Render's work; Render turns a std::bad_alloc from it into ReportOutOfMemory.
  void RenderToWindow(vtkRenderer* ren, vtkVolume* vol);
  // The frame's image through vtkRayCastImageDisplayHelper (no vtkSliceCastImageDisplay
  // registered); false, with an error, where neither is.
  bool DrawThroughHelper(vtkRenderer* ren, vtkVolume* vol, int w, int h, bool texelOnPixel);
  // After a failed allocation: frees the frame's buffers and the gradients, and says so with
  // a VTK error and what SliceCast needs.
  void ReportOutOfMemory();
  // UpdateScene, then renders into Internal's byte image, samples at most `sampleDistance`
  // apart (MidSlices and the halfway samples of still frames only where not `interactive`);
  // `ren` gives the lights (null for RenderImage, which
  // lights with a headlight); with a window, its abort flag is checked before and during the frame
  // (an aborted frame returns false with Internal's Aborted set, and no error).
  bool RenderFrame(vtkRenderer* ren, vtkVolume* vol, vtkCamera* camera, int width, int height,
    double aspect, double sampleDistance, bool interactive, vtkRenderWindow* abortWindow);
  // The sample distance of the next frame: SampleDistance, or InteractiveSampleDistance for
  // an interactive frame, or with LockSampleDistanceToInputSpacing the input's.
  double NextSampleDistance(vtkVolume* vol, bool interactive);
  // Whether the next window frame is interactive: AutoAdjustSampleDistances on and the
  // volume's allocated render time below one second.
  bool IsInteractive(vtkVolume* vol);
  // The image sample distance of the next window frame (AutoAdjustSampleDistances), from the
  // last frame's time; records it as LastImageSampleDistance.
  double NextImageSampleDistance(vtkVolume* vol, double lastTime);

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
