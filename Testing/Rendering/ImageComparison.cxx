#include "ImageComparison.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace slicecast
{
namespace testing
{
namespace
{

OIIO::ImageBuf ToImageBuf(const std::vector<unsigned char>& rgb, int width, int height)
{
  OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
  OIIO::ImageBuf buf(spec);
  // Flip: our rows run bottom to top, OpenImageIO's top to bottom.
  const OIIO::stride_t row = OIIO::stride_t(width) * 3;
  buf.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::UINT8, rgb.data() + row * (height - 1),
    OIIO::AutoStride, -row);
  return buf;
}

} // namespace

double PSNR(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b, int width, int height)
{
  const OIIO::ImageBuf A = ToImageBuf(a, width, height), B = ToImageBuf(b, width, height);
  const OIIO::ImageBufAlgo::CompareResults r = OIIO::ImageBufAlgo::compare(A, B, 1.0f, 1.0f);
  if (r.rms_error == 0.0)
  {
    return std::numeric_limits<double>::infinity();
  }
  return r.PSNR;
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

std::vector<unsigned char> HullBoundaryBand(const std::vector<std::array<double, 2>>& points,
  int width, int height, double band)
{
  // Andrew's monotone chain.
  std::vector<std::array<double, 2>> p = points, hull;
  std::sort(p.begin(), p.end());
  auto cross = [](const std::array<double, 2>& o, const std::array<double, 2>& a, const std::array<double, 2>& b) {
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
        const double t = len2 > 0 ? std::clamp(((px - a[0]) * dx + (py - a[1]) * dy) / len2, 0.0, 1.0) : 0.0;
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

bool WritePNG(const std::string& path, const std::vector<unsigned char>& rgb, int width, int height)
{
  return ToImageBuf(rgb, width, height).write(path);
}

} // namespace testing
} // namespace slicecast
