// Size checks for the data behind MetaImage and NRRD headers.
//
// VTK 9.1's vtkMetaImageReader (MetaIO only prints "data not read completely")
// and vtkNrrdReader with raw encoding (vtkImageReader only warns "File
// operation failed") hand back a half-filled image without reporting an
// error when the data is cut short. These checks compare what the header's
// data file holds with what the image needs. They look only at the fields that
// say where the data is; everything else is left to the VTK reader.
#include "VolumeReadersPrivate.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace slicecast
{
namespace
{
namespace fs = std::filesystem;

std::string Trim(const std::string& text)
{
  const auto first = text.find_first_not_of(" \t\r\n");
  const auto last = text.find_last_not_of(" \t\r\n");
  return first == std::string::npos ? "" : text.substr(first, last - first + 1);
}

bool SizeOf(const fs::path& file, std::uint64_t& size)
{
  std::error_code status;
  size = fs::file_size(file, status);
  return !status;
}

// A detached data file is named relative to its header's folder.
fs::path DataFile(const std::string& header, const std::string& name)
{
  const fs::path data(name);
  return data.is_absolute() ? data : fs::path(header).parent_path() / data;
}

bool Complete(const std::string& header, const fs::path& data, std::uint64_t offset,
  std::uint64_t needed, std::string& error)
{
  std::uint64_t size = 0;
  if (!SizeOf(data, size))
  {
    error = header + ": cannot open data file " + data.string();
    return false;
  }
  const std::uint64_t available = size > offset ? size - offset : 0;
  if (available < needed)
  {
    error = header + ": truncated data (" + std::to_string(available) + " of " +
      std::to_string(needed) + " bytes in " + data.filename().string() + ")";
    return false;
  }
  return true;
}
} // namespace

bool MetaImagePayloadIsComplete(
  const std::string& header, std::uint64_t imageBytes, std::string& error)
{
  // "Key = Value" lines; ElementDataFile is the last one, LOCAL data follows it.
  std::ifstream in(header, std::ios::binary);
  std::string line, dataFile;
  bool compressed = false;
  std::uint64_t compressedBytes = 0;
  long long headerSize = 0;
  while (dataFile.empty() && std::getline(in, line))
  {
    const auto equals = line.find('=');
    if (equals == std::string::npos)
    {
      continue;
    }
    const std::string key = Trim(line.substr(0, equals));
    const std::string value = Trim(line.substr(equals + 1));
    if (key == "CompressedData")
    {
      compressed = value == "True" || value == "true";
    }
    else if (key == "CompressedDataSize")
    {
      compressedBytes = std::strtoull(value.c_str(), nullptr, 10);
    }
    else if (key == "HeaderSize")
    {
      headerSize = std::strtoll(value.c_str(), nullptr, 10);
    }
    else if (key == "ElementDataFile")
    {
      dataFile = value.empty() ? "?" : value;
    }
  }
  const std::uint64_t needed = compressed ? compressedBytes : imageBytes;
  if (dataFile.empty() || needed == 0 || headerSize < 0 || dataFile == "LIST" ||
    dataFile.find(' ') != std::string::npos || dataFile.find('%') != std::string::npos)
  {
    return true; // slice lists, file patterns, "data at the end": not checked
  }
  if (dataFile == "LOCAL")
  {
    return Complete(header, header, static_cast<std::uint64_t>(in.tellg()), needed, error);
  }
  return Complete(header, DataFile(header, dataFile), headerSize, needed, error);
}

bool NrrdPayloadIsComplete(const std::string& header, std::uint64_t imageBytes, std::string& error)
{
  // "field: description" lines up to the first empty one; attached data follows it.
  std::ifstream in(header, std::ios::binary);
  std::string line, encoding = "raw", dataFile;
  std::uint64_t headerBytes = 0;
  while (std::getline(in, line))
  {
    headerBytes += line.size() + 1;
    if (Trim(line).empty())
    {
      break;
    }
    const auto colon = line.find(": ");
    if (colon == std::string::npos || line[0] == '#')
    {
      continue;
    }
    const std::string field = line.substr(0, colon);
    const std::string value = Trim(line.substr(colon + 2));
    if (field == "encoding")
    {
      encoding = value;
    }
    else if (field == "data file" || field == "datafile")
    {
      dataFile = value;
    }
  }
  if (encoding != "raw" || dataFile.find(' ') != std::string::npos || dataFile.find("LIST") == 0)
  {
    return true; // compressed data (VTK checks it), slice lists, file patterns
  }
  if (dataFile.empty())
  {
    return Complete(header, header, headerBytes, imageBytes, error);
  }
  return Complete(header, DataFile(header, dataFile), 0, imageBytes, error);
}

} // namespace slicecast
