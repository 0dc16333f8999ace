// The AVX2 kernel of ScanlineSampler.h: eight pixels of a scanline at a time, lane for lane
// the operations of SliceResampler::Sample, EntryLookup and RowPoints::At.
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

// The kernel itself. Defined apart from SampleRunAVX2, whose declaration in the header (seen
// by code compiled for any CPU) carries no target attribute, so that the attribute is the
// first this template sees.
template <class T, Interpolation I, bool Perspective>
SLICECAST_AVX2 void Kernel(const SliceResampler<T, I>& resampler, const EntryLookup& lookup,
  const T* slice, const RowPoints& row, int s, int n, int* entries, float* values)
{
  const __m256 lanes = _mm256_setr_ps(0.0f, 1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 6.0f, 7.0f);
  const __m256 u0 = _mm256_set1_ps(row.U0), du = _mm256_set1_ps(row.dU);
  const __m256 v0 = _mm256_set1_ps(row.V0), dv = _mm256_set1_ps(row.dV);
  const __m256 q0 = _mm256_set1_ps(row.Q0), dq = _mm256_set1_ps(row.dQ);
  const __m256i strideU = _mm256_set1_epi32(static_cast<int>(resampler.StrideOfU()));
  const __m256i strideV = _mm256_set1_epi32(static_cast<int>(resampler.StrideOfV()));
  const __m256 scale = _mm256_set1_ps(lookup.ScaleOf()), bias = _mm256_set1_ps(lookup.BiasOf());
  const __m256 lastEntry = _mm256_set1_ps(static_cast<float>(lookup.LastEntry()));
  for (int i = 0; i < n; i += 8)
  {
    // RowPoints::At: float(s + i + lane) is exact, as float(s) is in the scalar code.
    const __m256 x = _mm256_add_ps(_mm256_set1_ps(static_cast<float>(s + i)), lanes);
    __m256 u = _mm256_add_ps(u0, _mm256_mul_ps(x, du));
    __m256 v = _mm256_add_ps(v0, _mm256_mul_ps(x, dv));
    if (Perspective)
    {
      const __m256 q = _mm256_add_ps(q0, _mm256_mul_ps(x, dq));
      u = _mm256_div_ps(u, q);
      v = _mm256_div_ps(v, q);
    }
    // SliceResampler::Sample.
    __m256 value;
    if (I == Interpolation::Nearest)
    {
      const __m256 shift = _mm256_set1_ps(resampler.Shift());
      const __m256i iu = ClampIndex(
        _mm256_cvttps_epi32(_mm256_add_ps(u, shift)), _mm256_set1_epi32(resampler.LastOfU()));
      const __m256i iv = ClampIndex(
        _mm256_cvttps_epi32(_mm256_add_ps(v, shift)), _mm256_set1_epi32(resampler.LastOfV()));
      const __m256i offset =
        _mm256_add_epi32(_mm256_mullo_epi32(iu, strideU), _mm256_mullo_epi32(iv, strideV));
      value = Load(slice, offset);
    }
    else
    {
      const __m256i iu =
        ClampIndex(_mm256_cvttps_epi32(u), _mm256_set1_epi32(resampler.LastOfU() - 1));
      const __m256i iv =
        ClampIndex(_mm256_cvttps_epi32(v), _mm256_set1_epi32(resampler.LastOfV() - 1));
      const __m256 fu = _mm256_sub_ps(u, _mm256_cvtepi32_ps(iu));
      const __m256 fv = _mm256_sub_ps(v, _mm256_cvtepi32_ps(iv));
      const __m256i offset =
        _mm256_add_epi32(_mm256_mullo_epi32(iu, strideU), _mm256_mullo_epi32(iv, strideV));
      const __m256 a = Load(slice, offset);
      const __m256 b = Load(slice, _mm256_add_epi32(offset, strideU));
      const __m256 c = Load(slice, _mm256_add_epi32(offset, strideV));
      const __m256 d = Load(slice, _mm256_add_epi32(_mm256_add_epi32(offset, strideU), strideV));
      const __m256 lower = _mm256_add_ps(a, _mm256_mul_ps(fu, _mm256_sub_ps(b, a)));
      const __m256 upper = _mm256_add_ps(c, _mm256_mul_ps(fu, _mm256_sub_ps(d, c)));
      value = _mm256_add_ps(lower, _mm256_mul_ps(fv, _mm256_sub_ps(upper, lower)));
    }
    // EntryLookup: clamp to [0, last], truncate; NaN -> -1.
    const __m256 entry = _mm256_add_ps(_mm256_mul_ps(value, scale), bias);
    __m256i e =
      _mm256_cvttps_epi32(_mm256_min_ps(_mm256_max_ps(entry, _mm256_setzero_ps()), lastEntry));
    if (std::is_floating_point<T>::value)
    {
      const __m256i nan = _mm256_castps_si256(_mm256_cmp_ps(value, value, _CMP_UNORD_Q));
      e = _mm256_or_si256(e, nan); // all ones: -1
    }
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(entries + i), e);
    if (values)
      _mm256_storeu_ps(values + i, value);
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

} // namespace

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

// The kernels, for each scalar type of HasVectorKernel, interpolation and projection.
template void SampleRunAVX2<std::int8_t, Interpolation::Linear, false>(
  const SliceResampler<std::int8_t, Interpolation::Linear>&, const EntryLookup&, const std::int8_t*,
  const RowPoints&, int, int, int*, float*);
template void SampleRunAVX2<std::int8_t, Interpolation::Linear, true>(
  const SliceResampler<std::int8_t, Interpolation::Linear>&, const EntryLookup&, const std::int8_t*,
  const RowPoints&, int, int, int*, float*);
template void SampleRunAVX2<std::int8_t, Interpolation::Nearest, false>(
  const SliceResampler<std::int8_t, Interpolation::Nearest>&, const EntryLookup&,
  const std::int8_t*, const RowPoints&, int, int, int*, float*);
template void SampleRunAVX2<std::int8_t, Interpolation::Nearest, true>(
  const SliceResampler<std::int8_t, Interpolation::Nearest>&, const EntryLookup&,
  const std::int8_t*, const RowPoints&, int, int, int*, float*);
template void SampleRunAVX2<std::uint8_t, Interpolation::Linear, false>(
  const SliceResampler<std::uint8_t, Interpolation::Linear>&, const EntryLookup&,
  const std::uint8_t*, const RowPoints&, int, int, int*, float*);
template void SampleRunAVX2<std::uint8_t, Interpolation::Linear, true>(
  const SliceResampler<std::uint8_t, Interpolation::Linear>&, const EntryLookup&,
  const std::uint8_t*, const RowPoints&, int, int, int*, float*);
template void SampleRunAVX2<std::uint8_t, Interpolation::Nearest, false>(
  const SliceResampler<std::uint8_t, Interpolation::Nearest>&, const EntryLookup&,
  const std::uint8_t*, const RowPoints&, int, int, int*, float*);
template void SampleRunAVX2<std::uint8_t, Interpolation::Nearest, true>(
  const SliceResampler<std::uint8_t, Interpolation::Nearest>&, const EntryLookup&,
  const std::uint8_t*, const RowPoints&, int, int, int*, float*);
template void SampleRunAVX2<std::int16_t, Interpolation::Linear, false>(
  const SliceResampler<std::int16_t, Interpolation::Linear>&, const EntryLookup&,
  const std::int16_t*, const RowPoints&, int, int, int*, float*);
template void SampleRunAVX2<std::int16_t, Interpolation::Linear, true>(
  const SliceResampler<std::int16_t, Interpolation::Linear>&, const EntryLookup&,
  const std::int16_t*, const RowPoints&, int, int, int*, float*);
template void SampleRunAVX2<std::int16_t, Interpolation::Nearest, false>(
  const SliceResampler<std::int16_t, Interpolation::Nearest>&, const EntryLookup&,
  const std::int16_t*, const RowPoints&, int, int, int*, float*);
template void SampleRunAVX2<std::int16_t, Interpolation::Nearest, true>(
  const SliceResampler<std::int16_t, Interpolation::Nearest>&, const EntryLookup&,
  const std::int16_t*, const RowPoints&, int, int, int*, float*);
template void SampleRunAVX2<std::uint16_t, Interpolation::Linear, false>(
  const SliceResampler<std::uint16_t, Interpolation::Linear>&, const EntryLookup&,
  const std::uint16_t*, const RowPoints&, int, int, int*, float*);
template void SampleRunAVX2<std::uint16_t, Interpolation::Linear, true>(
  const SliceResampler<std::uint16_t, Interpolation::Linear>&, const EntryLookup&,
  const std::uint16_t*, const RowPoints&, int, int, int*, float*);
template void SampleRunAVX2<std::uint16_t, Interpolation::Nearest, false>(
  const SliceResampler<std::uint16_t, Interpolation::Nearest>&, const EntryLookup&,
  const std::uint16_t*, const RowPoints&, int, int, int*, float*);
template void SampleRunAVX2<std::uint16_t, Interpolation::Nearest, true>(
  const SliceResampler<std::uint16_t, Interpolation::Nearest>&, const EntryLookup&,
  const std::uint16_t*, const RowPoints&, int, int, int*, float*);
template void SampleRunAVX2<std::int32_t, Interpolation::Linear, false>(
  const SliceResampler<std::int32_t, Interpolation::Linear>&, const EntryLookup&,
  const std::int32_t*, const RowPoints&, int, int, int*, float*);
template void SampleRunAVX2<std::int32_t, Interpolation::Linear, true>(
  const SliceResampler<std::int32_t, Interpolation::Linear>&, const EntryLookup&,
  const std::int32_t*, const RowPoints&, int, int, int*, float*);
template void SampleRunAVX2<std::int32_t, Interpolation::Nearest, false>(
  const SliceResampler<std::int32_t, Interpolation::Nearest>&, const EntryLookup&,
  const std::int32_t*, const RowPoints&, int, int, int*, float*);
template void SampleRunAVX2<std::int32_t, Interpolation::Nearest, true>(
  const SliceResampler<std::int32_t, Interpolation::Nearest>&, const EntryLookup&,
  const std::int32_t*, const RowPoints&, int, int, int*, float*);
template void SampleRunAVX2<float, Interpolation::Linear, false>(
  const SliceResampler<float, Interpolation::Linear>&, const EntryLookup&, const float*,
  const RowPoints&, int, int, int*, float*);
template void SampleRunAVX2<float, Interpolation::Linear, true>(
  const SliceResampler<float, Interpolation::Linear>&, const EntryLookup&, const float*,
  const RowPoints&, int, int, int*, float*);
template void SampleRunAVX2<float, Interpolation::Nearest, false>(
  const SliceResampler<float, Interpolation::Nearest>&, const EntryLookup&, const float*,
  const RowPoints&, int, int, int*, float*);
template void SampleRunAVX2<float, Interpolation::Nearest, true>(
  const SliceResampler<float, Interpolation::Nearest>&, const EntryLookup&, const float*,
  const RowPoints&, int, int, int*, float*);

#endif

} // namespace slicecast
