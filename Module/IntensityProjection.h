// The blend modes other than compositing: a value per ray (its largest or smallest sample,
// or a sum or mean of samples) turned into a pixel once the ray is done.
#pragma once

#include "Scalars.h"
#include "SliceResampler.h"
#include "TransferFunction.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace slicecast
{

/// How a ray's samples make its pixel (vtkVolumeMapper's blend modes).
enum class BlendMode
{
  Composite, // front-to-back "over" of classified samples
  Maximum,   // the largest sample, classified: colour * opacity, opacity (no spacing correction)
  Minimum,   // the smallest, likewise
  Additive,  // sum of opacity (spacing-corrected) times the scalar scaled to [0, 1]: gray, opaque
  Average    // mean over samples in a scalar range of opacity times scaled scalar: gray, opaque
};

/// Per pixel, what the ray has gathered: the extreme value, or the sum; and its samples.
struct RayTally
{
  float Value = 0.0f;
  int Taken = 0;
};

/// The arithmetic of Maximum, Minimum, Additive and Average, shared by the object-order
/// renderer and the per-ray reference so that both give the same bits. The sums follow
/// vtkGPUVolumeRayCastMapper (additive and average are GPU-only in VTK 9.1): the scalar is
/// scaled to [0, 1] over the data range; the additive sum is clamped to 1, and the pixel of
/// a ray that took samples is opaque gray. Maximum and minimum follow
/// vtkFixedPointVolumeRayCastMapper: the extreme interpolated scalar, classified with the
/// transfer function's own opacity.
class IntensityProjection
{
public:
  /// Composite over no transfer function: a placeholder until a frame assigns its own.
  IntensityProjection() = default;
  /// `averageRange`: the scalars the average counts (vtkVolumeMapper's AverageIPScalarRange).
  IntensityProjection(BlendMode mode, const TransferFunction& tf, const ScalarMapping& mapping,
    double averageLo = -std::numeric_limits<double>::infinity(),
    double averageHi = std::numeric_limits<double>::infinity())
    : Mode(mode)
    , Function(&tf)
    , Lookup(mapping)
    , Offset(static_cast<float>(mapping.Minimum))
    , Scale(mapping.Maximum > mapping.Minimum
          ? static_cast<float>(1.0 / (mapping.Maximum - mapping.Minimum))
          : 0.0f)
    , AverageLo(averageLo)
    , AverageHi(averageHi)
  {
  }

  BlendMode Blend() const { return this->Mode; }
  bool IsExtreme() const
  {
    return this->Mode == BlendMode::Maximum || this->Mode == BlendMode::Minimum;
  }

  /// Maximum and minimum: takes value v; true when it is the ray's new extreme.
  bool Extreme(RayTally& tally, float v) const
  {
    const bool beyond =
      tally.Taken == 0 || (this->Mode == BlendMode::Maximum ? v > tally.Value : v < tally.Value);
    ++tally.Taken;
    if (beyond)
      tally.Value = v;
    return beyond;
  }
  /// Additive: adds opacity `alpha` (corrected for the spacing) times the scaled value; true
  /// once the sum reaches 1, beyond which the clamped pixel cannot change.
  bool Add(RayTally& tally, float v, float alpha) const
  {
    ++tally.Taken;
    tally.Value += alpha * this->Scaled(v);
    return tally.Value >= 1.0f;
  }
  /// Average: counts value v, of table entry e, when it lies in the average's range.
  void Average(RayTally& tally, float v, int e) const
  {
    if (!(v >= this->AverageLo && v <= this->AverageHi))
      return;
    ++tally.Taken;
    tally.Value += std::clamp(this->Function->Opacity[e], 0.0f, 1.0f) * this->Scaled(v);
  }

  /// The premultiplied pixel of a finished ray (transparent when it took no sample).
  glm::vec4 Pixel(const RayTally& tally) const
  {
    if (tally.Taken == 0)
      return glm::vec4(0.0f);
    switch (this->Mode)
    {
      case BlendMode::Maximum:
      case BlendMode::Minimum:
      {
        const int e = this->Lookup.operator()<float>(tally.Value);
        const float a = std::clamp(this->Function->Opacity[e], 0.0f, 1.0f);
        return glm::vec4(this->Function->Color[e] * a, a);
      }
      case BlendMode::Additive: return glm::vec4(glm::vec3(std::min(tally.Value, 1.0f)), 1.0f);
      case BlendMode::Average:
        return glm::vec4(
          glm::vec3(std::clamp(tally.Value / static_cast<float>(tally.Taken), 0.0f, 1.0f)), 1.0f);
      case BlendMode::Composite: break;
    }
    return glm::vec4(0.0f);
  }

private:
  float Scaled(float v) const { return (v - this->Offset) * this->Scale; }

  BlendMode Mode = BlendMode::Composite;
  const TransferFunction* Function = nullptr;
  EntryLookup Lookup{ ScalarMapping{} };
  float Offset = 0.0f, Scale = 0.0f;
  double AverageLo = -std::numeric_limits<double>::infinity();
  double AverageHi = std::numeric_limits<double>::infinity();
};

} // namespace slicecast
