// The reference: one ray at a time over every slice, no octree, no range tree.
#include "PerRayRenderer.h"

#include "Frame.h"
#include "SegmentScanner.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace slicecast
{
namespace
{

template <class T, Interpolation I, bool Perspective>
void WalkRays(
  const VolumeScene& scene, const Frame& frame, const RenderSettings& settings, RGBAImage& image)
{
  const ViewSetup& view = frame.View;
  const ClassificationTable& table = frame.Table;
  const SampleLight& light = frame.Light;
  const ChannelTables& mix = frame.Mix;
  const std::array<SampleLight, 4>& channelLight = frame.ChannelLight;
  const bool channelsLit = frame.ChannelsLit;
  const ChannelExtremes* extremes = frame.Extremes.get();
  const IntensityProjection& projection = frame.Projection;
  const std::vector<glm::dvec4>& planes = frame.Planes;
  const bool multi = scene.ChannelCount() > 1 && settings.Blend == BlendMode::Composite;
  const int perSample = frame.SlicesPerSample;
  std::vector<EntryLookup> lookups;
  for (int k = 1; k < scene.ChannelCount(); ++k)
    lookups.emplace_back(scene.ChannelMapping(k));
  const Volume& volume = scene.GetVolume();
  const int a = view.Axis(), au = view.AxisU(), av = view.AxisV();
  const SliceResampler<T, I> resampler(volume.Stride(au), volume.Stride(av), volume.Dimensions[au],
    volume.Dimensions[av], settings.Nearest);
  const EntryLookup lookup(scene.Mapping());
  const T* data = volume.First<T>();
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
      const std::size_t p = std::size_t(t) * view.Width() + s;
      const float units = Perspective ? frame.PixelUnits[p] : 0.0f;
      // Samples per spacing: the frame's, or this ray's own (perspective).
      const int perSlice =
        Perspective && frame.BetweenSlices() ? frame.PixelSamples[p] : frame.SamplesPerSlice;
      glm::vec4& pixel = image.At(s, t);
      RayTally tally;
      RayTally tallies[4]; // several components, maximum or minimum
      bool done = false;
      std::uint64_t transparent = 0;
      auto sampleSlice = [&](int c, int dir) {
        // The same membership the object-order renderer uses: the whole slice as one segment.
        float value;
        if (!SampleOnSlice<T, I, Perspective>(view, resampler, lookup, planes, settings.Crop,
              data + c * volume.Stride(a), c, t, s, value))
          return;
        // Geometry in front of this slice point: the ray stops.
        if (settings.DepthLimits &&
          view.Slice(c).Z.Row(t).At(s) > settings.DepthLimits[std::size_t(t) * view.Width() + s])
        {
          done = true;
          return;
        }
        const bool terminate = settings.EarlyTermination;
        const float threshold = settings.TerminationOpacity;
        // Several components: every channel's sample at the same point, channel 0 first.
        auto sampleChannels = [&](const RowPoints& points, int* entries, float* values) {
          entries[0] = lookup.template operator()<T>(value);
          values[0] = value;
          for (int k = 1; k < scene.ChannelCount(); ++k)
            SampleRun<T, I, Perspective>(resampler, lookups[k - 1],
              data + (scene.ChannelVolume(k).Component - volume.Component) + c * volume.Stride(a),
              points, s, 1, &entries[k], &values[k]);
        };
        if (extremes)
        {
          int entries[4] = {};
          float values[4] = {};
          const RowPoints points(view.Slice(c), t, Perspective);
          sampleChannels(points, entries, values);
          extremes->Take(tallies, entries, values);
          return;
        }
        if (settings.Blend != BlendMode::Composite)
        {
          const int e = lookup.template operator()<T>(value);
          if (e < 0)
            return;
          if (projection.IsExtreme())
            projection.Extreme(tally, value);
          else if (settings.Blend == BlendMode::Average)
            projection.Average(tally, value, e);
          else if (const float alpha = Classify<Perspective>(table, e, units).a; alpha > 0.0f)
            done = projection.Add(tally, value, alpha) && terminate;
          return;
        }
        // The light at slice c' of the ray, as the object-order renderer finds it.
        auto lightOn = [&](int slice) {
          float u, v;
          RowPoints(view.Slice(slice), t, Perspective).At<Perspective>(s, u, v);
          return light.At(resampler, slice * volume.Stride(a), u, v);
        };
        const LightFactors here = light.IsOn() ? lightOn(c) : LightFactors{};
        if (multi)
        {
          int entries[4] = {};
          float values[4] = {};
          const RowPoints points(view.Slice(c), t, Perspective);
          sampleChannels(points, entries, values);
          LightFactors lights[4];
          if (channelsLit)
          {
            float u, v;
            points.At<Perspective>(s, u, v);
            for (int k = 0; k < scene.ChannelCount(); ++k)
              lights[k] = channelLight[k].At(resampler, c * volume.Stride(a), u, v);
          }
          glm::vec4 sample =
            MixChannels<Perspective>(mix, entries, values, units, channelsLit ? lights : nullptr);
          if (mix.Mode != ComponentMode::Independent && light.IsOn() && sample.a > 0.0f)
            sample = here.Apply(sample);
          if (!(sample.a > 0.0f))
            return;
          CompositeFrontToBack(pixel, sample);
          done = terminate && pixel.a >= threshold;
          return;
        }
        // Pre-integrated: each sample is the segment from the ray's sample before it, the
        // first from its sample on slice c - dir, taken again here (the object-order renderer
        // keeps it where it can).
        const bool segments = frame.PreIntegrated;
        const bool meetsEarlier = (perSlice > 1 || segments) &&
          MemberOfSlice<Perspective>(
            view, resampler.LastOfU(), resampler.LastOfV(), planes, settings.Crop, c - dir, t, s);
        int front = -1;
        if (segments && meetsEarlier)
        {
          float earlierValue;
          SampleRun<T, I, Perspective>(resampler, lookup, data + (c - dir) * volume.Stride(a),
            RowPoints(view.Slice(c - dir), t, Perspective), s, 1, &front, &earlierValue);
        }
        auto add = [&](int e, const LightFactors* lit) {
          if (!segments)
            return AccumulateSample<Perspective>(
              table, e, units, lit, pixel, terminate, threshold, transparent);
          const int from = front;
          front = e;
          return e >= 0 &&
            AccumulateClassified(ClassifySegment<Perspective>(table, frame.Integrals, from, e,
                                   Perspective ? units : table.Units),
              lit, pixel, terminate, threshold, transparent);
        };
        // Between slices: the samples back to slice c - dir, nearest it first, trilinear at
        // their own points.
        if (perSlice > 1 && meetsEarlier)
        {
          const RowPoints from(view.Slice(c - dir), t, Perspective),
            to(view.Slice(c), t, Perspective);
          const std::ptrdiff_t earlier = (c - dir) * volume.Stride(a), later = c * volume.Stride(a);
          for (int j = 1; j < perSlice; ++j)
          {
            const float w = BetweenWeight(j, perSlice);
            float u, v;
            BetweenPoint<Perspective>(from, to, s, w, u, v);
            const LightFactors between = light.IsOn()
              ? LightBetween(light, resampler, earlier, later, dir, u, v, w)
              : LightFactors{};
            done = add(lookup.template operator()<T>(
                         SampleBetween(resampler, data + earlier, data + later, dir, u, v, w)),
              light.IsOn() ? &between : nullptr);
            if (done)
              return;
          }
        }
        done = add(lookup.template operator()<T>(value), light.IsOn() ? &here : nullptr);
      };
      // Every slice, or with a stride the slices whose index is a multiple of it.
      for (int c = split; c < n && !done; ++c)
      {
        if (c % perSample == 0)
          sampleSlice(c, 1);
      }
      for (int c = split - 1; c >= 0 && !done; --c)
      {
        if (c % perSample == 0)
          sampleSlice(c, -1);
      }
      if (extremes)
        pixel = extremes->Pixel(tallies);
      else if (settings.Blend != BlendMode::Composite)
        pixel = projection.Pixel(tally);
    }
  }
}

} // namespace

bool RenderPerRay(
  const VolumeScene& scene, const Camera& camera, const RenderSettings& settings, RGBAImage& image)
{
  image.Reset(std::max(camera.Width, 0), std::max(camera.Height, 0));
  Frame frame;
  if (!frame.Prepare(scene, camera, settings))
  {
    return false;
  }
  if (!camera.Parallel)
  {
    frame.ComputePixelUnits(0, camera.Height);
  }
  auto walk = [&](auto tag, auto interpolation, auto perspective) {
    WalkRays<decltype(tag), decltype(interpolation)::value, decltype(perspective)::value>(
      scene, frame, settings, image);
  };
  using Linear = std::integral_constant<Interpolation, Interpolation::Linear>;
  using Nearest = std::integral_constant<Interpolation, Interpolation::Nearest>;
  DispatchScalarType(scene.GetVolume().Type, [&](auto tag) {
    const bool linear = settings.Interpolate == Interpolation::Linear;
    if (camera.Parallel)
      linear ? walk(tag, Linear{}, std::false_type{}) : walk(tag, Nearest{}, std::false_type{});
    else
      linear ? walk(tag, Linear{}, std::true_type{}) : walk(tag, Nearest{}, std::true_type{});
  });
  return true;
}

} // namespace slicecast
