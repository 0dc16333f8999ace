// Image quality figures for the benchmark: PSNR and SSIM between RGB byte images.
#ifndef SliceCast_ImageQuality_h
#define SliceCast_ImageQuality_h

#include <vector>

namespace slicecast
{

/// PSNR in dB over the three channels, values scaled to [0, 1]; infinity when identical.
double ImagePSNR(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b);

/// Mean SSIM (Wang et al. 2004) of the luminance (Rec. 601 weights), over 8x8 windows
/// stepping by 4 pixels, with the usual constants (K1 0.01, K2 0.03, L 255).
double ImageSSIM(
  const std::vector<unsigned char>& a, const std::vector<unsigned char>& b, int width, int height);

} // namespace slicecast

#endif
