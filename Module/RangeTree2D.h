// The 2D range tree of opaque pixels: "is this whole rectangle already opaque?"
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace slicecast
{

/// The paper's 2D range tree over the image's opaque pixels (section 3.2).
///
/// A primary binary tree over rows (y); each of its nodes holds a secondary binary
/// tree over columns (x). A node of the secondary tree at primary node `i` and
/// secondary node `j` stands for a *standard rectangle* (a dyadic row range times a
/// dyadic column range). A query rectangle splits into O(log W * log H) standard
/// rectangles, and it is all opaque iff each of them is. Line (B) of the traversal asks
/// this for the projected bounding box of every octree node it is about to descend into.
/// The paper's nodes count the opaque pixels of their rectangle; since the traversal only
/// asks whether a rectangle is all opaque, a node here holds that answer alone, one bit
/// (CountOpaque, for tests, counts the leaves' bits).
///
/// Memory layout: one flat bit array of 2Ph rows by 2Pw columns, a row a whole number of
/// 64-bit words, where Pw and Ph are the width and height rounded up to powers of two.
/// Both dimensions use the implicit heap numbering of a bottom-up segment tree: index 1
/// is the root, the children of `n` are `2n` and `2n + 1`, and the leaves of pixel `p`
/// sit at `P + p`. Bit `[i][j]` is set iff every pixel of primary node `i` x secondary
/// node `j` is opaque: row `Ph + y` is the secondary tree of image row y alone (its
/// leaves are that row's opaque mask, a node set iff both its children are), and bit
/// `[i][j]` is bits `[2i][j]` and `[2i + 1][j]`. Row 0 and column 0 are unused.
/// Why this shape: no pointers and no per-node allocation; marking a pixel and
/// querying a rectangle are two nested loops of shifts (no recursion); one secondary
/// tree is one contiguous row of words, so a query reads a few short strides;
/// power-of-two padding keeps every node a whole dyadic interval, and padded pixels
/// (never marked) are never inside a query. The cost is 4 * Pw * Ph bits: 128 KiB for
/// 512x512 (the counts took 4 MiB), so a band's tree stays in the cache.
///
/// Limits: Reset clears the whole array (O(Pw * Ph / 64) words, once per frame). Const
/// queries may run concurrently; MarkOpaque and Reset need exclusive access (one tree per
/// image tile when rendering tiles in threads).
class RangeTree2D
{
public:
  /// Resizes to width x height pixels and makes every pixel transparent. Reuses the
  /// memory when the padded size does not grow (no allocation per frame).
  void Reset(int width, int height);

  int Width() const { return this->ImageWidth; }
  int Height() const { return this->ImageHeight; }

  /// Marks pixel (x, y) opaque. Each pixel may be marked at most once (asserted in
  /// debug builds); cost O(log W * log H) bit tests at most, no allocation: a climb stops
  /// at the first node that the pixel does not fill.
  void MarkOpaque(int x, int y);

  /// True when every pixel of the half-open rectangle [x0, x1) x [y0, y1) is opaque.
  /// The rectangle is clipped to the image first; an empty (clipped) rectangle is
  /// opaque (nothing can be seen there). Returns false at the first standard
  /// rectangle whose count is below its area.
  bool IsOpaque(int x0, int y0, int x1, int y1) const;

  /// Number of opaque pixels in the clipped rectangle [x0, x1) x [y0, y1), from the leaves'
  /// bits (for tests; O(area)).
  long long CountOpaque(int x0, int y0, int x1, int y1) const;

  /// How a clipped query rectangle splits into standard rectangles: their number and
  /// their total area (which equals the clipped area). For tests and counters.
  struct Decomposition
  {
    int StandardRectangles = 0;
    long long Area = 0;
  };
  Decomposition Decompose(int x0, int y0, int x1, int y1) const;

  /// Bytes held by the bit array (its capacity, not just the part in use).
  std::size_t MemoryBytes() const { return this->Bits.capacity() * sizeof(std::uint64_t); }

private:
  // Clips the rectangle to the image; false when nothing is left.
  bool Clip(int& x0, int& y0, int& x1, int& y1) const;

  // Calls visit(opaque, area) for each standard rectangle of the clipped rectangle
  // until it returns false; returns false iff a visit did.
  template <class Visitor>
  bool VisitStandardRectangles(int x0, int y0, int x1, int y1, Visitor&& visit) const;

  int ImageWidth = 0;
  int ImageHeight = 0;
  std::size_t PaddedWidth = 1;  // Pw
  std::size_t PaddedHeight = 1; // Ph
  std::size_t RowWords = 1;     // words per secondary tree: 2 * Pw bits, rounded up
  std::vector<std::uint64_t> Bits;

  bool Bit(std::size_t row, std::size_t column) const
  {
    return (this->Bits[row * this->RowWords + (column >> 6)] >> (column & 63)) & 1u;
  }
  void Set(std::size_t row, std::size_t column)
  {
    this->Bits[row * this->RowWords + (column >> 6)] |= std::uint64_t(1) << (column & 63);
  }
};

} // namespace slicecast
