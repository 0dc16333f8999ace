#include "ImageComparison.h"

#include "ImageFile.h"
#include "ImageQuality.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace slicecast
{
namespace testing
{

double PSNR(
  const std::vector<unsigned char>& a, const std::vector<unsigned char>& b, int width, int height)
{
  if (a.size() != std::size_t(width) * height * 3)
    return 0.0;
  return ImagePSNR(a, b);
}

double MaskedPSNR(const std::vector<unsigned char>& a, std::vector<unsigned char> b,
  const std::vector<unsigned char>& mask, int width, int height)
{
  std::size_t compared = 0;
  for (std::size_t i = 0; i < mask.size(); ++i)
  {
    if (mask[i])
      for (int c = 0; c < 3; ++c)
        b[i * 3 + c] = a[i * 3 + c];
    else
      ++compared;
  }
  if (compared == 0)
    return std::numeric_limits<double>::infinity();
  // PSNR = -10 log10(MSE); the MSE over all pixels is compared/total of the MSE over the
  // compared ones.
  return PSNR(a, b, width, height) - 10.0 * std::log10(double(mask.size()) / compared);
}

std::vector<unsigned char> HullBoundaryBand(
  const std::vector<std::array<double, 2>>& points, int width, int height, double band)
{
  // Andrew's monotone chain.
  std::vector<std::array<double, 2>> p = points, hull;
  std::sort(p.begin(), p.end());
  auto cross = [](const std::array<double, 2>& o, const std::array<double, 2>& a,
                 const std::array<double, 2>& b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  };
  for (int pass = 0; pass < 2; ++pass)
  {
    const std::size_t start = hull.size();
    for (const auto& q : p)
    {
      while (hull.size() >= start + 2 && cross(hull[hull.size() - 2], hull.back(), q) <= 0.0)
        hull.pop_back();
      hull.push_back(q);
    }
    hull.pop_back();
    std::reverse(p.begin(), p.end());
  }
  std::vector<unsigned char> mask(std::size_t(width) * height, 0);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
    {
      const double px = x + 0.5, py = y + 0.5;
      for (std::size_t i = 0; i < hull.size(); ++i)
      {
        const auto& a = hull[i];
        const auto& b = hull[(i + 1) % hull.size()];
        const double dx = b[0] - a[0], dy = b[1] - a[1];
        const double len2 = dx * dx + dy * dy;
        const double t =
          len2 > 0 ? std::clamp(((px - a[0]) * dx + (py - a[1]) * dy) / len2, 0.0, 1.0) : 0.0;
        const double ex = a[0] + t * dx - px, ey = a[1] + t * dy - py;
        if (ex * ex + ey * ey <= band * band)
        {
          mask[std::size_t(y) * width + x] = 1;
          break;
        }
      }
    }
  return mask;
}

bool ReadPNG(const std::string& path, std::vector<unsigned char>& rgb, int& width, int& height)
{
  std::string error;
  return ReadImageFile(path, rgb, width, height, error);
}

bool WritePNG(const std::string& path, const std::vector<unsigned char>& rgb, int width, int height)
{
  std::string error;
  return WriteImageFile(path, rgb.data(), width, height, 3, error);
}

} // namespace testing
} // namespace slicecast
