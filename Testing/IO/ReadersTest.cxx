// Tests for slicecast::ReadVolume: each format round-trips a procedural volume
// written to a temp folder, the real data sets load with their known shape
// when their packages are installed, and bad input fails with one line.
#include "VolumeReaders.h"

#include <gtest/gtest.h>

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkMetaImageWriter.h>
#include <vtkNIFTIImageWriter.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkXMLImageDataWriter.h>

#include <archive.h>
#include <archive_entry.h>
#include <zlib.h>

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace
{
//------------------------------------------------------------------------------
// Procedural volume and comparisons.

// Odd, non-cubic and X > 9 (vtkNrrdReader takes a first axis of 9 or fewer
// samples for vector components), so a swapped axis or a lost row shows.
const int Dims[3] = { 23, 14, 9 };
const double Spacing[3] = { 0.5, 0.75, 1.25 };
const double Origin[3] = { -4.0, 2.5, 10.0 };
const int ScalarTypes[] = { VTK_UNSIGNED_CHAR, VTK_SHORT, VTK_FLOAT };

// Neighbouring voxels differ; the values cover uint8, a CT-like int16 range
// (-1024..3071) and quarter steps for float, all exact in every type.
double Pattern(int type, int i, int j, int k)
{
  const int n = i * 37 + j * 101 + k * 211 + i * j * k;
  switch (type)
  {
    case VTK_UNSIGNED_CHAR: return n % 256;
    case VTK_SHORT: return n % 4096 - 1024;
    default: return (n % 4096 - 1024) * 0.25;
  }
}

vtkSmartPointer<vtkImageData> MakeVolume(int type)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(Dims);
  image->SetSpacing(Spacing);
  image->SetOrigin(Origin);
  image->AllocateScalars(type, 1);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  scalars->SetName("Phantom");
  vtkIdType id = 0;
  for (int k = 0; k < Dims[2]; ++k)
    for (int j = 0; j < Dims[1]; ++j)
      for (int i = 0; i < Dims[0]; ++i)
        scalars->SetComponent(id++, 0, Pattern(type, i, j, k));
  return image;
}

// The file's bytes of a volume's scalars, in either byte order.
std::string RawBytes(vtkImageData* image, bool bigEndian = false)
{
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  const int size = scalars->GetDataTypeSize();
  std::string bytes(static_cast<const char*>(scalars->GetVoidPointer(0)),
    static_cast<std::size_t>(scalars->GetNumberOfTuples()) * size);
  if (bigEndian)
  {
    for (std::size_t at = 0; at < bytes.size(); at += size)
      std::reverse(bytes.begin() + at, bytes.begin() + at + size);
  }
  return bytes;
}

void WriteFile(const fs::path& path, const std::string& bytes)
{
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::string ReadFileBytes(const fs::path& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

void WriteGzip(const fs::path& path, const std::string& bytes)
{
  gzFile file = gzopen(path.string().c_str(), "wb");
  ASSERT_NE(file, nullptr);
  ASSERT_EQ(gzwrite(file, bytes.data(), static_cast<unsigned>(bytes.size())),
    static_cast<int>(bytes.size()));
  gzclose(file);
}

vtkSmartPointer<vtkImageData> Read(const fs::path& path)
{
  std::string error = "stale";
  auto image = slicecast::ReadVolume(path.string(), error);
  EXPECT_NE(image, nullptr) << error;
  EXPECT_TRUE(image == nullptr || error.empty()) << error;
  return image;
}

void ExpectSameVolume(vtkImageData* expected, vtkImageData* actual)
{
  ASSERT_NE(actual, nullptr);
  int wantDims[3], gotDims[3];
  expected->GetDimensions(wantDims);
  actual->GetDimensions(gotDims);
  for (int axis = 0; axis < 3; ++axis)
  {
    ASSERT_EQ(gotDims[axis], wantDims[axis]) << "axis " << axis;
    EXPECT_NEAR(actual->GetSpacing()[axis], expected->GetSpacing()[axis], 1e-6) << "axis " << axis;
    EXPECT_NEAR(actual->GetOrigin()[axis], expected->GetOrigin()[axis], 1e-6) << "axis " << axis;
  }
  EXPECT_EQ(actual->GetPointData()->GetNumberOfArrays(), 1);
  vtkDataArray* want = expected->GetPointData()->GetScalars();
  vtkDataArray* got = actual->GetPointData()->GetScalars();
  ASSERT_NE(got, nullptr);
  ASSERT_EQ(got->GetDataType(), want->GetDataType())
    << got->GetDataTypeAsString() << " instead of " << want->GetDataTypeAsString();
  ASSERT_EQ(got->GetNumberOfComponents(), 1);
  ASSERT_EQ(got->GetNumberOfTuples(), want->GetNumberOfTuples());
  vtkIdType mismatches = 0, first = -1;
  for (vtkIdType id = 0; id < want->GetNumberOfTuples(); ++id)
  {
    if (got->GetComponent(id, 0) != want->GetComponent(id, 0))
    {
      first = mismatches++ == 0 ? id : first;
    }
  }
  EXPECT_EQ(mismatches, 0) << "first wrong voxel: " << first;
}

void ExpectFailure(const fs::path& path, const char* mentions = nullptr)
{
  std::string error;
  vtkSmartPointer<vtkImageData> image = slicecast::ReadVolume(path.string(), error);
  EXPECT_EQ(image, nullptr);
  EXPECT_FALSE(error.empty());
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  if (mentions)
  {
    EXPECT_NE(error.find(mentions), std::string::npos) << error;
  }
  std::cout << "  [error] " << error << "\n";
}

const char* NrrdType(int type)
{
  return type == VTK_UNSIGNED_CHAR ? "uchar" : type == VTK_SHORT ? "short" : "float";
}

const char* NumpyType(int type)
{
  return type == VTK_UNSIGNED_CHAR ? "uint8" : type == VTK_SHORT ? "int16" : "float32";
}

//------------------------------------------------------------------------------
// Hand-made files of the formats VTK has no writer for.

std::string DenFile(int x, int y, int z, const std::string& densities, bool bigEndian)
{
  std::string bytes;
  auto put = [&](std::int64_t value, int size) {
    for (int b = 0; b < size; ++b)
    {
      const int shift = 8 * (bigEndian ? size - 1 - b : b);
      bytes += static_cast<char>((value >> shift) & 0xff);
    }
  };
  put(1, 2);                              // map_version
  for (int group = 0; group < 3; ++group) // orig, extr, map: min, max, len
  {
    for (int axis = 0; axis < 3; ++axis)
      put(0, 2);
    put(x - 1, 2), put(y - 1, 2), put(z - 1, 2);
    put(x, 2), put(y, 2), put(z, 2);
  }
  put(0, 2);                         // map_warps
  put(std::int64_t{ x } * y * z, 4); // map_length
  return bytes + densities;
}

// One ustar member: header block, data, padding to the next block.
void AppendTarMember(std::string& tar, const std::string& name, const std::string& data)
{
  char header[512] = {};
  std::snprintf(header, 100, "%s", name.c_str());
  std::snprintf(header + 100, 8, "%07o", 0644);
  std::snprintf(header + 108, 8, "%07o", 0);
  std::snprintf(header + 116, 8, "%07o", 0);
  std::snprintf(header + 124, 12, "%011llo", static_cast<unsigned long long>(data.size()));
  std::snprintf(header + 136, 12, "%011o", 0);
  header[156] = '0';
  std::memcpy(header + 257, "ustar", 6);
  std::memcpy(header + 263, "00", 2);
  std::memset(header + 148, ' ', 8);
  unsigned sum = 0;
  for (unsigned char c : header)
    sum += c;
  std::snprintf(header + 148, 8, "%06o", sum);
  header[155] = ' ';
  tar.append(header, sizeof(header));
  tar += data;
  tar.append((512 - data.size() % 512) % 512, '\0');
}

std::string MainPlist(int type, const int dims[3], const double spacing[3])
{
  std::ostringstream plist;
  plist.precision(17);
  plist << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        << "<!DOCTYPE plist PUBLIC \"-//Apple Computer//DTD PLIST 1.0//EN\" "
           "\"http://www.apple.com/DTDs/PropertyList-1.0.dtd\">\n"
        << "<plist version=\"1.0\">\n<dict>\n"
        << "\t<key>masks</key>\n\t<dict>\n\t\t<key>0</key>\n\t\t<string>mask_0.plist</string>\n"
        << "\t</dict>\n\t<key>matrix</key>\n\t<dict>\n"
        << "\t\t<key>dtype</key>\n\t\t<string>" << NumpyType(type) << "</string>\n"
        << "\t\t<key>filename</key>\n\t\t<string>matrix.dat</string>\n"
        << "\t\t<key>shape</key>\n\t\t<array>\n"
        << "\t\t\t<integer>" << dims[2] << "</integer>\n"
        << "\t\t\t<integer>" << dims[1] << "</integer>\n"
        << "\t\t\t<integer>" << dims[0] << "</integer>\n\t\t</array>\n\t</dict>\n"
        << "\t<key>spacing</key>\n\t<array>\n"
        << "\t\t<real>" << spacing[0] << "</real>\n\t\t<real>" << spacing[1] << "</real>\n"
        << "\t\t<real>" << spacing[2] << "</real>\n\t</array>\n"
        << "\t<key>window_level</key>\n\t<real>-18.0</real>\n"
        << "\t<key>window_width</key>\n\t<real>406.0</real>\n"
        << "</dict>\n</plist>\n";
  return plist.str();
}

// A project laid out as InVesalius writes it: one folder, a decoy .dat ahead
// of the matrix.
std::string InVesaliusTar(const std::string& plist, const std::string& matrix)
{
  std::string tar;
  AppendTarMember(tar, "tmpabc123/main.plist", plist);
  AppendTarMember(tar, "tmpabc123/mask_0.dat", std::string(1000, '\x7f'));
  AppendTarMember(tar, "tmpabc123/matrix.dat", matrix);
  AppendTarMember(tar, "tmpabc123/mask_0.plist", "<plist/>");
  tar.append(1024, '\0');
  return tar;
}

// One slice of a CT series as a minimal DICOM Part 10 file: explicit VR
// little endian, signed 16-bit, with the position and spacing tags
// vtkDICOMImageReader uses for geometry and slice order.
std::string DICOMSlice(vtkImageData* volume, int k)
{
  auto littleEndian = [](std::uint32_t value, int size) {
    std::string bytes;
    for (int b = 0; b < size; ++b)
      bytes += static_cast<char>((value >> (8 * b)) & 0xff);
    return bytes;
  };
  // Tag, VR, length (4 bytes after 2 reserved ones for OB/OW), even-padded value.
  auto element = [&](std::string& out, unsigned group, unsigned tag, const std::string& vr,
                   std::string value) {
    if (value.size() % 2)
    {
      value += (vr == "UI" || vr == "OW") ? '\0' : ' ';
    }
    const std::uint32_t length = static_cast<std::uint32_t>(value.size());
    out += littleEndian(group, 2) + littleEndian(tag, 2) + vr;
    out += (vr == "OW" || vr == "OB") ? littleEndian(0, 2) + littleEndian(length, 4)
                                      : littleEndian(length, 2);
    out += value;
  };
  auto u16 = [&](unsigned v) { return littleEndian(v, 2); };
  auto decimal = [](double v) {
    std::ostringstream text;
    text << v;
    return text.str();
  };
  int dims[3];
  volume->GetDimensions(dims);
  const double* spacing = volume->GetSpacing();
  const double* origin = volume->GetOrigin();
  const std::string instance = "1.2.826.0.1.3680043.2.1125.7." + std::to_string(k + 1);

  std::string meta;
  element(meta, 0x0002, 0x0002, "UI", "1.2.840.10008.5.1.4.1.1.2");
  element(meta, 0x0002, 0x0003, "UI", instance);
  element(meta, 0x0002, 0x0010, "UI", "1.2.840.10008.1.2.1");
  std::string file(128, '\0');
  file += "DICM";
  element(file, 0x0002, 0x0000, "UL", littleEndian(static_cast<std::uint32_t>(meta.size()), 4));
  file += meta;

  element(file, 0x0008, 0x0016, "UI", "1.2.840.10008.5.1.4.1.1.2");
  element(file, 0x0008, 0x0018, "UI", instance);
  element(file, 0x0008, 0x0060, "CS", "CT");
  element(file, 0x0018, 0x0050, "DS", decimal(spacing[2]));
  element(file, 0x0020, 0x000D, "UI", "1.2.826.0.1.3680043.2.1125.5");
  element(file, 0x0020, 0x000E, "UI", "1.2.826.0.1.3680043.2.1125.6");
  element(file, 0x0020, 0x0013, "IS", std::to_string(k + 1));
  element(file, 0x0020, 0x0032, "DS",
    decimal(origin[0]) + "\\" + decimal(origin[1]) + "\\" + decimal(origin[2] + k * spacing[2]));
  element(file, 0x0020, 0x0037, "DS", "1\\0\\0\\0\\1\\0");
  element(file, 0x0028, 0x0002, "US", u16(1));
  element(file, 0x0028, 0x0004, "CS", "MONOCHROME2");
  element(file, 0x0028, 0x0010, "US", u16(dims[1]));
  element(file, 0x0028, 0x0011, "US", u16(dims[0]));
  // Pixel Spacing is (row spacing, column spacing): y first.
  element(file, 0x0028, 0x0030, "DS", decimal(spacing[1]) + "\\" + decimal(spacing[0]));
  element(file, 0x0028, 0x0100, "US", u16(16));
  element(file, 0x0028, 0x0101, "US", u16(16));
  element(file, 0x0028, 0x0102, "US", u16(15));
  element(file, 0x0028, 0x0103, "US", u16(1));
  const std::size_t sliceBytes = static_cast<std::size_t>(dims[0]) * dims[1] * 2;
  element(file, 0x7FE0, 0x0010, "OW", RawBytes(volume).substr(k * sliceBytes, sliceBytes));
  return file;
}

//------------------------------------------------------------------------------
class ReadVolume : public ::testing::Test
{
protected:
  void SetUp() override
  {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    this->Dir = fs::temp_directory_path() /
      ("slicecast-readers-" + std::to_string(getpid()) + "-" + test->name());
    fs::create_directories(this->Dir);
  }
  void TearDown() override
  {
    std::error_code ignored;
    fs::remove_all(this->Dir, ignored);
  }
  fs::path Dir;
};

std::string Name(int type, const char* extension)
{
  return std::string("volume-") + NumpyType(type) + extension;
}
} // namespace

//------------------------------------------------------------------------------
// Round trips: every voxel, the geometry and the stored type come back.

// vtkMetaImageWriter's output, raw (.mhd + .raw) and zlib-compressed (.mha).
TEST_F(ReadVolume, MetaImageKeepsEveryVoxel)
{
  for (int type : ScalarTypes)
  {
    for (const char* extension : { ".mhd", ".mha" })
    {
      SCOPED_TRACE(Name(type, extension));
      auto volume = MakeVolume(type);
      const fs::path file = this->Dir / Name(type, extension);
      vtkNew<vtkMetaImageWriter> writer;
      writer->SetInputData(volume);
      writer->SetFileName(file.c_str());
      writer->SetCompression(std::string(extension) == ".mha");
      writer->Write();
      ExpectSameVolume(volume, Read(file));
    }
  }
}

// vtkXMLImageDataWriter's output, appended binary (the default) and ASCII.
TEST_F(ReadVolume, VTIKeepsEveryVoxel)
{
  for (int type : ScalarTypes)
  {
    for (bool ascii : { false, true })
    {
      SCOPED_TRACE(Name(type, ascii ? " ascii" : " appended"));
      auto volume = MakeVolume(type);
      const fs::path file = this->Dir / Name(type, ascii ? "-ascii.vti" : ".vti");
      vtkNew<vtkXMLImageDataWriter> writer;
      writer->SetInputData(volume);
      writer->SetFileName(file.c_str());
      if (ascii)
      {
        writer->SetDataModeToAscii();
      }
      ASSERT_EQ(writer->Write(), 1);
      ExpectSameVolume(volume, Read(file));
    }
  }
}

// NIfTI keeps spacing (pixdim); the origin goes to the qform, which ReadVolume
// does not apply, so the image comes back at origin 0.
TEST_F(ReadVolume, NIfTIKeepsEveryVoxelAtOriginZero)
{
  for (int type : ScalarTypes)
  {
    for (const char* extension : { ".nii", ".nii.gz" })
    {
      SCOPED_TRACE(Name(type, extension));
      auto volume = MakeVolume(type);
      const fs::path file = this->Dir / Name(type, extension);
      vtkNew<vtkNIFTIImageWriter> writer;
      writer->SetInputData(volume);
      writer->SetFileName(file.c_str());
      writer->Write();
      volume->SetOrigin(0.0, 0.0, 0.0);
      ExpectSameVolume(volume, Read(file));
    }
  }
}

// Hand-written NRRD: attached raw data in both byte orders, gzip encoding,
// and a detached .nhdr header.
TEST_F(ReadVolume, NrrdKeepsEveryVoxel)
{
  for (int type : ScalarTypes)
  {
    auto volume = MakeVolume(type);
    auto header = [&](const char* encoding, const char* endian, const std::string& dataFile) {
      std::ostringstream text;
      text << "NRRD0004\n# SliceCast test volume\ntype: " << NrrdType(type)
           << "\ndimension: 3\nspace: right-anterior-superior\nsizes: " << Dims[0] << " " << Dims[1]
           << " " << Dims[2] << "\nspace directions: (" << Spacing[0] << ",0,0) (0," << Spacing[1]
           << ",0) (0,0," << Spacing[2] << ")\nspace origin: (" << Origin[0] << "," << Origin[1]
           << "," << Origin[2] << ")\nencoding: " << encoding << "\nendian: " << endian << "\n";
      if (!dataFile.empty())
      {
        text << "data file: " << dataFile << "\n";
      }
      return text.str() + "\n";
    };
    {
      SCOPED_TRACE(Name(type, " raw little-endian"));
      const fs::path file = this->Dir / Name(type, "-le.nrrd");
      WriteFile(file, header("raw", "little", "") + RawBytes(volume));
      ExpectSameVolume(volume, Read(file));
    }
    {
      SCOPED_TRACE(Name(type, " raw big-endian"));
      const fs::path file = this->Dir / Name(type, "-be.nrrd");
      WriteFile(file, header("raw", "big", "") + RawBytes(volume, true));
      ExpectSameVolume(volume, Read(file));
    }
    {
      SCOPED_TRACE(Name(type, " gzip"));
      const fs::path file = this->Dir / Name(type, "-gz.nrrd");
      const fs::path data = this->Dir / Name(type, ".raw.gz");
      WriteGzip(data, RawBytes(volume));
      WriteFile(file, header("gzip", "little", "") + ReadFileBytes(data));
      ExpectSameVolume(volume, Read(file));
    }
    {
      SCOPED_TRACE(Name(type, " detached"));
      const fs::path file = this->Dir / Name(type, ".nhdr");
      WriteFile(this->Dir / Name(type, ".raw"), RawBytes(volume));
      WriteFile(file, header("raw", "little", Name(type, ".raw")));
      ExpectSameVolume(volume, Read(file));
    }
  }
}

// .den in both byte orders; the format has no geometry, so voxel units.
TEST_F(ReadVolume, DenKeepsEveryVoxelInVoxelUnits)
{
  auto volume = MakeVolume(VTK_UNSIGNED_CHAR);
  volume->SetSpacing(1.0, 1.0, 1.0);
  volume->SetOrigin(0.0, 0.0, 0.0);
  for (bool bigEndian : { false, true })
  {
    SCOPED_TRACE(bigEndian ? "big-endian" : "little-endian");
    const fs::path file = this->Dir / (bigEndian ? "be.den" : "le.den");
    WriteFile(file, DenFile(Dims[0], Dims[1], Dims[2], RawBytes(volume), bigEndian));
    ExpectSameVolume(volume, Read(file));
  }
}

// A synthetic project with a non-square slice, so swapped x and y show (the
// real Cranium is 256 x 256); the window comes along as field data.
TEST_F(ReadVolume, InVesaliusKeepsEveryVoxel)
{
  for (int type : ScalarTypes)
  {
    SCOPED_TRACE(NumpyType(type));
    auto volume = MakeVolume(type);
    volume->SetOrigin(0.0, 0.0, 0.0);
    const fs::path file = this->Dir / Name(type, ".inv3");
    WriteGzip(file, InVesaliusTar(MainPlist(type, Dims, Spacing), RawBytes(volume)));
    auto image = Read(file);
    ExpectSameVolume(volume, image);
    ASSERT_NE(image, nullptr);
    vtkDataArray* width = image->GetFieldData()->GetArray("WindowWidth");
    vtkDataArray* level = image->GetFieldData()->GetArray("WindowLevel");
    ASSERT_TRUE(width && level);
    EXPECT_EQ(width->GetComponent(0, 0), 406.0);
    EXPECT_EQ(level->GetComponent(0, 0), -18.0);
  }
}

// A project whose folder name is longer than a ustar header holds (100 characters), as GNU
// tar writes it (a ././@LongLink member before each) and as a pax archive (an extended header
// before each): the reader must take the members' real names from those.
TEST_F(ReadVolume, InVesaliusReadsLongNames)
{
  auto volume = MakeVolume(VTK_SHORT);
  volume->SetOrigin(0.0, 0.0, 0.0);
  const std::string folder = std::string(180, 'f') + "/";
  for (const bool gnu : { true, false })
  {
    SCOPED_TRACE(gnu ? "GNU tar" : "pax");
    const fs::path file = this->Dir / (gnu ? "gnu.inv3" : "pax.inv3");
    archive* a = archive_write_new();
    ASSERT_EQ(
      gnu ? archive_write_set_format_gnutar(a) : archive_write_set_format_pax(a), ARCHIVE_OK);
    ASSERT_EQ(archive_write_add_filter_gzip(a), ARCHIVE_OK);
    ASSERT_EQ(archive_write_open_filename(a, file.c_str()), ARCHIVE_OK);
    auto add = [&](const std::string& name, const std::string& data) {
      archive_entry* entry = archive_entry_new();
      archive_entry_set_pathname(entry, (folder + name).c_str());
      archive_entry_set_size(entry, static_cast<la_int64_t>(data.size()));
      archive_entry_set_filetype(entry, AE_IFREG);
      archive_entry_set_perm(entry, 0644);
      EXPECT_EQ(archive_write_header(a, entry), ARCHIVE_OK);
      EXPECT_EQ(
        archive_write_data(a, data.data(), data.size()), static_cast<la_ssize_t>(data.size()));
      archive_entry_free(entry);
    };
    add("main.plist", MainPlist(VTK_SHORT, Dims, Spacing));
    add("matrix.dat", RawBytes(volume));
    ASSERT_EQ(archive_write_close(a), ARCHIVE_OK);
    archive_write_free(a);
    ExpectSameVolume(volume, Read(file));
  }
}

// A folder of single-slice DICOM files, written in shuffled order so the
// reader has to sort them by position. vtkDICOMImageReader flips the rows to
// VTK's bottom-up order and stacks the slices from the highest position down
// (together a half turn about x, so nothing is mirrored) and leaves the origin
// at 0; the in-plane spacing must come back in x, y order although DICOM
// stores it y first.
TEST_F(ReadVolume, DICOMFolderKeepsEveryVoxel)
{
  auto volume = MakeVolume(VTK_SHORT);
  for (int k = 0; k < Dims[2]; ++k)
  {
    const int slot = (k * 5) % Dims[2];
    WriteFile(this->Dir / ("IM" + std::to_string(slot) + ".dcm"), DICOMSlice(volume, k));
  }
  auto expected = vtkSmartPointer<vtkImageData>::New();
  expected->DeepCopy(volume);
  expected->SetOrigin(0.0, 0.0, 0.0);
  vtkDataArray* from = volume->GetPointData()->GetScalars();
  vtkDataArray* to = expected->GetPointData()->GetScalars();
  for (int k = 0; k < Dims[2]; ++k)
    for (int j = 0; j < Dims[1]; ++j)
      for (int i = 0; i < Dims[0]; ++i)
        to->SetComponent(i + Dims[0] * (j + Dims[1] * k), 0,
          from->GetComponent(i + Dims[0] * (Dims[1] - 1 - j + Dims[1] * (Dims[2] - 1 - k)), 0));
  ExpectSameVolume(expected, Read(this->Dir));
}

//------------------------------------------------------------------------------
// The real data sets of DATA.md, when their Debian packages are installed.

struct Expected
{
  int Dims[3];
  double Spacing[3];
  int Type;
};

vtkSmartPointer<vtkImageData> ReadReal(const char* path, const Expected& expected)
{
  if (!fs::exists(path))
  {
    return nullptr;
  }
  auto image = Read(path);
  if (!image)
  {
    return nullptr;
  }
  int dims[3];
  image->GetDimensions(dims);
  for (int axis = 0; axis < 3; ++axis)
  {
    EXPECT_EQ(dims[axis], expected.Dims[axis]) << "axis " << axis;
    EXPECT_NEAR(image->GetSpacing()[axis], expected.Spacing[axis], 1e-5) << "axis " << axis;
    EXPECT_EQ(image->GetOrigin()[axis], 0.0) << "axis " << axis;
  }
  EXPECT_EQ(image->GetScalarType(), expected.Type) << image->GetScalarTypeAsString();
  double range[2];
  image->GetPointData()->GetScalars()->GetRange(range);
  std::cout << "  " << path << ": " << dims[0] << "x" << dims[1] << "x" << dims[2] << ", spacing "
            << image->GetSpacing()[0] << " " << image->GetSpacing()[1] << " "
            << image->GetSpacing()[2] << ", " << image->GetScalarTypeAsString() << ", range "
            << range[0] << ".." << range[1] << "\n";
  return image;
}

// Fraction of voxels whose value is at least `threshold`.
double FractionAtLeast(vtkImageData* image, double threshold)
{
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  vtkIdType count = 0;
  for (vtkIdType id = 0; id < scalars->GetNumberOfTuples(); ++id)
    count += scalars->GetComponent(id, 0) >= threshold;
  return static_cast<double>(count) / scalars->GetNumberOfTuples();
}

// Colin27 T1: a head in a black background, the full uint8 range used.
TEST(ReadRealVolume, Colin27)
{
  const char* path = "/usr/share/mricron/templates/ch2.nii.gz";
  auto image = ReadReal(path, { { 181, 217, 181 }, { 1, 1, 1 }, VTK_UNSIGNED_CHAR });
  if (!image && !fs::exists(path))
  {
    FAIL() << path << " not installed (Debian mricron-data, which scripts/setup.sh installs)";
  }
  ASSERT_NE(image, nullptr);
  const double* range = image->GetPointData()->GetScalars()->GetRange();
  EXPECT_EQ(range[0], 0.0);
  EXPECT_GT(range[1], 200.0);
  const double head = FractionAtLeast(image, 30.0);
  EXPECT_GT(head, 0.2);
  EXPECT_LT(head, 0.8);
}

// VolPack's example head: 128 x 128 x 84 uint8.
TEST(ReadRealVolume, BrainSmallDen)
{
  const char* path = "/usr/share/doc/libvolpack1-dev/examples/brainsmall.den";
  auto image = ReadReal(path, { { 128, 128, 84 }, { 1, 1, 1 }, VTK_UNSIGNED_CHAR });
  if (!image && !fs::exists(path))
  {
    FAIL() << path << " not installed (Debian libvolpack1-dev, which scripts/setup.sh installs)";
  }
  ASSERT_NE(image, nullptr);
  const double* range = image->GetPointData()->GetScalars()->GetRange();
  EXPECT_GT(range[1], 100.0);
  const double head = FractionAtLeast(image, 30.0);
  EXPECT_GT(head, 0.1);
  EXPECT_LT(head, 0.9);
}

// The CT head: int16 Hounsfield units from air (-1024) to dense bone and
// teeth. The plist's scalar_range says -1024..3033, but matrix.dat itself
// peaks at 2986 (checked with Python on the tar-extracted file), so 3033 is
// the range InVesalius recorded at import, not of the stored matrix.
TEST(ReadRealVolume, CraniumInVesalius)
{
  const char* path = "/usr/share/doc/invesalius-examples/examples/Cranium.inv3";
  auto image = ReadReal(path, { { 256, 256, 108 }, { 0.9570312, 0.9570312, 1.5 }, VTK_SHORT });
  if (!image && !fs::exists(path))
  {
    FAIL() << path
           << " not installed (Debian invesalius-examples, which scripts/setup.sh installs)";
  }
  ASSERT_NE(image, nullptr);
  const double* range = image->GetPointData()->GetScalars()->GetRange();
  EXPECT_EQ(range[0], -1024.0);
  EXPECT_EQ(range[1], 2986.0);
  const double bone = FractionAtLeast(image, 300.0);
  EXPECT_GT(bone, 0.005);
  EXPECT_LT(bone, 0.2);
  vtkDataArray* width = image->GetFieldData()->GetArray("WindowWidth");
  ASSERT_NE(width, nullptr);
  EXPECT_EQ(width->GetComponent(0, 0), 406.0);
}

// Progress: VTK's readers and the InVesalius reader report how far a read is, rising to the
// end. (The .vti is written here; the CT head is read for the InVesalius reader's chunks.)
TEST_F(ReadVolume, ReportsProgress)
{
  auto volume = MakeVolume(VTK_SHORT);
  const fs::path vti = this->Dir / "progress.vti";
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetInputData(volume);
  writer->SetFileName(vti.c_str());
  ASSERT_EQ(writer->Write(), 1);
  const char* cranium = "/usr/share/doc/invesalius-examples/examples/Cranium.inv3";
  for (const std::string path : { vti.string(), std::string(cranium) })
  {
    SCOPED_TRACE(path);
    if (!fs::exists(path))
    {
      ADD_FAILURE() << path << " not installed (Debian invesalius-examples)";
      continue;
    }
    std::vector<double> seen;
    std::string error;
    auto image = slicecast::ReadVolume(path, error, [&](double done) { seen.push_back(done); });
    ASSERT_NE(image, nullptr) << error;
    ASSERT_FALSE(seen.empty());
    EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
    EXPECT_GE(seen.front(), 0.0);
    EXPECT_GT(seen.back(), 0.9);
    EXPECT_LE(seen.back(), 1.0);
  }
}

//------------------------------------------------------------------------------
// Bad input: nullptr and one line of error, never a crash or a partial image.

// Nothing at the path, or no path at all.
TEST_F(ReadVolume, MissingPathFails)
{
  ExpectFailure(this->Dir / "absent.nii.gz", "absent.nii.gz");
  ExpectFailure("");
}

// An extension no reader claims, or none at all.
TEST_F(ReadVolume, UnknownExtensionFails)
{
  WriteFile(this->Dir / "volume.xyz", "not a volume");
  WriteFile(this->Dir / "volume", "not a volume");
  ExpectFailure(this->Dir / "volume.xyz", ".xyz");
  ExpectFailure(this->Dir / "volume", "no extension");
}

// Short header, wrong magic, inconsistent map_length, short data.
TEST_F(ReadVolume, CorruptDenFails)
{
  const std::string densities(Dims[0] * Dims[1] * Dims[2], '\x40');
  const std::string good = DenFile(Dims[0], Dims[1], Dims[2], densities, false);
  WriteFile(this->Dir / "header.den", good.substr(0, 30));
  ExpectFailure(this->Dir / "header.den", "header");
  WriteFile(this->Dir / "magic.den", "\x07" + good.substr(1));
  ExpectFailure(this->Dir / "magic.den", "not a .den");
  std::string inconsistent = good;
  inconsistent[58] ^= 1;
  WriteFile(this->Dir / "length.den", inconsistent);
  ExpectFailure(this->Dir / "length.den", "map_length");
  WriteFile(this->Dir / "truncated.den", good.substr(0, good.size() - 100));
  ExpectFailure(this->Dir / "truncated.den", "truncated");
  // A header claiming 1.8 GB over a few bytes fails before anything is allocated (it was
  // allocated, then read short; the fuzzer found it slow).
  WriteFile(this->Dir / "huge.den", DenFile(30000, 30000, 2, "0123", false));
  ExpectFailure(this->Dir / "huge.den", "truncated .den data (4 of 1800000000 bytes)");
}

// Raw garbage, gzip of garbage, a cut archive, a missing matrix, a matrix
// that does not match its shape, a plist that is not XML.
TEST_F(ReadVolume, CorruptInVesaliusFails)
{
  {
    // A member whose name holds a line break, cut short: the error names it on one line (the
    // fuzzer's first find: Testing/Fuzz/corpus/inv3/crash-newline-in-member-name.inv3).
    std::string tar;
    AppendTarMember(tar, "tmp/odd\nname.dat", std::string(2000, 'x'));
    WriteGzip(this->Dir / "newline.inv3", tar.substr(0, 1200));
    ExpectFailure(this->Dir / "newline.inv3", "odd?name.dat");
  }
  std::string garbage(4096, '\0');
  std::uint32_t state = 12345;
  for (char& c : garbage)
  {
    state = state * 1664525u + 1013904223u;
    c = static_cast<char>(state >> 24);
  }
  WriteFile(this->Dir / "garbage.inv3", garbage);
  ExpectFailure(this->Dir / "garbage.inv3");
  WriteGzip(this->Dir / "gzipped-garbage.inv3", garbage);
  ExpectFailure(this->Dir / "gzipped-garbage.inv3", "not an InVesalius project");
  WriteFile(this->Dir / "empty.inv3", "");
  ExpectFailure(this->Dir / "empty.inv3");

  auto volume = MakeVolume(VTK_SHORT);
  const std::string plist = MainPlist(VTK_SHORT, Dims, Spacing);
  const fs::path whole = this->Dir / "whole.inv3";
  WriteGzip(whole, InVesaliusTar(plist, RawBytes(volume)));
  const std::string zipped = ReadFileBytes(whole);
  WriteFile(this->Dir / "cut.inv3", zipped.substr(0, zipped.size() / 2));
  ExpectFailure(this->Dir / "cut.inv3", "truncated");

  std::string noMatrix;
  AppendTarMember(noMatrix, "p/main.plist", plist);
  noMatrix.append(1024, '\0');
  WriteGzip(this->Dir / "no-matrix.inv3", noMatrix);
  ExpectFailure(this->Dir / "no-matrix.inv3", "matrix.dat");

  WriteGzip(
    this->Dir / "short-matrix.inv3", InVesaliusTar(plist, RawBytes(volume).substr(0, 1000)));
  ExpectFailure(this->Dir / "short-matrix.inv3", "matrix.dat holds 1000 bytes");

  WriteGzip(this->Dir / "bad-plist.inv3", InVesaliusTar("<plist><dict>", RawBytes(volume)));
  ExpectFailure(this->Dir / "bad-plist.inv3", "main.plist");
}

// VTK readers fed bad files must fail through their error reporting, not
// hand back an empty or half-read image.
TEST_F(ReadVolume, CorruptVTKFormatsFail)
{
  auto volume = MakeVolume(VTK_SHORT);

  WriteFile(this->Dir / "garbage.vti", "<VTKFile type=\"ImageData\"><<<");
  ExpectFailure(this->Dir / "garbage.vti");
  {
    const fs::path file = this->Dir / "cut.vti";
    vtkNew<vtkXMLImageDataWriter> writer;
    writer->SetInputData(volume);
    writer->SetFileName(file.c_str());
    writer->Write();
    const std::string bytes = ReadFileBytes(file);
    WriteFile(file, bytes.substr(0, bytes.size() / 2));
    ExpectFailure(file);
  }

  WriteFile(this->Dir / "garbage.nii.gz", "garbage");
  ExpectFailure(this->Dir / "garbage.nii.gz");
  {
    const fs::path file = this->Dir / "cut.nii";
    vtkNew<vtkNIFTIImageWriter> writer;
    writer->SetInputData(volume);
    writer->SetFileName(file.c_str());
    writer->Write();
    const std::string bytes = ReadFileBytes(file);
    WriteFile(file, bytes.substr(0, bytes.size() / 2));
    ExpectFailure(file);
  }

  WriteFile(this->Dir / "garbage.mhd", "garbage");
  ExpectFailure(this->Dir / "garbage.mhd");
  // MetaIO only prints "data not read completely"; the payload check has to
  // catch raw and compressed data, detached and LOCAL.
  for (const char* name :
    { "cut.mhd", "cut-compressed.mhd", "cut-local.mha", "cut-compressed.mha" })
  {
    SCOPED_TRACE(name);
    const fs::path file = this->Dir / name;
    const bool compressed = std::strstr(name, "compressed") != nullptr;
    vtkNew<vtkMetaImageWriter> writer;
    writer->SetInputData(volume);
    writer->SetFileName(file.c_str());
    writer->SetCompression(compressed);
    writer->Write();
    fs::path data = file;
    if (file.extension() == ".mhd")
    {
      data.replace_extension(compressed ? ".zraw" : ".raw");
    }
    ASSERT_TRUE(fs::exists(data));
    fs::resize_file(data, fs::file_size(data) - 100);
    ExpectFailure(file, "truncated");
  }
  {
    const fs::path file = this->Dir / "no-data.mhd";
    vtkNew<vtkMetaImageWriter> writer;
    writer->SetInputData(volume);
    writer->SetFileName(file.c_str());
    writer->SetCompression(false);
    writer->Write();
    fs::remove(this->Dir / "no-data.raw");
    ExpectFailure(file);
  }

  WriteFile(this->Dir / "garbage.nrrd", "garbage");
  ExpectFailure(this->Dir / "garbage.nrrd");
  {
    const std::string header =
      "NRRD0004\ntype: short\ndimension: 3\nsizes: " + std::to_string(Dims[0]) + " " +
      std::to_string(Dims[1]) + " " + std::to_string(Dims[2]) +
      "\nencoding: raw\nendian: little\n\n";
    const std::string bytes = RawBytes(volume);
    WriteFile(this->Dir / "cut.nrrd", header + bytes.substr(0, bytes.size() / 2));
    ExpectFailure(this->Dir / "cut.nrrd", "truncated");
    WriteFile(this->Dir / "cut.raw", bytes.substr(0, bytes.size() - 1));
    const std::string fields = header.substr(0, header.size() - 1); // without the blank line
    WriteFile(this->Dir / "cut.nhdr", fields + "data file: cut.raw\n\n");
    ExpectFailure(this->Dir / "cut.nhdr");
    WriteFile(this->Dir / "no-data.nhdr", fields + "data file: absent.raw\n\n");
    ExpectFailure(this->Dir / "no-data.nhdr");
  }
}

// Headers that claim more than their files hold, or what VTK's readers cannot take, fail
// before the reader allocates anything (a 352-byte NIfTI claiming 32767^3 aborted with
// std::bad_alloc) or crashes (MetaIO with NDims 4).
TEST_F(ReadVolume, HeadersThatClaimTooMuchFail)
{
  auto nifti = [&](const char* name, std::vector<std::int16_t> dims, std::int16_t bitpix) {
    std::string h(352, '\0');
    auto put16 = [&](int at, std::int16_t v) { std::memcpy(&h[at], &v, 2); };
    const std::int32_t header = 348;
    std::memcpy(&h[0], &header, 4);
    put16(40, static_cast<std::int16_t>(dims.size()));
    for (std::size_t d = 0; d < dims.size(); ++d)
      put16(42 + 2 * int(d), dims[d]);
    put16(70, bitpix == 8 ? 2 : 4); // uint8 or int16
    put16(72, bitpix);
    const float pixdim[4] = { 1, 1, 1, 1 }, offset = 352.0f;
    std::memcpy(&h[76], pixdim, sizeof pixdim);
    std::memcpy(&h[108], &offset, 4);
    std::memcpy(&h[344], "n+1\0", 4);
    WriteFile(this->Dir / name, h);
    return this->Dir / name;
  };
  ExpectFailure(nifti("huge.nii", { 32767, 32767, 32767 }, 8), "do not fit");
  ExpectFailure(nifti("negative.nii", { 4, -5, 4 }, 16), "dim[2] = -5 is not a size");
  // Five dimensions whose product is 2^64: it wrapped around to 0 bytes, which fit, and the
  // claim reached VTK's reader.
  ExpectFailure(nifti("wraps.nii", { 16384, 16384, 16384, 16384, 256 }, 8), "do not fit");
  // The same header gzipped: the claim does not fit what 352 compressed bytes can hold.
  WriteGzip(
    this->Dir / "huge.nii.gz", ReadFileBytes(nifti("huge2.nii", { 32767, 32767, 32767 }, 8)));
  ExpectFailure(this->Dir / "huge.nii.gz", "can hold");

  const std::string raw(64, 'x');
  WriteFile(this->Dir / "small.raw", raw);
  auto meta = [&](const char* name, const std::string& fields) {
    WriteFile(this->Dir / name,
      "ObjectType = Image\n" + fields + "ElementType = MET_UCHAR\nElementDataFile = small.raw\n");
    return this->Dir / name;
  };
  ExpectFailure(meta("four.mhd", "NDims = 4\nDimSize = 4 4 2 2\n"), "NDims = 4");
  ExpectFailure(meta("huge.mhd", "NDims = 3\nDimSize = 32767 32767 32767\n"), "do not fit");
  ExpectFailure(meta("negative.mhd", "NDims = 3\nDimSize = 4 -4 4\n"), "not a size");
  ExpectFailure(meta("short.mhd", "NDims = 3\nDimSize = 4 4\n"), "DimSize has");
  ExpectFailure(
    meta("huge-zlib.mhd", "NDims = 3\nDimSize = 32767 32767 32767\nCompressedData = True\n"),
    "compressed");
  // NRRD: sizes that do not fit the data, raw or gzip, and sizes that do not match the
  // dimension.
  WriteFile(this->Dir / "huge.nrrd",
    "NRRD0004\ntype: short\ndimension: 3\nsizes: 32767 32767 32767\nencoding: raw\n\n" + raw);
  ExpectFailure(this->Dir / "huge.nrrd", "do not fit");
  WriteFile(this->Dir / "huge-gzip.nrrd",
    "NRRD0004\ntype: short\ndimension: 3\nsizes: 32767 32767 32767\nencoding: gzip\n\n" + raw);
  ExpectFailure(this->Dir / "huge-gzip.nrrd", "compressed");
  WriteFile(this->Dir / "sizes.nrrd",
    "NRRD0004\ntype: short\ndimension: 3\nsizes: 4 4\nencoding: raw\n\n" + raw);
  ExpectFailure(this->Dir / "sizes.nrrd", "sizes has 2 values");

  // Data that VTK's readers leave partly unwritten (the image then differed between runs): a
  // .mha whose zlib data is garbage, and an ASCII NRRD with too few values.
  WriteFile(this->Dir / "garbage-zlib.mha",
    "ObjectType = Image\nNDims = 3\nDimSize = 4 4 4\nElementType = MET_UCHAR\n"
    "CompressedData = True\nCompressedDataSize = 64\nElementDataFile = LOCAL\n" +
      std::string(64, '\x3c'));
  ExpectFailure(this->Dir / "garbage-zlib.mha", "corrupt compressed data");
  WriteFile(this->Dir / "few.nrrd",
    "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 4 4\nencoding: ascii\n\n1 2 3 4 5\n");
  ExpectFailure(this->Dir / "few.nrrd", "5 of the header's 64 values");

  // A .vti with a String array beside its scalars crashed VTK 9.1's reader.
  WriteFile(this->Dir / "strings.vti",
    "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"0.1\" "
    "byte_order=\"LittleEndian\">\n<ImageData WholeExtent=\"0 1 0 1 0 1\" Origin=\"0 0 0\" "
    "Spacing=\"1 1 1\">\n<Piece Extent=\"0 1 0 1 0 1\">\n<PointData Scalars=\"a\">\n"
    "<DataArray type=\"String\" Name=\"n\" format=\"ascii\">61 0 62 0</DataArray>\n"
    "<DataArray type=\"UInt8\" Name=\"a\" format=\"ascii\">1 2 3 4 5 6 7 8</DataArray>\n"
    "</PointData>\n</Piece>\n</ImageData>\n</VTKFile>\n");
  ExpectFailure(this->Dir / "strings.vti", "String array");

  // What fits is read as before: 4 x 4 x 4 bytes.
  std::string error;
  vtkSmartPointer<vtkImageData> fits =
    slicecast::ReadVolume(meta("fits.mhd", "NDims = 3\nDimSize = 4 4 4\n").string(), error);
  ASSERT_NE(fits, nullptr) << error;
  EXPECT_EQ(fits->GetNumberOfPoints(), 64);
}

// A DICOM folder with one bad slice is an error that names it, before vtkDICOMImageReader
// sees the folder: it crashed on a slice of another size or with lying Rows, and dropped a
// corrupt, empty or truncated slice without a word. A folder that also holds notes, or a
// DICOMDIR-like object without pixels, still reads.
TEST_F(ReadVolume, DICOMFolderWithABadSliceFails)
{
  auto volume = MakeVolume(VTK_SHORT);
  auto other = vtkSmartPointer<vtkImageData>::New();
  other->SetDimensions(Dims[0] + 3, Dims[1], 1);
  other->AllocateScalars(VTK_SHORT, 1);
  other->GetPointData()->GetScalars()->Fill(7);
  auto series = [&](const std::string& folder) {
    const fs::path dir = this->Dir / folder;
    fs::create_directories(dir);
    for (int k = 0; k < Dims[2]; ++k)
      WriteFile(dir / ("IM" + std::to_string(k) + ".dcm"), DICOMSlice(volume, k));
    return dir;
  };
  {
    const fs::path dir = series("cut");
    const std::string bytes = ReadFileBytes(dir / "IM3.dcm");
    WriteFile(dir / "IM3.dcm", bytes.substr(0, bytes.size() - 50));
    ExpectFailure(dir, "IM3.dcm");
  }
  {
    const fs::path dir = series("empty");
    WriteFile(dir / "IM3.dcm", "");
    ExpectFailure(dir, "IM3.dcm");
  }
  {
    const fs::path dir = series("garbage");
    WriteFile(dir / "IM4.dcm", std::string(300, '\x5a'));
    ExpectFailure(dir, "IM4.dcm");
  }
  {
    const fs::path dir = series("size");
    WriteFile(dir / "IM2.dcm", DICOMSlice(other, 0));
    ExpectFailure(dir, "IM2.dcm");
  }
  {
    // Rows that claim more than the pixel data holds.
    const fs::path dir = series("rows");
    std::string bytes = ReadFileBytes(dir / "IM1.dcm");
    const std::string rows = std::string("\x28\x00\x10\x00US\x02\x00", 8);
    const std::size_t at = bytes.find(rows);
    ASSERT_NE(at, std::string::npos);
    bytes[at + 8] = static_cast<char>(0xff);
    WriteFile(dir / "IM1.dcm", bytes);
    ExpectFailure(dir, "IM1.dcm");
  }
  {
    const fs::path dir = series("notes");
    WriteFile(dir / "notes.txt", "the scan of a test volume");
    std::string error;
    vtkSmartPointer<vtkImageData> read = slicecast::ReadVolume(dir.string(), error);
    ASSERT_NE(read, nullptr) << error;
    EXPECT_EQ(read->GetDimensions()[2], Dims[2]);
  }
}

// A folder is read as a DICOM series; one without DICOM files is an error.
TEST_F(ReadVolume, FolderWithoutDICOMFails)
{
  ExpectFailure(this->Dir);
  WriteFile(this->Dir / "notes.txt", "no images here");
  ExpectFailure(this->Dir);
}

// --help text names every extension ReadVolume accepts.
TEST(SupportedVolumeFormats, NamesEveryExtension)
{
  const std::string text = slicecast::SupportedVolumeFormats();
  for (const char* extension :
    { ".nii", ".nii.gz", ".mhd", ".mha", ".vti", ".nrrd", ".nhdr", ".den", ".inv3", "DICOM" })
  {
    EXPECT_NE(text.find(extension), std::string::npos) << extension;
  }
}
