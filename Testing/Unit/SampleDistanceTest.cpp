// RenderSettings::SampleDistance: the samples per slice spacing and the slice strides it
// asks for (Frame), the object-order image against the per-ray walk at the same samples,
// and what the samples between slices add up to on a block whose answer is known.
#include "EngineTestData.h"
#include "Frame.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace slicecast;
using namespace slicecast::testing;

namespace
{

struct Sampling
{
  int PerSlice, PerSample;
};

Sampling SamplingFor(const VolumeScene& scene, const RenderSettings& settings)
{
  Frame frame;
  EXPECT_TRUE(frame.Prepare(scene, UniformBlockCamera(), settings));
  EXPECT_DOUBLE_EQ(frame.LargestSpacing, 0.5);
  EXPECT_DOUBLE_EQ(frame.Share,
    frame.SamplesPerSlice > 1 ? 1.0 / frame.SamplesPerSlice : double(frame.SlicesPerSample));
  return { frame.SamplesPerSlice, frame.SlicesPerSample };
}

struct DistanceCase
{
  double Distance;
  Sampling Expected;
};

// Each case's sampling of the uniform block at its distance, with HalfwaySamples or without;
// with a maximum-intensity blend, one sample per slice whatever the distance.
void ExpectSamplings(const VolumeScene& scene, const std::vector<DistanceCase>& cases, bool halfway)
{
  for (const DistanceCase& c : cases)
  {
    RenderSettings settings;
    settings.SampleDistance = c.Distance;
    settings.HalfwaySamples = halfway;
    const Sampling s = SamplingFor(scene, settings);
    EXPECT_EQ(s.PerSlice, c.Expected.PerSlice) << "distance " << c.Distance;
    EXPECT_EQ(s.PerSample, c.Expected.PerSample) << "distance " << c.Distance;
    settings.Blend = BlendMode::Maximum;
    EXPECT_EQ(SamplingFor(scene, settings).PerSlice, 1) << "distance " << c.Distance;
  }
}

} // namespace

// N = ceil(spacing / distance) samples per spacing where the slices lie further apart than
// the distance, every floor(distance / spacing)-th slice where they lie closer than half of
// it; a distance equal to the spacing changes nothing. At most 32 samples per spacing; only
// composite frames sample between slices; MidSlices asks for at least two and no stride.
TEST(SampleDistance, ChoosesSamplesPerSliceAndStrides)
{
  const std::unique_ptr<UniformBlock> block = MakeUniformBlock();
  ASSERT_TRUE(block);
  ExpectSamplings(block->Scene,
    { { 0.0, { 1, 1 } }, { 0.5, { 1, 1 } }, { 0.4, { 2, 1 } }, { 0.25, { 2, 1 } },
      { 0.2, { 3, 1 } }, { 0.5 / 3.0, { 3, 1 } }, { 0.9, { 1, 1 } }, { 1.0, { 1, 2 } },
      { 1.6, { 1, 3 } }, { 1e-6, { 32, 1 } }, { HUGE_VAL, { 1, 1 } } },
    false);
  RenderSettings settings;
  settings.SampleDistance = 1.0;
  settings.MidSlices = true;
  Sampling s = SamplingFor(block->Scene, settings);
  EXPECT_EQ(s.PerSlice, 2);
  EXPECT_EQ(s.PerSample, 1);
  settings.MidSlices = false;
  settings.SampleDistance = 0.1;
  settings.Blend = BlendMode::Maximum; // between slices only for composite
  s = SamplingFor(block->Scene, settings);
  EXPECT_EQ(s.PerSlice, 1);
  EXPECT_EQ(s.PerSample, 1);
  settings.SampleDistance = 1.6;
  s = SamplingFor(block->Scene, settings);
  EXPECT_EQ(s.PerSample, 3);
}

// HalfwaySamples: where one sample per slice would nearly fill the distance (the slices 0.5
// apart, more than 0.6 of a distance from 0.5 to 0.83), two samples per spacing; from there to
// 1 one sample per slice; where slices are skipped, or the distance is 0, or it asks for more
// already, as without; only composite frames.
TEST(SampleDistance, HalfwaySamplesWhereSlicesMeetTheDistance)
{
  const std::unique_ptr<UniformBlock> block = MakeUniformBlock();
  ASSERT_TRUE(block);
  ExpectSamplings(block->Scene,
    { { 0.0, { 1, 1 } }, { 0.5, { 2, 1 } }, { 0.8, { 2, 1 } }, { 0.85, { 1, 1 } },
      { 0.99, { 1, 1 } }, { 1.0, { 1, 2 } }, { 1.6, { 1, 3 } }, { 0.4, { 2, 1 } },
      { 0.2, { 3, 1 } }, { HUGE_VAL, { 1, 1 } } },
    true);
  RenderSettings settings;
  settings.SampleDistance = 0.7;
  settings.HalfwaySamples = true;
  settings.SliceStride = 2; // skipping slices: no halfway samples
  const Sampling s = SamplingFor(block->Scene, settings);
  EXPECT_EQ(s.PerSlice, 1);
  EXPECT_EQ(s.PerSample, 2);
}

// Perspective rays cross the slices at their own spacing, closest at the image's centre: each
// takes the samples its spacing needs. The block seen along z with a 60 degree view: the
// central rays cross 0.5 apart, the corners' about 0.6; at a distance of 0.52 the centre
// takes one sample per spacing and the corners two.
TEST(SampleDistance, PerspectiveRaysTakeTheSamplesTheirSpacingNeeds)
{
  const std::unique_ptr<UniformBlock> block = MakeUniformBlock();
  ASSERT_TRUE(block);
  const Camera cam =
    MakeCamera(glm::dvec3(4.5, 4.5, 2.25), { 0.0, 0.0, 1.0 }, 12.0, false, 33, 33, 60.0);
  RenderSettings settings;
  settings.SampleDistance = 0.52;
  Frame frame;
  ASSERT_TRUE(frame.Prepare(block->Scene, cam, settings));
  frame.ComputePixelUnits(0, cam.Height);
  EXPECT_GT(frame.LargestSpacing, 0.55);
  EXPECT_EQ(frame.SamplesPerSlice, 2);
  EXPECT_EQ(frame.PixelSamples[16 * 33 + 16], 1);
  EXPECT_EQ(frame.PixelSamples[0], 2);
  EXPECT_EQ(frame.PixelSamples[33 * 33 - 1], 2);
  // Each ray's unit distances are its own spacing over its N.
  EXPECT_NEAR(frame.PixelUnits[16 * 33 + 16], frame.View.SampleSpacing(16, 16) / 2.0, 1e-6);
  EXPECT_NEAR(frame.PixelUnits[0], frame.View.SampleSpacing(0, 0) / 2.0 / 2.0, 1e-6);
  // Both renderers take them so.
  ExpectMatchesPerRayWalk(block->Scene, cam, settings, "perspective, own samples");
  // With HalfwaySamples the central rays, whose slices meet the distance, take two as well.
  // The frame's N and the central and corner rays' at a distance, with HalfwaySamples.
  settings.HalfwaySamples = true;
  auto expectSamples = [&](double distance, int most, int centre, int corner, const char* what) {
    settings.SampleDistance = distance;
    ASSERT_TRUE(frame.Prepare(block->Scene, cam, settings));
    frame.ComputePixelUnits(0, cam.Height);
    EXPECT_EQ(frame.SamplesPerSlice, most) << what;
    EXPECT_EQ(frame.PixelSamples[16 * 33 + 16], centre) << what;
    EXPECT_EQ(frame.PixelSamples[0], corner) << what;
    ExpectMatchesPerRayWalk(block->Scene, cam, settings, what);
  };
  expectSamples(0.52, 2, 2, 2, "perspective, halfway samples");
  EXPECT_NEAR(frame.PixelUnits[16 * 33 + 16], frame.View.SampleSpacing(16, 16) / 2.0 / 2.0, 1e-6);
  // At 0.9 the central rays' slices lie 0.56 of it apart: one sample per slice; the corners'
  // 0.67: two.
  expectSamples(0.9, 2, 1, 2, "perspective, halfway samples at the rim");
  // At 0.3 the central rays take two samples by the distance and the corners three; halfway
  // samples change nothing.
  expectSamples(0.3, 3, 2, 3, "perspective, samples by the distance");
}

// Independent of the renderer's other paths: the block is 10 slices 0.5 apart along z. With
// N samples per spacing the first slice takes one sample and each of the other nine N, each
// for 0.5 / N: (4.5 + 0.5 / N) data units, at 0.2 opacity per 2 units.
TEST(SampleDistance, UniformBlockFollowsBeerLambert)
{
  const std::unique_ptr<UniformBlock> block = MakeUniformBlock();
  ASSERT_TRUE(block);
  for (int n : { 2, 3, 5 })
  {
    RenderSettings settings;
    settings.EarlyTermination = false;
    settings.SampleDistance = 0.5 / n;
    RGBAImage image;
    ObjectOrderRenderer renderer;
    ASSERT_TRUE(renderer.Render(block->Scene, UniformBlockCamera(), settings, image));
    const float expected = 1.0f - std::pow(0.8f, static_cast<float>((4.5 + 0.5 / n) / 2.0));
    EXPECT_NEAR(image.At(8, 8).a, expected, 1e-5f) << n << " samples per spacing";
    EXPECT_NEAR(image.At(8, 8).g, expected * 0.5f, 1e-5f) << n << " samples per spacing";
    // Every ray through the block takes all of them.
    EXPECT_EQ(renderer.Counters().Samples, std::uint64_t(1 + 9 * n) * CoveredPixels(image));
  }
}

// The object-order image equals the per-ray walk at the same samples, between slices and
// with strides: both projections, every principal axis, unshaded and shaded, with gradient
// opacity, early termination on and off, cropped and clipped, both interpolations.
TEST(ObjectOrderRenderer, MatchesPerRayWalkWithSampleDistance)
{
  const struct
  {
    ScalarType Type;
    bool Parallel, Shade, Terminate, Crop;
    Interpolation Interpolate = Interpolation::Linear;
    NearestVoxel Nearest = NearestVoxel::LowerCorner;
  } cases[] = {
    { ScalarType::UInt8, true, false, true, false }, { ScalarType::Int16, false, true, true, true },
    { ScalarType::Float32, true, true, false, false },
    { ScalarType::UInt16, false, false, false, true },
    { ScalarType::UInt8, true, true, false, false, Interpolation::Nearest },
    { ScalarType::Int16, false, false, true, false, Interpolation::Nearest, NearestVoxel::Closest }
  };
  int between = 0, strided = 0; // frames that sampled between slices, and with a stride
  for (const auto& k : cases)
  {
    const OwnedVolume vol = MakeVolume(k.Type, { 23, 19, 17 }, 5u, true);
    VolumeScene scene;
    ASSERT_TRUE(scene.SetVolume(vol.View, 4));
    TransferFunction tf = MakeTransferFunction(scene.Mapping(), 4u, k.Terminate);
    if (k.Shade)
    {
      tf.GradientOpacity.resize(256);
      for (int i = 0; i < 256; ++i)
        tf.GradientOpacity[i] = std::min(1.0f, 0.2f + i / 64.0f);
    }
    ASSERT_TRUE(scene.SetTransferFunction(tf));
    // N about 2, 3, 5; k 2 or 3; 1.2 with HalfwaySamples (the slices lie about 1 to 1.2
    // apart along the rays: one sample per slice without, two with)
    for (double distance : { 0.7, 0.4, 0.26, 3.0, 4.5, -1.2 })
      for (int axis = 0; axis < 3; ++axis)
      {
        RenderSettings settings;
        settings.SampleDistance = std::abs(distance);
        settings.HalfwaySamples = distance < 0.0;
        settings.Interpolate = k.Interpolate;
        settings.Nearest = k.Nearest;
        settings.EarlyTermination = k.Terminate;
        settings.Light.Shade = k.Shade;
        settings.Light.Lights.push_back(DirectionalLight{});
        if (k.Crop)
        {
          settings.Crop.On = true;
          settings.Crop.Planes = { 4.0, 17.5, 3.0, 12.0, 2.5, 11.0 };
          settings.Crop.Flags = 0x0002000; // the central region
        }
        settings.ClipPlanes.push_back(glm::dvec4(0.3, 1.0, 0.2, -4.0));
        glm::dvec3 from(0.4, -0.3, 0.35);
        from[axis] = axis == 1 ? -1.0 : 1.0;
        const Camera cam = MakeCamera(WorldCentre(vol.View), from, 45.0, k.Parallel, 41, 37);
        const std::string what = std::string(ScalarTypeName(k.Type)) +
          (k.Parallel ? " parallel" : " perspective") + " axis " + std::to_string(axis) +
          " distance " + std::to_string(distance) + (distance < 0.0 ? " halfway" : "");
        FrameCounters sampled;
        ExpectMatchesPerRayWalk(scene, cam, settings, what, 1e-5f, 20, &sampled);
        // More samples than one per slice with samples between slices, fewer with a stride.
        Frame frame;
        ASSERT_TRUE(frame.Prepare(scene, cam, settings));
        between += frame.SamplesPerSlice > 1;
        strided += frame.SlicesPerSample > 1;
        settings.SampleDistance = 0.0;
        settings.HalfwaySamples = false;
        ObjectOrderRenderer one;
        RGBAImage image;
        ASSERT_TRUE(one.Render(scene, cam, settings, image));
        const double ratio = double(sampled.Samples) / one.Counters().Samples;
        if (frame.SamplesPerSlice > 1)
          EXPECT_GT(ratio, 1.4) << what;
        else if (frame.SlicesPerSample > 1)
          EXPECT_LT(ratio, 0.75) << what;
      }
  }
  EXPECT_GE(between, 20);
  EXPECT_GE(strided, 10);
}

// A perspective frame whose oblique rays take two samples per spacing and whose central rays
// one: the runs of the central rays, lit or not, terminating or not, composite their slice
// samples alone (Between takes no samples between slices for a run of such rays), and the runs
// of both kinds (a row of 41 rays is one run) resample only the span of their rays of two, as
// the per-ray walk does.
TEST(SampleDistance, PerspectiveRunsOfOneSampleMatchThePerRayWalk)
{
  const OwnedVolume vol = MakeVolume(ScalarType::Int16, { 23, 19, 17 }, 5u, true);
  VolumeScene scene;
  ASSERT_TRUE(scene.SetVolume(vol.View, 4));
  for (bool lit : { false, true })
    for (bool terminate : { false, true })
    {
      TransferFunction tf = MakeTransferFunction(scene.Mapping(), 4u, terminate);
      ASSERT_TRUE(scene.SetTransferFunction(tf));
      for (int axis = 0; axis < 3; ++axis)
      {
        RenderSettings settings;
        settings.EarlyTermination = terminate;
        settings.Light.Shade = lit;
        settings.Light.Lights.push_back(DirectionalLight{});
        glm::dvec3 from(0.4, -0.3, 0.35);
        from[axis] = axis == 1 ? -1.0 : 1.0;
        const Camera cam = MakeCamera(WorldCentre(vol.View), from, 45.0, false, 41, 37);
        const std::string what = std::string(lit ? "lit" : "unlit") +
          (terminate ? " terminating" : "") + " axis " + std::to_string(axis);
        // A distance between the central ray's spacing and the most oblique ray's.
        Frame frame;
        settings.SampleDistance = 1.0;
        ASSERT_TRUE(frame.Prepare(scene, cam, settings));
        settings.SampleDistance =
          (frame.View.SampleSpacing(cam.Width / 2, cam.Height / 2) + frame.LargestSpacing) / 2.0;
        ASSERT_TRUE(frame.Prepare(scene, cam, settings));
        frame.ComputePixelUnits(0, cam.Height);
        ASSERT_EQ(frame.SamplesPerSlice, 2) << what;
        const auto ones = std::count(frame.PixelSamples.begin(), frame.PixelSamples.end(), 1);
        EXPECT_GT(ones, cam.Width * cam.Height / 4) << what;
        EXPECT_LT(ones, cam.Width * cam.Height) << what;
        // Rows of both kinds of ray.
        int mixed = 0;
        for (int t = 0; t < cam.Height; ++t)
        {
          const auto row = frame.PixelSamples.begin() + std::ptrdiff_t(t) * cam.Width;
          mixed += std::count(row, row + cam.Width, 1) % cam.Width != 0;
        }
        EXPECT_GT(mixed, 0) << what;
        ExpectMatchesPerRayWalk(scene, cam, settings, what);
      }
    }
}
