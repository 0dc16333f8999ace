// One band's walk of the min-max octree, front to back, for the object-order renderer: what
// a band keeps, what the rays carry between slices, and the frame's progress and abort.
#pragma once

#include "ExtremeTiles.h"
#include "Frame.h"
#include "FrameCounters.h"
#include "Image.h"
#include "IntensityProjection.h"
#include "OpaqueRuns.h"
#include "RangeTree2D.h"
#include "RenderSettings.h"
#include "VolumeScene.h"

#include <atomic>
#include <functional>
#include <vector>

namespace slicecast
{

/// The state of one thread's band of image rows [Y0, Y1): the image-space structures of
/// early termination and intensity leaping, in band-local rows, and its counters. Each on
/// cache lines of its own: the threads' Bands lie side by side (ObjectOrderRenderer), and one
/// thread's counters would otherwise share a line with the next one's structures.
struct alignas(64) Band
{
  int Y0 = 0, Y1 = 0;
  RangeTree2D Opaque;
  OpaqueRuns Runs;
  ExtremeTiles Extremes; // maximum and minimum intensity
  FrameCounters Count;

  /// Pixel s of band row `row` takes no more samples: the range tree and the opaque runs
  /// learn it together.
  void Close(int s, int row)
  {
    this->Opaque.MarkOpaque(s, row);
    this->Runs.MarkOpaque(s, row);
  }
};

/// What a frame's rays carry from slice to slice besides their pixel's colour, per pixel of
/// the image (rows bottom to top); each band writes its own rows only.
struct RayState
{
  std::vector<RayTally> Tallies; // blend modes other than composite: per pixel (and channel)
  std::vector<int> PrevSlice;    // between slices: the ray's last slice sample's slice, or INT_MIN
  std::vector<int> PrevEntry;    // pre-integrated: that sample's table entry (-1: NaN)

  /// Sized and cleared for a frame of `frame` (its view's size) with `settings`.
  void Reset(const VolumeScene& scene, const Frame& frame, const RenderSettings& settings);
};

/// Progress and abort of one frame (RenderSettings::Progress), shared by its bands: the
/// bands finished so far and whether a report returned false, read by every thread; the last
/// fraction reported, for the calling thread only.
class FrameProgress
{
public:
  /// A new frame of `bands` bands, reporting to `settings.Progress` (none when it is empty).
  void Start(const RenderSettings& settings, int bands);
  bool Reporting() const { return this->Callback != nullptr; }
  /// Calling thread only: reports (bands done + position) / bands, `position` being its share
  /// of its current band (0 between bands), when the frame has moved on by a hundredth since
  /// the last report; a report that returns false stops the frame.
  void Report(double position);
  void BandDone() { this->Done.fetch_add(1, std::memory_order_relaxed); }
  bool Stopping() const { return this->Stop.load(std::memory_order_relaxed); }
  /// After every band: the closing report of 1, unless the frame was stopped; false when it was.
  bool Finish();

private:
  const std::function<bool(double)>* Callback = nullptr;
  int Bands = 1;
  double Reported = 0.0;
  std::atomic<int> Done{ 0 };
  std::atomic<bool> Stop{ false };
};

/// Walks the octree for one band (Traversal.cpp): the paper's Figure 5, every node front to
/// back, skipping empty, clipped, culled and opaque ones, rendering leaves slice segment by
/// slice segment into `image`. `caller`: the band runs on the thread that called Render, the
/// one that reports progress.
void WalkBand(const VolumeScene& scene, const RenderSettings& settings, const Frame& frame,
  RayState& rays, Band& band, FrameProgress& progress, bool caller, RGBAImage& image);

} // namespace slicecast
