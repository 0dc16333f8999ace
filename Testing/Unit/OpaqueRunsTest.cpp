// OpaqueRuns against a linear scan of a brute-force opaque mask.
#include "OpaqueRuns.h"

#include <gtest/gtest.h>

#include <numeric>
#include <random>
#include <vector>

namespace
{

using slicecast::OpaqueRuns;

struct Size
{
  int Width;
  int Height;
};

// 1x1, single rows and columns, odd, non-power-of-two and power-of-two sizes.
const Size kSizes[] = { { 1, 1 }, { 1, 23 }, { 37, 1 }, { 7, 5 }, { 64, 64 }, { 301, 300 } };

int BruteForceNextOpen(const std::vector<bool>& opaque, int width, int x, int y)
{
  while (x < width && opaque[static_cast<std::size_t>(y) * width + x])
    ++x;
  return x;
}

// The core property: NextOpen equals a linear scan at every stage, with marks and
// queries interleaved in random order so that runs grow across word boundaries.
TEST(OpaqueRuns, MatchesBruteForceUnderRandomMarks)
{
  std::mt19937 rng(11);
  for (const Size size : kSizes)
  {
    SCOPED_TRACE(testing::Message() << size.Width << "x" << size.Height);
    OpaqueRuns runs;
    runs.Reset(size.Width, size.Height);
    std::vector<bool> opaque(static_cast<std::size_t>(size.Width) * size.Height);
    std::vector<int> order(opaque.size());
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);
    std::uniform_int_distribution<int> xs(0, size.Width), ys(0, size.Height - 1);

    for (const int pixel : order)
    {
      runs.MarkOpaque(pixel % size.Width, pixel / size.Width);
      opaque[pixel] = true;
      for (int query = 0; query < 4; ++query)
      {
        const int x = xs(rng), y = ys(rng);
        ASSERT_EQ(runs.NextOpen(x, y), BruteForceNextOpen(opaque, size.Width, x, y))
          << "x=" << x << " y=" << y;
      }
    }
    for (int y = 0; y < size.Height; ++y)
      for (int x = 0; x <= size.Width; ++x)
        ASSERT_EQ(runs.NextOpen(x, y), size.Width);
  }
}

// IsOpaque is what was marked, whatever queries ran between the marks.
TEST(OpaqueRuns, IsOpaqueMatchesMarks)
{
  std::mt19937 rng(5);
  OpaqueRuns runs;
  runs.Reset(301, 300);
  std::vector<bool> opaque(301 * 300);
  for (int i = 0; i < 40000; ++i)
  {
    const int x = static_cast<int>(rng() % 301), y = static_cast<int>(rng() % 300);
    runs.MarkOpaque(x, y);
    opaque[y * 301 + x] = true;
    runs.NextOpen(static_cast<int>(rng() % 302), y);
  }
  for (int y = 0; y < 300; ++y)
    for (int x = 0; x < 301; ++x)
      ASSERT_EQ(runs.IsOpaque(x, y), opaque[y * 301 + x]) << x << "," << y;
}

// The renderer's loop: scan [x0, x1) visiting only open pixels, marking some of
// them opaque as they saturate; each open pixel is visited once, in order.
TEST(OpaqueRuns, ScanVisitsExactlyTheOpenPixels)
{
  std::mt19937 rng(9);
  const int width = 301, height = 300;
  OpaqueRuns runs;
  runs.Reset(width, height);
  std::vector<bool> opaque(width * height);
  for (int pass = 0; pass < 30; ++pass)
  {
    const int y = static_cast<int>(rng() % height);
    int x0 = static_cast<int>(rng() % (width + 1)), x1 = static_cast<int>(rng() % (width + 1));
    if (x0 > x1)
      std::swap(x0, x1);
    std::vector<int> expected, visited;
    for (int x = x0; x < x1; ++x)
      if (!opaque[y * width + x])
        expected.push_back(x);
    for (int x = runs.NextOpen(x0, y); x < x1; x = runs.NextOpen(x + 1, y))
    {
      visited.push_back(x);
      if (rng() % 3 != 0) // this ray saturated
      {
        runs.MarkOpaque(x, y);
        opaque[y * width + x] = true;
      }
    }
    ASSERT_EQ(visited, expected) << "pass " << pass << " row " << y;
  }
}

// The end of an open run is the first opaque pixel at or after it (or the limit), for runs
// of every length against the four-at-a-time comparison and its tail.
TEST(OpaqueRuns, OpenRunEndMatchesBruteForce)
{
  std::mt19937 rng(17);
  const int width = 203, height = 7;
  OpaqueRuns runs;
  runs.Reset(width, height);
  std::vector<bool> opaque(width * height);
  for (int i = 0; i < 300; ++i)
  {
    const int x = static_cast<int>(rng() % width), y = static_cast<int>(rng() % height);
    runs.MarkOpaque(x, y);
    opaque[y * width + x] = true;
  }
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
    {
      if (opaque[y * width + x])
        continue;
      for (int limit = x; limit <= width; limit += 1 + static_cast<int>(rng() % 5))
      {
        int expected = x;
        while (expected < limit && !opaque[y * width + expected])
          ++expected;
        ASSERT_EQ(runs.OpenRunEnd(x, limit, y), expected)
          << "row " << y << " pixel " << x << " limit " << limit;
      }
    }
}

// Marking twice must neither break the structure nor skip the neighbour.
TEST(OpaqueRuns, MarkOpaqueIsIdempotent)
{
  OpaqueRuns runs;
  runs.Reset(10, 1);
  runs.MarkOpaque(3, 0);
  runs.MarkOpaque(4, 0);
  EXPECT_EQ(runs.NextOpen(3, 0), 5);
  runs.MarkOpaque(3, 0);
  runs.MarkOpaque(4, 0);
  EXPECT_EQ(runs.NextOpen(3, 0), 5);
  EXPECT_EQ(runs.NextOpen(2, 0), 2);
  EXPECT_EQ(runs.NextOpen(5, 0), 5);
  EXPECT_TRUE(runs.IsOpaque(4, 0));
  EXPECT_FALSE(runs.IsOpaque(5, 0));
  EXPECT_EQ(runs.NextOpen(10, 0), 10); // the end of a scan
}

// Rows are independent: a run must not spill into the next scanline.
TEST(OpaqueRuns, RowsDoNotShareRuns)
{
  OpaqueRuns runs;
  runs.Reset(4, 3);
  for (int x = 0; x < 4; ++x)
    runs.MarkOpaque(x, 1);
  EXPECT_EQ(runs.NextOpen(0, 1), 4);
  EXPECT_EQ(runs.NextOpen(0, 0), 0);
  EXPECT_EQ(runs.NextOpen(0, 2), 0);
  runs.MarkOpaque(3, 0);
  EXPECT_EQ(runs.NextOpen(3, 0), 4);
  EXPECT_EQ(runs.NextOpen(0, 2), 0);
}

// Frames reuse the structure: Reset must reopen every pixel and keep the memory.
TEST(OpaqueRuns, ResetClearsAndReusesMemory)
{
  OpaqueRuns runs;
  runs.Reset(512, 512);
  const std::size_t bytes = runs.MemoryBytes();
  EXPECT_EQ(bytes, 8u * (512 / 64 + 1) * 512); // a sentinel bit past each row
  for (int y = 0; y < 512; ++y)
    for (int x = 0; x < 512; x += 1 + y % 3)
      runs.MarkOpaque(x, y);
  runs.NextOpen(0, 0);
  runs.Reset(512, 512);
  EXPECT_EQ(runs.MemoryBytes(), bytes);
  for (int y = 0; y < 512; ++y)
    for (int x = 0; x < 512; ++x)
      ASSERT_FALSE(runs.IsOpaque(x, y));
  runs.Reset(301, 300);
  EXPECT_EQ(runs.MemoryBytes(), bytes);
  EXPECT_EQ(runs.Width(), 301);
  EXPECT_EQ(runs.NextOpen(300, 299), 300);
  EXPECT_EQ(runs.NextOpen(301, 299), 301);
}

} // namespace
