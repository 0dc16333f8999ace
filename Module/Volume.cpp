#include "Volume.h"

#include <limits>

namespace slicecast
{

std::array<double, 2> ScalarRange(const Volume& volume)
{
  return DispatchScalarType(volume.Type, [&](auto tag) {
    using T = decltype(tag);
    const T* data = volume.First<T>();
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    const std::size_t n = volume.Scalars ? volume.VoxelCount() : 0;
    const std::size_t step = volume.Components;
    for (std::size_t i = 0; i < n; ++i)
    {
      const double v = static_cast<double>(data[i * step]);
      lo = v < lo ? v : lo; // NaN compares false both ways and is skipped
      hi = v > hi ? v : hi;
    }
    return lo <= hi ? std::array<double, 2>{ lo, hi } : std::array<double, 2>{ 0.0, 0.0 };
  });
}

std::size_t CountNaN(const Volume& volume)
{
  if (!IsFloatingPoint(volume.Type) || !volume.Scalars)
  {
    return 0;
  }
  return DispatchScalarType(volume.Type, [&](auto tag) {
    using T = decltype(tag);
    const T* data = volume.First<T>();
    std::size_t count = 0;
    const std::size_t step = volume.Components;
    for (std::size_t i = 0, n = volume.VoxelCount(); i < n; ++i)
    {
      count += data[i * step] != data[i * step];
    }
    return count;
  });
}

} // namespace slicecast
