// Classification: transfer-function tables and the O(1) emptiness test over scalar ranges.
#pragma once

#include "Scalars.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

namespace slicecast
{

/// The transfer function sampled at the entries of a ScalarMapping: colour (not
/// premultiplied) and scalar opacity per ScalarOpacityUnitDistance of data space.
struct TransferFunction
{
  std::vector<glm::vec3> Color;
  std::vector<float> Opacity;
  double UnitDistance = 1.0;
  /// Gradient opacity: the factor of the opacity per gradient-magnitude code
  /// (GradientField), 256 entries in [0, 1]; empty when it is off.
  std::vector<float> GradientOpacity;

  int Size() const { return static_cast<int>(this->Opacity.size()); }
};

/// Answers "is the opacity zero over every entry in [lo, hi]?" in O(1) from a prefix count
/// of the entries with non-zero opacity. Rebuilt when the transfer function changes; the
/// octree, which stores entry ranges, stays as it is.
class OpacityRangeTable
{
public:
  void Build(const TransferFunction& tf);
  bool IsTransparent(int lo, int hi) const
  {
    return this->VisibleBefore[hi + 1] == this->VisibleBefore[lo];
  }
  /// The same entries transparent.
  bool operator==(const OpacityRangeTable& other) const
  {
    return this->VisibleBefore == other.VisibleBefore;
  }

private:
  // VisibleBefore[i] = number of entries j < i whose opacity is non-zero; Size() + 1 long.
  std::vector<int> VisibleBefore;
};

/// What a sample of one table entry adds to a ray, for one sample spacing: premultiplied
/// colour and opacity corrected as alpha' = 1 - (1 - alpha)^(spacing / unit distance).
/// For perspective views the spacing differs from ray to ray, so the table keeps
/// log(1 - alpha) as well and each sample corrects its own opacity (one exp per sample).
struct ClassificationTable
{
  std::vector<glm::vec4> Corrected;   // rgb * alpha', alpha' for the frame's spacing
  std::vector<float> LogTransparency; // log(1 - alpha) per unit distance
  std::vector<glm::vec3> Color;       // not premultiplied
  float Units = 1.0f;                 // the unit distances a sample stands for in Corrected

  void Build(const TransferFunction& tf, double spacing);
};

/// Pre-integrated classification (Engel, Kraus and Ertl 2001, in the one-dimensional form of
/// their integral tables, O(entries) in size): prefix integrals over the table's entries of
/// log(1 - alpha) per unit distance and of colour times it, trapezoidal between consecutive
/// entries. A ray segment whose scalar runs linearly from entry a to entry b then has the mean
/// log-transparency (Log[b] - Log[a]) / (b - a) and the extinction-weighted mean colour
/// (ColorLog[b] - ColorLog[a]) / (Log[b] - Log[a]): ClassifySegment (SliceResampler.h). The
/// prefixes are kept in double, whose differences stay exact enough over 65536 entries.
struct SegmentIntegrals
{
  std::vector<double> Log;          // Log[k]: from entry 0 to entry k; Log[0] = 0
  std::vector<glm::dvec3> ColorLog; // the same of Color * log(1 - alpha)
  std::vector<float> Reciprocal;    // 1 / k for k = 1 .. entries - 1 (Reciprocal[0] = 0)

  void Build(const ClassificationTable& table);
};

/// e^x for x <= 0 (larger x are taken as 0), in single precision to about 2 ulp: Cephes'
/// expf, range reduction to r in [-ln 2 / 2, ln 2 / 2] and a degree-5 polynomial, written
/// as plain float operations so that the AVX2 kernel (ScanlineSamplerAVX2.cpp) repeats it
/// bit for bit; below -87 it returns 2^-126 rather than a denormal.
inline float ExpNonPositive(float x)
{
  x = std::min(std::max(x, -87.0f), 0.0f);
  const float n = std::floor(x * 1.44269504088896341f + 0.5f);
  float r = x - n * 0.693359375f;
  r = r - n * -2.12194440e-4f;
  float p = 1.9875691500e-4f;
  p = p * r + 1.3981999507e-3f;
  p = p * r + 8.3334519073e-3f;
  p = p * r + 4.1665795894e-2f;
  p = p * r + 1.6666665459e-1f;
  p = p * r + 5.0000001201e-1f;
  const float e = (p * (r * r) + r) + 1.0f;
  const std::int32_t bits = (static_cast<std::int32_t>(n) + 127) << 23;
  float scale;
  std::memcpy(&scale, &bits, sizeof scale);
  return e * scale;
}

/// Opacity correction for a sample spacing, in units of the transfer function's unit distance.
inline float CorrectedOpacity(float logTransparency, float spacingInUnits)
{
  return 1.0f - ExpNonPositive(logTransparency * spacingInUnits);
}

} // namespace slicecast
