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
  this->ImageWidth = width;
  this->ImageHeight = height;
  this->PaddedWidth = RoundUpToPowerOfTwo(width);
  this->PaddedHeight = RoundUpToPowerOfTwo(height);
  this->RowWords = (2 * this->PaddedWidth + 63) / 64;
  // resize never gives capacity back, so a frame of the same (or smaller) size
  // reuses the array; only the part in use is cleared.
  this->Bits.resize(2 * this->PaddedHeight * this->RowWords);
  std::fill(this->Bits.begin(), this->Bits.end(), std::uint64_t(0));
}

void RangeTree2D::MarkOpaque(int x, int y)
{
  assert(x >= 0 && x < this->ImageWidth && y >= 0 && y < this->ImageHeight);
  const std::size_t leafColumn = this->PaddedWidth + static_cast<std::size_t>(x);
  std::size_t row = this->PaddedHeight + static_cast<std::size_t>(y);
  assert(!this->Bit(row, leafColumn) && "pixel marked opaque twice");

  // 1. The pixel's own row: its leaf, then each secondary ancestor whose other child is
  //    full too. `top` is the highest column node the pixel filled.
  this->Set(row, leafColumn);
  std::size_t top = leafColumn;
  while (top > 1 && this->Bit(row, top ^ 1))
  {
    top >>= 1;
    this->Set(row, top);
  }
  // 2. Up the primary tree: the parent row's node over column node c is full when both
  //    child rows' are. Only the column nodes filled below can have become full, and
  //    their ancestors only while each is: a node the sibling row does not fill stops the
  //    column climb (its ancestors hold it), and a leaf it does not fill stops them all.
  for (; row > 1; row >>= 1)
  {
    const std::size_t sibling = row ^ 1, parent = row >> 1;
    std::size_t filled = 0;
    for (std::size_t column = leafColumn; column >= top && this->Bit(sibling, column); column >>= 1)
    {
      this->Set(parent, column);
      filled = column;
    }
    if (filled == 0)
    {
      return;
    }
    top = filled;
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
    unsigned long long nodeWidth = 1;
    for (std::size_t lo = this->PaddedWidth + x0, hi = this->PaddedWidth + x1; lo < hi;
         lo >>= 1, hi >>= 1, nodeWidth <<= 1)
    {
      if ((lo & 1) && !visit(this->Bit(row, lo++), nodeHeight * nodeWidth))
      {
        return false;
      }
      if ((hi & 1) && !visit(this->Bit(row, --hi), nodeHeight * nodeWidth))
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
    x0, y0, x1, y1, [](bool opaque, unsigned long long) { return opaque; });
}

long long RangeTree2D::CountOpaque(int x0, int y0, int x1, int y1) const
{
  long long total = 0;
  if (Clip(x0, y0, x1, y1))
  {
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x)
        total += this->Bit(this->PaddedHeight + y, this->PaddedWidth + x);
  }
  return total;
}

RangeTree2D::Decomposition RangeTree2D::Decompose(int x0, int y0, int x1, int y1) const
{
  Decomposition result;
  if (Clip(x0, y0, x1, y1))
  {
    VisitStandardRectangles(x0, y0, x1, y1, [&](bool, unsigned long long area) {
      ++result.StandardRectangles;
      result.Area += static_cast<long long>(area);
      return true;
    });
  }
  return result;
}

} // namespace slicecast
