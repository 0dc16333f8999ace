// slicecast::ReadVolume: picks a reader from the path, runs it, and checks
// that what comes back is a whole volume before handing it on.
#include "VolumeReaders.h"
#include "VolumeReadersPrivate.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkDICOMImageReader.h>
#include <vtkDataArray.h>
#include <vtkErrorCode.h>
#include <vtkExecutive.h>
#include <vtkMetaImageReader.h>
#include <vtkNIFTIImageReader.h>
#include <vtkNew.h>
#include <vtkNrrdReader.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLReader.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <system_error>

namespace slicecast
{

//------------------------------------------------------------------------------
vtkStandardNewMacro(ErrorCapture);

void ErrorCapture::Watch(vtkObject* object)
{
  object->AddObserver(vtkCommand::ErrorEvent, this);
  if (auto* algorithm = vtkAlgorithm::SafeDownCast(object))
  {
    // "Algorithm ... returned failure for request" comes from the executive.
    algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this);
  }
  if (auto* xml = vtkXMLReader::SafeDownCast(object))
  {
    // The XML readers forward these to the parsers they make while reading.
    xml->SetReaderErrorObserver(this);
    xml->SetParserErrorObserver(this);
  }
}

void ErrorCapture::Execute(vtkObject*, unsigned long, void* callData)
{
  if (!this->FirstMessage.empty() || !callData)
  {
    return;
  }
  // The text reads "ERROR: In <file>, line <n>\n<class> (<address>): <message>\n\n".
  std::string text = static_cast<const char*>(callData);
  if (text.compare(0, 10, "ERROR: In ") == 0 && text.find('\n') != std::string::npos)
  {
    text.erase(0, text.find('\n') + 1);
  }
  const auto prefix = text.find("): ");
  if (prefix != std::string::npos && prefix < text.find('\n'))
  {
    text.erase(0, prefix + 3);
  }
  text = text.substr(0, text.find('\n'));
  this->FirstMessage = text.empty() ? "unknown error" : text;
}

namespace
{
//------------------------------------------------------------------------------
// Runs a configured VTK reader. Succeeds only when the reader reported no
// error and produced one scalar value per point; returns a new image holding
// just those scalars, so the reader and its other arrays can go.
vtkSmartPointer<vtkImageData> RunReader(
  vtkAlgorithm* reader, const std::string& path, std::string& error, const ReadProgress& progress)
{
  vtkNew<ErrorCapture> errors;
  errors->Watch(reader);
  vtkNew<vtkCallbackCommand> progressObserver;
  if (progress)
  {
    progressObserver->SetClientData(const_cast<ReadProgress*>(&progress));
    progressObserver->SetCallback([](vtkObject*, unsigned long, void* client, void* data) {
      if (data)
        (*static_cast<const ReadProgress*>(client))(*static_cast<double*>(data));
    });
    reader->AddObserver(vtkCommand::ProgressEvent, progressObserver);
  }
  reader->Update();

  auto* image = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  if (image && !scalars)
  {
    scalars = image->GetPointData()->GetArray(0); // e.g. a .vti array not flagged as Scalars
  }
  if (!errors->FirstMessage.empty())
  {
    error = path + ": " + errors->FirstMessage;
    return nullptr;
  }
  if (reader->GetErrorCode() != vtkErrorCode::NoError)
  {
    error = path + ": " + vtkErrorCode::GetStringFromErrorCode(reader->GetErrorCode());
    return nullptr;
  }
  if (!image || !scalars || image->GetNumberOfPoints() < 1 ||
    scalars->GetNumberOfTuples() != image->GetNumberOfPoints())
  {
    error = path + ": the reader produced no volume";
    return nullptr;
  }

  auto volume = vtkSmartPointer<vtkImageData>::New();
  volume->CopyStructure(image);
  volume->GetPointData()->SetScalars(scalars);
  return volume;
}

template <class Reader>
vtkSmartPointer<vtkImageData> ReadFile(
  const std::string& path, std::string& error, const ReadProgress& progress)
{
  vtkNew<Reader> reader;
  reader->SetFileName(path.c_str());
  return RunReader(reader, path, error, progress);
}

using PayloadCheck = bool (*)(const std::string&, std::uint64_t, std::string&);

// For the readers that do not report short data themselves (PayloadCheck.cxx).
template <class Reader, PayloadCheck IsComplete>
vtkSmartPointer<vtkImageData> ReadCheckedFile(
  const std::string& path, std::string& error, const ReadProgress& progress)
{
  vtkSmartPointer<vtkImageData> volume = ReadFile<Reader>(path, error, progress);
  if (!volume)
  {
    return nullptr;
  }
  vtkDataArray* scalars = volume->GetPointData()->GetScalars();
  const auto bytes =
    static_cast<std::uint64_t>(scalars->GetNumberOfValues()) * scalars->GetDataTypeSize();
  return IsComplete(path, bytes, error) ? volume : nullptr;
}

// vtkDICOMImageReader's image as is (rows flipped to VTK's bottom-up order,
// slices stacked from the highest position down, origin 0), except for the
// in-plane spacing: the reader puts Pixel Spacing's first value on x, but
// DICOM stores it as (row spacing, column spacing), so y first.
vtkSmartPointer<vtkImageData> ReadDICOMFolder(
  const std::string& path, std::string& error, const ReadProgress& progress)
{
  if (!DICOMFolderIsConsistent(path, error))
  {
    return nullptr;
  }
  vtkNew<vtkDICOMImageReader> reader;
  reader->SetDirectoryName(path.c_str());
  vtkSmartPointer<vtkImageData> volume = RunReader(reader, path, error, progress);
  if (!volume)
  {
    error = path + ": no DICOM series read from the folder (" + error.substr(path.size() + 2) + ")";
    return nullptr;
  }
  const double* spacing = volume->GetSpacing();
  volume->SetSpacing(spacing[1], spacing[0], spacing[2]);
  return volume;
}

// A header check, then the reader.
template <bool (*HeaderIsSupported)(const std::string&, std::string&),
  vtkSmartPointer<vtkImageData> (*Read)(const std::string&, std::string&, const ReadProgress&)>
vtkSmartPointer<vtkImageData> ReadChecked(
  const std::string& path, std::string& error, const ReadProgress& progress)
{
  if (!HeaderIsSupported(path, error))
    return nullptr;
  return Read(path, error, progress);
}

//------------------------------------------------------------------------------
// The one list of formats: ReadVolume dispatches on it, --help prints it.
struct Format
{
  const char* Extensions[2]; // lower case; the second may be null
  const char* Description;
  vtkSmartPointer<vtkImageData> (*Read)(const std::string&, std::string&, const ReadProgress&);
};

const Format Formats[] = {
  { { ".nii", ".nii.gz" }, "NIfTI-1 (origin 0, spacing from pixdim, qform not applied)",
    ReadChecked<NiftiHeaderIsSupported, ReadFile<vtkNIFTIImageReader>> },
  { { ".mhd", ".mha" }, "MetaImage",
    ReadChecked<MetaImageHeaderIsSupported,
      ReadCheckedFile<vtkMetaImageReader, MetaImagePayloadIsComplete>> },
  { { ".vti", nullptr }, "VTK XML image data",
    ReadChecked<VTIHeaderIsSupported, ReadFile<vtkXMLImageDataReader>> },
  { { ".nrrd", ".nhdr" }, "NRRD (raw, ascii or gzip encoding)",
    ReadChecked<NrrdHeaderIsSupported, ReadCheckedFile<vtkNrrdReader, NrrdPayloadIsComplete>> },
  { { ".den", nullptr }, "VolPack density file (uint8, voxel units)", ReadDen },
  { { ".inv3", nullptr }, "InVesalius 3 project (matrix.dat of the gzipped tar)", ReadInVesalius },
};

bool EndsWith(const std::string& text, const char* suffix)
{
  const std::string tail = suffix;
  return text.size() >= tail.size() &&
    text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}
} // namespace

//------------------------------------------------------------------------------
namespace
{

vtkSmartPointer<vtkImageData> ReadVolumeOrSayWhy(
  const std::string& path, std::string& error, const ReadProgress& progress)
{
  std::error_code status;
  if (path.empty() || !std::filesystem::exists(path, status))
  {
    error = (path.empty() ? std::string("(empty path)") : path) + ": no such file or folder";
    return nullptr;
  }
  // A read that succeeds ends at 1, also where the reader stops before the file's end.
  auto done = [&](vtkSmartPointer<vtkImageData> image) {
    if (image && progress)
    {
      progress(1.0);
    }
    return image;
  };
  if (std::filesystem::is_directory(path, status))
  {
    return done(ReadDICOMFolder(path, error, progress));
  }
  // A FIFO, a device or a socket would block the reader or never end.
  if (!std::filesystem::is_regular_file(path, status))
  {
    error = path + ": not a regular file or a folder";
    return nullptr;
  }

  std::string name = std::filesystem::path(path).filename().string();
  std::transform(name.begin(), name.end(), name.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const Format& format : Formats)
  {
    for (const char* extension : format.Extensions)
    {
      if (extension && EndsWith(name, extension))
      {
        return done(format.Read(path, error, progress));
      }
    }
  }
  std::string known;
  for (const Format& format : Formats)
  {
    for (const char* extension : format.Extensions)
    {
      known += extension ? std::string(" ") + extension : "";
    }
  }
  const auto dot = name.rfind('.');
  error = path + ": unknown volume format" +
    (dot == std::string::npos ? std::string(" (no extension)") : " '" + name.substr(dot) + "'") +
    "; supported:" + known + " or a DICOM folder";
  return nullptr;
}

} // namespace

vtkSmartPointer<vtkImageData> ReadVolume(
  const std::string& path, std::string& error, const ReadProgress& progress)
{
  error.clear();
  vtkSmartPointer<vtkImageData> image = ReadVolumeOrSayWhy(path, error, progress);
  // One line, whatever a file's name or an archive's member names hold (the fuzzer found a
  // member name with a line break in an error).
  for (char& c : error)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      c = '?';
  return image;
}

std::string SupportedVolumeFormats()
{
  std::string text;
  for (const Format& format : Formats)
  {
    std::string extensions = format.Extensions[0];
    if (format.Extensions[1])
    {
      extensions += std::string(", ") + format.Extensions[1];
    }
    extensions.resize(std::max<std::size_t>(extensions.size() + 2, 16), ' ');
    text += "  " + extensions + format.Description + "\n";
  }
  text += "  a folder        DICOM series (vtkDICOMImageReader)\n";
  return text;
}

} // namespace slicecast
