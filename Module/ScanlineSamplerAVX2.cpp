// The AVX2 kernels of ScanlineSampler.h: eight pixels of a scanline at a time, lane for lane
// the operations of SliceResampler::Sample, EntryLookup and RowPoints::At, and for samples
// between slices of BetweenPoint and SampleBetween.
//
// Only the functions below are compiled for AVX2 (a target attribute, not a flag for the whole
// file), so that no inline function shared with the rest of the engine is ever emitted with
// AVX2 instructions; they run only after BestInstructionSet() has found AVX2.
#include "ScanlineSampler.h"

#include <immintrin.h>

#include <cstdint>

namespace slicecast
{

InstructionSet BestInstructionSet()
{
#if defined(__x86_64__) || defined(__i386__)
  static const bool avx2 = __builtin_cpu_supports("avx2");
  return avx2 ? InstructionSet::AVX2 : InstructionSet::Scalar;
#else
  return InstructionSet::Scalar;
#endif
}

void CorrectRun(
  const float* logTransparency, const int* entries, const float* units, int n, float* alphas)
{
  for (int i = 0; i < n; ++i)
  {
    alphas[i] = entries[i] < 0 ? 0.0f : CorrectedOpacity(logTransparency[entries[i]], units[i]);
  }
}

void CorrectMeansRun(const float* meanLogs, const float* units, float common, int n, float* alphas)
{
  for (int i = 0; i < n; ++i)
  {
    alphas[i] = CorrectedOpacity(meanLogs[i], units ? units[i] : common);
  }
}

#if defined(__x86_64__) || defined(__i386__)
#define SLICECAST_AVX2 __attribute__((target("avx2")))

namespace
{

// Eight voxels at element offsets `offset` from `slice`, as floats.
template <class T>
SLICECAST_AVX2 inline __m256 Load(const T* slice, __m256i offset)
{
  if constexpr (std::is_same<T, float>::value)
  {
    return _mm256_i32gather_ps(slice, offset, 4);
  }
  else
  {
    // 8 and 16-bit voxels: a 32-bit load at the voxel, keeping its low bits (VectorOverread).
    const __m256i word =
      _mm256_i32gather_epi32(reinterpret_cast<const int*>(slice), offset, sizeof(T));
    __m256i value;
    if constexpr (sizeof(T) == 4)
      value = word;
    else if constexpr (std::is_signed<T>::value)
      value = _mm256_srai_epi32(_mm256_slli_epi32(word, 32 - 8 * sizeof(T)), 32 - 8 * sizeof(T));
    else
      value = _mm256_and_si256(word, _mm256_set1_epi32((1 << (8 * sizeof(T))) - 1));
    return _mm256_cvtepi32_ps(value);
  }
}

SLICECAST_AVX2 inline __m256i ClampIndex(__m256i i, __m256i last)
{
  return _mm256_min_epi32(_mm256_max_epi32(i, _mm256_setzero_si256()), last);
}

// RowPoints::At for lanes x (float(s + i + lane) is exact, as float(s) is in the scalar code).
template <bool Perspective>
SLICECAST_AVX2 inline void Points8(const RowPoints& row, __m256 x, __m256& u, __m256& v)
{
  u = _mm256_add_ps(_mm256_set1_ps(row.U0), _mm256_mul_ps(x, _mm256_set1_ps(row.dU)));
  v = _mm256_add_ps(_mm256_set1_ps(row.V0), _mm256_mul_ps(x, _mm256_set1_ps(row.dV)));
  if (Perspective)
  {
    const __m256 q =
      _mm256_add_ps(_mm256_set1_ps(row.Q0), _mm256_mul_ps(x, _mm256_set1_ps(row.dQ)));
    u = _mm256_div_ps(u, q);
    v = _mm256_div_ps(v, q);
  }
}

// Interpolated(from, to, w), with w == 1/2 decided by the caller (`half`).
SLICECAST_AVX2 inline __m256 Interpolated8(__m256 from, __m256 to, float w, bool half)
{
  if (half)
    return _mm256_mul_ps(_mm256_set1_ps(0.5f), _mm256_add_ps(from, to));
  return _mm256_add_ps(
    _mm256_mul_ps(from, _mm256_set1_ps(1.0f - w)), _mm256_mul_ps(to, _mm256_set1_ps(w)));
}

// SliceResampler::Stencil: the offsets of the voxels of the points (nearest: of the nearest
// voxel), with their weights along u and v for linear interpolation.
template <class T, Interpolation I>
SLICECAST_AVX2 inline __m256i Stencil8(
  const SliceResampler<T, I>& resampler, __m256 u, __m256 v, __m256& fu, __m256& fv)
{
  const __m256i strideU = _mm256_set1_epi32(static_cast<int>(resampler.StrideOfU()));
  const __m256i strideV = _mm256_set1_epi32(static_cast<int>(resampler.StrideOfV()));
  __m256i iu, iv;
  if (I == Interpolation::Nearest)
  {
    fu = fv = _mm256_setzero_ps();
    const __m256 shift = _mm256_set1_ps(resampler.Shift());
    iu = ClampIndex(
      _mm256_cvttps_epi32(_mm256_add_ps(u, shift)), _mm256_set1_epi32(resampler.LastOfU()));
    iv = ClampIndex(
      _mm256_cvttps_epi32(_mm256_add_ps(v, shift)), _mm256_set1_epi32(resampler.LastOfV()));
  }
  else
  {
    iu = ClampIndex(_mm256_cvttps_epi32(u), _mm256_set1_epi32(resampler.LastOfU() - 1));
    iv = ClampIndex(_mm256_cvttps_epi32(v), _mm256_set1_epi32(resampler.LastOfV() - 1));
    fu = _mm256_sub_ps(u, _mm256_cvtepi32_ps(iu));
    fv = _mm256_sub_ps(v, _mm256_cvtepi32_ps(iv));
  }
  return _mm256_add_epi32(_mm256_mullo_epi32(iu, strideU), _mm256_mullo_epi32(iv, strideV));
}

// The two voxels of a 32-bit word loaded at a voxel of 8 or 16 bits (VectorOverread): the
// voxel itself (low) and the next one (high), as floats.
template <class T>
SLICECAST_AVX2 inline void Split(__m256i word, __m256& low, __m256& high)
{
  constexpr int bits = 8 * sizeof(T);
  __m256i l, h;
  if constexpr (std::is_signed<T>::value)
  {
    l = _mm256_srai_epi32(_mm256_slli_epi32(word, 32 - bits), 32 - bits);
    h = _mm256_srai_epi32(_mm256_slli_epi32(word, 32 - 2 * bits), 32 - bits);
  }
  else
  {
    l = _mm256_and_si256(word, _mm256_set1_epi32((1 << bits) - 1));
    h = _mm256_and_si256(_mm256_srli_epi32(word, bits), _mm256_set1_epi32((1 << bits) - 1));
  }
  low = _mm256_cvtepi32_ps(l);
  high = _mm256_cvtepi32_ps(h);
}

// SliceResampler::Sample at a stencil (Stencil8) of `slice`. For voxels of 8 and 16 bits
// whose u or v neighbour is the next element (the slices across z, and across y), each
// 32-bit gather brings two of the four voxels: two gathers instead of four, the same values.
template <class T, Interpolation I>
SLICECAST_AVX2 inline __m256 Sample8(
  const SliceResampler<T, I>& resampler, const T* slice, __m256i offset, __m256 fu, __m256 fv)
{
  if (I == Interpolation::Nearest)
    return Load(slice, offset);
  const __m256i strideU = _mm256_set1_epi32(static_cast<int>(resampler.StrideOfU()));
  const __m256i strideV = _mm256_set1_epi32(static_cast<int>(resampler.StrideOfV()));
  __m256 a, b, c, d;
  bool paired = false;
  if constexpr (sizeof(T) < 4)
  {
    const auto* words = reinterpret_cast<const int*>(slice);
    paired = resampler.StrideOfU() == 1 || resampler.StrideOfV() == 1;
    if (resampler.StrideOfU() == 1)
    {
      Split<T>(_mm256_i32gather_epi32(words, offset, sizeof(T)), a, b);
      Split<T>(_mm256_i32gather_epi32(words, _mm256_add_epi32(offset, strideV), sizeof(T)), c, d);
    }
    else if (resampler.StrideOfV() == 1)
    {
      Split<T>(_mm256_i32gather_epi32(words, offset, sizeof(T)), a, c);
      Split<T>(_mm256_i32gather_epi32(words, _mm256_add_epi32(offset, strideU), sizeof(T)), b, d);
    }
  }
  if (!paired)
  {
    a = Load(slice, offset);
    b = Load(slice, _mm256_add_epi32(offset, strideU));
    c = Load(slice, _mm256_add_epi32(offset, strideV));
    d = Load(slice, _mm256_add_epi32(_mm256_add_epi32(offset, strideU), strideV));
  }
  const __m256 lower = _mm256_add_ps(a, _mm256_mul_ps(fu, _mm256_sub_ps(b, a)));
  const __m256 upper = _mm256_add_ps(c, _mm256_mul_ps(fu, _mm256_sub_ps(d, c)));
  return _mm256_add_ps(lower, _mm256_mul_ps(fv, _mm256_sub_ps(upper, lower)));
}

// EntryLookup: clamp to [0, last], truncate; NaN -> -1.
template <class T>
SLICECAST_AVX2 inline __m256i Entries8(const EntryLookup& lookup, __m256 value)
{
  const __m256 entry = _mm256_add_ps(
    _mm256_mul_ps(value, _mm256_set1_ps(lookup.ScaleOf())), _mm256_set1_ps(lookup.BiasOf()));
  const __m256 last = _mm256_set1_ps(static_cast<float>(lookup.LastEntry()));
  __m256i e = _mm256_cvttps_epi32(_mm256_min_ps(_mm256_max_ps(entry, _mm256_setzero_ps()), last));
  if (std::is_floating_point<T>::value)
  {
    const __m256i nan = _mm256_castps_si256(_mm256_cmp_ps(value, value, _CMP_UNORD_Q));
    e = _mm256_or_si256(e, nan); // all ones: -1
  }
  return e;
}

// The last pixel of a run of n from s, for every lane. The lanes of a run's last eight that lie
// past its end sample that pixel again rather than the pixels beyond it: they are not used,
// and under minification, where neighbouring pixels lie voxels apart, each of them would
// otherwise read cache lines that nothing else needs (on the phantom at 200x680, about one
// sample in a scanline's run, seven such reads for each).
SLICECAST_AVX2 inline __m256 LastPixel(int s, int n)
{
  return _mm256_set1_ps(static_cast<float>(s + n - 1));
}

// The kernels themselves. Defined apart from SampleRunAVX2 and SampleBetweenRunAVX2, whose
// declarations in the header (seen by code compiled for any CPU) carry no target attribute,
// so that the attribute is the first these templates see.
template <class T, Interpolation I, bool Perspective>
SLICECAST_AVX2 void Kernel(const SliceResampler<T, I>& resampler, const EntryLookup& lookup,
  const T* slice, const RowPoints& row, int s, int n, int* entries, float* values)
{
  const __m256 lanes = _mm256_setr_ps(0.0f, 1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 6.0f, 7.0f);
  const __m256 last = LastPixel(s, n);
  for (int i = 0; i < n; i += 8)
  {
    const __m256 x =
      _mm256_min_ps(_mm256_add_ps(_mm256_set1_ps(static_cast<float>(s + i)), lanes), last);
    __m256 u, v, fu, fv;
    Points8<Perspective>(row, x, u, v);
    const __m256i offset = Stencil8(resampler, u, v, fu, fv);
    const __m256 value = Sample8(resampler, slice, offset, fu, fv);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(entries + i), Entries8<T>(lookup, value));
    if (values)
      _mm256_storeu_ps(values + i, value);
  }
}

// BetweenPoint, SampleBetween and EntryLookup lane by lane; the two slices share the stencil.
template <class T, Interpolation I, bool Perspective>
SLICECAST_AVX2 void BetweenKernel(const SliceResampler<T, I>& resampler, const EntryLookup& lookup,
  const T* earlier, const T* later, int dir, const RowPoints& from, const RowPoints& to, float w,
  int s, int n, int* entries)
{
  const __m256 lanes = _mm256_setr_ps(0.0f, 1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 6.0f, 7.0f);
  const bool half = w == 0.5f;
  const T* nearest = NearestIsLater(resampler, dir, w) ? later : earlier;
  const __m256 last = LastPixel(s, n);
  for (int i = 0; i < n; i += 8)
  {
    const __m256 x =
      _mm256_min_ps(_mm256_add_ps(_mm256_set1_ps(static_cast<float>(s + i)), lanes), last);
    __m256 ua, va, ub, vb, fu, fv;
    Points8<Perspective>(from, x, ua, va);
    Points8<Perspective>(to, x, ub, vb);
    const __m256 u = Interpolated8(ua, ub, w, half), v = Interpolated8(va, vb, w, half);
    const __m256i offset = Stencil8(resampler, u, v, fu, fv);
    const __m256 value = I == Interpolation::Nearest
      ? Sample8(resampler, nearest, offset, fu, fv)
      : Interpolated8(Sample8(resampler, earlier, offset, fu, fv),
          Sample8(resampler, later, offset, fu, fv), w, half);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(entries + i), Entries8<T>(lookup, value));
  }
}

// ExpNonPositive, lane by lane.
SLICECAST_AVX2 inline __m256 ExpNonPositive8(__m256 x)
{
  x = _mm256_min_ps(_mm256_max_ps(x, _mm256_set1_ps(-87.0f)), _mm256_setzero_ps());
  const __m256 n = _mm256_floor_ps(
    _mm256_add_ps(_mm256_mul_ps(x, _mm256_set1_ps(1.44269504088896341f)), _mm256_set1_ps(0.5f)));
  __m256 r = _mm256_sub_ps(x, _mm256_mul_ps(n, _mm256_set1_ps(0.693359375f)));
  r = _mm256_sub_ps(r, _mm256_mul_ps(n, _mm256_set1_ps(-2.12194440e-4f)));
  __m256 p = _mm256_set1_ps(1.9875691500e-4f);
  p = _mm256_add_ps(_mm256_mul_ps(p, r), _mm256_set1_ps(1.3981999507e-3f));
  p = _mm256_add_ps(_mm256_mul_ps(p, r), _mm256_set1_ps(8.3334519073e-3f));
  p = _mm256_add_ps(_mm256_mul_ps(p, r), _mm256_set1_ps(4.1665795894e-2f));
  p = _mm256_add_ps(_mm256_mul_ps(p, r), _mm256_set1_ps(1.6666665459e-1f));
  p = _mm256_add_ps(_mm256_mul_ps(p, r), _mm256_set1_ps(5.0000001201e-1f));
  const __m256 e =
    _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(p, _mm256_mul_ps(r, r)), r), _mm256_set1_ps(1.0f));
  const __m256i bits =
    _mm256_slli_epi32(_mm256_add_epi32(_mm256_cvttps_epi32(n), _mm256_set1_epi32(127)), 23);
  return _mm256_mul_ps(e, _mm256_castsi256_ps(bits));
}

SLICECAST_AVX2 void CorrectKernel(
  const float* logTransparency, const int* entries, const float* units, int n, float* alphas)
{
  const __m256i lanes = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  for (int i = 0; i < n; i += 8)
  {
    // Lanes past n hold whatever the buffer held: read entry 0 for them.
    const __m256i valid = _mm256_cmpgt_epi32(_mm256_set1_epi32(n - i), lanes);
    const __m256i e =
      _mm256_and_si256(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(entries + i)), valid);
    const __m256i nan = _mm256_cmpgt_epi32(_mm256_setzero_si256(), e); // entry -1
    const __m256 logT =
      _mm256_i32gather_ps(logTransparency, _mm256_max_epi32(e, _mm256_setzero_si256()), 4);
    // Only the run's own units: past its end they belong to other rows, maybe other threads.
    const __m256 x = _mm256_mul_ps(logT, _mm256_maskload_ps(units + i, valid));
    const __m256 alpha = _mm256_sub_ps(_mm256_set1_ps(1.0f), ExpNonPositive8(x));
    _mm256_storeu_ps(alphas + i, _mm256_andnot_ps(_mm256_castsi256_ps(nan), alpha));
  }
}

SLICECAST_AVX2 void CorrectMeansKernel(
  const float* meanLogs, const float* units, float common, int n, float* alphas)
{
  const __m256i lanes = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  for (int i = 0; i < n; i += 8)
  {
    // Only the run's own units: past its end they belong to other rows, maybe other threads.
    const __m256 u = units
      ? _mm256_maskload_ps(units + i, _mm256_cmpgt_epi32(_mm256_set1_epi32(n - i), lanes))
      : _mm256_set1_ps(common);
    const __m256 x = _mm256_mul_ps(_mm256_loadu_ps(meanLogs + i), u);
    _mm256_storeu_ps(alphas + i, _mm256_sub_ps(_mm256_set1_ps(1.0f), ExpNonPositive8(x)));
  }
}

} // namespace

void CorrectMeansRunAVX2(
  const float* meanLogs, const float* units, float common, int n, float* alphas)
{
  CorrectMeansKernel(meanLogs, units, common, n, alphas);
}

void CorrectRunAVX2(
  const float* logTransparency, const int* entries, const float* units, int n, float* alphas)
{
  CorrectKernel(logTransparency, entries, units, n, alphas);
}

template <class T, Interpolation I, bool Perspective>
void SampleRunAVX2(const SliceResampler<T, I>& resampler, const EntryLookup& lookup, const T* slice,
  const RowPoints& row, int s, int n, int* entries, float* values)
{
  Kernel<T, I, Perspective>(resampler, lookup, slice, row, s, n, entries, values);
}

template <class T, Interpolation I, bool Perspective>
void SampleBetweenRunAVX2(const SliceResampler<T, I>& resampler, const EntryLookup& lookup,
  const T* earlier, const T* later, int dir, const RowPoints& from, const RowPoints& to, float w,
  int s, int n, int* entries)
{
  BetweenKernel<T, I, Perspective>(
    resampler, lookup, earlier, later, dir, from, to, w, s, n, entries);
}

// The kernels, for each scalar type of HasVectorKernel, interpolation and projection.
#define SLICECAST_KERNELS(T, I, P)                                                                 \
  template void SampleRunAVX2<T, I, P>(const SliceResampler<T, I>&, const EntryLookup&, const T*,  \
    const RowPoints&, int, int, int*, float*);                                                     \
  template void SampleBetweenRunAVX2<T, I, P>(const SliceResampler<T, I>&, const EntryLookup&,     \
    const T*, const T*, int, const RowPoints&, const RowPoints&, float, int, int, int*);
#define SLICECAST_TYPE_KERNELS(T)                                                                  \
  SLICECAST_KERNELS(T, Interpolation::Linear, false)                                               \
  SLICECAST_KERNELS(T, Interpolation::Linear, true)                                                \
  SLICECAST_KERNELS(T, Interpolation::Nearest, false)                                              \
  SLICECAST_KERNELS(T, Interpolation::Nearest, true)
SLICECAST_TYPE_KERNELS(std::int8_t)
SLICECAST_TYPE_KERNELS(std::uint8_t)
SLICECAST_TYPE_KERNELS(std::int16_t)
SLICECAST_TYPE_KERNELS(std::uint16_t)
SLICECAST_TYPE_KERNELS(std::int32_t)
SLICECAST_TYPE_KERNELS(float)
#undef SLICECAST_TYPE_KERNELS
#undef SLICECAST_KERNELS

#endif

} // namespace slicecast
