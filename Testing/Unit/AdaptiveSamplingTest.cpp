// Adaptive sampling (RenderSettings::AdaptiveSamples): the flat ranges of a transfer function
// against a scan of every entry, the octree's flat nodes against their leaves, the
// object-order image against the per-ray walk, which decides leaf by leaf, and what leaving
// out the samples between slices in flat leaves saves and costs.
#include "EngineTestData.h"
#include "Frame.h"
#include "MinMaxOctree.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

using namespace slicecast;
using namespace slicecast::testing;

namespace
{

// A transfer function over `mapping` with plateaus (constant opacity and colour) between steep
// ramps: transparent up to 0.2 of the range, a ramp to 0.3, a plateau of opacity `low` to 0.55,
// a ramp to 0.65, a plateau of `high`, its colour drifting slowly.
TransferFunction PlateauFunction(const ScalarMapping& mapping, float low, float high)
{
  TransferFunction tf;
  const int n = mapping.TableSize;
  tf.Color.resize(n);
  tf.Opacity.resize(n);
  for (int i = 0; i < n; ++i)
  {
    const float x = n > 1 ? float(i) / float(n - 1) : 0.0f;
    float a = 0.0f;
    if (x >= 0.2f && x < 0.3f)
      a = low * (x - 0.2f) / 0.1f;
    else if (x >= 0.3f && x < 0.55f)
      a = low;
    else if (x >= 0.55f && x < 0.65f)
      a = low + (high - low) * (x - 0.55f) / 0.1f;
    else if (x >= 0.65f)
      a = high;
    tf.Opacity[i] = a;
    tf.Color[i] = x < 0.55f ? glm::vec3(0.9f, 0.6f, 0.4f) : glm::vec3(1.0f, 0.95f - 0.1f * x, 0.8f);
  }
  tf.UnitDistance = 1.0;
  return tf;
}

// Whether every quantity FlatRangeTable compares varies by at most `tolerance` over [lo, hi],
// opacities over `distance` data units.
bool FlatByScan(const TransferFunction& tf, int lo, int hi, float tolerance, double distance = 1.0)
{
  for (int q = 0; q < 4; ++q)
  {
    float top = -1.0f, bottom = 2.0f;
    for (int e = lo; e <= hi; ++e)
    {
      const float a = std::clamp(tf.Opacity[e], 0.0f, 1.0f);
      const float alpha =
        a > 0.0f ? 1.0f - std::pow(1.0f - a, static_cast<float>(distance / tf.UnitDistance)) : 0.0f;
      const float x = q == 0 ? alpha : alpha * tf.Color[e][q - 1];
      top = std::max(top, x);
      bottom = std::min(bottom, x);
    }
    if (top - bottom > tolerance)
      return false;
  }
  return true;
}

} // namespace

// The O(1) answer for every range of entries equals a scan of the range, for tables with
// plateaus, ramps and noise, at several tolerances (0 included: only constant stretches).
TEST(FlatRangeTable, MatchesAScanOfEveryRange)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int trial = 0; trial < 4; ++trial)
  {
    TransferFunction tf;
    const int n = 150;
    tf.Opacity.resize(n);
    tf.Color.resize(n);
    for (int e = 0; e < n; ++e)
    {
      // Stretches of constant values with small steps and now and then a jump.
      const bool jump = unit(rng) < 0.05f;
      const float previous = e > 0 ? tf.Opacity[e - 1] : 0.0f;
      tf.Opacity[e] =
        std::clamp(jump ? unit(rng) : previous + (unit(rng) < 0.3f ? 0.004f : 0.0f), 0.0f, 1.0f);
      tf.Color[e] = e > 0 && !jump ? tf.Color[e - 1] : glm::vec3(unit(rng), unit(rng), unit(rng));
    }
    // Opacities per unit distance 1, and in two trials per 2 taken over 0.9 data units.
    tf.UnitDistance = trial < 2 ? 1.0 : 2.0;
    const double distance = trial < 2 ? 1.0 : 0.9;
    for (float tolerance : { 0.0f, 0.005f, 0.02f, 0.2f })
    {
      FlatRangeTable table;
      table.Build(tf, tolerance, distance);
      EXPECT_EQ(table.Tolerance(), tolerance);
      int flat = 0, steep = 0;
      for (int lo = 0; lo < n; ++lo)
        for (int hi = lo; hi < n; ++hi)
        {
          const bool expected = FlatByScan(tf, lo, hi, tolerance, distance);
          ASSERT_EQ(table.IsFlat(lo, hi), expected)
            << "trial " << trial << " tolerance " << tolerance << " [" << lo << ", " << hi << "]";
          (expected ? flat : steep) += 1;
        }
      EXPECT_GT(flat, n); // more than the single entries
      EXPECT_GT(steep, 0);
    }
  }
}

// A leaf is flat as its dilated range is, a node when every leaf under it is (a brute-force
// walk over the leaves); a leaf is sampled as flat when every leaf of its block is, the
// largest solid node of at most SolidBlockSize voxels above it or the leaf alone.
TEST(FlatNodes, FollowTheLeavesOfTheDilatedOctreeAndTheirBlocks)
{
  const OwnedVolume vol = MakeSmoothVolume({ 77, 61, 53 });
  VolumeScene scene;
  ASSERT_TRUE(scene.SetVolume(vol.View, 2));
  const TransferFunction tf = PlateauFunction(scene.Mapping(), 0.05f, 0.6f);
  ASSERT_TRUE(scene.SetTransferFunction(tf));
  const float tolerance = 0.01f;
  const FlatNodes& nodes = scene.Flatness(tolerance);
  const MinMaxOctree& tree = scene.DilatedOctree();
  const SolidNodes& solid = scene.Solid();
  // The scene takes opacities over the finest voxel spacing: 0.9 (MakeSmoothVolume's y).
  const double finest = 0.9;
  const std::array<int, 3>& leaves = tree.LevelDimensions(0);
  auto allFlat = [&](int l, int i, int j, int k) {
    const int span = 1 << l; // leaves per node edge
    for (int z = k * span; z < std::min((k + 1) * span, leaves[2]); ++z)
      for (int y = j * span; y < std::min((j + 1) * span, leaves[1]); ++y)
        for (int x = i * span; x < std::min((i + 1) * span, leaves[0]); ++x)
        {
          const EntryRange& r = tree.Node(0, x, y, z);
          if (!FlatByScan(tf, r.Lo, r.Hi, tolerance, finest))
            return false;
        }
    return true;
  };
  int flatNodes[2] = { 0, 0 }, otherNodes[2] = { 0, 0 }; // leaves, and the levels above
  for (int l = 0; l < tree.LevelCount(); ++l)
  {
    const std::array<int, 3>& d = tree.LevelDimensions(l);
    for (int k = 0; k < d[2]; ++k)
      for (int j = 0; j < d[1]; ++j)
        for (int i = 0; i < d[0]; ++i)
        {
          const bool all = allFlat(l, i, j, k);
          ASSERT_EQ(nodes.AllFlat(l, i, j, k), all) << "level " << l;
          (all ? flatNodes : otherNodes)[l > 0] += 1;
        }
  }
  EXPECT_GT(flatNodes[0], 0);
  EXPECT_GT(otherNodes[0], 0);
  EXPECT_GT(flatNodes[1], 0);
  EXPECT_GT(otherNodes[1], 0);
  // Sampled flat: the block the traversal would render, found from the top down.
  int sampledFlat = 0, flatInMixedBlocks = 0;
  for (int k = 0; k < leaves[2]; ++k)
    for (int j = 0; j < leaves[1]; ++j)
      for (int i = 0; i < leaves[0]; ++i)
      {
        int block = 0;
        for (int l = tree.LevelCount() - 1; l > 0 && block == 0; --l)
          if (tree.NodeSize(l) <= SolidBlockSize && solid.IsSolid(l, i >> l, j >> l, k >> l))
            block = l;
        const bool expected = allFlat(block, i >> block, j >> block, k >> block);
        ASSERT_EQ(nodes.LeafSampledFlat(i, j, k), expected) << i << " " << j << " " << k;
        sampledFlat += expected;
        flatInMixedBlocks += allFlat(0, i, j, k) && !expected;
      }
  EXPECT_GT(sampledFlat, 0);
  EXPECT_GT(flatInMixedBlocks, 0); // the block rule decides some leaves
  // Asked with another tolerance, the nodes follow it.
  const FlatNodes& strict = scene.Flatness(0.0f);
  int strictFlat = 0;
  for (int k = 0; k < leaves[2]; ++k)
    for (int j = 0; j < leaves[1]; ++j)
      for (int i = 0; i < leaves[0]; ++i)
        strictFlat += strict.AllFlat(0, i, j, k);
  EXPECT_LT(strictFlat, flatNodes[0]);
}

// With adaptive sampling the object-order image equals the per-ray walk's, which finds each
// slice sample's leaf as the traversal's scanner does: parallel and perspective, lit or not,
// rays terminating or not, every scalar type, one and two threads; both flat and other
// blocks are rendered in every frame, so both paths are compared.
TEST(AdaptiveSampling, MatchesPerRayWalk)
{
  const struct
  {
    ScalarType Type;
    bool Parallel, Shade, Terminate;
    int Threads;
  } cases[] = {
    { ScalarType::UInt16, true, false, true, 1 },
    { ScalarType::UInt16, false, false, false, 2 },
    { ScalarType::UInt8, false, true, true, 1 },
    { ScalarType::Int16, true, true, false, 2 },
    { ScalarType::Float32, false, false, true, 1 },
    { ScalarType::Float64, true, false, false, 1 },
  };
  for (const auto& k : cases)
  {
    // The smooth volume in the first two cases (wide plateaus, so large flat nodes render as
    // one block); the noisy one, converted to each type, in the others.
    const bool smooth = k.Type == ScalarType::UInt16;
    const OwnedVolume vol =
      smooth ? MakeSmoothVolume({ 41, 33, 29 }) : MakeVolume(k.Type, { 29, 23, 21 }, 11u, true);
    VolumeScene scene;
    ASSERT_TRUE(scene.SetVolume(vol.View, 4));
    ASSERT_TRUE(scene.SetTransferFunction(
      PlateauFunction(scene.Mapping(), 0.08f, k.Terminate ? 0.9f : 0.3f)));
    for (double distance : { 0.6, 0.35, -1.2 })
      for (int axis = 0; axis < 3; ++axis)
      {
        RenderSettings settings;
        settings.AdaptiveSamples = true;
        settings.FlatTolerance = smooth ? 0.01f : 0.05f;
        settings.SampleDistance = std::abs(distance);
        settings.HalfwaySamples = distance < 0.0;
        settings.EarlyTermination = k.Terminate;
        settings.Threads = k.Threads;
        settings.Light.Shade = k.Shade;
        settings.Light.Lights.push_back(DirectionalLight{});
        settings.ClipPlanes.push_back(glm::dvec4(0.3, 1.0, 0.2, -4.0));
        glm::dvec3 from(0.4, -0.3, 0.35);
        from[axis] = axis == 1 ? -1.0 : 1.0;
        const Camera cam = MakeCamera(WorldCentre(vol.View), from, 60.0, k.Parallel, 53, 47);
        const std::string what = std::string(ScalarTypeName(k.Type)) +
          (k.Parallel ? " parallel" : " perspective") + (k.Shade ? " lit" : "") + " axis " +
          std::to_string(axis) + " distance " + std::to_string(distance);
        Frame frame;
        ASSERT_TRUE(frame.Prepare(scene, cam, settings)) << what;
        ASSERT_GT(frame.SamplesPerSlice, 1) << what;
        ASSERT_NE(frame.Flatness, nullptr) << what;
        FrameCounters counters;
        ExpectMatchesPerRayWalk(scene, cam, settings, what, 1e-5f, 20, &counters);
        EXPECT_GT(counters.FlatBlocks, 0u) << what;
        EXPECT_LT(counters.FlatBlocks, counters.LeavesRendered) << what;
      }
  }
}

// Leaving out the samples between slices in flat leaves takes fewer samples and changes the
// image little: the smooth volume, whose plateau holds most of it, faces included, against
// the same frame sampled between slices everywhere, and against a fine reference
// (SampleDistance 0.1), which the adaptive image is as close to as the full one. (When the
// rays entering through the faces took their first sample for the whole spacing, as the rest
// of a flat block's do, the adaptive image was 46.9 dB from the reference against 51.8 parallel,
// 45.3 against 54.9 in perspective.)
TEST(AdaptiveSampling, TakesFewerSamplesForAboutTheSameImage)
{
  const OwnedVolume vol = MakeSmoothVolume({ 96, 84, 72 });
  VolumeScene scene;
  ASSERT_TRUE(scene.SetVolume(vol.View, 4));
  // A faint cloud: a ramp over the lowest values, then one opacity and colour, so that the
  // plateau holds most of the volume, its faint background (up to 0.06 of the range) too.
  TransferFunction tf = PlateauFunction(scene.Mapping(), 0.04f, 0.04f);
  for (int e = 0; e < tf.Size(); ++e)
  {
    const float x = float(e) / float(tf.Size() - 1);
    tf.Opacity[e] = x < 0.005f ? 0.0f : 0.04f * std::min(1.0f, (x - 0.005f) / 0.015f);
    tf.Color[e] = glm::vec3(0.9f, 0.6f, 0.4f);
  }
  ASSERT_TRUE(scene.SetTransferFunction(tf));
  for (bool parallel : { true, false })
  {
    const Camera cam =
      MakeCamera(WorldCentre(vol.View), { 0.5, -0.6, 0.45 }, 150.0, parallel, 96, 88);
    RenderSettings settings;
    settings.SampleDistance = 0.7;
    ObjectOrderRenderer renderer;
    RGBAImage full, adaptive, fine;
    ASSERT_TRUE(renderer.Render(scene, cam, settings, full));
    const FrameCounters fullCount = renderer.Counters();
    settings.AdaptiveSamples = true;
    ASSERT_TRUE(renderer.Render(scene, cam, settings, adaptive));
    const FrameCounters adaptiveCount = renderer.Counters();
    RenderSettings fineSettings;
    fineSettings.SampleDistance = 0.1;
    ASSERT_TRUE(renderer.Render(scene, cam, fineSettings, fine));
    const std::string what = parallel ? "parallel" : "perspective";
    EXPECT_LT(adaptiveCount.Samples, fullCount.Samples * 3 / 4) << what;
    EXPECT_GT(CoveredPixels(adaptive), cam.Width * cam.Height / 4) << what;
    EXPECT_GT(PSNR(adaptive, full), 60.0) << what;
    EXPECT_GT(PSNR(adaptive, fine), PSNR(full, fine) - 0.5) << what;
  }
}

// Where leaving samples out would change what the samples mean, the frame samples as without
// it: gradient opacity, cropping, pre-integration, several components aside (their frames
// take no samples between slices), and where no samples are taken between slices at all.
TEST(AdaptiveSampling, OffWhereItDoesNotApply)
{
  const OwnedVolume vol = MakeSmoothVolume({ 30, 26, 22 });
  VolumeScene scene;
  ASSERT_TRUE(scene.SetVolume(vol.View, 4));
  TransferFunction tf = PlateauFunction(scene.Mapping(), 0.05f, 0.5f);
  ASSERT_TRUE(scene.SetTransferFunction(tf));
  const Camera cam = MakeCamera(WorldCentre(vol.View), { 0.5, -0.6, 0.45 }, 80.0, true, 40, 40);
  RenderSettings on;
  on.AdaptiveSamples = true;
  on.SampleDistance = 0.6;
  Frame frame;
  ASSERT_TRUE(frame.Prepare(scene, cam, on));
  EXPECT_NE(frame.Flatness, nullptr);
  RenderSettings crop = on;
  crop.Crop.On = true;
  crop.Crop.Planes = { 2.0, 20.0, 2.0, 20.0, 2.0, 20.0 };
  ASSERT_TRUE(frame.Prepare(scene, cam, crop));
  EXPECT_EQ(frame.Flatness, nullptr);
  RenderSettings segments = on;
  segments.PreIntegrate = true;
  ASSERT_TRUE(frame.Prepare(scene, cam, segments));
  EXPECT_EQ(frame.Flatness, nullptr);
  RenderSettings slices = on;
  slices.SampleDistance = 0.0;
  ASSERT_TRUE(frame.Prepare(scene, cam, slices));
  EXPECT_EQ(frame.Flatness, nullptr);
  RenderSettings maximum = on;
  maximum.Blend = BlendMode::Maximum;
  ASSERT_TRUE(frame.Prepare(scene, cam, maximum));
  EXPECT_EQ(frame.Flatness, nullptr);
  tf.GradientOpacity.assign(256, 0.5f);
  ASSERT_TRUE(scene.SetTransferFunction(tf));
  ASSERT_TRUE(frame.Prepare(scene, cam, on));
  EXPECT_EQ(frame.Flatness, nullptr);
}
