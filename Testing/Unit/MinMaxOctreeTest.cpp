// The min-max octree and the transfer-function emptiness test, against brute force.
#include "EngineTestData.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace slicecast;
using namespace slicecast::testing;

namespace
{

const ScalarType AllTypes[] = { ScalarType::Int8, ScalarType::UInt8, ScalarType::Int16,
  ScalarType::UInt16, ScalarType::Int32, ScalarType::UInt32, ScalarType::Int64, ScalarType::UInt64,
  ScalarType::Float32, ScalarType::Float64 };

double Voxel(const Volume& v, int i, int j, int k)
{
  return DispatchScalarType(v.Type, [&](auto tag) {
    using T = decltype(tag);
    return static_cast<double>(static_cast<const T*>(
      v.Scalars)[(std::size_t(k) * v.Dimensions[1] + j) * v.Dimensions[0] + i]);
  });
}

// Brute-force table-entry range of the closed voxel box a node's samples may touch.
bool StencilRange(const Volume& v, const ScalarMapping& m, int level, int leaf, int i, int j, int k,
  int& lo, int& hi, int margin = 0)
{
  const int size = leaf << level;
  const int idx[3] = { i, j, k };
  int b0[3], b1[3];
  for (int a = 0; a < 3; ++a)
  {
    b0[a] = std::max(idx[a] * size - margin, 0);
    b1[a] = std::min(idx[a] * size + size + margin, v.Dimensions[a] - 1);
  }
  double mn = std::numeric_limits<double>::infinity(), mx = -mn;
  for (int z = b0[2]; z <= b1[2]; ++z)
    for (int y = b0[1]; y <= b1[1]; ++y)
      for (int x = b0[0]; x <= b1[0]; ++x)
      {
        const double s = Voxel(v, x, y, z);
        if (s == s)
        {
          mn = std::min(mn, s);
          mx = std::max(mx, s);
        }
      }
  if (!(mn <= mx))
    return false;
  lo = m.IndexOf(mn);
  hi = m.IndexOf(mx);
  return true;
}

// Every node of `tree` holds its stencil's entries (its box widened by `margin` voxels),
// widened by one against round-off, and less than a step more on each side (the tree keeps
// its ranges in TableSteps: exactly, in steps of one, up to 256 entries); nodes
// of NaN only hold an empty range.
void ExpectStencilRanges(
  const OwnedVolume& vol, const ScalarMapping& m, const MinMaxOctree& tree, int leaf, int margin)
{
  const ScalarType type = vol.View.Type;
  for (int level = 0; level < tree.LevelCount(); ++level)
  {
    const auto& d = tree.LevelDimensions(level);
    for (int k = 0; k < d[2]; ++k)
      for (int j = 0; j < d[1]; ++j)
        for (int i = 0; i < d[0]; ++i)
        {
          int lo, hi;
          const EntryRange r = tree.Node(level, i, j, k);
          if (!StencilRange(vol.View, m, level, leaf, i, j, k, lo, hi, margin))
          {
            EXPECT_GT(r.Lo, r.Hi) << ScalarTypeName(type);
            continue;
          }
          const int exactLo = std::max(lo - 1, 0), exactHi = std::min(hi + 1, m.TableSize - 1);
          // A step spans TableSize / 256 entries, rounded up or down: fewer than `step`.
          const int step = m.TableSize <= 256 ? 1 : m.TableSize / 256 + 1;
          EXPECT_LE(r.Lo, exactLo) << ScalarTypeName(type) << " level " << level;
          EXPECT_GT(r.Lo + step, exactLo) << ScalarTypeName(type) << " level " << level;
          EXPECT_GE(r.Hi, exactHi) << ScalarTypeName(type) << " level " << level;
          EXPECT_LT(r.Hi, exactHi + step) << ScalarTypeName(type) << " level " << level;
          EXPECT_LE(r.Hi, m.TableSize - 1) << ScalarTypeName(type) << " level " << level;
        }
  }
}

} // namespace

// A node's range must contain every voxel its interpolation stencil can reach, at every
// level, for every scalar type, with NaN voxels left out.
TEST(MinMaxOctree, BoundsCoverStencilForEveryScalarType)
{
  for (ScalarType type : AllTypes)
  {
    for (int leaf : { 2, 4, 8 })
    {
      const OwnedVolume vol = MakeVolume(type, { 19, 11, 14 }, 7u + leaf, true);
      const auto range = ScalarRange(vol.View);
      const ScalarMapping m = ScalarMapping::ForRange(type, range[0], range[1]);
      MinMaxOctree tree;
      tree.Build(vol.View, m, leaf);
      ASSERT_EQ(tree.LevelDimensions(tree.LevelCount() - 1), (std::array<int, 3>{ 1, 1, 1 }));
      ExpectStencilRanges(vol, m, tree, leaf, 0);
    }
  }
}

// With a margin of one voxel (MidSlices), a node's range is that of its stencil widened by
// one voxel on every side.
TEST(MinMaxOctree, MarginWidensTheStencilByOneVoxel)
{
  for (ScalarType type : AllTypes)
    for (int leaf : { 2, 4, 8 })
    {
      const OwnedVolume vol = MakeVolume(type, { 19, 11, 14 }, 3u + leaf, true);
      const auto range = ScalarRange(vol.View);
      const ScalarMapping m = ScalarMapping::ForRange(type, range[0], range[1]);
      MinMaxOctree wide;
      wide.Build(vol.View, m, leaf, 1);
      ExpectStencilRanges(vol, m, wide, leaf, 1);
    }
}

// A component of an interleaved volume (its voxels Components elements apart) gets the tree of
// the same values stored alone, with and without a margin.
TEST(MinMaxOctree, InterleavedComponentHasTheTreeOfItsValuesAlone)
{
  for (ScalarType type : { ScalarType::UInt8, ScalarType::UInt16, ScalarType::Float32 })
  {
    const OwnedVolume first = MakeVolume(type, { 23, 12, 9 }, 5u, true);
    const OwnedVolume second = MakeVolume(type, { 23, 12, 9 }, 6u, true);
    const std::size_t count = first.View.VoxelCount(), size = first.Bytes.size() / count;
    std::vector<std::uint8_t> bytes(2 * count * size);
    for (std::size_t i = 0; i < count; ++i)
    {
      std::copy_n(&first.Bytes[i * size], size, &bytes[2 * i * size]);
      std::copy_n(&second.Bytes[i * size], size, &bytes[(2 * i + 1) * size]);
    }
    Volume both = second.View;
    both.Scalars = bytes.data();
    both.Components = 2;
    const Volume interleaved = both.OfComponent(1);
    const auto range = ScalarRange(interleaved);
    ASSERT_EQ(range, ScalarRange(second.View));
    const ScalarMapping m = ScalarMapping::ForRange(type, range[0], range[1]);
    for (int leaf : { 2, 8 })
      for (int margin : { 0, 1 })
      {
        MinMaxOctree alone, strided;
        alone.Build(second.View, m, leaf, margin);
        strided.Build(interleaved, m, leaf, margin);
        ASSERT_EQ(alone.LevelCount(), strided.LevelCount());
        for (int level = 0; level < alone.LevelCount(); ++level)
        {
          const auto& d = alone.LevelDimensions(level);
          for (int k = 0; k < d[2]; ++k)
            for (int j = 0; j < d[1]; ++j)
              for (int i = 0; i < d[0]; ++i)
              {
                EXPECT_EQ(alone.Node(level, i, j, k).Lo, strided.Node(level, i, j, k).Lo);
                EXPECT_EQ(alone.Node(level, i, j, k).Hi, strided.Node(level, i, j, k).Hi);
              }
        }
      }
  }
}

// Every bilinear or nearest sample inside a leaf classifies to an entry within the leaf's range.
TEST(MinMaxOctree, SamplesFallInsideTheirLeafRange)
{
  std::mt19937 rng(3);
  for (ScalarType type : AllTypes)
  {
    const OwnedVolume vol = MakeVolume(type, { 17, 13, 10 }, 11u);
    const auto range = ScalarRange(vol.View);
    const ScalarMapping m = ScalarMapping::ForRange(type, range[0], range[1]);
    MinMaxOctree tree;
    tree.Build(vol.View, m, 4);
    const EntryLookup lookup(m);
    DispatchScalarType(type, [&](auto tag) {
      using T = decltype(tag);
      const T* data = static_cast<const T*>(vol.View.Scalars);
      for (int axis = 0; axis < 3; ++axis)
      {
        const int au = (axis + 1) % 3, av = (axis + 2) % 3;
        const auto& n = vol.View.Dimensions;
        SliceResampler<T, Interpolation::Linear> linear(
          vol.View.Stride(au), vol.View.Stride(av), n[au], n[av]);
        SliceResampler<T, Interpolation::Nearest> nearest(
          vol.View.Stride(au), vol.View.Stride(av), n[au], n[av], NearestVoxel::Closest);
        for (int trial = 0; trial < 2000; ++trial)
        {
          const int c = int(rng() % n[axis]);
          const double u = std::uniform_real_distribution<double>(0.0, n[au] - 1.0)(rng);
          const double v = std::uniform_real_distribution<double>(0.0, n[av] - 1.0)(rng);
          glm::ivec3 p;
          p[axis] = c / 4;
          p[au] = int(u) / 4;
          p[av] = int(v) / 4;
          const EntryRange r = tree.Node(0, p.x, p.y, p.z);
          const T* slice = data + c * vol.View.Stride(axis);
          for (int e : { lookup.template operator()<T>(linear.Sample(slice, u, v)),
                 lookup.template operator()<T>(nearest.Sample(slice, u, v)) })
          {
            EXPECT_GE(e, r.Lo);
            EXPECT_LE(e, r.Hi);
          }
        }
      }
    });
  }
}

// The O(1) emptiness test equals a full scan of the entries, and skipping a node never
// hides a voxel whose opacity is non-zero.
TEST(OpacityRangeTable, SkipDecisionEqualsFullScan)
{
  std::mt19937 rng(5);
  for (ScalarType type : { ScalarType::UInt8, ScalarType::Int16, ScalarType::Float32 })
  {
    const OwnedVolume vol = MakeVolume(type, { 21, 18, 15 }, 2u);
    const auto range = ScalarRange(vol.View);
    const ScalarMapping m = ScalarMapping::ForRange(type, range[0], range[1]);
    MinMaxOctree tree;
    tree.Build(vol.View, m, 2);
    for (int seed = 0; seed < 6; ++seed)
    {
      TransferFunction tf = MakeTransferFunction(m, seed, false);
      // Random transparent holes make the decision non-trivial.
      for (int h = 0; h < 4; ++h)
      {
        const int a = int(rng() % m.TableSize),
                  b = std::min(m.TableSize, a + int(rng() % (m.TableSize / 3 + 1)));
        std::fill(tf.Opacity.begin() + a, tf.Opacity.begin() + b, 0.0f);
      }
      OpacityRangeTable table;
      table.Build(tf);
      int skipped = 0, kept = 0;
      for (int level = 0; level < tree.LevelCount(); ++level)
      {
        const auto& d = tree.LevelDimensions(level);
        for (int k = 0; k < d[2]; ++k)
          for (int j = 0; j < d[1]; ++j)
            for (int i = 0; i < d[0]; ++i)
            {
              const EntryRange r = tree.Node(level, i, j, k);
              bool anyVisible = false;
              for (int e = r.Lo; e <= r.Hi; ++e)
                anyVisible = anyVisible || tf.Opacity[e] > 0.0f;
              const bool skip = table.IsTransparent(r.Lo, r.Hi);
              EXPECT_EQ(skip, !anyVisible);
              (skip ? skipped : kept)++;
              int lo, hi;
              if (skip && StencilRange(vol.View, m, level, 2, i, j, k, lo, hi))
                for (int e = lo; e <= hi; ++e)
                  EXPECT_EQ(tf.Opacity[e], 0.0f) << "a skipped node holds a visible entry";
            }
      }
      EXPECT_GT(skipped, 0);
      EXPECT_GT(kept, 0);
    }
  }
}

// Integer data of a narrow range gets one entry per value; wide and float data 32768.
TEST(ScalarMapping, FollowsTheFixedPointMappersTables)
{
  const ScalarMapping u8 = ScalarMapping::ForRange(ScalarType::UInt8, 3, 250);
  EXPECT_EQ(u8.TableSize, 248);
  EXPECT_EQ(u8.IndexOf(3.0), 0);
  EXPECT_EQ(u8.IndexOf(10.4), 7);
  EXPECT_EQ(u8.IndexOf(10.6), 8);
  const ScalarMapping f = ScalarMapping::ForRange(ScalarType::Float32, -1.0, 1.0);
  EXPECT_EQ(f.TableSize, 32768);
  EXPECT_EQ(f.IndexOf(1.0), 32767);
  EXPECT_EQ(f.IndexOf(-1.0), 0);
  EXPECT_EQ(f.IndexOf(std::nan("")), 0);
  const ScalarMapping wide = ScalarMapping::ForRange(ScalarType::Int32, 0, 100000);
  EXPECT_EQ(wide.TableSize, 32768);
}
