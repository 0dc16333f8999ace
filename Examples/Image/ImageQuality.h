// Image quality figures for the benchmark: PSNR and SSIM between RGB byte images, and how
// VTK shows the fixed-point mapper's ray-cast image.
#ifndef SliceCast_ImageQuality_h
#define SliceCast_ImageQuality_h

#include <array>
#include <vector>

namespace slicecast
{

/// PSNR in dB over the three channels, values scaled to [0, 1]; infinity when identical.
double ImagePSNR(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b);

/// Mean SSIM (Wang et al. 2004) of the luminance (Rec. 601 weights), over 8x8 windows
/// stepping by 4 pixels, with the usual constants (K1 0.01, K2 0.03, L 255).
double ImageSSIM(
  const std::vector<unsigned char>& a, const std::vector<unsigned char>& b, int width, int height);

/// What vtkOpenGLRayCastImageDisplayHelper makes of a ray-cast image drawn over a w x h
/// viewport on black, as the fixed-point mapper's images are shown. `image` is w x h pixels
/// (RGBA or RGB, premultiplied, rows bottom to top), of which the rectangle `region` (x, y,
/// width, height in pixels) is the ray image; the helper draws that
/// rectangle as a linearly filtered texture whose coordinates run from its first texel centre
/// to its last, so that screen pixel x of it samples the image at (x + 1/2)(n - 1)/n texels in
/// (n its width; likewise in y). Black outside it; the rectangle is clamped to the image.
/// (SliceCast draws its own texel on pixel.) Returns RGB bytes.
std::vector<unsigned char> AsDisplayed(
  const unsigned char* image, int channels, int w, int h, const std::array<int, 4>& region);

} // namespace slicecast

#endif
