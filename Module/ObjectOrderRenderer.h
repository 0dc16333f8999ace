// The engine's renderer: object-order ray casting with 2D resampling (Lee and Ihm 2000).
#pragma once

#include "FrameCounters.h"
#include "Image.h"
#include "RenderSettings.h"
#include "ViewSetup.h"
#include "VolumeScene.h"

#include <memory>

namespace slicecast
{

/// Object-order ray casting with 2D resampling (Lee and Ihm 2000): walks the octree once,
/// front to back; at each leaf visits its slice segments front to back, finds per scanline
/// the pixels whose rays cross the segment, resamples them in 2D and composites. Early ray
/// termination is kept in object order by a 2D range tree of opaque pixels, queried with
/// the footprint of every node the walk reaches (leaves too), and by skipping opaque runs
/// along scanlines.
///
/// Per frame: the Frame (view, tables, lights, planes) is prepared once, then the image is
/// cut into bands of rows (Traversal.h), each walked on its own thread, culling nodes whose
/// footprint misses it, with its own range tree and opaque runs. A pixel's samples and their
/// order do not depend on the bands, so neither does the image. One Render at a time per
/// renderer. Memory per frame is reused (no allocation in steady state).
class ObjectOrderRenderer
{
public:
  ObjectOrderRenderer();
  ~ObjectOrderRenderer();
  ObjectOrderRenderer(const ObjectOrderRenderer&) = delete;
  ObjectOrderRenderer& operator=(const ObjectOrderRenderer&) = delete;

  /// Renders the scene into `image` (resized to the camera's size). Returns false, leaving
  /// the image transparent, when the scene is not ready, the camera is degenerate or
  /// RenderSettings::Progress stopped the frame (Aborted()).
  bool Render(const VolumeScene& scene, const Camera& camera, const RenderSettings& settings,
    RGBAImage& image);
  /// Whether RenderSettings::Progress stopped the last frame.
  bool Aborted() const { return this->Stopped; }
  const FrameCounters& Counters() const { return this->Count; }
  /// The last frame's view (principal axis, slices).
  const ViewSetup& View() const;
  /// The last frame's sampling (Frame::SamplesPerSlice and SlicesPerSample).
  int SamplesPerSlice() const;
  int SlicesPerSample() const;

private:
  struct State; // the frame, its rays' state, its bands and their threads (Traversal.h)
  std::unique_ptr<State> Current;
  FrameCounters Count;
  bool Stopped = false;
};

} // namespace slicecast
