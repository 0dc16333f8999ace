// RangeTree2D against a brute-force opaque mask.
#include "RangeTree2D.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

namespace
{

using slicecast::RangeTree2D;

// The obvious answer: a bool per pixel, scanned linearly over the clipped rectangle.
struct BruteForceMask
{
  int Width = 0;
  int Height = 0;
  std::vector<bool> Opaque;

  BruteForceMask(int width, int height)
    : Width(width)
    , Height(height)
    , Opaque(static_cast<std::size_t>(width) * height)
  {
  }

  long long Count(int x0, int y0, int x1, int y1) const
  {
    long long count = 0;
    for (int y = std::max(y0, 0); y < std::min(y1, Height); ++y)
      for (int x = std::max(x0, 0); x < std::min(x1, Width); ++x)
        count += Opaque[static_cast<std::size_t>(y) * Width + x];
    return count;
  }

  long long Area(int x0, int y0, int x1, int y1) const
  {
    const long long w = std::min(x1, Width) - std::max(x0, 0);
    const long long h = std::min(y1, Height) - std::max(y0, 0);
    return w > 0 && h > 0 ? w * h : 0;
  }
};

struct Size
{
  int Width;
  int Height;
};

// 1x1, single rows and columns, odd, non-power-of-two (VTK's 301x300) and
// power-of-two sizes, each with its own padding case.
const Size kSizes[] = { { 1, 1 }, { 1, 23 }, { 37, 1 }, { 2, 2 }, { 7, 5 }, { 33, 17 }, { 64, 64 },
  { 128, 32 }, { 301, 300 } };

// A random rectangle reaching up to a few pixels beyond every border, so some are
// clipped, some are empty or inverted, and some miss the image altogether.
void RandomRectangle(std::mt19937& rng, int width, int height, int r[4])
{
  std::uniform_int_distribution<int> xs(-3, width + 3), ys(-3, height + 3);
  r[0] = xs(rng);
  r[1] = ys(rng);
  r[2] = xs(rng);
  r[3] = ys(rng);
  if (rng() % 8 != 0) // mostly ordered corners, sometimes inverted ones
  {
    if (r[0] > r[2])
      std::swap(r[0], r[2]);
    if (r[1] > r[3])
      std::swap(r[1], r[3]);
  }
}

int Log2(int powerOfTwo)
{
  int log = 0;
  while ((1 << log) < powerOfTwo)
    ++log;
  return log;
}

// The core property: every query equals a linear scan, as pixels become opaque in
// random order, from an empty image to a full one.
TEST(RangeTree2D, MatchesBruteForceUnderRandomMarks)
{
  std::mt19937 rng(20000);
  for (const Size size : kSizes)
  {
    SCOPED_TRACE(testing::Message() << size.Width << "x" << size.Height);
    RangeTree2D tree;
    tree.Reset(size.Width, size.Height);
    BruteForceMask mask(size.Width, size.Height);
    std::vector<int> order(static_cast<std::size_t>(size.Width) * size.Height);
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);

    // Query at 0%, ~50%, ~90%, ~99% and 100% opaque.
    const std::size_t n = order.size();
    const std::size_t checkpoints[] = { 0, n / 2, n * 9 / 10, n * 99 / 100, n };
    std::size_t marked = 0;
    for (const std::size_t checkpoint : checkpoints)
    {
      for (; marked < checkpoint; ++marked)
      {
        const int pixel = order[marked];
        tree.MarkOpaque(pixel % size.Width, pixel / size.Width);
        mask.Opaque[pixel] = true;
      }
      for (int query = 0; query < 300; ++query)
      {
        int r[4];
        RandomRectangle(rng, size.Width, size.Height, r);
        const long long expected = mask.Count(r[0], r[1], r[2], r[3]);
        ASSERT_EQ(tree.CountOpaque(r[0], r[1], r[2], r[3]), expected)
          << r[0] << "," << r[1] << " - " << r[2] << "," << r[3];
        ASSERT_EQ(
          tree.IsOpaque(r[0], r[1], r[2], r[3]), expected == mask.Area(r[0], r[1], r[2], r[3]))
          << r[0] << "," << r[1] << " - " << r[2] << "," << r[3];
      }
    }
    EXPECT_EQ(tree.CountOpaque(0, 0, size.Width, size.Height),
      static_cast<long long>(size.Width) * size.Height);
  }
}

// A node is marked full when its last pixel is, and the climb stops at the first node
// the pixel does not fill: every order of marking must leave the same answers. Rows,
// columns and both reversed, each checked after every mark.
TEST(RangeTree2D, AnswersDoNotDependOnTheMarkingOrder)
{
  std::mt19937 rng(41);
  const int width = 33, height = 17;
  const int n = width * height;
  const auto rowMajor = [&](int i) { return i; };
  const auto columnMajor = [&](int i) { return (i % height) * width + i / height; };
  for (int order = 0; order < 4; ++order)
  {
    SCOPED_TRACE(order);
    RangeTree2D tree;
    tree.Reset(width, height);
    BruteForceMask mask(width, height);
    for (int i = 0; i < n; ++i)
    {
      const int k = order % 2 == 0 ? i : n - 1 - i;
      const int pixel = order < 2 ? rowMajor(k) : columnMajor(k);
      tree.MarkOpaque(pixel % width, pixel / width);
      mask.Opaque[pixel] = true;
      for (int query = 0; query < 20; ++query)
      {
        int r[4];
        RandomRectangle(rng, width, height, r);
        ASSERT_EQ(tree.IsOpaque(r[0], r[1], r[2], r[3]),
          mask.Count(r[0], r[1], r[2], r[3]) == mask.Area(r[0], r[1], r[2], r[3]))
          << "after " << i + 1 << " marks: " << r[0] << "," << r[1] << " - " << r[2] << "," << r[3];
      }
    }
    EXPECT_TRUE(tree.IsOpaque(0, 0, width, height));
  }
}

// Random queries are rarely all opaque; an opaque block tests the true answers and
// the one-pixel-wider rectangles around it test the off-by-one cases at its edges.
TEST(RangeTree2D, IsOpaqueExactlyOnAnOpaqueBlock)
{
  std::mt19937 rng(7);
  for (const Size size : kSizes)
  {
    SCOPED_TRACE(testing::Message() << size.Width << "x" << size.Height);
    for (int trial = 0; trial < 20; ++trial)
    {
      std::uniform_int_distribution<int> xs(0, size.Width - 1), ys(0, size.Height - 1);
      const int ax = xs(rng), bx = xs(rng), ay = ys(rng), by = ys(rng);
      const int x0 = std::min(ax, bx), x1 = std::max(ax, bx) + 1;
      const int y0 = std::min(ay, by), y1 = std::max(ay, by) + 1;
      RangeTree2D tree;
      tree.Reset(size.Width, size.Height);
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
          tree.MarkOpaque(x, y);

      EXPECT_TRUE(tree.IsOpaque(x0, y0, x1, y1));
      EXPECT_TRUE(tree.IsOpaque(x0, y0, x0 + 1, y0 + 1));
      EXPECT_TRUE(tree.IsOpaque(x1 - 1, y1 - 1, x1, y1));
      // Growing by one pixel on a side exposes a transparent pixel, unless the
      // border clips the growth away.
      EXPECT_EQ(tree.IsOpaque(x0 - 1, y0, x1, y1), x0 == 0);
      EXPECT_EQ(tree.IsOpaque(x0, y0 - 1, x1, y1), y0 == 0);
      EXPECT_EQ(tree.IsOpaque(x0, y0, x1 + 1, y1), x1 == size.Width);
      EXPECT_EQ(tree.IsOpaque(x0, y0, x1, y1 + 1), y1 == size.Height);
      EXPECT_EQ(tree.CountOpaque(-1, -1, size.Width + 1, size.Height + 1),
        static_cast<long long>(x1 - x0) * (y1 - y0));
    }
  }
}

// Line (B) must never skip a node whose footprint has visible pixels, and must
// skip every empty footprint: empty, inverted and outside rectangles are opaque.
TEST(RangeTree2D, EmptyRectanglesAreOpaque)
{
  RangeTree2D tree;
  tree.Reset(301, 300);
  EXPECT_FALSE(tree.IsOpaque(0, 0, 301, 300));
  EXPECT_FALSE(tree.IsOpaque(-100, -100, 1, 1));
  EXPECT_TRUE(tree.IsOpaque(5, 5, 5, 9));       // zero width
  EXPECT_TRUE(tree.IsOpaque(5, 5, 9, 5));       // zero height
  EXPECT_TRUE(tree.IsOpaque(9, 9, 5, 5));       // inverted
  EXPECT_TRUE(tree.IsOpaque(301, 0, 400, 300)); // right of the image
  EXPECT_TRUE(tree.IsOpaque(0, -10, 301, 0));   // above the image
  EXPECT_TRUE(tree.IsOpaque(-5, -5, 0, 0));
  EXPECT_EQ(tree.CountOpaque(9, 9, 5, 5), 0);
  EXPECT_EQ(tree.Decompose(301, 0, 400, 300).StandardRectangles, 0);

  RangeTree2D none;
  none.Reset(0, 0);
  EXPECT_TRUE(none.IsOpaque(0, 0, 10, 10));
  EXPECT_EQ(none.CountOpaque(-10, -10, 10, 10), 0);
}

// A full image is opaque under any rectangle, however far it sticks out.
TEST(RangeTree2D, ClipsRectanglesAtBorders)
{
  for (const Size size : kSizes)
  {
    RangeTree2D tree;
    tree.Reset(size.Width, size.Height);
    for (int y = 0; y < size.Height; ++y)
      for (int x = 0; x < size.Width; ++x)
        tree.MarkOpaque(x, y);
    EXPECT_TRUE(tree.IsOpaque(-1000, -1000, 100000, 100000));
    EXPECT_TRUE(tree.IsOpaque(size.Width - 1, size.Height - 1, size.Width + 5, size.Height + 5));
    EXPECT_EQ(tree.CountOpaque(-1000, -1000, 100000, 100000),
      static_cast<long long>(size.Width) * size.Height);
    EXPECT_EQ(tree.CountOpaque(size.Width - 1, -3, size.Width + 3, size.Height + 3), size.Height);
  }
}

// The speed claim of section 3.2: a query splits into O(log W * log H) disjoint
// standard rectangles that tile it exactly (at most 2 log P per dimension).
TEST(RangeTree2D, DecomposesIntoFewStandardRectangles)
{
  std::mt19937 rng(3);
  for (const Size size : kSizes)
  {
    SCOPED_TRACE(testing::Message() << size.Width << "x" << size.Height);
    RangeTree2D tree;
    tree.Reset(size.Width, size.Height);
    BruteForceMask mask(size.Width, size.Height);
    int padded[2] = { 1, 1 };
    while (padded[0] < size.Width)
      padded[0] *= 2;
    while (padded[1] < size.Height)
      padded[1] *= 2;
    const int bound = std::max(1, 2 * Log2(padded[0])) * std::max(1, 2 * Log2(padded[1]));
    int largest = 0;
    for (int query = 0; query < 2000; ++query)
    {
      int r[4];
      RandomRectangle(rng, size.Width, size.Height, r);
      const RangeTree2D::Decomposition d = tree.Decompose(r[0], r[1], r[2], r[3]);
      ASSERT_EQ(d.Area, mask.Area(r[0], r[1], r[2], r[3]));
      ASSERT_LE(d.StandardRectangles, bound);
      largest = std::max(largest, d.StandardRectangles);
    }
    // The whole image is one standard rectangle only when it fills its padding.
    if (padded[0] == size.Width && padded[1] == size.Height)
    {
      EXPECT_EQ(tree.Decompose(0, 0, size.Width, size.Height).StandardRectangles, 1);
    }
    if (size.Width == 301)
    {
      EXPECT_GT(largest, 50) << "random queries too easy to exercise the bound";
    }
  }
}

// Frames reuse the tree: Reset must clear every node and keep the memory.
TEST(RangeTree2D, ResetClearsAndReusesMemory)
{
  RangeTree2D tree;
  tree.Reset(512, 512);
  const std::size_t bytes = tree.MemoryBytes();
  EXPECT_EQ(bytes, 128u * 1024); // 2*512 x 2*512 bits
  for (int i = 0; i < 512; ++i)
    tree.MarkOpaque(i, (i * 7) % 512);
  EXPECT_EQ(tree.CountOpaque(0, 0, 512, 512), 512);

  tree.Reset(512, 512);
  EXPECT_EQ(tree.CountOpaque(0, 0, 512, 512), 0);
  EXPECT_EQ(tree.MemoryBytes(), bytes);
  tree.MarkOpaque(3, 5); // a pixel marked last frame may be marked again
  EXPECT_TRUE(tree.IsOpaque(3, 5, 4, 6));

  tree.Reset(301, 300); // pads to 512x512 as well
  EXPECT_EQ(tree.Width(), 301);
  EXPECT_EQ(tree.Height(), 300);
  EXPECT_EQ(tree.CountOpaque(0, 0, 301, 300), 0);
  EXPECT_EQ(tree.MemoryBytes(), bytes);
  tree.Reset(100, 7);
  EXPECT_EQ(tree.MemoryBytes(), bytes);
  EXPECT_EQ(tree.CountOpaque(0, 0, 100, 7), 0);
}

#ifndef NDEBUG
// A pixel is closed once: a second mark means its ray went on after it was closed,
// which debug builds catch.
TEST(RangeTree2DDeathTest, MarkingTwiceAsserts)
{
  testing::FLAGS_gtest_death_test_style = "threadsafe";
  RangeTree2D tree;
  tree.Reset(4, 4);
  tree.MarkOpaque(1, 2);
  EXPECT_DEATH(tree.MarkOpaque(1, 2), "twice");
}
#endif

} // namespace
