#include "BenchCommand.h"

#include "BenchReport.h"
#include "BenchScale.h"
#include "ImageFile.h"
#include "ImageOrderRenderer.h"
#include "ImageQuality.h"
#include "Progress.h"
#include "Renderer.h"
#include "SceneSetup.h"
#include "Statistics.h"
#include "VolPackRenderer.h"
#include "VolumeReaders.h"
#include "vtkSliceCastEngineAccess.h"
#include "vtkSliceCastVolumeMapper.h"

#include <CLI/CLI.hpp>

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkDataArray.h>
#include <vtkFixedPointVolumeRayCastMapper.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <memory>

namespace slicecast
{
namespace
{

struct BenchCase
{
  std::string Name, Data, Description;
  Preset TransferFunction;
  std::vector<std::array<int, 2>> Sizes; // empty: the options' square sizes
  double Elevation = 15.0;               // of the orbit, degrees
  bool OnlyNamed = false;                // run only where --cases names it
};

std::vector<BenchCase> AllCases(const BenchOptions& o)
{
  const std::string colin = "/usr/share/mricron/templates/ch2.nii.gz";
  const std::string colinBrain = "/usr/share/mricron/templates/ch2better.nii.gz";
  const std::string brain = "/usr/share/doc/libvolpack1-dev/examples/brainsmall.den";
  const std::string ct = "/usr/share/doc/invesalius-examples/examples/Cranium.inv3";
  const std::vector<std::array<int, 2>> vh = { { 200 / o.PhantomShrink * o.PhantomShrink, 680 } };
  return {
    { "BB", colin, "MRI head, skin (Colin27)", Preset::MRISkin, {} },
    { "BB-small", brain, "MRI head, skin (VolPack brainsmall)", Preset::MRISkin, {} },
    { "BH", ct, "CT head, skin", Preset::CTSkin, {} },
    { "BONESKIN", ct, "CT head, opaque bone under translucent skin", Preset::CTBoneSkin, {} },
    { "ENGINE", ct, "CT head, bone alone (dense, opaque)", Preset::CTBone, {} },
    { "VHBONE", "phantom", "Visible-Human-sized phantom, bone", Preset::PhantomBone, vh },
    { "VHSKIN", "phantom", "Visible-Human-sized phantom, skin", Preset::PhantomSkin, vh },
    // What samples taken only on slices miss (issue 13): steep ramps, one-voxel structures,
    // gradient opacity, views oblique in two axes.
    { "STEEP", colin, "MRI head, a ramp over 2 % of the range", Preset::MRISteep, {}, 35.0 },
    { "CTSTEEP", ct, "CT head (16-bit), bone by a ramp over 2 %", Preset::CTBoneSteep, {}, 35.0 },
    { "PLATES", "plates", "one-voxel plates and a shell, translucent", Preset::Plates, {}, 35.0 },
    { "GOPLATES", "plates", "the plates shaded, gradient opacity", Preset::PlatesGradient, {},
      35.0 },
    // The scale table's CT volume, whose slices lie under 0.6 of the default SampleDistance
    // along the central rays (HalfwaySamples); named only, so that the default run, and the
    // committed tables, stay as they were.
    { "CTFINE", "ct-sized", "CT head resampled to 512x512x432 (0.48 mm), skin", Preset::CTSkin, {},
      15.0, true },
    // The same subject's brain at 0.5 mm, as mricron-data ships it: a second volume of fine
    // slices, not resampled by us, for the same question. Named only, like CTFINE.
    { "MRIFINE", colinBrain, "MRI brain at 0.5 mm (Colin27 ch2better), the cortex", Preset::MRISkin,
      {}, 15.0, true },
    { "MRIFINESTEEP", colinBrain, "the 0.5 mm brain, a ramp over 2 % of the range",
      Preset::MRISteep, {}, 35.0, true },
  };
}

std::vector<unsigned char> ToRGB(const RGBAImage& image)
{
  std::vector<unsigned char> rgba, rgb;
  image.ToBytes(rgba);
  rgb.resize(rgba.size() / 4 * 3);
  for (std::size_t i = 0; i < rgba.size() / 4; ++i)
    for (int c = 0; c < 3; ++c)
      rgb[i * 3 + c] = rgba[i * 4 + c];
  return rgb;
}

void RowMajor(vtkMatrix4x4* m, double out[16])
{
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      out[r * 4 + c] = m->GetElement(r, c);
}

// The scene on VolPack's terms: scalars mapped linearly onto 8 bits over the data range,
// the property's functions sampled at the 256 values.
struct EightBitVolume
{
  std::vector<unsigned char> Bytes;
  VolPackScene Scene;
};

EightBitVolume ToEightBits(vtkImageData* image, vtkVolumeProperty* property)
{
  EightBitVolume v;
  vtkDataArray* s = image->GetPointData()->GetScalars();
  double range[2];
  s->GetRange(range);
  const double scale = range[1] > range[0] ? 255.0 / (range[1] - range[0]) : 0.0;
  v.Bytes.resize(s->GetNumberOfTuples());
  for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i)
    v.Bytes[i] = static_cast<unsigned char>(
      std::lround(std::clamp((s->GetTuple1(i) - range[0]) * scale, 0.0, 255.0)));
  v.Scene.Scalars = v.Bytes.data();
  image->GetDimensions(v.Scene.Dims);
  image->GetSpacing(v.Scene.Spacing);
  for (int i = 0; i < 256; ++i)
  {
    const double value = range[0] + i * (range[1] - range[0]) / 255.0;
    v.Scene.Opacity[i] = static_cast<float>(property->GetScalarOpacity()->GetValue(value));
    double rgb[3];
    property->GetRGBTransferFunction()->GetColor(value, rgb);
    for (int c = 0; c < 3; ++c)
      v.Scene.Color[i][c] = static_cast<float>(rgb[c]);
  }
  return v;
}

// RGB bytes, rows bottom to top, to an image file; a failure is reported, not fatal.
void WriteRGB(const std::string& path, const std::vector<unsigned char>& rgb, int w, int h)
{
  std::string error;
  if (!WriteImageFile(path, rgb.data(), w, h, 3, error))
    std::fprintf(stderr, "slicecast bench: cannot write %s: %s\n", path.c_str(), error.c_str());
}

const std::vector<std::string> AllRenderers = { "slicecast", "slicecast-nogl", "slicecast-slices",
  "slicecast-pi-slices", "slicecast-pi", "slicecast-mid", "slicecast-sd0.5", "slicecast-sd0.25",
  "slicecast-sd3", "slicecast-sd4", "fixedpoint", "octree3d", "volpack-dynamic",
  "volpack-classified" };

// The SampleDistance of a RenderImage renderer's name ("slicecast-sd0.5"); 0 for the others.
double NamedSampleDistance(const std::string& name)
{
  const std::string prefix = "slicecast-sd";
  return name.rfind(prefix, 0) == 0 ? std::stod(name.substr(prefix.size())) : 0.0;
}

// Whether the engine's fine reference (RenderReference, unshaded) can stand for the case's
// property; shaded cases and gradient opacity are compared with the fixed-point mapper's ray
// image at SampleDistance 0.1 instead (FixedPointRayImage).
bool EngineReferenceFits(vtkVolumeProperty* property)
{
  return !property->GetShade() && !vtkSliceCastEngineAccess::UsesGradientOpacity(property);
}

// A case's data and every renderer of it, set up once per case.
struct CaseSetup
{
  std::string VolumeText; // "WxHxD type"
  vtkSmartPointer<vtkImageData> Image;
  vtkSmartPointer<vtkVolume> Volume;
  vtkSmartPointer<vtkSliceCastVolumeMapper> Ours;
  vtkSmartPointer<vtkVolumeMapper> FixedMapper;
  vtkFixedPointVolumeRayCastMapper* Fixed = nullptr;
  EightBitVolume Eight;
  VolPackRenderer VolPack;
  bool VolPackReady = false;
  // One window per case, resized for each image size: the fixed-point mapper does not
  // survive being moved to a new window's context.
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkRenderer* Renderer = nullptr;
};

bool IsVolPack(const std::string& renderer)
{
  return renderer.rfind("volpack", 0) == 0;
}

// Whether `renderers` holds a VolPack renderer that the run will time (parallel views only).
bool TimesVolPack(const BenchOptions& o, const std::vector<std::string>& renderers)
{
  return !o.Perspective && std::any_of(renderers.begin(), renderers.end(), IsVolPack);
}

// Reads the case's data and sets `renderers` up (VolPack only where TimesVolPack: its
// classification and octree of a large volume took a third of a run without it); false, with
// a message, when the data cannot be read.
bool LoadCase(const BenchCase& bc, const BenchOptions& o, const std::vector<std::string>& renderers,
  int width, int height, CaseSetup& c)
{
  std::string error;
  ProgressBar loading("loading " + bc.Name);
  if (bc.Data == "phantom")
    c.Image = MakePhantom(o.PhantomShrink);
  else if (bc.Data == "plates")
    c.Image = MakePlates();
  else if (bc.Data == "ct-sized")
    c.Image = CTSized(o.PhantomShrink, error);
  else
    c.Image = ReadVolume(bc.Data, error, [&](double done) { loading.Update(done, bc.Data); });
  loading.Clear();
  if (!c.Image)
  {
    std::fprintf(
      stderr, "bench: %s: cannot read %s: %s\n", bc.Name.c_str(), bc.Data.c_str(), error.c_str());
    return false;
  }
  int dims[3];
  c.Image->GetDimensions(dims);
  c.VolumeText = std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" +
    std::to_string(dims[2]) + " " + c.Image->GetScalarTypeAsString();
  std::printf("== %s: %s, %s, preset %s\n", bc.Name.c_str(), bc.Description.c_str(),
    c.VolumeText.c_str(), PresetName(bc.TransferFunction));
  std::fflush(stdout);

  c.Volume = vtkSmartPointer<vtkVolume>::New();
  c.Volume->SetProperty(MakeProperty(bc.TransferFunction, true));
  c.Ours = vtkSmartPointer<vtkSliceCastVolumeMapper>::New();
  c.Ours->SetInputData(c.Image);
  c.FixedMapper = MakeMapper(MapperKind::FixedPoint);
  c.Fixed = vtkFixedPointVolumeRayCastMapper::SafeDownCast(c.FixedMapper);
  c.Fixed->SetInputData(c.Image);
  c.Volume->SetMapper(c.Ours);
  if (TimesVolPack(o, renderers))
  {
    c.Eight = ToEightBits(c.Image, c.Volume->GetProperty());
    c.VolPackReady = c.VolPack.SetScene(c.Eight.Scene, &error);
    if (!c.VolPackReady)
      std::fprintf(stderr, "bench: VolPack: %s\n", error.c_str());
  }
  c.Window = MakeWindow(c.Volume, width, height, true);
  c.Renderer = c.Window->GetRenderers()->GetFirstRenderer();
  return true;
}

// One image size of a case: its orbit and the engine's scene, with the reference images of
// its first views.
struct SizeSetup
{
  int Width = 0, Height = 0;
  std::string Text; // "WxH"
  const VolumeScene* Scene = nullptr;
  std::vector<std::vector<unsigned char>> References; // RGB
};

// The orbit's projection, as the tables and bench.jsonl name it.
const char* Projection(const BenchOptions& o)
{
  return o.Perspective ? "perspective" : "parallel";
}

// The renderer's camera for view `view` of the orbit.
vtkCamera* OrbitCamera(const CaseSetup& c, const BenchCase& bc, const BenchOptions& o, int view)
{
  SetupCamera(c.Renderer, c.Volume, view * 360.0 / o.Views, bc.Elevation, !o.Perspective);
  return c.Renderer->GetActiveCamera();
}

void RenderReferences(
  const CaseSetup& c, const BenchCase& bc, const BenchOptions& o, SizeSetup& size)
{
  const bool engine = EngineReferenceFits(c.Volume->GetProperty());
  for (int view = 0; view < std::min(o.ReferenceViews, o.Views); ++view)
  {
    vtkCamera* cam = OrbitCamera(c, bc, o, view);
    const auto start = std::chrono::steady_clock::now();
    double check = std::nan("");
    if (engine)
    {
      const Camera camera = vtkSliceCastEngineAccess::ToEngineCamera(
        cam, size.Width, size.Height, double(size.Width) / size.Height);
      RGBAImage reference;
      RenderReference(*size.Scene, camera, reference, 0.1, 0);
      size.References.push_back(ToRGB(reference));
    }
    else
    {
      const float sd = c.Fixed->GetSampleDistance();
      c.Volume->SetMapper(c.Fixed);
      c.Fixed->SetSampleDistance(0.1f);
      c.Window->Render();
      // The image its rays computed, texel on pixel, not the window's copy of it, which
      // VTK's display helper squeezes by a texel and filters (AsDisplayed): the renderers
      // are compared with what is rendered, as SliceCast draws its image texel on pixel.
      std::array<int, 4> region;
      std::vector<unsigned char> rays =
        FixedPointRayImage(c.Fixed, size.Width, size.Height, &region);
      const std::vector<unsigned char> window = ReadPixels(c.Window);
      if (rays.empty())
      {
        std::printf("   reference: no ray image of the window's size; the window's image\n");
        rays = window;
      }
      else
        check = ImagePSNR(AsDisplayed(rays.data(), 3, size.Width, size.Height, region), window);
      size.References.push_back(std::move(rays));
      c.Fixed->SetSampleDistance(sd);
      c.Volume->SetMapper(c.Ours);
    }
    std::printf("   reference (%s) %s view %d: %.1f s",
      engine ? "engine, 0.1 voxel" : "fixed-point mapper's ray image, SampleDistance 0.1",
      size.Text.c_str(), view, MillisecondsSince(start) / 1000.0);
    if (!std::isnan(check))
      std::printf(" (as displayed against its window: %.1f dB)", check);
    std::printf("\n");
    std::fflush(stdout);
  }
}

// One view of one renderer: its time and, when asked, its RGB image (rows bottom to top).
struct TimedView
{
  double Milliseconds = 0.0;
  std::vector<unsigned char> RGB;
};

TimedView RenderView(CaseSetup& c, const SizeSetup& size, const std::string& name, int threads,
  vtkCamera* cam, bool keepImage, ImageOrderRenderer& octree3d)
{
  const int w = size.Width, h = size.Height;
  TimedView result;
  std::vector<unsigned char>& rgb = result.RGB;
  const auto start = std::chrono::steady_clock::now();
  if (name == "slicecast" || name == "fixedpoint")
  {
    c.Volume->SetMapper(name == "slicecast" ? static_cast<vtkVolumeMapper*>(c.Ours) : c.Fixed);
    c.Window->Render();
    result.Milliseconds = MillisecondsSince(start);
    if (keepImage)
      rgb = ReadPixels(c.Window);
  }
  else if (name == "slicecast-nogl" || name == "slicecast-slices" || name == "slicecast-mid" ||
    name == "slicecast-pi-slices" || name == "slicecast-pi" || NamedSampleDistance(name) > 0)
  {
    auto out = vtkSmartPointer<vtkImageData>::New();
    const float sd = c.Ours->GetSampleDistance();
    c.Ours->SetMidSlices(name == "slicecast-mid");
    c.Ours->SetPreIntegration(name == "slicecast-pi-slices" || name == "slicecast-pi");
    if (NamedSampleDistance(name) > 0)
      c.Ours->SetSampleDistance(static_cast<float>(NamedSampleDistance(name)));
    if (name == "slicecast-slices" || name == "slicecast-pi-slices")
      c.Ours->SetSampleDistance(0.0f); // one sample per slice
    c.Ours->RenderImage(c.Volume, cam, w, h, out);
    c.Ours->SetMidSlices(false);
    c.Ours->SetPreIntegration(false);
    c.Ours->SetSampleDistance(sd);
    result.Milliseconds = MillisecondsSince(start);
    if (keepImage)
    {
      const auto* p = static_cast<const unsigned char*>(out->GetScalarPointer());
      for (int i = 0; i < w * h; ++i)
        rgb.insert(rgb.end(), p + i * 4, p + i * 4 + 3);
    }
  }
  else if (name == "octree3d")
  {
    const Camera camera = vtkSliceCastEngineAccess::ToEngineCamera(cam, w, h, double(w) / h);
    RenderSettings settings;
    settings.Threads = threads;
    RGBAImage out;
    const auto inner = std::chrono::steady_clock::now();
    octree3d.Render(*size.Scene, camera, settings, ImageOrderSettings{}, out);
    result.Milliseconds = MillisecondsSince(inner);
    if (keepImage)
      rgb = ToRGB(out);
  }
  else
  {
    VolPackView v;
    vtkSmartPointer<vtkMatrix4x4> indexToWorld = vtkSmartPointer<vtkMatrix4x4>::New();
    vtkMatrix4x4::Multiply4x4(
      c.Volume->GetMatrix(), c.Image->GetIndexToPhysicalMatrix(), indexToWorld);
    RowMajor(indexToWorld, v.IndexToWorld);
    RowMajor(cam->GetCompositeProjectionTransformMatrix(double(w) / h, -1.0, 1.0), v.WorldToClip);
    v.Width = w;
    v.Height = h;
    std::string error;
    c.VolPack.Render(v,
      name == "volpack-dynamic" ? VolPackMode::DynamicOctree : VolPackMode::PreClassified, rgb,
      &error);
    result.Milliseconds = c.VolPack.LastRenderMilliseconds();
  }
  return result;
}

// What a renderer and thread count measured over the rounds.
struct Measurement
{
  std::vector<double> RoundMedians, PSNR, SSIM;
  nlohmann::ordered_json Counters; // of the first round's first view, where the renderer has them
};

// Every renderer and thread count over the orbit: its median over the views, once per round,
// the renderers taking turns within a round so that the machine's noise falls on all of them
// alike; the row gets the median of the round medians. Quality and counters come from the
// first round.
std::vector<BenchRow> MeasureSize(CaseSetup& c, const SizeSetup& size, const BenchCase& bc,
  const BenchOptions& o, const std::vector<std::string>& renderers)
{
  std::map<std::pair<std::string, int>, Measurement> results;
  std::vector<std::pair<std::string, int>> order;
  // The bar counts frames; renderers skipped (VolPack with several threads) make it end
  // short of 100 %.
  ProgressBar bar("bench " + bc.Name + " " + size.Text);
  const int frames = o.Rounds * int(renderers.size()) * int(o.Threads.size()) * (o.Views + 1);
  int framesDone = 0;
  for (int round = 0; round < o.Rounds; ++round)
  {
    for (const std::string& name : renderers)
    {
      const bool volpack = IsVolPack(name);
      if (volpack && (!c.VolPackReady || o.Perspective))
        continue; // VolPack's shear-warp renders parallel views only
      for (int threads : o.Threads)
      {
        if (volpack && threads != 1)
          continue; // VolPack renders with one thread
        c.Ours->SetNumberOfThreads(threads);
        c.Fixed->SetNumberOfThreads(threads);
        ImageOrderRenderer octree3d;
        Measurement& result = results[{ name, threads }];
        if (round == 0)
          order.push_back({ name, threads });
        std::vector<double> ms;
        const bool first = round == 0;
        for (int view = -1; view < o.Views; ++view) // view -1 warms the caches up
        {
          const bool referenced = view >= 0 && view < int(size.References.size());
          const TimedView frame = RenderView(
            c, size, name, threads, OrbitCamera(c, bc, o, std::max(view, 0)), referenced, octree3d);
          bar.Update(double(++framesDone) / frames,
            name + ", round " + std::to_string(round + 1) + "/" + std::to_string(o.Rounds));
          if (view < 0)
            continue;
          ms.push_back(frame.Milliseconds);
          const bool compared = first && referenced && !frame.RGB.empty();
          if (compared && std::getenv("SLICECAST_BENCH_IMAGES"))
          {
            // Optional: every compared image as PNG, for a look.
            const std::string stem = o.Output + "/" + bc.Name + "_" + size.Text + "_";
            WriteRGB(stem + name + "_" + std::to_string(view) + ".png", frame.RGB, size.Width,
              size.Height);
            WriteRGB(stem + "reference_" + std::to_string(view) + ".png", size.References[view],
              size.Width, size.Height);
          }
          if (compared)
          {
            result.PSNR.push_back(ImagePSNR(size.References[view], frame.RGB));
            result.SSIM.push_back(
              ImageSSIM(size.References[view], frame.RGB, size.Width, size.Height));
          }
          if (first && view == 0 && name == "slicecast-nogl")
            result.Counters = CountersJson(vtkSliceCastEngineAccess::LastCounters(c.Ours));
          if (first && view == 0 &&
            name == "octree3d") // the counters it keeps (ImageOrderRenderer)
            result.Counters = CountersJson(octree3d.Counters(),
              { "nodes_visited", "skipped_empty", "samples", "pixels_terminated" });
        }
        result.RoundMedians.push_back(Median(ms));
        bar.Clear();
        std::printf("   %-9s %-8s %-19s %d thread(s), round %d: %9.2f ms\n", bc.Name.c_str(),
          size.Text.c_str(), name.c_str(), threads, round + 1, result.RoundMedians.back());
        std::fflush(stdout);
      }
    }
  }
  std::vector<BenchRow> rows;
  for (const auto& key : order)
  {
    const Measurement& result = results[key];
    // Quality is NaN where no view had a reference (--reference-views 0).
    const double none = std::numeric_limits<double>::quiet_NaN();
    BenchRow r{ bc.Name, c.VolumeText, size.Text, key.first, key.second,
      Median(result.RoundMedians), result.PSNR.empty() ? none : 0.0,
      result.SSIM.empty() ? none : 0.0, result.Counters };
    r.ViewPSNR = result.PSNR;
    for (double p : result.PSNR)
      r.PSNR += p / result.PSNR.size();
    for (double s : result.SSIM)
      r.SSIM += s / result.SSIM.size();
    rows.push_back(r);
  }
  return rows;
}

// What a run writes at its end, and --tables-from from an earlier run's lines: bench.md and
// bench.svg into `output`, and the quality-matched and five-times tables on the output.
void WriteTables(const std::string& output, const std::vector<BenchRow>& rows,
  const std::vector<int>& threads, const std::vector<std::string>& renderers,
  const std::string& orbit)
{
  WriteBenchTable(output + "/bench.md", rows, threads, orbit);
  WriteBenchSVG(output + "/bench.svg", rows, renderers);
  WriteQualityMatchedTable(std::cout, rows, threads, orbit);
  WriteSamplingFloorTable(std::cout, rows, threads);
}

// --tables-from: bench.md and bench.svg of an earlier run, from its bench.jsonl.
int WriteTablesFrom(const std::string& jsonl, const std::string& output)
{
  std::ifstream in(jsonl);
  BenchRun run;
  std::string error;
  if (!in || !ReadBenchRun(in, run, error))
  {
    std::fprintf(
      stderr, "bench --tables-from %s: %s\n", jsonl.c_str(), in ? error.c_str() : "cannot be read");
    return 1;
  }
  std::filesystem::create_directories(output);
  WriteTables(output, run.Rows, run.Threads, run.Renderers, run.Orbit);
  std::printf("wrote %s/bench.md, bench.svg from %zu rows of %s\n", output.c_str(), run.Rows.size(),
    jsonl.c_str());
  return 0;
}

} // namespace

void AddBenchOptions(CLI::App& c, BenchOptions& o)
{
  c.add_option("-o,--output", o.Output, "folder for bench.jsonl, bench.md and bench.svg")
    ->capture_default_str();
  c.add_option("--sizes", o.Sizes, "square image sizes")
    ->delimiter(',')
    ->check(CLI::Range(1, 8192))
    ->capture_default_str();
  c.add_option("--threads", o.Threads, "thread counts")
    ->delimiter(',')
    ->check(CLI::Range(1, 8192))
    ->capture_default_str();
  c.add_flag("--perspective", o.Perspective,
    "a perspective orbit (VTK's default camera) instead of a parallel one; VolPack, which "
    "renders parallel views only, is left out");
  c.add_option("--views", o.Views, "orbit views per case (azimuth steps of 360 / N)")
    ->check(CLI::Range(1, 360))
    ->capture_default_str();
  c.add_option(
     "--reference-views", o.ReferenceViews, "views compared with a reference (PSNR, SSIM)")
    ->check(CLI::Range(0, 360))
    ->capture_default_str();
  c.add_option(
     "--rounds", o.Rounds, "timing rounds; each time is the median of the rounds' medians")
    ->check(CLI::Range(1, 360))
    ->capture_default_str();
  std::vector<std::string> cases, named;
  for (const BenchCase& bc : AllCases(o))
    (bc.OnlyNamed ? named : cases).push_back(bc.Name);
  c.add_option("--cases", o.Cases,
     "cases (default all: " + CLI::detail::join(cases, " ") +
       "; named only: " + CLI::detail::join(named, " ") + ")")
    ->delimiter(',');
  c.add_option("--renderers", o.Renderers,
     "renderers (default all: " + CLI::detail::join(AllRenderers, " ") + ")")
    ->delimiter(',')
    ->check(CLI::IsMember(AllRenderers));
  c.add_flag("--scale", o.Scale,
    "instead of the cases: the scale and latency table (a CT-sized volume and the phantom, "
    "each mapper from fresh: first frame, frames, first frame after an edit, memory), in "
    "scale.md and scale.jsonl");
  c.add_option("--tables-from", o.TablesFrom,
     "render nothing: write bench.md and bench.svg into the output folder from this "
     "bench.jsonl (an earlier run's), and print its quality-matched and five-times tables")
    ->check(CLI::ExistingFile);
  c.add_option("--phantom-shrink", o.PhantomShrink,
     "the Visible-Human-sized phantom (and --scale's CT) divided by N")
    ->check(CLI::Range(1, 360))
    ->capture_default_str();
  c.footer(
    "renderers: slicecast (window), slicecast-nogl (RenderImage), slicecast-slices (RenderImage, "
    "SampleDistance 0:\n"
    "one sample per slice, as Lee and Ihm sample), slicecast-pi-slices and slicecast-pi "
    "(RenderImage,\n"
    "PreIntegration on, SampleDistance 0 or 1), slicecast-mid (RenderImage, MidSlices on),\n"
    "slicecast-sd0.5, slicecast-sd0.25, slicecast-sd3 and slicecast-sd4 (RenderImage, "
    "SampleDistance 0.5,\n"
    "0.25, 3 or 4: the last two skip slices where the rays cross them closer than half of it), "
    "fixedpoint, octree3d,\n"
    "volpack-dynamic, volpack-classified.\n"
    "The reference is the engine's fine ray caster (0.1 voxel steps) for unshaded cases and the "
    "fixed-point\n"
    "mapper's ray image (texel on pixel, not its window) at SampleDistance 0.1 for shaded ones or "
    "with\n"
    "gradient opacity.\n"
    "Writes DIR/bench.jsonl (one line per case, image size, renderer and thread count),\n"
    "DIR/bench.md (the paper's table) and DIR/bench.svg (time per frame, speed against PSNR).\n"
    "Each time is the median over the views, taken in each of N rounds (default 3) with the\n"
    "renderers taking turns; the figure is the median of the rounds.");
}

int RunBench(const BenchOptions& o)
{
  if (o.Scale)
    return RunScaleTable(o);
  if (!o.TablesFrom.empty())
    return WriteTablesFrom(o.TablesFrom, o.Output);
  std::filesystem::create_directories(o.Output);
  std::ofstream jsonl(o.Output + "/bench.jsonl");
  std::vector<BenchRow> rows;
  const std::vector<std::string> renderers = o.Renderers.empty() ? AllRenderers : o.Renderers;

  for (const BenchCase& bc : AllCases(o))
  {
    const bool named = std::find(o.Cases.begin(), o.Cases.end(), bc.Name) != o.Cases.end();
    if ((!o.Cases.empty() || bc.OnlyNamed) && !named)
      continue;
    std::vector<std::array<int, 2>> sizes = bc.Sizes;
    if (sizes.empty())
      for (int s : o.Sizes)
        sizes.push_back({ s, s });
    CaseSetup c;
    if (!LoadCase(bc, o, renderers, sizes[0][0], sizes[0][1], c))
      return 1;
    for (const auto& wh : sizes)
    {
      SizeSetup size;
      size.Width = wh[0];
      size.Height = wh[1];
      size.Text = std::to_string(size.Width) + "x" + std::to_string(size.Height);
      c.Window->SetSize(size.Width, size.Height);
      size.Scene = vtkSliceCastEngineAccess::PrepareScene(c.Ours, c.Volume);
      if (!size.Scene)
        return 1;
      RenderReferences(c, bc, o, size);
      for (const BenchRow& r : MeasureSize(c, size, bc, o, renderers))
      {
        rows.push_back(r);
        jsonl << RowJson(r, o.Views, o.Rounds, Projection(o)).dump() << "\n";
        jsonl.flush();
        std::printf("   %-9s %-8s %-19s %d thread(s): %9.2f ms  PSNR %6.2f dB  SSIM %.4f\n",
          bc.Name.c_str(), size.Text.c_str(), r.Renderer.c_str(), r.Threads, r.MedianMs, r.PSNR,
          r.SSIM);
        std::fflush(stdout);
      }
      c.Volume->SetMapper(c.Ours);
    }
  }
  const std::string orbit = std::to_string(o.Views) + " " + Projection(o) + " views";
  WriteTables(o.Output, rows, o.Threads, renderers, orbit);
  std::printf("wrote %s/bench.jsonl, bench.md, bench.svg\n", o.Output.c_str());
  return 0;
}

} // namespace slicecast
