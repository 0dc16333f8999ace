// slicecast: renders volumes with vtkSliceCastVolumeMapper (or, for comparison,
// vtkFixedPointVolumeRayCastMapper) and writes PNG images.
#include "BenchCommand.h"
#include "RenderCommand.h"
#include "VolumeReaders.h"

#include <cstdio>
#include <cstring>
#include <string>

int main(int argc, char* argv[])
{
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h"))
  {
    std::printf("%s\n%s\nFormats: %s\n", slicecast::RenderUsage(), slicecast::BenchUsage(),
      slicecast::SupportedVolumeFormats().c_str());
    return argc < 2 ? 2 : 0;
  }
  if (std::string(argv[1]) == "bench")
  {
    slicecast::BenchOptions options;
    std::string error;
    if (!slicecast::ParseBenchOptions(argc - 2, argv + 2, options, error))
    {
      std::fprintf(stderr, "slicecast bench: %s\n%s\n", error.c_str(), slicecast::BenchUsage());
      return 2;
    }
    return slicecast::RunBench(options);
  }
  if (std::string(argv[1]) != "render")
  {
    std::fprintf(stderr, "slicecast: unknown command '%s' (try --help)\n", argv[1]);
    return 2;
  }
  slicecast::RenderOptions options;
  std::string error;
  if (!slicecast::ParseRenderOptions(argc - 2, argv + 2, options, error))
  {
    std::fprintf(stderr, "slicecast render: %s\n%s\n", error.c_str(), slicecast::RenderUsage());
    return 2;
  }
  return slicecast::RunRender(options);
}
