// `slicecast bench`: the paper's Table 1, side by side, with every peer on this machine.
#ifndef SliceCast_BenchCommand_h
#define SliceCast_BenchCommand_h

#include <string>
#include <vector>

namespace CLI
{
class App;
}

namespace slicecast
{

struct BenchOptions
{
  std::string Output = "bench-results"; // folder for bench.jsonl, bench.md, bench.svg
  std::vector<int> Sizes = { 256, 512 };
  std::vector<int> Threads = { 1, 2 };
  int Views = 12;         // orbit views per case, azimuth steps of 360 / Views
  int ReferenceViews = 2; // views that get a reference image and PSNR / SSIM
  int Rounds = 3;         // timing rounds, the renderers taking turns; rows give their median
  std::vector<std::string> Cases;     // empty: all
  std::vector<std::string> Renderers; // empty: all
  int PhantomShrink = 1;              // the Visible-Human-sized phantom divided by this
  bool Scale = false;       // the scale and latency table instead of the cases (BenchScale.h)
  bool Perspective = false; // a perspective orbit, VTK's default camera (VolPack left out)
  std::string TablesFrom;   // a bench.jsonl: only its tables and picture, rendering nothing
};

/// Declares the command's options on `command` (CLI11), each with its help text and its
/// check, writing into `options`.
void AddBenchOptions(CLI::App& command, BenchOptions& options);
int RunBench(const BenchOptions& options);

} // namespace slicecast

#endif
