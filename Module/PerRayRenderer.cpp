// The reference: one ray at a time over every slice, no octree, no range tree.
#include "Renderer.h"
#include "SegmentScanner.h"

#include <algorithm>
#include <cmath>

namespace slicecast
{
namespace
{

template <class T, Interpolation I, bool Perspective>
void WalkRays(const VolumeScene& scene, const ViewSetup& view, const ClassificationTable& table,
  const RenderSettings& settings, RGBAImage& image)
{
  const Volume& volume = scene.GetVolume();
  const int a = view.Axis(), au = view.AxisU(), av = view.AxisV();
  const SliceResampler<T, I> resampler(
    volume.Stride(au), volume.Stride(av), volume.Dimensions[au], volume.Dimensions[av], settings.Nearest);
  const EntryLookup lookup(scene.Mapping());
  const T* data = static_cast<const T*>(volume.Scalars);
  const double uMax = volume.Dimensions[au] - 1, vMax = volume.Dimensions[av] - 1;
  const int n = view.SliceCount();
  for (int t = 0; t < view.Height(); ++t)
  {
    for (int s = 0; s < view.Width(); ++s)
    {
      // Slices nearest the eye first. Parallel: in the rays' direction. Perspective: from the
      // eye plane outward on both sides; a ray has points in front of the eye on one side
      // only (SegmentScanner finds none on the other).
      int split = 0;
      if (Perspective)
      {
        split = static_cast<int>(std::clamp(std::ceil(view.Eye()[a]), 0.0, double(n)));
      }
      else
      {
        split = view.Direction()[a] > 0.0 ? 0 : n;
      }
      const float units =
        Perspective ? static_cast<float>(view.SampleSpacing(s, t) / scene.Transfer().UnitDistance) : 0.0f;
      glm::vec4& pixel = image.At(s, t);
      bool done = false;
      auto sampleSlice = [&](int c) {
        // The same membership the object-order renderer uses: the whole slice as one segment.
        const SegmentScanner<Perspective> scanner(view.Slice(c), view.Width(), 0.0, uMax, 0.0, vMax);
        int s0, s1;
        scanner.Interval(t, s0, s1);
        if (s < s0 || s >= s1)
        {
          return;
        }
        int e;
        SampleRun<T, I, Perspective>(resampler, lookup, data + c * volume.Stride(a), RowPoints(view.Slice(c), t, Perspective), s, 1, &e);
        if (e < 0)
        {
          return;
        }
        const glm::vec4 sample = Classify<Perspective>(table, e, units);
        if (sample.a > 0.0f)
        {
          CompositeFrontToBack(pixel, sample);
          done = settings.EarlyTermination && pixel.a >= settings.TerminationOpacity;
        }
      };
      for (int c = split; c < n && !done; ++c)
      {
        sampleSlice(c);
      }
      for (int c = split - 1; c >= 0 && !done; --c)
      {
        sampleSlice(c);
      }
    }
  }
}

} // namespace

bool RenderPerRay(const VolumeScene& scene, const Camera& camera, const RenderSettings& settings,
  RGBAImage& image)
{
  image.Reset(std::max(camera.Width, 0), std::max(camera.Height, 0));
  ViewSetup view;
  if (!scene.IsReady() || !view.Compute(scene.GetVolume(), camera))
  {
    return false;
  }
  ClassificationTable table;
  table.Build(scene.Transfer(), camera.Parallel ? view.ParallelSpacing() : scene.Transfer().UnitDistance);
  DispatchScalarType(scene.GetVolume().Type, [&](auto tag) {
    using T = decltype(tag);
    const bool linear = settings.Interpolate == Interpolation::Linear;
    if (camera.Parallel)
    {
      if (linear)
        WalkRays<T, Interpolation::Linear, false>(scene, view, table, settings, image);
      else
        WalkRays<T, Interpolation::Nearest, false>(scene, view, table, settings, image);
    }
    else
    {
      if (linear)
        WalkRays<T, Interpolation::Linear, true>(scene, view, table, settings, image);
      else
        WalkRays<T, Interpolation::Nearest, true>(scene, view, table, settings, image);
    }
  });
  return true;
}

} // namespace slicecast
