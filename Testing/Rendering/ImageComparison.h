// Image comparison for the image tests.
#ifndef SliceCast_ImageComparison_h
#define SliceCast_ImageComparison_h

#include <array>
#include <string>
#include <vector>

namespace slicecast
{
namespace testing
{

/// PSNR in dB between two RGB byte images of one size (ImagePSNR: values scaled to [0, 1]);
/// infinity when they are identical, 0 when `a` is not width x height.
double PSNR(
  const std::vector<unsigned char>& a, const std::vector<unsigned char>& b, int width, int height);

/// The same over the pixels where `mask` is zero only (`mask`: one byte a pixel): the
/// masked pixels are copied from `a` into `b` before they are compared, and the
/// mean squared error is rescaled to the pixels compared.
double MaskedPSNR(const std::vector<unsigned char>& a, std::vector<unsigned char> b,
  const std::vector<unsigned char>& mask, int width, int height);

/// Marks (1) the pixels whose centres lie within `band` pixels of the boundary of the
/// convex hull of `points` (display coordinates, x right, y up).
std::vector<unsigned char> HullBoundaryBand(
  const std::vector<std::array<double, 2>>& points, int width, int height, double band);

/// Reads a PNG (ReadImageFile) into RGB bytes, rows bottom to top; false when it cannot.
bool ReadPNG(const std::string& path, std::vector<unsigned char>& rgb, int& width, int& height);

/// Writes RGB bytes, rows bottom to top, as a PNG (WriteImageFile).
bool WritePNG(
  const std::string& path, const std::vector<unsigned char>& rgb, int width, int height);

} // namespace testing
} // namespace slicecast

#endif
