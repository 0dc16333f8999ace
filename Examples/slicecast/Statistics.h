// Small statistics of the tool's timings.
#ifndef SliceCast_Statistics_h
#define SliceCast_Statistics_h

#include <algorithm>
#include <chrono>
#include <vector>

namespace slicecast
{

/// The median of `values` (the mean of the middle two for an even count); 0 for none. The
/// machines are noisy: every time the tool reports is a median.
inline double Median(std::vector<double> values)
{
  if (values.empty())
    return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

/// Milliseconds from `start` to now (steady clock).
inline double MillisecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
    .count();
}

} // namespace slicecast

#endif
