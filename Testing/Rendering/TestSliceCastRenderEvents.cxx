// The render events and abort on the Colin27 head in a window. Each frame invokes
// VolumeMapperRenderStartEvent, progress events with increasing fractions ending at 1, and
// VolumeMapperRenderEndEvent, in that order, on this thread. A progress observer that sets the
// window's AbortRender stops the frame: no progress after it, the end event still paired,
// nothing of the volume drawn, the level-of-detail state as before; the next frame is, pixel
// for pixel, the frame rendered before the abort.
//
// Usage: TestSliceCastRenderEvents COLIN27
#include "MapperComparison.h"
#include "SceneSetup.h"
#include "vtkSliceCastVolumeMapper.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>
#include <vtkVolume.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

namespace
{

int failures = 0;

void Check(bool ok, const std::string& what)
{
  std::printf("%s: %s\n", what.c_str(), ok ? "ok" : "FAIL");
  failures += ok ? 0 : 1;
}

// What the observers saw: 'S' start, 'P' progress, 'E' end, the fractions, and whether any
// event came on another thread. With AbortAt >= 0, the progress observer sets the window's
// AbortRender at the first fraction at or above it.
struct Log
{
  std::string Events;
  std::vector<double> Fractions;
  bool OtherThread = false;
  std::thread::id Main = std::this_thread::get_id();
  vtkRenderWindow* Window = nullptr;
  double AbortAt = -1.0;
  vtkSliceCastVolumeMapper* AbortMapper = nullptr; // set: abort with its AbortRender

  void Clear()
  {
    Events.clear();
    Fractions.clear();
  }
};

void Observe(vtkObject*, unsigned long event, void* client, void* call)
{
  Log& log = *static_cast<Log*>(client);
  log.OtherThread = log.OtherThread || std::this_thread::get_id() != log.Main;
  if (event == vtkCommand::VolumeMapperRenderStartEvent)
    log.Events += 'S';
  else if (event == vtkCommand::VolumeMapperRenderEndEvent)
    log.Events += 'E';
  else
  {
    const double fraction = *static_cast<double*>(call);
    log.Events += 'P';
    log.Fractions.push_back(fraction);
    if (log.AbortAt >= 0.0 && fraction >= log.AbortAt)
    {
      if (log.AbortMapper)
        log.AbortMapper->AbortRender();
      else
        log.Window->SetAbortRender(1);
    }
  }
}

// S P... E with increasing fractions in (0, 1], the last 1.
bool CompleteFrame(const Log& log, std::size_t minimumReports)
{
  const std::string expected = "S" + std::string(log.Fractions.size(), 'P') + "E";
  bool increasing = !log.Fractions.empty() && log.Fractions.front() > 0.0;
  for (std::size_t i = 1; i < log.Fractions.size(); ++i)
    increasing = increasing && log.Fractions[i] > log.Fractions[i - 1];
  return log.Events == expected && increasing && log.Fractions.back() == 1.0 &&
    log.Fractions.size() >= minimumReports && !log.OtherThread;
}

long Lit(const std::vector<unsigned char>& pixels)
{
  return static_cast<long>(
    std::count_if(pixels.begin(), pixels.end(), [](unsigned char c) { return c > 0; }));
}

} // namespace

int main(int argc, char* argv[])
{
  slicecast::testing::HeadScene head = slicecast::testing::MakeHeadScene(argc, argv);
  if (!head.Data)
  {
    return 1;
  }
  vtkSmartPointer<vtkRenderWindow> window = slicecast::MakeWindow(head.Volume, 263, 241, true);
  vtkRenderer* renderer = window->GetRenderers()->GetFirstRenderer();
  slicecast::SetupCamera(renderer, head.Volume, 30.0, 10.0, false);
  vtkSliceCastVolumeMapper* mapper = head.Mapper;
  Log log;
  log.Window = window;
  auto observer = vtkSmartPointer<vtkCallbackCommand>::New();
  observer->SetCallback(Observe);
  observer->SetClientData(&log);
  for (unsigned long event : { vtkCommand::VolumeMapperRenderStartEvent,
         vtkCommand::VolumeMapperRenderProgressEvent, vtkCommand::VolumeMapperRenderEndEvent })
    mapper->AddObserver(event, observer);

  // 1. Complete frames: one thread (progress follows the walk: many reports), then the
  // default thread count (one per hardware thread).
  mapper->SetNumberOfThreads(1);
  window->Render();
  const std::vector<unsigned char> normal = slicecast::ReadPixels(window);
  Check(CompleteFrame(log, 10) && Lit(normal) > 10000,
    "one thread: S, " + std::to_string(log.Fractions.size()) +
      " increasing progress events ending at 1, E");
  mapper->SetNumberOfThreads(0);
  log.Clear();
  window->Render();
  Check(CompleteFrame(log, 1) && slicecast::ReadPixels(window) == normal,
    "default threads: S, " + std::to_string(log.Fractions.size()) +
      " progress events ending at 1, E; same image");

  // The fixed-point mapper's estimates: the last frame's time, and the image sample distance
  // that would take a quarter of it (twice the last, 1).
  Check(mapper->GetEstimatedRenderTime(renderer, head.Volume) > 0.0f &&
      mapper->GetEstimatedRenderTime(renderer) == static_cast<float>(mapper->GetTimeToDraw()),
    "GetEstimatedRenderTime: the last frame's time");
  const float quarter = static_cast<float>(mapper->GetTimeToDraw() / 4.0);
  Check(std::abs(mapper->ComputeRequiredImageSampleDistance(quarter, renderer, head.Volume) -
          2.0f) < 1e-3f &&
      mapper->ComputeRequiredImageSampleDistance(1e9f, renderer) == 1.0f,
    "ComputeRequiredImageSampleDistance: 2 for a quarter of the time, 1 (the least) for ample");

  // 2. Aborted from the first progress event, then from one half way, with one thread and
  // with the default count, by the window's abort flag and by the mapper's AbortRender: the
  // frame stops there and draws no volume.
  for (int threads : { 1, 0 })
    for (double at : { 0.0, 0.5 })
      for (bool byMapper : { false, true })
      {
        const std::string what = std::string(threads == 1 ? "one thread" : "default threads") +
          ", abort at " + std::to_string(at).substr(0, 3) +
          (byMapper ? " by AbortRender" : " by the window");
        mapper->SetNumberOfThreads(threads);
        log.Clear();
        log.AbortAt = at;
        log.AbortMapper = byMapper ? mapper : nullptr;
        const double distance = mapper->GetLastImageSampleDistance();
        const double time = mapper->GetTimeToDraw();
        window->Render();
        log.AbortAt = -1.0;
        log.AbortMapper = nullptr;
        const std::vector<unsigned char> aborted = slicecast::ReadPixels(window);
        const std::size_t reports = log.Fractions.size();
        // With several threads the calling thread may, if the scheduler starves it, report
        // nothing before the last report, 1, which an abort then stops as well.
        const bool stoppedAtIt = reports >= 1 && log.Fractions.back() >= at &&
          (reports == 1 || log.Fractions[reports - 2] < at) &&
          (threads != 1 || log.Fractions.back() < 1.0);
        Check(log.Events == "S" + std::string(reports, 'P') + "E" && stoppedAtIt,
          what + ": S, progress up to the abort (" + std::to_string(reports) + " events, last " +
            std::to_string(reports ? log.Fractions.back() : -1.0) + "), E");
        Check(Lit(aborted) == 0, what + ": nothing of the volume drawn");
        Check(mapper->GetLastSampleCount() == 0 &&
            mapper->GetLastImageSampleDistance() == distance && mapper->GetTimeToDraw() == time,
          what + ": counters zero, LastImageSampleDistance and TimeToDraw as before");

        log.Clear();
        window->Render();
        Check(CompleteFrame(log, 1) && slicecast::ReadPixels(window) == normal,
          what + ": the next frame is complete and equals the frame before the abort");
      }

  // 3. Aborted in an interactive frame: its image sample distance is not kept.
  mapper->SetNumberOfThreads(1);
  window->SetDesiredUpdateRate(10000.0);
  for (int frame = 0; frame < 3; ++frame)
    window->Render();
  const double before = mapper->GetLastImageSampleDistance();
  log.AbortAt = 0.0;
  window->Render();
  log.AbortAt = -1.0;
  Check(before > 1.0 && mapper->GetLastImageSampleDistance() == before,
    "interactive abort: LastImageSampleDistance stays " + std::to_string(before));
  window->SetDesiredUpdateRate(0.0001);
  window->Render();
  Check(slicecast::ReadPixels(window) == normal,
    "the still frame after it equals the frame before the abort");
  return failures == 0 ? 0 : 1;
}
