// slicecast-view: looks at a volume with vtkSliceCastVolumeMapper in an interactive window.
// Dragging renders at the interactive update rate: AutoAdjustSampleDistances lowers the image
// resolution frame by frame (by at most a factor of 1.5 a frame) to meet the frame time, and
// InteractiveSampleDistance samples every second slice; when the mouse is released, the
// still frame is back at full quality. With --frames N it opens no interactor: it renders N
// interactive frames offscreen, turning the camera a little each time, then one still frame,
// prints the image sample distance and slice stride of each, and checks that the still frame
// is at full quality (the smoke test of the example).
#include "SceneSetup.h"
#include "VolumeReaders.h"
#include "vtkSliceCastVolumeMapper.h"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>
#include <vtkVolume.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace
{

const char* Usage()
{
  return "usage: slicecast-view INPUT [options]\n"
         "  --size WxH        window size (default 512x512)\n"
         "  --preset NAME     mri-skin | ct-skin | ct-bone (default: by data range)\n"
         "  --rate FPS        interactive update rate, frames a second (default 15)\n"
         "  --max-distance D  largest image sample distance while interacting (default 4)\n"
         "  --threads N       rendering threads (default: one per hardware thread)\n"
         "  --frames N        no interactor: N interactive frames offscreen, then a still one,\n"
         "                    printing the image sample distance of each\n"
         "Drag with the left button to rotate, the right to zoom, the middle to pan; q quits.";
}

struct Options
{
  std::string Input;
  int Width = 512, Height = 512;
  slicecast::Preset TransferFunction = slicecast::Preset::MRISkin;
  bool PresetGiven = false;
  double Rate = 15.0;
  double MaxDistance = 4.0;
  int Threads = 0;
  int Frames = 0;
};

bool Parse(int argc, char* argv[], Options& o, std::string& error)
{
  auto fail = [&](const std::string& why) {
    error = why;
    return false;
  };
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    const bool hasValue = i + 1 < argc;
    const std::string v = hasValue ? argv[i + 1] : "";
    char* end = nullptr;
    if (arg == "--size" && hasValue)
    {
      char x = 0;
      if (std::sscanf(v.c_str(), "%d%c%d", &o.Width, &x, &o.Height) != 3 || x != 'x' || o.Width < 1 || o.Height < 1)
        return fail("bad size '" + v + "' (WxH)");
      ++i;
    }
    else if (arg == "--preset" && hasValue)
    {
      if (!slicecast::ParsePreset(v, o.TransferFunction))
        return fail("unknown preset '" + v + "'");
      o.PresetGiven = true;
      ++i;
    }
    else if ((arg == "--rate" || arg == "--max-distance") && hasValue)
    {
      const double d = std::strtod(v.c_str(), &end);
      if (!end || *end || !(d > 0.0))
        return fail("bad number '" + v + "' for " + arg);
      (arg == "--rate" ? o.Rate : o.MaxDistance) = d;
      ++i;
    }
    else if ((arg == "--threads" || arg == "--frames") && hasValue)
    {
      const long n = std::strtol(v.c_str(), &end, 10);
      if (!end || *end || n < 1 || n > 100000)
        return fail("bad count '" + v + "' for " + arg);
      (arg == "--threads" ? o.Threads : o.Frames) = static_cast<int>(n);
      ++i;
    }
    else if (!arg.empty() && arg[0] == '-')
      return fail("unknown option or missing value: " + arg);
    else if (o.Input.empty())
      o.Input = arg;
    else
      return fail("more than one input: " + arg);
  }
  if (o.Input.empty())
    return fail("no input given");
  return true;
}

// The smoke mode: N interactive frames (the camera turning 3 degrees a frame), then a still one.
int RunFrames(vtkRenderWindow* window, vtkRenderer* renderer, vtkSliceCastVolumeMapper* mapper, const Options& o,
  double stillRate)
{
  double first = 0.0, last = 0.0;
  bool smooth = true;
  window->SetDesiredUpdateRate(o.Rate);
  for (int f = 0; f < o.Frames; ++f)
  {
    renderer->GetActiveCamera()->Azimuth(3.0);
    const auto start = std::chrono::steady_clock::now();
    window->Render();
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const double distance = mapper->GetLastImageSampleDistance();
    std::printf("interactive frame %d: image sample distance %.2f, slice stride %d, %.1f ms\n", f, distance,
      mapper->GetLastSliceStride(), ms);
    smooth = smooth && (f == 0 || (distance <= last * 1.5 + 1e-9 && distance >= last / 1.5 - 1e-9));
    first = f == 0 ? distance : first;
    last = distance;
  }
  window->SetDesiredUpdateRate(stillRate);
  const auto start = std::chrono::steady_clock::now();
  window->Render();
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  const double still = mapper->GetLastImageSampleDistance();
  const int stride = mapper->GetLastSliceStride();
  std::printf("still frame: image sample distance %.2f, slice stride %d, %.1f ms\n", still, stride, ms);
  const bool full = still == mapper->GetImageSampleDistance() && stride == 1;
  std::printf("interactive frames from %.2f to %.2f, %s; still frame at full quality: %s\n", first, last,
    smooth ? "smoothly" : "in jumps", full ? "yes" : "no");
  return smooth && full ? 0 : 1;
}

} // namespace

int main(int argc, char* argv[])
{
  Options o;
  std::string error;
  if (argc > 1 && (std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help"))
  {
    std::printf("%s\nFormats: %s\n", Usage(), slicecast::SupportedVolumeFormats().c_str());
    return 0;
  }
  if (!Parse(argc, argv, o, error))
  {
    std::fprintf(stderr, "slicecast-view: %s\n%s\n", error.c_str(), Usage());
    return 2;
  }
  vtkSmartPointer<vtkImageData> image = slicecast::ReadVolume(o.Input, error);
  if (!image)
  {
    std::fprintf(stderr, "slicecast-view: cannot read %s: %s\n", o.Input.c_str(), error.c_str());
    return 1;
  }

  // The scene: the volume with a preset, the mapper's level of detail at its defaults
  // (AutoAdjustSampleDistances on, InteractiveSampleDistance 2) but for the coarsest image.
  auto mapper = vtkSmartPointer<vtkSliceCastVolumeMapper>::New();
  mapper->SetInputData(image);
  mapper->SetNumberOfThreads(o.Threads);
  mapper->SetMaximumImageSampleDistance(o.MaxDistance);
  auto volume = vtkSmartPointer<vtkVolume>::New();
  volume->SetMapper(mapper);
  volume->SetProperty(
    slicecast::MakeProperty(o.PresetGiven ? o.TransferFunction : slicecast::DefaultPreset(image), true));
  vtkSmartPointer<vtkRenderWindow> window = slicecast::MakeWindow(volume, o.Width, o.Height, o.Frames > 0);
  window->SetWindowName("slicecast-view");
  vtkRenderer* renderer = window->GetRenderers()->GetFirstRenderer();
  slicecast::SetupCamera(renderer, volume, 30.0, 15.0, false);
  const double stillRate = 0.001;

  if (o.Frames > 0)
    return RunFrames(window, renderer, mapper, o, stillRate);

  // The interactor sets the window's desired update rate to the interactive rate while a
  // button is down and back to the still rate (and renders once more) when it is released.
  auto interactor = vtkSmartPointer<vtkRenderWindowInteractor>::New();
  interactor->SetRenderWindow(window);
  interactor->SetInteractorStyle(vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New());
  interactor->SetDesiredUpdateRate(o.Rate);
  interactor->SetStillUpdateRate(stillRate);
  window->SetDesiredUpdateRate(stillRate);
  interactor->Initialize();
  window->Render();
  interactor->Start();
  return 0;
}
