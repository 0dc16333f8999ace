#include "TransferFunction.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>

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

void FlatRangeTable::Build(const TransferFunction& tf, float tolerance, double distance)
{
  // The four quantities per entry, and two pointers over the entries: for each lo the window
  // [lo, hi] grows while every quantity's maximum less minimum stays within the tolerance,
  // the extremes kept in monotone queues of entry indices.
  const int n = tf.Size();
  const float units = static_cast<float>(distance / tf.UnitDistance);
  std::vector<float> opacity(n);
  for (int e = 0; e < n; ++e)
  {
    const float alpha = std::clamp(tf.Opacity[e], 0.0f, 1.0f);
    opacity[e] = alpha > 0.0f ? 1.0f - std::pow(1.0f - alpha, units) : 0.0f;
  }
  auto quantity = [&](
                    int q, int e) { return q == 0 ? opacity[e] : opacity[e] * tf.Color[e][q - 1]; };
  this->FlatUntil.assign(n, 0);
  this->Built = tolerance;
  std::array<std::deque<int>, 4> highest, lowest;
  int hi = -1; // the window is [lo, hi]
  auto fits = [&](int e) {
    for (int q = 0; q < 4; ++q)
    {
      const float x = quantity(q, e);
      const float top = highest[q].empty() ? x : std::max(x, quantity(q, highest[q].front()));
      const float bottom = lowest[q].empty() ? x : std::min(x, quantity(q, lowest[q].front()));
      if (top - bottom > tolerance)
        return false;
    }
    return true;
  };
  for (int lo = 0; lo < n; ++lo)
  {
    for (int q = 0; q < 4; ++q)
    {
      while (!highest[q].empty() && highest[q].front() < lo)
        highest[q].pop_front();
      while (!lowest[q].empty() && lowest[q].front() < lo)
        lowest[q].pop_front();
    }
    if (hi < lo)
      hi = lo - 1;
    while (hi + 1 < n && fits(hi + 1))
    {
      ++hi;
      for (int q = 0; q < 4; ++q)
      {
        const float x = quantity(q, hi);
        while (!highest[q].empty() && quantity(q, highest[q].back()) <= x)
          highest[q].pop_back();
        highest[q].push_back(hi);
        while (!lowest[q].empty() && quantity(q, lowest[q].back()) >= x)
          lowest[q].pop_back();
        lowest[q].push_back(hi);
      }
    }
    this->FlatUntil[lo] = std::max(hi, lo);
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
