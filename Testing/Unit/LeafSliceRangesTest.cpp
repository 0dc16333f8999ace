// Emptiness inside a leaf (LeafSliceRanges): the ranges the walks build cover every voxel of
// each slice's widened box, and the slices they skip leave the image as the per-ray walk
// draws it.
#include "EngineTestData.h"
#include "Frame.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <random>
#include <string>
#include <thread>
#include <vector>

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

// A smooth volume's scene with leaves of 8, transparent below a third of the range: the blobs'
// edges cut through leaves, so some of their slices are transparent and some not.
bool MakeBlobScene(const Volume& volume, VolumeScene& scene)
{
  if (!scene.SetVolume(volume, 8))
    return false;
  TransferFunction tf = MakeTransferFunction(scene.Mapping(), 9u, false);
  for (int e = 0; e < tf.Size() / 3; ++e)
    tf.Opacity[e] = 0.0f;
  return scene.SetTransferFunction(tf);
}

// The settings of a comparison with the per-ray walk below: SampleDistance, pre-integration,
// shading (under one directional light, there unlit too), the closest voxel instead of linear
// interpolation, and a slice stride.
struct WalkCase
{
  double Distance;
  bool PreIntegrate, Shade, Nearest;
  int Stride;

  RenderSettings Settings() const
  {
    RenderSettings settings;
    settings.SampleDistance = this->Distance;
    settings.PreIntegrate = this->PreIntegrate;
    settings.SliceStride = this->Stride;
    if (this->Nearest)
    {
      settings.Interpolate = Interpolation::Nearest;
      settings.Nearest = NearestVoxel::Closest;
    }
    settings.Light.Shade = this->Shade;
    settings.Light.Lights.push_back(DirectionalLight{});
    return settings;
  }

  // The case as the tests' messages name it.
  std::string Name(bool parallel) const
  {
    return std::string(parallel ? "parallel" : "perspective") + " distance " +
      std::to_string(this->Distance) + (this->PreIntegrate ? " pre-integrated" : "") +
      (this->Shade ? " lit" : "") + (this->Nearest ? " nearest" : "") + " stride " +
      std::to_string(this->Stride);
  }
};

// The oblique view of these tests, width x height pixels.
Camera ObliqueCamera(const Volume& volume, bool parallel, int width, int height)
{
  return MakeCamera(WorldCentre(volume), { 0.45, -0.6, 0.4 }, 70.0, parallel, width, height);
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
        const std::uint8_t* record = ranges.Ready(a, leaf);
        if (!record)
          continue;
        ++built;
        const std::array<int, 3> index = scene.Octree().LeafCoordinates(leaf);
        for (int q = 0; q < L && index[a] * L + q < n[a]; ++q)
        {
          const EntryRange held = ranges.SliceEntries(record, q);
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
              const int entry = mapping.IndexOf(x);
              ASSERT_LE(held.Lo, entry) << ScalarTypeName(type) << " leaf " << leaf;
              ASSERT_GE(held.Hi, entry) << ScalarTypeName(type) << " leaf " << leaf;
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
  ASSERT_TRUE(MakeBlobScene(vol.View, scene));
  const WalkCase cases[] = { { 0.0, false, false, false, 1 }, { 0.6, false, true, false, 1 },
    { 0.35, false, false, false, 1 }, { 0.0, true, false, false, 1 }, { 0.6, true, true, false, 1 },
    { 0.0, false, false, false, 2 } };
  for (const WalkCase& k : cases)
    for (bool parallel : { true, false })
    {
      const std::string what = k.Name(parallel);
      FrameCounters counters;
      ExpectMatchesPerRayWalk(
        scene, ObliqueCamera(vol.View, parallel, 59, 53), k.Settings(), what, 1e-5f, 10, &counters);
      EXPECT_GT(counters.SegmentsSkippedEmpty, 0u) << what;
    }
}

// Segments of many rows, with samples between slices, are cut to the rectangle of their pixels
// whose samples may be visible (Traversal::NarrowToVisible), and the image stays as the per-ray
// walk draws it: two and several samples per spacing, lit, nearest, parallel and perspective,
// integer and float data (with NaN); the walks do narrow some segments.
TEST(LeafSliceRanges, NarrowedSegmentsLeaveTheImageAsThePerRayWalkDrawsIt)
{
  const OwnedVolume smooth = MakeSmoothVolume({ 45, 39, 33 });
  const OwnedVolume noisy = MakeVolume(ScalarType::Float32, { 37, 33, 29 }, 11u, true);
  for (const OwnedVolume* vol : { &smooth, &noisy })
  {
    VolumeScene scene;
    ASSERT_TRUE(MakeBlobScene(vol->View, scene));
    const WalkCase cases[] = { { 0.6, false, false, false, 1 }, { 0.35, false, false, false, 1 },
      { 0.6, false, true, false, 1 }, { 0.6, false, false, true, 1 },
      { 0.0, false, false, false, 1 }, { 0.0, false, true, false, 1 },
      { 0.0, false, false, true, 1 }, { 0.0, false, false, false, 2 } };
    for (const WalkCase& k : cases)
      for (bool parallel : { true, false })
      {
        const std::string what =
          std::string(vol == &smooth ? "smooth " : "noisy ") + k.Name(parallel);
        // An image large enough for the leaves' segments to span the rows that narrowing
        // asks for (Traversal's NarrowFromRows), which the count below confirms.
        FrameCounters counters;
        ExpectMatchesPerRayWalk(scene, ObliqueCamera(vol->View, parallel, 230, 210), k.Settings(),
          what, 1e-5f, 10, &counters);
        EXPECT_GT(counters.SegmentsNarrowed, 0u) << what;
      }
  }
}

// A node of leaves is drawn slice by slice across them, neighbouring leaves' segments of a
// slice as one (Traversal's RenderLeafNode): the image is the one the per-ray walk draws, with
// samples between slices, lit, with a slice stride, both projections; segments are merged; and
// what is merged, and so the samples taken, do not depend on how the image is cut into bands.
TEST(LeafSliceRanges, MergedSegmentsLeaveTheImageAsThePerRayWalkDrawsIt)
{
  const OwnedVolume vol = MakeSmoothVolume({ 45, 39, 33 });
  VolumeScene scene;
  ASSERT_TRUE(MakeBlobScene(vol.View, scene));
  const WalkCase cases[] = { { 0.6, false, false, false, 1 }, { 0.0, false, false, false, 1 },
    { 0.6, false, true, false, 1 }, { 0.0, false, false, false, 2 } };
  for (const WalkCase& k : cases)
    for (bool parallel : { true, false })
    {
      RenderSettings settings = k.Settings();
      const Camera cam = ObliqueCamera(vol.View, parallel, 230, 210);
      const std::string what = k.Name(parallel);
      FrameCounters one;
      const RGBAImage image = ExpectMatchesPerRayWalk(scene, cam, settings, what, 1e-5f, 10, &one);
      EXPECT_GT(one.SegmentsMerged, 0u) << what;
      settings.Threads = 3;
      RGBAImage banded;
      ObjectOrderRenderer renderer;
      ASSERT_TRUE(renderer.Render(scene, cam, settings, banded)) << what;
      EXPECT_TRUE(banded.Pixels == image.Pixels) << what;
      EXPECT_EQ(renderer.Counters().Samples, one.Samples) << what;
    }
}

// The narrowed segments' rectangles (LeafVisibleCells) are built by the first frame that
// narrows a leaf and depend on which entries are transparent: a transfer-function edit that
// makes other entries transparent drops them, and the frames after it (whose rectangles are
// built again, for the new function) still draw the image the per-ray walk draws; an edit
// that changes only visible entries keeps them. Without the drop, the second function's
// frames would leave out pixels by the first function's rectangles.
TEST(LeafSliceRanges, VisibleCellsFollowTheTransferFunction)
{
  const OwnedVolume vol = MakeSmoothVolume({ 45, 39, 33 });
  VolumeScene scene;
  ASSERT_TRUE(MakeBlobScene(vol.View, scene));
  RenderSettings settings;
  settings.SampleDistance = 0.6;
  const Camera cam = ObliqueCamera(vol.View, true, 230, 210);
  FrameCounters counters;
  ExpectMatchesPerRayWalk(scene, cam, settings, "first function", 1e-5f, 10, &counters);
  ASSERT_GT(counters.SegmentsNarrowed, 0u);
  const std::size_t built = scene.VisibleCells().Bytes();
  EXPECT_GT(built, 0u);

  // Visible entries changed, the transparent ones as they were: the rectangles stay.
  TransferFunction tf = scene.Transfer();
  for (float& alpha : tf.Opacity)
    alpha *= 0.5f;
  ASSERT_TRUE(scene.SetTransferFunction(tf));
  EXPECT_EQ(scene.VisibleCells().Bytes(), built);
  ExpectMatchesPerRayWalk(scene, cam, settings, "visible entries changed", 1e-5f, 10);

  // Transparent and visible swapped: a band of the low third, transparent before, now
  // visible (shells around the blobs), the rest transparent; the rectangles go.
  const int n = tf.Size();
  for (int e = 0; e < n; ++e)
    tf.Opacity[e] = e >= n / 6 && e < n / 3 ? 0.3f : 0.0f;
  ASSERT_TRUE(scene.SetTransferFunction(tf));
  EXPECT_EQ(scene.VisibleCells().Bytes(), 0u);
  FrameCounters after;
  ExpectMatchesPerRayWalk(scene, cam, settings, "transparent entries changed", 1e-5f, 10, &after);
  EXPECT_GT(after.SegmentsNarrowed, 0u);
}

// A record keeps each pair's and each slice's rectangle as stored, apart, and an empty one
// empty.
TEST(LeafSliceRanges, VisibleCellsKeepEachRectangle)
{
  LeafVisibleCells cells;
  cells.Reset({ 3, 2, 2 }, 8);
  EXPECT_EQ(cells.Bytes(), 0u);
  cells.Prepare(2);
  ASSERT_TRUE(cells.Claim(2, 5));
  EXPECT_FALSE(cells.Claim(2, 5));
  for (int p = 0; p <= 8; ++p)
    cells.StorePair(2, 5, p, p == 4 ? CellRect{} : CellRect{ p, 12, 0, 12 - p });
  for (int q = 0; q < 8; ++q)
    cells.StoreSlice(2, 5, q, q == 2 ? CellRect{} : CellRect{ 1, 1 + q, q, 9 });
  cells.Publish(2, 5);
  const std::uint8_t* record = cells.Ready(2, 5);
  ASSERT_NE(record, nullptr);
  EXPECT_EQ(cells.Ready(2, 4), nullptr);
  for (int p = 0; p <= 8; ++p)
  {
    const CellRect r = LeafVisibleCells::Pair(record, p);
    if (p == 4)
    {
      EXPECT_TRUE(r.IsEmpty());
      continue;
    }
    EXPECT_EQ(r.X0, p);
    EXPECT_EQ(r.X1, 12);
    EXPECT_EQ(r.Y0, 0);
    EXPECT_EQ(r.Y1, 12 - p);
  }
  for (int q = 0; q < 8; ++q)
  {
    const CellRect r = cells.Slice(record, q);
    if (q == 2)
    {
      EXPECT_TRUE(r.IsEmpty());
      continue;
    }
    EXPECT_EQ(r.X0, 1);
    EXPECT_EQ(r.X1, 1 + q);
    EXPECT_EQ(r.Y0, q);
    EXPECT_EQ(r.Y1, 9);
  }
}

// Threads that meet a leaf another thread is building wait for its ranges: what a frame skips,
// and so its counters, do not depend on the threads' timing. Each run starts from a fresh scene,
// whose ranges no walk has built yet. Two bands' walks meet a leaf at the same moment only now
// and then, so this catches a change of rule rarely; AwaitReturnsOnlyOncePublished tests the
// waiting itself. (A leaf is walked once per band it spans, so the count of skipped segments
// depends on the number of threads, as slice_segments does; the samples taken do not.)
TEST(LeafSliceRanges, ThreadsSkipTheSameWhateverTheirTiming)
{
  const OwnedVolume vol = MakeSmoothVolume({ 121, 113, 97 });
  const Camera cam = ObliqueCamera(vol.View, false, 160, 150);
  auto render = [&](int threads, FrameCounters& counters, RGBAImage& image) {
    VolumeScene scene;
    ASSERT_TRUE(MakeBlobScene(vol.View, scene));
    RenderSettings settings;
    settings.SampleDistance = 0.6;
    settings.Threads = threads;
    ObjectOrderRenderer renderer;
    ASSERT_TRUE(renderer.Render(scene, cam, settings, image));
    counters = renderer.Counters();
  };
  FrameCounters one, first;
  RGBAImage oneImage, image;
  render(1, one, oneImage);
  ASSERT_GT(one.SegmentsSkippedEmpty, 0u);
  render(8, first, image);
  for (int run = 0; run < 24; ++run)
  {
    FrameCounters many;
    render(8, many, image);
    EXPECT_EQ(many.SegmentsSkippedEmpty, first.SegmentsSkippedEmpty) << "run " << run;
    EXPECT_EQ(many.SliceSegments, first.SliceSegments) << "run " << run;
    EXPECT_EQ(many.Samples, one.Samples) << "run " << run;
    EXPECT_TRUE(image.Pixels == oneImage.Pixels) << "run " << run;
  }
}

// The protocol the walks share: one thread claims a leaf; another that needs it waits in Await
// until it is published, and reads what the first wrote.
TEST(LeafSliceRanges, AwaitReturnsOnlyOncePublished)
{
  LeafSliceRanges ranges;
  ranges.Reset({ 3, 2, 2 }, 4, 4096);
  ranges.Prepare(1);
  const std::size_t leaf = 7;
  ASSERT_TRUE(ranges.Claim(1, leaf));
  EXPECT_FALSE(ranges.Claim(1, leaf)); // one builder only
  EXPECT_EQ(ranges.Ready(1, leaf), nullptr);
  std::atomic<bool> published{ false };
  std::atomic<bool> sawPublished{ false };
  const std::uint8_t* awaited = nullptr;
  std::thread waiter([&] {
    awaited = ranges.Await(1, leaf);
    sawPublished = published.load();
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const EntryRange slices[4] = { { 0, 50 }, { 100, 150 }, { 1, 0 }, { 300, 350 } };
  ranges.Store(1, leaf, slices);
  published = true;
  ranges.Publish(1, leaf);
  waiter.join();
  EXPECT_TRUE(sawPublished);
  ASSERT_NE(awaited, nullptr);
  // The union [0, 350] in the table's steps of 16 is [0, 351]: sixteenths of 22 entries.
  EXPECT_EQ(ranges.SliceEntries(awaited, 1).Lo, 88);
  EXPECT_EQ(ranges.SliceEntries(awaited, 1).Hi, 153);
  EXPECT_GT(ranges.SliceEntries(awaited, 2).Lo, ranges.SliceEntries(awaited, 2).Hi);
  EXPECT_EQ(ranges.SliceEntries(awaited, 3).Hi, 351);
  EXPECT_EQ(ranges.Ready(1, leaf), awaited);
}

// Obtain, as the walks call it: of threads that all need a leaf at once, exactly one builds it,
// and every one of them reads what that one stored; later calls build nothing.
TEST(LeafSliceRanges, ObtainBuildsEachLeafOnceForAllThreads)
{
  LeafSliceRanges ranges;
  const EntryRange slices[2] = { { 10, 20 }, { 30, 40 } };
  for (int round = 0; round < 50; ++round)
  {
    ranges.Reset({ 4, 1, 1 }, 2, 256);
    ranges.Prepare(0);
    std::atomic<int> builds[4] = {};
    const std::uint8_t* seen[4][4] = {};
    std::vector<std::thread> threads;
    for (int k = 0; k < 4; ++k)
      threads.emplace_back([&, k] {
        for (int leaf = 0; leaf < 4; ++leaf)
          seen[k][leaf] = ranges.Obtain(0, std::size_t(leaf), [&] {
            ++builds[leaf];
            ranges.Store(0, std::size_t(leaf), slices);
          });
      });
    for (std::thread& thread : threads)
      thread.join();
    for (int leaf = 0; leaf < 4; ++leaf)
    {
      EXPECT_EQ(builds[leaf], 1) << "round " << round << ", leaf " << leaf;
      const std::uint8_t* ready = ranges.Ready(0, std::size_t(leaf));
      ASSERT_NE(ready, nullptr);
      for (int k = 0; k < 4; ++k)
        EXPECT_EQ(seen[k][leaf], ready) << "round " << round << ", thread " << k;
      // What Store wrote, widened to the record's steps.
      EXPECT_LE(ranges.SliceEntries(ready, 1).Lo, 30);
      EXPECT_GE(ranges.SliceEntries(ready, 1).Hi, 40);
      EXPECT_GT(ranges.SliceEntries(ready, 1).Lo, 20);
    }
  }
  int again = 0;
  EXPECT_EQ(ranges.Obtain(0, 2, [&] { ++again; }), ranges.Ready(0, 2));
  EXPECT_EQ(again, 0);
}

// Four leaves share a byte of state: claiming or publishing one leaves the other three as they
// were, and threads claiming all of them at once get each leaf exactly once.
TEST(LeafSliceRanges, LeavesSharingAStateByteStayApart)
{
  LeafSliceRanges ranges;
  ranges.Reset({ 9, 1, 1 }, 2, 256);
  ranges.Prepare(0);
  const EntryRange slices[2] = { { 10, 20 }, { 30, 40 } };
  ASSERT_TRUE(ranges.Claim(0, 5));
  EXPECT_EQ(ranges.Ready(0, 4), nullptr);
  EXPECT_EQ(ranges.Ready(0, 5), nullptr);
  EXPECT_TRUE(ranges.Claim(0, 4));
  ranges.Store(0, 5, slices);
  ranges.Publish(0, 5);
  EXPECT_NE(ranges.Ready(0, 5), nullptr);
  EXPECT_EQ(ranges.Ready(0, 4), nullptr); // claimed, not published
  EXPECT_EQ(ranges.Ready(0, 6), nullptr);
  EXPECT_FALSE(ranges.Claim(0, 5));
  EXPECT_TRUE(ranges.Claim(0, 6));
  EXPECT_TRUE(ranges.Claim(0, 7));
  EXPECT_TRUE(ranges.Claim(0, 8)); // the next byte's first leaf

  for (int round = 0; round < 50; ++round)
  {
    ranges.Reset({ 9, 1, 1 }, 2, 256);
    ranges.Prepare(0);
    std::atomic<int> claims[9] = {};
    std::vector<std::thread> threads;
    for (int k = 0; k < 4; ++k)
      threads.emplace_back([&, k] {
        for (int i = 0; i < 9; ++i)
        {
          const std::size_t leaf = std::size_t(i + k) % 9;
          if (ranges.Claim(0, leaf))
          {
            ++claims[leaf];
            ranges.Store(0, leaf, slices);
            ranges.Publish(0, leaf);
          }
          else
            ranges.Await(0, leaf);
        }
      });
    for (std::thread& t : threads)
      t.join();
    for (std::size_t leaf = 0; leaf < 9; ++leaf)
    {
      ASSERT_EQ(claims[leaf].load(), 1) << "leaf " << leaf << ", round " << round;
      ASSERT_NE(ranges.Ready(0, leaf), nullptr);
    }
  }
}

// A record holds each slice widened outward and no wider than a step of its union (a
// sixteenth of it, or a step of the table), whatever the slices: random ones, one entry wide,
// all at the table's ends, none visible.
TEST(LeafSliceRanges, StoreWidensOutwardByLessThanAStep)
{
  std::mt19937 rng(13);
  for (const int tableSize : { 2, 37, 256, 4096, 32768 })
  {
    SCOPED_TRACE(tableSize);
    LeafSliceRanges ranges;
    for (int trial = 0; trial < 2000; ++trial)
    {
      ranges.Reset({ 1, 1, 1 }, 8, tableSize);
      ranges.Prepare(0);
      ASSERT_TRUE(ranges.Claim(0, 0));
      EntryRange slices[8];
      const int span = 1 + static_cast<int>(rng() % tableSize);
      const int first = static_cast<int>(rng() % (tableSize - span + 1));
      int lo = tableSize, hi = -1;
      for (EntryRange& r : slices)
      {
        if (rng() % 5 == 0 || trial % 97 == 0)
          r = EntryRange{ 1, 0 }; // none visible
        else
        {
          int x = first + static_cast<int>(rng() % span),
              y = first + static_cast<int>(rng() % span);
          if (trial % 3 == 0)
            y = x; // one entry
          r = EntryRange{ std::uint16_t(std::min(x, y)), std::uint16_t(std::max(x, y)) };
          lo = std::min<int>(lo, r.Lo);
          hi = std::max<int>(hi, r.Hi);
        }
      }
      ranges.Store(0, 0, slices);
      ranges.Publish(0, 0);
      const std::uint8_t* record = ranges.Ready(0, 0);
      ASSERT_NE(record, nullptr);
      const int tableStep = (tableSize + 255) / 256;
      const int unionWidth = hi - lo + 1 + 2 * tableStep; // the union widened to table steps
      const int slack = std::max((unionWidth + 15) / 16, tableStep);
      for (int q = 0; q < 8; ++q)
      {
        const EntryRange held = ranges.SliceEntries(record, q);
        if (slices[q].Lo > slices[q].Hi)
        {
          EXPECT_GT(held.Lo, held.Hi) << "slice " << q;
          continue;
        }
        ASSERT_LE(held.Lo, slices[q].Lo) << "slice " << q;
        ASSERT_GE(held.Hi, slices[q].Hi) << "slice " << q;
        ASSERT_LT(held.Hi, tableSize);
        ASSERT_LT(slices[q].Lo - held.Lo, slack) << "slice " << q;
        ASSERT_LT(held.Hi - slices[q].Hi, slack) << "slice " << q;
      }
    }
  }
}

// Records are allocated for the bricks of 2 x 2 x 2 leaves that walks claim, in chunks: a
// volume's axis costs its state and the bricks' pointers until then, and leaves that share a
// brick keep records of their own.
TEST(LeafSliceRanges, RecordsOnlyForTheBricksClaimed)
{
  LeafSliceRanges ranges;
  const std::array<int, 3> dims = { 64, 64, 54 }; // a 512 x 512 x 432 volume's leaves of 8
  ranges.Reset(dims, 8, 4096);
  EXPECT_EQ(ranges.Bytes(), 0u);
  ranges.Prepare(2);
  const std::size_t leaves = std::size_t(64) * 64 * 54;
  const std::size_t prepared = ranges.Bytes();
  EXPECT_LT(prepared, leaves * 2); // the state and a pointer per brick, no records
  auto index = [&](int i, int j, int k) { return (std::size_t(k) * dims[1] + j) * dims[0] + i; };
  // Four leaves of one brick, each its own slices.
  const std::size_t same[4] = { index(0, 0, 0), index(1, 0, 0), index(0, 1, 0), index(1, 1, 1) };
  for (int n = 0; n < 4; ++n)
  {
    ASSERT_TRUE(ranges.Claim(2, same[n]));
    EntryRange slices[8];
    for (EntryRange& r : slices)
      r = EntryRange{ std::uint16_t(1000 * n), std::uint16_t(1000 * n + 500) };
    ranges.Store(2, same[n], slices);
    ranges.Publish(2, same[n]);
  }
  const std::size_t oneChunk = ranges.Bytes() - prepared;
  EXPECT_GT(oneChunk, 0u);
  EXPECT_LT(oneChunk, leaves); // a chunk of bricks, not every leaf's record
  for (int n = 0; n < 4; ++n)
  {
    const std::uint8_t* record = ranges.Ready(2, same[n]);
    ASSERT_NE(record, nullptr);
    const EntryRange r = ranges.SliceEntries(record, 3);
    EXPECT_LE(r.Lo, 1000 * n);
    EXPECT_GE(r.Hi, 1000 * n + 500);
    EXPECT_GT(r.Lo + 600, 1000 * n); // not another leaf's range
  }
  // One leaf in each of 300 other bricks: a second chunk, still far from a record a leaf.
  int claimed = 0;
  for (int k = 2; k < 54 && claimed < 300; k += 2)
    for (int j = 0; j < 64 && claimed < 300; j += 2)
    {
      const std::size_t leaf = index(2 * (claimed % 31) + 2, j, k);
      ASSERT_TRUE(ranges.Claim(2, leaf));
      ++claimed;
    }
  EXPECT_EQ(ranges.Bytes() - prepared, 2 * oneChunk);
  EXPECT_LT(ranges.Bytes(), leaves * 10 / 4);
  // Another axis starts with nothing claimed.
  ranges.Prepare(0);
  EXPECT_EQ(ranges.Ready(0, same[0]), nullptr);
  EXPECT_EQ(ranges.Bytes(), prepared + 2 * oneChunk + prepared);
}

// A step between two slices of a leaf, air (0) below and 200 above, whose values on either side
// are transparent, under a transfer function visible only in the middle of the range (a thin
// shell, as a CT head's skin between air and bone): each slice's range is transparent, but
// the samples between the two slices, and a pre-integrated segment from one to the other,
// cross the visible entries. The walk must not skip that slice (it did when it tested each
// slice's range alone: differences of 0.13 from the per-ray walk), and still skips the slices
// of air.
TEST(LeafSliceRanges, StepBetweenTransparentSlicesIsNotSkipped)
{
  OwnedVolume vol;
  const int n = 24;
  vol.View.Type = ScalarType::UInt8;
  vol.View.Dimensions = { n, n, n };
  vol.Bytes.resize(std::size_t(n) * n * n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        vol.Bytes[(std::size_t(k) * n + j) * n + i] = k < 12 ? 0 : 200;
  vol.View.Scalars = vol.Bytes.data();
  VolumeScene scene;
  ASSERT_TRUE(scene.SetVolume(vol.View, 8));
  TransferFunction tf = MakeTransferFunction(scene.Mapping(), 9u, false);
  const int entries = tf.Size();
  for (int e = 0; e < entries; ++e)
    tf.Opacity[e] = e > entries * 0.4 && e < entries * 0.6 ? 0.5f : 0.0f;
  ASSERT_TRUE(scene.SetTransferFunction(tf));
  for (bool parallel : { true, false })
    for (double distance : { 0.25, 1.0 })
      for (bool preIntegrate : { false, true })
      {
        RenderSettings settings;
        settings.SampleDistance = distance;
        settings.PreIntegrate = preIntegrate;
        // Along z, a little oblique: the rays cross the step between slices 11 and 12.
        const Camera cam =
          MakeCamera(WorldCentre(vol.View), { 0.1, 0.15, 1.0 }, 60.0, parallel, 120, 110);
        const std::string what = std::string(parallel ? "parallel" : "perspective") + " distance " +
          std::to_string(distance) + (preIntegrate ? " pre-integrated" : "");
        FrameCounters counters;
        ExpectMatchesPerRayWalk(scene, cam, settings, what, 1e-5f, 10, &counters);
        EXPECT_GT(counters.SegmentsSkippedEmpty, 0u) << what;
      }
}
