#include "RenderCommand.h"

#include "ImageFile.h"
#include "Progress.h"
#include "Statistics.h"
#include "VolumeReaders.h"
#include "vtkSliceCastVolumeMapper.h"

#include <CLI/CLI.hpp>

#include <vtkCamera.h>
#include <vtkDataArray.h>
#include <vtkFixedPointVolumeRayCastMapper.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace slicecast
{
namespace
{

// "WxH" or "N" (N x N), each 1 to 16384.
bool ParseSize(const std::string& text, int& width, int& height)
{
  int w = 0, h = 0;
  char x = 0;
  const int n = std::sscanf(text.c_str(), "%d%c%d", &w, &x, &h);
  if (n == 1)
    h = w;
  else if (n != 3 || (x != 'x' && x != 'X'))
    return false;
  if (w < 1 || h < 1 || w > 16384 || h > 16384)
    return false;
  width = w;
  height = h;
  return true;
}

} // namespace

// An option that takes one of `choices` by name and sets `target` to its value: the help
// lists the names, and so does the error for any other.
template <class T>
CLI::Option* AddChoice(CLI::App& c, const std::string& name, T& target,
  const std::vector<std::pair<std::string, T>>& choices, const std::string& help)
{
  std::vector<std::string> names;
  for (const auto& choice : choices)
    names.push_back(choice.first);
  return c
    .add_option_function<std::string>(
      name,
      [&target, choices](const std::string& v) {
        for (const auto& choice : choices)
          if (choice.first == v)
            target = choice.second;
      },
      help)
    ->check(CLI::IsMember(names));
}

void AddRenderOptions(CLI::App& c, RenderOptions& o)
{
  c.add_option("input", o.Input, "the volume (the formats are listed below)");
  c.add_option("-o,--output", o.Output, "the image to write")->capture_default_str();
  c.add_option_function<std::string>(
     "--size", [&o](const std::string& text) { ParseSize(text, o.Width, o.Height); },
     "image size WxH or N (default 512x512)")
    ->check(CLI::Validator(
      [](std::string& text) {
        int w, h;
        return ParseSize(text, w, h) ? std::string()
                                     : "bad size '" + text + "' (WxH or N, 1 to 16384)";
      },
      "WxH"));
  c.add_option("--azimuth", o.Azimuth, "camera azimuth about the volume, degrees (0: the face)")
    ->capture_default_str();
  c.add_option("--elevation", o.Elevation, "camera elevation, degrees")->capture_default_str();
  c.add_option("--zoom", o.Zoom, "camera zoom")->check(CLI::PositiveNumber)->capture_default_str();
  c.add_flag("--parallel", o.Parallel, "parallel projection (default perspective)");
  std::vector<std::pair<std::string, Preset>> presets;
  for (Preset p : { Preset::MRISkin, Preset::CTSkin, Preset::CTBone, Preset::CTBoneSkin,
         Preset::PhantomBone, Preset::PhantomSkin })
    presets.emplace_back(PresetName(p), p);
  AddChoice(c, "--preset", o.TransferFunction, presets,
    "transfer-function preset (default: by the data's range)")
    ->each([&o](const std::string&) { o.PresetGiven = true; });
  AddChoice<bool>(
    c, "--interpolation", o.Linear, { { "linear", true }, { "nearest", false } }, "default linear");
  AddChoice<MapperKind>(c, "--mapper", o.Mapper,
    { { MapperName(MapperKind::SliceCast), MapperKind::SliceCast },
      { MapperName(MapperKind::FixedPoint), MapperKind::FixedPoint } },
    "default slicecast");
  c.add_option("--frames", o.Frames,
     "render an orbit of N frames (azimuth steps of 360/N); the first frame is written")
    ->check(CLI::Range(1, 100000))
    ->capture_default_str();
  c.add_option("--leaf-size", o.LeafSize, "octree leaf size")
    ->check(CLI::IsMember({ 2, 4, 8 }))
    ->capture_default_str();
  c.add_option("--threads", o.Threads, "rendering threads (default: one per hardware thread)")
    ->check(CLI::Range(1, 256));
  c.add_flag("--no-gl", o.NoGL, "render with no window and no OpenGL (slicecast only)");
  c.add_flag("--mid-slices", o.MidSlices, "also sample halfway between slices (slicecast only)");
  c.add_flag("--pre-integrate", o.PreIntegrate,
    "pre-integrated classification: each sample adds its segment's integral (slicecast only)");
  c.add_option("--sample-distance", o.SampleDistance,
     "step along each ray in world units (either mapper's SampleDistance; 0: one sample per "
     "slice, slicecast only)")
    ->check(CLI::Range(0.0, 1e6))
    ->capture_default_str();
  c.add_flag("--shade", o.Shade, "shade under the renderer's headlight (either mapper)");
  // vtkVolumeMapper's numbers.
  AddChoice<int>(c, "--blend", o.Blend,
    { { "composite", 0 }, { "maximum", 1 }, { "minimum", 2 }, { "additive", 4 }, { "average", 3 } },
    "default composite");
  c.footer("Prints the milliseconds of each frame and their median.\nFormats: " +
    SupportedVolumeFormats());
}

bool CheckRenderOptions(const RenderOptions& o, std::string& error)
{
  if (o.Input.empty())
    error = "no input given";
  else if (o.NoGL && o.Mapper != MapperKind::SliceCast)
    error =
      "--no-gl works with the slicecast mapper only (the fixed-point mapper draws through OpenGL)";
  else if (o.MidSlices && o.Mapper != MapperKind::SliceCast)
    error = "--mid-slices works with the slicecast mapper only";
  else if (o.PreIntegrate && o.Mapper != MapperKind::SliceCast)
    error = "--pre-integrate works with the slicecast mapper only";
  else if (o.SampleDistance < 1e-3 && o.Mapper != MapperKind::SliceCast)
    error = "a --sample-distance below 0.001 works with the slicecast mapper only";
  return error.empty();
}

namespace
{

// Counts the errors that VTK objects report to the output window (every vtkErrorMacro of an
// object without an ErrorEvent observer), and shows them as the output window would.
class CountingOutputWindow : public vtkOutputWindow
{
public:
  static CountingOutputWindow* New();
  vtkTypeMacro(CountingOutputWindow, vtkOutputWindow);
  void DisplayErrorText(const char* text) override
  {
    ++this->Count;
    this->Superclass::DisplayErrorText(text);
  }
  int Count = 0;
};
vtkStandardNewMacro(CountingOutputWindow);

// Installs a CountingOutputWindow for its lifetime.
class ErrorCounter
{
public:
  ErrorCounter()
    : Previous(vtkOutputWindow::GetInstance())
  {
    vtkOutputWindow::SetInstance(this->Window);
  }
  ~ErrorCounter() { vtkOutputWindow::SetInstance(this->Previous); }
  ErrorCounter(const ErrorCounter&) = delete;
  ErrorCounter& operator=(const ErrorCounter&) = delete;
  int Errors() const { return this->Window->Count; }

private:
  vtkSmartPointer<vtkOutputWindow> Previous;
  vtkNew<CountingOutputWindow> Window;
};

// Why VTK 9.1's fixed-point mapper cannot draw `image`, or "" if it can. It draws nothing,
// and reports nothing, for a volume less than 2 points thick on an axis or with a spacing that
// is zero or not finite; it crashes on scalars of more than 4 components. SliceCast says each
// of these as a VTK error, which the tool sees; for the fixed-point mapper the tool must ask.
std::string FixedPointCannotRender(vtkImageData* image)
{
  int dims[3];
  image->GetDimensions(dims);
  const char* axes = "xyz";
  for (int a = 0; a < 3; ++a)
    if (dims[a] < 2)
      return std::string("the volume is ") + std::to_string(dims[a]) + " point" +
        (dims[a] == 1 ? "" : "s") + " thick along " + axes[a] + " (it needs 2 or more)";
  const double* spacing = image->GetSpacing();
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(spacing[a]) || spacing[a] == 0.0)
    {
      char text[64];
      std::snprintf(text, sizeof text, "%g", spacing[a]);
      return std::string("the spacing along ") + axes[a] + " is " + text +
        " (it must be finite and non-zero)";
    }
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars)
    return "the volume has no point scalars";
  if (scalars->GetNumberOfComponents() > 4)
    return "the scalars have " + std::to_string(scalars->GetNumberOfComponents()) +
      " components (it takes 1 to 4)";
  return std::string();
}

} // namespace

int RunRender(const RenderOptions& o)
{
  std::string error;
  if (!CanWriteImageFile(o.Output, error))
  {
    std::fprintf(stderr, "slicecast: cannot write %s: %s\n", o.Output.c_str(), error.c_str());
    return 2;
  }
  ProgressBar loading("loading");
  vtkSmartPointer<vtkImageData> image =
    ReadVolume(o.Input, error, [&](double done) { loading.Update(done, o.Input); });
  loading.Clear();
  if (!image)
  {
    std::fprintf(stderr, "slicecast: cannot read %s: %s\n", o.Input.c_str(), error.c_str());
    return 1;
  }
  const Preset preset = o.PresetGiven ? o.TransferFunction : DefaultPreset(image);
  auto volume = vtkSmartPointer<vtkVolume>::New();
  volume->SetProperty(MakeProperty(preset, o.Linear));
  volume->GetProperty()->SetShade(o.Shade ? 1 : 0);
  vtkSmartPointer<vtkVolumeMapper> mapper = MakeMapper(o.Mapper);
  if (auto* ours = vtkSliceCastVolumeMapper::SafeDownCast(mapper))
  {
    ours->SetLeafSize(o.LeafSize);
    ours->SetNumberOfThreads(o.Threads);
    ours->SetMidSlices(o.MidSlices);
    ours->SetPreIntegration(o.PreIntegrate);
    ours->SetSampleDistance(o.SampleDistance);
  }
  if (auto* fixed = vtkFixedPointVolumeRayCastMapper::SafeDownCast(mapper))
  {
    fixed->SetSampleDistance(o.SampleDistance);
    if (o.Threads > 0)
      fixed->SetNumberOfThreads(o.Threads);
  }
  if (o.Mapper == MapperKind::FixedPoint)
  {
    const std::string why = FixedPointCannotRender(image);
    if (!why.empty())
    {
      std::fprintf(stderr,
        "slicecast: the fixed-point mapper cannot render %s: %s; nothing written\n",
        o.Input.c_str(), why.c_str());
      return 1;
    }
  }
  mapper->SetInputData(image);
  mapper->SetBlendMode(o.Blend);
  volume->SetMapper(mapper);
  int dims[3];
  image->GetDimensions(dims);
  std::printf("%s: %dx%dx%d %s, preset %s%s, mapper %s%s, %dx%d %s\n", o.Input.c_str(), dims[0],
    dims[1], dims[2], image->GetScalarTypeAsString(), PresetName(preset), o.Shade ? " shaded" : "",
    MapperName(o.Mapper), o.NoGL ? " (no GL)" : "", o.Width, o.Height,
    o.Parallel ? "parallel" : "perspective");

  std::vector<double> times;
  std::vector<unsigned char> first;
  int channels = 3;
  vtkSmartPointer<vtkRenderWindow> window;
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  auto output = vtkSmartPointer<vtkImageData>::New();
  if (o.NoGL)
  {
    renderer->AddVolume(volume);
    renderer->SetAspect(double(o.Width) / o.Height, 1.0); // no window to take it from
  }
  else
  {
    window = MakeWindow(volume, o.Width, o.Height, true);
    renderer = window->GetRenderers()->GetFirstRenderer();
  }
  // Any VTK error while rendering (the mapper refusing the volume, the window failing) fails
  // the command: VTK prints it, the exit status is 1 and no image is written.
  const ErrorCounter counter;
  ProgressBar orbit("rendering");
  for (int f = 0; f < o.Frames; ++f)
  {
    orbit.Update(
      double(f) / o.Frames, "frame " + std::to_string(f + 1) + "/" + std::to_string(o.Frames));
    SetupCamera(
      renderer, volume, o.Azimuth + f * 360.0 / o.Frames, o.Elevation, o.Parallel, o.Zoom);
    const auto start = std::chrono::steady_clock::now();
    if (o.NoGL)
    {
      if (!vtkSliceCastVolumeMapper::SafeDownCast(mapper)->RenderImage(
            volume, renderer->GetActiveCamera(), o.Width, o.Height, output))
      {
        orbit.Clear();
        std::fprintf(stderr, "slicecast: rendering failed; nothing written\n");
        return 1;
      }
    }
    else
    {
      window->Render();
    }
    if (counter.Errors() > 0)
    {
      orbit.Clear();
      std::fprintf(stderr, "slicecast: rendering failed; nothing written\n");
      return 1;
    }
    const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    times.push_back(ms);
    orbit.Clear();
    std::printf("frame %d azimuth %.1f: %.2f ms\n", f, o.Azimuth + f * 360.0 / o.Frames, ms);
    std::fflush(stdout);
    if (f == 0)
    {
      if (o.NoGL)
      {
        const auto* p = static_cast<const unsigned char*>(output->GetScalarPointer());
        first.assign(p, p + std::size_t(o.Width) * o.Height * 4);
        channels = 4;
      }
      else
      {
        first = ReadPixels(window);
      }
    }
  }
  std::printf(
    "median %.2f ms per frame over %d frame%s\n", Median(times), o.Frames, o.Frames > 1 ? "s" : "");
  if (auto* ours = vtkSliceCastVolumeMapper::SafeDownCast(mapper))
  {
    std::printf("last frame: %llu nodes visited, %llu skipped as empty, %llu skipped as opaque, "
                "%llu samples, %llu rays terminated\n",
      static_cast<unsigned long long>(ours->GetLastNodesVisited()),
      static_cast<unsigned long long>(ours->GetLastNodesSkippedEmpty()),
      static_cast<unsigned long long>(ours->GetLastNodesSkippedOpaque()),
      static_cast<unsigned long long>(ours->GetLastSampleCount()),
      static_cast<unsigned long long>(ours->GetLastPixelsTerminated()));
    std::printf("counters: %s\n", ours->GetLastCounterSummary().c_str());
  }
  if (!WriteImageFile(o.Output, first.data(), o.Width, o.Height, channels, error))
  {
    std::fprintf(stderr, "slicecast: cannot write %s: %s\n", o.Output.c_str(), error.c_str());
    return 1;
  }
  std::printf("wrote %s\n", o.Output.c_str());
  return 0;
}

} // namespace slicecast
