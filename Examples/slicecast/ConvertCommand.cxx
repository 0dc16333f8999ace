#include "ConvertCommand.h"

#include "Progress.h"
#include "VolumeReaders.h"

#include <CLI/CLI.hpp>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkImageInterpolator.h>
#include <vtkImageResize.h>
#include <vtkPointData.h>
#include <vtkXMLImageDataWriter.h>

#include <cstdio>
#include <new>

#include <unistd.h>

namespace slicecast
{

namespace
{

// "WxHxD", each 1 to 4096.
bool ParseDimensions(const std::string& text, std::array<int, 3>& dimensions)
{
  int d[3] = { 0, 0, 0 };
  char x[2] = { 0, 0 };
  char rest = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c%d%c", &d[0], &x[0], &d[1], &x[1], &d[2], &rest) != 5 ||
    x[0] != 'x' || x[1] != 'x')
    return false;
  for (int k = 0; k < 3; ++k)
  {
    if (d[k] < 1 || d[k] > 4096)
      return false;
    dimensions[k] = d[k];
  }
  return true;
}

} // namespace

vtkSmartPointer<vtkImageData> ResizedLinearly(
  vtkImageData* image, const std::array<int, 3>& dimensions)
{
  // VTK does not survive an output it cannot allocate: refuse one of more than half of this
  // machine's memory first.
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars)
    return nullptr;
  const double bytes = double(dimensions[0]) * dimensions[1] * dimensions[2] *
    scalars->GetNumberOfComponents() * scalars->GetDataTypeSize();
  const double memory = double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE));
  if (bytes > 0.5 * memory)
    return nullptr;
  auto resize = vtkSmartPointer<vtkImageResize>::New();
  resize->SetInputData(image);
  resize->SetOutputDimensions(dimensions[0], dimensions[1], dimensions[2]);
  auto linear = vtkSmartPointer<vtkImageInterpolator>::New();
  linear->SetInterpolationModeToLinear();
  resize->SetInterpolator(linear);
  try
  {
    resize->Update();
  }
  catch (const std::bad_alloc&)
  {
    return nullptr;
  }
  vtkImageData* out = resize->GetOutput();
  if (!out->GetPointData()->GetScalars())
    return nullptr;
  return out;
}

void AddConvertOptions(CLI::App& command, ConvertOptions& options)
{
  command.add_option("input", options.Input, "the volume (the formats are listed below)")
    ->required();
  command.add_option("output", options.Output, "the .vti file to write")
    ->required()
    ->check([](const std::string& path) {
      return path.size() > 4 && path.compare(path.size() - 4, 4, ".vti") == 0
        ? std::string()
        : std::string("the output must end in .vti");
    });
  command
    .add_option_function<std::string>(
      "--dimensions",
      [&options](const std::string& text) { ParseDimensions(text, options.Dimensions); },
      "resample linearly to WxHxD voxels over the same bounds first (as `bench --scale` makes "
      "its CT-sized volume of the CT head: 512x512x432)")
    ->check(
      [](const std::string& text) {
        std::array<int, 3> d;
        return ParseDimensions(text, d) ? std::string()
                                        : "bad dimensions '" + text + "' (WxHxD, 1 to 4096)";
      },
      "WxHxD");
}

int RunConvert(const ConvertOptions& options)
{
  std::string error;
  ProgressBar loading("reading");
  vtkSmartPointer<vtkImageData> image =
    ReadVolume(options.Input, error, [&](double done) { loading.Update(done, options.Input); });
  loading.Clear();
  if (!image)
  {
    std::fprintf(
      stderr, "slicecast convert: cannot read %s: %s\n", options.Input.c_str(), error.c_str());
    return 1;
  }
  if (options.Dimensions[0] > 0)
  {
    image = ResizedLinearly(image, options.Dimensions);
    if (!image)
    {
      std::fprintf(stderr,
        "slicecast convert: cannot resample %s to %dx%dx%d: more than half of the memory\n",
        options.Input.c_str(), options.Dimensions[0], options.Dimensions[1], options.Dimensions[2]);
      return 1;
    }
  }
  auto writer = vtkSmartPointer<vtkXMLImageDataWriter>::New();
  writer->SetInputData(image);
  writer->SetFileName(options.Output.c_str());
  // The data inline (base64 of zlib blocks), not appended after the XML (the writer's default):
  // Debian 12's ParaView 5.11 reader, with the system's expat (2.5.0-1+deb12u5), fails on
  // appended data, its own writer's included ("junk after document element").
  writer->SetDataModeToBinary();
  if (writer->Write() != 1)
  {
    std::fprintf(stderr, "slicecast convert: cannot write %s\n", options.Output.c_str());
    return 1;
  }
  int dims[3];
  image->GetDimensions(dims);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  std::printf("%s: %dx%dx%d %s, written to %s\n", options.Input.c_str(), dims[0], dims[1], dims[2],
    scalars ? scalars->GetDataTypeAsString() : "?", options.Output.c_str());
  return 0;
}

} // namespace slicecast
