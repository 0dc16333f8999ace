// Records of a fixed size per octree leaf and principal axis, built lazily by the walks that
// need them: what LeafSliceRanges and LeafVisibleCells keep.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

namespace slicecast
{

/// Per principal axis and leaf, a record of RecordBytes() bytes, written once by the first walk
/// that needs it and read by every walk after it.
///
/// The protocol: a walk that finds a leaf's record not Ready Claims it; the one caller for which
/// Claim is true writes the record (Record) and Publishes it; a walk for which Claim is false
/// waits for it (Await), so that what the walks do with the records does not depend on the
/// threads' timing; Obtain does all of it, given the build. Reset (and Prepare's first call for
/// an axis) must not run while a walk does.
///
/// Memory layout: per axis, on its first use (Prepare), two bits of state per leaf and a
/// pointer per brick of 2 x 2 x 2 leaves; a brick's eight records are allocated, in chunks of
/// bricks, when a walk first claims one of its leaves, so that the leaves no walk along the axis
/// reaches (empty space around the data, the inside behind an opaque surface) take 1.25 bytes
/// each, not 1.25 + RecordBytes().
class LeafRecords
{
public:
  /// Forgets every record, for an octree of `leafDims` leaves and records of `recordBytes`.
  void Reset(const std::array<int, 3>& leafDims, std::size_t recordBytes);
  /// Makes room for the records along `axis` (on its first use); any thread.
  void Prepare(int axis);
  /// Leaf `leaf`'s record along `axis` once published, or null.
  const std::uint8_t* Ready(int axis, std::size_t leaf) const;
  /// True for the one caller that is to build leaf `leaf` along `axis`: it writes Record and
  /// calls Publish. Allocates the records of the leaf's brick on its first claim; where that
  /// throws std::bad_alloc the leaf stays unclaimed, so that no other walk awaits it.
  bool Claim(int axis, std::size_t leaf);
  /// Leaf `leaf`'s record along `axis` once the thread that claimed it publishes it.
  const std::uint8_t* Await(int axis, std::size_t leaf) const;
  /// Leaf `leaf`'s record along `axis`, to write; the caller claimed it.
  std::uint8_t* Record(int axis, std::size_t leaf) const;
  void Publish(int axis, std::size_t leaf);
  /// Leaf `leaf`'s record along `axis`, whichever walk builds it: the published record; or,
  /// for the one caller that claims it, the record that `build()` writes (through Record or
  /// the derived class's stores) and this then publishes; or, for the others, the record
  /// that the claimer publishes (Await).
  template <class Build>
  const std::uint8_t* Obtain(int axis, std::size_t leaf, Build&& build)
  {
    if (const std::uint8_t* ready = this->Ready(axis, leaf))
      return ready;
    if (!this->Claim(axis, leaf))
      return this->Await(axis, leaf);
    build();
    this->Publish(axis, leaf);
    return this->Ready(axis, leaf);
  }
  /// Bytes held: the state, the bricks' pointers and the chunks of records, of every axis.
  std::size_t Bytes() const;
  std::size_t RecordBytes() const { return this->Size; }

private:
  struct PerAxis
  {
    // Two bits a leaf, four leaves a byte (leaf l at bits 2 (l % 4)): 0 not built, Building,
    // Built.
    std::unique_ptr<std::atomic<std::uint8_t>[]> State;
    // Per brick (x fastest), its eight records, or null until a leaf of it is claimed. Set
    // once, under Lock, before the claimer stores the leaf's record and publishes it.
    std::unique_ptr<std::atomic<std::uint8_t*>[]> Bricks;
    std::vector<std::unique_ptr<std::uint8_t[]>> Chunks; // under Lock
    std::size_t ChunkBricksUsed = 0;                     // of the last chunk; under Lock
  };
  std::array<PerAxis, 3> Axes;
  mutable std::mutex Lock;
  std::size_t BrickBytes() const { return 8 * this->Size; }
  std::size_t BrickCount() const
  {
    return std::size_t(this->BrickDims[0]) * this->BrickDims[1] * this->BrickDims[2];
  }
  // Leaf `leaf`'s brick and its place among the brick's eight.
  std::size_t BrickOf(std::size_t leaf, int& slot) const;
  static constexpr unsigned Building = 1, Built = 3;
  static constexpr std::size_t ChunkBricks = 256;

  std::size_t Leaves = 0;
  std::size_t Size = 1;
  std::array<int, 3> LeafDims = { 0, 0, 0 };
  std::array<int, 3> BrickDims = { 0, 0, 0 };
};

} // namespace slicecast
