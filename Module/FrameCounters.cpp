#include "FrameCounters.h"

#include <sstream>

namespace slicecast
{

const std::array<FrameCounters::Field, 19> FrameCounters::Fields = { {
  { "nodes_visited", &FrameCounters::NodesVisited },
  { "skipped_empty", &FrameCounters::NodesSkippedEmpty },
  { "skipped_opaque", &FrameCounters::NodesSkippedOpaque },
  { "skipped_intensity", &FrameCounters::NodesSkippedIntensity },
  { "culled", &FrameCounters::NodesCulled },
  { "clipped", &FrameCounters::NodesClipped },
  { "range_queries", &FrameCounters::RangeQueries },
  { "leaves", &FrameCounters::LeavesRendered },
  { "slice_segments", &FrameCounters::SliceSegments },
  { "segments_skipped_empty", &FrameCounters::SegmentsSkippedEmpty },
  { "segments_narrowed", &FrameCounters::SegmentsNarrowed },
  { "segments_merged", &FrameCounters::SegmentsMerged },
  { "scanlines_closed", &FrameCounters::ScanlinesClosed },
  { "scanlines", &FrameCounters::Scanlines },
  { "scanlines_opaque", &FrameCounters::ScanlinesOpaque },
  { "samples", &FrameCounters::Samples },
  { "samples_transparent", &FrameCounters::SamplesTransparent },
  { "pixels_terminated", &FrameCounters::PixelsTerminated },
  { "pixels_at_geometry", &FrameCounters::PixelsAtGeometry },
} };
// A counter added to the struct but not to the list would be neither summed nor reported.
static_assert(
  sizeof(FrameCounters) == 19 * sizeof(std::uint64_t), "every counter is in FrameCounters::Fields");

std::string FrameCounters::ToString() const
{
  std::ostringstream os;
  for (const Field& f : Fields)
    os << (&f == &Fields[0] ? "" : " ") << f.Name << '=' << this->*f.Member;
  return os.str();
}

FrameCounters& FrameCounters::operator+=(const FrameCounters& o)
{
  for (const Field& f : Fields)
    this->*f.Member += o.*f.Member;
  return *this;
}

} // namespace slicecast
