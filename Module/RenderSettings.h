// What a frame is rendered with: the blend mode, sampling, early termination, threads,
// clipping, cropping, lights and progress, as the caller (the VTK glue) sets them.
#pragma once

#include "IntensityProjection.h"
#include "ScanlineSampler.h"
#include "SegmentScanner.h"
#include "Shading.h"
#include "SliceResampler.h"

#include <glm/glm.hpp>

#include <array>
#include <functional>
#include <limits>
#include <vector>

namespace slicecast
{

/// How to render a frame. The defaults are those of vtkSliceCastVolumeMapper; the image
/// depends on these, the scene and the camera only (not on Threads or Instructions).
struct RenderSettings
{
  /// Samples per slice spacing at most (RenderSettings::SampleDistance).
  static constexpr int MaximumSamplesPerSlice = 32;

  /// How samples make a pixel (IntensityProjection). Composite is the only mode that shades,
  /// applies gradient opacity and samples between slices; the others take at most one sample
  /// per slice.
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
  /// The largest distance between consecutive samples along a ray, in data units (the
  /// volume's physical coordinates, Volume::IndexToData, as vtkFixedPointVolumeRayCastMapper
  /// measures its SampleDistance); 0 (or not finite): one sample per slice. A composite frame
  /// of one component whose rays cross the slices further apart than this also samples
  /// between the slices: N = ceil(spacing / SampleDistance) samples per slice spacing (at most
  /// MaximumSamplesPerSlice), the N - 1 between two slices each trilinear at its own point
  /// (its value and its light factors: the two slices resampled at the point and interpolated
  /// by its fraction of the way, ScanlineSampler.h's SampleBetween and LightBetween). Where the
  /// slices lie closer than half of it, every k-th slice is sampled, k = floor(SampleDistance /
  /// spacing), as SliceStride. The spacing along a ray is the slice spacing over the cosine of its
  /// angle to the principal axis (up to 1.7 times the voxel spacing); for perspective, the largest
  /// over the image's corners, edge midpoints and centre. (Frame::SamplesPerSlice,
  /// Frame::SlicesPerSample.)
  double SampleDistance = 0.0;
  /// Where one sample per slice would nearly fill SampleDistance (a ray's slices lie more than
  /// HalfwayFrom of it apart, and at most all of it), also the sample halfway between them, so
  /// that N = 2. Samples on the slices alone sit at the data's grid phase, wherever
  /// SampleDistance puts them, and a steep transfer function aliases there more than at steps
  /// that drift against the grid: on the CT head's bone under skin, slices 0.99 mm apart along
  /// the rays, 32.7 dB against a fine reference on the slices alone and 41.7 with the halfway
  /// samples, where the fixed-point mapper's steps give 35.7 dB at 1 unit, 34.2 at 1.5 and 32.4
  /// at 1.75; the slices alone are as close only where they lie under about 1 / 1.7 of its step
  /// apart. vtkSliceCastVolumeMapper sets it in still frames; its interactive frames, which ask
  /// for speed, sample as without. Ignored where slices are skipped (the slices lie closer than
  /// half of SampleDistance) or SampleDistance is 0.
  bool HalfwaySamples = false;
  static constexpr double HalfwayFrom = 0.6;
  /// At least two samples per slice spacing (the one halfway between slices): the effect of a
  /// SampleDistance of half the spacing, whatever SampleDistance says. Less aliasing of steep
  /// transfer functions and thin structures seen edge-on, for twice the samples.
  bool MidSlices = false;
  /// Pre-integrated classification (composite frames of one component): each sample stands
  /// for the segment of its ray back to the sample before, over which the scalar is taken to
  /// run linearly, and adds what the transfer function integrates to along it
  /// (SegmentIntegrals), not what it is at the sample's point. Steep ramps and thin shells
  /// that fall between two samples still show, at the same sample count. A ray's first
  /// segment starts on the slice before its first sample (the volume's first slice: a sample
  /// as without). Ignored where slices are skipped (SliceStride, a SampleDistance above the
  /// slice spacing), whose samples stand for several slices.
  bool PreIntegrate = false;
  /// Sample only every SliceStride-th slice (those whose index along the principal axis is a
  /// multiple of it), each sample standing for SliceStride slice spacings in the opacity
  /// correction. 1: every slice. Taken as 1 wherever samples are taken between slices (they
  /// need both neighbouring slices), and with MidSlices.
  int SliceStride = 1;
  /// Clipping planes in world space, at most MaximumClipPlanes (more are ignored): plane P keeps
  /// the points x with dot(P.xyz, x) + P.w >= 0. Nodes wholly outside one are skipped.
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
  std::array<glm::dvec4, 3> ChannelMaterials = { glm::dvec4(0.1, 0.7, 0.2, 10.0),
    glm::dvec4(0.1, 0.7, 0.2, 10.0), glm::dvec4(0.1, 0.7, 0.2, 10.0) };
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

} // namespace slicecast
