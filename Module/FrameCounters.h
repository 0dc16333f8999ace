// What the accelerators did in a frame: nodes visited and skipped, samples, early exits.
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace slicecast
{

/// What the accelerators did in the last frame (pbrt's STAT_COUNTERs, per frame). Each band
/// of a frame counts into its own, and the frame's are their sum. ImageOrderRenderer fills
/// NodesVisited, NodesSkippedEmpty, Samples and PixelsTerminated only.
struct FrameCounters
{
  std::uint64_t NodesVisited = 0;          // octree nodes entered
  std::uint64_t NodesSkippedEmpty = 0;     // transparent over their whole entry range
  std::uint64_t NodesSkippedOpaque = 0;    // footprint already opaque (range-tree query, line B)
  std::uint64_t NodesSkippedIntensity = 0; // maximum/minimum: cannot change its footprint's pixels
  std::uint64_t NodesCulled = 0;           // footprint outside the image
  std::uint64_t NodesClipped = 0;          // wholly outside a clipping plane or the cropped regions
  std::uint64_t RangeQueries = 0;          // 2D range-tree queries
  std::uint64_t LeavesRendered = 0;        // leaves, or solid nodes rendered as one block
  std::uint64_t SliceSegments = 0;
  std::uint64_t SegmentsSkippedEmpty = 0; // a leaf's slices whose samples are all transparent
  std::uint64_t SegmentsNarrowed = 0;     // of the others, those cut to their pixels that may show
  std::uint64_t SegmentsMerged = 0;     // slice segments drawn for several leaves' (RenderLeafNode)
  std::uint64_t ScanlinesClosed = 0;    // rows of segments passed over: their columns all closed
  std::uint64_t Scanlines = 0;          // other rows of slice segments with at least one pixel
  std::uint64_t ScanlinesOpaque = 0;    // of those, rows whose pixels were all opaque already
  std::uint64_t Samples = 0;            // resampling points interpolated
  std::uint64_t SamplesTransparent = 0; // of those, samples whose opacity is zero
  std::uint64_t PixelsTerminated = 0;   // rays stopped early
  std::uint64_t PixelsAtGeometry = 0;   // rays stopped by opaque geometry (DepthLimits)

  /// Every counter, in the order above, with the name reports give it (ToString, the
  /// benchmark's JSON): the one list that sums, prints and exports them.
  struct Field
  {
    const char* Name;
    std::uint64_t FrameCounters::*Member;
  };
  static const std::array<Field, 19> Fields;

  /// "name=value" for every field, separated by spaces.
  std::string ToString() const;
  FrameCounters& operator+=(const FrameCounters& o);
};

} // namespace slicecast
