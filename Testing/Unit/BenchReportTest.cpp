// The bench's quality-matched choice (Examples/slicecast/BenchReport.h): the fastest of
// SliceCast's settings whose images are at least as close to the reference as the
// fixed-point mapper's; reading a bench.jsonl back; the five-times table.
#include "BenchReport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

using namespace slicecast;

namespace
{

BenchRow Row(const std::string& renderer, double ms, std::vector<double> views, int threads = 1)
{
  BenchRow r;
  r.Case = "CASE";
  r.Image = "512x512";
  r.Renderer = renderer;
  r.Threads = threads;
  r.MedianMs = ms;
  r.ViewPSNR = views;
  double sum = 0.0;
  for (double v : views)
    sum += v;
  r.PSNR = sum / views.size();
  return r;
}

} // namespace

// Of the settings that match (mean at least the fixed-point mapper's, no view more than 0.5 dB
// below its), the fastest, wherever it stands on the ladder.
TEST(QualityMatched, ChoosesTheFastestSettingThatMatches)
{
  const BenchRow fixed = Row("fixedpoint", 100.0, { 39.0, 40.0, 41.0 });
  const std::vector<BenchRow> rows = {
    fixed, Row("slicecast-slices", 30.0, { 35.0, 36.0, 37.0 }), // below on average
    Row("slicecast-pi-slices", 80.0, { 41.0, 41.0, 41.5 }),     // matches
    Row("slicecast-nogl", 60.0, { 38.6, 41.0, 42.0 }),          // matches: view 0 0.4 dB below
    Row("slicecast-pi", 50.0, { 38.4, 42.0, 43.0 }),            // view 0 0.6 dB below
    Row("slicecast-sd0.5", 40.0, { 45.0, 45.0, 45.0 }, 2),      // another thread count
    Row("slicecast-sd0.25", 120.0, { 46.0, 46.0, 46.0 }),       // matches, slower
  };
  const BenchRow* chosen = QualityMatched(rows, fixed);
  ASSERT_NE(chosen, nullptr);
  EXPECT_EQ(chosen->Renderer, "slicecast-nogl");
}

// The settings that skip slices (SampleDistance 3 and 4) are on the ladder too: chosen where
// they match and are the fastest, passed over where a view falls too far below.
TEST(QualityMatched, CoarserSampleDistancesCount)
{
  const BenchRow fixed = Row("fixedpoint", 100.0, { 39.0, 40.0, 41.0 });
  std::vector<BenchRow> rows = { fixed, Row("slicecast-slices", 30.0, { 45.0, 45.0, 45.0 }),
    Row("slicecast-sd3", 20.0, { 41.0, 40.0, 40.6 }),   // matches: view 2 0.4 dB below
    Row("slicecast-sd4", 15.0, { 43.0, 42.0, 40.4 }) }; // view 2 0.6 dB below
  const BenchRow* chosen = QualityMatched(rows, fixed);
  ASSERT_NE(chosen, nullptr);
  EXPECT_EQ(chosen->Renderer, "slicecast-sd3");
  rows[3].ViewPSNR[2] = 40.5;
  chosen = QualityMatched(rows, fixed);
  ASSERT_NE(chosen, nullptr);
  EXPECT_EQ(chosen->Renderer, "slicecast-sd4");
}

// None matches, or the fixed-point mapper was not compared: no choice.
TEST(QualityMatched, NoneWhenNothingMatches)
{
  const BenchRow fixed = Row("fixedpoint", 100.0, { 45.0, 45.0 });
  const std::vector<BenchRow> rows = { fixed, Row("slicecast-slices", 30.0, { 40.0, 41.0 }),
    Row("slicecast-sd0.25", 120.0, { 44.0, 47.0 }) };
  EXPECT_EQ(QualityMatched(rows, fixed), nullptr);
  BenchRow uncompared = fixed;
  uncompared.ViewPSNR.clear();
  EXPECT_EQ(QualityMatched(rows, uncompared), nullptr);
}

// A bench.jsonl read back gives the rows RowJson wrote: the same fields, NaN quality (written
// as null) as NaN, the counters, the orbit of the first line, and the thread counts and
// renderers in the order they first appear.
TEST(ReadBenchRun, GivesBackTheRowsRowJsonWrote)
{
  BenchRow a = Row("slicecast-nogl", 61.25, { 41.5, 42.25 }, 2);
  a.Volume = "256x256x108 short";
  a.SSIM = 0.99;
  a.Counters = { { "samples", 5111247 }, { "leaves", 12 } };
  BenchRow b = Row("fixedpoint", 106.5, {}, 1);
  b.PSNR = std::nan("");
  b.SSIM = std::nan("");
  std::stringstream file;
  file << RowJson(a, 12, 3, "perspective").dump() << "\n"
       << RowJson(b, 12, 3, "perspective").dump() << "\n\n";
  BenchRun run;
  std::string error;
  ASSERT_TRUE(ReadBenchRun(file, run, error)) << error;
  ASSERT_EQ(run.Rows.size(), 2u);
  EXPECT_EQ(run.Orbit, "12 perspective views");
  EXPECT_EQ(run.Threads, (std::vector<int>{ 2, 1 }));
  EXPECT_EQ(run.Renderers, (std::vector<std::string>{ "slicecast-nogl", "fixedpoint" }));
  const BenchRow& r = run.Rows[0];
  EXPECT_EQ(r.Case, "CASE");
  EXPECT_EQ(r.Volume, a.Volume);
  EXPECT_EQ(r.Image, "512x512");
  EXPECT_EQ(r.Threads, 2);
  EXPECT_EQ(r.MedianMs, 61.25);
  EXPECT_EQ(r.PSNR, a.PSNR);
  EXPECT_EQ(r.SSIM, 0.99);
  EXPECT_EQ(r.ViewPSNR, a.ViewPSNR);
  EXPECT_EQ(r.Counters.at("samples").get<long>(), 5111247);
  EXPECT_TRUE(std::isnan(run.Rows[1].PSNR));
  EXPECT_TRUE(std::isnan(run.Rows[1].SSIM));
  EXPECT_TRUE(run.Rows[1].Counters.is_null());
}

// A line that is not a row stops the reading, with its number.
TEST(ReadBenchRun, NamesTheFirstBadLine)
{
  std::stringstream file;
  file << RowJson(Row("fixedpoint", 1.0, { 30.0 }), 12, 3, "parallel").dump() << "\n"
       << "{\"case\": \"BB\"}\n";
  BenchRun run;
  std::string error;
  EXPECT_FALSE(ReadBenchRun(file, run, error));
  EXPECT_EQ(error.rfind("line 2: ", 0), 0u) << error;
}

// The five-times table: the budget is the fixed-point mapper's time over five, the floor one
// sample per slice's time over it, and the lattice's samples are octree-3D's over SliceCast's at
// SampleDistance 1; a renderer not run leaves its columns at "-".
TEST(SamplingFloor, ComparesOneSamplePerSliceWithAFifthOfTheFixedPointTime)
{
  BenchRow fixed = Row("fixedpoint", 100.0, { 38.0 });
  BenchRow slices = Row("slicecast-slices", 30.0, { 33.0 });
  BenchRow lattice = Row("octree3d", 130.0, { 39.0 });
  lattice.Counters = { { "samples", 300 } };
  BenchRow nogl = Row("slicecast-nogl", 60.0, { 42.0 });
  nogl.Counters = { { "samples", 400 } };
  std::ostringstream table;
  WriteSamplingFloorTable(table, { fixed, slices, lattice, nogl }, { 1 });
  EXPECT_NE(table.str().find("| CASE | 512x512 | 1 | 100.0 | 38.0 | 20.0 | 30.0 | 1.50 | 33.0 | "
                             "39.0 | 0.75 |\n"),
    std::string::npos)
    << table.str();
  std::ostringstream alone;
  WriteSamplingFloorTable(alone, { fixed }, { 1 });
  EXPECT_NE(alone.str().find("| CASE | 512x512 | 1 | 100.0 | 38.0 | 20.0 | - | - | - | - | - |\n"),
    std::string::npos)
    << alone.str();
}
