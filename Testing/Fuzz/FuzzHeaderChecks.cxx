// libFuzzer target for the checks in front of VTK's readers (Examples/IO/PayloadCheck.cxx):
// the first byte of the input picks the format ('m' MetaImage, 'n' NIfTI, 'r' NRRD, 'v' VTK
// XML, 'd' a DICOM slice in a folder of its own, else all five), the rest is written to a file of
// that extension, and each check must return an answer (with a reason of one line when it refuses),
// never crash or hang. VTK's readers themselves are not run.
#include "VolumeReadersPrivate.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace
{

std::string Scratch()
{
  return std::string(access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp") + "/slicecast-fuzz-" +
    std::to_string(getpid());
}

std::string Write(const std::string& name, const std::uint8_t* data, std::size_t size)
{
  const std::string path = Scratch() + name;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f)
    std::abort();
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  return path;
}

void Expect(bool ok, const std::string& error)
{
  if (!ok && (error.empty() || error.find('\n') != std::string::npos))
    std::abort();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const char kind = size > 0 ? static_cast<char>(data[0]) : '?';
  const std::uint8_t* body = size > 0 ? data + 1 : data;
  const std::size_t length = size > 0 ? size - 1 : 0;
  std::string error;
  const bool any = kind != 'm' && kind != 'n' && kind != 'r' && kind != 'v' && kind != 'd';
  if (kind == 'm' || any)
  {
    const std::string path = Write(".mhd", body, length);
    error.clear();
    Expect(slicecast::MetaImageHeaderIsSupported(path, error), error);
    error.clear();
    Expect(slicecast::MetaImagePayloadIsComplete(path, length, error), error);
  }
  if (kind == 'n' || any)
  {
    const std::string path = Write(".nii", body, length);
    error.clear();
    Expect(slicecast::NiftiHeaderIsSupported(path, error), error);
  }
  if (kind == 'r' || any)
  {
    const std::string path = Write(".nrrd", body, length);
    error.clear();
    Expect(slicecast::NrrdHeaderIsSupported(path, error), error);
    error.clear();
    Expect(slicecast::NrrdPayloadIsComplete(path, length, error), error);
  }
  if (kind == 'v' || any)
  {
    const std::string path = Write(".vti", body, length);
    error.clear();
    Expect(slicecast::VTIHeaderIsSupported(path, error), error);
  }
  if (kind == 'd' || any)
  {
    static const bool made = mkdir((Scratch() + "-dicom").c_str(), 0700) == 0 || errno == EEXIST;
    if (!made)
      std::abort();
    Write("-dicom/IM0.dcm", body, length);
    error.clear();
    Expect(slicecast::DICOMFolderIsConsistent(Scratch() + "-dicom", error), error);
  }
  return 0;
}
