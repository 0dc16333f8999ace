#include "RenderCommand.h"

#include "ImageFile.h"
#include "Progress.h"
#include "VolumeReaders.h"
#include "vtkSliceCastVolumeMapper.h"

#include <vtkCamera.h>
#include <vtkFixedPointVolumeRayCastMapper.h>
#include <vtkImageData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

namespace slicecast
{
namespace
{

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

bool ParseNumber(const std::string& text, double& value)
{
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end && *end == '\0' && !text.empty();
}

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

} // namespace

const char* RenderUsage()
{
  return "usage: slicecast render INPUT -o OUT.png [options]\n"
         "  --size WxH | N           image size (default 512x512)\n"
         "  --azimuth DEG            camera azimuth about the volume (default 0: the face)\n"
         "  --elevation DEG          camera elevation (default 0)\n"
         "  --zoom Z                 camera zoom (default 1)\n"
         "  --parallel               parallel projection (default perspective)\n"
         "  --preset NAME            mri-skin | ct-skin | ct-bone (default: by data range)\n"
         "  --interpolation KIND     linear | nearest (default linear)\n"
         "  --mapper NAME            slicecast | fixedpoint (default slicecast)\n"
         "  --frames N               render an orbit of N frames (azimuth steps of 360/N);\n"
         "                           the first frame is written\n"
         "  --leaf-size N            octree leaf size 2, 4 or 8 (default 8)\n"
         "  --threads N              rendering threads (default: one per hardware thread)\n"
         "  --no-gl                  render with no window and no OpenGL (slicecast only)\n"
         "  --mid-slices             also sample halfway between slices (slicecast only)\n"
         "  --shade                  shade under the renderer's headlight (either mapper)\n"
         "  --blend MODE             composite | maximum | minimum | additive | average\n"
         "                           (default composite)\n"
         "Prints the milliseconds of each frame and their median.";
}

bool ParseRenderOptions(int argc, char* argv[], RenderOptions& o, std::string& error)
{
  for (int i = 0; i < argc; ++i)
  {
    const std::string arg = argv[i];
    auto value = [&](std::string& out) {
      if (i + 1 >= argc)
      {
        error = "missing value after " + arg;
        return false;
      }
      out = argv[++i];
      return true;
    };
    std::string v;
    double number = 0.0;
    if (arg == "-o" || arg == "--output")
    {
      if (!value(o.Output))
        return false;
    }
    else if (arg == "--size")
    {
      if (!value(v))
        return false;
      if (!ParseSize(v, o.Width, o.Height))
      {
        error = "bad size '" + v + "' (WxH or N, 1 to 16384)";
        return false;
      }
    }
    else if (arg == "--azimuth" || arg == "--elevation" || arg == "--zoom")
    {
      if (!value(v))
        return false;
      if (!ParseNumber(v, number) || (arg == "--zoom" && !(number > 0.0)))
      {
        error = "bad number '" + v + "' for " + arg;
        return false;
      }
      (arg == "--azimuth" ? o.Azimuth : arg == "--elevation" ? o.Elevation : o.Zoom) = number;
    }
    else if (arg == "--parallel")
      o.Parallel = true;
    else if (arg == "--no-gl")
      o.NoGL = true;
    else if (arg == "--mid-slices")
      o.MidSlices = true;
    else if (arg == "--shade")
      o.Shade = true;
    else if (arg == "--blend")
    {
      if (!value(v))
        return false;
      const char* modes[] = { "composite", "maximum", "minimum", "average", "additive" };
      o.Blend = -1;
      for (int m = 0; m < 5; ++m)
        if (v == modes[m])
          o.Blend = m; // vtkVolumeMapper's numbers, in this order
      if (o.Blend < 0)
      {
        error = "unknown blend mode '" + v + "'";
        return false;
      }
    }
    else if (arg == "--preset")
    {
      if (!value(v))
        return false;
      if (!ParsePreset(v, o.TransferFunction))
      {
        error = "unknown preset '" + v + "'";
        return false;
      }
      o.PresetGiven = true;
    }
    else if (arg == "--interpolation")
    {
      if (!value(v))
        return false;
      if (v != "linear" && v != "nearest")
      {
        error = "interpolation must be linear or nearest";
        return false;
      }
      o.Linear = v == "linear";
    }
    else if (arg == "--mapper")
    {
      if (!value(v))
        return false;
      if (!ParseMapper(v, o.Mapper))
      {
        error = "unknown mapper '" + v + "'";
        return false;
      }
    }
    else if (arg == "--frames" || arg == "--leaf-size" || arg == "--threads")
    {
      if (!value(v))
        return false;
      const int n = std::atoi(v.c_str());
      const bool ok = arg == "--frames" ? n >= 1 && n <= 100000
                                        : (arg == "--threads" ? n >= 1 && n <= 256 : n == 2 || n == 4 || n == 8);
      if (!ok)
      {
        error = "bad value '" + v + "' for " + arg;
        return false;
      }
      (arg == "--frames" ? o.Frames : (arg == "--threads" ? o.Threads : o.LeafSize)) = n;
    }
    else if (!arg.empty() && arg[0] == '-')
    {
      error = "unknown option " + arg;
      return false;
    }
    else if (o.Input.empty())
      o.Input = arg;
    else
    {
      error = "more than one input: " + arg;
      return false;
    }
  }
  if (o.Input.empty())
  {
    error = "no input given";
    return false;
  }
  if (o.NoGL && o.Mapper != MapperKind::SliceCast)
  {
    error = "--no-gl works with the slicecast mapper only (the fixed-point mapper draws through OpenGL)";
    return false;
  }
  if (o.MidSlices && o.Mapper != MapperKind::SliceCast)
  {
    error = "--mid-slices works with the slicecast mapper only";
    return false;
  }
  return true;
}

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
  }
  if (auto* fixed = vtkFixedPointVolumeRayCastMapper::SafeDownCast(mapper); fixed && o.Threads > 0)
    fixed->SetNumberOfThreads(o.Threads);
  mapper->SetInputData(image);
  mapper->SetBlendMode(o.Blend);
  volume->SetMapper(mapper);
  int dims[3];
  image->GetDimensions(dims);
  std::printf("%s: %dx%dx%d %s, preset %s%s, mapper %s%s, %dx%d %s\n", o.Input.c_str(), dims[0],
    dims[1], dims[2], image->GetScalarTypeAsString(), PresetName(preset), o.Shade ? " shaded" : "",
    MapperName(o.Mapper), o.NoGL ? " (no GL)" : "", o.Width, o.Height, o.Parallel ? "parallel" : "perspective");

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
  ProgressBar orbit("rendering");
  for (int f = 0; f < o.Frames; ++f)
  {
    orbit.Update(double(f) / o.Frames, "frame " + std::to_string(f + 1) + "/" + std::to_string(o.Frames));
    SetupCamera(renderer, volume, o.Azimuth + f * 360.0 / o.Frames, o.Elevation, o.Parallel, o.Zoom);
    const auto start = std::chrono::steady_clock::now();
    if (o.NoGL)
    {
      if (!vtkSliceCastVolumeMapper::SafeDownCast(mapper)->RenderImage(
            volume, renderer->GetActiveCamera(), o.Width, o.Height, output))
      {
        std::fprintf(stderr, "slicecast: rendering failed\n");
        return 1;
      }
    }
    else
    {
      window->Render();
    }
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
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
  std::printf("median %.2f ms per frame over %d frame%s\n", Median(times), o.Frames, o.Frames > 1 ? "s" : "");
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
