// The engine's entry points: a scene (volume, octree, transfer function) and the renderers
// that draw it into an RGBA buffer without any window or graphics library.
#pragma once

#include "ExtremeTiles.h"
#include "Image.h"
#include "IntensityProjection.h"
#include "MinMaxOctree.h"
#include "OpaqueRuns.h"
#include "RangeTree2D.h"
#include "ScanlineSampler.h"
#include "Shading.h"
#include "SliceResampler.h"
#include "TransferFunction.h"
#include "ViewSetup.h"
#include "Volume.h"
#include "WorkerPool.h"

#include <atomic>
#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace slicecast
{

struct RenderSettings
{
  /// How samples make a pixel (IntensityProjection). Composite is the only mode that shades,
  /// applies gradient opacity and samples MidSlices; the others take one sample per slice.
  BlendMode Blend = BlendMode::Composite;
  /// BlendMode::Average counts only the samples whose scalars lie in [AverageLo, AverageHi].
  double AverageLo = -std::numeric_limits<double>::infinity();
  double AverageHi = std::numeric_limits<double>::infinity();
  Interpolation Interpolate = Interpolation::Linear;
  NearestVoxel Nearest = NearestVoxel::LowerCorner;
  bool EarlyTermination = true;
  /// A ray stops once its opacity reaches this.
  float TerminationOpacity = DefaultTerminationOpacity;
  /// Threads rendering the frame, in bands of image rows; 0: one per hardware thread. The
  /// image is the same, bit for bit, whatever the count.
  int Threads = 1;
  /// Also sample every ray halfway between consecutive slices, at the mean of its two slice
  /// samples (linear along the ray), each sample then weighing half the spacing: twice the
  /// samples, no more voxel reads, and less aliasing of steep transfer functions and thin
  /// structures seen edge-on (the spacing along a ray is the slice spacing over the cosine of
  /// its angle to the principal axis, up to 1.7 times the voxel spacing).
  bool MidSlices = false;
  /// Sample only every SliceStride-th slice (those whose index along the principal axis is a
  /// multiple of it), each sample standing for SliceStride slice spacings in the opacity
  /// correction: about 1 / SliceStride of the samples and slice segments, for interactive
  /// frames (the mapper's InteractiveSampleDistance). 1: every slice. Ignored (taken as 1)
  /// with MidSlices, whose samples need both neighbouring slices; RenderPerRay ignores it.
  int SliceStride = 1;
  /// Clipping planes in world space, at most MaximumClipPlanes (more are ignored): plane P keeps the points x with dot(P.xyz, x) + P.w >= 0. Nodes wholly
  /// outside one are skipped.
  std::vector<glm::dvec4> ClipPlanes;
  /// Cropping regions (index space); nodes wholly in regions that are not drawn are skipped.
  Cropping Crop;
  /// Opaque geometry in the scene: per pixel (width x height, rows from the bottom) the
  /// normalized-device depth of the nearest surface, or null for none. A ray stops at its first
  /// slice beyond its pixel's depth, before that slice's samples.
  const float* DepthLimits = nullptr;
  /// Shading (Lighting::Shade) with the frame's lights, from the scene's gradients.
  Lighting Light;
  /// Independent components 1 .. 3: their materials (ambient, diffuse, specular, specular
  /// power); channel 0's is Light's.
  std::array<glm::dvec4, 3> ChannelMaterials = { glm::dvec4(0.1, 0.7, 0.2, 10.0), glm::dvec4(0.1, 0.7, 0.2, 10.0),
    glm::dvec4(0.1, 0.7, 0.2, 10.0) };
  /// The instructions of the per-sample work: the best this CPU has by default. The image is
  /// the same, bit for bit, with any of them; tests compare them.
  InstructionSet Instructions = BestInstructionSet();
  /// Render progress and abort. Called only on the thread that called Render (so it needs no
  /// lock), never inside a node's sampling: between the octree nodes of its own bands and,
  /// once it has none left, about every 2 ms while the workers finish theirs. Each call gives
  /// the fraction done (bands finished plus the walk's share of the current band), increasing
  /// by at least a hundredth from call to call, and the last call gives 1, when every band is
  /// done. With one thread the calls follow the walk; with several, how many there are depends
  /// on how the threads are scheduled. Returning false stops the frame: each thread leaves its
  /// band at its next node, and Render returns false with the image cleared, the counters
  /// zero and Aborted() true. Empty (the default): no calls, and no cost.
  std::function<bool(double)> Progress;
};

/// What the accelerators did in the last frame.
struct FrameCounters
{
  std::uint64_t NodesVisited = 0;       // octree nodes entered
  std::uint64_t NodesSkippedEmpty = 0;  // transparent over their whole entry range
  std::uint64_t NodesSkippedOpaque = 0; // footprint already opaque (range-tree query, line B)
  std::uint64_t NodesSkippedIntensity = 0; // maximum/minimum: cannot change its footprint's pixels
  std::uint64_t NodesCulled = 0;        // footprint outside the image
  std::uint64_t NodesClipped = 0;       // wholly outside a clipping plane or the cropped regions
  std::uint64_t RangeQueries = 0;       // 2D range-tree queries
  std::uint64_t LeavesRendered = 0;    // leaves, or solid nodes rendered as one block
  std::uint64_t SliceSegments = 0;
  std::uint64_t Scanlines = 0;          // rows of slice segments with at least one pixel
  std::uint64_t ScanlinesOpaque = 0;    // of those, rows whose pixels were all opaque already
  std::uint64_t Samples = 0;            // resampling points interpolated
  std::uint64_t SamplesTransparent = 0; // of those, samples whose opacity is zero
  std::uint64_t PixelsTerminated = 0;   // rays stopped early
  std::uint64_t PixelsAtGeometry = 0;   // rays stopped by opaque geometry (DepthLimits)

  std::string ToString() const;
  FrameCounters& operator+=(const FrameCounters& o);
};

/// The data a frame reads and that outlives it: the volume (borrowed), the map from its
/// scalars to table entries, the min-max octree (rebuilt when the data change) and the
/// transfer function with its emptiness table (rebuilt when the transfer function changes,
/// leaving the octree as it is).
///
/// Several components: the scene reads them as channels, each a view of one component
/// (Volume::OfComponent) with its own scalar mapping. Channel 0 is the one whose opacity
/// decides what is visible, and GetVolume, Mapping, Octree, Transfer and Emptiness are its:
/// the first component (Independent), the second (ColorAndOpacity) or the fourth (RGBA). With
/// independent components every channel has its octree, transfer function and weight, and
/// a node is empty when it is empty in every channel; the other modes' colour channels have
/// a mapping (ColorAndOpacity: its transfer function gives the colour) and nothing else.
/// Shading, gradient opacity, MidSlices and the blend modes other than composite read
/// channel 0 only (the mapper refuses or warns where that is not what the user asked).
class VolumeScene
{
public:
  /// Chosen by measurement (README, "Leaf size"): with leaves of 8 voxels the per-segment
  /// and per-scanline work is spread over more samples, which outweighs the coarser skipping.
  static constexpr int DefaultLeafSize = 8;

  /// Returns false with a reason when the volume cannot be rendered. `volume.Component` is
  /// ignored: the mode says which components the scene reads.
  bool SetVolume(const Volume& volume, int leafSize, std::string* why = nullptr,
    ComponentMode mode = ComponentMode::Independent);
  /// The transfer function must be sampled at Mapping()'s entries (Mapping().TableSize).
  bool SetTransferFunction(const TransferFunction& tf, std::string* why = nullptr);
  /// One transfer function per channel, each sampled at its channel's mapping (RGBA: one),
  /// with its component weight (Independent).
  bool SetTransferFunctions(
    const std::vector<TransferFunction>& tfs, const std::vector<float>& weights, std::string* why = nullptr);

  ComponentMode Components() const { return this->Mode; }
  /// Channel 0, and the others: 1 .. ChannelCount() - 1.
  int ChannelCount() const { return 1 + static_cast<int>(this->Extra.size()); }
  const Volume& ChannelVolume(int k) const { return k == 0 ? this->Data : this->Extra[k - 1].View; }
  const ScalarMapping& ChannelMapping(int k) const { return k == 0 ? this->Map : this->Extra[k - 1].Map; }
  /// Independent components: channel k's octree, transfer function, emptiness and weight.
  const MinMaxOctree& ChannelOctree(int k) const { return k == 0 ? this->Tree : this->Extra[k - 1].Tree; }
  const TransferFunction& ChannelTransfer(int k) const
  {
    return k == 0 ? this->Function : this->Extra[k - 1].Function;
  }
  const OpacityRangeTable& ChannelEmptiness(int k) const { return k == 0 ? this->Empty : this->Extra[k - 1].Empty; }
  float ChannelWeight(int k) const { return this->Weights.empty() ? 1.0f : this->Weights[k]; }
  /// Whether every channel that gives opacity is transparent over node (level, i, j, k).
  bool IsTransparent(int level, int i, int j, int k) const;

  /// The prop's matrix, which may change every frame without touching the octree.
  void SetDataToWorld(const glm::dmat4& m)
  {
    this->Data.DataToWorld = m;
    for (Channel& c : this->Extra)
      c.View.DataToWorld = m;
  }

  bool IsReady() const;
  const Volume& GetVolume() const { return this->Data; }
  const ScalarMapping& Mapping() const { return this->Map; }
  /// NaN voxels of the volume; their samples are transparent.
  std::size_t NaNVoxels() const { return this->NaNs; }
  const MinMaxOctree& Octree() const { return this->Tree; }
  /// The octree whose leaves also cover one voxel around their boxes, and so the samples
  /// halfway to neighbouring slices, for RenderSettings::MidSlices. Built on first use (a
  /// second pass over the volume, which scenes that never use MidSlices do not pay), under a
  /// lock, and kept until the volume changes.
  const MinMaxOctree& DilatedOctree() const;
  /// The gradients of the volume, for shading and gradient opacity: built on first use (with
  /// `threads` threads), under a lock, and kept until the volume changes.
  const GradientField& Gradients(int threads = 1) const;
  /// Channel k's gradients (channel 0's are Gradients()), likewise built on first use.
  const GradientField& ChannelGradients(int k, int threads = 1) const;
  const TransferFunction& Transfer() const { return this->Function; }
  const OpacityRangeTable& Emptiness() const { return this->Empty; }
  const SolidNodes& Solid() const { return this->Solids; }

private:
  Volume Data;
  ScalarMapping Map;
  std::size_t NaNs = 0;
  MinMaxOctree Tree;
  int LeafSize = DefaultLeafSize;
  mutable std::mutex WideLock;
  mutable bool WideBuilt = false;
  mutable MinMaxOctree WideTree;
  mutable std::mutex GradientLock;
  mutable GradientField Field;
  mutable std::array<GradientField, 3> ChannelFields; // channels 1 .. 3
  TransferFunction Function;
  OpacityRangeTable Empty;
  SolidNodes Solids;
  struct Channel
  {
    Volume View;
    ScalarMapping Map;
    MinMaxOctree Tree;
    TransferFunction Function;
    OpacityRangeTable Empty;
  };
  ComponentMode Mode = ComponentMode::Independent;
  std::vector<Channel> Extra; // channels 1 ..
  std::vector<float> Weights; // per channel (Independent); empty: all 1
};

/// The frame's SampleLight: off unless the settings shade or the transfer function has
/// gradient opacity; then the scene's gradients (built on first use) and, for shading,
/// `shades` built for the settings' lights and the scene's matrix.
SampleLight PrepareLight(const VolumeScene& scene, const RenderSettings& settings, ShadingTable& shades);
/// Independent components: channel k's SampleLight (k >= 1), its gradients and its material,
/// gradient opacity and `shades` as PrepareLight's.
SampleLight PrepareChannelLight(
  const VolumeScene& scene, const RenderSettings& settings, int k, ShadingTable& shades);

/// The frame's ChannelTables of a multi-component scene: channel 0's table `first` and the
/// other channels' in `others`, built for `spacing` (parallel) or per unit distance
/// (perspective), with the scene's weights and unit distances.
ChannelTables PrepareChannels(const VolumeScene& scene, const ClassificationTable& first,
  std::vector<ClassificationTable>& others, bool parallel, double spacing);

/// Maximum and minimum intensity of several components, as both renderers take them. Per
/// pixel `Count()` tallies: independent components each keep their own extreme; dependent
/// ones keep channel 0's (the opacity component) and the other channels' values at it.
class ChannelExtremes
{
public:
  ChannelExtremes(const VolumeScene& scene, const RenderSettings& settings);
  int Count() const { return this->Channels; }
  bool Independent() const { return this->Mode == ComponentMode::Independent; }
  /// Takes a sample (channels' entries, -1 for NaN, and values) into a pixel's tallies.
  void Take(RayTally* tallies, const int* entries, const float* values) const;
  /// The premultiplied pixel of a finished ray: independent, colour the sum of colour_k a_k
  /// and opacity the sum of a_k, a_k the extreme's opacity times the weight, each at most 1,
  /// as the fixed-point mapper adds them; dependent, the opacity component's extreme
  /// classified, coloured as composite colours it.
  glm::vec4 Pixel(const RayTally* tallies) const;

private:
  ComponentMode Mode;
  int Channels;
  bool Maximum;
  std::vector<IntensityProjection> Projections; // one per channel (dependent: channel 0's)
  std::vector<EntryLookup> Lookups;
  const VolumeScene& Scene;
};

/// Object-order ray casting with 2D resampling (Lee and Ihm 2000): walks the octree once,
/// front to back; at each leaf visits its slice segments front to back, finds per scanline
/// the pixels whose rays cross the segment, resamples them in 2D and composites. Early ray
/// termination is kept in object order by a 2D range tree of opaque pixels, queried with
/// each internal node's footprint, and by skipping opaque runs along scanlines.
///
/// Threads: the image is cut into bands of rows; each band walks the octree on its own,
/// culling nodes whose footprint misses it, with its own range tree and opaque runs. A
/// pixel's samples and their order do not depend on the bands, so neither does the image.
/// One Render at a time per renderer. Memory per frame is reused (no allocation in steady
/// state).
class ObjectOrderRenderer
{
public:
  /// Renders the scene into `image` (resized to the camera's size). Returns false, leaving
  /// the image transparent, when the scene is not ready, the camera is degenerate or
  /// RenderSettings::Progress stopped the frame (Aborted()).
  bool Render(const VolumeScene& scene, const Camera& camera, const RenderSettings& settings,
    RGBAImage& image);
  /// Whether RenderSettings::Progress stopped the last frame.
  bool Aborted() const { return this->Stopped; }
  const FrameCounters& Counters() const { return this->Count; }
  const ViewSetup& View() const { return this->Setup; }

  /// The state of one thread's band: image-space structures in band-local rows.
  struct Band
  {
    int Y0 = 0, Y1 = 0; // rows [Y0, Y1) of the image
    RangeTree2D Opaque;
    OpaqueRuns Runs;
    ExtremeTiles Extremes; // maximum and minimum intensity
    FrameCounters Count;
  };

private:
  template <class T, Interpolation I, bool Perspective>
  friend class Traversal;

  ViewSetup Setup;
  ClassificationTable Table;
  std::vector<float> PixelUnits; // perspective: spacing of each pixel's ray in unit distances
  std::vector<glm::dvec4> Planes; // the clipping planes in slice terms (ViewSetup::SlicePlanes)
  ShadingTable Shades;
  SampleLight Light; // the frame's shading and gradient opacity (off when neither is on)
  // Independent components: every channel's light (channel 0's is Light), lit when any is.
  std::array<ShadingTable, 3> ChannelShades;
  std::array<SampleLight, 4> ChannelLight;
  bool ChannelsLit = false;
  // MidSlices: per pixel, its ray's last slice sample (value) and that slice, or INT_MIN.
  std::vector<float> PrevValue;
  std::vector<int> PrevSlice;
  std::vector<RayTally> Tallies; // blend modes other than composite: per pixel (and channel)
  std::unique_ptr<ChannelExtremes> Extremes; // several components, maximum or minimum
  std::vector<ClassificationTable> OtherTables; // channels 1 .. of a multi-component scene
  ChannelTables Mix;
  FrameCounters Count;
  WorkerPool Pool;
  std::vector<Band> Bands; // one per thread
  // Progress and abort (RenderSettings::Progress): the bands finished so far and whether a
  // report returned false, read by every thread; the last fraction reported, and the band
  // count, for the calling thread.
  // Reports progress when the frame has moved on enough since the last report: `position` is
  // the calling thread's share of its current band (0 between bands). Calling thread only.
  void Report(double position, const RenderSettings& settings);
  std::atomic<int> BandsDone{ 0 };
  std::atomic<bool> Stopping{ false };
  double Reported = 0.0;
  int BandCount = 1;
  bool Stopped = false;
};

/// The straightforward per-ray walk over the same sample points: for every pixel, every
/// slice front to back, the same 2D interpolation, classification and compositing, no
/// octree. The object-order renderer must match it to floating-point round-off.
bool RenderPerRay(const VolumeScene& scene, const Camera& camera, const RenderSettings& settings,
  RGBAImage& image);

} // namespace slicecast
