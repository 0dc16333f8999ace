#include "ConvertCommand.h"

#include "Progress.h"
#include "VolumeReaders.h"

#include <CLI/CLI.hpp>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkXMLImageDataWriter.h>

#include <cstdio>

namespace slicecast
{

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
