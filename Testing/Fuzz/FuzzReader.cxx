// libFuzzer target for one of the readers of our own (FUZZ_EXTENSION: ".den" or ".inv3"):
// the input is written to a file of that extension and read with slicecast::ReadVolume,
// which must return a volume or an error of one line, never crash, hang or leak.
#include "VolumeReaders.h"

#include <vtkImageData.h>
#include <vtkObject.h>

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace
{

// One scratch file per process, in memory where the system has /dev/shm.
const std::string& ScratchPath()
{
  static const std::string path = std::string(access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp") +
    "/slicecast-fuzz-" + std::to_string(getpid()) + FUZZ_EXTENSION;
  return path;
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  vtkObject::GlobalWarningDisplayOff(); // VTK's readers' messages would flood the log
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string& path = ScratchPath();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f)
    std::abort();
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  std::string error;
  vtkSmartPointer<vtkImageData> volume = slicecast::ReadVolume(path, error);
  if (!volume && (error.empty() || error.find('\n') != std::string::npos))
    std::abort(); // a failure must say why, in one line
  if (volume && volume->GetNumberOfPoints() < 1)
    std::abort();
  return 0;
}
