#include "MinMaxOctree.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace slicecast
{
namespace
{

// The stretch [First, Last] of voxel indices along one axis that node i of `size` voxels, widened
// by `margin`, covers: its closed box [i, i + 1] * size, clamped to the volume's n voxels.
struct Stretch
{
  int First = 0, Last = 0;
};
Stretch NodeStretch(int i, int size, int margin, int n)
{
  return { std::max(i * size - margin, 0), std::min(i * size + size + margin, n - 1) };
}

// Folds a row of n voxels into per-column extremes: lo[x] = min(lo[x], row[x * stride]), hi
// likewise, as VoxelExtremes::Add does (NaN left out). The extremes are kept apart, lo and hi,
// so that contiguous rows vectorise.
template <class T>
void FoldRow(const T* row, std::ptrdiff_t stride, int n, T* lo, T* hi)
{
  if (stride == 1)
    for (int x = 0; x < n; ++x)
    {
      const T v = row[x];
      lo[x] = v < lo[x] ? v : lo[x];
      hi[x] = v > hi[x] ? v : hi[x];
    }
  else
    for (int x = 0; x < n; ++x)
    {
      const T v = row[x * stride];
      lo[x] = v < lo[x] ? v : lo[x];
      hi[x] = v > hi[x] ? v : hi[x];
    }
}

// The leaves' ranges, one row of leaves (fixed y and z leaf index) at a time: the voxel rows
// of its stretches along y and z are folded column by column (FoldRow), then each leaf takes
// the extremes of its stretch of columns.
template <class T>
void BuildLeaves(const Volume& volume, const ScalarMapping& mapping, int leaf, int margin,
  const std::array<int, 3>& dims, const TableSteps& steps, std::vector<StepRange>& ranges)
{
  const T* data = volume.First<T>();
  const auto& n = volume.Dimensions;
  const std::ptrdiff_t sx = volume.Stride(0), sy = volume.Stride(1), sz = volume.Stride(2);
  const VoxelExtremes<T> none;
  std::vector<T> lo(n[0]), hi(n[0]);
  for (int c = 0; c < dims[2]; ++c)
  {
    const Stretch zs = NodeStretch(c, leaf, margin, n[2]);
    for (int b = 0; b < dims[1]; ++b)
    {
      const Stretch ys = NodeStretch(b, leaf, margin, n[1]);
      std::fill(lo.begin(), lo.end(), none.Lo);
      std::fill(hi.begin(), hi.end(), none.Hi);
      for (int z = zs.First; z <= zs.Last; ++z)
        for (int y = ys.First; y <= ys.Last; ++y)
          FoldRow(data + z * sz + y * sy, sx, n[0], lo.data(), hi.data());
      for (int a = 0; a < dims[0]; ++a)
      {
        const Stretch xs = NodeStretch(a, leaf, margin, n[0]);
        VoxelExtremes<T> box;
        for (int x = xs.First; x <= xs.Last; ++x)
          box.Merge(lo[x], hi[x]);
        const EntryRange r = box.Entries(mapping);
        ranges[(std::size_t(c) * dims[1] + b) * dims[0] + a] =
          r.Lo <= r.Hi ? StepRange{ steps.Of(r.Lo), steps.Of(r.Hi) } : StepRange{};
      }
    }
  }
}

} // namespace

TableSteps::TableSteps(int tableSize)
  : Steps(std::min(std::max(tableSize, 1), 256))
  , Size(std::max(tableSize, 1))
{
  const auto first = [&](int q) {
    return static_cast<int>((std::int64_t(q) * this->Size + this->Steps - 1) / this->Steps);
  };
  for (int q = 0; q < 256; ++q)
  {
    this->FirstEntry[q] = static_cast<std::uint16_t>(first(q));
    this->LastEntry[q] = static_cast<std::uint16_t>(first(q + 1) - 1);
  }
}

void MinMaxOctree::Build(
  const Volume& volume, const ScalarMapping& mapping, int leafSize, int margin)
{
  this->Leaf = leafSize;
  this->Levels.clear();
  this->Steps = TableSteps(mapping.TableSize);
  Level leaves;
  for (int a = 0; a < 3; ++a)
  {
    leaves.Dims[a] = std::max(1, (volume.Dimensions[a] + leafSize - 1) / leafSize);
  }
  leaves.Ranges.resize(std::size_t(leaves.Dims[0]) * leaves.Dims[1] * leaves.Dims[2]);
  DispatchScalarType(volume.Type, [&](auto tag) {
    BuildLeaves<decltype(tag)>(
      volume, mapping, leafSize, margin, leaves.Dims, this->Steps, leaves.Ranges);
  });
  this->Levels.push_back(std::move(leaves));
  this->BuildParents();
}

void MinMaxOctree::BuildParents()
{
  // Each parent takes the union of its (up to eight) children.
  while (this->Levels.back().Ranges.size() > 1)
  {
    const Level& child = this->Levels.back();
    Level parent;
    for (int a = 0; a < 3; ++a)
    {
      parent.Dims[a] = (child.Dims[a] + 1) / 2;
    }
    parent.Ranges.resize(std::size_t(parent.Dims[0]) * parent.Dims[1] * parent.Dims[2]);
    for (int k = 0; k < parent.Dims[2]; ++k)
      for (int j = 0; j < parent.Dims[1]; ++j)
        for (int i = 0; i < parent.Dims[0]; ++i)
        {
          StepRange r{ std::numeric_limits<std::uint8_t>::max(), 0 };
          bool any = false;
          for (int c = 2 * k; c < std::min(2 * k + 2, child.Dims[2]); ++c)
            for (int b = 2 * j; b < std::min(2 * j + 2, child.Dims[1]); ++b)
              for (int a = 2 * i; a < std::min(2 * i + 2, child.Dims[0]); ++a)
              {
                const StepRange q =
                  child.Ranges[(std::size_t(c) * child.Dims[1] + b) * child.Dims[0] + a];
                if (q.Lo <= q.Hi)
                {
                  r.Lo = std::min(r.Lo, q.Lo);
                  r.Hi = std::max(r.Hi, q.Hi);
                  any = true;
                }
              }
          if (!any)
          {
            r = StepRange{};
          }
          parent.Ranges[(std::size_t(k) * parent.Dims[1] + j) * parent.Dims[0] + i] = r;
        }
    this->Levels.push_back(std::move(parent));
  }
}

void SolidNodes::Build(const MinMaxOctree& tree, const OpacityRangeTable& emptiness)
{
  const int levels = tree.LevelCount();
  this->Dims.assign(levels, { 0, 0, 0 });
  this->Solid.assign(levels, {});
  for (int l = 0; l < levels; ++l)
  {
    const std::array<int, 3>& d = tree.LevelDimensions(l);
    this->Dims[l] = d;
    std::vector<std::uint8_t>& solid = this->Solid[l];
    solid.resize(std::size_t(d[0]) * d[1] * d[2]);
    for (int k = 0; k < d[2]; ++k)
      for (int j = 0; j < d[1]; ++j)
        for (int i = 0; i < d[0]; ++i)
        {
          bool all = true;
          if (l == 0)
          {
            const EntryRange r = tree.Node(0, i, j, k);
            all = !emptiness.IsTransparent(r.Lo, r.Hi);
          }
          else
          {
            // Every child that exists (nodes at the far faces have fewer).
            const std::array<int, 3>& c = this->Dims[l - 1];
            for (int z = 2 * k; all && z < std::min(2 * k + 2, c[2]); ++z)
              for (int y = 2 * j; all && y < std::min(2 * j + 2, c[1]); ++y)
                for (int x = 2 * i; all && x < std::min(2 * i + 2, c[0]); ++x)
                  all = this->IsSolid(l - 1, x, y, z);
          }
          solid[(std::size_t(k) * d[1] + j) * d[0] + i] = all ? 1 : 0;
        }
  }
}

void LeafSliceRanges::Reset(const std::array<int, 3>& leafDims, int leafSize, int tableSize)
{
  this->LeafRecords::Reset(leafDims, std::size_t(leafSize) + 2);
  this->Leaf = leafSize;
  this->Steps = TableSteps(tableSize);
}

void LeafSliceRanges::Store(int axis, std::size_t leaf, const EntryRange* slices)
{
  std::uint8_t* record = this->Record(axis, leaf);
  // 1. The union of the slices that have a visible value, in steps of the table.
  int lo = this->Steps.TableSize(), hi = -1;
  for (int q = 0; q < this->Leaf; ++q)
    if (slices[q].Lo <= slices[q].Hi)
    {
      lo = std::min<int>(lo, slices[q].Lo);
      hi = std::max<int>(hi, slices[q].Hi);
    }
  record[0] = lo <= hi ? this->Steps.Of(lo) : 1;
  record[1] = lo <= hi ? this->Steps.Of(hi) : 0;
  // 2. Each slice in sixteenths of the union as the record holds it (so that SliceEntries,
  //    which decodes it the same way, widens outward): lowest step high, highest step low.
  int base = 0, top = 0, step = 1;
  this->UnionSteps(record, base, top, step);
  for (int q = 0; q < this->Leaf; ++q)
  {
    const EntryRange& r = slices[q];
    record[2 + q] = r.Lo <= r.Hi
      ? static_cast<std::uint8_t>((r.Lo - base) / step << 4 | (r.Hi - base) / step)
      : std::uint8_t(1 << 4);
  }
}

void LeafSliceRanges::UnionSteps(const std::uint8_t* record, int& lo, int& hi, int& step) const
{
  lo = this->Steps.First(record[0]);
  hi = this->Steps.Last(record[1]);
  step = std::max((hi - lo + 16) / 16, 1);
}

EntryRange LeafSliceRanges::SliceEntries(const std::uint8_t* record, int q) const
{
  const int low = record[2 + q] >> 4, high = record[2 + q] & 15;
  if (record[0] > record[1] || low > high)
    return EntryRange{ 1, 0 };
  int base = 0, top = 0, step = 1;
  this->UnionSteps(record, base, top, step);
  return EntryRange{ static_cast<std::uint16_t>(base + low * step),
    static_cast<std::uint16_t>(std::min(base + high * step + step - 1, top)) };
}

void LeafVisibleCells::Reset(const std::array<int, 3>& leafDims, int leafSize)
{
  this->LeafRecords::Reset(leafDims, 2 * (2 * std::size_t(leafSize) + 1));
  this->Leaf = leafSize;
}

void LeafVisibleCells::Encode(std::uint8_t* at, const CellRect& r)
{
  if (r.IsEmpty())
  {
    at[0] = at[1] = 15; // X0 15, X1 0
    return;
  }
  assert(r.X0 >= 0 && r.X1 < 16 && r.Y0 >= 0 && r.Y1 < 16);
  at[0] = static_cast<std::uint8_t>(r.X0 | r.X1 << 4);
  at[1] = static_cast<std::uint8_t>(r.Y0 | r.Y1 << 4);
}

} // namespace slicecast
