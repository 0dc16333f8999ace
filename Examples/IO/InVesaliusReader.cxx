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
// The tar is walked as it inflates, so only these two members are held in
// memory and nothing is written to disk.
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

#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <new>
#include <sstream>
#include <vector>

namespace slicecast
{
namespace
{
//------------------------------------------------------------------------------
// Tar, as it comes out of gzread().

constexpr std::size_t TarBlock = 512;
constexpr std::uint64_t MaxPlistBytes = 16 << 20;

using GzFile = std::unique_ptr<gzFile_s, decltype(&gzclose)>;

// Reads exactly `count` bytes (nullptr `buffer`: skips them). With `progress`, reads in
// chunks of 4 MB and tells it the fraction of the file's `fileBytes` read after each.
bool GzRead(gzFile file, void* buffer, std::uint64_t count, const ReadProgress& progress = {},
  std::uint64_t fileBytes = 0)
{
  char scratch[1 << 16];
  char* out = static_cast<char*>(buffer);
  const std::uint64_t largest = progress ? 4u << 20 : 1u << 30;
  while (count > 0)
  {
    const unsigned chunk = static_cast<unsigned>(std::min<std::uint64_t>(count, largest));
    const unsigned want = out ? chunk : std::min<unsigned>(chunk, sizeof(scratch));
    const int got = gzread(file, out ? out : scratch, want);
    if (got <= 0 || static_cast<unsigned>(got) != want)
    {
      return false;
    }
    count -= want;
    if (out)
    {
      out += want;
    }
    if (progress && fileBytes > 0)
    {
      progress(std::min(1.0, double(gzoffset(file)) / double(fileBytes)));
    }
  }
  return true;
}

std::string GzReason(gzFile file)
{
  int code = Z_OK;
  const char* text = gzerror(file, &code);
  return code == Z_OK || !text || !*text ? "unexpected end of file" : text;
}

// Octal number field of a tar header, NUL- or space-terminated.
bool ParseOctal(const unsigned char* field, std::size_t width, std::uint64_t& value)
{
  value = 0;
  std::size_t i = 0;
  while (i < width && field[i] == ' ')
  {
    ++i;
  }
  const std::size_t first = i;
  for (; i < width && field[i] >= '0' && field[i] <= '7'; ++i)
  {
    value = value * 8 + (field[i] - '0');
  }
  return i > first && (i == width || field[i] == ' ' || field[i] == '\0');
}

struct TarMember
{
  std::string Name;
  std::uint64_t Size = 0;
  char Type = '0';
};

// One 512-byte header block. False when the checksum does not match, which is
// how a tar reader tells a header from anything else.
bool ParseTarHeader(const unsigned char* block, TarMember& member)
{
  std::uint64_t stored = 0;
  if (!ParseOctal(block + 148, 8, stored) || !ParseOctal(block + 124, 12, member.Size))
  {
    return false;
  }
  std::uint64_t sum = 0;
  for (std::size_t i = 0; i < TarBlock; ++i)
  {
    sum += (i >= 148 && i < 156) ? ' ' : block[i];
  }
  if (sum != stored)
  {
    return false;
  }
  auto field = [block](std::size_t offset, std::size_t width) {
    const char* text = reinterpret_cast<const char*>(block + offset);
    return std::string(text, strnlen(text, width));
  };
  member.Name = field(0, 100);
  if (std::memcmp(block + 257, "ustar", 5) == 0 && block[345] != '\0')
  {
    member.Name = field(345, 155) + "/" + member.Name;
  }
  member.Type = static_cast<char>(block[156]);
  return true;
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
  } types[] = { { "int8", VTK_SIGNED_CHAR }, { "uint8", VTK_UNSIGNED_CHAR },
    { "int16", VTK_SHORT }, { "uint16", VTK_UNSIGNED_SHORT }, { "int32", VTK_INT },
    { "uint32", VTK_UNSIGNED_INT }, { "float32", VTK_FLOAT }, { "float64", VTK_DOUBLE } };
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

vtkSmartPointer<vtkImageData> ReadInVesalius(const std::string& path, std::string& error, const ReadProgress& progress)
{
  std::error_code sizeStatus;
  const std::uint64_t fileBytes = std::filesystem::file_size(path, sizeStatus);
  GzFile file(gzopen(path.c_str(), "rb"), gzclose);
  if (!file)
  {
    error = path + ": cannot open file";
    return nullptr;
  }
  gzbuffer(file.get(), 1 << 17);

  // 1. Walk the tar until both main.plist and matrix.dat have been read.
  std::string plist;
  std::vector<char> matrix;
  bool havePlist = false, haveMatrix = false;
  try
  {
    unsigned char block[TarBlock];
    while (!(havePlist && haveMatrix))
    {
      const int got = gzread(file.get(), block, TarBlock);
      if (got == 0 || std::all_of(block, block + got, [](unsigned char c) { return c == 0; }))
      {
        break; // end of archive
      }
      TarMember member;
      if (got != static_cast<int>(TarBlock) || !ParseTarHeader(block, member))
      {
        error = path + ": not an InVesalius project (no tar header after " +
          (havePlist || haveMatrix ? "the first members)" : "decompression)");
        return nullptr;
      }
      const std::string base = member.Name.substr(member.Name.rfind('/') + 1);
      const bool regular = member.Type == '0' || member.Type == '\0';
      char* target = nullptr;
      if (regular && base == "main.plist" && !havePlist && member.Size <= MaxPlistBytes)
      {
        plist.resize(member.Size);
        target = &plist[0];
        havePlist = true;
      }
      else if (regular && base == "matrix.dat" && !haveMatrix)
      {
        matrix.resize(member.Size);
        target = matrix.data();
        haveMatrix = true;
      }
      const std::uint64_t padding = (TarBlock - member.Size % TarBlock) % TarBlock;
      if (!GzRead(file.get(), target, member.Size, progress, sizeStatus ? 0 : fileBytes) ||
        !GzRead(file.get(), nullptr, padding))
      {
        error = path + ": truncated project at " + member.Name + " (" + GzReason(file.get()) + ")";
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
    error = path + ": not an InVesalius project (no " +
      (havePlist ? "matrix.dat" : "main.plist") + " in the archive)";
    return nullptr;
  }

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
  if (!Triple(DictValue(matrixInfo, "shape"), shape) ||
    !Triple(DictValue(top, "spacing"), spacing))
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
