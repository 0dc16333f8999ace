#include "Volume.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace slicecast
{

std::array<double, 2> ScalarRange(const Volume& volume)
{
  return DispatchScalarType(volume.Type, [&](auto tag) {
    using T = decltype(tag);
    using Limits = std::numeric_limits<T>;
    // In T, not double: the conversion is monotonic, so the extremes are the same, and a
    // contiguous integer volume's loop vectorises.
    const T* data = volume.First<T>();
    T lo = Limits::has_infinity ? Limits::infinity() : Limits::max();
    T hi = Limits::has_infinity ? -Limits::infinity() : Limits::lowest();
    const std::size_t n = volume.Scalars ? volume.VoxelCount() : 0;
    const std::size_t step = volume.Components;
    auto take = [&](T v) {
      if constexpr (Limits::has_infinity)
        if (!std::isfinite(v))
          return;
      lo = v < lo ? v : lo;
      hi = v > hi ? v : hi;
    };
    if (step == 1)
      for (std::size_t i = 0; i < n; ++i)
        take(data[i]);
    else
      for (std::size_t i = 0; i < n; ++i)
        take(data[i * step]);
    return lo <= hi ? std::array<double, 2>{ double(lo), double(hi) }
                    : std::array<double, 2>{ 0.0, 0.0 };
  });
}

NonFiniteCount CountNonFinite(const Volume& volume)
{
  NonFiniteCount count;
  if (!IsFloatingPoint(volume.Type) || !volume.Scalars)
  {
    return count;
  }
  DispatchScalarType(volume.Type, [&](auto tag) {
    using T = decltype(tag);
    const T* data = volume.First<T>();
    const std::size_t step = volume.Components;
    for (std::size_t i = 0, n = volume.VoxelCount(); i < n; ++i)
    {
      const double v = static_cast<double>(data[i * step]);
      count.NaN += std::isnan(v);
      count.Infinite += std::isinf(v);
    }
    return 0;
  });
  return count;
}

Volume WithoutInfinities(const Volume& volume, std::vector<unsigned char>& storage)
{
  storage.clear();
  if (!IsFloatingPoint(volume.Type) || !volume.Scalars)
  {
    return volume;
  }
  return DispatchScalarType(volume.Type, [&](auto tag) {
    using T = decltype(tag);
    const T* in = static_cast<const T*>(volume.Scalars);
    const std::size_t count = volume.VoxelCount() * volume.Components;
    if (std::none_of(in, in + count, [](T v) { return std::isinf(v); }))
    {
      return volume;
    }
    storage.resize(count * sizeof(T));
    T* out = reinterpret_cast<T*>(storage.data());
    std::copy(in, in + count, out);
    for (int k = 0; k < volume.Components; ++k)
    {
      const std::array<double, 2> range = ScalarRange(volume.OfComponent(k));
      for (std::size_t i = k; i < count; i += volume.Components)
        if (std::isinf(out[i]))
          out[i] = static_cast<T>(out[i] > 0 ? range[1] : range[0]);
    }
    Volume copy = volume;
    copy.Scalars = storage.data();
    return copy;
  });
}

Volume RelativeToSmallest(
  const Volume& volume, std::vector<unsigned char>& storage, std::array<double, 4>& offsets)
{
  storage.clear();
  offsets = { 0.0, 0.0, 0.0, 0.0 };
  const bool wide = volume.Type == ScalarType::Int32 || volume.Type == ScalarType::UInt32 ||
    volume.Type == ScalarType::Int64 || volume.Type == ScalarType::UInt64 ||
    volume.Type == ScalarType::Float64;
  if (!wide || !volume.Scalars || volume.Components < 1 || volume.Components > 4)
  {
    return volume;
  }
  bool needed = false;
  for (int k = 0; k < volume.Components; ++k)
  {
    const std::array<double, 2> range = ScalarRange(volume.OfComponent(k));
    const double largest = std::max(std::abs(range[0]), std::abs(range[1]));
    const bool far = volume.Type == ScalarType::Float64
      ? largest > 16777216.0 || largest > 256.0 * (range[1] - range[0])
      : largest > 16777216.0;
    if (far)
    {
      offsets[k] = range[0];
      needed = true;
    }
  }
  if (!needed)
  {
    return volume;
  }
  const std::size_t count = volume.VoxelCount() * volume.Components;
  storage.resize(count * sizeof(float));
  float* out = reinterpret_cast<float*>(storage.data());
  DispatchScalarType(volume.Type, [&](auto tag) {
    using T = decltype(tag);
    const T* in = static_cast<const T*>(volume.Scalars);
    const int n = volume.Components;
    for (std::size_t i = 0; i < count; ++i)
      out[i] = static_cast<float>(static_cast<double>(in[i]) - offsets[i % n]);
    return 0;
  });
  Volume copy = volume;
  copy.Scalars = storage.data();
  copy.Type = ScalarType::Float32;
  return copy;
}

} // namespace slicecast
