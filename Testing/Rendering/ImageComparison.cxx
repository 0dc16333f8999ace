#include "ImageComparison.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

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

bool WritePNG(const std::string& path, const std::vector<unsigned char>& rgb, int width, int height)
{
  return ToImageBuf(rgb, width, height).write(path);
}

} // namespace testing
} // namespace slicecast
