// InVesalius 3 projects (.inv3).
//
// A project is a gzipped tar (ustar) of one folder:
//   main.plist      XML property list; the keys used here are
//                     matrix/shape   array of 3 integers, (z, y, x)
//                     matrix/dtype   numpy type name, e.g. "int16"
//                     spacing        array of 3 reals, (x, y, z) in mm
//                     window_width, window_level   the display window
//   matrix.dat      the volume as a headerless numpy memmap: little-endian,
//                   C order over (z, y, x), so x runs fastest as in VTK
//   mask_*, surface_*, measurements.plist   segmentation results, skipped
// The archive is read with libarchive (gzip, and tar in any of its dialects: ustar, pax,
// GNU long names) as it inflates, so only these two members are held in memory and nothing
// is written to disk.
#include "VolumeReadersPrivate.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkEndian.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkType.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#ifdef VTK_WORDS_BIGENDIAN
#include <vtkByteSwap.h>
#endif

#include <archive.h>
#include <archive_entry.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <new>
#include <sstream>
#include <vector>

namespace slicecast
{
namespace
{
//------------------------------------------------------------------------------
// The archive.

constexpr std::uint64_t MaxPlistBytes = 16 << 20;
// Memory set aside for a member before its bytes arrive: its header's size, but at most this
// much; the rest grows with the data read, so that a header that lies costs no more than the
// data that really follows it.
constexpr std::uint64_t MaxReserveBytes = 64 << 20;

using Archive = std::unique_ptr<archive, decltype(&archive_read_free)>;

std::string ArchiveReason(archive* a)
{
  const char* text = archive_error_string(a);
  return text && *text ? text : "unexpected end of file";
}

// Reads the current member's data into `out` (nullptr: skips it). With `progress`, tells it
// the fraction of the file's `fileBytes` consumed (compressed bytes) after each block.
bool ReadMember(archive* a, std::vector<char>* out, std::uint64_t expected,
  const ReadProgress& progress, std::uint64_t fileBytes)
{
  if (!out)
  {
    return archive_read_data_skip(a) == ARCHIVE_OK;
  }
  out->clear();
  out->reserve(static_cast<std::size_t>(std::min(expected, MaxReserveBytes)));
  char block[1 << 16];
  for (;;)
  {
    const la_ssize_t got = archive_read_data(a, block, sizeof block);
    if (got < 0)
    {
      return false;
    }
    if (got == 0)
    {
      return true;
    }
    out->insert(out->end(), block, block + got);
    if (progress && fileBytes > 0)
    {
      progress(std::min(1.0, double(archive_filter_bytes(a, -1)) / double(fileBytes)));
    }
  }
}

//------------------------------------------------------------------------------
// Property list, parsed by VTK's expat wrapper into vtkXMLDataElements.

std::string Text(vtkXMLDataElement* element)
{
  const char* data = element ? element->GetCharacterData() : nullptr;
  std::string text = data ? data : "";
  const auto first = text.find_first_not_of(" \t\r\n");
  const auto last = text.find_last_not_of(" \t\r\n");
  return first == std::string::npos ? "" : text.substr(first, last - first + 1);
}

// The value that follows <key>name</key> in a <dict>, or nullptr.
vtkXMLDataElement* DictValue(vtkXMLDataElement* dict, const char* name)
{
  if (!dict || std::strcmp(dict->GetName(), "dict") != 0)
  {
    return nullptr;
  }
  const int count = dict->GetNumberOfNestedElements();
  for (int i = 0; i + 1 < count; ++i)
  {
    vtkXMLDataElement* key = dict->GetNestedElement(i);
    if (std::strcmp(key->GetName(), "key") == 0 && Text(key) == name)
    {
      return dict->GetNestedElement(i + 1);
    }
  }
  return nullptr;
}

// <integer> or <real> as a double.
bool Number(vtkXMLDataElement* element, double& value)
{
  const char* tag = element ? element->GetName() : "";
  if (std::strcmp(tag, "integer") != 0 && std::strcmp(tag, "real") != 0)
  {
    return false;
  }
  const std::string text = Text(element);
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return !text.empty() && *end == '\0';
}

// An <array> of exactly three numbers.
bool Triple(vtkXMLDataElement* element, double values[3])
{
  if (!element || std::strcmp(element->GetName(), "array") != 0 ||
    element->GetNumberOfNestedElements() != 3)
  {
    return false;
  }
  for (int i = 0; i < 3; ++i)
  {
    if (!Number(element->GetNestedElement(i), values[i]))
    {
      return false;
    }
  }
  return true;
}

int VTKTypeOf(const std::string& dtype)
{
  static const struct
  {
    const char* Name;
    int Type;
  } types[] = { { "int8", VTK_SIGNED_CHAR }, { "uint8", VTK_UNSIGNED_CHAR }, { "int16", VTK_SHORT },
    { "uint16", VTK_UNSIGNED_SHORT }, { "int32", VTK_INT }, { "uint32", VTK_UNSIGNED_INT },
    { "float32", VTK_FLOAT }, { "float64", VTK_DOUBLE } };
  for (const auto& type : types)
  {
    if (dtype == type.Name)
    {
      return type.Type;
    }
  }
  return VTK_VOID;
}

void AddFieldValue(vtkImageData* image, const char* name, double value)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  image->GetFieldData()->AddArray(array);
}
} // namespace

vtkSmartPointer<vtkImageData> ReadInVesalius(
  const std::string& path, std::string& error, const ReadProgress& progress)
{
  std::error_code sizeStatus;
  const std::uint64_t fileBytes = std::filesystem::file_size(path, sizeStatus);
  Archive reader(archive_read_new(), archive_read_free);
  archive_read_support_filter_gzip(reader.get());
  archive_read_support_format_tar(reader.get());
  if (!std::ifstream(path, std::ios::binary))
  {
    error = path + ": cannot open file";
    return nullptr;
  }
  // Opening reads ahead, to recognise the compression and the archive's format: a file that
  // fails here is no gzipped tar, or a damaged one.
  if (archive_read_open_filename(reader.get(), path.c_str(), 1 << 17) != ARCHIVE_OK)
  {
    error =
      path + ": not an InVesalius project, or a damaged one (" + ArchiveReason(reader.get()) + ")";
    return nullptr;
  }

  // 1. Walk the archive until both main.plist and matrix.dat have been read.
  std::vector<char> plistBytes, matrix;
  bool havePlist = false, haveMatrix = false, anyMember = false;
  try
  {
    archive_entry* entry = nullptr;
    while (!(havePlist && haveMatrix))
    {
      const int status = archive_read_next_header(reader.get(), &entry);
      if (status == ARCHIVE_EOF)
      {
        break;
      }
      if (status != ARCHIVE_OK)
      {
        error = path + ": " +
          (anyMember ? "corrupt or truncated project after its first members ("
                     : "not an InVesalius project (") +
          ArchiveReason(reader.get()) + ")";
        return nullptr;
      }
      anyMember = true;
      const std::string name = archive_entry_pathname(entry) ? archive_entry_pathname(entry) : "";
      const std::string base = name.substr(name.rfind('/') + 1);
      const bool regular = archive_entry_filetype(entry) == AE_IFREG;
      const std::uint64_t size =
        archive_entry_size_is_set(entry) ? std::uint64_t(archive_entry_size(entry)) : 0;
      std::vector<char>* target = nullptr;
      if (regular && base == "main.plist" && !havePlist && size <= MaxPlistBytes)
      {
        target = &plistBytes;
        havePlist = true;
      }
      else if (regular && base == "matrix.dat" && !haveMatrix)
      {
        target = &matrix;
        haveMatrix = true;
      }
      if (!ReadMember(reader.get(), target, size, target == &matrix ? progress : ReadProgress{},
            sizeStatus ? 0 : fileBytes) ||
        (target && target->size() != size))
      {
        error = path + ": corrupt or truncated project at " + name + " (" +
          ArchiveReason(reader.get()) + ")";
        return nullptr;
      }
    }
  }
  catch (const std::bad_alloc&)
  {
    error = path + ": out of memory reading the project";
    return nullptr;
  }
  if (!havePlist || !haveMatrix)
  {
    error = path + ": not an InVesalius project (no " + (havePlist ? "matrix.dat" : "main.plist") +
      " in the archive)";
    return nullptr;
  }
  const std::string plist(plistBytes.begin(), plistBytes.end());

  // 2. main.plist: shape, dtype, spacing and window.
  vtkNew<vtkXMLDataParser> parser;
  std::istringstream stream(plist);
  parser->SetStream(&stream);
  parser->SetIgnoreCharacterData(0);
  vtkNew<ErrorCapture> parseErrors;
  parseErrors->Watch(parser);
  if (!parser->Parse() || !parser->GetRootElement())
  {
    error = path + ": corrupt main.plist (" + parseErrors->FirstMessage + ")";
    return nullptr;
  }
  vtkXMLDataElement* root = parser->GetRootElement();
  vtkXMLDataElement* top =
    root->GetNumberOfNestedElements() > 0 ? root->GetNestedElement(0) : nullptr;
  vtkXMLDataElement* matrixInfo = DictValue(top, "matrix");
  double shape[3], spacing[3];
  if (!Triple(DictValue(matrixInfo, "shape"), shape) || !Triple(DictValue(top, "spacing"), spacing))
  {
    error = path + ": corrupt main.plist (no matrix shape or spacing)";
    return nullptr;
  }
  const std::string dtype = Text(DictValue(matrixInfo, "dtype"));
  const int type = VTKTypeOf(dtype);
  if (type == VTK_VOID)
  {
    error = path + ": unsupported matrix dtype '" + dtype + "'";
    return nullptr;
  }
  auto scalars = vtk::TakeSmartPointer(vtkDataArray::CreateDataArray(type));
  scalars->SetName("Matrix");
  const int valueBytes = scalars->GetDataTypeSize();
  for (double extent : shape)
  {
    if (extent < 1 || extent > VTK_INT_MAX)
    {
      error = path + ": corrupt main.plist (matrix shape " + std::to_string(extent) + ")";
      return nullptr;
    }
  }

  // 3. matrix.dat: must hold exactly the voxels the shape names.
  const int dims[3] = { static_cast<int>(shape[2]), static_cast<int>(shape[1]),
    static_cast<int>(shape[0]) };
  if (shape[0] * shape[1] * shape[2] * valueBytes != static_cast<double>(matrix.size()))
  {
    error = path + ": matrix.dat holds " + std::to_string(matrix.size()) + " bytes, not " +
      std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" + std::to_string(dims[2]) +
      " " + dtype + " values";
    return nullptr;
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims);
  image->SetSpacing(spacing);
  image->SetOrigin(0.0, 0.0, 0.0);
  const vtkIdType count = image->GetNumberOfPoints();
  scalars->SetNumberOfTuples(count);
  std::memcpy(scalars->GetVoidPointer(0), matrix.data(), matrix.size());
#ifdef VTK_WORDS_BIGENDIAN
  vtkByteSwap::SwapVoidRange(scalars->GetVoidPointer(0), count, valueBytes);
#endif
  image->GetPointData()->SetScalars(scalars);

  double window = 0.0, level = 0.0;
  if (Number(DictValue(top, "window_width"), window) &&
    Number(DictValue(top, "window_level"), level))
  {
    AddFieldValue(image, "WindowWidth", window);
    AddFieldValue(image, "WindowLevel", level);
  }
  return image;
}

} // namespace slicecast
