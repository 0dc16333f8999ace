// A progress bar for the slicecast tool's long work (orbits, benchmarks, loads), drawn on
// stderr only when stderr is a terminal. Piped or redirected, nothing is drawn: stdout and
// stderr carry only the tool's ordinary lines, which scripts read.
#ifndef SliceCast_Progress_h
#define SliceCast_Progress_h

#include <chrono>
#include <string>

namespace slicecast
{

class ProgressBar
{
public:
  /// A bar labelled `label` (e.g. "rendering"), drawn where stderr is a terminal.
  explicit ProgressBar(std::string label);
  /// Clears the bar's line.
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  /// Draws the bar at `fraction` (0 to 1) with `detail` after it (e.g. "frame 3/8"); at
  /// most 20 times a second, and always at 1.
  void Update(double fraction, const std::string& detail = "");
  /// Clears the bar's line, so that ordinary output can follow (Update draws it again).
  void Clear();

  /// Whether bars are drawn: stderr is a terminal and SLICECAST_NO_PROGRESS is unset.
  static bool Enabled();

private:
  std::string Label;
  bool Drawn = false;
  std::chrono::steady_clock::time_point Last;
};

} // namespace slicecast

#endif
