// View setup: resampling points lie on their pixels' rays, axes and spacings are right.
#include "EngineTestData.h"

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

glm::dvec3 WorldCentre(const Volume& v)
{
  return glm::dvec3(v.DataToWorld * v.IndexToData * glm::dvec4((glm::dvec3(v.Dimensions[0], v.Dimensions[1], v.Dimensions[2]) - 1.0) * 0.5, 1.0));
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
    const Camera cam = MakeCamera(WorldCentre(vol), { d(rng), d(rng), d(rng) }, 60.0, parallel, 37, 29);
    ViewSetup view;
    ASSERT_TRUE(view.Compute(vol, cam));
    const glm::dmat4 P = view.IndexToDisplay();
    for (int c = 0; c < view.SliceCount(); c += 3)
      for (int t = 0; t < cam.Height; t += 4)
        for (int s = 0; s < cam.Width; s += 5)
        {
          double u, v;
          const ScanlineMap row = view.Slice(c).Row(t);
          if (!(parallel ? ResamplingPoint<false>(row, s, u, v) : ResamplingPoint<true>(row, s, u, v)))
            continue;
          glm::dvec4 q(0.0, 0.0, 0.0, 1.0);
          q[view.Axis()] = c;
          q[view.AxisU()] = u;
          q[view.AxisV()] = v;
          const glm::dvec4 p = P * q;
          EXPECT_NEAR(p.x / p.w, s + 0.5, 1e-7);
          EXPECT_NEAR(p.y / p.w, t + 0.5, 1e-7);
          EXPECT_NEAR(p.z / p.w, row.Z.At(s), 1e-9);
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
    const Camera cam = MakeCamera(WorldCentre(vol), { d(rng), d(rng), d(rng) }, 50.0, parallel, 24, 20);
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
          ASSERT_TRUE(parallel ? ResamplingPoint<false>(row, s, u, v) : ResamplingPoint<true>(row, s, u, v));
          q[i] = glm::dvec4(0.0, 0.0, 0.0, 1.0);
          q[i][view.Axis()] = c;
          q[i][view.AxisU()] = u;
          q[i][view.AxisV()] = v;
        }
        const double expected = glm::length(glm::dvec3(vol.IndexToData * q[1] - vol.IndexToData * q[0]));
        EXPECT_NEAR(view.SampleSpacing(s, t), expected, 1e-9 * expected);
        if (parallel)
          EXPECT_NEAR(view.ParallelSpacing(), expected, 1e-9 * expected);
      }
  }
}

// The scanline interval holds exactly the pixels whose resampling point is in the segment.
TEST(ViewSetup, ScanlineIntervalIsExact)
{
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  const Volume vol = BoxVolume({ 24, 20, 16 });
  for (int trial = 0; trial < 30; ++trial)
  {
    const bool parallel = trial % 2 == 0;
    const Camera cam = MakeCamera(WorldCentre(vol), { d(rng), d(rng), d(rng) }, 40.0, parallel, 64, 48);
    ViewSetup view;
    ASSERT_TRUE(view.Compute(vol, cam));
    int nonEmpty = 0;
    for (int c = 0; c < view.SliceCount(); c += 2)
      for (double u0 : { 0.0, 4.0, 8.0 })
        for (double v0 : { 0.0, 4.0 })
          for (int t = 0; t < cam.Height; t += 2)
          {
            const double u1 = u0 + 4.0, v1 = v0 + 4.0;
            const ScanlineMap row = view.Slice(c).Row(t);
            int s0, s1;
            if (parallel)
              ScanlineInterval<false>(row, cam.Width, u0, u1, v0, v1, s0, s1);
            else
              ScanlineInterval<true>(row, cam.Width, u0, u1, v0, v1, s0, s1);
            nonEmpty += s1 > s0;
            for (int s = 0; s < cam.Width; ++s)
            {
              double u, v;
              const bool ok = parallel ? ResamplingPoint<false>(row, s, u, v) : ResamplingPoint<true>(row, s, u, v);
              const bool inside = ok && u >= u0 && u < u1 && v >= v0 && v < v1;
              EXPECT_EQ(inside, s >= s0 && s < s1) << "slice " << c << " row " << t << " pixel " << s;
            }
          }
    EXPECT_GT(nonEmpty, 0);
  }
}
