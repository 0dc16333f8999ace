// The object-order traversal of the paper's Figure 5: one band's walk of the octree.
#include "Traversal.h"

#include "Compositors.h"
#include "SegmentScanner.h"

#include <algorithm>
#include <cassert>
#include <climits>
#include <cmath>
#include <limits>
#include <type_traits>

namespace slicecast
{

namespace
{

// Progress is reported when the frame has advanced by this share since the last report.
constexpr double ProgressStep = 0.01;

/// One band's walk of a frame, specialised on scalar type, interpolation and projection.
template <class T, Interpolation I, bool Perspective>
class Traversal
{
public:
  Traversal(const VolumeScene& scene, const RenderSettings& settings, const Frame& frame,
    RayState& rays, Band& band, FrameProgress& progress, bool caller, RGBAImage& image)
    : F(frame)
    , B(band)
    , View(frame.View)
    , Scene(scene)
    , Settings(settings)
    , Multi(scene.ChannelCount() > 1 && settings.Blend == BlendMode::Composite)
    , MultiExtreme(scene.ChannelCount() > 1 &&
        (settings.Blend == BlendMode::Maximum || settings.Blend == BlendMode::Minimum))
    , Leaping(!(MultiExtreme && scene.Components() == ComponentMode::Independent))
    , Between(frame.BetweenSlices())
    , Tree(Between ? scene.DilatedOctree() : scene.Octree())
    , Image(image)
    , Lookup(scene.Mapping())
    , Resampler(scene.GetVolume().Stride(frame.View.AxisU()),
        scene.GetVolume().Stride(frame.View.AxisV()),
        scene.GetVolume().Dimensions[frame.View.AxisU()],
        scene.GetVolume().Dimensions[frame.View.AxisV()], settings.Nearest)
    , Data(scene.GetVolume().First<T>())
    , Dims(scene.GetVolume().Dimensions)
    , SliceStride(scene.GetVolume().Stride(frame.View.Axis()))
    , LastInSlice((Dims[frame.View.AxisU()] - 1) * scene.GetVolume().Stride(frame.View.AxisU()) +
        (Dims[frame.View.AxisV()] - 1) * scene.GetVolume().Stride(frame.View.AxisV()))
    , VoxelCount(static_cast<std::ptrdiff_t>(scene.GetVolume().ElementsFromFirst()))
    // The AVX2 kernel addresses a slice with 32-bit offsets: slices of more than 2^31 voxels
    // (volumes far beyond memory today) take the scalar code.
    , FastRun(LastInSlice + VectorOverread<T>() < std::numeric_limits<std::int32_t>::max()
          ? ChooseSampleRun<T, I, Perspective>(settings.Instructions)
          : &SampleRun<T, I, Perspective>)
    , FastBetween(LastInSlice + VectorOverread<T>() < std::numeric_limits<std::int32_t>::max()
          ? ChooseSampleBetweenRun<T, I, Perspective>(settings.Instructions)
          : &SampleBetweenRun<T, I, Perspective>)
    , Projection(frame.Projection)
    , Path(MultiExtreme                            ? SamplePath::ChannelExtremes
          : settings.Blend != BlendMode::Composite ? SamplePath::Projection
          : Multi                                  ? SamplePath::Channels
          : Between                                ? SamplePath::Between
          : frame.Light.IsOn()                     ? SamplePath::Lit
                                                   : SamplePath::Plain)
    , Stride(frame.SlicesPerSample)
    , Compose(scene, settings, frame, rays, band, Resampler, Lookup, Leaping)
    , SkipSlices(
        !Multi && (settings.Blend == BlendMode::Composite || settings.Blend == BlendMode::Additive))
    , Progress(progress)
    , Reporting(progress.Reporting())
    , Caller(caller)
  {
    // Channels 1 ..: each read through its own lookup, at its component's offset from
    // channel 0's in the interleaved tuples.
    for (int k = 1; k < scene.ChannelCount() && (Multi || MultiExtreme); ++k)
    {
      this->Lookups.emplace_back(scene.ChannelMapping(k));
      this->Offsets[k] = scene.ChannelVolume(k).Component - scene.GetVolume().Component;
      this->MaxOffset = std::max(this->MaxOffset, this->Offsets[k]);
    }
    if (this->SkipSlices)
      scene.SliceEmptiness().Prepare(frame.View.Axis());
    // Narrowing (NarrowToVisible): not where pre-integration integrates a segment's way between
    // its two slices whatever the samples on them.
    this->Narrowing = this->SkipSlices && !frame.PreIntegrated;
    if (this->Narrowing)
      scene.VisibleCells().Prepare(frame.View.Axis());
    // Merged segments (RenderLeafNode): not with cropping, whose regions cut the leaves.
    this->MergeLeaves = this->SkipSlices && !settings.Crop.On;
  }

  void Run()
  {
    const int top = this->Tree.LevelCount() - 1;
    this->Visit(top, 0, 0, 0);
  }

private:
  // A slice segment before its scanlines: its rectangle of slice c, narrowed, and the rows
  // of the image it may cover (all rows, not the band's), depth inside as SegmentRows says.
  struct Segment
  {
    double U0, U1, V0, V1;
    int T0, T1;
    bool DepthInside;
  };

  // What RenderLeafNode weighs in deciding whether to draw segments as one, in units of a
  // pixel's samples on a slice: a segment's set-up, a scanline's, and the pixels a unit of
  // the slice's area covers (at the node's centre).
  struct MergeCost
  {
    double Segment, Row, PixelsPerArea;
  };
  // OSRayCasting(node, level): skip empty nodes, stop at opaque footprints, recurse front
  // to back, render leaves.
  void Visit(int level, int i, int j, int k)
  {
    const Checkpoint checkpoint(*this, level);
    if (checkpoint.Stop)
      return;
    FrameCounters& count = this->B.Count;
    EntryRange range;
    glm::ivec3 lo;
    PixelRect footprint;
    if (this->Test(level, i, j, k, range, lo, footprint) != Fate::Kept || this->Covered(footprint))
      return;
    const int size = this->Tree.NodeSize(level);
    // Maximum and minimum: nothing in the node goes beyond what its footprint's rays have.
    if (this->Projection.IsExtreme() && this->Leaping &&
      this->B.Extremes.CannotChange(footprint.X0, footprint.Y0, footprint.X1, footprint.Y1,
        range.Lo, range.Hi, this->MultiExtreme))
    {
      ++count.NodesSkippedIntensity;
      return;
    }
    // A leaf, or a node of solid leaves small enough to render as one block (MaxBlock).
    // (Rendering minified non-solid nodes whole, to save the per-segment work of their
    // children, took more time in transparent samples than it saved on the phantom.)
    // (Not for maximum and minimum intensity, whose skipping needs the finer nodes.)
    if (level == 0 ||
      (!this->Projection.IsExtreme() && size <= MaxBlock &&
        this->Scene.Solid().IsSolid(level, i, j, k)))
    {
      // A leaf's slices may be skipped one by one (LeafSliceRanges); a solid block's are not.
      this->CurrentLeaf = level == 0 ? this->Tree.LeafIndex(i, j, k) : NoLeaf;
      this->CurrentLo = lo;
      this->CurrentSlices = nullptr;
      this->CurrentCells = nullptr;
      this->RenderBlock(lo, size);
      return;
    }
    // A node of leaves: slice by slice across them, neighbouring leaves' segments merged.
    if (level == 1 && this->MergeLeaves)
    {
      const MergeCost cost = this->MergeCostOf(lo, size);
      if (cost.PixelsPerArea >= MergeFromPixels)
      {
        this->RenderLeafNode(i, j, k, lo, size, cost);
        return;
      }
    }
    // Children front to back: per axis, the side of the split the rays enter first.
    const int half = size / 2;
    const std::array<int, 3>& childDims = this->Tree.LevelDimensions(level - 1);
    int first[3];
    for (int a = 0; a < 3; ++a)
    {
      first[a] = this->View.LowerFirst(a, lo[a] + half) ? 0 : 1;
    }
    for (int dz = 0; dz < 2; ++dz)
    {
      const int ck = 2 * k + (dz ^ first[2]);
      if (ck >= childDims[2])
        continue;
      for (int dy = 0; dy < 2; ++dy)
      {
        const int cj = 2 * j + (dy ^ first[1]);
        if (cj >= childDims[1])
          continue;
        for (int dx = 0; dx < 2; ++dx)
        {
          const int ci = 2 * i + (dx ^ first[0]);
          if (ci < childDims[0])
          {
            this->Visit(level - 1, ci, cj, ck);
          }
        }
      }
    }
  }

  // Visit's tests of node (level, i, j, k) that need no rendering done before it: skipped
  // as empty or wholly clipped, or outside the band (each counted). Gives its range and first
  // voxel, and unless skipped its footprint in band rows.
  enum class Fate
  {
    Kept,
    Skipped, // empty or clipped: in no band
    Outside  // outside this band
  };
  Fate Test(int level, int i, int j, int k, EntryRange& range, glm::ivec3& lo, PixelRect& footprint)
  {
    FrameCounters& count = this->B.Count;
    ++count.NodesVisited;
    range = this->Tree.Node(level, i, j, k);
    // Transparent samples add nothing to a composite or additive ray; maximum, minimum and
    // average take every sample.
    // For maximum intensity a node is skipped when every entry up to its largest is
    // transparent: a ray whose maximum lies in it is transparent, and so is any smaller
    // maximum that skipping it leaves; for minimum intensity, every entry from its smallest up.
    const BlendMode blend = this->Settings.Blend;
    const OpacityRangeTable& empty = this->Scene.Emptiness();
    if (((blend == BlendMode::Composite || blend == BlendMode::Additive) &&
          (this->Multi ? this->Scene.IsTransparent(level, i, j, k)
                       : empty.IsTransparent(range.Lo, range.Hi))) ||
      (this->Leaping && blend == BlendMode::Maximum && empty.IsTransparent(0, range.Hi)) ||
      (this->Leaping && blend == BlendMode::Minimum &&
        empty.IsTransparent(range.Lo, this->Scene.Mapping().TableSize - 1)))
    {
      ++count.NodesSkippedEmpty;
      return Fate::Skipped;
    }
    const int size = this->Tree.NodeSize(level);
    lo = glm::ivec3(i * size, j * size, k * size);
    IndexBox box;
    for (int a = 0; a < 3; ++a)
    {
      box.Lo[a] = lo[a];
      box.Hi[a] = std::min(lo[a] + size, this->Dims[a] - 1);
    }
    if (this->WhollyClipped(box))
    {
      ++count.NodesClipped;
      return Fate::Skipped;
    }
    footprint = this->View.Footprint(box);
    footprint.Y0 = std::max(footprint.Y0, this->B.Y0) - this->B.Y0; // band rows
    footprint.Y1 = std::min(footprint.Y1, this->B.Y1) - this->B.Y0;
    if (footprint.IsEmpty())
    {
      ++count.NodesCulled;
      return Fate::Outside;
    }
    return Fate::Kept;
  }

  // Line (B), asked of leaves too: about a fifth of the leaves of a head behind its skin
  // are wholly covered by the time the walk reaches them, and a query costs far less than
  // scanning their slices' rows to find every pixel closed.
  bool Covered(const PixelRect& footprint)
  {
    if (!(this->Settings.EarlyTermination || this->Settings.DepthLimits))
      return false;
    FrameCounters& count = this->B.Count;
    ++count.RangeQueries;
    if (!this->B.Opaque.IsOpaque(footprint.X0, footprint.Y0, footprint.X1, footprint.Y1))
      return false;
    ++count.NodesSkippedOpaque;
    return true;
  }

  // A node of leaves (level 1) neither skipped nor solid, rendered slice by slice across its
  // leaves, as a solid block is: every ray meets the node's slices in order. On each slice,
  // each leaf's segment is found as the leaf's own walk finds it (skipped when transparent,
  // narrowed), and neighbouring leaves' segments are drawn as one, their bounding rectangle,
  // where the segment and the scanlines that saves cost more than the pixels it adds
  // (MergeCost). The pixels added lie in a leaf whose samples there are transparent (skipped
  // or narrowed away, as the Guide's Emptiness inside a leaf says), and each pixel of the
  // slice lies in one leaf: the image is the one the leaves' walks draw one by one.
  //
  // What is drawn as one depends on the leaves' segments only, not on the band: a leaf
  // outside the band, or whose footprint is covered (asked at its first slice, once the
  // slices before it in the node are drawn, as the walk asks the leaves it reaches), still
  // has its segments found and merged, though not drawn alone; its pixels in a merged
  // segment are outside the band or closed. So the samples do not depend on the bands.
  void RenderLeafNode(int i, int j, int k, const glm::ivec3& lo, int size, const MergeCost& cost)
  {
    const int L = this->Tree.LeafSize();
    const int a = this->View.Axis(), au = this->View.AxisU(), av = this->View.AxisV();
    struct Leaf
    {
      std::size_t Index;
      glm::ivec3 Lo;
      PixelRect Footprint;
      int Cell; // its place in the node's slice: u + 2 v, each 0 or 1
      double U0, U1, V0, V1;
      bool Inside; // in the band
      bool Drawn;  // in the band, not covered
      const std::uint8_t* Slices;
      const std::uint8_t* Cells;
    };
    // The node's leaves that are neither empty nor clipped, by their half along the axis, in
    // the walk's order.
    Leaf leaves[2][4];
    int counts[2] = { 0, 0 };
    bool started[2] = { false, false };
    const int node[3] = { i, j, k };
    const std::array<int, 3>& childDims = this->Tree.LevelDimensions(0);
    int first[3];
    for (int d = 0; d < 3; ++d)
      first[d] = this->View.LowerFirst(d, lo[d] + L) ? 0 : 1;
    for (int dz = 0; dz < 2; ++dz)
      for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx)
        {
          const int child[3] = { 2 * i + (dx ^ first[0]), 2 * j + (dy ^ first[1]),
            2 * k + (dz ^ first[2]) };
          if (child[0] >= childDims[0] || child[1] >= childDims[1] || child[2] >= childDims[2])
            continue;
          EntryRange range;
          glm::ivec3 leafLo;
          PixelRect footprint;
          const Fate fate = this->Test(0, child[0], child[1], child[2], range, leafLo, footprint);
          const double u0 = leafLo[au], u1 = std::min(leafLo[au] + L, this->Dims[au] - 1);
          const double v0 = leafLo[av], v1 = std::min(leafLo[av] + L, this->Dims[av] - 1);
          if (fate == Fate::Skipped || !(u0 < u1 && v0 < v1))
            continue;
          const int h = child[a] - 2 * node[a];
          leaves[h][counts[h]++] = { this->Tree.LeafIndex(child[0], child[1], child[2]), leafLo,
            footprint, (child[au] - 2 * node[au]) + 2 * (child[av] - 2 * node[av]), u0, u1, v0, v1,
            fate == Fate::Kept, false, nullptr, nullptr };
        }
    if (counts[0] + counts[1] == 0)
      return;
    const int c0 = lo[a], c1 = std::min(lo[a] + size, this->Dims[a]);
    auto slice = [&](int c, int dir) {
      const int h = (c - c0) / L;
      if (!started[h])
      {
        started[h] = true;
        for (int n = 0; n < counts[h]; ++n)
        {
          Leaf& leaf = leaves[h][n];
          leaf.Drawn = leaf.Inside && !this->Covered(leaf.Footprint);
          if (leaf.Drawn)
          {
            ++this->B.Count.LeavesRendered;
            this->Prefetch(leaf.Lo, L);
          }
        }
      }
      Segment segments[4];
      bool found[4] = { false, false, false, false }, drawn[4] = { false, false, false, false };
      for (int n = 0; n < counts[h]; ++n)
      {
        Leaf& leaf = leaves[h][n];
        this->CurrentLeaf = leaf.Index;
        this->CurrentLo = leaf.Lo;
        this->CurrentSlices = leaf.Slices;
        this->CurrentCells = leaf.Cells;
        found[leaf.Cell] =
          this->FindSegment(c, dir, leaf.U0, leaf.U1, leaf.V0, leaf.V1, segments[leaf.Cell]);
        drawn[leaf.Cell] = leaf.Drawn;
        leaf.Slices = this->CurrentSlices;
        leaf.Cells = this->CurrentCells;
      }
      this->DrawMerged(c, dir, segments, found, drawn, cost);
    };
    this->ForSlices(c0, c1, slice);
  }

  static constexpr double SegmentSetUp = 40.0, RowSetUp = 8.0; // against a slice sample's 1
  // Nodes whose slices cover fewer pixels than their area in voxels are walked leaf by leaf:
  // there a segment holds a few pixels, and finding what to merge cost more than it saved
  // (the phantom, minified to a third of a pixel a voxel).
  static constexpr double MergeFromPixels = 1.0;

  // The costs for a node of `size` voxels from `lo`: its slices' pixels per unit of area from
  // the projection of the node's centre and its steps along u and v; a pixel's samples, and
  // so the set-ups against them, by the frame's samples a spacing.
  MergeCost MergeCostOf(const glm::ivec3& lo, int size) const
  {
    const int au = this->View.AxisU(), av = this->View.AxisV();
    glm::dvec4 centre(0.0, 0.0, 0.0, 1.0);
    for (int d = 0; d < 3; ++d)
      centre[d] = lo[d] + 0.5 * size;
    const glm::dmat4& P = this->View.IndexToDisplay();
    auto pixel = [&](const glm::dvec4& q) {
      const glm::dvec4 p = P * q;
      return glm::dvec2(p.x / p.w, p.y / p.w);
    };
    glm::dvec4 alongU = centre, alongV = centre;
    alongU[au] += 1.0;
    alongV[av] += 1.0;
    const glm::dvec2 o = pixel(centre), eu = pixel(alongU) - o, ev = pixel(alongV) - o;
    double area = std::abs(eu.x * ev.y - eu.y * ev.x);
    if (!std::isfinite(area))
      area = 0.0;
    const double samples = this->Between ? this->F.SamplesPerSlice : 1.0;
    return { SegmentSetUp / samples, RowSetUp / samples, area };
  }

  // Draws slice c's segments of a node's four leaves (by their cell, u + 2 v; those found),
  // neighbours along u, along v or all four as one where that costs less. A segment is
  // drawn alone only when its leaf is drawn, one of several when any of theirs is.
  void DrawMerged(int c, int dir, const Segment* segments, const bool* found, const bool* drawn,
    const MergeCost& cost)
  {
    auto costOf = [&](const Segment& s) {
      return cost.Segment + cost.Row * (s.T1 - s.T0) +
        cost.PixelsPerArea * (s.U1 - s.U0) * (s.V1 - s.V0);
    };
    struct Group
    {
      Segment Bound; // of its found segments
      int Found = 0;
      bool Drawn = false;    // any of theirs
      double Separate = 0.0; // their costs, drawn one by one
    };
    // The group of the cells listed (a pair, or all four).
    auto group = [&](const int* cells, int count) {
      Group g;
      for (int n = 0; n < count; ++n)
      {
        const int cell = cells[n];
        if (!found[cell])
          continue;
        const Segment& s = segments[cell];
        g.Separate += costOf(s);
        g.Drawn = g.Drawn || drawn[cell];
        if (g.Found++ == 0)
          g.Bound = s;
        else
          g.Bound.U0 = std::min(g.Bound.U0, s.U0), g.Bound.U1 = std::max(g.Bound.U1, s.U1),
          g.Bound.V0 = std::min(g.Bound.V0, s.V0), g.Bound.V1 = std::max(g.Bound.V1, s.V1);
      }
      if (g.Found > 1)
        g.Bound.DepthInside = this->View.SegmentRows(
          c, g.Bound.U0, g.Bound.U1, g.Bound.V0, g.Bound.V1, g.Bound.T0, g.Bound.T1);
      return g;
    };
    auto draw = [&](const Segment& s, bool isDrawn, bool merged = false) {
      if (isDrawn && this->ScanSegment(c, dir, s) && merged)
        ++this->B.Count.SegmentsMerged;
    };
    static constexpr int four[4] = { 0, 1, 2, 3 };
    const Group all = group(four, 4);
    if (all.Found == 0)
      return;
    if (all.Found == 1)
    {
      for (int cell = 0; cell < 4; ++cell)
        if (found[cell])
          draw(segments[cell], drawn[cell]);
      return;
    }
    // Pairs along u ({0, 1}, {2, 3}) or along v ({0, 2}, {1, 3}), each merged or not.
    static constexpr int cells[2][2][2] = { { { 0, 1 }, { 2, 3 } }, { { 0, 2 }, { 1, 3 } } };
    Group pairs[2][2];
    bool merge[2][2];
    double total[2] = { 0.0, 0.0 };
    for (int way = 0; way < 2; ++way)
      for (int g = 0; g < 2; ++g)
      {
        pairs[way][g] = group(cells[way][g], 2);
        const Group& p = pairs[way][g];
        merge[way][g] = p.Found > 1 && costOf(p.Bound) < p.Separate;
        total[way] += merge[way][g] ? costOf(p.Bound) : p.Separate;
      }
    const double whole = costOf(all.Bound);
    if (all.Found > 2 && whole < total[0] && whole < total[1])
    {
      draw(all.Bound, all.Drawn, true);
      return;
    }
    const int way = total[0] <= total[1] ? 0 : 1;
    for (int g = 0; g < 2; ++g)
    {
      if (merge[way][g])
      {
        draw(pairs[way][g].Bound, pairs[way][g].Drawn, true);
        continue;
      }
      for (const int cell : cells[way][g])
        if (found[cell])
          draw(segments[cell], drawn[cell]);
    }
  }

  // A block's slice segments, front to back: a leaf, or a solid node of `size` voxels; with
  // cropping, the parts of it in each drawn region, front to back.
  void RenderBlock(const glm::ivec3& lo, int size)
  {
    ++this->B.Count.LeavesRendered;
    const int L = size;
    const int a = this->View.Axis(), au = this->View.AxisU(), av = this->View.AxisV();
    const double u0 = lo[au], u1 = std::min(lo[au] + L, this->Dims[au] - 1);
    const double v0 = lo[av], v1 = std::min(lo[av] + L, this->Dims[av] - 1);
    if (!(u0 < u1 && v0 < v1))
    {
      return;
    }
    const int c0 = lo[a], c1 = std::min(lo[a] + L, this->Dims[a]); // slices [c0, c1)
    this->Prefetch(lo, size);
    const Cropping& crop = this->Settings.Crop;
    if (!crop.On)
    {
      this->RenderBox(c0, c1, u0, u1, v0, v1);
      return;
    }
    // The block's range along each index axis (slices as whole numbers), cut by the region
    // planes into up to three pieces, put in front-to-back order: a grid of boxes, and the
    // nested loops below visit it front to back for every ray, as the octree's children.
    struct Piece
    {
      int Region;
      double From, To;
    };
    Piece pieces[3][3];
    int counts[3] = { 0, 0, 0 };
    double from[3], to[3];
    from[a] = c0, to[a] = c1, from[au] = u0, to[au] = u1, from[av] = v0, to[av] = v1;
    for (int axis = 0; axis < 3; ++axis)
    {
      for (int r = 0; r < 3; ++r)
      {
        double f = from[axis], e = to[axis];
        crop.Clip(axis, r, f, e);
        if (axis == a) // slices c with f <= c < e
          f = std::ceil(f), e = std::ceil(e);
        if (f < e)
          pieces[axis][counts[axis]++] = { r, f, e };
      }
      auto key = [&](const Piece& p) {
        if (!Perspective)
          return this->View.Direction()[axis] > 0.0 ? p.From : -p.From;
        const double eye = this->View.Eye()[axis];
        return eye < p.From ? p.From - eye : (eye >= p.To ? eye - p.To : -1.0);
      };
      std::stable_sort(pieces[axis], pieces[axis] + counts[axis],
        [&](const Piece& x, const Piece& y) { return key(x) < key(y); });
    }
    for (int i = 0; i < counts[2]; ++i)
      for (int j = 0; j < counts[1]; ++j)
        for (int k = 0; k < counts[0]; ++k)
        {
          const Piece* p[3] = { &pieces[0][k], &pieces[1][j], &pieces[2][i] };
          if (!crop.Drawn(p[0]->Region, p[1]->Region, p[2]->Region))
            continue;
          this->RenderBox(static_cast<int>(p[a]->From), static_cast<int>(p[a]->To), p[au]->From,
            p[au]->To, p[av]->From, p[av]->To);
        }
  }

  // The slice segments of a box: slices [c0, c1), [u0, u1) x [v0, v1) on each, front to back
  // (ForSlices).
  void RenderBox(int c0, int c1, double u0, double u1, double v0, double v1)
  {
    this->ForSlices(c0, c1, [&](int c, int dir) { this->RenderSegment(c, dir, u0, u1, v0, v1); });
  }

  // Calls slice(c, dir) for slices [c0, c1) front to back, dir the side the rays come from.
  // For perspective the slices on the far side of the eye plane go outward from it in both
  // directions; each ray meets only one side. With a slice stride k, only the slices that are
  // multiples of k.
  template <class Slice>
  void ForSlices(int c0, int c1, Slice&& slice)
  {
    const int a = this->View.Axis();
    const int k = this->Stride;
    auto up = [k](int c) { return (c + k - 1) / k * k; };      // c >= 0
    auto down = [k](int c) { return c < 0 ? -k : c / k * k; }; // c >= -1
    // Slices [split, c1) go up, then [c0, split) down: for perspective, split is the first
    // slice at or beyond the eye plane (clamped in double: the eye may be far away).
    int split;
    if (!Perspective)
      split = this->View.Direction()[a] > 0.0 ? c0 : c1;
    else
      split = static_cast<int>(std::clamp(std::ceil(this->View.Eye()[a]), double(c0), double(c1)));
    for (int c = up(split); c < c1; c += k)
      slice(c, 1);
    for (int c = down(split - 1); c >= c0; c -= k)
      slice(c, -1);
  }

  // Whether the box lies wholly outside one clipping plane: the plane's largest value over
  // the box, term by term, is below zero by more than round-off, so that no point the
  // scanner would keep is lost.
  bool WhollyClipped(const IndexBox& box) const
  {
    const Cropping& crop = this->Settings.Crop;
    if (crop.On)
    {
      // The regions the closed box touches along each axis (one more at a plane it ends on).
      int first[3], last[3];
      for (int axis = 0; axis < 3; ++axis)
      {
        first[axis] = crop.Region(axis, box.Lo[axis]);
        last[axis] = crop.Region(axis, box.Hi[axis]);
      }
      bool any = false;
      for (int k = first[2]; k <= last[2] && !any; ++k)
        for (int j = first[1]; j <= last[1] && !any; ++j)
          for (int i = first[0]; i <= last[0] && !any; ++i)
            any = crop.Drawn(i, j, k);
      if (!any)
        return true;
    }
    const int axes[3] = { this->View.Axis(), this->View.AxisU(), this->View.AxisV() };
    for (const glm::dvec4& p : this->F.Planes)
    {
      double most = p.w, scale = std::abs(p.w);
      for (int k = 0; k < 3; ++k)
      {
        const double lo = p[k] * box.Lo[axes[k]], hi = p[k] * box.Hi[axes[k]];
        most += std::max(lo, hi);
        scale += std::max(std::abs(lo), std::abs(hi));
      }
      if (most < -1e-9 * scale)
        return true;
    }
    return false;
  }

  // Asks for the cache lines of the leaf's voxels, its (L + 1)^3 block, all at once: the
  // slices then read them in an order (one plane after another, across x rows) that the
  // hardware prefetcher does not foresee, and each miss would otherwise wait alone.
  void Prefetch(const glm::ivec3& lo, int L)
  {
    if (L > 16)
      return; // a large block's lines would not all stay in the cache until it is read
    const glm::ivec3 hi =
      glm::min(lo + L, glm::ivec3(this->Dims[0], this->Dims[1], this->Dims[2]) - 1);
    const Volume& volume = this->Scene.GetVolume();
    const std::ptrdiff_t sx = volume.Stride(0), sy = volume.Stride(1), sz = volume.Stride(2);
    const std::ptrdiff_t vy = this->Dims[0],
                         vz = std::ptrdiff_t(this->Dims[0]) * this->Dims[1]; // voxels
    for (int z = lo.z; z <= hi.z; ++z)
      for (int y = lo.y; y <= hi.y; ++y)
      {
        const T* row = this->Data + z * sz + y * sy;
        __builtin_prefetch(row + lo.x * sx);
        __builtin_prefetch(row + hi.x * sx);
        if (this->F.Light.IsOn()) // and its gradients
        {
          const std::ptrdiff_t at = z * vz + y * vy;
          __builtin_prefetch(this->F.Light.Normals + at + lo.x);
          __builtin_prefetch(this->F.Light.Normals + at + hi.x);
          __builtin_prefetch(this->F.Light.Magnitudes + at + lo.x);
        }
      }
  }

  // Line (A): the rays of non-opaque pixels that cross slice c in [u0, u1) x [v0, v1), whose
  // rays go from slice c - dir to c. Per scanline: the pixels of the segment, split into runs
  // of open pixels; per run, the resampling and lookup for all its pixels at once (eight at a
  // time with AVX2), then classification and compositing pixel by pixel.
  void RenderSegment(int c, int dir, double u0, double u1, double v0, double v1)
  {
    Segment segment;
    if (this->FindSegment(c, dir, u0, u1, v0, v1, segment))
      this->ScanSegment(c, dir, segment);
  }

  // The current block's segment [u0, u1) x [v0, v1) of slice c, false when it is skipped
  // as transparent (counted): a leaf's slice that LeafSliceRanges finds transparent, or
  // whose narrowing leaves nothing.
  bool FindSegment(int c, int dir, double u0, double u1, double v0, double v1, Segment& out)
  {
    FrameCounters& count = this->B.Count;
    if (this->SkipSlices && this->CurrentLeaf != NoLeaf && this->TransparentSlice(c, dir))
    {
      ++count.SegmentsSkippedEmpty;
      return false;
    }
    int t0, t1;
    bool depthInside = this->View.SegmentRows(c, u0, u1, v0, v1, t0, t1);
    // A segment of many rows, narrowed to its pixels whose samples may be visible (the rows
    // counted over the whole image, so that what is left out does not depend on the bands).
    if (this->SkipSlices && this->CurrentLeaf != NoLeaf && t1 - t0 >= NarrowFromRows)
    {
      const double whole[4] = { u0, u1, v0, v1 };
      if (!this->NarrowToVisible(c, dir, u0, u1, v0, v1))
      {
        ++count.SegmentsSkippedEmpty;
        return false;
      }
      if (u0 != whole[0] || u1 != whole[1] || v0 != whole[2] || v1 != whole[3])
      {
        ++count.SegmentsNarrowed;
        depthInside = this->View.SegmentRows(c, u0, u1, v0, v1, t0, t1);
      }
    }
    out = { u0, u1, v0, v1, t0, t1, depthInside };
    return true;
  }

  // The segment's scanlines in the band; false when it has no rows there.
  bool ScanSegment(int c, int dir, const Segment& segment)
  {
    FrameCounters& count = this->B.Count;
    const double u0 = segment.U0, u1 = segment.U1, v0 = segment.V0, v1 = segment.V1;
    const bool depthInside = segment.DepthInside;
    const int t0 = std::max(segment.T0, this->B.Y0), t1 = std::min(segment.T1, this->B.Y1);
    if (t0 >= t1)
      return false;
    ++count.SliceSegments;
    const SliceMap& slice = this->View.Slice(c);
    const T* plane = this->Data + c * this->SliceStride;
    const SampleRunFunction<T, I, Perspective> sampleRun =
      c * this->SliceStride + this->LastInSlice + VectorOverread<T>() + this->MaxOffset <
        this->VoxelCount
      ? this->FastRun
      : &SampleRun<T, I, Perspective>;
    // The samples between slices read slice c - dir too.
    const SampleBetweenRunFunction<T, I, Perspective> betweenRun =
      std::max(c, c - dir) * this->SliceStride + this->LastInSlice + VectorOverread<T>() <
        this->VoxelCount
      ? this->FastBetween
      : &SampleBetweenRun<T, I, Perspective>;
    const int width = this->View.Width();
    // Pixels close when their rays meet opaque geometry, or can change no more (all but the
    // average: see Composite and Project).
    const bool saturate = this->Settings.Blend != BlendMode::Average;
    const bool closing =
      (this->Settings.EarlyTermination && saturate) || this->Settings.DepthLimits;
    RunSamples& samples = this->Compose.Samples;
    const SegmentScanner<Perspective> scanner(
      slice, width, u0, u1, v0, v1, depthInside, SliceClipping::Of(this->F.Planes, c));
    // Rows whose pixels in the segment's columns are all closed are passed over before the
    // scanner's interval is found: a fifth of a frame's rows on the CT head, most of them in
    // solid blocks behind its skin.
    // (Not for segments of a few rows, as under minification, where finding the columns cost
    // more than the rows it passes over.)
    const bool passOver = closing && t1 - t0 >= PassOverFromRows;
    int x0 = 0, x1 = width;
    if (passOver)
    {
      int rows[2];
      this->View.SegmentRows(c, u0, u1, v0, v1, rows[0], rows[1], &x0, &x1);
    }
    for (int t = t0; t < t1; ++t)
    {
      if (passOver && this->B.Runs.NextOpen(x0, t - this->B.Y0) >= x1)
      {
        ++count.ScanlinesClosed;
        continue;
      }
      int s0, s1;
      scanner.Interval(t, s0, s1);
      if (s0 >= s1)
        continue;
      ++count.Scanlines;
      const RowPoints points(slice, t, Perspective);
      glm::vec4* pixels = &this->Image.At(0, t);
      const float* units = Perspective ? &this->F.PixelUnits[std::size_t(t) * width] : nullptr;
      const int bandRow = t - this->B.Y0;
      if (this->Settings.DepthLimits)
        this->StopAtGeometry(slice.Z.Row(t), t, s0, s1, bandRow);
      int s = closing ? this->B.Runs.NextOpen(s0, bandRow) : s0;
      if (s >= s1)
        ++count.ScanlinesOpaque;
      while (s < s1)
      {
        const int end = closing ? this->B.Runs.OpenRunEnd(s, s1, bandRow) : s1;
        for (int first = s; first < end; first += RunSamples::Chunk)
        {
          const int n = std::min(RunSamples::Chunk, end - first);
          // A run of a few pixels, as most are under minification, takes the scalar kernel
          // (the same bits): the vector one gathers eight lanes whatever n is.
          const SampleRunFunction<T, I, Perspective> run =
            n < VectorFromPixels ? &SampleRun<T, I, Perspective> : sampleRun;
          const SampleBetweenRunFunction<T, I, Perspective> between =
            n < VectorFromPixels ? &SampleBetweenRun<T, I, Perspective> : betweenRun;
          switch (this->Path)
          {
            case SamplePath::Plain:
              run(this->Resampler, this->Lookup, plane, points, first, n, samples.Entries, nullptr);
              this->Compose.template Composite<false>(first, n, pixels, units, bandRow, points, 0);
              break;
            case SamplePath::Lit:
              run(this->Resampler, this->Lookup, plane, points, first, n, samples.Entries, nullptr);
              this->Compose.template Composite<true>(
                first, n, pixels, units, bandRow, points, c * this->SliceStride);
              break;
            case SamplePath::Between:
              run(this->Resampler, this->Lookup, plane, points, first, n, samples.Entries, nullptr);
              this->BetweenSlices(c, dir, t, first, n, pixels, units, bandRow, points, between);
              break;
            case SamplePath::Channels:
              this->SampleChannels(run, plane, points, first, n);
              this->Compose.Channels(
                first, n, pixels, units, bandRow, points, c * this->SliceStride);
              break;
            case SamplePath::Projection:
              run(this->Resampler, this->Lookup, plane, points, first, n, samples.Entries,
                samples.Values);
              this->Compose.Project(first, n, t, units, bandRow);
              break;
            case SamplePath::ChannelExtremes:
              this->SampleChannels(run, plane, points, first, n);
              this->Compose.ProjectChannels(first, n, t, bandRow);
              break;
          }
        }
        s = end < s1 ? this->B.Runs.NextOpen(end, bandRow) : s1;
      }
    }
    return true;
  }

  // The table entries that the samples of each cell of a slice can take: per cell
  // [U0, U0 + W) x [V0, V0 + H) of the slice (the square between voxels (u, v) and (u + 1,
  // v + 1), whose four voxels a sample in it reads), the least and the greatest entry of
  // those voxels. The entries are monotone in the value, so these bound the entry of every
  // value interpolated in the cell.
  static constexpr int CellGrid = 16; // cells along u and v at most
  // Segments of fewer rows are not narrowed: under about a pixel a voxel the scan of their
  // cells cost more than their samples (measured when every frame scanned them).
  static constexpr int NarrowFromRows = 10;
  static constexpr int PassOverFromRows = 4; // ScanSegment's closed rows
  // Runs of fewer pixels take the scalar kernels (ScanSegment): a vector group costs about
  // four scalar samples, whatever number of its eight lanes are used.
  static constexpr int VectorFromPixels = 4;
  struct SliceCells
  {
    std::size_t Leaf = NoLeaf;
    int Slice = INT_MIN, U0 = 0, V0 = 0, W = 0, H = 0;
    std::int16_t Lo[CellGrid * CellGrid], Hi[CellGrid * CellGrid];

    bool Holds(std::size_t leaf, int slice, int u0, int v0, int w, int h) const
    {
      return this->Leaf == leaf && this->Slice == slice && this->U0 == u0 && this->V0 == v0 &&
        this->W == w && this->H == h;
    }
  };

  void FindCells(int c, int u0, int v0, int w, int h, SliceCells& out)
  {
    const std::ptrdiff_t su = this->Resampler.StrideOfU(), sv = this->Resampler.StrideOfV();
    const T* plane = this->Data + c * this->SliceStride;
    std::int16_t entries[(CellGrid + 1) * (CellGrid + 1)];
    const int across = w + 1;
    for (int y = 0; y <= h; ++y)
    {
      const T* row = plane + (v0 + y) * sv + u0 * su;
      std::int16_t* e = &entries[y * across];
      for (int x = 0; x <= w; ++x)
        e[x] = static_cast<std::int16_t>(
          this->Lookup.template operator()<T>(static_cast<float>(row[x * su])));
    }
    for (int y = 0; y < h; ++y)
    {
      const std::int16_t* e = &entries[y * across];
      std::int16_t* lo = &out.Lo[y * CellGrid];
      std::int16_t* hi = &out.Hi[y * CellGrid];
      for (int x = 0; x < w; ++x)
      {
        lo[x] = std::min(std::min(e[x], e[x + 1]), std::min(e[x + across], e[x + across + 1]));
        hi[x] = std::max(std::max(e[x], e[x + 1]), std::max(e[x + across], e[x + across + 1]));
      }
    }
    out.Leaf = this->CurrentLeaf;
    out.Slice = c;
    out.U0 = u0, out.V0 = v0, out.W = w, out.H = h;
  }

  // Narrows the current leaf's segment [u0, u1) x [v0, v1) of slice c to the rectangle of the
  // pixels whose samples may be visible, false when none may be. A pixel's samples are its
  // sample on slice c and, with samples between slices, those between slices c - dir and c,
  // at the points of its ray from slice c back towards c - dir; each is transparent when
  // every entry its cell's voxels can give (on both slices for the samples between them) is
  // transparent. The pixels left out are those whose ray meets no cell with a visible entry,
  // as the segments skipped whole (TransparentSlice) are: the image is the same. The cells'
  // rectangles come from LeafVisibleCells, built on a leaf's first narrowed segment along the
  // axis and kept across frames; a segment whose samples can read cells outside the leaf's
  // region there (a perspective ray far off the axis) scans its own. The Guide (Emptiness
  // inside a leaf) has the measurements, and those of NarrowFromRows.
  bool NarrowToVisible(int c, int dir, double& u0, double& u1, double& v0, double& v1)
  {
    const int a = this->View.Axis(), au = this->View.AxisU(), av = this->View.AxisV();
    // With samples between slices, those of slices c - dir and c; else slice c's alone.
    const bool pair = this->Between;
    if (!this->Narrowing || (pair && (c - dir < 0 || c - dir >= this->Dims[a])))
      return true;
    // Where a ray from the point (u, v) of slice c meets slice c - dir: (u, v) + (du, dv)
    // (parallel), or (u, v) + k ((u, v) - eye) (perspective), in the slice's index units.
    // (Zero with one sample per slice: only the points on slice c.)
    double du = 0.0, dv = 0.0, k = 0.0;
    const glm::dvec3& eye = this->View.Eye();
    if (pair && Perspective)
    {
      k = -dir / (c - eye[a]);
      if (!(1.0 + k > 0.0) || !std::isfinite(k)) // the eye between the two slices
        return true;
    }
    else if (pair)
    {
      const SliceMap &here = this->View.Slice(c), &there = this->View.Slice(c - dir);
      du = there.U.Row(0).At0 - here.U.Row(0).At0;
      dv = there.V.Row(0).At0 - here.V.Row(0).At0;
    }
    const int lastU = this->Resampler.LastOfU(), lastV = this->Resampler.LastOfV();
    if (lastU < 1 || lastV < 1)
      return true;
    // The cells a sample of the segment's pixels can read: their points on slice c lie in
    // the segment up to round-off, those between slices up to the way to slice c - dir.
    auto reach = [](double lo, double hi, double shiftLo, double shiftHi, int last, int& first,
                   int& end) {
      first =
        std::clamp(static_cast<int>(std::floor(lo + std::min(0.0, shiftLo))) - 1, 0, last - 1);
      end = std::clamp(static_cast<int>(std::floor(hi + std::max(0.0, shiftHi))) + 1, 0, last - 1);
    };
    int cu0, cu1, cv0, cv1;
    if (Perspective)
    {
      const double ku0 = k * (u0 - eye[au]), ku1 = k * (u1 - eye[au]);
      const double kv0 = k * (v0 - eye[av]), kv1 = k * (v1 - eye[av]);
      reach(u0, u1, std::min(ku0, ku1), std::max(ku0, ku1), lastU, cu0, cu1);
      reach(v0, v1, std::min(kv0, kv1), std::max(kv0, kv1), lastV, cv0, cv1);
    }
    else
    {
      reach(u0, u1, du, du, lastU, cu0, cu1);
      reach(v0, v1, dv, dv, lastV, cv0, cv1);
    }
    // The cells with a visible entry, [x0, x1] x [y0, y1]: from the leaf's rectangles where
    // those cells lie in its region (LeafVisibleCells), else scanned here.
    int x0 = INT_MAX, x1 = INT_MIN, y0 = INT_MAX, y1 = INT_MIN;
    const int L = this->Tree.LeafSize(), M = LeafVisibleCells::Margin;
    const int ru0 = std::max(this->CurrentLo[au] - M, 0),
              ru1 = std::min(this->CurrentLo[au] + L + M, lastU - 1);
    const int rv0 = std::max(this->CurrentLo[av] - M, 0),
              rv1 = std::min(this->CurrentLo[av] + L + M, lastV - 1);
    if (cu0 >= ru0 && cu1 <= ru1 && cv0 >= rv0 && cv1 <= rv1)
    {
      if (!this->CurrentCells)
        this->CurrentCells = this->LeafCells(ru0, ru1, rv0, rv1);
      // The rectangle of the region's visible cells, cut to those the samples can read.
      const CellRect r = pair
        ? LeafVisibleCells::Pair(
            this->CurrentCells, std::min(c, c - dir) - (this->CurrentLo[a] - 1))
        : this->Scene.VisibleCells().Slice(this->CurrentCells, c - this->CurrentLo[a]);
      if (!r.IsEmpty())
      {
        x0 = std::max(ru0 + r.X0, cu0), x1 = std::min(ru0 + r.X1, cu1);
        y0 = std::max(rv0 + r.Y0, cv0), y1 = std::min(rv0 + r.Y1, cv1);
      }
    }
    else
    {
      const int w = cu1 - cu0 + 1, h = cv1 - cv0 + 1;
      if (w > CellGrid || h > CellGrid)
        return true;
      // Slice c - dir's cells are kept from the call before, which rendered that slice of the
      // leaf; slice c's are kept for the next.
      SliceCells& here = this->Cells[this->CellsNext];
      SliceCells& there = pair ? this->Cells[1 - this->CellsNext] : here;
      if (pair && !there.Holds(this->CurrentLeaf, c - dir, cu0, cv0, w, h))
        this->FindCells(c - dir, cu0, cv0, w, h, there);
      this->FindCells(c, cu0, cv0, w, h, here);
      this->CellsNext = 1 - this->CellsNext;
      const CellRect r = this->VisibleCellsOf(here, there);
      if (!r.IsEmpty())
        x0 = cu0 + r.X0, x1 = cu0 + r.X1, y0 = cv0 + r.Y0, y1 = cv0 + r.Y1;
    }
    if (x0 > x1 || y0 > y1)
      return false;
    // Those cells' rectangle, a hundredth of a voxel wider than round-off could move a point;
    // unbounded on a side where it reaches the volume's edge, whose cells take the points
    // beyond it too (the stencil is clamped).
    constexpr double Margin = 0.01;
    const double bx0 = x0 == 0 ? -HUGE_VAL : x0 - Margin;
    const double bx1 = x1 == lastU - 1 ? HUGE_VAL : x1 + 1 + Margin;
    const double by0 = y0 == 0 ? -HUGE_VAL : y0 - Margin;
    const double by1 = y1 == lastV - 1 ? HUGE_VAL : y1 + 1 + Margin;
    // The points of slice c whose way back to slice c - dir meets the rectangle: the
    // rectangle moved back along the rays, each corner on its ray from its place on slice c
    // (where the way starts) to its place as seen from slice c - dir; their bounds.
    auto back = [&](double x, double e, double shift) {
      if (!std::isfinite(x))
        return x;
      return Perspective ? e + (x - e) / (1.0 + k) : x - shift;
    };
    const double bu0 = back(bx0, eye[au], du), bu1 = back(bx1, eye[au], du);
    const double bv0 = back(by0, eye[av], dv), bv1 = back(by1, eye[av], dv);
    u0 = std::max(u0, std::min(bx0, bu0));
    u1 = std::min(u1, std::max(bx1, bu1));
    v0 = std::max(v0, std::min(by0, bv0));
    v1 = std::min(v1, std::max(by1, bv1));
    return u0 < u1 && v0 < v1;
  }

  // The rectangle, in cells of the two slices' window, of the cells with a visible entry on
  // either: the range of a cell's voxels on both, widened by one entry each way as the
  // octree's ranges are (interpolation's round-off), is not transparent.
  CellRect VisibleCellsOf(const SliceCells& here, const SliceCells& there) const
  {
    const int lastEntry = this->Scene.Mapping().TableSize - 1;
    const OpacityRangeTable& empty = this->Scene.Emptiness();
    CellRect r{ INT_MAX, INT_MIN, INT_MAX, INT_MIN };
    for (int y = 0; y < here.H; ++y)
      for (int x = 0; x < here.W; ++x)
      {
        const int i = y * CellGrid + x;
        const int lo = std::min(here.Lo[i], there.Lo[i]), hi = std::max(here.Hi[i], there.Hi[i]);
        if (!empty.IsTransparent(std::max(lo - 1, 0), std::min(hi + 1, lastEntry)))
          r.X0 = std::min(r.X0, x), r.X1 = std::max(r.X1, x), r.Y0 = std::min(r.Y0, y),
          r.Y1 = std::max(r.Y1, y);
      }
    return r;
  }

  // The current leaf's rectangles along the view's axis (LeafVisibleCells), of its region
  // [ru0, ru1] x [rv0, rv1] of cells, built here on their first use (or awaited from the
  // thread that is building them): per pair of neighbouring slices its segments sample
  // between, the cells with a visible entry on either.
  const std::uint8_t* LeafCells(int ru0, int ru1, int rv0, int rv1)
  {
    return this->Scene.VisibleCells().Obtain(
      this->View.Axis(), this->CurrentLeaf, [&] { this->BuildLeafCells(ru0, ru1, rv0, rv1); });
  }

  // LeafCells' record of the current leaf, written; the caller claimed it.
  void BuildLeafCells(int ru0, int ru1, int rv0, int rv1)
  {
    LeafVisibleCells& cells = this->Scene.VisibleCells();
    const int a = this->View.Axis();
    const int L = this->Tree.LeafSize(), c0 = this->CurrentLo[a];
    const int w = ru1 - ru0 + 1, h = rv1 - rv0 + 1;
    assert(w <= CellGrid && h <= CellGrid);
    // Pair p is slices c0 - 1 + p and c0 + p, slice q slice c0 + q: each slice's cells found
    // once, the upper slice's kept as the next pair's lower one. (No rectangle, for the pairs
    // and slices outside the volume, which the walks do not ask for.)
    SliceCells slices[2];
    for (int p = 0; p <= L; ++p)
    {
      const int lower = c0 - 1 + p, upper = c0 + p;
      SliceCells& low = slices[p % 2];
      SliceCells& high = slices[(p + 1) % 2];
      CellRect pair, slice;
      if (upper < this->Dims[a])
      {
        this->FindCells(upper, ru0, rv0, w, h, high);
        if (p < L)
          slice = this->VisibleCellsOf(high, high);
        if (lower >= 0)
        {
          if (!low.Holds(this->CurrentLeaf, lower, ru0, rv0, w, h))
            this->FindCells(lower, ru0, rv0, w, h, low);
          pair = this->VisibleCellsOf(high, low);
        }
      }
      cells.StorePair(a, this->CurrentLeaf, p, pair);
      if (p < L)
        cells.StoreSlice(a, this->CurrentLeaf, p, slice);
    }
  }

  // Whether every sample of the current leaf's slice c is transparent: its range, and with
  // samples between slices the range from the least entry of slice c and slice c - dir to the
  // greatest, slice c - dir's in this leaf or in the next one along the axis, whose range for
  // that slice covers the same widened box (LeafSliceRanges). A sample between the slices
  // interpolates voxels of both, so it may take any entry between theirs: a step from air on
  // one slice to bone on the next crosses the skin's entries, which neither slice holds.
  bool TransparentSlice(int c, int dir)
  {
    if (!this->CurrentSlices)
      this->CurrentSlices = this->LeafSlices(this->CurrentLeaf);
    const int L = this->Tree.LeafSize();
    const int q = c - c / L * L; // the slice within the leaf (c >= 0)
    const LeafSliceRanges& ranges = this->Scene.SliceEmptiness();
    const OpacityRangeTable& empty = this->Scene.Emptiness();
    if (!ranges.IsTransparent(empty, this->CurrentSlices, q))
      return false;
    if (!this->Between)
      return true;
    const int p = q - dir;
    const std::uint8_t* before = this->CurrentSlices;
    if (p < 0 || p >= L)
    {
      // The slice before is the last (or first) of the neighbouring leaf; a ray that enters
      // the volume at slice c has no samples before it.
      if (c - dir < 0 || c - dir >= this->Dims[this->View.Axis()])
        return false;
      const std::size_t axisStep = this->Tree.LeafStep(this->View.Axis());
      before =
        this->LeafSlices(dir > 0 ? this->CurrentLeaf - axisStep : this->CurrentLeaf + axisStep);
    }
    const EntryRange here = ranges.SliceEntries(this->CurrentSlices, q);
    const EntryRange there = ranges.SliceEntries(before, p < 0 ? L - 1 : (p >= L ? 0 : p));
    if (here.Lo > here.Hi || there.Lo > there.Hi) // a slice of NaN voxels alone
      return there.Lo > there.Hi || empty.IsTransparent(there.Lo, there.Hi);
    return empty.IsTransparent(std::min(here.Lo, there.Lo), std::max(here.Hi, there.Hi));
  }

  // Leaf `leaf`'s slice ranges along the view's axis, built here on their first use (or
  // awaited from the thread that is building them).
  const std::uint8_t* LeafSlices(std::size_t leaf)
  {
    return this->Scene.SliceEmptiness().Obtain(
      this->View.Axis(), leaf, [&] { this->BuildLeafSlices(leaf); });
  }

  // LeafSlices' record of leaf `leaf`, written; the caller claimed it.
  void BuildLeafSlices(std::size_t leaf)
  {
    LeafSliceRanges& ranges = this->Scene.SliceEmptiness();
    const int a = this->View.Axis(), au = this->View.AxisU(), av = this->View.AxisV();
    // The leaf's index and box: slices [c0, c0 + L) along a, and its closed box widened by
    // one voxel in the slice's plane (NodeStretch's margin of 1) along u and v.
    const int L = this->Tree.LeafSize();
    const std::array<int, 3> index = this->Tree.LeafCoordinates(leaf);
    const int uFirst = std::max(index[au] * L - 1, 0),
              uLast = std::min(index[au] * L + L + 1, this->Dims[au] - 1);
    const int vFirst = std::max(index[av] * L - 1, 0),
              vLast = std::min(index[av] * L + L + 1, this->Dims[av] - 1);
    const Volume& volume = this->Scene.GetVolume();
    const ScalarMapping& mapping = this->Scene.Mapping();
    const std::ptrdiff_t sa = volume.Stride(a), su = volume.Stride(au), sv = volume.Stride(av);
    EntryRange slices[8];
    assert(L <= 8 && "VolumeScene takes leaves of 2, 4 or 8");
    for (int q = 0; q < L; ++q)
    {
      const int c = index[a] * L + q;
      VoxelExtremes<T> slice;
      if (c < this->Dims[a])
        for (int v = vFirst; v <= vLast; ++v)
          slice.AddRow(this->Data + c * sa + v * sv + uFirst * su, su, uLast - uFirst + 1);
      slices[q] = slice.Entries(mapping);
    }
    ranges.Store(a, leaf, slices);
  }

  // The compositor of samples between slices for the frame: lit or not, pre-integrated or
  // not, two samples per spacing or any number.
  void BetweenSlices(int c, int dir, int t, int first, int n, glm::vec4* pixels, const float* units,
    int bandRow, const RowPoints& points, SampleBetweenRunFunction<T, I, Perspective> run)
  {
    const bool lit = this->F.Light.IsOn(), two = this->F.SamplesPerSlice == 2;
    if (this->F.PreIntegrated && lit)
      this->Compose.template Between<true, false, true>(
        c, dir, t, first, n, pixels, units, bandRow, points, run);
    else if (this->F.PreIntegrated)
      this->Compose.template Between<false, false, true>(
        c, dir, t, first, n, pixels, units, bandRow, points, run);
    else if (lit && two)
      this->Compose.template Between<true, true>(
        c, dir, t, first, n, pixels, units, bandRow, points, run);
    else if (lit)
      this->Compose.template Between<true, false>(
        c, dir, t, first, n, pixels, units, bandRow, points, run);
    else if (two)
      this->Compose.template Between<false, true>(
        c, dir, t, first, n, pixels, units, bandRow, points, run);
    else
      this->Compose.template Between<false, false>(
        c, dir, t, first, n, pixels, units, bandRow, points, run);
  }

  // Closes the open pixels of [s0, s1) on row t whose slice point (depth z) lies beyond the
  // geometry in front of them: their rays stop there, before this slice's samples.
  void StopAtGeometry(const ScanlineForm& z, int t, int s0, int s1, int bandRow)
  {
    const float* limits = this->Settings.DepthLimits + std::size_t(t) * this->View.Width();
    for (int s = this->B.Runs.NextOpen(s0, bandRow); s < s1;
         s = this->B.Runs.NextOpen(s + 1, bandRow))
    {
      if (z.At(s) > limits[s])
      {
        ++this->B.Count.PixelsAtGeometry;
        this->B.Close(s, bandRow);
      }
    }
  }

  // Every channel's entries and values of pixels [first, first + n) of a row.
  void SampleChannels(SampleRunFunction<T, I, Perspective> sampleRun, const T* plane,
    const RowPoints& points, int first, int n)
  {
    RunSamples& samples = this->Compose.Samples;
    sampleRun(
      this->Resampler, this->Lookup, plane, points, first, n, samples.Entries, samples.Values);
    for (int k = 1; k < this->Scene.ChannelCount(); ++k)
      sampleRun(this->Resampler, this->Lookups[k - 1], plane + this->Offsets[k], points, first, n,
        samples.ChannelEntries[k - 1], samples.ChannelValues[k - 1]);
  }

  // Solid nodes of up to this many voxels a side are rendered as one block. On the CT head at
  // 512x512 (leaves of 8) this cut the scanlines of a frame from 408 k to 292 k and the time
  // by about a tenth; 64 saved few more scanlines and lost range-tree culling, and leaves of
  // 4 with blocks of 16 to 64 were no faster.
  static constexpr int MaxBlock = 32;

  // Emptiness inside leaves (LeafSliceRanges): whether it applies (composite or additive, one
  // component), the leaf being rendered (NoLeaf for a solid block) and its slices' ranges.
  static constexpr std::size_t NoLeaf = ~std::size_t(0);
  // NarrowToVisible: the cells of the last two slices it scanned, the next to fill.
  SliceCells Cells[2];
  int CellsNext = 0;
  bool Narrowing = false;   // NarrowToVisible applies
  bool MergeLeaves = false; // RenderLeafNode applies
  std::size_t CurrentLeaf = NoLeaf;
  glm::ivec3 CurrentLo{ 0 }; // its first voxel
  const std::uint8_t* CurrentSlices = nullptr;
  const std::uint8_t* CurrentCells = nullptr; // its rectangles (LeafVisibleCells), once asked

  // Several components: channels 1 ..'s lookups and offsets.
  std::vector<EntryLookup> Lookups;
  std::ptrdiff_t Offsets[4] = { 0, 0, 0, 0 };
  std::ptrdiff_t MaxOffset = 0;

  const Frame& F;
  Band& B;
  const ViewSetup& View;
  const VolumeScene& Scene;
  const RenderSettings& Settings;
  // What a run of a scanline's samples goes through, decided once a frame.
  enum class SamplePath
  {
    Plain,          // one component, composite
    Lit,            // one component, composite, shading or gradient opacity
    Between,        // one component, composite, samples between slices
    Channels,       // several components, composite
    Projection,     // one component, the other blend modes
    ChannelExtremes // several components, maximum or minimum
  };
  const bool Multi;        // several components, composited
  const bool MultiExtreme; // several components, maximum or minimum intensity (ChannelExtremes)
  // Maximum and minimum: space leaping and closing by channel 0's entries (not for several
  // independent components, each of which has its own extreme).
  const bool Leaping;
  const bool Between; // samples between slices (composite, one component)
  const MinMaxOctree& Tree;
  RGBAImage& Image;
  const EntryLookup Lookup;
  const SliceResampler<T, I> Resampler;
  const T* Data;
  const std::array<int, 3> Dims;
  const std::ptrdiff_t SliceStride;
  // The offset of a slice's last voxel from its first, and the volume's size: slices whose
  // last voxel is within VectorOverread of the end take the scalar kernel.
  const std::ptrdiff_t LastInSlice;
  const std::ptrdiff_t VoxelCount;
  const SampleRunFunction<T, I, Perspective> FastRun;
  const SampleBetweenRunFunction<T, I, Perspective> FastBetween;
  const IntensityProjection Projection;
  const SamplePath Path;
  const int Stride; // slices per sample (Frame::SlicesPerSample)
  // The run's samples and what they do to their pixels.
  Compositors<T, I, Perspective> Compose;
  const bool SkipSlices;

  // Progress and abort between nodes (RenderSettings::Progress). The walk's position in its
  // band: each node stands for an eighth of its parent's share, whether it is rendered or
  // skipped. The calling thread's walk reports (bands done + position) / bands; every walk
  // stops at its next node once a report has returned false.
  FrameProgress& Progress;
  const bool Reporting;
  const bool Caller; // the band runs on the thread that called Render
  double Position = 0.0;
  struct Checkpoint
  {
    Checkpoint(Traversal& t, int level)
      : Walk(t)
      , Start(t.Position)
      , Share(t.Reporting ? std::ldexp(1.0, -3 * (t.Tree.LevelCount() - 1 - level)) : 0.0)
      , Stop(t.Reporting && t.StopHere())
    {
    }
    ~Checkpoint() { Walk.Position = Start + Share; }
    Traversal& Walk;
    const double Start, Share;
    const bool Stop;
  };
  bool StopHere()
  {
    if (this->Caller)
      this->Progress.Report(this->Position);
    return this->Progress.Stopping();
  }
};

} // namespace

void RayState::Reset(const VolumeScene& scene, const Frame& frame, const RenderSettings& settings)
{
  const std::size_t pixels = std::size_t(frame.View.Width()) * frame.View.Height();
  if (settings.Blend != BlendMode::Composite)
  {
    this->Tallies.assign(pixels * (frame.Extremes ? scene.ChannelCount() : 1), RayTally{});
  }
  if (frame.BetweenSlices())
  {
    this->PrevSlice.assign(pixels, INT_MIN);
  }
  if (frame.PreIntegrated)
  {
    this->PrevEntry.assign(pixels, -1);
  }
}

void FrameProgress::Start(const RenderSettings& settings, int bands)
{
  this->Callback = settings.Progress ? &settings.Progress : nullptr;
  this->Bands = bands;
  this->Reported = 0.0;
  this->Done.store(0);
  this->Stop.store(false);
}

void FrameProgress::Report(double position)
{
  if (this->Stopping())
    return;
  const double done = (this->Done.load(std::memory_order_relaxed) + position) / this->Bands;
  if (done >= this->Reported + ProgressStep && done < 1.0)
  {
    this->Reported = done;
    if (!(*this->Callback)(done))
      this->Stop.store(true, std::memory_order_relaxed);
  }
}

bool FrameProgress::Finish()
{
  if (this->Callback && !this->Stopping() && !(*this->Callback)(1.0))
    this->Stop.store(true);
  return !this->Stop.load();
}

void WalkBand(const VolumeScene& scene, const RenderSettings& settings, const Frame& frame,
  RayState& rays, Band& band, FrameProgress& progress, bool caller, RGBAImage& image)
{
  // The walk's instance for the scalar type, the interpolation and the projection.
  auto walk = [&](auto tag, auto interpolation, auto perspective) {
    Traversal<decltype(tag), decltype(interpolation)::value, decltype(perspective)::value>(
      scene, settings, frame, rays, band, progress, caller, image)
      .Run();
  };
  using Linear = std::integral_constant<Interpolation, Interpolation::Linear>;
  using Nearest = std::integral_constant<Interpolation, Interpolation::Nearest>;
  DispatchScalarType(scene.GetVolume().Type, [&](auto tag) {
    const bool linear = settings.Interpolate == Interpolation::Linear;
    if (frame.View.IsParallel())
      linear ? walk(tag, Linear{}, std::false_type{}) : walk(tag, Nearest{}, std::false_type{});
    else
      linear ? walk(tag, Linear{}, std::true_type{}) : walk(tag, Nearest{}, std::true_type{});
  });
}

} // namespace slicecast
