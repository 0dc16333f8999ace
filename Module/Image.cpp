#include "Image.h"

#include <algorithm>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace slicecast
{

void RGBAImage::ToBytes(std::vector<std::uint8_t>& out) const
{
  out.resize(this->Pixels.size() * 4);
  this->ToBytes(out.data(), 1);
}

namespace
{
// A channel to a byte: clamped to [0, 1] (NaN to 0) and rounded to nearest.
inline std::uint8_t ToByte(float v)
{
  const float low = v > 0.0f ? v : 0.0f;
  return static_cast<std::uint8_t>(static_cast<int>((low < 1.0f ? low : 1.0f) * 255.0f + 0.5f));
}

// `n` channels to bytes, sixteen at a time with SSE2 (x86-64's baseline: maxps gives 0 for
// NaN, as ToByte does), the rest one at a time; the same bytes. GCC does not vectorise
// ToByte's loop itself ("control flow in loop"), and one channel at a time took about nine
// instructions (the loop before it, over each `scale`, about 29).
void ChannelsToBytes(const float* in, std::uint8_t* out, std::size_t n)
{
  std::size_t i = 0;
#if defined(__SSE2__)
  const __m128 zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f), scale = _mm_set1_ps(255.0f),
               half = _mm_set1_ps(0.5f);
  auto convert = [&](const float* p) {
    const __m128 v = _mm_min_ps(_mm_max_ps(_mm_loadu_ps(p), zero), one);
    return _mm_cvttps_epi32(_mm_add_ps(_mm_mul_ps(v, scale), half));
  };
  for (; i + 16 <= n; i += 16)
  {
    const __m128i low = _mm_packs_epi32(convert(in + i), convert(in + i + 4));
    const __m128i high = _mm_packs_epi32(convert(in + i + 8), convert(in + i + 12));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + i), _mm_packus_epi16(low, high));
  }
#endif
  for (; i < n; ++i)
    out[i] = ToByte(in[i]);
}
}

void RGBAImage::ToBytes(std::uint8_t* out, int scale) const
{
  const std::size_t rowBytes = std::size_t(this->Width) * scale * 4;
  for (int t = 0; t < this->Height; ++t)
  {
    // The first of the pixel row's `scale` rows, then copies of it.
    std::uint8_t* row = out + std::size_t(t) * scale * rowBytes;
    // A pixel's four floats, one after another (glm::vec4).
    const float* in =
      reinterpret_cast<const float*>(this->Pixels.data() + std::size_t(t) * this->Width);
    if (scale == 1)
    {
      ChannelsToBytes(in, row, rowBytes);
      continue;
    }
    // The row's pixels converted at the end of the output row (its last Width pixels), then
    // each copied `scale` times from the front: pixel s goes to s * scale, which is never
    // after its own place Width * (scale - 1) + s.
    std::uint8_t* pixels = row + rowBytes - std::size_t(this->Width) * 4;
    ChannelsToBytes(in, pixels, std::size_t(this->Width) * 4);
    for (int s = 0; s < this->Width; ++s)
    {
      std::uint8_t pixel[4];
      std::copy_n(pixels + std::size_t(s) * 4, 4, pixel);
      for (int r = 0; r < scale; ++r)
        std::copy_n(pixel, 4, row + (std::size_t(s) * scale + r) * 4);
    }
    for (int r = 1; r < scale; ++r)
      std::copy(row, row + rowBytes, row + r * rowBytes);
  }
}

void ApplyColorWindowLevel(RGBAImage& image, float window, float level)
{
  if (window == 0.0f || (window == 1.0f && level == 0.5f))
  {
    return;
  }
  const float scale = 1.0f / window;
  const float bias = 0.5f - level / window;
  for (glm::vec4& p : image.Pixels)
  {
    for (int c = 0; c < 3; ++c)
    {
      p[c] = std::clamp(p[c] * scale + bias * p.a, 0.0f, 1.0f);
    }
  }
}

} // namespace slicecast
