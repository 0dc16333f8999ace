// Pre-integrated classification (RenderSettings::PreIntegrate): the segment integrals against
// sums worked by hand, the object-order image against the per-ray walk, and what it does to
// a steep transfer function against a fine reference.
#include "EngineTestData.h"
#include "Frame.h"
#include "ImageOrderRenderer.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace slicecast;
using namespace slicecast::testing;

namespace
{

// A table of 11 entries, transparent but for entry 5 (opacity 0.5, colour (1, 0.5, 0.25)) and
// entry 8 (opacity 0.2, colour (0, 0, 1)), unit distance 1.
TransferFunction TwoSpikes()
{
  TransferFunction tf;
  tf.Color.assign(11, glm::vec3(0.0f));
  tf.Opacity.assign(11, 0.0f);
  tf.Color[5] = glm::vec3(1.0f, 0.5f, 0.25f);
  tf.Opacity[5] = 0.5f;
  tf.Color[8] = glm::vec3(0.0f, 0.0f, 1.0f);
  tf.Opacity[8] = 0.2f;
  return tf;
}

// A shell: opacity `alpha` over scalars in (lo, hi) of the table's range, none elsewhere.
TransferFunction Shell(const ScalarMapping& mapping, double lo, double hi, float alpha)
{
  TransferFunction tf;
  const int n = mapping.TableSize;
  tf.Color.assign(n, glm::vec3(0.9f, 0.7f, 0.4f));
  tf.Opacity.assign(n, 0.0f);
  for (int i = 0; i < n; ++i)
  {
    const double x = double(i) / (n - 1);
    if (x > lo && x < hi)
      tf.Opacity[i] = alpha;
  }
  return tf;
}

} // namespace

// Each spike's log-transparency spreads over the two entries beside it (trapezoids), so a
// segment from entry 0 to entry 10 has the mean log(0.5) / 10 + log(0.8) / 10 and the
// extinction-weighted mean colour; either way round the same; a segment that reaches no
// spike's neighbourhood is transparent; a segment of one entry is that entry's sample.
TEST(PreIntegration, SegmentsIntegrateTheTableBetweenTheirEnds)
{
  ClassificationTable table;
  table.Build(TwoSpikes(), 2.0); // samples 2 unit distances apart
  SegmentIntegrals integrals;
  integrals.Build(table);
  const double l5 = std::log(0.5), l8 = std::log(0.8);
  EXPECT_NEAR(integrals.Log[10], l5 + l8, 1e-6);
  const double mean = (l5 + l8) / 10.0;
  const float alpha = static_cast<float>(1.0 - std::exp(mean * 2.0));
  const glm::dvec3 colour =
    (glm::dvec3(1.0, 0.5, 0.25) * l5 + glm::dvec3(0.0, 0.0, 1.0) * l8) / (l5 + l8);
  for (const auto& ends : { std::pair(0, 10), std::pair(10, 0) })
  {
    const glm::vec4 s = ClassifySegment<false>(table, integrals, ends.first, ends.second, 2.0f);
    EXPECT_NEAR(s.a, alpha, 2e-6f);
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(s[c], colour[c] * alpha, 2e-6f) << c;
    const glm::vec4 p = ClassifySegment<true>(table, integrals, ends.first, ends.second, 2.0f);
    EXPECT_NEAR(p.a, alpha, 2e-6f);
  }
  // Entries 0 to 3 are transparent and so is the trapezoid from 3 to 4 (both ends are).
  EXPECT_EQ(ClassifySegment<false>(table, integrals, 0, 4, 2.0f), glm::vec4(0.0f));
  // From 4 to 6: half of each trapezoid beside entry 5, the whole of log(0.5), over 2 entries.
  const float half = static_cast<float>(1.0 - std::exp(l5 / 2.0 * 2.0));
  EXPECT_NEAR(ClassifySegment<false>(table, integrals, 4, 6, 2.0f).a, half, 2e-6f);
  // One entry, or no sample before: the sample's own classification, bit for bit.
  for (int e : { 5, 8, 2 })
  {
    EXPECT_EQ(ClassifySegment<false>(table, integrals, e, e, 2.0f), table.Corrected[e]);
    EXPECT_EQ(ClassifySegment<false>(table, integrals, -1, e, 2.0f), table.Corrected[e]);
    EXPECT_EQ(ClassifySegment<true>(table, integrals, e, e, 0.7f), Classify<true>(table, e, 0.7f));
  }
}

// Where pre-integration applies: composite frames of one component that sample every slice.
TEST(PreIntegration, AppliesToCompositeFramesThatSampleEverySlice)
{
  const std::unique_ptr<UniformBlock> block = MakeUniformBlock();
  ASSERT_TRUE(block);
  const Camera cam = UniformBlockCamera();
  RenderSettings settings;
  settings.PreIntegrate = true;
  Frame frame;
  ASSERT_TRUE(frame.Prepare(block->Scene, cam, settings));
  EXPECT_TRUE(frame.PreIntegrated);
  EXPECT_TRUE(frame.BetweenSlices());
  EXPECT_EQ(frame.SamplesPerSlice, 1);
  settings.SampleDistance = 1.0; // every second slice (spacing 0.5)
  ASSERT_TRUE(frame.Prepare(block->Scene, cam, settings));
  EXPECT_FALSE(frame.PreIntegrated);
  EXPECT_EQ(frame.SlicesPerSample, 2);
  settings.SampleDistance = 0.0;
  settings.Blend = BlendMode::Maximum;
  ASSERT_TRUE(frame.Prepare(block->Scene, cam, settings));
  EXPECT_FALSE(frame.PreIntegrated);
}

// The object-order image is the per-ray walk's, pre-integrated: all six principal axes, both
// projections and interpolations, one to three samples per slice spacing, lit and not, with
// and without early termination, and the eye inside the volume.
TEST(PreIntegration, ObjectOrderMatchesPerRayWalk)
{
  const OwnedVolume vol = MakeVolume(ScalarType::Int16, { 23, 19, 17 }, 9u);
  VolumeScene scene;
  ASSERT_TRUE(scene.SetVolume(vol.View, 4));
  ASSERT_TRUE(scene.SetTransferFunction(MakeTransferFunction(scene.Mapping(), 1u, true)));
  int trial = 0;
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : { -1.0, 1.0 })
      for (bool parallel : { true, false })
      {
        ++trial;
        glm::dvec3 from(0.3, -0.2, 0.25);
        from[axis] = sign;
        const Camera cam = MakeCamera(WorldCentre(vol.View), from, 45.0, parallel, 41, 37);
        RenderSettings settings;
        settings.PreIntegrate = true;
        settings.SampleDistance = trial % 3 == 0 ? 0.0 : trial % 3 == 1 ? 0.6 : 0.4;
        settings.Interpolate = trial % 5 == 3 ? Interpolation::Nearest : Interpolation::Linear;
        settings.EarlyTermination = trial % 4 != 2;
        if (trial % 2 == 1)
        {
          settings.Light.Shade = true;
          settings.Light.ToEye = from;
          DirectionalLight head;
          head.Direction = from;
          settings.Light.Lights.push_back(head);
        }
        const RGBAImage image =
          ExpectMatchesPerRayWalk(scene, cam, settings, "trial " + std::to_string(trial));
        // Pre-integration changes the image (the table has steps that segments smooth).
        RenderSettings pointwise = settings;
        pointwise.PreIntegrate = false;
        ObjectOrderRenderer renderer;
        RGBAImage plain;
        ASSERT_TRUE(renderer.Render(scene, cam, pointwise, plain));
        EXPECT_GT(MaxDifference(image, plain), 0.01f) << "trial " << trial;
      }
  RenderSettings settings;
  settings.PreIntegrate = true;
  const Camera inside =
    MakeCamera(WorldCentre(vol.View), { 1.0, 0.2, 0.1 }, 3.0, false, 35, 31, 60.0);
  ExpectMatchesPerRayWalk(scene, inside, settings, "eye inside");
}

// NaN scalars: a segment that ends on one adds nothing, the next is its far sample alone.
TEST(PreIntegration, ObjectOrderMatchesPerRayWalkWithNaN)
{
  const OwnedVolume vol = MakeVolume(ScalarType::Float32, { 23, 19, 17 }, 5u, true);
  VolumeScene scene;
  ASSERT_TRUE(scene.SetVolume(vol.View, 4));
  ASSERT_TRUE(scene.SetTransferFunction(MakeTransferFunction(scene.Mapping(), 2u, false)));
  RenderSettings settings;
  settings.PreIntegrate = true;
  for (bool parallel : { true, false })
    ExpectMatchesPerRayWalk(scene,
      MakeCamera(WorldCentre(vol.View), { 0.4, 1.0, -0.3 }, 45.0, parallel, 41, 37), settings,
      parallel ? "NaN parallel" : "NaN perspective");
}

// A thin translucent shell of a smooth volume seen obliquely: one sample per slice misses the
// shell where the ray's scalar crosses it between two slices; pre-integrated, the segment
// finds it. At one sample per slice and at a SampleDistance of 1 the image comes closer to a
// fine reference than the same samples classified at their points.
TEST(PreIntegration, SteepShellComesCloserToTheReference)
{
  const OwnedVolume vol = MakeSmoothVolume({ 48, 44, 40 });
  VolumeScene scene;
  ASSERT_TRUE(scene.SetVolume(vol.View, 4));
  ASSERT_TRUE(scene.SetTransferFunction(Shell(scene.Mapping(), 0.40, 0.43, 0.5f)));
  for (bool parallel : { true, false })
    for (const glm::dvec3& from : { glm::dvec3(1.0, 1.0, 0.3), glm::dvec3(-0.2, 1.0, -1.0) })
    {
      const Camera cam = MakeCamera(WorldCentre(vol.View), from, 80.0, parallel, 64, 60);
      RGBAImage reference;
      ASSERT_TRUE(RenderReference(scene, cam, reference, 0.05));
      EXPECT_GT(CoveredPixels(reference), cam.Width * cam.Height / 10);
      for (double distance : { 0.0, 1.0 })
      {
        RenderSettings settings;
        settings.SampleDistance = distance;
        ObjectOrderRenderer renderer;
        RGBAImage plain, segments;
        ASSERT_TRUE(renderer.Render(scene, cam, settings, plain));
        settings.PreIntegrate = true;
        ASSERT_TRUE(renderer.Render(scene, cam, settings, segments));
        const double plainDb = PSNR(reference, plain), segmentsDb = PSNR(reference, segments);
        EXPECT_GT(segmentsDb, plainDb + 10.0)
          << (parallel ? "parallel" : "perspective") << " distance " << distance << ": " << plainDb
          << " dB at points, " << segmentsDb << " dB pre-integrated";
      }
    }
}
