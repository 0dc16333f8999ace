// Reset and path compression of the scanline next-pointers; see OpaqueRuns.h.
#include "OpaqueRuns.h"

namespace slicecast
{

void OpaqueRuns::Reset(int width, int height)
{
  assert(width >= 0 && height >= 0);
  this->ImageWidth = width;
  this->ImageHeight = height;
  // resize never gives capacity back, so frames of the same size reuse the array.
  this->Next.resize(static_cast<std::size_t>(width + 1) * static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y)
  {
    std::int32_t* row = this->Row(y);
    for (int x = 0; x <= width; ++x)
    {
      row[x] = x;
    }
  }
}

int OpaqueRuns::FindAndCompress(std::int32_t* row, int x)
{
  // 1. Find the root: the first open pixel at or after x (the sentinel at Width()
  //    is always open, so this stops).
  int open = x;
  while (row[open] != open)
  {
    open = row[open];
  }
  // 2. Compress: everything on the path is opaque up to `open`, so point it there.
  while (row[x] != open)
  {
    const int next = row[x];
    row[x] = open;
    x = next;
  }
  return open;
}

} // namespace slicecast
