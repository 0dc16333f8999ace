// Maximum, minimum, additive and average intensity: the object-order renderer against the
// per-ray walk, against closed forms, and the maximum-intensity space leaping.
#include "EngineTestData.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace slicecast;
using namespace slicecast::testing;

namespace
{

const char* Name(BlendMode m)
{
  switch (m)
  {
    case BlendMode::Maximum: return "maximum";
    case BlendMode::Minimum: return "minimum";
    case BlendMode::Additive: return "additive";
    case BlendMode::Average: return "average";
    case BlendMode::Composite: break;
  }
  return "composite";
}

} // namespace

// Every mode, all six principal axes, both projections and interpolations, with and without
// early termination, a clipping plane and cropping now and then: the same image both ways,
// and not an empty one.
TEST(ObjectOrderRenderer, MatchesPerRayWalkInEveryBlendMode)
{
  const OwnedVolume vol = MakeVolume(ScalarType::Float32, { 23, 19, 17 }, 9u, true);
  VolumeScene scene;
  ASSERT_TRUE(scene.SetVolume(vol.View, 4));
  // Some opacity everywhere, so that the smallest samples (the empty corners) show too.
  TransferFunction tf = MakeTransferFunction(scene.Mapping(), 1u, false);
  for (float& a : tf.Opacity)
    a = std::min(1.0f, a + 0.05f);
  ASSERT_TRUE(scene.SetTransferFunction(tf));
  const ScalarMapping& m = scene.Mapping();
  int trial = 0;
  for (BlendMode mode :
    { BlendMode::Maximum, BlendMode::Minimum, BlendMode::Additive, BlendMode::Average })
    for (int axis = 0; axis < 3; ++axis)
      for (double sign : { -1.0, 1.0 })
      {
        ++trial;
        glm::dvec3 from(0.3, -0.2, 0.25);
        from[axis] = sign;
        const bool parallel = trial % 2 == 0;
        const Camera cam = MakeCamera(WorldCentre(vol.View), from, 45.0, parallel, 41, 37);
        RenderSettings settings;
        settings.Blend = mode;
        settings.Interpolate = trial % 5 == 3 ? Interpolation::Nearest : Interpolation::Linear;
        settings.EarlyTermination = trial % 3 != 1;
        settings.MidSlices = trial % 4 == 0; // ignored by these modes, both ways
        settings.AverageLo = m.Minimum + 0.3 * (m.Maximum - m.Minimum);
        if (trial % 7 == 2)
          settings.ClipPlanes.push_back(
            glm::dvec4(glm::normalize(glm::dvec3(1.0, 0.4, -0.2)), -WorldCentre(vol.View).x));
        if (trial % 7 == 4)
        {
          settings.Crop.On = true;
          settings.Crop.Planes = { 6.0, 15.0, 5.0, 12.0, 4.0, 11.0 };
          settings.Crop.Flags = 0x0002000; // the subvolume: region 13
        }
        ExpectMatchesPerRayWalk(scene, cam, settings,
          std::string(Name(mode)) + " trial " + std::to_string(trial), 1e-5f, 40);
      }
}

// Independent of the shared code: a volume whose value depends on z only, seen along z with
// a parallel camera, so that every ray takes the slice values f(k) for k = 0 .. 11 exactly:
// maximum and minimum classify max f and min f, additive sums corrected opacity times the
// scaled value, average the mean of opacity times the scaled value.
TEST(IntensityProjection, ColumnsGiveTheirClosedForms)
{
  const int n = 12;
  const float f[n] = { 10, 30, 80, 120, 200, 250, 180, 90, 60, 40, 20, 15 };
  std::vector<std::uint8_t> data(n * n * n);
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < n * n; ++i)
      data[k * n * n + i] = static_cast<std::uint8_t>(f[k]);
  Volume v;
  v.Scalars = data.data();
  v.Dimensions = { n, n, n };
  VolumeScene scene;
  ASSERT_TRUE(scene.SetVolume(v, 4));
  const ScalarMapping& m = scene.Mapping();
  TransferFunction tf;
  tf.Color.resize(m.TableSize);
  tf.Opacity.resize(m.TableSize);
  for (int e = 0; e < m.TableSize; ++e)
  {
    const float x = static_cast<float>(e) / (m.TableSize - 1);
    tf.Color[e] = glm::vec3(x, 1.0f - x, 0.5f);
    tf.Opacity[e] = 0.05f + 0.1f * x;
  }
  tf.UnitDistance = 2.0;
  ASSERT_TRUE(scene.SetTransferFunction(tf));
  const Camera cam = MakeCamera(glm::dvec3(5.5), { 0.0, 0.0, -1.0 }, 40.0, true, 15, 13);
  auto render = [&](BlendMode mode) {
    RenderSettings settings;
    settings.Blend = mode;
    settings.AverageLo = 25.0;
    settings.AverageHi = 190.0;
    RGBAImage image;
    ObjectOrderRenderer renderer;
    EXPECT_TRUE(renderer.Render(scene, cam, settings, image));
    return image.At(7, 6);
  };
  auto entry = [&](float value) { return m.IndexOf(value); };
  const float lo = 10.0f, hi = 250.0f; // the data range, over which the scalar is scaled
  const glm::vec4 max = render(BlendMode::Maximum), min = render(BlendMode::Minimum);
  const int eMax = entry(250.0f), eMin = entry(10.0f);
  EXPECT_NEAR(max.a, tf.Opacity[eMax], 1e-6f);
  EXPECT_NEAR(max.r, tf.Color[eMax].r * tf.Opacity[eMax], 1e-6f);
  EXPECT_NEAR(min.a, tf.Opacity[eMin], 1e-6f);
  EXPECT_NEAR(min.g, tf.Color[eMin].g * tf.Opacity[eMin], 1e-6f);
  double sum = 0.0, mean = 0.0;
  int counted = 0;
  for (int k = 0; k < n; ++k)
  {
    const double a = tf.Opacity[entry(f[k])];
    sum += (1.0 - std::pow(1.0 - a, 1.0 / 2.0)) * (f[k] - lo) / (hi - lo); // spacing 1, unit 2
    if (f[k] >= 25.0f && f[k] <= 190.0f)
    {
      mean += a * (f[k] - lo) / (hi - lo);
      ++counted;
    }
  }
  mean /= counted;
  const glm::vec4 add = render(BlendMode::Additive), avg = render(BlendMode::Average);
  EXPECT_NEAR(add.r, sum, 1e-5);
  EXPECT_EQ(add.a, 1.0f);
  EXPECT_NEAR(avg.g, mean, 1e-5);
  EXPECT_EQ(avg.a, 1.0f);
}

// Maximum intensity skips the nodes behind a bright wall that the walk meets first, and the
// image is the per-ray walk's all the same; minimum intensity likewise behind a dark wall.
TEST(ObjectOrderRenderer, MaximumIntensitySkipsWhatCannotShow)
{
  const int n = 40;
  for (BlendMode mode : { BlendMode::Maximum, BlendMode::Minimum })
  {
    const bool maximum = mode == BlendMode::Maximum;
    std::vector<std::uint8_t> data(n * n * n);
    std::mt19937 rng(5);
    for (int k = 0; k < n; ++k)
      for (int i = 0; i < n * n; ++i)
      {
        const int noise = static_cast<int>(rng() % 100);
        // A wall at the front (low k) brighter (darker) than all behind it.
        data[k * n * n + i] = static_cast<std::uint8_t>(k < 3 ? (maximum ? 250 : 5) : 60 + noise);
      }
    Volume v;
    v.Scalars = data.data();
    v.Dimensions = { n, n, n };
    VolumeScene scene;
    ASSERT_TRUE(scene.SetVolume(v, 4));
    // Some opacity everywhere, so that the walls' extremes show.
    TransferFunction tf = MakeTransferFunction(scene.Mapping(), 2u, false);
    for (float& a : tf.Opacity)
      a = std::min(1.0f, a + 0.05f);
    ASSERT_TRUE(scene.SetTransferFunction(tf));
    // Close enough that the volume fills the image, so that most tiles lie wholly inside it.
    const Camera cam = MakeCamera(glm::dvec3(19.5), { 0.1, 0.05, -1.0 }, 60.0, false, 96, 88);
    RenderSettings settings;
    settings.Blend = mode;
    // Without termination, which would close the rays whose extreme is transparent (the dark
    // wall's may be) and skip by the range tree instead.
    settings.EarlyTermination = false;
    FrameCounters c;
    ExpectMatchesPerRayWalk(scene, cam, settings, Name(mode), 1e-6f, 20, &c);
    // Of the 1000 leaves, those of the wall and the volume's rim, not most of the rest.
    EXPECT_GT(c.NodesSkippedIntensity, 0u) << Name(mode) << ": " << c.ToString();
    EXPECT_LT(c.LeavesRendered, 500u) << Name(mode) << ": " << c.ToString();
  }
}

// Maximum (minimum) intensity also skips nodes all of whose entries lie in a transparent
// start (end) of the table, whose rays would be transparent anyway: the same image as the
// per-ray walk, which skips nothing, with nodes skipped.
TEST(ObjectOrderRenderer, ExtremeIntensitySkipsTransparentEnds)
{
  for (BlendMode mode : { BlendMode::Maximum, BlendMode::Minimum })
  {
    // A blob in empty corners (value 0) for the maximum; for the minimum the same inverted, so
    // that the corners hold the largest value.
    OwnedVolume vol = MakeVolume(ScalarType::UInt16, { 30, 27, 24 }, 3u);
    // A block of the largest value, transparent, which must not be skipped: it is the maximum
    // of the rays through it, and makes them transparent.
    {
      auto* data = reinterpret_cast<std::uint16_t*>(vol.Bytes.data());
      for (int z = 8; z < 17; ++z)
        for (int y = 8; y < 17; ++y)
          for (int x = 8; x < 17; ++x)
            data[(z * 27 + y) * 30 + x] = 3000;
    }
    if (mode == BlendMode::Minimum)
    {
      auto* data = reinterpret_cast<std::uint16_t*>(vol.Bytes.data());
      for (std::size_t i = 0; i < vol.View.VoxelCount(); ++i)
        data[i] = static_cast<std::uint16_t>(3000 - data[i]);
    }
    VolumeScene scene;
    ASSERT_TRUE(scene.SetVolume(vol.View, 4));
    const int n = scene.Mapping().TableSize;
    // Transparent in the lowest and highest fifths of the table, the corners among them.
    TransferFunction tf = MakeTransferFunction(scene.Mapping(), 4u, false);
    for (int e = 0; e < n; ++e)
      tf.Opacity[e] = e < n / 5 || e > 4 * n / 5 ? 0.0f : 0.1f + 0.8f * e / n;
    ASSERT_TRUE(scene.SetTransferFunction(tf));
    for (bool parallel : { true, false })
    {
      RenderSettings settings;
      settings.Blend = mode;
      const Camera cam =
        MakeCamera(WorldCentre(vol.View), { 0.3, -0.6, 0.7 }, 60.0, parallel, 47, 43);
      FrameCounters c;
      ExpectMatchesPerRayWalk(scene, cam, settings, Name(mode), 1e-6f, 20, &c);
      EXPECT_GT(c.NodesSkippedEmpty, 0u) << Name(mode) << ": " << c.ToString();
    }
  }
}

// A ray whose maximum (minimum) has reached a transparent end of the table is closed, and the
// walk skips what lies behind the closed pixels: the same image as the per-ray walk, which
// takes every sample, with pixels terminated.
TEST(ObjectOrderRenderer, ExtremeIntensityClosesRaysAtATransparentEnd)
{
  for (BlendMode mode : { BlendMode::Maximum, BlendMode::Minimum })
  {
    // A blob in empty corners for the maximum; inverted for the minimum, so that the corners,
    // which every ray crosses, hold the largest value and the blob's middle the smallest.
    OwnedVolume vol = MakeVolume(ScalarType::Int16, { 28, 25, 22 }, 8u);
    if (mode == BlendMode::Minimum)
    {
      auto* data = reinterpret_cast<std::int16_t*>(vol.Bytes.data());
      for (std::size_t i = 0; i < vol.View.VoxelCount(); ++i)
        data[i] = static_cast<std::int16_t>(2900 - data[i]);
    }
    VolumeScene scene;
    ASSERT_TRUE(scene.SetVolume(vol.View, 4));
    const int n = scene.Mapping().TableSize;
    // Maximum: the top third transparent; minimum: the bottom third.
    TransferFunction tf = MakeTransferFunction(scene.Mapping(), 6u, false);
    for (int e = 0; e < n; ++e)
    {
      const bool hidden = mode == BlendMode::Maximum ? e > 2 * n / 3 : e < n / 3;
      tf.Opacity[e] = hidden ? 0.0f : 0.2f + 0.5f * e / n;
    }
    ASSERT_TRUE(scene.SetTransferFunction(tf));
    for (bool parallel : { true, false })
    {
      RenderSettings settings;
      settings.Blend = mode;
      const Camera cam =
        MakeCamera(WorldCentre(vol.View), { -0.4, 0.5, 0.6 }, 60.0, parallel, 45, 41);
      FrameCounters c;
      ExpectMatchesPerRayWalk(scene, cam, settings, Name(mode), 1e-6f, 20, &c);
      EXPECT_GT(c.PixelsTerminated, 0u) << Name(mode) << ": " << c.ToString();
    }
  }
}

// Cropping keeps the voxel slices that lie on either plane, [lo, hi], as the fixed-point
// mapper does: a volume whose value is ten times the index along one axis, cropped to
// [5, 17] along it and seen along it from either side, has a maximum of 170 and a minimum of
// 50 on every ray (before, the slice on the upper plane was dropped: 160).
TEST(IntensityProjection, CroppingKeepsTheSlicesOnBothPlanes)
{
  const int n = 24;
  for (int axis = 0; axis < 3; ++axis)
  {
    std::vector<std::uint8_t> data(n * n * n);
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
        {
          const int index[3] = { i, j, k };
          data[(k * n + j) * n + i] = static_cast<std::uint8_t>(10 * index[axis]);
        }
    Volume v;
    v.Scalars = data.data();
    v.Dimensions = { n, n, n };
    VolumeScene scene;
    ASSERT_TRUE(scene.SetVolume(v, 4));
    const ScalarMapping& m = scene.Mapping();
    TransferFunction tf;
    tf.Color.resize(m.TableSize);
    tf.Opacity.assign(m.TableSize, 1.0f);
    for (int e = 0; e < m.TableSize; ++e)
      tf.Color[e] = glm::vec3(static_cast<float>(e) / (m.TableSize - 1));
    ASSERT_TRUE(scene.SetTransferFunction(tf));
    for (double sign : { -1.0, 1.0 })
      for (Interpolation interpolation : { Interpolation::Nearest, Interpolation::Linear })
      {
        glm::dvec3 from(0.0);
        from[axis] = sign;
        const Camera cam = MakeCamera(glm::dvec3(0.5 * (n - 1)), from, 60.0, true, 15, 15);
        RenderSettings settings;
        settings.Interpolate = interpolation;
        settings.Crop.On = true;
        settings.Crop.Planes = { -1.0, n + 1.0, -1.0, n + 1.0, -1.0, n + 1.0 };
        settings.Crop.Planes[2 * axis] = 5.0;
        settings.Crop.Planes[2 * axis + 1] = 17.0;
        const std::string what = "axis " + std::to_string(axis) + (sign > 0 ? "+" : "-") +
          (interpolation == Interpolation::Nearest ? " nearest" : " linear");
        for (BlendMode mode : { BlendMode::Maximum, BlendMode::Minimum })
        {
          settings.Blend = mode;
          RGBAImage image;
          ObjectOrderRenderer renderer;
          ASSERT_TRUE(renderer.Render(scene, cam, settings, image)) << what;
          const float expected =
            static_cast<float>(m.IndexOf(mode == BlendMode::Maximum ? 170 : 50)) /
            (m.TableSize - 1);
          EXPECT_NEAR(image.At(7, 7).r, expected, 1e-6f) << what;
          RGBAImage perRay;
          ASSERT_TRUE(RenderPerRay(scene, cam, settings, perRay)) << what;
          EXPECT_NEAR(perRay.At(7, 7).r, expected, 1e-6f) << what;
        }
      }
  }
}
