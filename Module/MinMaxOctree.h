// The min-max octree: per node, the range of table entries its samples can take.
#pragma once

#include "LeafRecords.h"
#include "TransferFunction.h"
#include "Volume.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace slicecast
{

/// Range of classification-table entries, inclusive.
struct EntryRange
{
  std::uint16_t Lo = 0;
  std::uint16_t Hi = 0;
};

/// The extremes of a box of voxels in T, folded voxel by voxel or row by row, and the range of
/// table entries they span: what the octree's leaves and LeafSliceRanges' slices both take.
/// In T, not double (the conversion is monotonic, so the extremes are the same); NaN compares
/// false and is left out.
template <class T>
struct VoxelExtremes
{
  using Limits = std::numeric_limits<T>;
  /// Starts above every value (Lo) and below every value (Hi): no voxel yet.
  T Lo = Limits::has_infinity ? Limits::infinity() : Limits::max();
  T Hi = Limits::has_infinity ? -Limits::infinity() : Limits::lowest();

  void Add(T v)
  {
    this->Lo = v < this->Lo ? v : this->Lo;
    this->Hi = v > this->Hi ? v : this->Hi;
  }
  /// Extremes another fold took (Lo above Hi: none).
  void Merge(T lo, T hi)
  {
    this->Lo = lo < this->Lo ? lo : this->Lo;
    this->Hi = hi > this->Hi ? hi : this->Hi;
  }
  /// The n voxels row[0], row[stride], ...
  void AddRow(const T* row, std::ptrdiff_t stride, int n)
  {
    for (int x = 0; x < n; ++x)
      this->Add(row[x * stride]);
  }
  /// The entries [Lo, Hi] reach, widened by one each way so that float round-off in
  /// interpolation never takes a sample outside them; Lo above Hi when no voxel was added or
  /// every voxel was NaN (no sample is ever visible).
  EntryRange Entries(const ScalarMapping& mapping) const
  {
    if (!(this->Lo <= this->Hi))
      return EntryRange{ 1, 0 };
    return EntryRange{ static_cast<std::uint16_t>(
                         std::max(mapping.IndexOf(double(this->Lo)) - 1, 0)),
      static_cast<std::uint16_t>(
        std::min(mapping.IndexOf(double(this->Hi)) + 1, mapping.TableSize - 1)) };
  }
};

/// A table's entries in Steps = min(TableSize, 256) steps, so that a step fits a byte: entry e
/// lies in step floor(e * Steps / TableSize), and a table of up to 256 entries is kept
/// exactly. MinMaxOctree and LeafSliceRanges store their ranges in these steps and widen each
/// end outward to its step's edge when they read it back, which keeps skipping conservative.
class TableSteps
{
public:
  TableSteps()
    : TableSteps(1)
  {
  }
  explicit TableSteps(int tableSize);
  int TableSize() const { return this->Size; }
  std::uint8_t Of(int entry) const
  {
    return static_cast<std::uint8_t>(std::int64_t(entry) * this->Steps / this->Size);
  }
  /// The first and last entries of step q (those e with q <= e * Steps / TableSize < q + 1).
  int First(int q) const { return this->FirstEntry[q]; }
  int Last(int q) const { return this->LastEntry[q]; }
  /// The entries of steps [lo, hi]; steps Lo above Hi (1, 0: StepRange's empty one) give
  /// entries Lo above Hi.
  EntryRange Entries(int lo, int hi) const { return { this->FirstEntry[lo], this->LastEntry[hi] }; }

private:
  int Steps = 1;
  int Size = 1;
  // Looked up, not divided: the traversal decodes a node's range at every node it visits. Both
  // run to 256 so that the empty range's step 1 (Steps 1) decodes to an empty range too.
  std::array<std::uint16_t, 256> FirstEntry{};
  std::array<std::uint16_t, 256> LastEntry{};
};

/// A range of the steps of a table (TableSteps), inclusive; Lo above Hi: empty.
struct StepRange
{
  std::uint8_t Lo = 1;
  std::uint8_t Hi = 0;
};

/// A complete min-max pyramid over the volume.
///
/// Memory layout: one flat array of StepRange per level, x fastest. Level 0 holds the
/// leaves, blocks of LeafSize^3 voxel cells; level l + 1 halves each dimension of level l
/// (rounding up), up to a single root. A node of level l covers the half-open voxel-index
/// box [i, i + 1) * (LeafSize << l) per axis, clipped to the volume. Since the principal
/// axis changes with the view, a sample of a leaf may interpolate any voxel of the closed box
/// [i, i + 1] * LeafSize on every axis: the leaf's range covers those (LeafSize + 1)^3
/// voxels, so it bounds every sample its interpolation stencil can touch, bilinear or
/// nearest. A range is found in table entries, widened by one entry each way so that float
/// round-off in interpolation can never take a sample outside its node's range, and stored
/// in 2 bytes: the steps (TableSteps) of its ends, exact for a table of up to 256 entries.
/// Node widens each end outward to its step's edge, so a range holds what it held and at most
/// a step less than one more on each side: a node is never skipped that holds a visible value, and
/// with 8-bit data the ranges are exact. (Two bytes a node where entries took four: both octrees of
/// the Visible-Human-sized phantom take 3.4 MB less.) NaN voxels are left out (their samples are
/// transparent).
class MinMaxOctree
{
public:
  /// Builds the pyramid; `leafSize` is 2, 4 or 8. With a `margin`, each leaf's range covers
  /// `margin` more voxels on every side of its box (clamped to the volume): a margin of 1
  /// also bounds a ray's sample on the slice before the leaf, and so any mean of two
  /// consecutive samples of a ray that touches the leaf (RenderSettings::MidSlices).
  void Build(const Volume& volume, const ScalarMapping& mapping, int leafSize, int margin = 0);

  int LeafSize() const { return this->Leaf; }
  int LevelCount() const { return static_cast<int>(this->Levels.size()); }
  const std::array<int, 3>& LevelDimensions(int level) const { return this->Levels[level].Dims; }
  /// Node (i, j, k) of `level`: its range of table entries, widened to its steps' edges.
  EntryRange Node(int level, int i, int j, int k) const
  {
    const Level& l = this->Levels[level];
    const StepRange s = l.Ranges[(std::size_t(k) * l.Dims[1] + j) * l.Dims[0] + i];
    return this->Steps.Entries(s.Lo, s.Hi);
  }
  /// Edge of a level-l node in voxels.
  int NodeSize(int level) const { return this->Leaf << level; }
  /// The leaves' linear order (x fastest), which Node(0, ...) and LeafSliceRanges share: a
  /// leaf's index from its coordinates, its coordinates from its index, and the index's step
  /// from a leaf to the next along `axis`.
  std::size_t LeafIndex(int i, int j, int k) const
  {
    const std::array<int, 3>& d = this->Levels[0].Dims;
    return (std::size_t(k) * d[1] + j) * d[0] + i;
  }
  std::array<int, 3> LeafCoordinates(std::size_t leaf) const
  {
    const std::array<int, 3>& d = this->Levels[0].Dims;
    return { static_cast<int>(leaf % d[0]), static_cast<int>(leaf / d[0] % d[1]),
      static_cast<int>(leaf / d[0] / d[1]) };
  }
  std::size_t LeafStep(int axis) const
  {
    const std::array<int, 3>& d = this->Levels[0].Dims;
    return axis == 0 ? 1 : axis == 1 ? std::size_t(d[0]) : std::size_t(d[0]) * d[1];
  }

private:
  struct Level
  {
    std::array<int, 3> Dims = { 0, 0, 0 };
    std::vector<StepRange> Ranges;
  };
  // Levels 1 and up from level 0: each parent the union of its children.
  void BuildParents();
  int Leaf = 4;
  std::vector<Level> Levels;
  TableSteps Steps;
};

/// The octree nodes none of whose leaves is transparent, for one transfer function. The
/// renderer would visit and render every leaf of such a node, so it may render the node's box
/// as one block instead: the same samples in the same order along each ray, in fewer and
/// longer scanlines.
///
/// Memory layout: per level of the octree, one byte per node in the octree's order (x
/// fastest). Rebuilt when the transfer function changes, in O(nodes).
class SolidNodes
{
public:
  void Build(const MinMaxOctree& tree, const OpacityRangeTable& emptiness);
  bool IsSolid(int level, int i, int j, int k) const
  {
    const std::array<int, 3>& d = this->Dims[level];
    return this->Solid[level][(std::size_t(k) * d[1] + j) * d[0] + i] != 0;
  }

private:
  std::vector<std::array<int, 3>> Dims;
  std::vector<std::vector<std::uint8_t>> Solid;
};

/// Emptiness inside a leaf: per leaf, the range of table entries of each of its slices along
/// one axis, the slice's part of the leaf's closed box widened by one voxel in the slice's
/// plane (what its samples, and the samples between it and the next slice, can read there).
/// The traversal skips a leaf's slice segment whose range (and, with samples between slices,
/// the range of the slice before it in the leaf) is transparent: exact, as skipping a node
/// is. The ranges depend on the data only, so a transfer-function edit keeps them.
///
/// Built lazily, leaf by leaf and axis by axis, by the first walk that renders the leaf
/// along that axis (LeafRecords' protocol, which it inherits: Obtain, with Store for the build).
/// Memory layout: LeafRecords' of LeafSize + 2 bytes a record, so that the leaves no walk along the
/// axis reaches take 1.25 bytes each, not 11.25. A record is the union of the leaf's slice ranges
/// in 256 steps of the table, then each slice's range in 16 steps of that union, 4 bits for its
/// lowest step and 4 for its highest, every step widened outward. A slice's range is so never
/// narrower than the truth, and no coarser than a sixteenth of what its leaf spans (or one step of
/// the table).
class LeafSliceRanges : public LeafRecords
{
public:
  /// Forgets every range, for a volume whose octree has `leafDims` leaves of `leafSize` voxels,
  /// its table `tableSize` entries.
  void Reset(const std::array<int, 3>& leafDims, int leafSize, int tableSize);
  /// Writes leaf `leaf`'s record along `axis` from its LeafSize slices' entries (inclusive;
  /// Lo above Hi: no visible value); the caller claimed it.
  void Store(int axis, std::size_t leaf, const EntryRange* slices);
  /// The entries that slice q of a record stands for: its range widened outward to the
  /// record's steps (Lo above Hi: none).
  EntryRange SliceEntries(const std::uint8_t* record, int q) const;
  /// Whether every entry slice q of a record stands for is transparent.
  bool IsTransparent(const OpacityRangeTable& empty, const std::uint8_t* record, int q) const
  {
    const EntryRange r = this->SliceEntries(record, q);
    return r.Lo > r.Hi || empty.IsTransparent(r.Lo, r.Hi);
  }

private:
  // The union's entries [lo, hi] and the size of its sixteenths, from a record's first two
  // bytes.
  void UnionSteps(const std::uint8_t* record, int& lo, int& hi, int& step) const;

  int Leaf = 8;
  TableSteps Steps; // of a record's union
};

/// A rectangle of cells of a slice, inclusive (X along the slice's u axis, Y along v); empty
/// when X0 > X1.
struct CellRect
{
  int X0 = 1, X1 = 0, Y0 = 1, Y1 = 0;
  bool IsEmpty() const { return this->X0 > this->X1 || this->Y0 > this->Y1; }
};

/// Emptiness inside a leaf's slices, for one transfer function: per leaf along one axis, the
/// rectangle of the cells whose samples may be visible, for each pair of neighbouring slices
/// that its segments sample between and for each of its slices alone. A cell is the square
/// between four voxels of a slice, which a bilinear sample in it reads; a cell of a slice is
/// visible when the range of the entries of its voxels, widened by one entry, is not
/// transparent, and a cell of a pair when that of its voxels on both slices is. The traversal
/// narrows a leaf's segments to the pixels whose rays meet those cells
/// (Traversal::NarrowToVisible), and takes the rectangles from here instead of scanning the
/// cells again in every frame.
///
/// The cells are a leaf's region: along u and v, the cells of its box and Margin more on each
/// side (clamped to the volume), enough for the samples between slices of every ray whose way
/// between two slices moves less than a voxel along u and v (every parallel view, whose
/// principal axis is the direction's largest component; most perspective rays). For a leaf
/// whose slices are [c0, c0 + LeafSize): pair p is slices c0 - 1 + p and c0 + p, p = 0 ..
/// LeafSize; slice q is slice c0 + q. The rectangles depend on which entries are transparent:
/// VolumeScene resets them when that changes.
///
/// Built lazily, leaf by leaf and axis by axis, by the first walk that narrows a segment of
/// the leaf along that axis (LeafRecords' protocol, which it inherits). Memory layout:
/// LeafRecords' of 2 (2
/// LeafSize + 1) bytes a record, two a rectangle, the pairs' then the slices': X0 and X1 in
/// the first byte's low and high nibble, Y0 and Y1 in the second's, in cells from the region's
/// first (a region is at most LeafSize + 2 Margin + 1 = 13 cells across).
class LeafVisibleCells : public LeafRecords
{
public:
  static constexpr int Margin = 2;

  /// Forgets every rectangle, for an octree of `leafDims` leaves of `leafSize` voxels.
  void Reset(const std::array<int, 3>& leafDims, int leafSize);
  /// Write pair p's or slice q's rectangle of leaf `leaf`'s record along `axis`, in cells from
  /// the region's first (each 0 .. 15, or empty); the caller claimed the leaf.
  void StorePair(int axis, std::size_t leaf, int p, const CellRect& r)
  {
    Encode(this->Record(axis, leaf) + 2 * p, r);
  }
  void StoreSlice(int axis, std::size_t leaf, int q, const CellRect& r)
  {
    Encode(this->Record(axis, leaf) + 2 * (this->Leaf + 1 + q), r);
  }
  /// Pair p's and slice q's rectangles of a record.
  static CellRect Pair(const std::uint8_t* record, int p) { return Decode(record + 2 * p); }
  CellRect Slice(const std::uint8_t* record, int q) const
  {
    return Decode(record + 2 * (this->Leaf + 1 + q));
  }

private:
  static void Encode(std::uint8_t* at, const CellRect& r);
  static CellRect Decode(const std::uint8_t* at)
  {
    return CellRect{ at[0] & 15, at[0] >> 4, at[1] & 15, at[1] >> 4 };
  }

  int Leaf = 8;
};

} // namespace slicecast
