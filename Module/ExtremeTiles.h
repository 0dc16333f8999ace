// Space leaping for maximum and minimum intensity projection: what the rays of a footprint
// have reached so far, kept per tile of pixels.
#pragma once

#include <algorithm>
#include <climits>
#include <cstdint>
#include <vector>

namespace slicecast
{

/// Per pixel of a band, the extreme table entry its ray has reached (the largest for maximum
/// intensity, the smallest for minimum), and per tile of 8 x 8 pixels the least advanced of
/// them, so that an octree node whose entries cannot go beyond any of its footprint's pixels
/// is skipped without changing a pixel: the front-to-back walk meets bright structures early
/// and then skips what lies behind them.
///
/// Memory layout: entries are stored as keys, the entry for maximum and minus the entry for
/// minimum, so that "beyond" is always "greater"; INT_MIN for a pixel with no sample yet. A
/// tile's bound is the least key of its pixels, recomputed when asked after one of its pixels
/// rose (dirty flag): a query costs its tiles, not its pixels.
class ExtremeTiles
{
public:
  static constexpr int Tile = 8;

  void Reset(int width, int height, bool maximum)
  {
    this->Width = width;
    this->Height = height;
    this->Maximum = maximum;
    this->TilesX = (width + Tile - 1) / Tile;
    this->TilesY = (height + Tile - 1) / Tile;
    this->Keys.assign(std::size_t(width) * height, INT_MIN);
    this->Bounds.assign(std::size_t(this->TilesX) * this->TilesY, INT_MIN);
    this->Dirty.assign(this->Bounds.size(), 0);
  }

  /// Pixel (s, t) of the band has reached table entry `entry`.
  void Reach(int s, int t, int entry)
  {
    const int key = this->Maximum ? entry : -entry;
    int& k = this->Keys[std::size_t(t) * this->Width + s];
    if (key > k)
    {
      k = key;
      this->Dirty[std::size_t(t / Tile) * this->TilesX + s / Tile] = 1;
    }
  }

  /// Whether no sample with entries in [lo, hi] can change a pixel of [x0, x1) x [y0, y1):
  /// every pixel there has already reached them. (A sample of the pixel's own entry may move
  /// its extreme value within that entry, but a pixel that is the classification of the entry
  /// alone stays as it is.) `strict`: every pixel has gone beyond them, for pixels that
  /// depend on more than the entry (dependent components keep the tuple at the extreme).
  bool CannotChange(int x0, int y0, int x1, int y1, int lo, int hi, bool strict = false)
  {
    const int key = this->Maximum ? hi : -lo;
    x0 = std::max(x0, 0), y0 = std::max(y0, 0);
    x1 = std::min(x1, this->Width), y1 = std::min(y1, this->Height);
    if (x0 >= x1 || y0 >= y1)
      return true;
    for (int ty = y0 / Tile; ty <= (y1 - 1) / Tile; ++ty)
      for (int tx = x0 / Tile; tx <= (x1 - 1) / Tile; ++tx)
        if (strict ? this->Bound(tx, ty) <= key : this->Bound(tx, ty) < key)
          return false;
    return true;
  }

private:
  int Bound(int tx, int ty)
  {
    const std::size_t i = std::size_t(ty) * this->TilesX + tx;
    if (this->Dirty[i])
    {
      int least = INT_MAX;
      const int y1 = std::min(this->Height, (ty + 1) * Tile),
                x1 = std::min(this->Width, (tx + 1) * Tile);
      for (int y = ty * Tile; y < y1; ++y)
        for (int x = tx * Tile; x < x1; ++x)
          least = std::min(least, this->Keys[std::size_t(y) * this->Width + x]);
      this->Bounds[i] = least;
      this->Dirty[i] = 0;
    }
    return this->Bounds[i];
  }

  int Width = 0, Height = 0, TilesX = 0, TilesY = 0;
  bool Maximum = true;
  std::vector<int> Keys;
  std::vector<int> Bounds;
  std::vector<std::uint8_t> Dirty;
};

} // namespace slicecast
