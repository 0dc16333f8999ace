// slicecast: renders volumes with vtkSliceCastVolumeMapper (or, for comparison,
// vtkFixedPointVolumeRayCastMapper) and writes PNG images; benchmarks it against its peers.
#include "BenchCommand.h"
#include "ConvertCommand.h"
#include "RenderCommand.h"
#include "VolumeReaders.h"

#include <CLI/CLI.hpp>

#include <csignal>
#include <cstdio>
#include <new>
#include <string>

int main(int argc, char* argv[])
{
  // The commands and their options (RenderCommand, BenchCommand): their --help texts and
  // their error messages come from the same declarations.
  CLI::App app("slicecast: renders volumes with vtkSliceCastVolumeMapper (or "
               "vtkFixedPointVolumeRayCastMapper) to images, and benchmarks it",
    "slicecast");
  app.footer("Formats: " + slicecast::SupportedVolumeFormats());
  app.require_subcommand(1);
  slicecast::RenderOptions render;
  CLI::App* renderCommand =
    app.add_subcommand("render", "render one volume, one or more views, to an image");
  slicecast::AddRenderOptions(*renderCommand, render);
  slicecast::BenchOptions bench;
  CLI::App* benchCommand =
    app.add_subcommand("bench", "the paper's Table 1, side by side with every peer");
  slicecast::AddBenchOptions(*benchCommand, bench);
  slicecast::ConvertOptions convert;
  CLI::App* convertCommand =
    app.add_subcommand("convert", "one volume to VTK's XML image data (.vti), for ParaView");
  slicecast::AddConvertOptions(*convertCommand, convert);
  if (argc < 2)
  {
    std::printf("%s", app.help().c_str());
    return 2;
  }
  try
  {
    app.parse(argc, argv);
  }
  catch (const CLI::CallForHelp& help)
  {
    return app.exit(help);
  }
  catch (const CLI::ParseError& e)
  {
    const CLI::App* command = &app;
    for (const CLI::App* sub : { renderCommand, benchCommand, convertCommand })
    {
      command = sub->parsed() ? sub : command;
    }
    const std::string name = command == &app ? "slicecast" : "slicecast " + command->get_name();
    std::fprintf(stderr, "%s: %s (try %s --help)\n", name.c_str(), e.what(), name.c_str());
    return 2;
  }
  // A write past a file-size limit (ulimit -f) fails with EFBIG instead of killing us, so
  // that the image writer can say so and leave no truncated file.
  std::signal(SIGXFSZ, SIG_IGN);
  try
  {
    if (benchCommand->parsed())
    {
      return slicecast::RunBench(bench);
    }
    if (convertCommand->parsed())
    {
      return slicecast::RunConvert(convert);
    }
    std::string error;
    if (!slicecast::CheckRenderOptions(render, error))
    {
      std::fprintf(stderr, "slicecast render: %s (try slicecast render --help)\n", error.c_str());
      return 2;
    }
    return slicecast::RunRender(render);
  }
  catch (const std::bad_alloc&)
  {
    std::fprintf(stderr, "slicecast: out of memory\n");
    return 1;
  }
}
