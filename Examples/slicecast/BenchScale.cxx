// `slicecast bench --scale`: large volumes side by side with the fixed-point mapper, from a
// fresh mapper: the first frame after loading, frames after it, the first frame after a
// transfer-function edit, and the memory each mapper takes beyond the volume.
#include "BenchScale.h"

#include "BenchCommand.h"
#include "ConvertCommand.h"
#include "SceneSetup.h"
#include "Statistics.h"
#include "VolumeReaders.h"
#include "vtkSliceCastVolumeMapper.h"

#include <nlohmann/json.hpp>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkFixedPointVolumeRayCastMapper.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>
#include <vtkTexture.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace slicecast
{
namespace
{

// Bytes the heap holds in use now (malloc'd and not freed, mmap'd chunks included). Not the
// resident memory: that keeps what earlier rows freed, which later rows then reuse for free.
// Complete only with one arena (RunScaleTable sets it before any thread allocates), since
// mallinfo2 counts the main arena alone.
double HeapBytesInUse()
{
  const struct mallinfo2 m = mallinfo2();
  return static_cast<double>(m.uordblks + m.hblkhd);
}

// A frame that draws a small textured square in `window` and removes it again. The OpenGL
// library (Mesa's llvmpipe) frees a deleted texture only once a later draw binds another in
// its place: without this frame, the texture of the row before (which its
// ReleaseGraphicsResources deleted) was freed during the next row's first frame and taken off
// that row's figure. The fixed-point mapper's row on the CT volume read 10.65 MB after
// SliceCast's row with a texture of 4 MiB and 13.80 after one of 1 MiB; with this frame, 14.85
// after either.
void DrawTexturedSquare(vtkRenderWindow* window)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto tcoords = vtkSmartPointer<vtkFloatArray>::New();
  tcoords->SetNumberOfComponents(2);
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->InsertNextCell(4);
  for (int k = 0; k < 4; ++k)
  {
    const double x = (k == 1 || k == 2) ? 1.0 : 0.0, y = k >= 2 ? 1.0 : 0.0;
    cells->InsertCellPoint(points->InsertNextPoint(x, y, 0.0));
    const float uv[2] = { static_cast<float>(x), static_cast<float>(y) };
    tcoords->InsertNextTuple(uv);
  }
  auto square = vtkSmartPointer<vtkPolyData>::New();
  square->SetPoints(points);
  square->SetPolys(cells);
  square->GetPointData()->SetTCoords(tcoords);
  auto texels = vtkSmartPointer<vtkImageData>::New();
  texels->SetDimensions(2, 2, 1);
  texels->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
  auto* bytes = static_cast<unsigned char*>(texels->GetScalarPointer());
  for (int i = 0; i < 16; ++i)
    bytes[i] = static_cast<unsigned char>(i * 16);
  auto texture = vtkSmartPointer<vtkTexture>::New();
  texture->SetInputData(texels);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(square);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->SetTexture(texture);
  vtkRenderer* renderer = window->GetRenderers()->GetFirstRenderer();
  renderer->AddActor(actor);
  window->Render();
  renderer->RemoveActor(actor);
  actor->ReleaseGraphicsResources(window);
  texture->ReleaseGraphicsResources(window);
}

struct ScaleVolume
{
  std::string Name;
  vtkSmartPointer<vtkImageData> Image;
  Preset TransferFunction;
};

struct ScaleRow
{
  std::string Volume, Mapper;
  int Threads = 1;
  bool Shade = false;
  double FirstMs = 0.0, FrameMs = 0.0, EditMs = 0.0, ExtraBytesPerVoxel = 0.0;
};

// One mapper, thread count and shading on one volume, from a fresh mapper, volume and camera,
// in `window` (one window for the whole table: a window each, opened and closed one after
// another, made Xlib's XOpenDisplay fail now and then under Xvfb, and VTK abort).
ScaleRow Measure(vtkRenderWindow* window, const ScaleVolume& v, MapperKind kind, int threads,
  bool shade, int views)
{
  ScaleRow row;
  row.Volume = v.Name;
  row.Mapper = MapperName(kind);
  row.Threads = threads;
  row.Shade = shade;
  vtkSmartPointer<vtkVolumeMapper> mapper = MakeMapper(kind);
  if (auto* ours = vtkSliceCastVolumeMapper::SafeDownCast(mapper))
    ours->SetNumberOfThreads(threads);
  if (auto* fixed = vtkFixedPointVolumeRayCastMapper::SafeDownCast(mapper))
    fixed->SetNumberOfThreads(threads);
  mapper->SetInputData(v.Image);
  auto volume = vtkSmartPointer<vtkVolume>::New();
  volume->SetMapper(mapper);
  volume->SetProperty(MakeProperty(v.TransferFunction, true));
  volume->GetProperty()->SetShade(shade ? 1 : 0);
  vtkRenderer* renderer = window->GetRenderers()->GetFirstRenderer();
  renderer->AddVolume(volume);
  renderer->SetActiveCamera(vtkSmartPointer<vtkCamera>::New());
  SetupCamera(renderer, volume, 30.0, 15.0, false);
  // The window's own start (its context, its buffers) before the volume is drawn, and the
  // textures of the rows before freed.
  volume->VisibilityOff();
  DrawTexturedSquare(window);
  window->Render();
  volume->VisibilityOn();
  const double before = HeapBytesInUse();
  auto start = std::chrono::steady_clock::now();
  window->Render();
  row.FirstMs = MillisecondsSince(start);
  std::vector<double> frames;
  for (int k = 0; k < views; ++k)
  {
    renderer->GetActiveCamera()->Azimuth(360.0 / views);
    start = std::chrono::steady_clock::now();
    window->Render();
    frames.push_back(MillisecondsSince(start));
  }
  row.FrameMs = Median(frames);
  // After the orbit, not the first frame: what a mapper builds lazily for the views it meets
  // (SliceCast's slice ranges, one set per principal axis) counts too.
  const int* d = v.Image->GetDimensions();
  row.ExtraBytesPerVoxel = (HeapBytesInUse() - before) / (double(d[0]) * d[1] * d[2]);
  // A transfer-function edit that leaves what is transparent as it was (so that the frame
  // after it has the same work): the first point of some opacity lowered by a tenth.
  vtkPiecewiseFunction* opacity = volume->GetProperty()->GetScalarOpacity();
  for (int i = 0; i < opacity->GetSize(); ++i)
  {
    double node[4];
    opacity->GetNodeValue(i, node);
    if (node[1] > 0.0)
    {
      node[1] *= 0.9;
      opacity->SetNodeValue(i, node);
      break;
    }
  }
  start = std::chrono::steady_clock::now();
  window->Render();
  row.EditMs = MillisecondsSince(start);
  volume->ReleaseGraphicsResources(window);
  renderer->RemoveVolume(volume);
  return row;
}

} // namespace

vtkSmartPointer<vtkImageData> CTSized(int shrink, std::string& error)
{
  vtkSmartPointer<vtkImageData> head =
    ReadVolume("/usr/share/doc/invesalius-examples/examples/Cranium.inv3", error);
  if (!head)
    return nullptr;
  vtkSmartPointer<vtkImageData> out =
    ResizedLinearly(head, { 512 / shrink, 512 / shrink, 432 / shrink });
  if (!out)
    error = "out of memory resampling it";
  return out;
}

int RunScaleTable(const BenchOptions& o)
{
  // One arena for every thread, so that HeapBytesInUse sees what the mappers' threads allocate.
  mallopt(M_ARENA_MAX, 1);
  std::filesystem::create_directories(o.Output);
  std::vector<ScaleVolume> volumes;
  std::string error;
  std::printf("== scale: preparing the volumes\n");
  std::fflush(stdout);
  const int shrink = std::max(o.PhantomShrink, 1);
  vtkSmartPointer<vtkImageData> ct = CTSized(shrink, error);
  if (!ct)
  {
    std::fprintf(stderr, "bench --scale: cannot read the CT head: %s\n", error.c_str());
    return 1;
  }
  auto named = [](const char* what, vtkImageData* image) {
    const int* d = image->GetDimensions();
    return std::string(what) + ", " + std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" +
      std::to_string(d[2]) + " " + image->GetScalarTypeAsString();
  };
  volumes.push_back({ named("CT head resampled", ct), ct, Preset::CTSkin });
  vtkSmartPointer<vtkImageData> phantom = MakePhantom(shrink);
  volumes.push_back({ named("phantom", phantom), phantom, Preset::PhantomSkin });
  // A throw-away round on a small volume first, each mapper unshaded and shaded: the first
  // textured frame of a process allocates tens of MB of the OpenGL library's own, and a
  // mapper's first frame its image buffers (SliceCast's 512 x 512 floats, 4 MB), which would
  // count against whichever row came first; later rows reuse what earlier ones freed.
  vtkSmartPointer<vtkRenderWindow> window = MakeWindow(nullptr, 512, 512, true);
  {
    auto small = vtkSmartPointer<vtkImageData>::New();
    small->DeepCopy(MakePhantom(16));
    const ScaleVolume warm{ "warm-up", small, Preset::PhantomSkin };
    for (bool shade : { false, true })
      for (MapperKind kind : { MapperKind::SliceCast, MapperKind::FixedPoint })
        Measure(window, warm, kind, 1, shade, 1);
  }
  std::ofstream jsonl(o.Output + "/scale.jsonl");
  std::vector<ScaleRow> rows;
  for (const ScaleVolume& v : volumes)
    for (bool shade : { false, true })
      for (int threads : o.Threads)
        for (MapperKind kind : { MapperKind::SliceCast, MapperKind::FixedPoint })
        {
          const ScaleRow r = Measure(window, v, kind, threads, shade, 6);
          rows.push_back(r);
          const nlohmann::ordered_json line = { { "volume", r.Volume }, { "mapper", r.Mapper },
            { "threads", r.Threads }, { "shade", r.Shade }, { "first_frame_ms", r.FirstMs },
            { "frame_ms", r.FrameMs }, { "edit_frame_ms", r.EditMs },
            { "extra_bytes_per_voxel", r.ExtraBytesPerVoxel } };
          jsonl << line.dump() << "\n";
          jsonl.flush();
          std::printf("   %s, %s, %d thread(s), %s: first %.0f ms, frames %.0f ms, after an edit "
                      "%.0f ms, %.2f bytes a voxel\n",
            r.Volume.c_str(), r.Shade ? "shaded" : "unshaded", r.Threads, r.Mapper.c_str(),
            r.FirstMs, r.FrameMs, r.EditMs, r.ExtraBytesPerVoxel);
          std::fflush(stdout);
        }
  std::ostringstream md;
  md << "\n### Scale and latency (512x512 window, perspective, 6 views from a fresh mapper)\n\n"
        "| volume | shading | threads | mapper | first frame ms | frame ms | first frame after an "
        "edit ms | memory beyond the volume, bytes a voxel |\n"
        "|---|---|---|---|---|---|---|---|\n";
  for (const ScaleRow& r : rows)
  {
    char line[320];
    std::snprintf(line, sizeof line, "| %s | %s | %d | %s | %.0f | %.0f | %.0f | %.2f |\n",
      r.Volume.c_str(), r.Shade ? "shaded" : "unshaded", r.Threads, r.Mapper.c_str(), r.FirstMs,
      r.FrameMs, r.EditMs, r.ExtraBytesPerVoxel);
    md << line;
  }
  std::ofstream(o.Output + "/scale.md") << md.str();
  std::cout << md.str();
  std::printf("wrote %s/scale.jsonl, scale.md\n", o.Output.c_str());
  return 0;
}

} // namespace slicecast
