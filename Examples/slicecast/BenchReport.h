// What `slicecast bench` writes: a JSON line per measurement, the paper's table in Markdown,
// and a picture of time per frame and of speed against quality.
#ifndef SliceCast_BenchReport_h
#define SliceCast_BenchReport_h

#include "FrameCounters.h"

#include <nlohmann/json.hpp>

#include <istream>
#include <ostream>
#include <string>
#include <vector>

namespace slicecast
{

/// One case, image size, renderer and thread count: its median time over the rounds and its
/// mean quality over the compared views (NaN where no view was compared), with the engine's
/// counters of its first view where the renderer has them.
struct BenchRow
{
  std::string Case, Volume, Image, Renderer;
  int Threads = 1;
  double MedianMs = 0.0, PSNR = 0.0, SSIM = 0.0;
  nlohmann::ordered_json Counters; // null where the renderer has none
  std::vector<double> ViewPSNR;    // per compared view, in the order of the views
};

/// SliceCast's settings that the quality-matched table chooses from: the bench's renderer
/// names (all RenderImage, with no window), roughly cheapest first.
const std::vector<std::string>& QualityLadder();

/// The quality-matched choice for one case, image size and thread count: the fastest
/// renderer of QualityLadder (the least median time) whose PSNR against the reference is at
/// least `fixed`'s on average and no more than 0.5 dB below it on any compared view; null when
/// none is (or nothing was compared).
const BenchRow* QualityMatched(const std::vector<BenchRow>& rows, const BenchRow& fixed);

/// Counters as a JSON object, `fields` of FrameCounters::Fields by name (all when empty).
nlohmann::ordered_json CountersJson(
  const FrameCounters& counters, const std::vector<std::string>& fields = {});

/// The row as one JSON object (a line of bench.jsonl); `views`, `rounds` and the orbit's
/// `projection` ("parallel" or "perspective") as run.
nlohmann::ordered_json RowJson(
  const BenchRow& row, int views, int rounds, const std::string& projection);

/// What a bench.jsonl holds: its rows, in the file's order, and the orbit they were timed over
/// ("12 parallel views", from the first line's `views` and `projection`).
struct BenchRun
{
  std::vector<BenchRow> Rows;
  std::string Orbit;
  std::vector<int> Threads;           // the thread counts, in their first rows' order
  std::vector<std::string> Renderers; // likewise
};

/// Reads the lines of a bench.jsonl (RowJson's objects; null quality is NaN). Returns false,
/// with `error` (the line's number and what is wrong with it), at the first line that is not
/// such an object.
bool ReadBenchRun(std::istream& in, BenchRun& run, std::string& error);

/// bench.md: per thread count, one row per case and image size with every renderer's time,
/// the speed-ups and the PSNRs; then the quality-matched table: per case, image size and
/// thread count, SliceCast at QualityMatched's settings against the fixed-point mapper at
/// its defaults; then WriteSamplingFloorTable. `orbit` says what the medians are over ("12
/// parallel views").
void WriteBenchTable(const std::string& path, const std::vector<BenchRow>& rows,
  const std::vector<int>& threads, const std::string& orbit);

/// The quality-matched table (Markdown): per thread count and case and image size the
/// fixed-point mapper has a compared view of, SliceCast at QualityMatched's settings.
void WriteQualityMatchedTable(std::ostream& out, const std::vector<BenchRow>& rows,
  const std::vector<int>& threads, const std::string& orbit);

/// What five times the fixed-point mapper's speed asks (Markdown): per thread count, case and
/// image size the fixed-point mapper was timed on, its time over five against SliceCast's
/// cheapest sampling, one sample per slice (slicecast-slices), with that sampling's PSNR; and
/// octree-3D's samples, a regular lattice at 1 world unit along every ray (the fixed-point
/// mapper's default step), with its PSNR and its sample count over SliceCast's at
/// SampleDistance 1 (slicecast-nogl), from their counters of the first view.
void WriteSamplingFloorTable(
  std::ostream& out, const std::vector<BenchRow>& rows, const std::vector<int>& threads);

/// bench.svg: median ms per frame per case and renderer (log scale), and ms against PSNR.
void WriteBenchSVG(const std::string& path, const std::vector<BenchRow>& rows,
  const std::vector<std::string>& renderers);

} // namespace slicecast

#endif
