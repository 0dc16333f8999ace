// The object-order traversal of the paper's Figure 5.
#include "Renderer.h"
#include "SegmentScanner.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace slicecast
{

namespace
{

// The slices a sample stands for (RenderSettings::SliceStride; 1 with MidSlices).
int SlicesPerSample(const RenderSettings& settings)
{
  return settings.MidSlices ? 1 : std::max(1, settings.SliceStride);
}

// Progress is reported when the frame has advanced by this share since the last report.
constexpr double ProgressStep = 0.01;

} // namespace

/// One frame's walk, specialised on scalar type, interpolation and projection.
template <class T, Interpolation I, bool Perspective>
class Traversal
{
public:
  Traversal(ObjectOrderRenderer& r, ObjectOrderRenderer::Band& band, const VolumeScene& scene,
    const RenderSettings& settings, RGBAImage& image)
    : R(r)
    , B(band)
    , View(r.Setup)
    , Scene(scene)
    , Settings(settings)
    , Multi(scene.ChannelCount() > 1 && settings.Blend == BlendMode::Composite)
    , MultiExtreme(scene.ChannelCount() > 1 &&
        (settings.Blend == BlendMode::Maximum || settings.Blend == BlendMode::Minimum))
    , Leaping(!(MultiExtreme && scene.Components() == ComponentMode::Independent))
    , Mid(settings.MidSlices && settings.Blend == BlendMode::Composite && !Multi)
    , Tree(Mid ? scene.DilatedOctree() : scene.Octree())
    , Image(image)
    , Lookup(scene.Mapping())
    , Resampler(scene.GetVolume().Stride(r.Setup.AxisU()), scene.GetVolume().Stride(r.Setup.AxisV()),
        scene.GetVolume().Dimensions[r.Setup.AxisU()], scene.GetVolume().Dimensions[r.Setup.AxisV()],
        settings.Nearest)
    , Data(scene.GetVolume().First<T>())
    , Dims(scene.GetVolume().Dimensions)
    , SliceStride(scene.GetVolume().Stride(r.Setup.Axis()))
    , LastInSlice((Dims[r.Setup.AxisU()] - 1) * scene.GetVolume().Stride(r.Setup.AxisU()) +
        (Dims[r.Setup.AxisV()] - 1) * scene.GetVolume().Stride(r.Setup.AxisV()))
    , VoxelCount(static_cast<std::ptrdiff_t>(scene.GetVolume().ElementsFromFirst()))
    // The AVX2 kernel addresses a slice with 32-bit offsets: slices of more than 2^31 voxels
    // (volumes far beyond memory today) take the scalar code.
    , FastRun(LastInSlice + VectorOverread<T>() < std::numeric_limits<std::int32_t>::max()
          ? ChooseSampleRun<T, I, Perspective>(settings.Instructions)
          : &SampleRun<T, I, Perspective>)
    , CorrectOpacity(ChooseCorrectRun(settings.Instructions))
    , Projection(settings.Blend, scene.Transfer(), scene.Mapping(), settings.AverageLo, settings.AverageHi)
    , Path(MultiExtreme                            ? SamplePath::ChannelExtremes
          : settings.Blend != BlendMode::Composite ? SamplePath::Projection
          : Multi                                  ? SamplePath::Channels
          : Mid                                    ? SamplePath::Mid
          : r.Light.IsOn()                         ? SamplePath::Lit
                                                   : SamplePath::Plain)
  {
    // Channels 1 ..: each read through its own lookup, at its component's offset from
    // channel 0's in the interleaved tuples.
    for (int k = 1; k < scene.ChannelCount() && (Multi || MultiExtreme); ++k)
    {
      this->Lookups.emplace_back(scene.ChannelMapping(k));
      this->Offsets[k] = scene.ChannelVolume(k).Component - scene.GetVolume().Component;
      this->MaxOffset = std::max(this->MaxOffset, this->Offsets[k]);
    }
  }

  void Run()
  {
    const int top = this->Tree.LevelCount() - 1;
    this->Visit(top, 0, 0, 0);
  }

private:
  // OSRayCasting(node, level): skip empty nodes, stop at opaque footprints, recurse front
  // to back, render leaves.
  void Visit(int level, int i, int j, int k)
  {
    const Checkpoint checkpoint(*this, level);
    if (checkpoint.Stop)
      return;
    FrameCounters& count = this->B.Count;
    ++count.NodesVisited;
    const EntryRange& range = this->Tree.Node(level, i, j, k);
    // Transparent samples add nothing to a composite or additive ray; maximum, minimum and
    // average take every sample.
    // For maximum intensity a node is skipped when every entry up to its largest is
    // transparent: a ray whose maximum lies in it is transparent, and so is any smaller
    // maximum that skipping it leaves; for minimum intensity, every entry from its smallest up.
    const BlendMode blend = this->Settings.Blend;
    const OpacityRangeTable& empty = this->Scene.Emptiness();
    if (((blend == BlendMode::Composite || blend == BlendMode::Additive) &&
          (this->Multi ? this->Scene.IsTransparent(level, i, j, k) : empty.IsTransparent(range.Lo, range.Hi))) ||
      (this->Leaping && blend == BlendMode::Maximum && empty.IsTransparent(0, range.Hi)) ||
      (this->Leaping && blend == BlendMode::Minimum && empty.IsTransparent(range.Lo, this->Scene.Mapping().TableSize - 1)))
    {
      ++count.NodesSkippedEmpty;
      return;
    }
    const int size = this->Tree.NodeSize(level);
    const glm::ivec3 lo(i * size, j * size, k * size);
    IndexBox box;
    for (int a = 0; a < 3; ++a)
    {
      box.Lo[a] = lo[a];
      box.Hi[a] = std::min(lo[a] + size, this->Dims[a] - 1);
    }
    if (this->WhollyClipped(box))
    {
      ++count.NodesClipped;
      return;
    }
    PixelRect footprint = this->View.Footprint(box);
    footprint.Y0 = std::max(footprint.Y0, this->B.Y0) - this->B.Y0; // band rows
    footprint.Y1 = std::min(footprint.Y1, this->B.Y1) - this->B.Y0;
    if (footprint.IsEmpty())
    {
      ++count.NodesCulled;
      return;
    }
    // Line (B), asked of leaves too: about a fifth of the leaves of a head behind its skin
    // are wholly covered by the time the walk reaches them, and a query costs far less than
    // scanning their slices' rows to find every pixel closed.
    if (this->Settings.EarlyTermination || this->Settings.DepthLimits)
    {
      ++count.RangeQueries;
      if (this->B.Opaque.IsOpaque(footprint.X0, footprint.Y0, footprint.X1, footprint.Y1))
      {
        ++count.NodesSkippedOpaque;
        return;
      }
    }
    // Maximum and minimum: nothing in the node goes beyond what its footprint's rays have.
    if (this->Projection.IsExtreme() && this->Leaping &&
      this->B.Extremes.CannotChange(
        footprint.X0, footprint.Y0, footprint.X1, footprint.Y1, range.Lo, range.Hi, this->MultiExtreme))
    {
      ++count.NodesSkippedIntensity;
      return;
    }
    // A leaf, or a node of solid leaves small enough to render as one block (MaxBlock).
    // (Rendering minified non-solid nodes whole, to save the per-segment work of their
    // children, took more time in transparent samples than it saved on the phantom.)
    // (Not for maximum and minimum intensity, whose skipping needs the finer nodes.)
    if (level == 0 ||
      (!this->Projection.IsExtreme() && size <= MaxBlock && this->Scene.Solid().IsSolid(level, i, j, k)))
    {
      this->RenderBlock(lo, size);
      return;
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
          this->RenderBox(static_cast<int>(p[a]->From), static_cast<int>(p[a]->To), p[au]->From, p[au]->To,
            p[av]->From, p[av]->To);
        }
  }

  // The slice segments of a box: slices [c0, c1), [u0, u1) x [v0, v1) on each, front to back.
  // For perspective the slices on the far side of the eye plane go outward from it in both
  // directions; each ray meets only one side. With a slice stride k, only the slices that are
  // multiples of k.
  void RenderBox(int c0, int c1, double u0, double u1, double v0, double v1)
  {
    const int a = this->View.Axis();
    const int k = this->Stride;
    auto up = [k](int c) { return (c + k - 1) / k * k; }; // c >= 0
    auto down = [k](int c) { return c < 0 ? -k : c / k * k; }; // c >= -1
    if (!Perspective)
    {
      if (this->View.Direction()[a] > 0.0)
        for (int c = up(c0); c < c1; c += k)
          this->RenderSegment(c, 1, u0, u1, v0, v1);
      else
        for (int c = down(c1 - 1); c >= c0; c -= k)
          this->RenderSegment(c, -1, u0, u1, v0, v1);
      return;
    }
    const double eye = this->View.Eye()[a];
    // The first slice at or beyond the eye plane (clamped in double: the eye may be far away).
    const int split = static_cast<int>(std::clamp(std::ceil(eye), double(c0), double(c1)));
    for (int c = up(split); c < c1; c += k)
      this->RenderSegment(c, 1, u0, u1, v0, v1);
    for (int c = down(split - 1); c >= c0; c -= k)
      this->RenderSegment(c, -1, u0, u1, v0, v1);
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
    for (const glm::dvec4& p : this->R.Planes)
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
    const glm::ivec3 hi = glm::min(lo + L, glm::ivec3(this->Dims[0], this->Dims[1], this->Dims[2]) - 1);
    const Volume& volume = this->Scene.GetVolume();
    const std::ptrdiff_t sx = volume.Stride(0), sy = volume.Stride(1), sz = volume.Stride(2);
    const std::ptrdiff_t vy = this->Dims[0], vz = std::ptrdiff_t(this->Dims[0]) * this->Dims[1]; // voxels
    for (int z = lo.z; z <= hi.z; ++z)
      for (int y = lo.y; y <= hi.y; ++y)
      {
        const T* row = this->Data + z * sz + y * sy;
        __builtin_prefetch(row + lo.x * sx);
        __builtin_prefetch(row + hi.x * sx);
        if (this->R.Light.IsOn()) // and its gradients
        {
          const std::ptrdiff_t at = z * vz + y * vy;
          __builtin_prefetch(this->R.Light.Normals + at + lo.x);
          __builtin_prefetch(this->R.Light.Normals + at + hi.x);
          __builtin_prefetch(this->R.Light.Magnitudes + at + lo.x);
        }
      }
  }

  // Line (A): the rays of non-opaque pixels that cross slice c in [u0, u1) x [v0, v1), whose
  // rays go from slice c - dir to c. Per scanline: the pixels of the segment, split into runs
  // of open pixels; per run, the resampling and lookup for all its pixels at once (eight at a
  // time with AVX2), then classification and compositing pixel by pixel.
  void RenderSegment(int c, int dir, double u0, double u1, double v0, double v1)
  {
    FrameCounters& count = this->B.Count;
    int t0, t1;
    const bool depthInside = this->View.SegmentRows(c, u0, u1, v0, v1, t0, t1);
    t0 = std::max(t0, this->B.Y0);
    t1 = std::min(t1, this->B.Y1);
    if (t0 >= t1)
      return;
    ++count.SliceSegments;
    const SliceMap& slice = this->View.Slice(c);
    const T* plane = this->Data + c * this->SliceStride;
    const SampleRunFunction<T, I, Perspective> sampleRun =
      c * this->SliceStride + this->LastInSlice + VectorOverread<T>() + this->MaxOffset < this->VoxelCount
      ? this->FastRun
      : &SampleRun<T, I, Perspective>;
    const int width = this->View.Width();
    // Pixels close when their rays meet opaque geometry, or can change no more (all but the
    // average: see Composite and Project).
    const bool saturate = this->Settings.Blend != BlendMode::Average;
    const bool closing = (this->Settings.EarlyTermination && saturate) || this->Settings.DepthLimits;
    const SegmentScanner<Perspective> scanner(
      slice, width, u0, u1, v0, v1, depthInside, SliceClipping::Of(this->R.Planes, c));
    for (int t = t0; t < t1; ++t)
    {
      int s0, s1;
      scanner.Interval(t, s0, s1);
      if (s0 >= s1)
        continue;
      ++count.Scanlines;
      const RowPoints points(slice, t, Perspective);
      glm::vec4* pixels = &this->Image.At(0, t);
      const float* units = Perspective ? &this->R.PixelUnits[std::size_t(t) * width] : nullptr;
      const int bandRow = t - this->B.Y0;
      if (this->Settings.DepthLimits)
        this->StopAtGeometry(slice.Z.Row(t), t, s0, s1, bandRow);
      int s = closing ? this->B.Runs.NextOpen(s0, bandRow) : s0;
      if (s >= s1)
        ++count.ScanlinesOpaque;
      while (s < s1)
      {
        const int end = closing ? this->B.Runs.OpenRunEnd(s, s1, bandRow) : s1;
        for (int first = s; first < end; first += RunChunk)
        {
          const int n = std::min(RunChunk, end - first);
          switch (this->Path)
          {
            case SamplePath::Plain:
              sampleRun(this->Resampler, this->Lookup, plane, points, first, n, this->Entries, nullptr);
              this->Composite<false>(first, n, pixels, units, bandRow, points, 0);
              break;
            case SamplePath::Lit:
              sampleRun(this->Resampler, this->Lookup, plane, points, first, n, this->Entries, nullptr);
              this->Composite<true>(first, n, pixels, units, bandRow, points, c * this->SliceStride);
              break;
            case SamplePath::Mid:
              sampleRun(this->Resampler, this->Lookup, plane, points, first, n, this->Entries, this->Values);
              this->CompositeMid(c, dir, t, first, n, pixels, units, bandRow, points);
              break;
            case SamplePath::Channels:
              this->SampleChannels(sampleRun, plane, points, first, n);
              this->CompositeChannels(first, n, pixels, units, bandRow, points, c * this->SliceStride);
              break;
            case SamplePath::Projection:
              sampleRun(this->Resampler, this->Lookup, plane, points, first, n, this->Entries, this->Values);
              this->Project(first, n, t, units, bandRow);
              break;
            case SamplePath::ChannelExtremes:
              this->SampleChannels(sampleRun, plane, points, first, n);
              this->ProjectChannels(first, n, t, bandRow);
              break;
          }
        }
        s = end < s1 ? this->B.Runs.NextOpen(end, bandRow) : s1;
      }
    }
  }

  // Pixel s of band row bandRow takes no more samples: the range tree and the opaque runs
  // learn it together.
  void Close(int s, int bandRow)
  {
    this->B.Opaque.MarkOpaque(s, bandRow);
    this->B.Runs.MarkOpaque(s, bandRow);
  }

  // Closes the open pixels of [s0, s1) on row t whose slice point (depth z) lies beyond the
  // geometry in front of them: their rays stop there, before this slice's samples.
  void StopAtGeometry(const ScanlineForm& z, int t, int s0, int s1, int bandRow)
  {
    const float* limits = this->Settings.DepthLimits + std::size_t(t) * this->View.Width();
    for (int s = this->B.Runs.NextOpen(s0, bandRow); s < s1; s = this->B.Runs.NextOpen(s + 1, bandRow))
    {
      if (z.At(s) > limits[s])
      {
        ++this->B.Count.PixelsAtGeometry;
        this->Close(s, bandRow);
      }
    }
  }

  // Classifies and composites pixels [first, first + n) of a row from their table entries;
  // Lit: with shading or gradient opacity, from the gradients of the slice at sliceOffset.
  template <bool Lit>
  void Composite(int first, int n, glm::vec4* pixels, const float* units, int bandRow, const RowPoints& points,
    std::ptrdiff_t sliceOffset)
  {
    FrameCounters& count = this->B.Count;
    const ClassificationTable& table = this->R.Table;
    const bool terminate = this->Settings.EarlyTermination;
    const float threshold = this->Settings.TerminationOpacity;
    count.Samples += n;
    if (Perspective)
      this->CorrectOpacity(table.LogTransparency.data(), this->Entries, units + first, n, this->Alphas);
    for (int i = 0; i < n; ++i)
    {
      const int e = this->Entries[i];
      if (e < 0)
        continue; // NaN
      const int s = first + i;
      const float alpha = Perspective ? this->Alphas[i] : table.Corrected[e].a;
      if (!(alpha > 0.0f))
      {
        ++count.SamplesTransparent;
        continue;
      }
      glm::vec4 sample = Perspective ? Premultiplied(table, e, alpha) : table.Corrected[e];
      if constexpr (Lit)
      {
        sample = this->LightOf(points, s, sliceOffset).Apply(sample);
        if (!(sample.a > 0.0f))
        {
          ++count.SamplesTransparent;
          continue;
        }
      }
      this->Accumulate(pixels, s, sample, bandRow, terminate, threshold);
    }
  }

  // The light of pixel s's sample on the slice whose voxel (0, 0) is at sliceOffset.
  LightFactors LightOf(const RowPoints& points, int s, std::ptrdiff_t sliceOffset) const
  {
    float u, v;
    points.At<Perspective>(s, u, v);
    return this->R.Light.At(this->Resampler, sliceOffset, u, v);
  }

  // Composites a visible sample into pixel s and closes the pixel once it is opaque (the
  // settings' termination and threshold, which the callers read once: stores to the image
  // could otherwise alias them).
  void Accumulate(glm::vec4* pixels, int s, const glm::vec4& sample, int bandRow, bool terminate, float threshold)
  {
    glm::vec4& p = pixels[s];
    CompositeFrontToBack(p, sample);
    if (terminate && p.a >= threshold)
    {
      ++this->B.Count.PixelsTerminated;
      this->Close(s, bandRow);
    }
  }

  // Several components: mixes the channels' entries and values of pixels [first, first + n)
  // (MixChannels), lights (dependent components), composites.
  void CompositeChannels(int first, int n, glm::vec4* pixels, const float* units, int bandRow,
    const RowPoints& points, std::ptrdiff_t sliceOffset)
  {
    FrameCounters& count = this->B.Count;
    const bool terminate = this->Settings.EarlyTermination;
    const float threshold = this->Settings.TerminationOpacity;
    const int channels = this->Scene.ChannelCount();
    count.Samples += std::uint64_t(n) * channels;
    for (int i = 0; i < n; ++i)
    {
      const int s = first + i;
      int entries[4] = { 0, 0, 0, 0 };
      float values[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
      this->GatherChannels(i, entries, values);
      // Independent components lit: each channel's light at the sample; dependent ones: the
      // opacity channel's, on the mixed sample.
      LightFactors lights[4];
      if (this->R.ChannelsLit)
      {
        float u, v;
        points.At<Perspective>(s, u, v);
        for (int k = 0; k < channels; ++k)
          lights[k] = this->R.ChannelLight[k].At(this->Resampler, sliceOffset, u, v);
      }
      glm::vec4 sample = MixChannels<Perspective>(
        this->R.Mix, entries, values, Perspective ? units[s] : 0.0f, this->R.ChannelsLit ? lights : nullptr);
      if (this->R.Mix.Mode != ComponentMode::Independent && this->R.Light.IsOn() && sample.a > 0.0f)
        sample = this->LightOf(points, s, sliceOffset).Apply(sample);
      if (!(sample.a > 0.0f))
      {
        ++count.SamplesTransparent;
        continue;
      }
      this->Accumulate(pixels, s, sample, bandRow, terminate, threshold);
    }
  }

  // Pixel s's ray has a new extreme, of table entry e: the tiles learn it, and a ray whose
  // extreme has reached a transparent end of the table (every entry from it up, for the
  // maximum; down, for the minimum) stays transparent whatever it meets next: it is done.
  void ReachExtreme(int s, int bandRow, int e)
  {
    this->B.Extremes.Reach(s, bandRow, e);
    const OpacityRangeTable& empty = this->Scene.Emptiness();
    const bool maximum = this->Projection.Blend() == BlendMode::Maximum;
    if (this->Settings.EarlyTermination &&
      (maximum ? empty.IsTransparent(e, this->Scene.Mapping().TableSize - 1) : empty.IsTransparent(0, e)))
    {
      ++this->B.Count.PixelsTerminated;
      this->Close(s, bandRow);
    }
  }

  // Pixel i of the run's channel entries and values, channel 0 first.
  void GatherChannels(int i, int* entries, float* values) const
  {
    entries[0] = this->Entries[i];
    values[0] = this->Values[i];
    for (int k = 1; k < this->Scene.ChannelCount(); ++k)
    {
      entries[k] = this->ChannelEntries[k - 1][i];
      values[k] = this->ChannelValues[k - 1][i];
    }
  }

  // Every channel's entries and values of pixels [first, first + n) of a row.
  void SampleChannels(SampleRunFunction<T, I, Perspective> sampleRun, const T* plane, const RowPoints& points,
    int first, int n)
  {
    sampleRun(this->Resampler, this->Lookup, plane, points, first, n, this->Entries, this->Values);
    for (int k = 1; k < this->Scene.ChannelCount(); ++k)
      sampleRun(this->Resampler, this->Lookups[k - 1], plane + this->Offsets[k], points, first, n,
        this->ChannelEntries[k - 1], this->ChannelValues[k - 1]);
  }

  // Maximum and minimum of several components (ChannelExtremes); dependent ones leap and
  // close by channel 0's extreme, as one component does.
  void ProjectChannels(int first, int n, int t, int bandRow)
  {
    FrameCounters& count = this->B.Count;
    const int channels = this->Scene.ChannelCount();
    count.Samples += std::uint64_t(n) * channels;
    RayTally* tallies = &this->R.Tallies[std::size_t(t) * this->View.Width() * channels];
    for (int i = 0; i < n; ++i)
    {
      const int s = first + i;
      int entries[4] = { 0, 0, 0, 0 };
      float values[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
      this->GatherChannels(i, entries, values);
      RayTally* mine = tallies + std::size_t(s) * channels;
      const int before = mine[0].Taken;
      const float extreme = mine[0].Value;
      this->R.Extremes->Take(mine, entries, values);
      const int e = entries[0];
      const bool beyond = e >= 0 && (before == 0 || mine[0].Value != extreme);
      if (this->Leaping && beyond)
        this->ReachExtreme(s, bandRow, e);
    }
  }

  // The other blend modes: pixels [first, first + n) of row t take their samples' values.
  void Project(int first, int n, int t, const float* units, int bandRow)
  {
    FrameCounters& count = this->B.Count;
    count.Samples += n;
    RayTally* tallies = &this->R.Tallies[std::size_t(t) * this->View.Width()];
    const IntensityProjection& projection = this->Projection;
    switch (projection.Blend())
    {
      case BlendMode::Maximum:
      case BlendMode::Minimum:
        for (int i = 0; i < n; ++i)
        {
          const int e = this->Entries[i];
          if (e >= 0 && projection.Extreme(tallies[first + i], this->Values[i]))
            this->ReachExtreme(first + i, bandRow, e);
        }
        break;
      case BlendMode::Additive:
      {
        const ClassificationTable& table = this->R.Table;
        if (Perspective)
          this->CorrectOpacity(table.LogTransparency.data(), this->Entries, units + first, n, this->Alphas);
        for (int i = 0; i < n; ++i)
        {
          const int e = this->Entries[i];
          if (e < 0)
            continue;
          const float alpha = Perspective ? this->Alphas[i] : table.Corrected[e].a;
          if (!(alpha > 0.0f))
          {
            ++count.SamplesTransparent;
            continue;
          }
          if (projection.Add(tallies[first + i], this->Values[i], alpha) && this->Settings.EarlyTermination)
          {
            ++count.PixelsTerminated;
            this->Close(first + i, bandRow);
          }
        }
        break;
      }
      case BlendMode::Average:
        for (int i = 0; i < n; ++i)
          if (this->Entries[i] >= 0)
            projection.Average(tallies[first + i], this->Values[i], this->Entries[i]);
        break;
      case BlendMode::Composite: break;
    }
  }

  // Solid nodes of up to this many voxels a side are rendered as one block. On the CT head at
  // 512x512 (leaves of 8) this cut the scanlines of a frame from 408 k to 292 k and the time
  // by about a tenth; 64 saved few more scanlines and lost range-tree culling, and leaves of
  // 4 with blocks of 16 to 64 were no faster.
  static constexpr int MaxBlock = 32;

  // MidSlices: before each pixel's slice sample, its ray's sample halfway back to slice
  // c - dir, the mean of the two slice samples. The ray's sample on c - dir was taken just
  // before, unless that slice's block was skipped as empty; then it is taken here.
  void CompositeMid(
    int c, int dir, int t, int first, int n, glm::vec4* pixels, const float* units, int bandRow, const RowPoints& points)
  {
    const SampleLight& light = this->R.Light;
    const bool lit = light.IsOn();
    FrameCounters& count = this->B.Count;
    const ClassificationTable& table = this->R.Table;
    const bool terminate = this->Settings.EarlyTermination;
    const float threshold = this->Settings.TerminationOpacity;
    const std::size_t row = std::size_t(t) * this->View.Width();
    float* prevValue = &this->R.PrevValue[row];
    int* prevSlice = &this->R.PrevSlice[row];
    const bool previousExists = c - dir >= 0 && c - dir < this->View.SliceCount();
    const T* previousPlane = this->Data + (previousExists ? c - dir : c) * this->SliceStride;
    // Which pixels of the row meet slice c - dir at all: found once per call, when needed.
    int w0 = 0, w1 = -1;
    auto sampleBefore = [&](int s, float& value) {
      if (this->Settings.Crop.On)
        return SampleOnSlice<T, I, Perspective>(this->View, this->Resampler, this->Lookup, this->R.Planes,
          this->Settings.Crop, previousPlane, c - dir, t, s, value);
      if (w1 < w0)
      {
        WholeSliceInterval<Perspective>(
          this->View, this->Resampler.LastOfU(), this->Resampler.LastOfV(), this->R.Planes, c - dir, t, w0, w1);
        w1 = std::max(w1, w0); // empty, but now known
      }
      if (s < w0 || s >= w1)
        return false;
      int entry;
      SampleRun<T, I, Perspective>(this->Resampler, this->Lookup, previousPlane,
        RowPoints(this->View.Slice(c - dir), t, Perspective), s, 1, &entry, &value);
      return true;
    };
    count.Samples += n;
    for (int i = 0; i < n; ++i)
    {
      const int s = first + i;
      const float value = this->Values[i];
      float previous = prevValue[s];
      const bool hasPrevious = prevSlice[s] == c - dir || (previousExists && sampleBefore(s, previous));
      prevSlice[s] = c;
      prevValue[s] = value;
      const float u = Perspective ? units[s] : 0.0f;
      glm::vec4& p = pixels[s];
      bool opaque = false;
      // Lit: the slice sample's light, and the mid sample's, the mean of its two slice samples'.
      LightFactors here, between;
      if (lit)
      {
        float su, sv;
        points.At<Perspective>(s, su, sv);
        here = light.At(this->Resampler, c * this->SliceStride, su, sv);
        if (hasPrevious)
        {
          RowPoints(this->View.Slice(c - dir), t, Perspective).At<Perspective>(s, su, sv);
          between = light.At(this->Resampler, (c - dir) * this->SliceStride, su, sv).Mean(here);
        }
      }
      if (hasPrevious)
      {
        ++count.Samples;
        const int mid = this->Lookup.template operator()<T>(0.5f * (previous + value));
        opaque = AccumulateSample<Perspective>(
          table, mid, u, lit ? &between : nullptr, p, terminate, threshold, count.SamplesTransparent);
      }
      if (!opaque)
        opaque = AccumulateSample<Perspective>(
          table, this->Entries[i], u, lit ? &here : nullptr, p, terminate, threshold, count.SamplesTransparent);
      if (opaque)
      {
        ++count.PixelsTerminated;
        this->Close(s, bandRow);
      }
    }
  }

  // Pixels resampled per call of the kernel, and the entries they give (room for the kernel's
  // last group of eight).
  static constexpr int RunChunk = 64;
  int Entries[RunChunk + 8];
  float Alphas[RunChunk + 8]; // perspective: the corrected opacities of the entries
  float Values[RunChunk + 8]; // MidSlices, blend modes, components: the interpolated scalars
  // Several components: channels 1 ..'s lookups, offsets and samples.
  std::vector<EntryLookup> Lookups;
  std::ptrdiff_t Offsets[4] = { 0, 0, 0, 0 };
  std::ptrdiff_t MaxOffset = 0;
  int ChannelEntries[3][RunChunk + 8];
  float ChannelValues[3][RunChunk + 8];

  ObjectOrderRenderer& R;
  ObjectOrderRenderer::Band& B;
  const ViewSetup& View;
  const VolumeScene& Scene;
  const RenderSettings& Settings;
  // What a run of a scanline's samples goes through, decided once a frame.
  enum class SamplePath
  {
    Plain,          // one component, composite
    Lit,            // one component, composite, shading or gradient opacity
    Mid,            // one component, composite, MidSlices
    Channels,       // several components, composite
    Projection,     // one component, the other blend modes
    ChannelExtremes // several components, maximum or minimum
  };
  const bool Multi; // several components, composited
  const bool MultiExtreme; // several components, maximum or minimum intensity (ChannelExtremes)
  // Maximum and minimum: space leaping and closing by channel 0's entries (not for several
  // independent components, each of which has its own extreme).
  const bool Leaping;
  const bool Mid;   // MidSlices, which only compositing of one component samples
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
  const CorrectRunFunction CorrectOpacity;
  const IntensityProjection Projection;
  const SamplePath Path;
  const int Stride = SlicesPerSample(Settings);

  // Progress and abort between nodes (RenderSettings::Progress). The walk's position in its
  // band: each node stands for an eighth of its parent's share, whether it is rendered or
  // skipped. The calling thread's walk reports (bands done + position) / bands; every walk
  // stops at its next node once a report has returned false.
  const bool Reporting = static_cast<bool>(Settings.Progress);
  const bool Caller = &B == &R.Bands[0]; // thread 0 of the pool: the one that called Render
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
      this->R.Report(this->Position, this->Settings);
    return this->R.Stopping.load(std::memory_order_relaxed);
  }
};

bool ObjectOrderRenderer::Render(const VolumeScene& scene, const Camera& camera,
  const RenderSettings& settings, RGBAImage& image)
{
  this->Count = FrameCounters{};
  this->Stopped = false;
  image.Reset(std::max(camera.Width, 0), std::max(camera.Height, 0));
  if (!scene.IsReady() || !this->Setup.Compute(scene.GetVolume(), camera))
  {
    return false;
  }
  const int w = camera.Width, h = camera.Height;
  const double unit = scene.Transfer().UnitDistance;
  this->Planes = this->Setup.SlicePlanes(scene.GetVolume(), settings.ClipPlanes);
  const bool mid = settings.MidSlices && settings.Blend == BlendMode::Composite && scene.ChannelCount() == 1;
  // The slice spacings that each sample stands for.
  const double share = mid ? 0.5 : SlicesPerSample(settings);
  this->Table.Build(scene.Transfer(), camera.Parallel ? this->Setup.ParallelSpacing() * share : unit);
  this->Light = PrepareLight(scene, settings, this->Shades);
  this->ChannelsLit = false;
  if (scene.ChannelCount() > 1)
  {
    this->Mix = PrepareChannels(scene, this->Table, this->OtherTables, camera.Parallel,
      camera.Parallel ? this->Setup.ParallelSpacing() * share : unit);
    if (scene.Components() == ComponentMode::Independent)
    {
      this->ChannelLight[0] = this->Light;
      this->ChannelsLit = this->Light.IsOn();
      for (int k = 1; k < scene.ChannelCount(); ++k)
      {
        this->ChannelLight[k] = PrepareChannelLight(scene, settings, k, this->ChannelShades[k - 1]);
        this->ChannelsLit = this->ChannelsLit || this->ChannelLight[k].IsOn();
      }
    }
  }
  if (settings.Blend != BlendMode::Composite)
  {
    const bool channels = scene.ChannelCount() > 1 &&
      (settings.Blend == BlendMode::Maximum || settings.Blend == BlendMode::Minimum);
    this->Tallies.assign(std::size_t(w) * h * (channels ? scene.ChannelCount() : 1), RayTally{});
    this->Extremes = channels ? std::make_unique<ChannelExtremes>(scene, settings) : nullptr;
  }
  if (mid)
  {
    this->PrevValue.assign(std::size_t(w) * h, 0.0f);
    this->PrevSlice.assign(std::size_t(w) * h, std::numeric_limits<int>::min());
  }
  if (!camera.Parallel)
  {
    this->PixelUnits.resize(std::size_t(w) * h);
  }

  // Bands: one per thread and frame when single-threaded; otherwise about four per thread
  // (handed out as threads free up), at least 32 rows each, since a node that straddles
  // bands is visited once per band.
  const int threads = settings.Threads > 0
    ? settings.Threads
    : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  this->Pool.SetThreadCount(threads);
  this->Bands.resize(threads);
  const int bandRows = threads == 1 ? h : std::max(32, (h + 4 * threads - 1) / (4 * threads));
  const int bandCount = (h + bandRows - 1) / bandRows;
  this->BandCount = bandCount;
  this->BandsDone.store(0);
  this->Stopping.store(false);
  this->Reported = 0.0;

  auto renderBand = [&](int index, int thread) {
    if (this->Stopping.load(std::memory_order_relaxed))
      return;
    Band& band = this->Bands[thread];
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
      for (int t = band.Y0; t < band.Y1; ++t)
        for (int s = 0; s < w; ++s)
          this->PixelUnits[std::size_t(t) * w + s] = static_cast<float>(this->Setup.SampleSpacing(s, t) / unit * share);
    }
    DispatchScalarType(scene.GetVolume().Type, [&](auto tag) {
      using T = decltype(tag);
      const bool linear = settings.Interpolate == Interpolation::Linear;
      if (camera.Parallel)
      {
        if (linear)
          Traversal<T, Interpolation::Linear, false>(*this, band, scene, settings, image).Run();
        else
          Traversal<T, Interpolation::Nearest, false>(*this, band, scene, settings, image).Run();
      }
      else
      {
        if (linear)
          Traversal<T, Interpolation::Linear, true>(*this, band, scene, settings, image).Run();
        else
          Traversal<T, Interpolation::Nearest, true>(*this, band, scene, settings, image).Run();
      }
    });
    this->BandsDone.fetch_add(1, std::memory_order_relaxed);
  };
  for (Band& band : this->Bands)
  {
    band.Count = FrameCounters{};
  }
  // The calling thread reports from its own bands (Traversal::StopHere) and, once none is
  // left for it, while it waits for the workers.
  if (settings.Progress)
    this->Pool.Run(bandCount, renderBand, [&] { this->Report(0.0, settings); });
  else
    this->Pool.Run(bandCount, renderBand);
  if (settings.Progress && !this->Stopping.load() && !settings.Progress(1.0))
  {
    this->Stopping.store(true);
  }
  if (this->Stopping.load())
  {
    // Stopped: nothing of the frame is kept (the next frame starts afresh in any case).
    this->Stopped = true;
    image.Reset(w, h);
    return false;
  }
  for (const Band& band : this->Bands)
  {
    this->Count += band.Count;
  }
  if (settings.Blend != BlendMode::Composite)
  {
    const IntensityProjection projection(
      settings.Blend, scene.Transfer(), scene.Mapping(), settings.AverageLo, settings.AverageHi);
    for (std::size_t p = 0; p < image.Pixels.size(); ++p)
    {
      image.Pixels[p] = this->Extremes ? this->Extremes->Pixel(&this->Tallies[p * this->Extremes->Count()])
                                       : projection.Pixel(this->Tallies[p]);
    }
  }
  return true;
}

void ObjectOrderRenderer::Report(double position, const RenderSettings& settings)
{
  if (this->Stopping.load(std::memory_order_relaxed))
    return;
  const double done = (this->BandsDone.load(std::memory_order_relaxed) + position) / this->BandCount;
  if (done >= this->Reported + ProgressStep && done < 1.0)
  {
    this->Reported = done;
    if (!settings.Progress(done))
      this->Stopping.store(true, std::memory_order_relaxed);
  }
}

} // namespace slicecast
