// The brute-force reference of the object-order renderer, for the tests: a test oracle, not
// part of the library users link (SliceCastOracles).
#pragma once

#include "Image.h"
#include "RenderSettings.h"
#include "ViewSetup.h"
#include "VolumeScene.h"

namespace slicecast
{

/// The straightforward per-ray walk over the same sample points: for every pixel, every
/// slice front to back, the same 2D interpolation, classification and compositing, no
/// octree, with the same Frame (samples between slices and slice strides included). The
/// object-order renderer must match it to floating-point round-off. One thread.
bool RenderPerRay(
  const VolumeScene& scene, const Camera& camera, const RenderSettings& settings, RGBAImage& image);

} // namespace slicecast
