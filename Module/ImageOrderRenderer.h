// The baselines: image-order ray casting with a min-max octree and 3D (trilinear)
// interpolation, the paper's "octree-3D" peer, and the reference image for quality figures.
// Test and benchmark oracles, not part of the library users link (SliceCastOracles).
#pragma once

#include "FrameCounters.h"
#include "Image.h"
#include "RenderSettings.h"
#include "ViewSetup.h"
#include "VolumeScene.h"
#include "WorkerPool.h"

#include <vector>

namespace slicecast
{

/// Options of the image-order renderer that the object-order one does not have.
struct ImageOrderSettings
{
  /// Distance between samples along every ray, in data coordinates (those Volume::IndexToData
  /// maps to), like vtkFixedPointVolumeRayCastMapper's SampleDistance. Must be positive.
  double StepData = 1.0;
  /// Walk the scene's min-max octree along each ray and skip nodes whose entry range is
  /// transparent. Off: every sample is taken; the image is the same either way.
  bool UseOctree = true;
  /// Composite in double instead of float (the reference does; costs little).
  bool DoubleAccumulation = false;
};

/// Image-order ray casting, one ray per pixel through the pixel centre, the "octree-3D"
/// renderer of Lee and Ihm's Table 1 written as a fair baseline: the same scene, octree,
/// classification and Camera conventions as ObjectOrderRenderer.
///
/// Per ray, in index space:
///  1. The ray runs from the near plane to the far plane (the pixel centre unprojected at
///     NDC depth -1 and +1) and is clipped to the volume box [0, n - 1]^3: [entry, exit),
///     measured by data-space distance t.
///  2. Samples lie on a regular lattice anchored at the entry point: sample k is at
///     t_k = entry + k * StepData for every k with t_k < exit. Sample k stands for the
///     segment [t_k, min(t_k + StepData, exit)): all but the last have the full step (their
///     opacity comes from a ClassificationTable built for StepData, alpha' = 1 - (1 -
///     alpha)^(StepData / unit)); the last one is corrected for its shorter segment. A
///     uniform medium therefore gives exactly alpha = 1 - (1 - a)^(length / unit), the length
///     being that of the ray inside the box. (ObjectOrderRenderer gives each of the n slices a
///     full spacing, i.e. one spacing more; the two differ only at the volume's faces.)
///  3. Each sample is interpolated from the raw scalars: trilinear in the 8 voxels of its
///     cell, or the truly nearest voxel (RenderSettings::Nearest is not consulted: there is
///     no fixed-point truncation to mimic). Then it is classified and composited front to
///     back; with early termination the ray stops once its opacity reaches
///     RenderSettings::TerminationOpacity.
///  4. With UseOctree, a sample belongs to the leaf of its cell (clamped to the last cell
///     on the far faces), so the leaf's range bounds every voxel its stencil touches. When a
///     sample enters a new leaf, the path from the deepest still-containing node down is
///     entered; at the first transparent node the ray jumps to the first lattice sample at
///     or past the node's exit. Skipping only drops samples of zero opacity, and every sample
///     taken lies on the same lattice, so the image equals the one without the octree.
///
/// Threads: rows are handed out in bands over RenderSettings::Threads; a pixel's samples do
/// not depend on the bands, so the image is bit-identical for any thread count. One Render
/// at a time per renderer; memory is reused between frames. Limits: one component, composite
/// only; no shading, gradient opacity, cropping or clipping planes (all of which
/// ObjectOrderRenderer has).
class ImageOrderRenderer
{
public:
  /// Renders the scene into `image` (resized to the camera's size). Returns false, leaving
  /// the image transparent, when the scene is not ready, the camera is degenerate or the
  /// step is not positive.
  bool Render(const VolumeScene& scene, const Camera& camera, const RenderSettings& settings,
    const ImageOrderSettings& options, RGBAImage& image);
  /// NodesVisited, NodesSkippedEmpty, Samples (interpolated) and PixelsTerminated.
  const FrameCounters& Counters() const { return this->Count; }

private:
  template <class T, Interpolation I, class Accumulator>
  friend class RayCaster;

  ViewSetup Setup;
  ClassificationTable Table;
  FrameCounters Count;
  WorkerPool Pool;
  std::vector<FrameCounters> ThreadCounts; // one per thread
};

/// The reference image for quality figures: image order, trilinear, a step of `stepVoxels`
/// (default 0.1 voxel along the ray, in index units) or finer, no early termination, no
/// octree, double-precision accumulation. The step is one data-space distance for every ray:
/// `stepVoxels` times the smallest singular value of the index -> data map, so that no ray
/// steps more than `stepVoxels` in index space (exactly that for isotropic spacing and along
/// the finest axis). `threads` as RenderSettings::Threads.
bool RenderReference(const VolumeScene& scene, const Camera& camera, RGBAImage& image,
  double stepVoxels = 0.1, int threads = 0);

} // namespace slicecast
