#include "TransferFunction.h"

#include <algorithm>
#include <cmath>

namespace slicecast
{

void OpacityRangeTable::Build(const TransferFunction& tf)
{
  this->VisibleBefore.assign(tf.Opacity.size() + 1, 0);
  for (std::size_t i = 0; i < tf.Opacity.size(); ++i)
  {
    this->VisibleBefore[i + 1] = this->VisibleBefore[i] + (tf.Opacity[i] > 0.0f ? 1 : 0);
  }
}

void ClassificationTable::Build(const TransferFunction& tf, double spacing)
{
  const std::size_t n = tf.Opacity.size();
  this->Corrected.resize(n);
  this->LogTransparency.resize(n);
  this->Color = tf.Color;
  const float units = static_cast<float>(spacing / tf.UnitDistance);
  this->Units = units;
  for (std::size_t i = 0; i < n; ++i)
  {
    // An opacity of exactly 1 stays opaque at every spacing; keep the log finite.
    const float alpha = std::clamp(tf.Opacity[i], 0.0f, 1.0f);
    const float logT = alpha > 0.0f ? std::log(std::max(1.0f - alpha, 1e-7f)) : 0.0f;
    this->LogTransparency[i] = logT;
    const float corrected = alpha > 0.0f ? CorrectedOpacity(logT, units) : 0.0f;
    this->Corrected[i] = glm::vec4(tf.Color[i] * corrected, corrected);
  }
}

void SegmentIntegrals::Build(const ClassificationTable& table)
{
  const std::size_t n = table.LogTransparency.size();
  this->Log.assign(n, 0.0);
  this->ColorLog.assign(n, glm::dvec3(0.0));
  this->Reciprocal.assign(n, 0.0f);
  for (std::size_t k = 1; k < n; ++k)
  {
    const double l0 = table.LogTransparency[k - 1], l1 = table.LogTransparency[k];
    this->Reciprocal[k] = 1.0f / static_cast<float>(k);
    this->Log[k] = this->Log[k - 1] + 0.5 * (l0 + l1);
    this->ColorLog[k] = this->ColorLog[k - 1] +
      0.5 * (glm::dvec3(table.Color[k - 1]) * l0 + glm::dvec3(table.Color[k]) * l1);
  }
}

} // namespace slicecast
