#include "Image.h"

#include <algorithm>

namespace slicecast
{

void RGBAImage::ToBytes(std::vector<std::uint8_t>& out) const
{
  out.resize(this->Pixels.size() * 4);
  std::uint8_t* o = out.data();
  for (const glm::vec4& p : this->Pixels)
  {
    for (int c = 0; c < 4; ++c)
    {
      *o++ = static_cast<std::uint8_t>(std::clamp(p[c], 0.0f, 1.0f) * 255.0f + 0.5f);
    }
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
