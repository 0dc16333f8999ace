// Image-order ray casting: per pixel, clip the ray to the volume, walk the min-max octree
// along it, sample with 3D interpolation at a fixed step and composite front to back.
#include "ImageOrderRenderer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace slicecast
{
namespace
{

/// What every ray of a frame shares.
struct FrameSetup
{
  glm::dmat4 DisplayToIndex{ 1.0 }; // inverse of ViewSetup::IndexToDisplay
  glm::dmat3 IndexToData{ 1.0 };    // the linear part: lengths along rays
  double Step = 1.0;                // data units between samples
  double UnitDistance = 1.0;        // the transfer function's
  bool UseOctree = true;
  bool Terminate = true;
  float Threshold = DefaultTerminationOpacity;
};

/// One ray clipped to the volume box: sample k lies at Entry + k * StepIndex (index space),
/// k = 0 .. Samples - 1; the last one stands for a segment of LastUnits unit distances.
struct ClippedRay
{
  glm::dvec3 Entry{ 0.0 };
  glm::dvec3 StepIndex{ 0.0 };
  std::int64_t Samples = 0;
  float LastUnits = 0.0f;
};

bool IsFinite(const glm::dmat4& m)
{
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r]))
        return false;
  return true;
}

// Smallest singular value of m: the square root of the smallest eigenvalue of m^T m, by the
// closed form for symmetric 3x3 matrices (O. K. Smith 1961).
double SmallestSingularValue(const glm::dmat3& m)
{
  const glm::dmat3 a = glm::transpose(m) * m;
  const double p1 = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
  double smallest;
  if (p1 == 0.0)
  {
    smallest = std::min({ a[0][0], a[1][1], a[2][2] });
  }
  else
  {
    const double q = (a[0][0] + a[1][1] + a[2][2]) / 3.0;
    const double p2 = (a[0][0] - q) * (a[0][0] - q) + (a[1][1] - q) * (a[1][1] - q) +
      (a[2][2] - q) * (a[2][2] - q) + 2.0 * p1;
    const double p = std::sqrt(p2 / 6.0);
    const glm::dmat3 b = (a - q * glm::dmat3(1.0)) * (1.0 / p);
    const double r = std::clamp(glm::determinant(b) * 0.5, -1.0, 1.0);
    const double phi = std::acos(r) / 3.0;
    smallest = q + 2.0 * p * std::cos(phi + 2.0 * 3.14159265358979323846 / 3.0);
  }
  return std::sqrt(std::max(smallest, 0.0));
}

} // namespace

/// The ray loop, specialised on scalar type, interpolation and accumulator (glm::vec4 or
/// glm::dvec4): the one implementation behind ImageOrderRenderer and RenderReference.
template <class T, Interpolation I, class Accumulator>
class RayCaster
{
public:
  RayCaster(const ImageOrderRenderer& r, const VolumeScene& scene, const FrameSetup& frame,
    FrameCounters& count)
    : Frame(frame)
    , Table(r.Table)
    , Tree(scene.Octree())
    , Empty(scene.Emptiness())
    , Lookup(scene.Mapping())
    , Data(scene.GetVolume().First<T>())
    , StrideX(scene.GetVolume().Stride(0))
    , StrideY(scene.GetVolume().Stride(1))
    , StrideZ(scene.GetVolume().Stride(2))
    , Dims(scene.GetVolume().Dimensions[0], scene.GetVolume().Dimensions[1],
        scene.GetVolume().Dimensions[2])
    , Last(glm::dvec3(this->Dims - 1))
    , LeafShift(scene.Octree().LeafSize() == 2 ? 1 : (scene.Octree().LeafSize() == 4 ? 2 : 3))
    , TopLevel(scene.Octree().LevelCount() - 1)
    , Count(count)
  {
  }

  void RenderRows(int t0, int t1, RGBAImage& image)
  {
    for (int t = t0; t < t1; ++t)
    {
      for (int s = 0; s < image.Width; ++s)
      {
        ClippedRay ray;
        if (this->Clip(s, t, ray))
        {
          image.At(s, t) = glm::vec4(this->Cast(ray));
        }
      }
    }
  }

private:
  // The ray of pixel (s, t) from the near plane to the far one, clipped to [0, n - 1]^3.
  bool Clip(int s, int t, ClippedRay& ray) const
  {
    const double x = s + 0.5, y = t + 0.5;
    const glm::dvec4 nearH = this->Frame.DisplayToIndex * glm::dvec4(x, y, -1.0, 1.0);
    const glm::dvec4 farH = this->Frame.DisplayToIndex * glm::dvec4(x, y, 1.0, 1.0);
    if (nearH.w == 0.0 || farH.w == 0.0)
    {
      return false;
    }
    const glm::dvec3 origin = glm::dvec3(nearH) / nearH.w;
    const glm::dvec3 span = glm::dvec3(farH) / farH.w - origin;
    const double length = glm::length(this->Frame.IndexToData * span); // data units, near to far
    if (!(length > 0.0) || !std::isfinite(length))
    {
      return false;
    }
    const glm::dvec3 dir = span / length; // index units per data unit
    double tIn = 0.0, tOut = length;
    for (int a = 0; a < 3; ++a)
    {
      if (dir[a] == 0.0)
      {
        if (origin[a] < 0.0 || origin[a] > this->Last[a])
          return false;
        continue;
      }
      double ta = (0.0 - origin[a]) / dir[a], tb = (this->Last[a] - origin[a]) / dir[a];
      if (ta > tb)
        std::swap(ta, tb);
      tIn = std::max(tIn, ta);
      tOut = std::min(tOut, tb);
    }
    if (!(tIn < tOut))
    {
      return false;
    }
    // The lattice: t_k = tIn + k * step for every t_k < tOut.
    const double step = this->Frame.Step, inside = tOut - tIn;
    std::int64_t n = static_cast<std::int64_t>(std::ceil(inside / step));
    if (n > 1 && double(n - 1) * step >= inside)
      --n;
    n = std::max<std::int64_t>(n, 1);
    ray.Entry = origin + tIn * dir;
    ray.StepIndex = step * dir;
    ray.Samples = n;
    ray.LastUnits = static_cast<float>((inside - double(n - 1) * step) / this->Frame.UnitDistance);
    return true;
  }

  // Front to back along the lattice; with the octree, jumps over transparent nodes.
  Accumulator Cast(const ClippedRay& ray)
  {
    Accumulator pixel(0.0);
    glm::ivec3 leaf(-1);           // the leaf of the previous sample
    int stop = this->TopLevel + 1; // level where the descent into `leaf` stopped
    std::int64_t k = 0;
    while (k < ray.Samples)
    {
      const glm::dvec3 p =
        glm::clamp(ray.Entry + double(k) * ray.StepIndex, glm::dvec3(0.0), this->Last);
      // The cell of the sample, the last one on the far faces: its 8 voxels are the stencil.
      const glm::ivec3 cell = glm::min(glm::ivec3(p), this->Dims - 2);
      if (this->Frame.UseOctree)
      {
        const glm::ivec3 l = cell >> this->LeafShift;
        if (l != leaf)
        {
          const int empty = this->EnterLeaf(l, leaf, stop);
          leaf = l;
          if (empty >= 0)
          {
            k = this->Exit(ray, k, l, empty);
            continue;
          }
        }
      }
      ++this->Count.Samples;
      const int e = this->Lookup.template operator()<T>(this->Interpolate(p, cell));
      if (e >= 0)
      {
        // The last sample's segment is cut short by the exit: its own opacity correction.
        const glm::vec4 sample = k + 1 < ray.Samples
          ? this->Table.Corrected[e]
          : Classify<true>(this->Table, e, ray.LastUnits);
        if (sample.a > 0.0f)
        {
          pixel += (1 - pixel.a) * Accumulator(sample);
          if (this->Frame.Terminate && pixel.a >= this->Frame.Threshold)
          {
            ++this->Count.PixelsTerminated;
            break;
          }
        }
      }
      ++k;
    }
    return pixel;
  }

  // Enters leaf `l` coming from leaf `previous`: the nodes above the first level where their
  // paths part are shared and were entered already (and were not transparent, unless the
  // previous descent stopped in one of them, which then holds `l` too). Descends from there;
  // returns the level of the first transparent node, or -1 when the leaf itself is visible.
  int EnterLeaf(const glm::ivec3& l, const glm::ivec3& previous, int& stop)
  {
    int start = this->TopLevel;
    if (stop <= this->TopLevel)
    {
      while (start > 0 && (l >> start) == (previous >> start))
        --start;
      start = std::max(start, stop);
    }
    for (int level = start; level >= 0; --level)
    {
      ++this->Count.NodesVisited;
      const glm::ivec3 node = l >> level;
      const EntryRange range = this->Tree.Node(level, node.x, node.y, node.z);
      if (this->Empty.IsTransparent(range.Lo, range.Hi))
      {
        ++this->Count.NodesSkippedEmpty;
        stop = level;
        return level;
      }
    }
    stop = 0;
    return -1;
  }

  // The first lattice sample at or past the exit of the transparent node of `level` that
  // holds leaf `l`; always past sample k. A sample on the node's far face is checked again by
  // its own position, so round-off here can only cost a sample, never skip a visible one.
  std::int64_t Exit(const ClippedRay& ray, std::int64_t k, const glm::ivec3& l, int level) const
  {
    const int size = this->Tree.LeafSize() << level;
    const glm::ivec3 lo = ((l >> level) << level) << this->LeafShift;
    double kExit = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a)
    {
      const double d = ray.StepIndex[a];
      if (d != 0.0)
      {
        const double bound = d > 0.0 ? double(lo[a] + size) : double(lo[a]);
        kExit = std::min(kExit, (bound - ray.Entry[a]) / d);
      }
    }
    const double next = std::ceil(kExit);
    if (!(next < double(ray.Samples)))
    {
      return ray.Samples;
    }
    return std::max(k + 1, static_cast<std::int64_t>(next));
  }

  // Trilinear in the cell's 8 voxels, or the nearest voxel, of the raw scalars.
  float Interpolate(const glm::dvec3& p, const glm::ivec3& cell) const
  {
    if (I == Interpolation::Nearest)
    {
      const glm::ivec3 v = glm::min(glm::ivec3(p + 0.5), this->Dims - 1);
      return static_cast<float>(
        this->Data[v.x * this->StrideX + v.y * this->StrideY + v.z * this->StrideZ]);
    }
    const T* c =
      this->Data + cell.x * this->StrideX + cell.y * this->StrideY + cell.z * this->StrideZ;
    const std::ptrdiff_t y = this->StrideY, z = this->StrideZ;
    const float fx = static_cast<float>(p.x - cell.x);
    const float fy = static_cast<float>(p.y - cell.y);
    const float fz = static_cast<float>(p.z - cell.z);
    auto lerp = [](float a, float b, float f) { return a + f * (b - a); };
    auto v = [c](std::ptrdiff_t o) { return static_cast<float>(c[o]); };
    const float x00 = lerp(v(0), v(1), fx), x10 = lerp(v(y), v(y + 1), fx);
    const float x01 = lerp(v(z), v(z + 1), fx), x11 = lerp(v(y + z), v(y + z + 1), fx);
    return lerp(lerp(x00, x10, fy), lerp(x01, x11, fy), fz);
  }

  const FrameSetup& Frame;
  const ClassificationTable& Table;
  const MinMaxOctree& Tree;
  const OpacityRangeTable& Empty;
  const EntryLookup Lookup;
  const T* Data;
  const std::ptrdiff_t StrideX, StrideY, StrideZ;
  const glm::ivec3 Dims;
  const glm::dvec3 Last; // n - 1 per axis: the far faces of the box
  const int LeafShift;   // log2 of the leaf size
  const int TopLevel;
  FrameCounters& Count;
};

bool ImageOrderRenderer::Render(const VolumeScene& scene, const Camera& camera,
  const RenderSettings& settings, const ImageOrderSettings& options, RGBAImage& image)
{
  this->Count = FrameCounters{};
  image.Reset(std::max(camera.Width, 0), std::max(camera.Height, 0));
  if (!scene.IsReady() || !(options.StepData > 0.0) || !std::isfinite(options.StepData) ||
    !this->Setup.Compute(scene.GetVolume(), camera))
  {
    return false;
  }
  FrameSetup frame;
  frame.DisplayToIndex = glm::inverse(this->Setup.IndexToDisplay());
  if (!IsFinite(frame.DisplayToIndex))
  {
    return false;
  }
  frame.IndexToData = glm::dmat3(scene.GetVolume().IndexToData);
  frame.Step = options.StepData;
  frame.UnitDistance = scene.Transfer().UnitDistance;
  frame.UseOctree = options.UseOctree;
  frame.Terminate = settings.EarlyTermination;
  frame.Threshold = settings.TerminationOpacity;
  this->Table.Build(scene.Transfer(), options.StepData);

  // Bands of rows, about eight per thread, handed out as threads free up.
  const int h = camera.Height;
  const int threads = ResolveThreadCount(settings.Threads);
  this->Pool.SetThreadCount(threads);
  this->ThreadCounts.assign(threads, FrameCounters{});
  const int bandRows = threads == 1 ? h : std::max(1, (h + 8 * threads - 1) / (8 * threads));
  const int bandCount = (h + bandRows - 1) / bandRows;

  auto renderBand = [&](int index, int thread) {
    const int t0 = index * bandRows, t1 = std::min(h, t0 + bandRows);
    FrameCounters& count = this->ThreadCounts[thread];
    DispatchScalarType(scene.GetVolume().Type, [&](auto tag) {
      using T = decltype(tag);
      const bool linear = settings.Interpolate == Interpolation::Linear;
      if (options.DoubleAccumulation)
      {
        if (linear)
          RayCaster<T, Interpolation::Linear, glm::dvec4>(*this, scene, frame, count)
            .RenderRows(t0, t1, image);
        else
          RayCaster<T, Interpolation::Nearest, glm::dvec4>(*this, scene, frame, count)
            .RenderRows(t0, t1, image);
      }
      else
      {
        if (linear)
          RayCaster<T, Interpolation::Linear, glm::vec4>(*this, scene, frame, count)
            .RenderRows(t0, t1, image);
        else
          RayCaster<T, Interpolation::Nearest, glm::vec4>(*this, scene, frame, count)
            .RenderRows(t0, t1, image);
      }
    });
  };
  this->Pool.Run(bandCount, renderBand);
  for (const FrameCounters& c : this->ThreadCounts)
  {
    this->Count += c;
  }
  return true;
}

bool RenderReference(
  const VolumeScene& scene, const Camera& camera, RGBAImage& image, double stepVoxels, int threads)
{
  if (!(stepVoxels > 0.0))
  {
    image.Reset(std::max(camera.Width, 0), std::max(camera.Height, 0));
    return false;
  }
  RenderSettings settings;
  settings.Interpolate = Interpolation::Linear;
  settings.EarlyTermination = false;
  settings.Threads = threads;
  ImageOrderSettings options;
  // No ray steps more than stepVoxels in index space: |IndexToData^-1 v| <= |v| / sigma_min.
  options.StepData = stepVoxels * SmallestSingularValue(glm::dmat3(scene.GetVolume().IndexToData));
  options.UseOctree = false;
  options.DoubleAccumulation = true;
  ImageOrderRenderer renderer;
  return renderer.Render(scene, camera, settings, options, image);
}

} // namespace slicecast
