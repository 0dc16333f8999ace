#include "Image.h"

#include <algorithm>

namespace slicecast
{

void RGBAImage::ToBytes(std::vector<std::uint8_t>& out) const
{
  out.resize(this->Pixels.size() * 4);
  this->ToBytes(out.data(), 1);
}

void RGBAImage::ToBytes(std::uint8_t* out, int scale) const
{
  const std::size_t rowBytes = std::size_t(this->Width) * scale * 4;
  for (int t = 0; t < this->Height; ++t)
  {
    // The first of the pixel row's `scale` rows, then copies of it.
    std::uint8_t* row = out + std::size_t(t) * scale * rowBytes;
    const glm::vec4* in = this->Pixels.data() + std::size_t(t) * this->Width;
    for (int s = 0; s < this->Width; ++s)
      for (int c = 0; c < 4; ++c)
      {
        const auto byte =
          static_cast<std::uint8_t>(std::clamp(in[s][c], 0.0f, 1.0f) * 255.0f + 0.5f);
        for (int r = 0; r < scale; ++r)
          row[(std::size_t(s) * scale + r) * 4 + c] = byte;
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
