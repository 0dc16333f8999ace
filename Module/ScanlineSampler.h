// Resampling and table lookup for a run of pixels of one scanline: the part of the per-sample
// work that does not depend on the pixels already composited, done eight pixels at a time
// where the CPU has AVX2. Also the one-pixel helpers that the object-order renderer and the
// per-ray reference share, so that both decide alike: whether a ray meets a slice (clipping
// planes and cropping included), its sample there, and compositing one sample.
#pragma once

#include "SegmentScanner.h"
#include "Shading.h"
#include "SliceResampler.h"
#include "ViewSetup.h"

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace slicecast
{

/// The number a fraction w of the way from `from` to `to`, as the renderers interpolate
/// between slices (a sample's point, and its value and light between the two slices): from (1
/// - w) + to w; at w = 1/2 the mean, the same bits (halving is exact) in fewer operations.
inline float Interpolated(float from, float to, float w)
{
  if (w == 0.5f)
    return 0.5f * (from + to);
  return from * (1.0f - w) + to * w;
}

/// A scanline's resampling points in single precision, as every renderer of the engine
/// evaluates them: pixel s maps to (U0 + s dU, V0 + s dV), divided by Q0 + s dQ for
/// perspective. A pure function of (slice, t, s), so that the object-order renderer and the
/// per-ray reference take the same points whatever pixels each call covers. They lie within
/// about 1e-4 voxel of the exact points (U / Q, V / Q) in double precision (ViewSetup tests).
struct RowPoints
{
  float U0 = 0.0f, dU = 0.0f, V0 = 0.0f, dV = 0.0f, Q0 = 1.0f, dQ = 0.0f;

  RowPoints() = default;
  /// Row t of a slice's map (Q only for perspective: a parallel projection's is 1).
  RowPoints(const SliceMap& slice, int t, bool perspective)
  {
    const ScanlineForm u = slice.U.Row(t), v = slice.V.Row(t);
    this->U0 = static_cast<float>(u.At0);
    this->dU = static_cast<float>(u.PerPixel);
    this->V0 = static_cast<float>(v.At0);
    this->dV = static_cast<float>(v.PerPixel);
    if (perspective)
    {
      const ScanlineForm q = slice.Q.Row(t);
      this->Q0 = static_cast<float>(q.At0);
      this->dQ = static_cast<float>(q.PerPixel);
    }
  }

  template <bool Perspective>
  void At(int s, float& u, float& v) const
  {
    const float x = static_cast<float>(s);
    u = this->U0 + x * this->dU;
    v = this->V0 + x * this->dV;
    if (Perspective)
    {
      const float q = this->Q0 + x * this->dQ;
      u = u / q;
      v = v / q;
    }
  }
};

/// What the engine may use for the per-sample work. Both give the same bits: the AVX2 kernel
/// does the scalar code's single-precision operations in the same order, and the engine is
/// compiled without floating-point contraction (no fused multiply-adds).
enum class InstructionSet
{
  Scalar,
  AVX2
};

/// The best set this CPU runs (AVX2 when it has it).
InstructionSet BestInstructionSet();

/// Whether the AVX2 kernel exists for scalar type T: 8, 16 and 32-bit integers and float.
/// The others (64-bit integers, whose conversion to float the hardware lacks; unsigned 32-bit
/// and double, rare in volumes) run the scalar code.
/// (None off x86.)
template <class T>
constexpr bool HasVectorKernel()
{
#if defined(__x86_64__) || defined(__i386__)
  return (std::is_integral<T>::value && sizeof(T) <= 2) || std::is_same<T, std::int32_t>::value ||
    std::is_same<T, float>::value;
#else
  return false;
#endif
}

/// Elements past the last voxel of the stencil that the AVX2 kernel may read: it loads 8 and
/// 16-bit voxels with 32-bit gathers. The caller keeps the scalar code for a slice whose last
/// voxel lies closer than this to the end of the volume.
template <class T>
constexpr int VectorOverread()
{
  return sizeof(T) < 4 ? static_cast<int>(4 / sizeof(T)) - 1 : 0;
}

/// The scalar code: entries[i] is the table entry of pixel s + i of the row, i < n, or -1 for
/// a NaN sample; values[i], unless `values` is null, the interpolated scalar.
template <class T, Interpolation I, bool Perspective>
void SampleRun(const SliceResampler<T, I>& resampler, const EntryLookup& lookup, const T* slice,
  const RowPoints& row, int s, int n, int* entries, float* values)
{
  for (int i = 0; i < n; ++i)
  {
    float u, v;
    row.At<Perspective>(s + i, u, v);
    const float value = resampler.Sample(slice, u, v);
    entries[i] = lookup.template operator()<T>(value);
    if (values)
      values[i] = value;
  }
}

/// The same in AVX2 (ScanlineSamplerAVX2.cpp), for the types of HasVectorKernel. Writes
/// entries (and values) up to n rounded up to a multiple of 8, so they must have that room
/// (the slots past n hold pixel s + n - 1's sample again).
/// Voxel offsets within the slice are 32-bit: the slice must span fewer than 2^31 elements.
template <class T, Interpolation I, bool Perspective>
void SampleRunAVX2(const SliceResampler<T, I>& resampler, const EntryLookup& lookup, const T* slice,
  const RowPoints& row, int s, int n, int* entries, float* values);

/// The scanner of the whole of slice c (0 <= c < SliceCount) inside the clipping planes: its
/// row intervals are WholeSliceInterval's.
template <bool Perspective>
SegmentScanner<Perspective> WholeSliceScanner(
  const ViewSetup& view, int lastU, int lastV, const std::vector<glm::dvec4>& planes, int c)
{
  return SegmentScanner<Perspective>(
    view.Slice(c), view.Width(), 0.0, lastU, 0.0, lastV, false, SliceClipping::Of(planes, c));
}

/// The pixels [s0, s1) of row t whose rays meet slice c of the view at all, inside the clipping
/// planes (ViewSetup::SlicePlanes): the whole slice's SegmentScanner interval (the union of the
/// slice's segments, which the per-ray reference walks). False, with an empty interval, for a
/// slice outside the volume.
template <bool Perspective>
bool WholeSliceInterval(const ViewSetup& view, int lastU, int lastV,
  const std::vector<glm::dvec4>& planes, int c, int t, int& s0, int& s1)
{
  s0 = s1 = 0;
  if (c < 0 || c >= view.SliceCount())
    return false;
  WholeSliceScanner<Perspective>(view, lastU, lastV, planes, c).Interval(t, s0, s1);
  return true;
}

/// Whether the ray of pixel (s, t) meets slice c inside the clipping planes and a drawn
/// cropping region: the whole slice's SegmentScanner interval, or with cropping the union of
/// the intervals of the slice's drawn region rectangles (the union of the slice's segments,
/// which the per-ray reference walks).
template <bool Perspective>
bool MemberOfSlice(const ViewSetup& view, int lastU, int lastV,
  const std::vector<glm::dvec4>& planes, const Cropping& crop, int c, int t, int s)
{
  int s0, s1;
  if (!crop.On)
    return WholeSliceInterval<Perspective>(view, lastU, lastV, planes, c, t, s0, s1) && s >= s0 &&
      s < s1;
  if (c < 0 || c >= view.SliceCount())
    return false;
  const int a = view.Axis(), au = view.AxisU(), av = view.AxisV();
  int region[3];
  region[a] = crop.Region(a, c);
  for (int ru = 0; ru < 3; ++ru)
    for (int rv = 0; rv < 3; ++rv)
    {
      region[au] = ru;
      region[av] = rv;
      if (!crop.Drawn(region[0], region[1], region[2]))
        continue;
      double u0 = 0.0, u1 = lastU, v0 = 0.0, v1 = lastV;
      crop.Clip(au, ru, u0, u1);
      crop.Clip(av, rv, v0, v1);
      if (!(u0 < u1 && v0 < v1))
        continue;
      const SegmentScanner<Perspective> scanner(
        view.Slice(c), view.Width(), u0, u1, v0, v1, false, SliceClipping::Of(planes, c));
      scanner.Interval(t, s0, s1);
      if (s >= s0 && s < s1)
        return true;
    }
  return false;
}

/// The ray of pixel (s, t) on slice c of the view, whose voxel (0, 0) is at `slice`: whether it
/// meets the slice (MemberOfSlice) and if so its interpolated value. One pixel at a time, with
/// the scalar code.
template <class T, Interpolation I, bool Perspective>
bool SampleOnSlice(const ViewSetup& view, const SliceResampler<T, I>& resampler,
  const EntryLookup& lookup, const std::vector<glm::dvec4>& planes, const Cropping& crop,
  const T* slice, int c, int t, int s, float& value)
{
  if (!MemberOfSlice<Perspective>(
        view, resampler.LastOfU(), resampler.LastOfV(), planes, crop, c, t, s))
    return false;
  int entry;
  SampleRun<T, I, Perspective>(
    resampler, lookup, slice, RowPoints(view.Slice(c), t, Perspective), s, 1, &entry, &value);
  return true;
}

/// What shading and gradient opacity make of a sample: the factor of its opacity (gradient
/// opacity; 1 without), its diffuse factor and its specular light (ShadingTable).
struct LightFactors
{
  float Opacity = 1.0f;
  glm::vec3 Diffuse{ 1.0f };
  glm::vec3 Specular{ 0.0f };

  /// These factors times 1 - w plus `o`'s times w (w in [0, 1]): the light of a sample a
  /// fraction w of the way from this one's point to o's (BetweenWeight).
  LightFactors Lerp(const LightFactors& o, float w) const
  {
    if (w == 0.5f) // the same bits as below, in fewer operations
      return { 0.5f * (this->Opacity + o.Opacity), 0.5f * (this->Diffuse + o.Diffuse),
        0.5f * (this->Specular + o.Specular) };
    const float v = 1.0f - w;
    return { this->Opacity * v + o.Opacity * w, this->Diffuse * v + o.Diffuse * w,
      this->Specular * v + o.Specular * w };
  }
  /// The premultiplied sample lit: opacity times the factor, then colour times the diffuse
  /// factor plus opacity times the specular light (ShadingTable). With SSE2 as four-float
  /// operations (the opacity times 1 plus times 0): the same bits.
  glm::vec4 Apply(const glm::vec4& premultiplied) const
  {
#if defined(__SSE2__)
    const __m128 p = _mm_mul_ps(_mm_loadu_ps(&premultiplied.x), _mm_set1_ps(this->Opacity));
    const __m128 diffuse = _mm_setr_ps(this->Diffuse.x, this->Diffuse.y, this->Diffuse.z, 1.0f);
    const __m128 specular = _mm_setr_ps(this->Specular.x, this->Specular.y, this->Specular.z, 0.0f);
    const __m128 lit = _mm_add_ps(
      _mm_mul_ps(p, diffuse), _mm_mul_ps(_mm_shuffle_ps(p, p, _MM_SHUFFLE(3, 3, 3, 3)), specular));
    glm::vec4 out;
    _mm_storeu_ps(&out.x, lit);
    return out;
#else
    const glm::vec4 p = premultiplied * this->Opacity;
    return glm::vec4(glm::vec3(p) * this->Diffuse + p.a * this->Specular, p.a);
#endif
  }
};

/// The light of a frame's samples: per voxel gradients (GradientField) through the frame's
/// ShadingTable and gradient-opacity table. A sample's factors are those of its stencil's
/// voxels interpolated with its own weights (bilinear on the slice, or the nearest voxel's),
/// as vtkFixedPointVolumeRayCastMapper interpolates the shading of its eight voxels.
struct SampleLight
{
  const ShadingTable* Shades = nullptr;   // null: unshaded
  const float* GradientOpacity = nullptr; // 256 entries per magnitude code; null: none
  const std::uint16_t* Normals = nullptr; // the field's arrays, voxel (0, 0, 0) first
  const std::uint8_t* Magnitudes = nullptr;
  int Components = 1; // the volume's: element offsets into the scalars over voxel offsets

  bool IsOn() const { return this->Shades || this->GradientOpacity; }

  /// At point (u, v) of the slice whose voxel (0, 0) is at `sliceOffset`.
  template <class T, Interpolation I>
  LightFactors At(
    const SliceResampler<T, I>& resampler, std::ptrdiff_t sliceOffset, float u, float v) const
  {
    float fu, fv;
    const std::ptrdiff_t element = sliceOffset + resampler.Stencil(u, v, fu, fv);
    if (I == Interpolation::Nearest)
      return this->OfVoxel(this->InVoxels(element));
    return this->Interpolated(this->InVoxels(element), this->CornersOf(resampler, fu, fv));
  }

  /// At point (u, v) of two slices (their voxels (0, 0) at element offsets `earlier` and
  /// `later`), interpolated by w (LightFactors::Lerp): the same bits as At on each, with the
  /// point's stencil and weights found once.
  template <class T>
  LightFactors AtBoth(const SliceResampler<T, Interpolation::Linear>& resampler,
    std::ptrdiff_t earlier, std::ptrdiff_t later, float u, float v, float w) const
  {
    float fu, fv;
    const std::ptrdiff_t stencil = resampler.Stencil(u, v, fu, fv);
    const Corners corners = this->CornersOf(resampler, fu, fv);
    return this->Interpolated(this->InVoxels(earlier + stencil), corners)
      .Lerp(this->Interpolated(this->InVoxels(later + stencil), corners), w);
  }

private:
  /// The four voxels around a point, as offsets from the first, and their bilinear weights.
  struct Corners
  {
    std::ptrdiff_t Offset[4];
    float Weight[4];
  };

  /// An element offset or stride of the scalars in voxels (the volume's components share
  /// their voxel's gradient). Divided only for several components: two integer divisions a
  /// light were a tenth of its instructions.
  std::ptrdiff_t InVoxels(std::ptrdiff_t elements) const
  {
    return this->Components == 1 ? elements : elements / this->Components;
  }

  template <class T, Interpolation I>
  Corners CornersOf(const SliceResampler<T, I>& resampler, float fu, float fv) const
  {
    const std::ptrdiff_t su = this->InVoxels(resampler.StrideOfU());
    const std::ptrdiff_t sv = this->InVoxels(resampler.StrideOfV());
    return { { 0, su, sv, su + sv },
      { (1.0f - fu) * (1.0f - fv), fu * (1.0f - fv), (1.0f - fu) * fv, fu * fv } };
  }

  /// The factors of voxel p alone (nearest sampling).
  LightFactors OfVoxel(std::ptrdiff_t p) const
  {
    LightFactors f;
    if (this->GradientOpacity)
      f.Opacity = this->GradientOpacity[this->Magnitudes[p]];
    if (this->Shades)
    {
      const ShadingTable::Entry e = this->Shades->At(this->Normals[p]);
      f.Diffuse = e.Diffuse;
      f.Specular = e.Specular;
    }
    return f;
  }

  /// The factors of the voxels p + c.Offset[k] interpolated by c.Weight[k], summed in k's
  /// order.
  LightFactors Interpolated(std::ptrdiff_t p, const Corners& c) const
  {
    LightFactors f;
    if (this->GradientOpacity)
    {
      float m = 0.0f;
      for (int k = 0; k < 4; ++k)
        m += c.Weight[k] * static_cast<float>(this->Magnitudes[p + c.Offset[k]]);
      f.Opacity = this->GradientOpacity[std::min(255, static_cast<int>(m + 0.5f))];
    }
    if (this->Shades && this->Shades->Monochrome)
    {
      float d, s;
      this->GrayInterpolated(p, c, d, s);
      f.Diffuse = glm::vec3(d * (1.0f / ShadingTable::GrayScale));
      f.Specular = glm::vec3(s * (1.0f / ShadingTable::GrayScale));
    }
    else if (this->Shades)
    {
      f.Diffuse = glm::vec3(0.0f);
      for (int k = 0; k < 4; ++k)
      {
        const ShadingTable::Entry& e = (*this->Shades)[this->Normals[p + c.Offset[k]]];
        f.Diffuse += c.Weight[k] * e.Diffuse;
        f.Specular += c.Weight[k] * e.Specular;
      }
    }
    return f;
  }

  /// Monochrome shading: the weighted sums of the four voxels' diffuse and specular codes,
  /// 0 + w0 e0 + w1 e1 + w2 e2 + w3 e3 in that order. With SSE2 the eight conversions and
  /// products take four operations and the two sums run side by side: the same bits.
  void GrayInterpolated(std::ptrdiff_t p, const Corners& c, float& d, float& s) const
  {
    const ShadingTable::GrayEntry* gray = this->Shades->Gray.data();
#if defined(__SSE2__)
    static_assert(sizeof(ShadingTable::GrayEntry) == 4, "a gray entry is two 16-bit codes");
    std::int32_t e[4];
    for (int k = 0; k < 4; ++k)
      std::memcpy(&e[k], &gray[this->Normals[p + c.Offset[k]]], 4);
    const __m128i codes = _mm_setr_epi32(e[0], e[1], e[2], e[3]);
    const __m128 w = _mm_loadu_ps(c.Weight);
    // GrayEntry is { Diffuse, Specular }: the low half of each lane is the diffuse code.
    const __m128 pd = _mm_mul_ps(w, _mm_cvtepi32_ps(_mm_and_si128(codes, _mm_set1_epi32(0xffff))));
    const __m128 ps = _mm_mul_ps(w, _mm_cvtepi32_ps(_mm_srli_epi32(codes, 16)));
    // Lanes (d, s) of k = 0 and 1 in `low`, of 2 and 3 in `high`; each add is one k.
    const __m128 low = _mm_unpacklo_ps(pd, ps), high = _mm_unpackhi_ps(pd, ps);
    __m128 sum = _mm_add_ps(_mm_setzero_ps(), low);
    sum = _mm_add_ps(sum, _mm_movehl_ps(low, low));
    sum = _mm_add_ps(sum, high);
    sum = _mm_add_ps(sum, _mm_movehl_ps(high, high));
    d = _mm_cvtss_f32(sum);
    s = _mm_cvtss_f32(_mm_shuffle_ps(sum, sum, _MM_SHUFFLE(1, 1, 1, 1)));
#else
    d = s = 0.0f;
    for (int k = 0; k < 4; ++k)
    {
      const ShadingTable::GrayEntry& e = gray[this->Normals[p + c.Offset[k]]];
      d += c.Weight[k] * static_cast<float>(e.Diffuse);
      s += c.Weight[k] * static_cast<float>(e.Specular);
    }
#endif
  }
};

/// Where the j-th of the N - 1 samples between two slice samples lies, as a fraction of the
/// way from the earlier slice sample to the later: j / N. Both renderers take the same
/// fractions (exactly 1/2 for N = 2).
inline float BetweenWeight(int j, int perSlice)
{
  return static_cast<float>(j) / static_cast<float>(perSlice);
}

/// Whether nearest-neighbour sampling takes a sample between slices (a fraction w of the way
/// from the earlier slice to the later; `dir` is +1 when the later slice has the higher
/// index) from the later slice. NearestVoxel::LowerCorner takes the slice of lower index, as
/// the fixed-point mapper truncates positions; Closest the nearer one (the later at w = 1/2).
template <class T, Interpolation I>
inline bool NearestIsLater(const SliceResampler<T, I>& resampler, int dir, float w)
{
  return resampler.Shift() > 0.0f ? w >= 0.5f : dir < 0;
}

/// The in-slice point (u, v) of pixel s's sample between slices, a fraction w of the way along
/// its ray from its point on the slice of row `from` to its point on the slice of row `to`:
/// the two points interpolated. Exact for perspective rays too, since a ray is straight and
/// its axis coordinate moves by the same fraction.
template <bool Perspective>
inline void BetweenPoint(
  const RowPoints& from, const RowPoints& to, int s, float w, float& u, float& v)
{
  float ua, va, ub, vb;
  from.At<Perspective>(s, ua, va);
  to.At<Perspective>(s, ub, vb);
  u = Interpolated(ua, ub, w);
  v = Interpolated(va, vb, w);
}

/// The scalar of a sample between slices at its in-slice point (u, v) (BetweenPoint), a fraction w
/// of the way from slice `earlier` to slice `later` (their voxels (0, 0)): trilinear, the two
/// slices resampled at the point itself and interpolated by w; nearest, the voxel of the
/// slice NearestIsLater picks. Both renderers take these samples, so they match bit for bit.
template <class T, Interpolation I>
inline float SampleBetween(const SliceResampler<T, I>& resampler, const T* earlier, const T* later,
  int dir, float u, float v, float w)
{
  if (I == Interpolation::Nearest)
    return resampler.Sample(NearestIsLater(resampler, dir, w) ? later : earlier, u, v);
  return Interpolated(resampler.Sample(earlier, u, v), resampler.Sample(later, u, v), w);
}

/// The light of that sample (SampleLight::At on both slices at the point, by w; nearest: the
/// slice NearestIsLater picks). The slices are given by the element offsets of their voxels
/// (0, 0).
template <class T, Interpolation I>
inline LightFactors LightBetween(const SampleLight& light, const SliceResampler<T, I>& resampler,
  std::ptrdiff_t earlier, std::ptrdiff_t later, int dir, float u, float v, float w)
{
  if constexpr (I == Interpolation::Nearest)
    return light.At(resampler, NearestIsLater(resampler, dir, w) ? later : earlier, u, v);
  else
    return light.AtBoth(resampler, earlier, later, u, v, w);
}

/// Composites a sample already classified (`sample`, premultiplied: Classify) into a pixel,
/// lit by `light` unless it is null; true when that makes the pixel opaque. Counts samples
/// that add nothing in `transparent`.
inline bool AccumulateClassified(glm::vec4 sample, const LightFactors* light, glm::vec4& pixel,
  bool terminate, float threshold, std::uint64_t& transparent)
{
  if (light && sample.a > 0.0f)
    sample = light->Apply(sample);
  if (!(sample.a > 0.0f))
  {
    ++transparent;
    return false;
  }
  CompositeFrontToBack(pixel, sample);
  return terminate && pixel.a >= threshold;
}

/// Composites table entry e (-1: a NaN sample, nothing) at `units` unit distances into a pixel,
/// lit by `light` unless it is null; true when that makes the pixel opaque. Counts samples that
/// add nothing in `transparent`.
template <bool Perspective>
inline bool AccumulateSample(const ClassificationTable& table, int e, float units,
  const LightFactors* light, glm::vec4& pixel, bool terminate, float threshold,
  std::uint64_t& transparent)
{
  if (e < 0)
    return false;
  return AccumulateClassified(
    Classify<Perspective>(table, e, units), light, pixel, terminate, threshold, transparent);
}

/// The scalar code for a run's samples between slices: entries[i] is the table entry (-1 for
/// NaN) of pixel s + i's sample a fraction w of the way from slice `earlier`, whose row is
/// `from`, to slice `later`, whose row is `to` (BetweenPoint, SampleBetween), i < n.
template <class T, Interpolation I, bool Perspective>
void SampleBetweenRun(const SliceResampler<T, I>& resampler, const EntryLookup& lookup,
  const T* earlier, const T* later, int dir, const RowPoints& from, const RowPoints& to, float w,
  int s, int n, int* entries)
{
  for (int i = 0; i < n; ++i)
  {
    float u, v;
    BetweenPoint<Perspective>(from, to, s + i, w, u, v);
    entries[i] =
      lookup.template operator()<T>(SampleBetween(resampler, earlier, later, dir, u, v, w));
  }
}

/// The same in AVX2 (ScanlineSamplerAVX2.cpp), for the types of HasVectorKernel, with
/// SampleRunAVX2's room and limits.
template <class T, Interpolation I, bool Perspective>
void SampleBetweenRunAVX2(const SliceResampler<T, I>& resampler, const EntryLookup& lookup,
  const T* earlier, const T* later, int dir, const RowPoints& from, const RowPoints& to, float w,
  int s, int n, int* entries);

template <class T, Interpolation I, bool Perspective>
using SampleBetweenRunFunction = void (*)(const SliceResampler<T, I>&, const EntryLookup&, const T*,
  const T*, int, const RowPoints&, const RowPoints&, float, int, int, int*);

/// AccumulateClassified lit, with the light found only for a sample that is not transparent:
/// `light()` gives its LightFactors. The same bits as AccumulateClassified given that light.
template <class LightOf>
inline bool AccumulateLitClassified(glm::vec4 sample, const LightOf& light, glm::vec4& pixel,
  bool terminate, float threshold, std::uint64_t& transparent)
{
  if (sample.a > 0.0f)
    sample = light().Apply(sample);
  if (!(sample.a > 0.0f))
  {
    ++transparent;
    return false;
  }
  CompositeFrontToBack(pixel, sample);
  return terminate && pixel.a >= threshold;
}

/// The classification of a multi-component sample's channels (VolumeScene): their tables,
/// weights, and unit distances as fractions of channel 0's (perspective samples carry
/// channel 0's spacing in its unit distances).
struct ChannelTables
{
  ComponentMode Mode = ComponentMode::Independent;
  int Count = 1;
  const ClassificationTable* Tables[4] = {};
  float Weights[4] = { 1.0f, 1.0f, 1.0f, 1.0f };
  float UnitRatio[4] = { 1.0f, 1.0f, 1.0f, 1.0f };
};

/// The premultiplied sample of channels' entries (-1: NaN) and values at `units` unit
/// distances of channel 0 (ComponentMode), or a transparent one. Independent components lit:
/// `light[k]` is channel k's (its opacity factor, and its colour term lit as
/// LightFactors::Apply does), as the fixed-point mapper shades each component.
template <bool Perspective>
inline glm::vec4 MixChannels(const ChannelTables& t, const int* entries, const float* values,
  float units, const LightFactors* light = nullptr)
{
  if (t.Mode == ComponentMode::Independent)
  {
    glm::vec3 rgb(0.0f);
    float sum = 0.0f, squares = 0.0f;
    for (int k = 0; k < t.Count; ++k)
    {
      const int e = entries[k];
      if (e < 0)
        continue;
      float a = Classify<Perspective>(*t.Tables[k], e, units * t.UnitRatio[k]).a * t.Weights[k];
      if (light)
      {
        a *= light[k].Opacity;
        rgb += t.Tables[k]->Color[e] * a * light[k].Diffuse + a * light[k].Specular;
      }
      else
        rgb += t.Tables[k]->Color[e] * a;
      sum += a;
      squares += a * a;
    }
    if (!(sum > 0.0f))
      return glm::vec4(0.0f);
    return glm::vec4(glm::min(rgb, glm::vec3(1.0f)), std::min(squares / sum, 1.0f));
  }
  if (entries[0] < 0)
    return glm::vec4(0.0f);
  const float a = Classify<Perspective>(*t.Tables[0], entries[0], units).a;
  if (t.Mode == ComponentMode::ColorAndOpacity)
    return entries[1] < 0 ? glm::vec4(0.0f) : glm::vec4(t.Tables[1]->Color[entries[1]] * a, a);
  const glm::vec3 rgb =
    glm::clamp(glm::vec3(values[1], values[2], values[3]) * (1.0f / 255.0f), 0.0f, 1.0f);
  return glm::vec4(rgb * a, a);
}

/// Perspective opacity correction for a run: alphas[i] = CorrectedOpacity(logT[entries[i]],
/// units[i]) (0 for a NaN sample, entry -1). The scalar code, and the AVX2 kernel, which
/// writes `alphas` and reads `entries` up to n rounded up to a multiple of 8, but reads
/// `units` only up to n.
void CorrectRun(
  const float* logTransparency, const int* entries, const float* units, int n, float* alphas);
void CorrectRunAVX2(
  const float* logTransparency, const int* entries, const float* units, int n, float* alphas);
using CorrectRunFunction = void (*)(const float*, const int*, const float*, int, float*);
inline CorrectRunFunction ChooseCorrectRun(InstructionSet set)
{
#if defined(__x86_64__) || defined(__i386__)
  if (set == InstructionSet::AVX2)
    return &CorrectRunAVX2;
#endif
  (void)set;
  return &CorrectRun;
}

/// Pre-integrated segments' opacities for a run: alphas[i] = CorrectedOpacity(meanLogs[i],
/// units ? units[i] : common) (SegmentMeanLog). The scalar code, and the AVX2 kernel, which
/// writes `alphas` and reads `meanLogs` up to n rounded up to a multiple of 8, but reads
/// `units` only up to n.
void CorrectMeansRun(const float* meanLogs, const float* units, float common, int n, float* alphas);
void CorrectMeansRunAVX2(
  const float* meanLogs, const float* units, float common, int n, float* alphas);
using CorrectMeansRunFunction = void (*)(const float*, const float*, float, int, float*);
inline CorrectMeansRunFunction ChooseCorrectMeansRun(InstructionSet set)
{
#if defined(__x86_64__) || defined(__i386__)
  if (set == InstructionSet::AVX2)
    return &CorrectMeansRunAVX2;
#endif
  (void)set;
  return &CorrectMeansRun;
}

template <class T, Interpolation I, bool Perspective>
using SampleRunFunction = void (*)(const SliceResampler<T, I>&, const EntryLookup&, const T*,
  const RowPoints&, int, int, int*, float*);

/// The kernel for `set`, falling back to the scalar code where the AVX2 one does not exist.
template <class T, Interpolation I, bool Perspective>
SampleRunFunction<T, I, Perspective> ChooseSampleRun(InstructionSet set)
{
  if constexpr (HasVectorKernel<T>())
  {
    if (set == InstructionSet::AVX2)
    {
      return &SampleRunAVX2<T, I, Perspective>;
    }
  }
  return &SampleRun<T, I, Perspective>;
}

/// The same for the samples between slices.
template <class T, Interpolation I, bool Perspective>
SampleBetweenRunFunction<T, I, Perspective> ChooseSampleBetweenRun(InstructionSet set)
{
  if constexpr (HasVectorKernel<T>())
  {
    if (set == InstructionSet::AVX2)
    {
      return &SampleBetweenRunAVX2<T, I, Perspective>;
    }
  }
  return &SampleBetweenRun<T, I, Perspective>;
}

} // namespace slicecast
