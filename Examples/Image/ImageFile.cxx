#include "ImageFile.h"

#include <unistd.h>

#include <cctype>
#include <cstddef>
#include <filesystem>
#include <memory>

#ifdef SLICECAST_USE_OPENIMAGEIO
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>
#else
#include <vtkCommand.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>
#endif

namespace slicecast
{
namespace
{

// The first three channels of a `channels`-byte image, rows kept in their order.
std::vector<unsigned char> FirstThree(const unsigned char* pixels, std::size_t count, int channels)
{
  std::vector<unsigned char> rgb(count * 3);
  for (std::size_t i = 0; i < count; ++i)
    for (int c = 0; c < 3; ++c)
      rgb[i * 3 + c] = pixels[i * channels + c];
  return rgb;
}

#ifndef SLICECAST_USE_OPENIMAGEIO
// Keeps the last error a VTK reader or writer reports, instead of its console output.
class ErrorKeeper : public vtkCommand
{
public:
  static ErrorKeeper* New() { return new ErrorKeeper; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    Message = data ? static_cast<const char*>(data) : "unknown error";
  }
  std::string Message;
};

bool EndsWithPNG(const std::string& path)
{
  if (path.size() < 4)
    return false;
  std::string tail = path.substr(path.size() - 4);
  for (char& c : tail)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return tail == ".png";
}
#endif

} // namespace

#ifdef SLICECAST_USE_OPENIMAGEIO

static bool WriteInPlace(const std::string& path, const unsigned char* pixels, int width,
  int height, int channels, std::string& error)
{
  const std::vector<unsigned char> rgb = FirstThree(pixels, std::size_t(width) * height, channels);
  std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(path);
  if (!out || !out->open(path, OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::UINT8)))
  {
    // Where the format is known the object keeps the reason, else OpenImageIO does.
    error = out ? out->geterror() : OIIO::geterror();
    if (error.empty())
      error = "cannot open the file for writing";
    return false;
  }
  // Bottom row last: start at our last row and walk upward.
  const OIIO::stride_t row = OIIO::stride_t(width) * 3;
  const bool ok = out->write_image(
    OIIO::TypeDesc::UINT8, rgb.data() + row * (height - 1), OIIO::AutoStride, -row);
  if (!out->close() || !ok)
  {
    error = out->geterror();
    if (error.empty())
      error = "cannot write the file";
    return false;
  }
  return true;
}

bool ReadImageFile(const std::string& path, std::vector<unsigned char>& rgb, int& width,
  int& height, std::string& error)
{
  OIIO::ImageBuf in(path);
  if (!in.read(0, 0, true, OIIO::TypeDesc::UINT8))
  {
    error = in.geterror();
    if (error.empty())
      error = "cannot read the file";
    return false;
  }
  if (in.nchannels() < 3)
  {
    error = "fewer than three channels";
    return false;
  }
  width = in.spec().width;
  height = in.spec().height;
  rgb.resize(std::size_t(width) * height * 3);
  const OIIO::stride_t row = OIIO::stride_t(width) * 3;
  if (!in.get_pixels(OIIO::ROI(0, width, 0, height, 0, 1, 0, 3), OIIO::TypeDesc::UINT8,
        rgb.data() + row * (height - 1), OIIO::AutoStride, -row))
  {
    error = in.geterror();
    return false;
  }
  return true;
}

bool CanWriteImageFile(const std::string& path, std::string& error)
{
  if (!OIIO::ImageOutput::create(path))
  {
    error = OIIO::geterror();
    if (error.empty())
      error = "OpenImageIO writes no format of that extension";
    return false;
  }
  return true;
}

const char* ImageFileBackend()
{
  return "OpenImageIO";
}

#else

bool CanWriteImageFile(const std::string& path, std::string& error)
{
  if (!EndsWithPNG(path))
  {
    error = "this build writes PNG only (it was configured without OpenImageIO)";
    return false;
  }
  return true;
}

static bool WriteInPlace(const std::string& path, const unsigned char* pixels, int width,
  int height, int channels, std::string& error)
{
  const std::vector<unsigned char> rgb = FirstThree(pixels, std::size_t(width) * height, channels);
  vtkNew<vtkImageData> image;
  image->SetDimensions(width, height, 1);
  vtkNew<vtkUnsignedCharArray> scalars;
  scalars->SetNumberOfComponents(3);
  scalars->SetArray(const_cast<unsigned char*>(rgb.data()), vtkIdType(rgb.size()), 1);
  image->GetPointData()->SetScalars(scalars);
  vtkNew<ErrorKeeper> errors;
  vtkNew<vtkPNGWriter> writer;
  writer->AddObserver(vtkCommand::ErrorEvent, errors);
  writer->SetFileName(path.c_str());
  writer->SetInputData(image);
  writer->Write();
  if (!errors->Message.empty() || writer->GetErrorCode() != 0)
  {
    error = errors->Message.empty() ? "cannot write the file" : errors->Message;
    return false;
  }
  return true;
}

bool ReadImageFile(const std::string& path, std::vector<unsigned char>& rgb, int& width,
  int& height, std::string& error)
{
  vtkNew<ErrorKeeper> errors;
  vtkNew<vtkPNGReader> reader;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  if (!reader->CanReadFile(path.c_str()))
  {
    error = "not a PNG file that VTK can read";
    return false;
  }
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!errors->Message.empty() || !scalars)
  {
    error = errors->Message.empty() ? "cannot read the file" : errors->Message;
    return false;
  }
  auto* bytes = vtkUnsignedCharArray::SafeDownCast(scalars);
  if (!bytes || bytes->GetNumberOfComponents() < 3)
  {
    error = "not an 8-bit PNG of three or more channels";
    return false;
  }
  int dims[3];
  image->GetDimensions(dims);
  width = dims[0];
  height = dims[1];
  // vtkPNGReader's rows already run bottom to top.
  rgb =
    FirstThree(bytes->GetPointer(0), std::size_t(width) * height, bytes->GetNumberOfComponents());
  return true;
}

const char* ImageFileBackend()
{
  return "VTK PNG";
}

#endif

bool WriteImageFile(const std::string& path, const unsigned char* pixels, int width, int height,
  int channels, std::string& error)
{
  namespace fs = std::filesystem;
  if (!CanWriteImageFile(path, error))
    return false;
  // A temporary file beside the target, of the same extension (which picks the format),
  // renamed into place once it reads back whole: a write that fails midway (a full disk, a
  // file-size limit) leaves no truncated image and no old one replaced.
  const fs::path target(path);
  const fs::path temporary = target.parent_path() /
    ("." + target.stem().string() + ".partial-" + std::to_string(::getpid()) +
      target.extension().string());
  std::error_code ignored;
  auto fail = [&](const std::string& why) {
    fs::remove(temporary, ignored);
    error = why;
    return false;
  };
  if (!WriteInPlace(temporary.string(), pixels, width, height, channels, error))
    return fail(error);
  std::vector<unsigned char> back;
  int w = 0, h = 0;
  std::string readError;
  if (!ReadImageFile(temporary.string(), back, w, h, readError) || w != width || h != height)
    return fail("the file was not written whole" + (readError.empty() ? "" : ": " + readError));
  std::error_code renamed;
  fs::rename(temporary, target, renamed);
  if (renamed)
    return fail("cannot move the written file into place: " + renamed.message());
  return true;
}

} // namespace slicecast
