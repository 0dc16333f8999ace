// The bench's quality-matched choice (Examples/slicecast/BenchReport.h): the fastest of
// SliceCast's settings whose images are at least as close to the reference as the
// fixed-point mapper's.
#include "BenchReport.h"

#include <gtest/gtest.h>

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
