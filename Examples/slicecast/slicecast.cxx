// slicecast: renders volumes with vtkSliceCastVolumeMapper (or, for comparison,
// vtkFixedPointVolumeRayCastMapper) and writes PNG images.
#include "RenderCommand.h"
#include "VolumeReaders.h"

#include <cstdio>
#include <cstring>
#include <string>

int main(int argc, char* argv[])
{
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h"))
  {
    std::printf("%s\nFormats: %s\n", slicecast::RenderUsage(), slicecast::SupportedVolumeFormats().c_str());
    return argc < 2 ? 2 : 0;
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
