// Emptiness inside a leaf (LeafSliceRanges): the ranges the walks build cover every voxel of
// each slice's widened box, and the slices they skip leave the image as the per-ray walk
// draws it.
#include "EngineTestData.h"
#include "Frame.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

using namespace slicecast;
using namespace slicecast::testing;

namespace
{

double Voxel(const Volume& v, int i, int j, int k)
{
  return DispatchScalarType(v.Type, [&](auto tag) {
    using T = decltype(tag);
    return static_cast<double>(static_cast<const T*>(
      v.Scalars)[(std::size_t(k) * v.Dimensions[1] + j) * v.Dimensions[0] + i]);
  });
}

} // namespace

// Every leaf slice that a walk built holds the entries of every voxel of the slice's part of
// the leaf's closed box, widened by one voxel in the slice's plane (brute force), for every
// scalar type and each axis the views use; NaN voxels are left out.
TEST(LeafSliceRanges, CoverEveryVoxelOfTheWidenedSlice)
{
  for (ScalarType type : { ScalarType::UInt8, ScalarType::Int16, ScalarType::UInt16,
         ScalarType::Int64, ScalarType::Float32, ScalarType::Float64 })
  {
    const OwnedVolume vol = MakeVolume(type, { 27, 22, 19 }, 3u, true);
    VolumeScene scene;
    ASSERT_TRUE(scene.SetVolume(vol.View, 4));
    ASSERT_TRUE(scene.SetTransferFunction(MakeTransferFunction(scene.Mapping(), 5u, false)));
    const LeafSliceRanges& ranges = scene.SliceEmptiness();
    const ScalarMapping& mapping = scene.Mapping();
    const std::array<int, 3>& leaves = scene.Octree().LevelDimensions(0);
    const int L = 4;
    int built = 0;
    for (int axis = 0; axis < 3; ++axis)
    {
      glm::dvec3 from(0.2, -0.3, 0.25);
      from[axis] = 1.0;
      const Camera cam = MakeCamera(WorldCentre(vol.View), from, 45.0, true, 37, 31);
      ObjectOrderRenderer renderer;
      RGBAImage image;
      RenderSettings settings;
      settings.SampleDistance = 0.5;
      ASSERT_TRUE(renderer.Render(scene, cam, settings, image));
      Frame frame;
      ASSERT_TRUE(frame.Prepare(scene, cam, settings));
      const int a = frame.View.Axis(), au = frame.View.AxisU(), av = frame.View.AxisV();
      const std::array<int, 3>& n = vol.View.Dimensions;
      for (std::size_t leaf = 0; leaf < std::size_t(leaves[0]) * leaves[1] * leaves[2]; ++leaf)
      {
        const std::uint8_t* pairs = ranges.Ready(a, leaf);
        if (!pairs)
          continue;
        ++built;
        int index[3] = { int(leaf % leaves[0]), int(leaf / leaves[0] % leaves[1]),
          int(leaf / leaves[0] / leaves[1]) };
        for (int q = 0; q < L && index[a] * L + q < n[a]; ++q)
        {
          LeafSliceRanges probe; // the same quantization, for one entry at a time
          probe.Reset(leaves, L, mapping.TableSize);
          for (int v = std::max(index[av] * L - 1, 0);
               v <= std::min(index[av] * L + L + 1, n[av] - 1); ++v)
            for (int u = std::max(index[au] * L - 1, 0);
                 u <= std::min(index[au] * L + L + 1, n[au] - 1); ++u)
            {
              int voxel[3];
              voxel[a] = index[a] * L + q;
              voxel[au] = u;
              voxel[av] = v;
              const double x = Voxel(vol.View, voxel[0], voxel[1], voxel[2]);
              if (std::isnan(x))
                continue;
              std::uint8_t pair[2];
              probe.Quantize(mapping.IndexOf(x), mapping.IndexOf(x), pair);
              ASSERT_LE(pairs[2 * q], pair[0]) << ScalarTypeName(type) << " leaf " << leaf;
              ASSERT_GE(pairs[2 * q + 1], pair[1]) << ScalarTypeName(type) << " leaf " << leaf;
            }
        }
      }
    }
    EXPECT_GT(built, 0) << ScalarTypeName(type);
  }
}

// Slices skipped inside leaves leave the image as the per-ray walk draws it, which skips
// nothing: one sample per slice, samples between slices, pre-integrated, lit, with a slice
// stride, parallel and perspective; and the walks do skip some.
TEST(LeafSliceRanges, SkippedSlicesLeaveTheImageAsThePerRayWalkDrawsIt)
{
  const OwnedVolume vol = MakeSmoothVolume({ 45, 39, 33 });
  VolumeScene scene;
  ASSERT_TRUE(scene.SetVolume(vol.View, 8));
  // Transparent below a third of the range: the blobs' edges cut through leaves.
  TransferFunction tf = MakeTransferFunction(scene.Mapping(), 9u, false);
  for (int e = 0; e < tf.Size() / 3; ++e)
    tf.Opacity[e] = 0.0f;
  ASSERT_TRUE(scene.SetTransferFunction(tf));
  const struct
  {
    double Distance;
    bool PreIntegrate, Shade;
    int Stride;
  } cases[] = { { 0.0, false, false, 1 }, { 0.6, false, true, 1 }, { 0.35, false, false, 1 },
    { 0.0, true, false, 1 }, { 0.6, true, true, 1 }, { 0.0, false, false, 2 } };
  for (const auto& k : cases)
    for (bool parallel : { true, false })
    {
      RenderSettings settings;
      settings.SampleDistance = k.Distance;
      settings.PreIntegrate = k.PreIntegrate;
      settings.SliceStride = k.Stride;
      settings.Light.Shade = k.Shade;
      settings.Light.Lights.push_back(DirectionalLight{});
      const Camera cam =
        MakeCamera(WorldCentre(vol.View), { 0.45, -0.6, 0.4 }, 70.0, parallel, 59, 53);
      const std::string what = std::string(parallel ? "parallel" : "perspective") + " distance " +
        std::to_string(k.Distance) + (k.PreIntegrate ? " pre-integrated" : "") +
        (k.Shade ? " lit" : "") + " stride " + std::to_string(k.Stride);
      FrameCounters counters;
      ExpectMatchesPerRayWalk(scene, cam, settings, what, 1e-5f, 10, &counters);
      EXPECT_GT(counters.SegmentsSkippedEmpty, 0u) << what;
    }
}
