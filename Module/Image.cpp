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

} // namespace slicecast
