// Compares two PNG files written by the slicecast tool: PSNR >= a floor, both images lit.
//
// Usage: TestSliceCastComparePNG A.png B.png MIN_PSNR
#include "ImageComparison.h"

#include <cstdio>
#include <cstdlib>
#include <vector>

int main(int argc, char* argv[])
{
  if (argc < 4)
  {
    std::fprintf(stderr, "usage: %s A.png B.png MIN_PSNR\n", argv[0]);
    return 2;
  }
  std::vector<unsigned char> a, b;
  int wa = 0, ha = 0, wb = 0, hb = 0;
  if (!slicecast::testing::ReadPNG(argv[1], a, wa, ha) ||
    !slicecast::testing::ReadPNG(argv[2], b, wb, hb))
  {
    std::fprintf(stderr, "cannot read %s or %s\n", argv[1], argv[2]);
    return 1;
  }
  if (wa != wb || ha != hb)
  {
    std::fprintf(stderr, "sizes differ: %dx%d and %dx%d\n", wa, ha, wb, hb);
    return 1;
  }
  const double psnr = slicecast::testing::PSNR(a, b, wa, ha);
  long litA = 0, litB = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    litA += a[i] > 8;
    litB += b[i] > 8;
  }
  const double floor = std::atof(argv[3]);
  const bool ok = psnr >= floor && litA > long(a.size()) / 20 && litB > long(b.size()) / 20;
  std::printf("%s vs %s: PSNR %.2f dB (floor %.1f), %ld and %ld lit channels: %s\n", argv[1],
    argv[2], psnr, floor, litA, litB, ok ? "ok" : "FAIL");
  return ok ? 0 : 1;
}
