// Per scanline, the pixels whose rays cross one slice segment.
#pragma once

#include "ViewSetup.h"

#include <algorithm>
#include <cmath>

namespace slicecast
{

/// The pixel intervals of a slice segment, the rectangle [u0, u1) x [v0, v1) of one slice.
///
/// Every condition on a ray's point on the slice is linear in the pixel s along a scanline
/// once multiplied by Q > 0: u >= u0 is U - u0 Q >= 0, u < u1 is U - u1 Q < 0, and so on
/// for v, the near and far planes and (perspective) Q > 0 itself. Each is g(s) = alpha(t) +
/// beta s compared with zero, beta the same on every scanline, so a row costs one
/// multiply-add and one rounding per condition and no division.
///
/// Membership is decided by these predicates, and each plane's crossing on a row is computed
/// from that plane alone: the segment on either side of the plane u = u1 evaluates the same
/// form U - u1 Q, one asking >= 0 and the other < 0, so adjacent segments share no pixel and
/// miss none, and the union of a slice's segments is exactly the slice's interval (what the
/// per-ray reference uses). The resampling point itself (U / Q, V / Q) may sit a rounding
/// error outside the segment; the resampler clamps its stencil.
template <bool Perspective>
class SegmentScanner
{
public:
  SegmentScanner(const SliceMap& slice, int width, double u0, double u1, double v0, double v1)
    : Slice(slice)
    , Width(width)
  {
    const SliceMap::Form &U = slice.U, &V = slice.V, &Q = slice.Q, &Z = slice.Z;
    this->Add({ Z.S, Z.T, Z.C + 1.0 }, Test::AtLeastZero);   // z >= -1
    this->Add({ -Z.S, -Z.T, 1.0 - Z.C }, Test::AtLeastZero); // z <= 1
    if (Perspective)
      this->Add(Q, Test::AboveZero); // in front of the eye
    this->Add(Edge(U, Q, u0), Test::AtLeastZero);
    this->Add(Edge(U, Q, u1), Test::BelowZero);
    this->Add(Edge(V, Q, v0), Test::AtLeastZero);
    this->Add(Edge(V, Q, v1), Test::BelowZero);
  }

  /// The interval [s0, s1) of row t (empty when s0 >= s1), and the row's map.
  void Interval(int t, ScanlineMap& row, int& s0, int& s1) const
  {
    row = this->Slice.Row(t);
    s0 = 0;
    s1 = this->Width;
    const double tp = t + 0.5;
    for (int i = 0; i < this->Count && s0 < s1; ++i)
    {
      const Condition& c = this->Conditions[i];
      const double alpha = c.Form.T * tp + c.Offset;
      if (c.Form.S == 0.0)
      {
        // Constant along the row.
        const bool holds = c.Kind == Test::AtLeastZero ? alpha >= 0.0
                                                       : (c.Kind == Test::BelowZero ? alpha < 0.0 : alpha > 0.0);
        if (!holds)
          s1 = s0;
        continue;
      }
      // The crossing x = -alpha / beta; g >= 0 on one side of it.
      const double x = std::clamp(alpha * c.MinusInverse, -2.0, this->Width + 2.0);
      const bool rising = c.Form.S > 0.0;
      switch (c.Kind)
      {
        case Test::AtLeastZero: // rising: s >= x; falling: s <= x
          if (rising)
            s0 = std::max(s0, static_cast<int>(std::ceil(x)));
          else
            s1 = std::min(s1, static_cast<int>(std::floor(x)) + 1);
          break;
        case Test::BelowZero: // the complement: rising: s < x; falling: s > x
          if (rising)
            s1 = std::min(s1, static_cast<int>(std::ceil(x)));
          else
            s0 = std::max(s0, static_cast<int>(std::floor(x)) + 1);
          break;
        case Test::AboveZero: // rising: s > x; falling: s < x
          if (rising)
            s0 = std::max(s0, static_cast<int>(std::floor(x)) + 1);
          else
            s1 = std::min(s1, static_cast<int>(std::ceil(x)));
          break;
      }
    }
  }

private:
  enum class Test
  {
    AtLeastZero,
    BelowZero,
    AboveZero
  };
  struct Condition
  {
    SliceMap::Form Form;
    Test Kind = Test::AtLeastZero;
    double Offset = 0.0;       // alpha(t) = Form.T (t + 1/2) + Offset
    double MinusInverse = 0.0; // -1 / beta
  };

  // The form U - e Q of the plane u = e, the same for both segments it separates.
  static SliceMap::Form Edge(const SliceMap::Form& U, const SliceMap::Form& Q, double e)
  {
    return { U.S - e * Q.S, U.T - e * Q.T, U.C - e * Q.C };
  }

  void Add(const SliceMap::Form& f, Test kind)
  {
    Condition& c = this->Conditions[this->Count++];
    c.Form = f;
    c.Kind = kind;
    c.Offset = f.C + 0.5 * f.S;
    c.MinusInverse = f.S != 0.0 ? -1.0 / f.S : 0.0;
  }

  const SliceMap& Slice;
  int Width;
  Condition Conditions[7];
  int Count = 0;
};

} // namespace slicecast
