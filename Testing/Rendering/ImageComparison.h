// Image comparison for the image tests, through OpenImageIO.
#ifndef SliceCast_ImageComparison_h
#define SliceCast_ImageComparison_h

#include <string>
#include <vector>

namespace slicecast
{
namespace testing
{

/// PSNR in dB between two RGB byte images of one size (OpenImageIO's ImageBufAlgo::compare
/// on values scaled to [0, 1]); infinity when they are identical.
double PSNR(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b, int width, int height);

/// Writes RGB bytes, rows bottom to top, as a PNG (top row first, as PNG wants).
bool WritePNG(const std::string& path, const std::vector<unsigned char>& rgb, int width, int height);

} // namespace testing
} // namespace slicecast

#endif
