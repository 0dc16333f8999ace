// 2D resampling on a slice, classification and front-to-back compositing: the per-sample
// work every renderer of the engine shares, so that they take identical samples.
#pragma once

#include "Scalars.h"
#include "TransferFunction.h"
#include "Volume.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <type_traits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace slicecast
{

enum class Interpolation
{
  Nearest,
  Linear
};

/// Which voxel nearest-neighbour sampling takes. vtkFixedPointVolumeRayCastMapper truncates
/// the sample position, taking the voxel at the lower corner of the cell (an image shifted
/// by half a voxel); LowerCorner does the same so that the two mappers' images match.
/// Closest takes the truly nearest voxel, as vtkGPUVolumeRayCastMapper does.
enum class NearestVoxel
{
  LowerCorner,
  Closest
};

/// Samples one slice of a volume at in-slice points (u, v): bilinear in the four voxels
/// around the point, or the nearest voxel. The slice is given by a pointer to its voxel
/// (0, 0) and the strides of the two in-slice axes; indices are clamped to the slice so that
/// a point on its far edge, or a hair past it by round-off, reads no memory outside it.
template <class T, Interpolation I>
class SliceResampler
{
public:
  SliceResampler(std::ptrdiff_t strideU, std::ptrdiff_t strideV, int sizeU, int sizeV,
    NearestVoxel nearest = NearestVoxel::LowerCorner)
    : NearestShift(nearest == NearestVoxel::Closest ? 0.5f : 0.0f)
    , StrideU(strideU)
    , StrideV(strideV)
    , LastU(sizeU - 1)
    , LastV(sizeV - 1)
  {
  }

  /// Single precision throughout, in this order of operations: the AVX2 kernel of
  /// ScanlineSampler repeats it lane by lane and must give the same bits.
  float Sample(const T* slice, float u, float v) const
  {
    if (I == Interpolation::Nearest)
    {
      const int iu = Clamp(static_cast<int>(u + this->NearestShift), this->LastU);
      const int iv = Clamp(static_cast<int>(v + this->NearestShift), this->LastV);
      return static_cast<float>(slice[iu * this->StrideU + iv * this->StrideV]);
    }
    float fu, fv;
    const T* p = slice + this->Stencil(u, v, fu, fv);
    const float a = static_cast<float>(p[0]), b = static_cast<float>(p[this->StrideU]);
    const float c = static_cast<float>(p[this->StrideV]);
    const float d = static_cast<float>(p[this->StrideU + this->StrideV]);
    const float lower = a + fu * (b - a), upper = c + fu * (d - c);
    return lower + fv * (upper - lower);
  }

  /// The voxels a sample at (u, v) reads: the offset from voxel (0, 0) of the nearest voxel,
  /// or of the first of the four around the point, with the point's weights along u and v
  /// (for nearest sampling 0). The same operations as Sample.
  std::ptrdiff_t Stencil(float u, float v, float& fu, float& fv) const
  {
    if (I == Interpolation::Nearest)
    {
      fu = fv = 0.0f;
      const int iu = Clamp(static_cast<int>(u + this->NearestShift), this->LastU);
      const int iv = Clamp(static_cast<int>(v + this->NearestShift), this->LastV);
      return iu * this->StrideU + iv * this->StrideV;
    }
    const int iu = Clamp(static_cast<int>(u), this->LastU - 1);
    const int iv = Clamp(static_cast<int>(v), this->LastV - 1);
    fu = u - static_cast<float>(iu);
    fv = v - static_cast<float>(iv);
    return iu * this->StrideU + iv * this->StrideV;
  }

  float Shift() const { return this->NearestShift; }
  std::ptrdiff_t StrideOfU() const { return this->StrideU; }
  std::ptrdiff_t StrideOfV() const { return this->StrideV; }
  int LastOfU() const { return this->LastU; }
  int LastOfV() const { return this->LastV; }

private:
  // Also maps the integer that a NaN or out-of-range float converts to (INT_MIN on x86)
  // into the slice.
  static int Clamp(int i, int last) { return i < 0 ? 0 : (i > last ? last : i); }
  float NearestShift;
  std::ptrdiff_t StrideU, StrideV;
  int LastU, LastV;
};

/// Scalar -> classification-table entry, the float twin of ScalarMapping::IndexOf. Returns
/// -1 for NaN, whose samples are transparent.
class EntryLookup
{
public:
  explicit EntryLookup(const ScalarMapping& m)
    : Scale(static_cast<float>(m.Scale))
    , Bias(static_cast<float>(0.5 - m.Minimum * m.Scale))
    , Last(m.TableSize - 1)
  {
  }
  /// Clamps before converting (the AVX2 kernel does the same with min and max). An x that is
  /// NaN although the value is not (an infinity times a scale of zero) takes entry 0, as
  /// _mm256_max_ps(x, 0) gives 0: std::max(0, x) returns its first argument when x is NaN.
  template <class T>
  int operator()(float value) const
  {
    if (std::is_floating_point<T>::value && value != value)
    {
      return -1;
    }
    const float x = value * this->Scale + this->Bias;
    return static_cast<int>(std::min(std::max(0.0f, x), static_cast<float>(this->Last)));
  }

  float ScaleOf() const { return this->Scale; }
  float BiasOf() const { return this->Bias; }
  int LastEntry() const { return this->Last; }

private:
  float Scale, Bias;
  int Last;
};

/// Front-to-back "over": C += (1 - A) c alpha, A += (1 - A) alpha, with c alpha premultiplied.
/// With SSE (every x86-64) as one four-float operation; the same arithmetic either way.
inline void CompositeFrontToBack(glm::vec4& pixel, const glm::vec4& premultiplied)
{
#if defined(__SSE2__)
  const __m128 p = _mm_loadu_ps(&pixel.x);
  const __m128 remaining =
    _mm_sub_ps(_mm_set1_ps(1.0f), _mm_shuffle_ps(p, p, _MM_SHUFFLE(3, 3, 3, 3)));
  _mm_storeu_ps(&pixel.x, _mm_add_ps(p, _mm_mul_ps(remaining, _mm_loadu_ps(&premultiplied.x))));
#else
  const float remaining = 1.0f - pixel.a;
  pixel += remaining * premultiplied;
#endif
}

/// The premultiplied contribution of table entry `e` at opacity `alpha`.
inline glm::vec4 Premultiplied(const ClassificationTable& table, int e, float alpha)
{
  return glm::vec4(table.Color[e] * alpha, alpha);
}

/// The premultiplied contribution of table entry `e` at `units` unit distances of spacing.
template <bool Perspective>
inline glm::vec4 Classify(const ClassificationTable& table, int e, float units)
{
  if (!Perspective)
  {
    return table.Corrected[e];
  }
  return Premultiplied(table, e, CorrectedOpacity(table.LogTransparency[e], units));
}

/// Pre-integrated (SegmentIntegrals), for a segment over which the scalar runs linearly from
/// entry a to entry b: its mean log-transparency per unit distance (0 where b is -1, a NaN
/// sample). Where a is b, or a is -1 (no sample before, or a NaN one), entry b's own.
[[gnu::always_inline]] inline float SegmentMeanLog(
  const ClassificationTable& table, const SegmentIntegrals& integrals, int a, int b)
{
  if (b < 0)
    return 0.0f;
  if (a < 0 || a == b)
    return table.LogTransparency[b];
  const int lo = std::min(a, b), hi = std::max(a, b);
  return static_cast<float>(integrals.Log[hi] - integrals.Log[lo]) * integrals.Reciprocal[hi - lo];
}

/// That segment's premultiplied contribution at the opacity `alpha` its mean gave
/// (CorrectedOpacity): its extinction-weighted mean colour times alpha; entry b's colour where
/// a is b or -1, as Premultiplied.
[[gnu::always_inline]] inline glm::vec4 SegmentPremultiplied(
  const ClassificationTable& table, const SegmentIntegrals& integrals, int a, int b, float alpha)
{
  if (!(alpha > 0.0f))
    return glm::vec4(0.0f);
  if (a < 0 || a == b)
    return Premultiplied(table, b, alpha);
  const int lo = std::min(a, b), hi = std::max(a, b);
  const float log = static_cast<float>(integrals.Log[hi] - integrals.Log[lo]);
  return glm::vec4(
    glm::vec3(integrals.ColorLog[hi] - integrals.ColorLog[lo]) * (alpha / log), alpha);
}

/// The two at `units` unit distances, b >= 0: the segment's premultiplied contribution. Where a
/// is b or -1, exactly Classify's of entry b (whose table holds the same CorrectedOpacity).
template <bool Perspective>
inline glm::vec4 ClassifySegment(
  const ClassificationTable& table, const SegmentIntegrals& integrals, int a, int b, float units)
{
  return SegmentPremultiplied(
    table, integrals, a, b, CorrectedOpacity(SegmentMeanLog(table, integrals, a, b), units));
}

/// The default early-termination threshold: vtkFixedPointVolumeRayCastMapper stops a ray
/// once its remaining transparency drops below 255 / 32767.
constexpr float DefaultTerminationOpacity = 1.0f - 255.0f / 32767.0f;

} // namespace slicecast
