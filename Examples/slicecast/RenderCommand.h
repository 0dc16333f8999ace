// `slicecast render`: one volume, one or more views, to a PNG, with the time per frame.
#ifndef SliceCast_RenderCommand_h
#define SliceCast_RenderCommand_h

#include "SceneSetup.h"

#include <string>

namespace CLI
{
class App;
}

namespace slicecast
{

struct RenderOptions
{
  std::string Input;
  std::string Output = "slicecast.png";
  int Width = 512;
  int Height = 512;
  double Azimuth = 0.0;
  double Elevation = 0.0;
  double Zoom = 1.0;
  bool Parallel = false;
  bool PresetGiven = false;
  Preset TransferFunction = Preset::MRISkin;
  bool Linear = true;
  MapperKind Mapper = MapperKind::SliceCast;
  int Frames = 1;
  bool NoGL = false;
  bool MidSlices = false;
  bool PreIntegrate = false;
  double SampleDistance = 1.0; // vtkVolumeMapper SampleDistance of either mapper (world units)
  bool Shade = false;
  int Blend = 0;    // vtkVolumeMapper::COMPOSITE_BLEND
  int LeafSize = 8; // vtkSliceCastVolumeMapper's default
  int Threads = 0;  // 0: the mapper's default (one per hardware thread)
};

/// Declares the command's options on `command` (CLI11), each with its help text and its
/// check, writing into `options`.
void AddRenderOptions(CLI::App& command, RenderOptions& options);
/// What no single option can check: an input, and the options that need SliceCast. False
/// with a message in `error`.
bool CheckRenderOptions(const RenderOptions& options, std::string& error);

/// Runs the command; returns the process exit code.
int RunRender(const RenderOptions& options);

} // namespace slicecast

#endif
