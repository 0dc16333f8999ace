// Per scanline, the pixels whose rays cross one slice segment.
#pragma once

#include "ViewSetup.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace slicecast
{

/// The pixel intervals of a slice segment, the rectangle [u0, u1) x [v0, v1) of one slice.
///
/// Every condition on a ray's point on the slice is linear in the pixel s along a scanline
/// once multiplied by Q > 0: u >= u0 is U - u0 Q >= 0, u < u1 is U - u1 Q < 0, and so on
/// for v, the near and far planes and (perspective) Q > 0 itself. Each is g(s) = alpha(t) +
/// beta s compared with zero, beta the same on every scanline, so a row costs one
/// multiply-add and one rounding per condition and no division. The conditions are sorted
/// at construction by the bound they give (a first or a last pixel, rounded up or down), so
/// that a row runs four short loops without branching on the kind.
///
/// Membership is decided by these predicates, and each plane's crossing on a row is computed
/// from that plane alone: the segments on either side of the plane u = u1 evaluate the same
/// form U - u1 Q, one asking >= 0 and the other < 0, so adjacent segments share no pixel and
/// miss none, and the union of a slice's segments is exactly the slice's interval (what the
/// per-ray reference uses). The resampling point itself (U / Q, V / Q) may sit a rounding
/// error outside the segment; the resampler clamps its stencil.
///
/// Where the caller knows that every point of the segment lies between the near and far
/// planes and in front of the eye (`depthInside`: true at the four corners, hence
/// everywhere, since depth is a linear-fractional function of the point), those conditions
/// hold for every pixel and are left out.
/// VTK's cropping regions in index space: two planes per axis, Planes[2a] <= Planes[2a + 1],
/// cut the volume into 27 regions, region (i, j, k) (i along x) drawn when bit i + 3j + 9k of
/// Flags is set. Along an axis, region 0 is below the first plane, 1 from it up to and with
/// the second, [lo, hi] (as the fixed-point mapper keeps it: the voxel slices on both planes
/// belong to the middle), 2 beyond the second, so that a point belongs to one.
struct Cropping
{
  bool On = false;
  std::array<double, 6> Planes = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };
  int Flags = 0x0002000; // VTK_CROP_SUBVOLUME: the middle region only

  bool Drawn(int i, int j, int k) const { return (this->Flags >> (i + 3 * j + 9 * k)) & 1; }
  int Region(int axis, double x) const
  {
    return x < this->Planes[2 * axis] ? 0 : (x <= this->Planes[2 * axis + 1] ? 1 : 2);
  }
  /// The boundary between regions p and p + 1 of an axis as the start of a half-open
  /// interval: the lower plane, or the next number above the upper one (region 1 ends with
  /// it), so that the slices of region 1 are those from ceil(lo) to ceil(Bound(a, 1)).
  double Bound(int axis, int p) const
  {
    const double x = this->Planes[2 * axis + p];
    return p == 0 ? x : std::nextafter(x, HUGE_VAL);
  }
  /// Region r of an axis, [Bound(r - 1), Bound(r)), clipped to [from, to).
  void Clip(int axis, int r, double& from, double& to) const
  {
    if (r > 0)
      from = std::max(from, this->Bound(axis, r - 1));
    if (r < 2)
      to = std::min(to, this->Bound(axis, r));
  }
};

/// Clipping planes for one slice (ViewSetup::SlicePlanes) and the slice's index: a point
/// (u, v) is kept when every plane's a c + b u + c v + d >= 0.
struct SliceClipping
{
  const glm::dvec4* Planes = nullptr;
  int Count = 0;
  double Slice = 0.0;

  static SliceClipping Of(const std::vector<glm::dvec4>& planes, int slice)
  {
    return { planes.data(), static_cast<int>(planes.size()), static_cast<double>(slice) };
  }
};

template <bool Perspective>
class SegmentScanner
{
public:
  static constexpr int MaximumPlanes = MaximumClipPlanes;

  SegmentScanner(const SliceMap& slice, int width, double u0, double u1, double v0, double v1,
    bool depthInside = false, SliceClipping clipping = {})
    : Slice(slice)
    , Width(width)
  {
    const SliceMap::Form &U = slice.U, &V = slice.V, &Q = slice.Q, &Z = slice.Z;
    // Clipping planes: a c + b U/Q + c V/Q + d >= 0 is, times Q > 0, (a c + d) Q + b U + c V >= 0.
    for (int i = 0; i < std::min(clipping.Count, MaximumPlanes); ++i)
    {
      const glm::dvec4& p = clipping.Planes[i];
      const double k = p.x * clipping.Slice + p.w;
      this->Add({ k * Q.S + p.y * U.S + p.z * V.S, k * Q.T + p.y * U.T + p.z * V.T,
                  k * Q.C + p.y * U.C + p.z * V.C },
        Test::AtLeastZero);
    }
    if (!depthInside)
    {
      this->Add({ Z.S, Z.T, Z.C + 1.0 }, Test::AtLeastZero);   // z >= -1
      this->Add({ -Z.S, -Z.T, 1.0 - Z.C }, Test::AtLeastZero); // z <= 1
      if (Perspective)
        this->Add(Q, Test::AboveZero); // in front of the eye
    }
    this->Add(Edge(U, Q, u0), Test::AtLeastZero);
    this->Add(Edge(U, Q, u1), Test::BelowZero);
    this->Add(Edge(V, Q, v0), Test::AtLeastZero);
    this->Add(Edge(V, Q, v1), Test::BelowZero);
  }

  /// The interval [s0, s1) of row t (empty when s0 >= s1).
  void Interval(int t, int& s0, int& s1) const
  {
    const double tp = t + 0.5, limit = this->Width + 2.0;
    auto crossing = [&](const Bound& b) { return std::clamp(b.T * tp + b.C, -2.0, limit); };
    int first = 0, last = this->Width; // [first, last)
    for (int i = 0; i < this->Count[FirstAtCeil]; ++i)
      first = std::max(first, Ceil(crossing(this->Bounds[FirstAtCeil][i])));
    for (int i = 0; i < this->Count[FirstAfterFloor]; ++i)
      first = std::max(first, Floor(crossing(this->Bounds[FirstAfterFloor][i])) + 1);
    for (int i = 0; i < this->Count[EndAtCeil]; ++i)
      last = std::min(last, Ceil(crossing(this->Bounds[EndAtCeil][i])));
    for (int i = 0; i < this->Count[EndAfterFloor]; ++i)
      last = std::min(last, Floor(crossing(this->Bounds[EndAfterFloor][i])) + 1);
    for (int i = 0; i < this->ConstantCount; ++i)
    {
      const Constant& c = this->Constants[i];
      const double alpha = c.T * tp + c.C;
      const bool holds = c.Kind == Test::AtLeastZero
        ? alpha >= 0.0
        : (c.Kind == Test::BelowZero ? alpha < 0.0 : alpha > 0.0);
      if (!holds)
        last = first;
    }
    s0 = first;
    s1 = last;
  }

private:
  enum class Test
  {
    AtLeastZero,
    BelowZero,
    AboveZero
  };
  // What a condition bounds: the first pixel, as ceil(x) or floor(x) + 1, or the end (one
  // past the last), as ceil(x) or floor(x) + 1; x = -alpha / beta is the crossing.
  enum Kind
  {
    FirstAtCeil,
    FirstAfterFloor,
    EndAtCeil,
    EndAfterFloor,
    KindCount
  };
  // No default member values: the arrays below are not zeroed on every construction.
  struct Bound
  {
    double T, C; // crossing(t) = T (t + 1/2) + C
  };
  struct Constant // beta = 0: the same answer along the whole row
  {
    double T, C; // alpha(t) = T (t + 1/2) + C
    Test Kind;
  };

  // The form U - e Q of the plane u = e, the same for both segments it separates.
  static SliceMap::Form Edge(const SliceMap::Form& U, const SliceMap::Form& Q, double e)
  {
    return { U.S - e * Q.S, U.T - e * Q.T, U.C - e * Q.C };
  }

  void Add(const SliceMap::Form& f, Test test)
  {
    const double offset = f.C + 0.5 * f.S; // alpha(t) = f.T (t + 1/2) + offset
    if (f.S == 0.0)
    {
      this->Constants[this->ConstantCount++] = { f.T, offset, test };
      return;
    }
    // g = alpha + beta s. Rising (beta > 0): g >= 0 from ceil(x) on, g > 0 from floor(x) + 1,
    // g < 0 before ceil(x). Falling: g >= 0 until floor(x), g > 0 before ceil(x), g < 0 from
    // floor(x) + 1.
    const bool rising = f.S > 0.0;
    Kind kind;
    switch (test)
    {
      case Test::AtLeastZero: kind = rising ? FirstAtCeil : EndAfterFloor; break;
      case Test::BelowZero: kind = rising ? EndAtCeil : FirstAfterFloor; break;
      default: kind = rising ? FirstAfterFloor : EndAtCeil; break;
    }
    const double m = -1.0 / f.S;
    const Bound b{ f.T * m, offset * m };
    if (!std::isfinite(b.T) || !std::isfinite(b.C))
    {
      // beta is so small against alpha that the answer cannot change along the row.
      this->Constants[this->ConstantCount++] = { f.T, offset, test };
      return;
    }
    this->Bounds[kind][this->Count[kind]++] = b;
  }

  // Rounding of values already clamped to a few pixels around the row.
  static int Floor(double x)
  {
    const int i = static_cast<int>(x);
    return i - (i > x);
  }
  static int Ceil(double x)
  {
    const int i = static_cast<int>(x);
    return i + (i < x);
  }

  const SliceMap& Slice;
  int Width;
  // Three depth conditions, four edges and the clipping planes.
  Bound Bounds[KindCount][7 + MaximumPlanes];
  int Count[KindCount] = { 0, 0, 0, 0 };
  Constant Constants[7 + MaximumPlanes];
  int ConstantCount = 0;
};

} // namespace slicecast
