#include "LeafRecords.h"

#include <thread>

namespace slicecast
{

void LeafRecords::Reset(const std::array<int, 3>& leafDims, std::size_t recordBytes)
{
  const std::lock_guard<std::mutex> lock(this->Lock);
  this->Leaves = std::size_t(leafDims[0]) * leafDims[1] * leafDims[2];
  this->LeafDims = leafDims;
  for (int a = 0; a < 3; ++a)
    this->BrickDims[a] = (leafDims[a] + 1) / 2;
  this->Size = recordBytes;
  for (PerAxis& a : this->Axes)
  {
    a.State.reset();
    a.Bricks.reset();
    a.Chunks.clear();
    a.ChunkBricksUsed = 0;
  }
}

void LeafRecords::Prepare(int axis)
{
  const std::lock_guard<std::mutex> lock(this->Lock);
  PerAxis& a = this->Axes[axis];
  if (a.State)
    return;
  const std::size_t bytes = (this->Leaves + 3) / 4;
  const std::size_t bricks = this->BrickCount();
  a.Bricks = std::make_unique<std::atomic<std::uint8_t*>[]>(bricks);
  for (std::size_t i = 0; i < bricks; ++i)
    a.Bricks[i].store(nullptr, std::memory_order_relaxed);
  a.State = std::make_unique<std::atomic<std::uint8_t>[]>(bytes);
  for (std::size_t i = 0; i < bytes; ++i)
    a.State[i].store(0, std::memory_order_relaxed);
}

std::size_t LeafRecords::BrickOf(std::size_t leaf, int& slot) const
{
  const std::size_t d0 = std::size_t(this->LeafDims[0]), d1 = std::size_t(this->LeafDims[1]);
  const std::size_t i = leaf % d0, j = leaf / d0 % d1, k = leaf / d0 / d1;
  slot = static_cast<int>((i & 1) | (j & 1) << 1 | (k & 1) << 2);
  return ((k / 2) * std::size_t(this->BrickDims[1]) + j / 2) * std::size_t(this->BrickDims[0]) +
    i / 2;
}

std::uint8_t* LeafRecords::Record(int axis, std::size_t leaf) const
{
  int slot = 0;
  const std::size_t brick = this->BrickOf(leaf, slot);
  std::uint8_t* records = this->Axes[axis].Bricks[brick].load(std::memory_order_acquire);
  return records + std::size_t(slot) * this->Size;
}

const std::uint8_t* LeafRecords::Ready(int axis, std::size_t leaf) const
{
  const PerAxis& a = this->Axes[axis];
  const unsigned state = a.State[leaf / 4].load(std::memory_order_acquire) >> (2 * (leaf % 4)) & 3u;
  return state == Built ? this->Record(axis, leaf) : nullptr;
}

bool LeafRecords::Claim(int axis, std::size_t leaf)
{
  PerAxis& a = this->Axes[axis];
  std::atomic<std::uint8_t>& byte = a.State[leaf / 4];
  const int shift = 2 * int(leaf % 4);
  std::uint8_t old = byte.load(std::memory_order_relaxed);
  if ((old >> shift & 3u) != 0)
    return false;
  // The brick's records, on the first claim of any of its leaves, and before the leaf is
  // marked: an allocation that throws (std::bad_alloc) leaves the leaf unclaimed, so that no
  // walk waits on it for ever.
  int slot = 0;
  std::atomic<std::uint8_t*>& records = a.Bricks[this->BrickOf(leaf, slot)];
  if (!records.load(std::memory_order_acquire))
  {
    const std::lock_guard<std::mutex> lock(this->Lock);
    if (!records.load(std::memory_order_relaxed))
    {
      const std::size_t brickBytes = this->BrickBytes();
      if (a.Chunks.empty() || a.ChunkBricksUsed == ChunkBricks)
      {
        a.Chunks.push_back(std::make_unique<std::uint8_t[]>(ChunkBricks * brickBytes));
        a.ChunkBricksUsed = 0;
      }
      records.store(
        a.Chunks.back().get() + a.ChunkBricksUsed++ * brickBytes, std::memory_order_release);
    }
  }
  // The leaf's two bits from 0 (not built) to Building, the other three leaves' as they are.
  do
  {
    if ((old >> shift & 3u) != 0)
      return false;
  } while (!byte.compare_exchange_weak(old, static_cast<std::uint8_t>(old | Building << shift),
    std::memory_order_acq_rel, std::memory_order_relaxed));
  return true;
}

const std::uint8_t* LeafRecords::Await(int axis, std::size_t leaf) const
{
  const std::uint8_t* ready = this->Ready(axis, leaf);
  for (; !ready; ready = this->Ready(axis, leaf))
    std::this_thread::yield();
  return ready;
}

void LeafRecords::Publish(int axis, std::size_t leaf)
{
  // Building (01) to Built (11); what the claimer wrote is seen by whoever sees the bit.
  this->Axes[axis].State[leaf / 4].fetch_or(
    static_cast<std::uint8_t>(Built << 2 * int(leaf % 4)), std::memory_order_release);
}

std::size_t LeafRecords::Bytes() const
{
  const std::lock_guard<std::mutex> lock(this->Lock);
  std::size_t bytes = 0;
  for (const PerAxis& a : this->Axes)
    if (a.State)
      bytes += (this->Leaves + 3) / 4 + this->BrickCount() * sizeof(std::uint8_t*) +
        a.Chunks.size() * ChunkBricks * this->BrickBytes();
  return bytes;
}

} // namespace slicecast
