// Reset of the scanline opaque masks; see OpaqueRuns.h.
#include "OpaqueRuns.h"

#include <algorithm>

namespace slicecast
{

void OpaqueRuns::Reset(int width, int height)
{
  assert(width >= 0 && height >= 0);
  this->ImageWidth = width;
  this->ImageHeight = height;
  this->RowWords = static_cast<std::size_t>(width) / 64 + 1;
  // resize never gives capacity back, so frames of the same size reuse the array.
  this->Bits.resize(this->RowWords * static_cast<std::size_t>(height));
  std::fill(this->Bits.begin(), this->Bits.end(), std::uint64_t(0));
}

} // namespace slicecast
