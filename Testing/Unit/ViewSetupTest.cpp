// View setup: resampling points lie on their pixels' rays, axes and spacings are right.
#include "EngineTestData.h"
#include "SegmentScanner.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace slicecast;
using namespace slicecast::testing;

namespace
{

Volume BoxVolume(std::array<int, 3> dims)
{
  static std::uint8_t dummy = 0;
  Volume v;
  v.Scalars = &dummy;
  v.Dimensions = dims;
  v.IndexToData[0][0] = 1.0;
  v.IndexToData[1][1] = 0.8;
  v.IndexToData[2][2] = 1.3;
  v.IndexToData[3] = glm::dvec4(-3.0, 2.0, 1.0, 1.0);
  return v;
}

// The resampling point of pixel s on a scanline, (U / Q, V / Q), exactly (in double
// precision): what the slice maps mean, against which the renderers' single-precision
// RowPoints are checked.
template <bool Perspective>
void ResamplingPoint(const ScanlineMap& m, int s, double& u, double& v)
{
  u = m.U.At(s);
  v = m.V.At(s);
  if (Perspective)
  {
    const double r = 1.0 / m.Q.At(s);
    u *= r;
    v *= r;
  }
}

} // namespace

// The point a slice map gives for pixel (s, t) projects, through the full camera matrix
// (not the slice map), onto that pixel's centre: the maps really invert the projection.
TEST(ViewSetup, ResamplingPointsProjectOntoPixelCentres)
{
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  const Volume vol = BoxVolume({ 20, 16, 12 });
  for (int trial = 0; trial < 40; ++trial)
  {
    const bool parallel = trial % 2 == 0;
    const Camera cam =
      MakeCamera(WorldCentre(vol), { d(rng), d(rng), d(rng) }, 60.0, parallel, 37, 29);
    ViewSetup view;
    ASSERT_TRUE(view.Compute(vol, cam));
    const glm::dmat4 P = view.IndexToDisplay();
    for (int c = 0; c < view.SliceCount(); c += 3)
      for (int t = 0; t < cam.Height; t += 4)
        for (int s = 0; s < cam.Width; s += 5)
        {
          double u, v;
          const ScanlineMap row = view.Slice(c).Row(t);
          if (!parallel && !(row.Q.At(s) > 0.0))
            continue; // behind the eye
          if (parallel)
            ResamplingPoint<false>(row, s, u, v);
          else
            ResamplingPoint<true>(row, s, u, v);
          glm::dvec4 q(0.0, 0.0, 0.0, 1.0);
          q[view.Axis()] = c;
          q[view.AxisU()] = u;
          q[view.AxisV()] = v;
          const glm::dvec4 p = P * q;
          EXPECT_NEAR(p.x / p.w, s + 0.5, 1e-7);
          EXPECT_NEAR(p.y / p.w, t + 0.5, 1e-7);
          EXPECT_NEAR(p.z / p.w, row.Z.At(s), 1e-9);
          // The renderers' single-precision points are those, to float round-off.
          float fu, fv;
          const RowPoints points(view.Slice(c), t, !parallel);
          if (parallel)
            points.At<false>(s, fu, fv);
          else
            points.At<true>(s, fu, fv);
          EXPECT_NEAR(fu, u, 2e-4 * (1.0 + std::abs(u)));
          EXPECT_NEAR(fv, v, 2e-4 * (1.0 + std::abs(v)));
        }
  }
}

// The principal axis is the index axis most parallel to the view, for all six cases, and
// the front-to-back order follows the side the rays come from.
TEST(ViewSetup, PrincipalAxisForAllSixDirections)
{
  const Volume vol = BoxVolume({ 20, 16, 12 });
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : { -1.0, 1.0 })
      for (bool parallel : { true, false })
      {
        glm::dvec3 from(0.2, -0.15, 0.1); // slightly oblique
        from[axis] = sign;
        const Camera cam = MakeCamera(WorldCentre(vol), from, 80.0, parallel, 32, 32);
        ViewSetup view;
        ASSERT_TRUE(view.Compute(vol, cam));
        EXPECT_EQ(view.Axis(), axis);
        // The camera sits on the `sign` side of the volume: rays travel toward -sign.
        EXPECT_EQ(view.LowerFirst(axis, 5.0), sign < 0.0);
      }
}

// The spacing between samples along a ray equals the distance, in data coordinates,
// between the ray's points on two consecutive slices.
TEST(ViewSetup, SampleSpacingIsTheDistanceBetweenSlices)
{
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  const Volume vol = BoxVolume({ 20, 16, 12 });
  for (int trial = 0; trial < 20; ++trial)
  {
    const bool parallel = trial % 2 == 1;
    const Camera cam =
      MakeCamera(WorldCentre(vol), { d(rng), d(rng), d(rng) }, 50.0, parallel, 24, 20);
    ViewSetup view;
    ASSERT_TRUE(view.Compute(vol, cam));
    for (int t = 0; t < cam.Height; t += 3)
      for (int s = 0; s < cam.Width; s += 3)
      {
        glm::dvec4 q[2];
        for (int i = 0; i < 2; ++i)
        {
          const int c = 4 + i;
          double u, v;
          const ScanlineMap row = view.Slice(c).Row(t);
          ASSERT_TRUE(row.Q.At(s) > 0.0);
          if (parallel)
            ResamplingPoint<false>(row, s, u, v);
          else
            ResamplingPoint<true>(row, s, u, v);
          q[i] = glm::dvec4(0.0, 0.0, 0.0, 1.0);
          q[i][view.Axis()] = c;
          q[i][view.AxisU()] = u;
          q[i][view.AxisV()] = v;
        }
        const double expected =
          glm::length(glm::dvec3(vol.IndexToData * q[1] - vol.IndexToData * q[0]));
        EXPECT_NEAR(view.SampleSpacing(s, t), expected, 1e-9 * expected);
        if (parallel)
          EXPECT_NEAR(view.ParallelSpacing(), expected, 1e-9 * expected);
      }
  }
}

namespace
{

template <bool Perspective>
void CheckTiling(const ViewSetup& view, int width, int height, int& assigned)
{
  // Tiles of 4 x 4 voxels over [0, 12) x [0, 8) of every slice.
  const double tiles[3] = { 0.0, 4.0, 8.0 };
  for (int c = 0; c < view.SliceCount(); c += 2)
    for (int t = 0; t < height; t += 2)
    {
      const ScanlineMap row = view.Slice(c).Row(t);
      int w0, w1;
      SegmentScanner<Perspective>(view.Slice(c), width, 0.0, 12.0, 0.0, 8.0).Interval(t, w0, w1);
      std::vector<int> owners(width, 0);
      for (double u0 : tiles)
        for (double v0 : { 0.0, 4.0 })
        {
          int s0, s1;
          SegmentScanner<Perspective>(view.Slice(c), width, u0, u0 + 4.0, v0, v0 + 4.0)
            .Interval(t, s0, s1);
          for (int s = 0; s < width; ++s)
          {
            double u, v;
            ResamplingPoint<Perspective>(row, s, u, v);
            const bool member = s >= s0 && s < s1;
            owners[s] += member;
            assigned += member;
            if (member) // the point lies in the tile, up to rounding
            {
              EXPECT_TRUE(
                u >= u0 - 1e-9 && u < u0 + 4.0 + 1e-9 && v >= v0 - 1e-9 && v < v0 + 4.0 + 1e-9)
                << "slice " << c << " row " << t << " pixel " << s;
            }
            const bool clearlyInside = (!Perspective || row.Q.At(s) > 1e-12) &&
              std::abs(row.Z.At(s)) < 1.0 - 1e-9 && u > u0 + 1e-9 && u < u0 + 4.0 - 1e-9 &&
              v > v0 + 1e-9 && v < v0 + 4.0 - 1e-9;
            if (clearlyInside)
              EXPECT_TRUE(member) << "slice " << c << " row " << t << " pixel " << s;
          }
        }
      // The tiles partition the interval of the rectangle they tile.
      for (int s = 0; s < width; ++s)
        EXPECT_EQ(owners[s], (s >= w0 && s < w1) ? 1 : 0)
          << "slice " << c << " row " << t << " pixel " << s;
    }
}

} // namespace

// Adjacent segments share no pixel and miss none, their union is the interval of the
// rectangle they tile, and a pixel belongs to a segment when its resampling point lies in it.
TEST(SegmentScanner, SegmentsTileTheSliceExactly)
{
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  const Volume vol = BoxVolume({ 24, 20, 16 });
  for (int trial = 0; trial < 30; ++trial)
  {
    const bool parallel = trial % 2 == 0;
    const Camera cam = MakeCamera(
      WorldCentre(vol), { d(rng), d(rng), d(rng) }, trial < 4 ? 12.0 : 40.0, parallel, 64, 48);
    ViewSetup view;
    ASSERT_TRUE(view.Compute(vol, cam));
    int assigned = 0;
    if (parallel)
      CheckTiling<false>(view, cam.Width, cam.Height, assigned);
    else
      CheckTiling<true>(view, cam.Width, cam.Height, assigned);
    EXPECT_GT(assigned, 0);
  }
}

namespace
{

// Every row with a pixel of the segment (slice c, [u0, u1] x [v0, v1]) lies in SegmentRows'
// [t0, t1), and every such pixel in its columns [x0, x1) (the same rows given with them); the
// rows there are those whose centres lie in the projected span of the segment's corners,
// widened by no more than a thousandth of a pixel.
template <bool Perspective>
void CheckSegmentRows(const ViewSetup& view, int width, int height, int c, double u0, double u1,
  double v0, double v1, int& rowsWithPixels)
{
  int t0, t1, again[2], x0, x1;
  const bool depthInside = view.SegmentRows(c, u0, u1, v0, v1, t0, t1);
  EXPECT_EQ(view.SegmentRows(c, u0, u1, v0, v1, again[0], again[1], &x0, &x1), depthInside);
  EXPECT_TRUE(again[0] == t0 && again[1] == t1);
  const SegmentScanner<Perspective> scanner(view.Slice(c), width, u0, u1, v0, v1, depthInside);
  for (int t = 0; t < height; ++t)
  {
    int s0, s1;
    scanner.Interval(t, s0, s1);
    if (s0 < s1)
    {
      ++rowsWithPixels;
      EXPECT_TRUE(t >= t0 && t < t1)
        << "slice " << c << " row " << t << " has pixels, rows [" << t0 << ", " << t1 << ")";
      EXPECT_TRUE(s0 >= x0 && s1 <= x1) << "slice " << c << " row " << t << " has pixels [" << s0
                                        << ", " << s1 << "), columns [" << x0 << ", " << x1 << ")";
    }
  }
  double y0 = HUGE_VAL, y1 = -HUGE_VAL;
  for (int corner = 0; corner < 4; ++corner)
  {
    glm::dvec4 q(0.0, 0.0, 0.0, 1.0);
    q[view.Axis()] = c;
    q[view.AxisU()] = corner & 1 ? u1 : u0;
    q[view.AxisV()] = corner & 2 ? v1 : v0;
    const glm::dvec4 p = view.IndexToDisplay() * q;
    if (!(p.w > 0.0))
      return; // behind the eye: every row
    y0 = std::min(y0, p.y / p.w);
    y1 = std::max(y1, p.y / p.w);
  }
  if (t0 < t1)
  {
    EXPECT_GE(t0 + 0.5, y0 - 1e-3 - 1e-9) << "slice " << c;
    EXPECT_LE(t1 - 0.5, y1 + 1e-3 + 1e-9) << "slice " << c;
  }
}

} // namespace

// SegmentRows bounds a segment's rows tightly: minified and magnified views, parallel and
// perspective, the eye near the volume, segments of whole and fractional voxels.
TEST(ViewSetup, SegmentRowsHoldEveryRowOfTheSegmentAndNoMore)
{
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> d(-1.0, 1.0), corner(0.0, 20.0), side(0.2, 8.0);
  const Volume vol = BoxVolume({ 24, 20, 16 });
  int rowsWithPixels = 0;
  for (int trial = 0; trial < 40; ++trial)
  {
    const bool parallel = trial % 2 == 0;
    // Small images minify (a pixel spans voxels); large ones magnify; a short distance
    // brings the eye close.
    const int size = trial % 4 < 2 ? 9 : 71;
    const Camera cam = MakeCamera(
      WorldCentre(vol), { d(rng), d(rng), d(rng) }, trial < 8 ? 14.0 : 45.0, parallel, size, size);
    ViewSetup view;
    ASSERT_TRUE(view.Compute(vol, cam));
    for (int segment = 0; segment < 30; ++segment)
    {
      const int c = static_cast<int>(rng() % view.SliceCount());
      const double u0 = corner(rng), v0 = corner(rng);
      const double u1 = u0 + (segment % 3 ? side(rng) : 8.0), v1 = v0 + side(rng);
      if (parallel)
        CheckSegmentRows<false>(view, size, size, c, u0, u1, v0, v1, rowsWithPixels);
      else
        CheckSegmentRows<true>(view, size, size, c, u0, u1, v0, v1, rowsWithPixels);
    }
  }
  EXPECT_GT(rowsWithPixels, 500);
}
