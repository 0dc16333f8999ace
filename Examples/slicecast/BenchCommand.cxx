#include "BenchCommand.h"

#include "ImageFile.h"
#include "ImageOrderRenderer.h"
#include "ImageQuality.h"
#include "Progress.h"
#include "Renderer.h"
#include "SceneSetup.h"
#include "VolPackRenderer.h"
#include "VolumeReaders.h"
#include "vtkSliceCastVolumeMapper.h"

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
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <functional>
#include <map>
#include <memory>
#include <sstream>

namespace slicecast
{
namespace
{

struct BenchCase
{
  std::string Name, Data, Description;
  Preset TransferFunction;
  std::vector<std::array<int, 2>> Sizes; // empty: the options' square sizes
};

std::vector<BenchCase> AllCases(const BenchOptions& o)
{
  const std::string colin = "/usr/share/mricron/templates/ch2.nii.gz";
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
  };
}

double Median(std::vector<double> v)
{
  if (v.empty())
    return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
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
    v.Bytes[i] = static_cast<unsigned char>(std::lround(std::clamp((s->GetTuple1(i) - range[0]) * scale, 0.0, 255.0)));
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

std::string Json(const std::string& s)
{
  return "\"" + s + "\"";
}

struct Row
{
  std::string Case, Volume, Image, Renderer;
  int Threads = 1;
  double MedianMs = 0.0, PSNR = 0.0, SSIM = 0.0;
  std::string Counters;
};

void WriteSVG(const std::string& path, const std::vector<Row>& rows, const std::vector<std::string>& renderers);

// The engine's counters, "name=value name=value ...", as a JSON object of numbers.
std::string CountersAsJson(const std::string& summary)
{
  std::istringstream in(summary);
  std::string pair, json = "{";
  while (in >> pair)
  {
    const std::size_t eq = pair.find('=');
    if (eq == std::string::npos)
      continue;
    json += (json.size() > 1 ? ",\"" : "\"") + pair.substr(0, eq) + "\":" + pair.substr(eq + 1);
  }
  return json + "}";
}

const std::vector<std::string> AllRenderers = { "slicecast", "slicecast-nogl", "slicecast-mid", "fixedpoint", "octree3d",
  "volpack-dynamic", "volpack-classified" };

} // namespace

const char* BenchUsage()
{
  return "usage: slicecast bench [-o DIR] [--sizes 256,512] [--threads 1,2] [--views N] [--rounds N]\n"
         "                       [--reference-views N] [--cases BB,BH,...] [--phantom-shrink N]\n"
         "                       [--renderers slicecast,fixedpoint,...]\n"
         "  cases: BB BB-small BH BONESKIN ENGINE VHBONE VHSKIN (default: all)\n"
         "  renderers: slicecast slicecast-nogl slicecast-mid (no GL, MidSlices on) fixedpoint\n"
         "             octree3d volpack-dynamic volpack-classified (default: all)\n"
         "Writes DIR/bench.jsonl (one line per case, image size, renderer and thread count),\n"
         "DIR/bench.md (the paper's table) and DIR/bench.svg (time per frame, speed against PSNR).\n"
         "Each time is the median over the views, taken in each of N rounds (default 3) with the\n"
         "renderers taking turns; the figure is the median of the rounds.";
}

bool ParseBenchOptions(int argc, char* argv[], BenchOptions& o, std::string& error)
{
  auto list = [](const std::string& text) {
    std::vector<std::string> items;
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ','))
      if (!item.empty())
        items.push_back(item);
    return items;
  };
  for (int i = 0; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (i + 1 >= argc)
    {
      error = "missing value after " + arg;
      return false;
    }
    const std::string v = argv[++i];
    if (arg == "-o" || arg == "--output")
      o.Output = v;
    else if (arg == "--sizes" || arg == "--threads")
    {
      std::vector<int> numbers;
      for (const std::string& item : list(v))
      {
        const int n = std::atoi(item.c_str());
        if (n < 1 || n > 8192)
        {
          error = "bad value '" + item + "' in " + arg;
          return false;
        }
        numbers.push_back(n);
      }
      (arg == "--sizes" ? o.Sizes : o.Threads) = numbers;
    }
    else if (arg == "--views" || arg == "--reference-views" || arg == "--phantom-shrink" || arg == "--rounds")
    {
      const int n = std::atoi(v.c_str());
      if (n < (arg == "--reference-views" ? 0 : 1) || n > 360)
      {
        error = "bad value '" + v + "' for " + arg;
        return false;
      }
      (arg == "--views" ? o.Views
                        : (arg == "--reference-views" ? o.ReferenceViews
                                                      : (arg == "--rounds" ? o.Rounds : o.PhantomShrink))) = n;
    }
    else if (arg == "--cases")
      o.Cases = list(v);
    else if (arg == "--renderers")
    {
      o.Renderers = list(v);
      for (const std::string& r : o.Renderers)
        if (std::find(AllRenderers.begin(), AllRenderers.end(), r) == AllRenderers.end())
        {
          error = "unknown renderer '" + r + "'";
          return false;
        }
    }
    else
    {
      error = "unknown option " + arg;
      return false;
    }
  }
  return true;
}

int RunBench(const BenchOptions& o)
{
  std::filesystem::create_directories(o.Output);
  std::ofstream jsonl(o.Output + "/bench.jsonl");
  std::vector<Row> rows;
  const std::vector<std::string> renderers = o.Renderers.empty() ? AllRenderers : o.Renderers;

  for (const BenchCase& bc : AllCases(o))
  {
    if (!o.Cases.empty() && std::find(o.Cases.begin(), o.Cases.end(), bc.Name) == o.Cases.end())
      continue;
    std::string error;
    ProgressBar loading("loading " + bc.Name);
    vtkSmartPointer<vtkImageData> image = bc.Data == "phantom"
      ? MakePhantom(o.PhantomShrink)
      : ReadVolume(bc.Data, error, [&](double done) { loading.Update(done, bc.Data); });
    loading.Clear();
    if (!image)
    {
      std::fprintf(stderr, "bench: %s: cannot read %s: %s\n", bc.Name.c_str(), bc.Data.c_str(), error.c_str());
      return 1;
    }
    int dims[3];
    image->GetDimensions(dims);
    const std::string volumeText = std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" +
      std::to_string(dims[2]) + " " + image->GetScalarTypeAsString();
    std::printf("== %s: %s, %s, preset %s\n", bc.Name.c_str(), bc.Description.c_str(), volumeText.c_str(),
      PresetName(bc.TransferFunction));
    std::fflush(stdout);

    auto volume = vtkSmartPointer<vtkVolume>::New();
    volume->SetProperty(MakeProperty(bc.TransferFunction, true));
    auto ours = vtkSmartPointer<vtkSliceCastVolumeMapper>::New();
    ours->SetInputData(image);
    vtkSmartPointer<vtkVolumeMapper> fixedMapper = MakeMapper(MapperKind::FixedPoint);
    auto* fixed = vtkFixedPointVolumeRayCastMapper::SafeDownCast(fixedMapper);
    fixed->SetInputData(image);
    volume->SetMapper(ours);
    EightBitVolume eight = ToEightBits(image, volume->GetProperty());
    VolPackRenderer volpack;
    const bool volpackReady = volpack.SetScene(eight.Scene, &error);
    if (!volpackReady)
      std::fprintf(stderr, "bench: VolPack: %s\n", error.c_str());

    std::vector<std::array<int, 2>> sizes = bc.Sizes;
    if (sizes.empty())
      for (int s : o.Sizes)
        sizes.push_back({ s, s });
    // One window per case, resized for each image size: the fixed-point mapper does not
    // survive being moved to a new window's context.
    vtkSmartPointer<vtkRenderWindow> window = MakeWindow(volume, sizes[0][0], sizes[0][1], true);
    vtkRenderer* renderer = window->GetRenderers()->GetFirstRenderer();
    for (const auto& size : sizes)
    {
      const int w = size[0], h = size[1];
      const std::string imageText = std::to_string(w) + "x" + std::to_string(h);
      window->SetSize(w, h);
      auto camera = [&](int view) {
        SetupCamera(renderer, volume, view * 360.0 / o.Views, 15.0, true);
        return renderer->GetActiveCamera();
      };
      const VolumeScene* scene = ours->PrepareEngineScene(volume);
      if (!scene)
        return 1;
      // The reference images.
      std::vector<std::vector<unsigned char>> references;
      for (int view = 0; view < std::min(o.ReferenceViews, o.Views); ++view)
      {
        Camera c;
        vtkSliceCastVolumeMapper::GetEngineCamera(camera(view), w, h, double(w) / h, c);
        RGBAImage ref;
        const auto start = std::chrono::steady_clock::now();
        RenderReference(*scene, c, ref, 0.1, 0);
        references.push_back(ToRGB(ref));
        std::printf("   reference %s view %d: %.1f s\n", imageText.c_str(), view,
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        std::fflush(stdout);
      }

      // Each renderer and thread count: its median over the views, once per round, the
      // renderers taking turns within a round so that the machine's noise falls on all of them
      // alike; the row gets the median of the round medians. Quality and counters come from the
      // first round.
      struct Result
      {
        std::vector<double> RoundMedians, PSNR, SSIM;
        std::string Counters;
      };
      std::map<std::pair<std::string, int>, Result> results;
      std::vector<std::pair<std::string, int>> order;
      // The bar counts frames; renderers skipped (VolPack with several threads) make it end
      // short of 100 %.
      ProgressBar bar("bench " + bc.Name + " " + imageText);
      const int frames = o.Rounds * int(renderers.size()) * int(o.Threads.size()) * (o.Views + 1);
      int framesDone = 0;
      for (int round = 0; round < o.Rounds; ++round)
      {
        for (const std::string& name : renderers)
        {
          const bool volpackRenderer = name.rfind("volpack", 0) == 0;
          if (volpackRenderer && !volpackReady)
            continue;
          for (int threads : o.Threads)
          {
            if (volpackRenderer && threads != 1)
              continue; // VolPack renders with one thread
            ours->SetNumberOfThreads(threads);
            fixed->SetNumberOfThreads(threads);
            ImageOrderRenderer octree3d;
            RenderSettings settings;
            settings.Threads = threads;
            Result& result = results[{ name, threads }];
            if (round == 0)
              order.push_back({ name, threads });
            std::vector<double> ms;
            std::vector<double>& psnr = result.PSNR;
            std::vector<double>& ssim = result.SSIM;
            std::string& counters = result.Counters;
            const bool first = round == 0;
            for (int view = -1; view < o.Views; ++view) // view -1 warms the caches up
            {
              vtkCamera* cam = camera(std::max(view, 0));
              std::vector<unsigned char> rgb;
              double elapsed = 0.0;
              const auto start = std::chrono::steady_clock::now();
              if (name == "slicecast" || name == "fixedpoint")
              {
                volume->SetMapper(name == "slicecast" ? static_cast<vtkVolumeMapper*>(ours) : fixed);
                window->Render();
                elapsed = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
                if (view >= 0 && view < int(references.size()))
                  rgb = ReadPixels(window);
              }
              else if (name == "slicecast-nogl" || name == "slicecast-mid")
              {
                auto out = vtkSmartPointer<vtkImageData>::New();
                ours->SetMidSlices(name == "slicecast-mid");
                ours->RenderImage(volume, cam, w, h, out);
                ours->SetMidSlices(false);
                elapsed = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
                if (view >= 0 && view < int(references.size()))
                {
                  const auto* p = static_cast<const unsigned char*>(out->GetScalarPointer());
                  for (int i = 0; i < w * h; ++i)
                    rgb.insert(rgb.end(), p + i * 4, p + i * 4 + 3);
                }
              }
              else if (name == "octree3d")
              {
                Camera c;
                vtkSliceCastVolumeMapper::GetEngineCamera(cam, w, h, double(w) / h, c);
                RGBAImage out;
                const auto inner = std::chrono::steady_clock::now();
                octree3d.Render(*scene, c, settings, ImageOrderSettings{}, out);
                elapsed = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - inner).count();
                if (view >= 0 && view < int(references.size()))
                  rgb = ToRGB(out);
              }
              else
              {
                VolPackView v;
                vtkSmartPointer<vtkMatrix4x4> indexToWorld = vtkSmartPointer<vtkMatrix4x4>::New();
                vtkMatrix4x4::Multiply4x4(volume->GetMatrix(), image->GetIndexToPhysicalMatrix(), indexToWorld);
                RowMajor(indexToWorld, v.IndexToWorld);
                RowMajor(cam->GetCompositeProjectionTransformMatrix(double(w) / h, -1.0, 1.0), v.WorldToClip);
                v.Width = w;
                v.Height = h;
                volpack.Render(v, name == "volpack-dynamic" ? VolPackMode::DynamicOctree : VolPackMode::PreClassified, rgb, &error);
                elapsed = volpack.LastRenderMilliseconds();
              }
              bar.Update(double(++framesDone) / frames,
                name + ", round " + std::to_string(round + 1) + "/" + std::to_string(o.Rounds));
              if (view < 0)
                continue;
              ms.push_back(elapsed);
              const bool compared = first && view < int(references.size()) && !rgb.empty();
              if (compared && std::getenv("SLICECAST_BENCH_IMAGES"))
              {
                // Optional: every compared image as PNG, for a look.
                WriteRGB(o.Output + "/" + bc.Name + "_" + imageText + "_" + name + "_" + std::to_string(view) + ".png", rgb, w, h);
                WriteRGB(o.Output + "/" + bc.Name + "_" + imageText + "_reference_" + std::to_string(view) + ".png",
                  references[view], w, h);
              }
              if (compared)
              {
                psnr.push_back(ImagePSNR(references[view], rgb));
                ssim.push_back(ImageSSIM(references[view], rgb, w, h));
              }
              if (first && view == 0 && name == "slicecast-nogl")
                counters = CountersAsJson(ours->GetLastCounterSummary());
              if (first && view == 0 && name == "octree3d")
              {
                const FrameCounters& f = octree3d.Counters();
                std::ostringstream c;
                c << "{\"nodes_visited\":" << f.NodesVisited << ",\"nodes_skipped_empty\":" << f.NodesSkippedEmpty
                  << ",\"samples\":" << f.Samples << ",\"pixels_terminated\":" << f.PixelsTerminated << "}";
                counters = c.str();
              }
            }
            result.RoundMedians.push_back(Median(ms));
            bar.Clear();
            std::printf("   %-9s %-8s %-19s %d thread(s), round %d: %9.2f ms\n", bc.Name.c_str(), imageText.c_str(),
              name.c_str(), threads, round + 1, result.RoundMedians.back());
            std::fflush(stdout);
          }
        }
      }
      for (const auto& key : order)
      {
        const Result& result = results[key];
        const std::vector<double>& psnr = result.PSNR;
        const std::vector<double>& ssim = result.SSIM;
        // Quality is NaN where no view had a reference (--reference-views 0).
        const double none = std::numeric_limits<double>::quiet_NaN();
        Row r{ bc.Name, volumeText, imageText, key.first, key.second, Median(result.RoundMedians),
          psnr.empty() ? none : 0.0, ssim.empty() ? none : 0.0, result.Counters };
        for (double p : psnr)
          r.PSNR += p / psnr.size();
        for (double s : ssim)
          r.SSIM += s / ssim.size();
        rows.push_back(r);
        jsonl << "{\"case\":" << Json(r.Case) << ",\"volume\":" << Json(r.Volume) << ",\"image\":" << Json(r.Image)
              << ",\"renderer\":" << Json(r.Renderer) << ",\"threads\":" << r.Threads << ",\"median_ms\":" << r.MedianMs
              << ",\"views\":" << o.Views << ",\"rounds\":" << o.Rounds
              << ",\"psnr\":" << (psnr.empty() ? std::string("null") : std::to_string(r.PSNR))
              << ",\"ssim\":" << (ssim.empty() ? std::string("null") : std::to_string(r.SSIM))
              << ",\"counters\":" << (r.Counters.empty() ? std::string("null") : r.Counters) << "}\n";
        jsonl.flush();
        std::printf("   %-9s %-8s %-19s %d thread(s): %9.2f ms  PSNR %6.2f dB  SSIM %.4f\n", bc.Name.c_str(),
          imageText.c_str(), r.Renderer.c_str(), r.Threads, r.MedianMs, r.PSNR, r.SSIM);
        std::fflush(stdout);
      }
      volume->SetMapper(ours);
    }
  }

  // The paper's layout: one row per case and image size, per thread count.
  std::ofstream md(o.Output + "/bench.md");
  auto find = [&](const std::string& c, const std::string& img, const std::string& r, int t) -> const Row* {
    for (const Row& row : rows)
      if (row.Case == c && row.Image == img && row.Renderer == r && row.Threads == t)
        return &row;
    return nullptr;
  };
  for (int t : o.Threads)
  {
    md << "\n### " << t << " thread" << (t > 1 ? "s" : "") << " (median ms per frame over " << o.Views
       << " views; PSNR in dB against the reference)\n\n";
    md << "| data | volume | image | octree-3D | SliceCast | speed-up | SliceCast no GL | fixed point | speed-up "
          "| SliceCast mid-slices | speed-up | VolPack dynamic | VolPack classified | PSNR SliceCast | PSNR no GL "
          "| PSNR mid-slices | PSNR fixed point | PSNR octree-3D | PSNR VolPack |\n";
    md << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    std::map<std::string, bool> seen;
    for (const Row& row : rows)
    {
      const std::string key = row.Case + row.Image;
      if (seen[key])
        continue;
      seen[key] = true;
      const Row *ours = find(row.Case, row.Image, "slicecast", t), *nogl = find(row.Case, row.Image, "slicecast-nogl", t),
                *mid = find(row.Case, row.Image, "slicecast-mid", t),
                *fixed = find(row.Case, row.Image, "fixedpoint", t), *oct = find(row.Case, row.Image, "octree3d", t),
                *vd = find(row.Case, row.Image, "volpack-dynamic", 1), *vc = find(row.Case, row.Image, "volpack-classified", 1);
      auto number = [](bool known, const char* format, double value) {
        char text[32] = "-";
        if (known)
          std::snprintf(text, sizeof text, format, value);
        return std::string(text);
      };
      auto ms = [&](const Row* r) { return number(r, "%.1f", r ? r->MedianMs : 0.0); };
      auto ratio = [&](const Row* a, const Row* b) {
        return number(a && b && b->MedianMs > 0.0, "%.2f", a && b && b->MedianMs > 0.0 ? a->MedianMs / b->MedianMs : 0.0);
      };
      auto db = [&](const Row* r) { return number(r && !std::isnan(r->PSNR), "%.1f", r ? r->PSNR : 0.0); };
      md << "| " << row.Case << " | " << row.Volume << " | " << row.Image << " | " << ms(oct) << " | " << ms(ours) << " | "
         << ratio(oct, ours) << " | " << ms(nogl) << " | " << ms(fixed) << " | " << ratio(fixed, ours) << " | " << ms(mid)
         << " | " << ratio(fixed, mid) << " | " << ms(vd) << " | " << ms(vc) << " | " << db(ours) << " | " << db(nogl)
         << " | " << db(mid) << " | " << db(fixed) << " | " << db(oct) << " | " << db(vd) << " |\n";
    }
  }
  WriteSVG(o.Output + "/bench.svg", rows, renderers);
  std::printf("wrote %s/bench.jsonl, bench.md, bench.svg\n", o.Output.c_str());
  return 0;
}

namespace
{

// Two panels: median ms per frame per case and renderer (log scale), and ms against PSNR.
void WriteSVG(const std::string& path, const std::vector<Row>& rows, const std::vector<std::string>& renderers)
{
  const char* palette[] = { "#1f77b4", "#17becf", "#d62728", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b", "#7f7f7f" };
  auto colours = [&](std::size_t k) { return palette[k % (sizeof palette / sizeof palette[0])]; };
  std::vector<std::string> groups;
  for (const Row& r : rows)
  {
    const std::string g = r.Case + " " + r.Image + " " + std::to_string(r.Threads) + "t";
    if (std::find(groups.begin(), groups.end(), g) == groups.end())
      groups.push_back(g);
  }
  double maxMs = 1.0;
  for (const Row& r : rows)
    maxMs = std::max(maxMs, r.MedianMs);
  const double logMax = std::ceil(std::log10(maxMs)), logMin = std::floor(std::log10(std::max(1.0, maxMs / 1e4)));
  const int bar = 8, groupWidth = bar * int(renderers.size()) + 12, left = 60, top = 30, height = 300;
  const int width = left + groupWidth * int(groups.size()) + 20;
  std::ofstream svg(path);
  svg << "<svg xmlns='http://www.w3.org/2000/svg' width='" << std::max(width, 700) << "' height='" << top + height + 420
      << "' font-family='sans-serif' font-size='10'>\n<rect width='100%' height='100%' fill='white'/>\n";
  svg << "<text x='" << left << "' y='18' font-size='13'>median ms per frame (log scale), by case, image size and threads</text>\n";
  auto y = [&](double ms) { return top + height - (std::log10(std::max(ms, 1.0)) - logMin) / (logMax - logMin) * height; };
  for (double e = logMin; e <= logMax; ++e)
    svg << "<line x1='" << left << "' x2='" << width - 10 << "' y1='" << y(std::pow(10, e)) << "' y2='" << y(std::pow(10, e))
        << "' stroke='#ddd'/><text x='5' y='" << y(std::pow(10, e)) + 3 << "'>" << std::pow(10, e) << " ms</text>\n";
  for (std::size_t g = 0; g < groups.size(); ++g)
  {
    const int x0 = left + int(g) * groupWidth;
    for (std::size_t k = 0; k < renderers.size(); ++k)
      for (const Row& r : rows)
        if (r.Case + " " + r.Image + " " + std::to_string(r.Threads) + "t" == groups[g] && r.Renderer == renderers[k])
          svg << "<rect x='" << x0 + int(k) * bar << "' y='" << y(r.MedianMs) << "' width='" << bar - 1 << "' height='"
              << top + height - y(r.MedianMs) << "' fill='" << colours(k) << "'/>\n";
    svg << "<text transform='translate(" << x0 + 4 << "," << top + height + 8 << ") rotate(60)'>" << groups[g] << "</text>\n";
  }
  for (std::size_t k = 0; k < renderers.size(); ++k)
    svg << "<rect x='" << left + int(k) * 110 << "' y='" << top + height + 112 << "' width='10' height='10' fill='" << colours(k)
        << "'/><text x='" << left + int(k) * 110 + 14 << "' y='" << top + height + 121 << "'>" << renderers[k] << "</text>\n";
  // Speed against quality.
  const int py = top + height + 130, ph = 250, pw = 500;
  double minDb = 60, maxDb = 10;
  for (const Row& r : rows)
    if (r.PSNR > 0 && std::isfinite(r.PSNR))
    {
      minDb = std::min(minDb, r.PSNR);
      maxDb = std::max(maxDb, r.PSNR);
    }
  minDb = std::floor(minDb) - 1;
  maxDb = std::ceil(maxDb) + 1;
  svg << "<text x='" << left << "' y='" << py - 8 << "' font-size='13'>PSNR against the reference (dB) vs median ms per frame (log)</text>\n";
  svg << "<rect x='" << left << "' y='" << py << "' width='" << pw << "' height='" << ph << "' fill='none' stroke='#999'/>\n";
  for (const Row& r : rows)
  {
    if (!(r.PSNR > 0) || !std::isfinite(r.PSNR))
      continue;
    const std::size_t k = std::find(renderers.begin(), renderers.end(), r.Renderer) - renderers.begin();
    const double px = left + (std::log10(std::max(r.MedianMs, 1.0)) - logMin) / (logMax - logMin) * pw;
    const double pyy = py + ph - (r.PSNR - minDb) / (maxDb - minDb) * ph;
    svg << "<circle cx='" << px << "' cy='" << pyy << "' r='3' fill='" << colours(k) << "'/>\n";
  }
  svg << "<text x='" << left << "' y='" << py + ph + 14 << "'>" << std::pow(10, logMin) << " ms</text><text x='" << left + pw - 40
      << "' y='" << py + ph + 14 << "'>" << std::pow(10, logMax) << " ms</text>\n";
  svg << "<text x='5' y='" << py + 10 << "'>" << maxDb << " dB</text><text x='5' y='" << py + ph << "'>" << minDb << " dB</text>\n";
  svg << "</svg>\n";
}

} // namespace
} // namespace slicecast
