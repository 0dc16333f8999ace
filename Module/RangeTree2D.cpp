// Marking and querying the 2D range tree; see RangeTree2D.h for the layout.
#include "RangeTree2D.h"

#include <algorithm>
#include <cassert>

namespace slicecast
{

namespace
{

std::size_t RoundUpToPowerOfTwo(int n)
{
  std::size_t p = 1;
  while (p < static_cast<std::size_t>(n))
  {
    p <<= 1;
  }
  return p;
}

} // namespace

void RangeTree2D::Reset(int width, int height)
{
  assert(width >= 0 && height >= 0);
  assert(static_cast<unsigned long long>(width) * static_cast<unsigned long long>(height) <
    (1ull << 32));
  this->ImageWidth = width;
  this->ImageHeight = height;
  this->PaddedWidth = RoundUpToPowerOfTwo(width);
  this->PaddedHeight = RoundUpToPowerOfTwo(height);
  this->Stride = 2 * this->PaddedWidth;
  // resize never gives capacity back, so a frame of the same (or smaller) size
  // reuses the array; only the part in use is cleared.
  this->Counts.resize(2 * this->PaddedHeight * this->Stride);
  std::fill(this->Counts.begin(), this->Counts.end(), 0u);
}

void RangeTree2D::MarkOpaque(int x, int y)
{
  assert(x >= 0 && x < this->ImageWidth && y >= 0 && y < this->ImageHeight);
  const std::size_t leafColumn = this->PaddedWidth + static_cast<std::size_t>(x);
  const std::size_t leafRow = this->PaddedHeight + static_cast<std::size_t>(y);
  assert(this->Counts[leafRow * this->Stride + leafColumn] == 0 && "pixel marked opaque twice");

  // Every standard rectangle that holds the pixel is an ancestor in both trees:
  // climb the primary tree and, in each of its secondary trees, climb to the root.
  for (std::size_t row = leafRow; row >= 1; row >>= 1)
  {
    std::uint32_t* secondary = this->Counts.data() + row * this->Stride;
    for (std::size_t column = leafColumn; column >= 1; column >>= 1)
    {
      ++secondary[column];
    }
  }
}

bool RangeTree2D::Clip(int& x0, int& y0, int& x1, int& y1) const
{
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  x1 = std::min(x1, this->ImageWidth);
  y1 = std::min(y1, this->ImageHeight);
  return x0 < x1 && y0 < y1;
}

template <class Visitor>
bool RangeTree2D::VisitStandardRectangles(int x0, int y0, int x1, int y1, Visitor&& visit) const
{
  // Bottom-up segment-tree decomposition, the same in both dimensions: at each level
  // the half-open leaf range [lo, hi) sheds the node on its left if lo is a right
  // child and the node on its right if hi is; then both move up to their parents,
  // and the nodes of the level above are twice as long.
  const auto visitRows = [&](std::size_t row, unsigned long long nodeHeight) {
    const std::uint32_t* secondary = this->Counts.data() + row * this->Stride;
    unsigned long long nodeWidth = 1;
    for (std::size_t lo = this->PaddedWidth + x0, hi = this->PaddedWidth + x1; lo < hi;
         lo >>= 1, hi >>= 1, nodeWidth <<= 1)
    {
      if ((lo & 1) && !visit(secondary[lo++], nodeHeight * nodeWidth))
      {
        return false;
      }
      if ((hi & 1) && !visit(secondary[--hi], nodeHeight * nodeWidth))
      {
        return false;
      }
    }
    return true;
  };

  unsigned long long nodeHeight = 1;
  for (std::size_t lo = this->PaddedHeight + y0, hi = this->PaddedHeight + y1; lo < hi;
       lo >>= 1, hi >>= 1, nodeHeight <<= 1)
  {
    if ((lo & 1) && !visitRows(lo++, nodeHeight))
    {
      return false;
    }
    if ((hi & 1) && !visitRows(--hi, nodeHeight))
    {
      return false;
    }
  }
  return true;
}

bool RangeTree2D::IsOpaque(int x0, int y0, int x1, int y1) const
{
  if (!Clip(x0, y0, x1, y1))
  {
    return true;
  }
  return VisitStandardRectangles(
    x0, y0, x1, y1, [](std::uint32_t count, unsigned long long area) { return count == area; });
}

long long RangeTree2D::CountOpaque(int x0, int y0, int x1, int y1) const
{
  long long total = 0;
  if (Clip(x0, y0, x1, y1))
  {
    VisitStandardRectangles(x0, y0, x1, y1, [&](std::uint32_t count, unsigned long long) {
      total += count;
      return true;
    });
  }
  return total;
}

RangeTree2D::Decomposition RangeTree2D::Decompose(int x0, int y0, int x1, int y1) const
{
  Decomposition result;
  if (Clip(x0, y0, x1, y1))
  {
    VisitStandardRectangles(x0, y0, x1, y1, [&](std::uint32_t, unsigned long long area) {
      ++result.StandardRectangles;
      result.Area += static_cast<long long>(area);
      return true;
    });
  }
  return result;
}

} // namespace slicecast
