#include "MinMaxOctree.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace slicecast
{
namespace
{

template <class T>
void BuildLeaves(const Volume& volume, const ScalarMapping& mapping, int leaf, int margin,
  const std::array<int, 3>& dims, std::vector<EntryRange>& ranges)
{
  const T* data = volume.First<T>();
  const auto& n = volume.Dimensions;
  const std::ptrdiff_t sx = volume.Stride(0), sy = volume.Stride(1), sz = volume.Stride(2);
  for (int c = 0; c < dims[2]; ++c)
  {
    const int z0 = std::max(c * leaf - margin, 0),
              z1 = std::min(c * leaf + leaf + margin, n[2] - 1);
    for (int b = 0; b < dims[1]; ++b)
    {
      const int y0 = std::max(b * leaf - margin, 0),
                y1 = std::min(b * leaf + leaf + margin, n[1] - 1);
      for (int a = 0; a < dims[0]; ++a)
      {
        const int x0 = std::max(a * leaf - margin, 0),
                  x1 = std::min(a * leaf + leaf + margin, n[0] - 1);
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (int z = z0; z <= z1; ++z)
        {
          for (int y = y0; y <= y1; ++y)
          {
            const T* row = data + z * sz + y * sy;
            for (int x = x0; x <= x1; ++x)
            {
              const double v = static_cast<double>(row[x * sx]);
              lo = v < lo ? v : lo;
              hi = v > hi ? v : hi;
            }
          }
        }
        EntryRange& r = ranges[(std::size_t(c) * dims[1] + b) * dims[0] + a];
        if (lo <= hi)
        {
          r.Lo = static_cast<std::uint16_t>(std::max(mapping.IndexOf(lo) - 1, 0));
          r.Hi =
            static_cast<std::uint16_t>(std::min(mapping.IndexOf(hi) + 1, mapping.TableSize - 1));
        }
        else // all NaN: no sample of this leaf is ever visible
        {
          r.Lo = 1;
          r.Hi = 0;
        }
      }
    }
  }
}

} // namespace

void MinMaxOctree::Build(
  const Volume& volume, const ScalarMapping& mapping, int leafSize, int margin)
{
  this->Leaf = leafSize;
  this->Levels.clear();
  Level leaves;
  for (int a = 0; a < 3; ++a)
  {
    leaves.Dims[a] = std::max(1, (volume.Dimensions[a] + leafSize - 1) / leafSize);
  }
  leaves.Ranges.resize(std::size_t(leaves.Dims[0]) * leaves.Dims[1] * leaves.Dims[2]);
  DispatchScalarType(volume.Type, [&](auto tag) {
    BuildLeaves<decltype(tag)>(volume, mapping, leafSize, margin, leaves.Dims, leaves.Ranges);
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
          EntryRange r{ std::numeric_limits<std::uint16_t>::max(), 0 };
          bool any = false;
          for (int c = 2 * k; c < std::min(2 * k + 2, child.Dims[2]); ++c)
            for (int b = 2 * j; b < std::min(2 * j + 2, child.Dims[1]); ++b)
              for (int a = 2 * i; a < std::min(2 * i + 2, child.Dims[0]); ++a)
              {
                const EntryRange& q =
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
            r = EntryRange{ 1, 0 };
          }
          parent.Ranges[(std::size_t(k) * parent.Dims[1] + j) * parent.Dims[0] + i] = r;
        }
    this->Levels.push_back(std::move(parent));
  }
}

std::size_t MinMaxOctree::MemoryBytes() const
{
  std::size_t bytes = 0;
  for (const Level& l : this->Levels)
  {
    bytes += l.Ranges.size() * sizeof(EntryRange);
  }
  return bytes;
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
            const EntryRange& r = tree.Node(0, i, j, k);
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

} // namespace slicecast
