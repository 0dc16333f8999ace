// Classification: transfer-function tables and the O(1) emptiness test over scalar ranges.
#pragma once

#include "Scalars.h"

#include <glm/glm.hpp>

#include <cmath>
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

  void Build(const TransferFunction& tf, double spacing);
};

/// Opacity correction for a sample spacing, in units of the transfer function's unit distance.
inline float CorrectedOpacity(float logTransparency, float spacingInUnits)
{
  return 1.0f - std::exp(logTransparency * spacingInUnits);
}

} // namespace slicecast
