// The object-order renderer's frame: prepare it, cut it into bands, walk them on the pool's
// threads, gather their counters and finish the pixels.
#include "ObjectOrderRenderer.h"

#include "Frame.h"
#include "Traversal.h"
#include "WorkerPool.h"

#include <algorithm>
#include <vector>

namespace slicecast
{

struct ObjectOrderRenderer::State
{
  Frame Prepared;
  RayState Rays;
  FrameProgress Progress;
  WorkerPool Pool;
  std::vector<Band> Bands; // one per thread
};

ObjectOrderRenderer::ObjectOrderRenderer()
  : Current(std::make_unique<State>())
{
}

ObjectOrderRenderer::~ObjectOrderRenderer() = default;

const ViewSetup& ObjectOrderRenderer::View() const
{
  return this->Current->Prepared.View;
}

int ObjectOrderRenderer::SamplesPerSlice() const
{
  return this->Current->Prepared.SamplesPerSlice;
}

int ObjectOrderRenderer::SlicesPerSample() const
{
  return this->Current->Prepared.SlicesPerSample;
}

bool ObjectOrderRenderer::Render(
  const VolumeScene& scene, const Camera& camera, const RenderSettings& settings, RGBAImage& image)
{
  State& state = *this->Current;
  Frame& frame = state.Prepared;
  this->Count = FrameCounters{};
  this->Stopped = false;
  image.Reset(std::max(camera.Width, 0), std::max(camera.Height, 0));
  // 1. The frame: view, tables, lights, planes; the rays' per-pixel state.
  if (!frame.Prepare(scene, camera, settings))
  {
    return false;
  }
  const int w = camera.Width, h = camera.Height;
  state.Rays.Reset(scene, frame, settings);

  // 2. Bands: one per thread and frame when single-threaded; otherwise about eight per thread
  // (handed out as threads free up), at least 16 rows each, since a node that straddles
  // bands is visited once per band. The image's busy rows lie together, and a thread that
  // takes the last busy band leaves the others waiting: two threads at 512x512 (the CT head
  // and Colin27, parallel and perspective) were busy 91 to 98 % of a frame's time with four
  // bands each, 95 to 98 % with eight, 98 to 99.6 % with sixteen; the frame's instructions
  // grew by 0.8 % with eight and 2.3 % with sixteen (callgrind, the CT head in perspective).
  const int threads = frame.Threads;
  state.Pool.SetThreadCount(threads);
  state.Bands.resize(threads);
  const int bandRows = threads == 1 ? h : std::max(16, (h + 8 * threads - 1) / (8 * threads));
  const int bandCount = (h + bandRows - 1) / bandRows;
  state.Progress.Start(settings, bandCount);
  auto renderBand = [&](int index, int thread) {
    if (state.Progress.Stopping())
      return;
    Band& band = state.Bands[thread];
    band.Y0 = index * bandRows;
    band.Y1 = std::min(h, band.Y0 + bandRows);
    if (settings.EarlyTermination || settings.DepthLimits)
    {
      band.Opaque.Reset(w, band.Y1 - band.Y0);
      band.Runs.Reset(w, band.Y1 - band.Y0);
    }
    if (settings.Blend == BlendMode::Maximum || settings.Blend == BlendMode::Minimum)
    {
      band.Extremes.Reset(w, band.Y1 - band.Y0, settings.Blend == BlendMode::Maximum);
    }
    if (!camera.Parallel)
    {
      frame.ComputePixelUnits(band.Y0, band.Y1);
    }
    WalkBand(scene, settings, frame, state.Rays, band, state.Progress, thread == 0, image);
    state.Progress.BandDone();
  };
  for (Band& band : state.Bands)
  {
    band.Count = FrameCounters{};
  }
  // 3. The walk. The calling thread reports from its own bands (Traversal's checkpoints) and,
  // once none is left for it, while it waits for the workers.
  if (state.Progress.Reporting())
    state.Pool.Run(bandCount, renderBand, [&] { state.Progress.Report(0.0); });
  else
    state.Pool.Run(bandCount, renderBand);
  if (!state.Progress.Finish())
  {
    // Stopped: nothing of the frame is kept (the next frame starts afresh in any case).
    this->Stopped = true;
    image.Reset(w, h);
    return false;
  }

  // 4. The counters, and the pixels of the blend modes that tally per ray.
  for (const Band& band : state.Bands)
  {
    this->Count += band.Count;
  }
  if (settings.Blend != BlendMode::Composite)
  {
    const std::vector<RayTally>& tallies = state.Rays.Tallies;
    for (std::size_t p = 0; p < image.Pixels.size(); ++p)
    {
      image.Pixels[p] = frame.Extremes
        ? frame.Extremes->Pixel(&tallies[p * frame.Extremes->Count()])
        : frame.Projection.Pixel(tallies[p]);
    }
  }
  return true;
}

} // namespace slicecast
