// The frame the renderers write: premultiplied RGBA in float, row 0 at the bottom.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace slicecast
{

/// Premultiplied RGBA, one glm::vec4 a pixel, rows bottom to top (VTK's display order).
struct RGBAImage
{
  int Width = 0;
  int Height = 0;
  std::vector<glm::vec4> Pixels;

  /// Resizes and clears to transparent black; keeps the memory when the size does not grow.
  void Reset(int width, int height)
  {
    this->Width = width;
    this->Height = height;
    this->Pixels.assign(std::size_t(width) * height, glm::vec4(0.0f));
  }
  glm::vec4& At(int s, int t) { return this->Pixels[std::size_t(t) * this->Width + s]; }
  const glm::vec4& At(int s, int t) const { return this->Pixels[std::size_t(t) * this->Width + s]; }

  /// 8-bit premultiplied RGBA, rows bottom to top, rounded to nearest.
  void ToBytes(std::vector<std::uint8_t>& out) const;
  /// The same into `out`, each pixel a `scale` x `scale` block: Height * scale rows of
  /// Width * scale * 4 bytes.
  void ToBytes(std::uint8_t* out, int scale) const;
};

/// vtkFixedPointVolumeRayCastMapper's FinalColorWindow / FinalColorLevel, in place: each
/// colour channel c of a pixel of opacity a becomes clamp(c / window + (0.5 - level / window) a,
/// 0, 1), which is the unpremultiplied colour c / a mapped through the window, (c / a - level)
/// / window + 0.5, premultiplied again and clamped as the fixed-point mapper clamps it (so a
/// channel may exceed its alpha); alpha is left as it is. A negative window inverts the colours.
/// Window 1 and level 0.5 are the identity; a window of 0 is not a window, and leaves the
/// image as it is.
void ApplyColorWindowLevel(RGBAImage& image, float window, float level);

} // namespace slicecast
