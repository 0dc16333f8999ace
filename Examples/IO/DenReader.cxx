// VolPack .den density files, read after the layout that read_den() in
// VolPack's examples/denfile.c expects.
//
// Header: 62 bytes, packed, in the byte order of the machine that wrote it.
//   offset  field                      meaning
//        0  int16 map_version          1 (bytes 01 00 little-, 00 01 big-endian)
//        2  int16 orig_min/max/len[3]  extent of the original scan
//       20  int16 extr_min/max/len[3]  the part of it that was extracted
//       38  int16 map_min[3], map_max[3]
//       50  int16 map_len[3]           X, Y, Z of this map
//       56  int16 map_warps
//       58  int32 map_length           X * Y * Z
// Then map_length uint8 densities, X fastest. The file has no spacing, so the
// volume is in voxel units: origin 0, spacing 1.
#include "VolumeReadersPrivate.h"

#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <cstdint>
#include <filesystem>
#include <fstream>

namespace slicecast
{
namespace
{
constexpr std::streamsize HeaderBytes = 62;
constexpr int MapLenOffset = 50;
constexpr int MapLengthOffset = 58;

// Decodes the header's integers in the byte order its map_version announces.
struct DenHeader
{
  const unsigned char* Bytes;
  bool BigEndian;

  std::int32_t Int16At(int offset) const
  {
    const unsigned a = this->Bytes[offset], b = this->Bytes[offset + 1];
    return static_cast<std::int16_t>(this->BigEndian ? (a << 8) | b : (b << 8) | a);
  }
  std::int64_t Int32At(int offset) const
  {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i)
    {
      const int byte = this->BigEndian ? offset + i : offset + 3 - i;
      v = (v << 8) | this->Bytes[byte];
    }
    return static_cast<std::int32_t>(v);
  }
};
} // namespace

vtkSmartPointer<vtkImageData> ReadDen(
  const std::string& path, std::string& error, const ReadProgress&)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    error = path + ": cannot open file";
    return nullptr;
  }

  // 1. Header: byte order from map_version, then the map's size.
  unsigned char bytes[HeaderBytes];
  in.read(reinterpret_cast<char*>(bytes), HeaderBytes);
  if (in.gcount() != HeaderBytes)
  {
    error = path + ": truncated .den header (" + std::to_string(in.gcount()) + " of " +
      std::to_string(HeaderBytes) + " bytes)";
    return nullptr;
  }
  DenHeader header{ bytes, false };
  if (bytes[0] == 0 && bytes[1] == 1)
  {
    header.BigEndian = true;
  }
  else if (!(bytes[0] == 1 && bytes[1] == 0))
  {
    error = path + ": not a .den file (map_version is not 1)";
    return nullptr;
  }
  int dims[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    dims[axis] = header.Int16At(MapLenOffset + 2 * axis);
    if (dims[axis] < 1)
    {
      error = path + ": corrupt .den header (map_len " + std::to_string(dims[axis]) + ")";
      return nullptr;
    }
  }
  const std::int64_t count = std::int64_t{ dims[0] } * dims[1] * dims[2];
  if (header.Int32At(MapLengthOffset) != count)
  {
    error = path + ": corrupt .den header (map_length " +
      std::to_string(header.Int32At(MapLengthOffset)) + " is not " + std::to_string(dims[0]) + "x" +
      std::to_string(dims[1]) + "x" + std::to_string(dims[2]) + ")";
    return nullptr;
  }

  // 2. Densities, straight into the scalar array, once the file is known to hold them (a
  // header may claim up to 2 GB).
  std::error_code status;
  const std::uintmax_t size = std::filesystem::file_size(path, status);
  if (status || size < std::uintmax_t(HeaderBytes) + std::uintmax_t(count))
  {
    error = path + ": truncated .den data (" +
      std::to_string(status || size < HeaderBytes ? 0 : size - HeaderBytes) + " of " +
      std::to_string(count) + " bytes)";
    return nullptr;
  }
  vtkNew<vtkUnsignedCharArray> densities;
  densities->SetName("Density");
  densities->SetNumberOfValues(count);
  in.read(reinterpret_cast<char*>(densities->GetPointer(0)), count);
  if (in.gcount() != count)
  {
    error = path + ": truncated .den data (" + std::to_string(in.gcount()) + " of " +
      std::to_string(count) + " bytes)";
    return nullptr;
  }

  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims);
  image->SetSpacing(1.0, 1.0, 1.0);
  image->SetOrigin(0.0, 0.0, 0.0);
  image->GetPointData()->SetScalars(densities);
  return image;
}

} // namespace slicecast
