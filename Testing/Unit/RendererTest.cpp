// The object-order renderer against the per-ray walk over the same sample points.
#include "EngineTestData.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

using namespace slicecast;
using namespace slicecast::testing;

namespace
{

struct Case
{
  ScalarType Type;
  bool Parallel;
  bool Terminate;
  Interpolation Interp;
};

} // namespace

// All six principal-axis cases, parallel and perspective, with and without early
// termination, both interpolations, several scalar types.
TEST(ObjectOrderRenderer, MatchesPerRayWalkForAllPrincipalAxes)
{
  const Case cases[] = { { ScalarType::UInt8, true, true, Interpolation::Linear },
    { ScalarType::Int16, false, true, Interpolation::Linear },
    { ScalarType::Float32, true, false, Interpolation::Nearest },
    { ScalarType::UInt16, false, false, Interpolation::Linear },
    { ScalarType::Float64, false, true, Interpolation::Nearest },
    { ScalarType::Int8, true, true, Interpolation::Linear } };
  for (const Case& k : cases)
  {
    const OwnedVolume vol = MakeVolume(k.Type, { 23, 19, 17 }, 9u);
    VolumeScene scene;
    ASSERT_TRUE(scene.SetVolume(vol.View, 4));
    ASSERT_TRUE(scene.SetTransferFunction(MakeTransferFunction(scene.Mapping(), 1u, k.Terminate)));
    RenderSettings settings;
    settings.EarlyTermination = k.Terminate;
    settings.Interpolate = k.Interp;
    for (int axis = 0; axis < 3; ++axis)
      for (double sign : { -1.0, 1.0 })
      {
        glm::dvec3 from(0.3, -0.2, 0.25);
        from[axis] = sign;
        const Camera cam = MakeCamera(WorldCentre(vol.View), from, 45.0, k.Parallel, 41, 37);
        ExpectMatchesPerRayWalk(scene, cam, settings,
          std::string(ScalarTypeName(k.Type)) + (k.Parallel ? " parallel" : " perspective") +
            " axis " + std::to_string(axis) + (sign > 0 ? "+" : "-"));
      }
  }
}

// Random cameras, near and far, with a leaf size of 2 and 8 as well.
TEST(ObjectOrderRenderer, MatchesPerRayWalkForRandomCameras)
{
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  const OwnedVolume vol = MakeVolume(ScalarType::UInt8, { 26, 21, 18 }, 4u);
  for (int leaf : { 2, 4, 8 })
  {
    VolumeScene scene;
    ASSERT_TRUE(scene.SetVolume(vol.View, leaf));
    ASSERT_TRUE(scene.SetTransferFunction(MakeTransferFunction(scene.Mapping(), 3u, leaf != 4)));
    for (int trial = 0; trial < 8; ++trial)
    {
      RenderSettings settings;
      settings.EarlyTermination = trial % 3 != 0;
      settings.Interpolate = trial % 4 == 1 ? Interpolation::Nearest : Interpolation::Linear;
      settings.Nearest = trial % 8 == 5 ? NearestVoxel::Closest : NearestVoxel::LowerCorner;
      if (trial % 8 == 5)
        settings.Interpolate = Interpolation::Nearest;
      const bool parallel = trial % 2 == 0;
      const double distance = std::uniform_real_distribution<double>(28.0, 90.0)(rng);
      const Camera cam =
        MakeCamera(WorldCentre(vol.View), { d(rng), d(rng), d(rng) }, distance, parallel, 33, 40);
      ExpectMatchesPerRayWalk(
        scene, cam, settings, "leaf " + std::to_string(leaf) + " trial " + std::to_string(trial));
    }
  }
}

// With samples halfway between slices too: all six principal axes, both projections, early
// termination on and off, and the eye inside the volume.
TEST(ObjectOrderRenderer, MatchesPerRayWalkWithMidSlices)
{
  const Case cases[] = { { ScalarType::UInt8, true, true, Interpolation::Linear },
    { ScalarType::Int16, false, true, Interpolation::Linear },
    { ScalarType::Float32, false, false, Interpolation::Nearest },
    { ScalarType::UInt16, true, false, Interpolation::Linear } };
  for (const Case& k : cases)
  {
    const OwnedVolume vol = MakeVolume(k.Type, { 23, 19, 17 }, 9u, true);
    VolumeScene scene;
    ASSERT_TRUE(scene.SetVolume(vol.View, 4));
    ASSERT_TRUE(scene.SetTransferFunction(MakeTransferFunction(scene.Mapping(), 1u, k.Terminate)));
    RenderSettings settings;
    settings.EarlyTermination = k.Terminate;
    settings.Interpolate = k.Interp;
    settings.MidSlices = true;
    for (int axis = 0; axis < 3; ++axis)
      for (double sign : { -1.0, 1.0 })
      {
        glm::dvec3 from(0.3, -0.2, 0.25);
        from[axis] = sign;
        const Camera cam = MakeCamera(WorldCentre(vol.View), from, 45.0, k.Parallel, 41, 37);
        ExpectMatchesPerRayWalk(scene, cam, settings,
          std::string("mid slices ") + ScalarTypeName(k.Type) +
            (k.Parallel ? " parallel" : " perspective") + " axis " + std::to_string(axis) +
            (sign > 0 ? "+" : "-"));
      }
    const Camera inside =
      MakeCamera(WorldCentre(vol.View), { 1.0, 0.2, 0.1 }, 3.0, false, 35, 31, 60.0);
    ExpectMatchesPerRayWalk(
      scene, inside, settings, std::string("mid slices, eye inside, ") + ScalarTypeName(k.Type));
  }
}

// The eye inside the volume: only what lies beyond the near plane is drawn, both ways alike.
TEST(ObjectOrderRenderer, MatchesPerRayWalkWithTheEyeInside)
{
  const std::unique_ptr<TestScene> t =
    MakeScene(ScalarType::Int16, { 30, 28, 26 }, 8u, 4, 2u, false);
  ASSERT_TRUE(t);
  const OwnedVolume& vol = t->Data;
  const VolumeScene& scene = t->Scene;
  for (const glm::dvec3& from :
    { glm::dvec3(1, 0.2, 0.1), glm::dvec3(-0.3, 1, 0.2), glm::dvec3(0.1, 0.3, -1) })
  {
    // The eye 3 units from the centre: well inside the volume.
    const Camera cam = MakeCamera(WorldCentre(vol.View), from, 3.0, false, 35, 31, 60.0);
    RenderSettings settings;
    ExpectMatchesPerRayWalk(scene, cam, settings, "eye inside");
  }
}

// The accelerators do their work: empty nodes are skipped, opaque footprints cut off
// subtrees, and early termination takes fewer samples than none.
TEST(ObjectOrderRenderer, CountersShowSkippingAndTermination)
{
  const std::unique_ptr<TestScene> t =
    MakeScene(ScalarType::UInt8, { 40, 40, 40 }, 6u, 4, 5u, true);
  ASSERT_TRUE(t);
  const OwnedVolume& vol = t->Data;
  const VolumeScene& scene = t->Scene;
  const Camera cam = MakeCamera(WorldCentre(vol.View), { 0.2, 1.0, 0.3 }, 80.0, true, 64, 64);
  RenderSettings on, off;
  off.EarlyTermination = false;
  FrameCounters withTermination, without;
  ExpectMatchesPerRayWalk(scene, cam, on, "termination on", 1e-5f, 20, &withTermination);
  ExpectMatchesPerRayWalk(scene, cam, off, "termination off", 1e-5f, 20, &without);
  EXPECT_GT(withTermination.NodesSkippedEmpty, 0u);
  EXPECT_GT(withTermination.NodesSkippedOpaque, 0u);
  EXPECT_GT(withTermination.PixelsTerminated, 0u);
  EXPECT_GT(withTermination.RangeQueries, 0u);
  EXPECT_LT(withTermination.Samples, without.Samples / 2);
  EXPECT_EQ(without.PixelsTerminated, 0u);
}

// Independent of the shared sampling code: a constant, uniformly translucent block seen
// along an axis gives alpha = 1 - (1 - a)^(length / unit distance) through its slices.
TEST(ObjectOrderRenderer, UniformBlockFollowsBeerLambert)
{
  const std::unique_ptr<UniformBlock> block = MakeUniformBlock(); // slices 0.5 apart along z
  ASSERT_TRUE(block);
  const VolumeScene& scene = block->Scene;
  ASSERT_EQ(scene.Mapping().TableSize, 1);
  const Camera cam =
    MakeCamera(glm::dvec3(4.5, 4.5, 2.25), { 0.0, 0.0, 1.0 }, 30.0, true, 16, 16, 20.0);
  RGBAImage image;
  ObjectOrderRenderer renderer;
  RenderSettings settings;
  settings.EarlyTermination = false;
  ASSERT_TRUE(renderer.Render(scene, cam, settings, image));
  // 10 slices 0.5 apart: 10 samples of spacing 0.5 = 5 data units = 2.5 unit distances.
  const float expected = 1.0f - std::pow(0.8f, 2.5f);
  const glm::vec4 centre = image.At(8, 8);
  EXPECT_NEAR(centre.a, expected, 1e-5f);
  EXPECT_NEAR(centre.r, expected * 1.0f, 1e-5f);
  EXPECT_NEAR(centre.g, expected * 0.5f, 1e-5f);
  EXPECT_EQ(renderer.Counters().PixelsTerminated, 0u);
}

// Volumes too thin to interpolate, and scenes without a transfer function, are refused.
TEST(VolumeScene, RefusesVolumesItCannotRender)
{
  std::vector<std::uint8_t> data(10 * 10, 1);
  Volume v;
  v.Scalars = data.data();
  v.Dimensions = { 10, 10, 1 };
  VolumeScene scene;
  std::string why;
  EXPECT_FALSE(scene.SetVolume(v, 4, &why));
  EXPECT_NE(why.find("2 voxels"), std::string::npos);
  v.Dimensions = { 10, 5, 2 };
  EXPECT_TRUE(scene.SetVolume(v, 4, &why));
  EXPECT_FALSE(scene.IsReady());
  EXPECT_FALSE(scene.SetVolume(v, 3, &why));
  RGBAImage image;
  ObjectOrderRenderer renderer;
  EXPECT_FALSE(renderer.Render(scene, Camera{}, RenderSettings{}, image));
}

// The image does not depend on the thread count: bands of rows change which thread takes a
// pixel's samples, never the samples or their order.
TEST(ObjectOrderRenderer, ImageIsBitIdenticalForOneTwoAndThreeThreads)
{
  const std::unique_ptr<TestScene> t =
    MakeScene(ScalarType::Int16, { 36, 31, 29 }, 21u, 4, 4u, true);
  ASSERT_TRUE(t);
  const OwnedVolume& vol = t->Data;
  const VolumeScene& scene = t->Scene;
  for (bool parallel : { true, false })
    for (bool mid : { false, true })
    {
      const Camera cam =
        MakeCamera(WorldCentre(vol.View), { 0.4, -1.0, 0.3 }, 70.0, parallel, 97, 203);
      RGBAImage images[3];
      FrameCounters counters[3];
      for (int threads = 1; threads <= 3; ++threads)
      {
        RenderSettings settings;
        settings.Threads = threads;
        settings.MidSlices = mid;
        ObjectOrderRenderer renderer;
        ASSERT_TRUE(renderer.Render(scene, cam, settings, images[threads - 1]));
        counters[threads - 1] = renderer.Counters();
      }
      EXPECT_GT(CoveredPixels(images[0]), cam.Width * cam.Height / 10);
      EXPECT_GT(counters[0].PixelsTerminated, 0u);
      for (int i = 1; i < 3; ++i)
      {
        ASSERT_EQ(images[i].Pixels.size(), images[0].Pixels.size());
        EXPECT_EQ(0,
          std::memcmp(images[i].Pixels.data(), images[0].Pixels.data(),
            images[0].Pixels.size() * sizeof(glm::vec4)))
          << (i + 1) << " threads, " << (parallel ? "parallel" : "perspective")
          << (mid ? ", mid slices" : "");
        EXPECT_EQ(counters[i].Samples, counters[0].Samples);
        EXPECT_EQ(counters[i].PixelsTerminated, counters[0].PixelsTerminated);
      }
      // And still the per-ray walk's image.
      RGBAImage perRay;
      RenderSettings reference;
      reference.MidSlices = mid;
      ASSERT_TRUE(RenderPerRay(scene, cam, reference, perRay));
      EXPECT_LE(MaxDifference(images[2], perRay), 1e-5f);
    }
}

// A renderer keeps working when its thread count changes between frames.
TEST(ObjectOrderRenderer, ThreadCountCanChangeBetweenFrames)
{
  const std::unique_ptr<TestScene> t =
    MakeScene(ScalarType::UInt8, { 20, 20, 20 }, 2u, 4, 1u, false);
  ASSERT_TRUE(t);
  const OwnedVolume& vol = t->Data;
  const VolumeScene& scene = t->Scene;
  const Camera cam = MakeCamera(WorldCentre(vol.View), { 1.0, 0.2, 0.1 }, 50.0, false, 64, 96);
  ObjectOrderRenderer renderer;
  RGBAImage first, image;
  RenderSettings settings;
  ASSERT_TRUE(renderer.Render(scene, cam, settings, first));
  for (int threads : { 3, 1, 2, 4, 2 })
  {
    settings.Threads = threads;
    ASSERT_TRUE(renderer.Render(scene, cam, settings, image));
    EXPECT_EQ(MaxDifference(first, image), 0.0f) << threads << " threads";
  }
}

// Clipping planes: the object-order image is the per-ray walk's over the points the planes
// keep, for every principal axis, both projections, with and without MidSlices; nodes wholly
// outside a plane are skipped.
TEST(ObjectOrderRenderer, MatchesPerRayWalkWithClippingPlanes)
{
  const OwnedVolume vol = MakeVolume(ScalarType::Int16, { 27, 23, 21 }, 4u);
  VolumeScene scene;
  ASSERT_TRUE(scene.SetVolume(vol.View, 2));
  ASSERT_TRUE(scene.SetTransferFunction(MakeTransferFunction(scene.Mapping(), 6u, false)));
  const glm::dvec3 centre = WorldCentre(vol.View);
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  for (int trial = 0; trial < 12; ++trial)
  {
    RenderSettings settings;
    settings.MidSlices = trial % 3 == 2;
    settings.EarlyTermination = trial % 2 == 0;
    const int planes = 1 + trial % 3;
    for (int k = 0; k < planes; ++k)
    {
      const glm::dvec3 n = glm::normalize(glm::dvec3(d(rng), d(rng), d(rng)));
      // Through a point 1 to 5 units from the centre, on the side the plane clips.
      const glm::dvec3 through = centre - (3.0 + 2.0 * d(rng)) * n;
      settings.ClipPlanes.push_back(glm::dvec4(n, -glm::dot(n, through)));
    }
    glm::dvec3 from(d(rng), d(rng), d(rng));
    from[trial % 3] = trial % 2 ? 1.0 : -1.0;
    const Camera cam = MakeCamera(centre, from, 50.0, trial % 4 < 2, 43, 39);
    FrameCounters counters;
    ExpectMatchesPerRayWalk(
      scene, cam, settings, "clipping, trial " + std::to_string(trial), 1e-5f, 20, &counters);
    EXPECT_GT(counters.NodesClipped, 0u) << "trial " << trial;
  }
}

// Independent of the reference: a plane through the centre, seen edge-on from the front,
// blanks the half of the image it clips and leaves the other half as it was.
TEST(ObjectOrderRenderer, ClippingPlaneKeepsOneHalf)
{
  const std::unique_ptr<TestScene> t =
    MakeScene(ScalarType::UInt8, { 32, 30, 28 }, 3u, 4, 2u, false);
  ASSERT_TRUE(t);
  const glm::dvec3 centre = WorldCentre(t->Data.View);
  // Parallel view down -z; world x grows with the image's s.
  const Camera cam = MakeCamera(centre, { 0.0, 0.0, 1.0 }, 60.0, true, 64, 64);
  RGBAImage whole, clipped;
  ObjectOrderRenderer renderer;
  RenderSettings settings;
  ASSERT_TRUE(renderer.Render(t->Scene, cam, settings, whole));
  settings.ClipPlanes = { glm::dvec4(1.0, 0.0, 0.0, -centre.x) }; // keep x >= centre
  ASSERT_TRUE(renderer.Render(t->Scene, cam, settings, clipped));
  int kept = 0, blanked = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
    {
      if (x == 31 || x == 32)
        continue; // the plane's own column
      const glm::vec4 &a = whole.At(x, y), &b = clipped.At(x, y);
      const bool keptSide = (x < 32) == (cam.WorldToClip[0][0] < 0.0);
      if (keptSide)
      {
        EXPECT_EQ(a, b) << x << "," << y;
        kept += a.a > 0.0f;
      }
      else
      {
        EXPECT_EQ(b.a, 0.0f) << x << "," << y;
        blanked += a.a > 0.0f;
      }
    }
  EXPECT_GT(kept, 300);
  EXPECT_GT(blanked, 300); // the clipped half did have something to clip
}

// Cropping: the object-order image is the per-ray walk's over the points in drawn regions,
// for VTK's five named flag sets and random ones, every principal axis, both projections,
// with and without MidSlices and a clipping plane; nodes wholly in hidden regions are skipped.
TEST(ObjectOrderRenderer, MatchesPerRayWalkWithCropping)
{
  const OwnedVolume vol = MakeVolume(ScalarType::UInt8, { 26, 24, 22 }, 5u);
  VolumeScene scene;
  ASSERT_TRUE(scene.SetVolume(vol.View, 2));
  ASSERT_TRUE(scene.SetTransferFunction(MakeTransferFunction(scene.Mapping(), 3u, false)));
  const glm::dvec3 centre = WorldCentre(vol.View);
  // VTK_CROP_SUBVOLUME, _FENCE, _INVERTED_FENCE, _CROSS, _INVERTED_CROSS, then random sets.
  std::vector<int> flags = { 0x0002000, 0x2ebfeba, 0x5140145, 0x0417410, 0x7be8bef };
  std::mt19937 rng(8);
  for (int i = 0; i < 4; ++i)
    flags.push_back(static_cast<int>(rng() & 0x7ffffff));
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  for (std::size_t f = 0; f < flags.size(); ++f)
    for (int view = 0; view < 3; ++view)
    {
      RenderSettings settings;
      settings.Crop.On = true;
      settings.Crop.Flags = flags[f];
      // Planes inside the volume, one of them on a voxel plane.
      settings.Crop.Planes = { 7.3, 17.0, 6.0, 15.6, 5.5, 14.2 };
      settings.MidSlices = view == 2;
      settings.EarlyTermination = f % 2 == 0;
      if (f == 3)
        settings.ClipPlanes = { glm::dvec4(glm::normalize(glm::dvec3(1.0, 0.3, -0.2)), 0.0) };
      if (f == 3)
        settings.ClipPlanes[0].w =
          -glm::dot(glm::dvec3(settings.ClipPlanes[0]), centre - glm::dvec3(4.0, 0.0, 0.0));
      glm::dvec3 from(d(rng), d(rng), d(rng));
      from[view] = f % 2 ? 1.0 : -1.0;
      const Camera cam = MakeCamera(centre, from, 50.0, (f + view) % 2 == 0, 45, 41);
      const std::string what =
        "cropping flags " + std::to_string(flags[f]) + ", view " + std::to_string(view);
      RGBAImage objectOrder, perRay;
      ObjectOrderRenderer renderer;
      ASSERT_TRUE(renderer.Render(scene, cam, settings, objectOrder)) << what;
      ASSERT_TRUE(RenderPerRay(scene, cam, settings, perRay)) << what;
      EXPECT_LE(MaxDifference(objectOrder, perRay), 1e-5f) << what;
      EXPECT_GT(CoveredPixels(perRay), 40) << what;
      if (f < 5)
        EXPECT_GT(renderer.Counters().NodesClipped, 0u) << what;
    }
}

// Cropping with every region drawn is no cropping, and with none draws nothing.
TEST(ObjectOrderRenderer, CroppingAllOrNothing)
{
  const std::unique_ptr<TestScene> t =
    MakeScene(ScalarType::Int16, { 24, 22, 20 }, 9u, 4, 4u, false);
  ASSERT_TRUE(t);
  for (bool parallel : { true, false })
  {
    const Camera cam =
      MakeCamera(WorldCentre(t->Data.View), { 0.3, -1.0, 0.4 }, 50.0, parallel, 40, 40);
    RenderSettings settings;
    RGBAImage plain, all, none;
    ObjectOrderRenderer renderer;
    ASSERT_TRUE(renderer.Render(t->Scene, cam, settings, plain));
    settings.Crop.On = true;
    settings.Crop.Planes = { 5.0, 12.5, 4.2, 15.0, 6.0, 9.0 };
    settings.Crop.Flags = 0x7ffffff;
    ASSERT_TRUE(renderer.Render(t->Scene, cam, settings, all));
    settings.Crop.Flags = 0;
    ASSERT_TRUE(renderer.Render(t->Scene, cam, settings, none));
    EXPECT_GT(CoveredPixels(plain), 200);
    EXPECT_EQ(MaxDifference(plain, all), 0.0f);
    EXPECT_EQ(CoveredPixels(none), 0);
    EXPECT_GT(renderer.Counters().NodesClipped, 0u);
  }
}

// Opaque geometry: with a depth limit per pixel (here a tilted surface cutting through the
// volume, and a hole where nothing is), the object-order image is the per-ray walk's, for
// every principal axis, both projections, with and without early termination and MidSlices.
TEST(ObjectOrderRenderer, MatchesPerRayWalkWithDepthLimits)
{
  const OwnedVolume vol = MakeVolume(ScalarType::UInt16, { 25, 23, 21 }, 12u);
  VolumeScene scene;
  ASSERT_TRUE(scene.SetVolume(vol.View, 4));
  ASSERT_TRUE(scene.SetTransferFunction(MakeTransferFunction(scene.Mapping(), 7u, false)));
  const glm::dvec3 centre = WorldCentre(vol.View);
  const int w = 47, h = 43;
  for (int view = 0; view < 12; ++view)
  {
    glm::dvec3 from(0.3, -0.25, 0.2);
    from[view % 3] = view % 2 ? 1.0 : -1.0;
    const bool parallel = view % 4 < 2;
    const Camera cam = MakeCamera(centre, from, 50.0, parallel, w, h);
    // The depth of the volume's centre, and a surface tilted about it.
    const glm::dvec4 c = cam.WorldToClip * glm::dvec4(centre, 1.0);
    const double zc = c.z / c.w;
    std::vector<float> limits(std::size_t(w) * h);
    for (int t = 0; t < h; ++t)
      for (int s = 0; s < w; ++s)
        limits[std::size_t(t) * w + s] = (s > 30 && t > 25)
          ? 1.0f
          : static_cast<float>(zc + 0.01 * (s - w / 2) * (parallel ? 1.0 : 0.1));
    RenderSettings settings;
    settings.DepthLimits = limits.data();
    settings.EarlyTermination = view % 3 != 0;
    settings.MidSlices = view % 5 == 1;
    FrameCounters counters;
    ExpectMatchesPerRayWalk(
      scene, cam, settings, "depth limits, view " + std::to_string(view), 1e-5f, 20, &counters);
    EXPECT_GT(counters.PixelsAtGeometry, 50u) << "view " << view;
  }
}

// Geometry at the near plane hides the volume; at the far plane it changes nothing.
TEST(ObjectOrderRenderer, DepthLimitsAtNearAndFar)
{
  const std::unique_ptr<TestScene> t =
    MakeScene(ScalarType::UInt8, { 24, 22, 20 }, 5u, 4, 3u, false);
  ASSERT_TRUE(t);
  for (bool parallel : { true, false })
  {
    const Camera cam =
      MakeCamera(WorldCentre(t->Data.View), { 0.4, 0.9, -0.3 }, 50.0, parallel, 36, 34);
    RenderSettings settings;
    RGBAImage plain, far, near;
    ObjectOrderRenderer renderer;
    ASSERT_TRUE(renderer.Render(t->Scene, cam, settings, plain));
    std::vector<float> limits(36 * 34, 1.0f);
    settings.DepthLimits = limits.data();
    ASSERT_TRUE(renderer.Render(t->Scene, cam, settings, far));
    std::fill(limits.begin(), limits.end(), -1.0f);
    ASSERT_TRUE(renderer.Render(t->Scene, cam, settings, near));
    EXPECT_GT(CoveredPixels(plain), 100);
    EXPECT_EQ(MaxDifference(plain, far), 0.0f);
    EXPECT_EQ(CoveredPixels(near), 0);
  }
}
