#include "ImageQuality.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace slicecast
{

double ImagePSNR(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b)
{
  if (a.size() != b.size() || a.empty())
    return 0.0;
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    const double d = (double(a[i]) - double(b[i])) / 255.0;
    sum += d * d;
  }
  const double mse = sum / a.size();
  return mse == 0.0 ? std::numeric_limits<double>::infinity() : -10.0 * std::log10(mse);
}

double ImageSSIM(
  const std::vector<unsigned char>& a, const std::vector<unsigned char>& b, int width, int height)
{
  if (a.size() != b.size() || a.size() != std::size_t(width) * height * 3 || width < 8 ||
    height < 8)
    return 0.0;
  std::vector<double> la(std::size_t(width) * height), lb(la.size());
  for (std::size_t i = 0; i < la.size(); ++i)
  {
    la[i] = 0.299 * a[i * 3] + 0.587 * a[i * 3 + 1] + 0.114 * a[i * 3 + 2];
    lb[i] = 0.299 * b[i * 3] + 0.587 * b[i * 3 + 1] + 0.114 * b[i * 3 + 2];
  }
  const double c1 = (0.01 * 255) * (0.01 * 255), c2 = (0.03 * 255) * (0.03 * 255);
  double total = 0.0;
  int windows = 0;
  for (int y = 0; y + 8 <= height; y += 4)
    for (int x = 0; x + 8 <= width; x += 4)
    {
      double ma = 0, mb = 0, va = 0, vb = 0, cov = 0;
      for (int dy = 0; dy < 8; ++dy)
        for (int dx = 0; dx < 8; ++dx)
        {
          const std::size_t i = std::size_t(y + dy) * width + x + dx;
          ma += la[i];
          mb += lb[i];
        }
      ma /= 64.0;
      mb /= 64.0;
      for (int dy = 0; dy < 8; ++dy)
        for (int dx = 0; dx < 8; ++dx)
        {
          const std::size_t i = std::size_t(y + dy) * width + x + dx;
          va += (la[i] - ma) * (la[i] - ma);
          vb += (lb[i] - mb) * (lb[i] - mb);
          cov += (la[i] - ma) * (lb[i] - mb);
        }
      va /= 63.0;
      vb /= 63.0;
      cov /= 63.0;
      total += ((2 * ma * mb + c1) * (2 * cov + c2)) / ((ma * ma + mb * mb + c1) * (va + vb + c2));
      ++windows;
    }
  return total / windows;
}

std::vector<unsigned char> AsDisplayed(
  const unsigned char* image, int channels, int w, int h, const std::array<int, 4>& region)
{
  // The rectangle, clamped to the image.
  const int regionX = std::clamp(region[0], 0, w), regionY = std::clamp(region[1], 0, h);
  const int rw = std::clamp(region[2], 0, w - regionX), rh = std::clamp(region[3], 0, h - regionY);
  std::vector<unsigned char> out(std::size_t(w) * h * 3, 0);
  auto texel = [&](int x, int y, int c) {
    return double(image[(std::size_t(regionY + y) * w + regionX + x) * channels + c]);
  };
  for (int y = 0; y < rh; ++y)
  {
    const double py = (y + 0.5) * (rh - 1) / rh;
    const int y0 = static_cast<int>(py), y1 = std::min(y0 + 1, rh - 1);
    const double fy = py - y0;
    for (int x = 0; x < rw; ++x)
    {
      const double px = (x + 0.5) * (rw - 1) / rw;
      const int x0 = static_cast<int>(px), x1 = std::min(x0 + 1, rw - 1);
      const double fx = px - x0;
      for (int c = 0; c < 3; ++c)
      {
        const double v = (1 - fy) * ((1 - fx) * texel(x0, y0, c) + fx * texel(x1, y0, c)) +
          fy * ((1 - fx) * texel(x0, y1, c) + fx * texel(x1, y1, c));
        out[(std::size_t(regionY + y) * w + regionX + x) * 3 + c] =
          static_cast<unsigned char>(std::lround(v));
      }
    }
  }
  return out;
}

} // namespace slicecast
