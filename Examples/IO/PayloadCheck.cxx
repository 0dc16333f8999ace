// Size checks for the data behind MetaImage and NRRD headers.
//
// VTK 9.1's vtkMetaImageReader (MetaIO only prints "data not read completely")
// and vtkNrrdReader with raw encoding (vtkImageReader only warns "File
// operation failed") hand back a half-filled image without reporting an
// error when the data is cut short. These checks compare what the header's
// data file holds with what the image needs. They look only at the fields that
// say where the data is; everything else is left to the VTK reader.
#include "VolumeReadersPrivate.h"

#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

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
// Bytes of one MetaImage element type; 0 when unknown.
int MetaElementBytes(const std::string& type)
{
  if (type == "MET_CHAR" || type == "MET_UCHAR")
    return 1;
  if (type == "MET_SHORT" || type == "MET_USHORT")
    return 2;
  if (type == "MET_INT" || type == "MET_UINT" || type == "MET_FLOAT" || type == "MET_LONG" ||
    type == "MET_ULONG")
    return 4;
  if (type == "MET_DOUBLE" || type == "MET_LONG_LONG" || type == "MET_ULONG_LONG")
    return 8;
  return 0;
}

// Deflate compresses at most about 1032 to 1: a zlib stream of n bytes holds at most this.
std::uint64_t MostInflated(std::uint64_t n)
{
  return n * 1032 + 1024;
}

// The bytes of the image a header claims: `elementBytes` times its `sizes`, the product held
// at 2^62 (more than any file), so that no claim wraps around to a small one. False, with
// `error`, when a size is not 1 to 2^31 - 1; `label(i)` names size i in the message.
template <class Label>
bool ClaimedBytes(const std::string& file, const std::vector<long long>& sizes,
  std::uint64_t elementBytes, const Label& label, std::uint64_t& bytes, std::string& error)
{
  constexpr std::uint64_t most = std::uint64_t(1) << 62;
  bytes = std::min(elementBytes, most);
  for (std::size_t i = 0; i < sizes.size(); ++i)
  {
    const long long n = sizes[i];
    if (n < 1 || n > 2147483647)
    {
      error = file + ": " + label(i) + " " + std::to_string(n) + " is not a size";
      return false;
    }
    bytes = bytes > most / std::uint64_t(n) ? most : bytes * std::uint64_t(n);
  }
  return true;
}

// The error for a claim of `needed` image bytes that `available` bytes of `data` (compressed:
// the most they inflate to) cannot hold.
std::string DoNotFit(const std::string& file, std::uint64_t needed, std::uint64_t available,
  bool compressed, const std::string& data)
{
  return file + ": truncated data or a wrong header (the header's " + std::to_string(needed) +
    " bytes of image do not fit in " + (compressed ? "what " : "") + std::to_string(available) +
    (compressed ? " compressed" : "") + " bytes of " + data + (compressed ? " can hold)" : ")");
}

// Whether the zlib stream of `file` from `start` inflates, without an error, to at least
// `needed` bytes (the output is counted, not kept). False, with `why`, when it does not.
bool InflatesTo(const fs::path& file, std::uint64_t start, std::uint64_t needed, std::string& why)
{
  std::ifstream in(file, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(start));
  z_stream z{};
  if (inflateInit(&z) != Z_OK)
    return true; // no decoder: left to the reader
  std::vector<unsigned char> input(1 << 16), output(1 << 16);
  std::uint64_t produced = 0;
  int status = Z_OK;
  while (status == Z_OK && produced < needed)
  {
    if (z.avail_in == 0)
    {
      in.read(reinterpret_cast<char*>(input.data()), static_cast<std::streamsize>(input.size()));
      z.next_in = input.data();
      z.avail_in = static_cast<uInt>(in.gcount());
      if (z.avail_in == 0)
        break; // the stream ends before its end marker
    }
    z.next_out = output.data();
    z.avail_out = static_cast<uInt>(output.size());
    status = inflate(&z, Z_NO_FLUSH);
    produced += output.size() - z.avail_out;
  }
  inflateEnd(&z);
  if (status != Z_OK && status != Z_STREAM_END)
  {
    why = "corrupt compressed data (" + std::string(z.msg ? z.msg : "zlib error") + ")";
    return false;
  }
  if (produced < needed)
  {
    why = "truncated compressed data (it inflates to " + std::to_string(produced) + " of " +
      std::to_string(needed) + " bytes)";
    return false;
  }
  return true;
}

// The fields of a MetaImage header that say what the image is and where its data lies:
// "Key = Value" lines up to ElementDataFile, the last one (LOCAL data follows it).
struct MetaHeader
{
  int Dimensions = 0, Channels = 1;
  std::vector<long long> Sizes;
  std::string ElementType, DataFile;
  bool Compressed = false;
  std::uint64_t CompressedBytes = 0;
  long long HeaderSize = 0;
  std::uint64_t End = 0; // where the header's text ends: LOCAL data starts there
};

MetaHeader ReadMetaHeader(const std::string& path)
{
  MetaHeader h;
  std::ifstream in(path, std::ios::binary);
  std::string line;
  while (h.DataFile.empty() && std::getline(in, line))
  {
    const auto equals = line.find('=');
    if (equals == std::string::npos)
      continue;
    const std::string key = Trim(line.substr(0, equals));
    const std::string value = Trim(line.substr(equals + 1));
    if (key == "NDims")
      h.Dimensions = std::atoi(value.c_str());
    else if (key == "DimSize")
    {
      std::istringstream values(value);
      long long n;
      while (values >> n)
        h.Sizes.push_back(n);
    }
    else if (key == "ElementNumberOfChannels")
      h.Channels = std::atoi(value.c_str());
    else if (key == "ElementType")
      h.ElementType = value;
    else if (key == "CompressedData")
      h.Compressed = value == "True" || value == "true";
    else if (key == "CompressedDataSize")
      h.CompressedBytes = std::strtoull(value.c_str(), nullptr, 10);
    else if (key == "HeaderSize")
      h.HeaderSize = std::strtoll(value.c_str(), nullptr, 10);
    else if (key == "ElementDataFile")
      h.DataFile = value.empty() ? "?" : value;
  }
  h.End = in ? static_cast<std::uint64_t>(in.tellg()) : 0;
  return h;
}

// Slice lists, file patterns and "data at the end" (HeaderSize -1), which are not checked.
bool IsOneDataFile(const MetaHeader& h)
{
  return !h.DataFile.empty() && h.HeaderSize >= 0 && h.DataFile != "LIST" &&
    h.DataFile.find(' ') == std::string::npos && h.DataFile.find('%') == std::string::npos;
}

// What a DICOM file's header says of its image, as far as it could be walked.
struct DICOMImage
{
  enum Kind
  {
    NotDICOM,  // no "DICM" and no DICOM group at the start
    Unchecked, // a transfer syntax or an element this walk does not follow
    Checked,   // Rows, Columns, BitsAllocated, SamplesPerPixel and the pixel data found
    Corrupt    // an element runs past the end of the file, or no pixel data
  } What = NotDICOM;
  int Rows = -1, Columns = -1, Bits = -1, Samples = 1;
  std::uint64_t PixelBytes = 0; // declared
  std::string Why;              // for Corrupt
};

// Walks a DICOM Part 10 file (or a bare data set) up to its pixel data: explicit or
// implicit VR little endian, elements of defined length. Anything else is Unchecked, and
// left to vtkDICOMImageReader.
DICOMImage WalkDICOM(const fs::path& file)
{
  DICOMImage image;
  std::ifstream in(file, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t size = bytes.size();
  auto u16 = [&](std::size_t at) {
    return unsigned(static_cast<unsigned char>(bytes[at])) |
      (unsigned(static_cast<unsigned char>(bytes[at + 1])) << 8);
  };
  auto u32 = [&](std::size_t at) {
    return std::uint32_t(u16(at)) | (std::uint32_t(u16(at + 2)) << 16);
  };
  std::size_t at = 0;
  if (size >= 132 && bytes.compare(128, 4, "DICM") == 0)
    at = 132;
  else if (size < 8 || (u16(0) != 0x0002 && u16(0) != 0x0008))
    return image; // NotDICOM
  bool explicitVR = false;
  image.What = DICOMImage::Unchecked;
  while (at + 8 <= size)
  {
    const unsigned group = u16(at), element = u16(at + 2);
    const bool meta = group == 0x0002;
    std::uint64_t length;
    std::size_t value;
    if (meta || explicitVR)
    {
      const std::string vr = bytes.substr(at + 4, 2);
      const bool longForm = vr == "OB" || vr == "OW" || vr == "OF" || vr == "SQ" || vr == "UT" ||
        vr == "UN" || vr == "OD" || vr == "OL" || vr == "UC" || vr == "UR" || vr == "OV" ||
        vr == "SV" || vr == "UV";
      if (longForm)
      {
        if (at + 12 > size)
          break;
        length = u32(at + 8);
        value = at + 12;
      }
      else
      {
        length = u16(at + 6);
        value = at + 8;
      }
    }
    else
    {
      length = u32(at + 4);
      value = at + 8;
    }
    if (length == 0xFFFFFFFFu)
      return image; // sequences or encapsulated pixels of undefined length: Unchecked
    if (group == 0x7FE0 && element == 0x0010)
    {
      image.PixelBytes = length;
      if (value + length > size)
      {
        image.What = DICOMImage::Corrupt;
        image.Why = "its pixel data is cut short (" + std::to_string(size - value) + " of " +
          std::to_string(length) + " bytes)";
        return image;
      }
      if (image.Rows < 0 || image.Columns < 0 || image.Bits < 0)
        return image; // no image attributes before the pixels: Unchecked
      image.What = DICOMImage::Checked;
      return image;
    }
    if (value + length > size)
    {
      image.What = DICOMImage::Corrupt;
      image.Why = "an element runs past the end of the file";
      return image;
    }
    if (group == 0x0002 && element == 0x0010)
    {
      std::string syntax = bytes.substr(value, length);
      while (!syntax.empty() && (syntax.back() == '\0' || syntax.back() == ' '))
        syntax.pop_back();
      if (syntax == "1.2.840.10008.1.2.1")
        explicitVR = true;
      else if (syntax != "1.2.840.10008.1.2")
        return image; // big endian or compressed: Unchecked
    }
    if (group == 0x0028 && length == 2)
    {
      const int v = static_cast<int>(u16(value));
      if (element == 0x0010)
        image.Rows = v;
      else if (element == 0x0011)
        image.Columns = v;
      else if (element == 0x0100)
        image.Bits = v;
      else if (element == 0x0002)
        image.Samples = v;
    }
    at = value + length;
  }
  // No pixel data: a DICOMDIR or some other object, unless it began an image.
  if (image.Rows >= 0 || image.Columns >= 0)
  {
    image.What = DICOMImage::Corrupt;
    image.Why = "it ends before its pixel data";
  }
  return image;
}

// The names that slices of a series go by: no extension, or .dcm / .ima (any case).
bool LooksLikeSlice(const fs::path& file)
{
  std::string extension = file.extension().string();
  for (char& c : extension)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension.empty() || extension == ".dcm" || extension == ".ima";
}

} // namespace

bool DICOMFolderIsConsistent(const std::string& folder, std::string& error)
{
  std::vector<fs::path> files;
  std::error_code status;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder, status))
    if (entry.is_regular_file(status) && entry.path().filename().string()[0] != '.')
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  std::vector<std::pair<fs::path, DICOMImage>> images;
  bool anyDICOM = false;
  for (const fs::path& file : files)
  {
    images.emplace_back(file, WalkDICOM(file));
    anyDICOM = anyDICOM || images.back().second.What != DICOMImage::NotDICOM;
  }
  if (!anyDICOM)
    return true; // the reader says that it found no series
  const DICOMImage* first = nullptr;
  for (const auto& [file, image] : images)
  {
    const std::string name = file.filename().string();
    if (image.What == DICOMImage::NotDICOM && LooksLikeSlice(file))
    {
      error = folder + ": " + name + " is not a DICOM file (empty or corrupt), among DICOM slices";
      return false;
    }
    if (image.What == DICOMImage::Corrupt)
    {
      error = folder + ": slice " + name + " is corrupt: " + image.Why;
      return false;
    }
    if (image.What != DICOMImage::Checked)
      continue;
    const std::uint64_t needed = std::uint64_t(std::max(image.Rows, 0)) *
      std::uint64_t(std::max(image.Columns, 0)) * std::uint64_t(std::max(image.Samples, 1)) *
      std::uint64_t((std::max(image.Bits, 0) + 7) / 8);
    if (image.Rows < 1 || image.Columns < 1 || image.PixelBytes < needed)
    {
      error = folder + ": slice " + name + " holds " + std::to_string(image.PixelBytes) +
        " bytes of pixels for " + std::to_string(image.Rows) + " rows of " +
        std::to_string(image.Columns) + " columns";
      return false;
    }
    if (!first)
      first = &image;
    else if (image.Rows != first->Rows || image.Columns != first->Columns ||
      image.Bits != first->Bits || image.Samples != first->Samples)
    {
      error = folder + ": slice " + name + " is " + std::to_string(image.Columns) + " x " +
        std::to_string(image.Rows) + " (" + std::to_string(image.Bits) +
        "-bit) where the others are " + std::to_string(first->Columns) + " x " +
        std::to_string(first->Rows) + " (" + std::to_string(first->Bits) + "-bit)";
      return false;
    }
  }
  return true;
}

bool VTIHeaderIsSupported(const std::string& path, std::string& error)
{
  // The XML before any appended data (at most the first 16 MB of inline ASCII or base64).
  std::uint64_t size = 0;
  if (!SizeOf(path, size))
    return true;
  std::ifstream in(path, std::ios::binary);
  std::string text(static_cast<std::size_t>(std::min<std::uint64_t>(size, 16 << 20)), '\0');
  in.read(&text[0], static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  const std::size_t appended = text.find("<AppendedData");
  if (appended != std::string::npos)
    text.resize(appended);
  // VTK 9.1's vtkXMLImageDataReader crashes in ReadPieceData on a String array beside
  // numeric ones.
  static const std::regex stringArray(
    "<DataArray[^>]*\\btype\\s*=\\s*[\"']String[\"']", std::regex::icase);
  if (std::regex_search(text, stringArray))
  {
    error = path + ": holds a String array, which VTK 9.1's .vti reader cannot read";
    return false;
  }
  return true;
}

bool MetaImageHeaderIsSupported(const std::string& header, std::string& error)
{
  const MetaHeader h = ReadMetaHeader(header);
  const int dimensions = h.Dimensions;
  const std::vector<long long>& sizes = h.Sizes;
  const int channels = h.Channels;
  if (dimensions == 0 && sizes.empty())
    return true; // not a header VTK's reader will take: it says so itself
  // VTK 9.1's MetaIO reader crashes ("free(): invalid pointer") on NDims 4.
  if (dimensions < 2 || dimensions > 3)
  {
    error = header + ": NDims = " + std::to_string(dimensions) + " (2 or 3 are read)";
    return false;
  }
  if (static_cast<int>(sizes.size()) != dimensions)
  {
    error = header + ": DimSize has " + std::to_string(sizes.size()) +
      " values for NDims = " + std::to_string(dimensions);
    return false;
  }
  std::uint64_t needed = 0;
  if (!ClaimedBytes(
        header, sizes,
        std::uint64_t(channels > 0 ? channels : 0) * std::uint64_t(MetaElementBytes(h.ElementType)),
        [](std::size_t) { return std::string("DimSize"); }, needed, error))
    return false;
  if (channels < 1 || needed == 0 || !IsOneDataFile(h))
    return true; // unknown types, slice lists, file patterns: left to the reader
  // The file that holds the data, and where in it the data starts.
  const bool local = h.DataFile == "LOCAL";
  const fs::path data = local ? fs::path(header) : DataFile(header, h.DataFile);
  const std::uint64_t start = local ? h.End : std::uint64_t(h.HeaderSize);
  const bool compressed = h.Compressed;
  std::uint64_t size = 0;
  if (!SizeOf(data, size))
    return true; // the reader reports the missing file
  const std::uint64_t available = size > start ? size - start : 0;
  const std::uint64_t most = compressed ? MostInflated(available) : available;
  if (needed > most)
  {
    error = DoNotFit(header, needed, available, compressed, data.filename().string());
    return false;
  }
  // MetaIO renders what it could not inflate as whatever memory held (it only prints "data
  // not read completely").
  std::string why;
  if (compressed && !InflatesTo(data, start, needed, why))
  {
    error = header + ": " + why + " in " + data.filename().string();
    return false;
  }
  return true;
}

bool NiftiHeaderIsSupported(const std::string& path, std::string& error)
{
  // The NIfTI-1 header: sizeof_hdr (348, or byte-swapped), dim[8] at 40, bitpix at 72,
  // vox_offset at 108; through zlib, which reads a .nii.gz's stream and a .nii as it is.
  unsigned char h[348];
  gzFile in = gzopen(path.c_str(), "rb");
  if (!in)
    return true; // the reader says it cannot open it
  const int got = gzread(in, h, sizeof h);
  const bool compressed = gzdirect(in) == 0;
  gzclose(in);
  if (got != static_cast<int>(sizeof h))
    return true; // too short for a header: the reader says so
  auto u32 = [&](int at, bool swap) {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i)
      v |= std::uint32_t(h[at + (swap ? 3 - i : i)]) << (8 * i);
    return v;
  };
  auto i16 = [&](int at, bool swap) {
    return static_cast<std::int16_t>(swap ? (h[at] << 8) | h[at + 1] : h[at] | (h[at + 1] << 8));
  };
  bool swap = false;
  if (u32(0, false) != 348)
  {
    if (u32(0, true) != 348)
      return true; // NIfTI-2 or not NIfTI: left to the reader
    swap = true;
  }
  const int dimensions = i16(40, swap);
  if (dimensions < 1 || dimensions > 7)
  {
    error = path + ": dim[0] = " + std::to_string(dimensions) + " (1 to 7)";
    return false;
  }
  const int bitpix = i16(72, swap);
  std::vector<long long> sizes;
  for (int d = 1; d <= dimensions; ++d)
    sizes.push_back(i16(40 + 2 * d, swap));
  std::uint64_t needed = 0;
  if (!ClaimedBytes(
        path, sizes, bitpix > 0 ? std::uint64_t(bitpix) / 8 : 0,
        [](std::size_t i) { return "dim[" + std::to_string(i + 1) + "] ="; }, needed, error))
    return false;
  const std::uint32_t offsetBits = u32(108, swap);
  float offset;
  std::memcpy(&offset, &offsetBits, sizeof offset);
  std::uint64_t size = 0;
  if (!(offset >= 0.0f && offset < 1e12f) || !SizeOf(path, size))
    return true;
  const std::uint64_t start = std::max<std::uint64_t>(352, std::uint64_t(offset));
  // Compressed, the stream holds at most deflate's largest ratio of its size.
  const std::uint64_t most = compressed ? MostInflated(size) : size;
  const std::uint64_t available = most > start ? most - start : 0;
  if (needed > available)
  {
    error = DoNotFit(
      path, needed, compressed ? size : available, compressed, fs::path(path).filename().string());
    return false;
  }
  return true;
}

bool MetaImagePayloadIsComplete(
  const std::string& header, std::uint64_t imageBytes, std::string& error)
{
  const MetaHeader h = ReadMetaHeader(header);
  const std::uint64_t needed = h.Compressed ? h.CompressedBytes : imageBytes;
  if (needed == 0 || !IsOneDataFile(h))
  {
    return true;
  }
  if (h.DataFile == "LOCAL")
  {
    return Complete(header, header, h.End, needed, error);
  }
  return Complete(header, DataFile(header, h.DataFile), h.HeaderSize, needed, error);
}

namespace
{

// The fields of a NRRD header that say what the image is and where its data lies: "field:
// description" lines up to the first empty one (attached data follows it).
struct NrrdHeader
{
  std::string Encoding = "raw", DataFile, Type;
  int Dimension = 0;
  std::vector<long long> Sizes;
  std::uint64_t Bytes = 0; // of the header, with its empty line
};

NrrdHeader ReadNrrdHeader(const std::string& path)
{
  NrrdHeader h;
  std::ifstream in(path, std::ios::binary);
  std::string line;
  while (std::getline(in, line))
  {
    h.Bytes += line.size() + 1;
    if (Trim(line).empty())
      break;
    const auto colon = line.find(": ");
    if (colon == std::string::npos || line[0] == '#')
      continue;
    const std::string field = line.substr(0, colon);
    const std::string value = Trim(line.substr(colon + 2));
    if (field == "encoding")
      h.Encoding = value;
    else if (field == "data file" || field == "datafile")
      h.DataFile = value;
    else if (field == "type")
      h.Type = value;
    else if (field == "dimension")
      h.Dimension = std::atoi(value.c_str());
    else if (field == "sizes")
    {
      std::istringstream values(value);
      long long n;
      while (values >> n)
        h.Sizes.push_back(n);
    }
  }
  return h;
}

// Bytes of one NRRD type; 0 when unknown.
int NrrdTypeBytes(const std::string& type)
{
  static const std::pair<const char*, int> types[] = { { "char", 1 }, { "signed char", 1 },
    { "int8", 1 }, { "int8_t", 1 }, { "uchar", 1 }, { "unsigned char", 1 }, { "uint8", 1 },
    { "uint8_t", 1 }, { "short", 2 }, { "short int", 2 }, { "signed short", 2 },
    { "signed short int", 2 }, { "int16", 2 }, { "int16_t", 2 }, { "ushort", 2 },
    { "unsigned short", 2 }, { "unsigned short int", 2 }, { "uint16", 2 }, { "uint16_t", 2 },
    { "int", 4 }, { "signed int", 4 }, { "int32", 4 }, { "int32_t", 4 }, { "uint", 4 },
    { "unsigned int", 4 }, { "uint32", 4 }, { "uint32_t", 4 }, { "longlong", 8 },
    { "long long", 8 }, { "int64", 8 }, { "int64_t", 8 }, { "ulonglong", 8 },
    { "unsigned long long", 8 }, { "uint64", 8 }, { "uint64_t", 8 }, { "float", 4 },
    { "double", 8 } };
  for (const auto& [name, bytes] : types)
    if (type == name)
      return bytes;
  return 0;
}

bool IsOneDataFile(const NrrdHeader& h)
{
  return h.DataFile.find(' ') == std::string::npos && h.DataFile.find("LIST") != 0;
}

} // namespace

bool NrrdHeaderIsSupported(const std::string& header, std::string& error)
{
  const NrrdHeader h = ReadNrrdHeader(header);
  if (h.Dimension == 0 && h.Sizes.empty())
    return true; // not a header VTK's reader will take: it says so itself
  if (static_cast<int>(h.Sizes.size()) != h.Dimension)
  {
    error = header + ": sizes has " + std::to_string(h.Sizes.size()) + " values for dimension " +
      std::to_string(h.Dimension);
    return false;
  }
  std::uint64_t needed = 0;
  if (!ClaimedBytes(
        header, h.Sizes, std::uint64_t(NrrdTypeBytes(h.Type)),
        [](std::size_t) { return std::string("size"); }, needed, error))
    return false;
  const bool gzip = h.Encoding == "gzip" || h.Encoding == "gz";
  const bool ascii = h.Encoding == "ascii" || h.Encoding == "text" || h.Encoding == "txt";
  if (needed == 0 || (h.Encoding != "raw" && !gzip && !ascii) || !IsOneDataFile(h))
    return true; // hex or bzip2 data, slice lists, file patterns: left to the reader
  const fs::path data = h.DataFile.empty() ? fs::path(header) : DataFile(header, h.DataFile);
  const std::uint64_t start = h.DataFile.empty() ? h.Bytes : 0;
  if (ascii)
  {
    // vtkNrrdReader leaves what too few values do not fill as it was.
    std::ifstream in(data, std::ios::binary);
    in.seekg(static_cast<std::streamoff>(start));
    const std::uint64_t values = needed / std::uint64_t(NrrdTypeBytes(h.Type));
    std::uint64_t count = 0;
    std::string token;
    while (count < values && in >> token)
      ++count;
    if (count < values)
    {
      error = header + ": " + std::to_string(count) + " of the header's " + std::to_string(values) +
        " values in " + data.filename().string();
      return false;
    }
    return true;
  }
  std::uint64_t size = 0;
  if (!SizeOf(data, size))
    return true; // the reader reports the missing file
  const std::uint64_t available = size > start ? size - start : 0;
  if (needed > (gzip ? MostInflated(available) : available))
  {
    error = DoNotFit(header, needed, available, gzip, data.filename().string());
    return false;
  }
  return true;
}

bool NrrdPayloadIsComplete(const std::string& header, std::uint64_t imageBytes, std::string& error)
{
  const NrrdHeader h = ReadNrrdHeader(header);
  if (h.Encoding != "raw" || !IsOneDataFile(h))
  {
    return true; // compressed data (VTK checks it), slice lists, file patterns
  }
  if (h.DataFile.empty())
  {
    return Complete(header, header, h.Bytes, imageBytes, error);
  }
  return Complete(header, DataFile(header, h.DataFile), 0, imageBytes, error);
}

} // namespace slicecast
