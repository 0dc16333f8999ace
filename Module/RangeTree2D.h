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
/// dyadic column range) and counts the opaque pixels in it. A query rectangle splits
/// into O(log W * log H) standard rectangles, and it is all opaque iff each of their
/// counts equals its area. Line (B) of the traversal asks this for the projected
/// bounding box of every octree node it is about to descend into.
///
/// Memory layout: one flat `std::vector<uint32_t>` of 2Ph rows by 2Pw columns, where
/// Pw and Ph are the width and height rounded up to powers of two. Both dimensions
/// use the implicit heap numbering of a bottom-up segment tree: index 1 is the root,
/// the children of `n` are `2n` and `2n + 1`, and the leaves of pixel `p` sit at
/// `P + p`. Entry `[i * 2Pw + j]` is the count of primary node `i` x secondary node
/// `j`: row `Ph + y` of the array is the secondary tree of image row y alone (its
/// leaves are that row's opaque mask), and row `i` is the entrywise sum of rows `2i`
/// and `2i + 1`. Row 0 and column 0 are unused.
/// Why this shape: no pointers and no per-node allocation; marking a pixel and
/// querying a rectangle are two nested loops of shifts (no recursion); one secondary
/// tree is one contiguous row of the array, so a query reads a few short strides;
/// power-of-two padding keeps every node a whole dyadic interval, so its area is a
/// product of two powers of two and padded pixels (never marked) are never inside a
/// query. The cost is 16 * Pw * Ph bytes: 4 MiB for 512x512, 1 MiB for 256x256.
///
/// Limits: pixel counts are 32-bit, so Width() * Height() must stay below 2^32.
/// Reset clears the whole array (O(Pw * Ph), once per frame). Const queries may run
/// concurrently; MarkOpaque and Reset need exclusive access (one tree per image tile
/// when rendering tiles in threads).
class RangeTree2D
{
public:
  /// Resizes to width x height pixels and makes every pixel transparent. Reuses the
  /// memory when the padded size does not grow (no allocation per frame).
  void Reset(int width, int height);

  int Width() const { return this->ImageWidth; }
  int Height() const { return this->ImageHeight; }

  /// Marks pixel (x, y) opaque. Each pixel may be marked at most once (asserted in
  /// debug builds); cost O(log W * log H) increments, no allocation.
  void MarkOpaque(int x, int y);

  /// True when every pixel of the half-open rectangle [x0, x1) x [y0, y1) is opaque.
  /// The rectangle is clipped to the image first; an empty (clipped) rectangle is
  /// opaque (nothing can be seen there). Returns false at the first standard
  /// rectangle whose count is below its area.
  bool IsOpaque(int x0, int y0, int x1, int y1) const;

  /// Number of opaque pixels in the clipped rectangle [x0, x1) x [y0, y1).
  long long CountOpaque(int x0, int y0, int x1, int y1) const;

  /// How a clipped query rectangle splits into standard rectangles: their number and
  /// their total area (which equals the clipped area). For tests and counters.
  struct Decomposition
  {
    int StandardRectangles = 0;
    long long Area = 0;
  };
  Decomposition Decompose(int x0, int y0, int x1, int y1) const;

  /// Bytes held by the count array (its capacity, not just the part in use).
  std::size_t MemoryBytes() const { return this->Counts.capacity() * sizeof(std::uint32_t); }

private:
  // Clips the rectangle to the image; false when nothing is left.
  bool Clip(int& x0, int& y0, int& x1, int& y1) const;

  // Calls visit(count, area) for each standard rectangle of the clipped rectangle
  // until it returns false; returns false iff a visit did.
  template <class Visitor>
  bool VisitStandardRectangles(int x0, int y0, int x1, int y1, Visitor&& visit) const;

  int ImageWidth = 0;
  int ImageHeight = 0;
  std::size_t PaddedWidth = 1;  // Pw
  std::size_t PaddedHeight = 1; // Ph
  std::size_t Stride = 2;       // 2 * Pw: entries per secondary tree
  std::vector<std::uint32_t> Counts;
};

} // namespace slicecast
