// Run skipping along scanlines: the next pixel at or after x that is not opaque.
#pragma once

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace slicecast
{

/// Per-scanline skipping of runs of opaque pixels (the paper's run-length skipping
/// inside a leaf's footprint, section 3.2). A renderer scanning pixels [x0, x1) of
/// row y visits only the open ones:
///
///   for (int x = runs.NextOpen(x0, y); x < x1; x = runs.NextOpen(x + 1, y)) ...
///
/// Memory layout: one flat `std::vector<int32_t>` of Height() rows of Width() + 1
/// next-pointers (4 * (W + 1) * H bytes: about 1 MiB for 512x512). Entry `x` of a
/// row is `x` itself while pixel x is open, and some x' > x with [x, x') all opaque
/// once it is opaque; entry `Width()` is a sentinel that is always open. The rows
/// are disjoint-set forests whose roots are the open pixels: marking links a pixel
/// to its right neighbour, NextOpen finds the root and compresses the path to it.
/// Why this shape rather than an explicit run list: marking is O(1) with no
/// allocation and no merging of runs, and a scan jumps over a whole opaque run in
/// one step once its path has been compressed (amortised near O(1) per call).
///
/// Limits: NextOpen writes (path compression), so one object must not be used by
/// several threads at once, even for queries (one per image tile). Reset rewrites
/// every entry, O(W * H).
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
    std::int32_t& next = this->Row(y)[this->Checked(x, y)];
    if (next == x)
    {
      next = x + 1;
    }
  }

  /// Smallest x' >= x such that (x', y) is not opaque, or Width() if there is none.
  /// x may be Width() itself (the end of a scan).
  int NextOpen(int x, int y)
  {
    assert(x >= 0 && x <= this->ImageWidth && y >= 0 && y < this->ImageHeight);
    std::int32_t* row = this->Row(y);
    return row[x] == x ? x : FindAndCompress(row, x);
  }

  /// The end of the open run that starts at the open pixel x: the first x' in [x, limit)
  /// that is opaque, or limit.
  int OpenRunEnd(int x, int limit, int y) const
  {
    assert(x >= 0 && limit <= this->ImageWidth && y >= 0 && y < this->ImageHeight);
    const std::int32_t* row = this->Row(y);
#if defined(__SSE2__)
    // Four entries at a time against their own indices.
    for (; x + 4 <= limit; x += 4)
    {
      const __m128i entries = _mm_loadu_si128(reinterpret_cast<const __m128i*>(row + x));
      const __m128i self = _mm_add_epi32(_mm_set1_epi32(x), _mm_setr_epi32(0, 1, 2, 3));
      const int open = _mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(entries, self)));
      if (open != 0xF)
      {
        return x + __builtin_ctz(~open);
      }
    }
#endif
    while (x < limit && row[x] == x)
    {
      ++x;
    }
    return x;
  }

  bool IsOpaque(int x, int y) const
  {
    return this->Row(y)[this->Checked(x, y)] != x;
  }

  /// Bytes held by the next-pointer array (its capacity).
  std::size_t MemoryBytes() const
  {
    return this->Next.capacity() * sizeof(std::int32_t);
  }

private:
  std::size_t RowStart(int y) const
  {
    return static_cast<std::size_t>(y) * (static_cast<std::size_t>(this->ImageWidth) + 1);
  }
  std::int32_t* Row(int y)
  {
    return this->Next.data() + this->RowStart(y);
  }
  const std::int32_t* Row(int y) const
  {
    return this->Next.data() + this->RowStart(y);
  }
  int Checked(int x, int y) const
  {
    assert(x >= 0 && x < this->ImageWidth && y >= 0 && y < this->ImageHeight);
    (void)y;
    return x;
  }

  // Follows next-pointers from the opaque pixel x to the first open one, then points
  // every entry on the way straight at it.
  static int FindAndCompress(std::int32_t* row, int x);

  int ImageWidth = 0;
  int ImageHeight = 0;
  std::vector<std::int32_t> Next;
};

} // namespace slicecast
