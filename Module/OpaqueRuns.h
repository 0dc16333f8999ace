// Run skipping along scanlines: the next pixel at or after x that is not opaque.
#pragma once

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace slicecast
{

/// Per-scanline skipping of runs of opaque pixels (the paper's run-length skipping
/// inside a leaf's footprint, section 3.2). A renderer scanning pixels [x0, x1) of
/// row y visits only the open ones:
///
///   for (int x = runs.NextOpen(x0, y); x < x1; x = runs.NextOpen(x + 1, y)) ...
///
/// Memory layout: one flat `std::vector<uint64_t>` of Height() rows of Width() / 64 + 1
/// words, bit x of a row set once pixel x is opaque (about 36 KiB for 512x512). Bit
/// Width() of each row is never set: a sentinel that ends every scan. Why a bit mask
/// rather than a run list or next-pointers: marking is one OR with no allocation, and a
/// scan jumps over up to 64 opaque pixels per word it reads (a count of trailing zeros);
/// a query writes nothing.
///
/// Limits: MarkOpaque and Reset need exclusive access (one object per image tile);
/// queries may run concurrently. Reset clears every word, O(W * H / 64).
class OpaqueRuns
{
public:
  /// Resizes to width x height pixels and makes every pixel open; reuses the memory
  /// when the size does not grow.
  void Reset(int width, int height);

  int Width() const { return this->ImageWidth; }
  int Height() const { return this->ImageHeight; }

  /// Marks pixel (x, y) opaque; marking an opaque pixel again does nothing.
  void MarkOpaque(int x, int y)
  {
    this->Row(y)[this->Checked(x, y) >> 6] |= std::uint64_t(1) << (x & 63);
  }

  /// Smallest x' >= x such that (x', y) is not opaque, or Width() if there is none.
  /// x may be Width() itself (the end of a scan).
  int NextOpen(int x, int y) const
  {
    assert(x >= 0 && x <= this->ImageWidth && y >= 0 && y < this->ImageHeight);
    const std::uint64_t* row = this->Row(y);
    std::size_t word = static_cast<std::size_t>(x) >> 6;
    std::uint64_t open = ~row[word] & (~std::uint64_t(0) << (x & 63));
    while (open == 0) // the sentinel bit stops this within the row
    {
      open = ~row[++word];
    }
    return static_cast<int>(word * 64 + __builtin_ctzll(open));
  }

  /// The end of the open run that starts at the open pixel x: the first x' in [x, limit)
  /// that is opaque, or limit.
  int OpenRunEnd(int x, int limit, int y) const
  {
    assert(x >= 0 && limit <= this->ImageWidth && y >= 0 && y < this->ImageHeight);
    if (x >= limit)
    {
      return limit;
    }
    const std::uint64_t* row = this->Row(y);
    std::size_t word = static_cast<std::size_t>(x) >> 6;
    std::uint64_t opaque = row[word] & (~std::uint64_t(0) << (x & 63));
    while (opaque == 0)
    {
      if (static_cast<int>(++word * 64) >= limit)
      {
        return limit;
      }
      opaque = row[word];
    }
    const int end = static_cast<int>(word * 64 + __builtin_ctzll(opaque));
    return end < limit ? end : limit;
  }

  bool IsOpaque(int x, int y) const
  {
    return (this->Row(y)[this->Checked(x, y) >> 6] >> (x & 63)) & 1u;
  }

  /// Bytes held by the bit array (its capacity).
  std::size_t MemoryBytes() const { return this->Bits.capacity() * sizeof(std::uint64_t); }

private:
  std::uint64_t* Row(int y)
  {
    return this->Bits.data() + static_cast<std::size_t>(y) * this->RowWords;
  }
  const std::uint64_t* Row(int y) const
  {
    return this->Bits.data() + static_cast<std::size_t>(y) * this->RowWords;
  }
  int Checked(int x, int y) const
  {
    assert(x >= 0 && x < this->ImageWidth && y >= 0 && y < this->ImageHeight);
    (void)y;
    return x;
  }

  int ImageWidth = 0;
  int ImageHeight = 0;
  std::size_t RowWords = 1; // Width() / 64 + 1: room for the sentinel bit
  std::vector<std::uint64_t> Bits;
};

} // namespace slicecast
