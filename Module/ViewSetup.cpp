#include "ViewSetup.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace slicecast
{
namespace
{

glm::dvec4 Row(const glm::dmat4& m, int r)
{
  return { m[0][r], m[1][r], m[2][r], m[3][r] };
}

// The vector e with a.e = b.e = c.e = 0: signed 3x3 minors of the 3x4 matrix [a; b; c].
glm::dvec4 NullVector(const glm::dvec4& a, const glm::dvec4& b, const glm::dvec4& c)
{
  auto minor = [&](int i, int j, int k) {
    return glm::determinant(glm::dmat3(
      glm::dvec3(a[i], b[i], c[i]), glm::dvec3(a[j], b[j], c[j]), glm::dvec3(a[k], b[k], c[k])));
  };
  return { minor(1, 2, 3), -minor(0, 2, 3), minor(0, 1, 3), -minor(0, 1, 2) };
}

int Floor(double x, int lo, int hi)
{
  if (!(x > lo))
  {
    return lo;
  }
  return x >= hi ? hi : static_cast<int>(std::floor(x));
}

// ceil(x) clamped to [lo, hi]; hi for NaN.
int Ceil(double x, int lo, int hi)
{
  return -Floor(-x, -hi, -lo);
}

// SegmentRows' margin, in pixels: far beyond the round-off of the corners' projections and of
// the scanner's crossings (about 1e-13 pixels at image coordinates in the thousands).
constexpr double RowMargin = 1e-3;

} // namespace

bool ViewSetup::Compute(const Volume& volume, const Camera& camera)
{
  this->W = camera.Width;
  this->H = camera.Height;
  this->Parallel = camera.Parallel;
  this->Slices.clear();

  // Index -> homogeneous display coordinates: X / W and Y / W in pixels, Z / W in NDC.
  glm::dmat4 viewport(1.0);
  viewport[0][0] = viewport[3][0] = 0.5 * this->W;
  viewport[1][1] = viewport[3][1] = 0.5 * this->H;
  const glm::dmat4 indexToWorld = volume.DataToWorld * volume.IndexToData;
  this->P = viewport * camera.WorldToClip * indexToWorld;
  this->IndexToDataLinear = glm::dmat3(volume.IndexToData);

  const glm::dvec4 rx = Row(this->P, 0), ry = Row(this->P, 1), rz = Row(this->P, 2),
                   rw = Row(this->P, 3);
  const glm::dvec4 e = NullVector(rx, ry, rw); // the eye, a point at infinity when parallel
  if (this->Parallel)
  {
    this->Dir = glm::dvec3(e);
    if (glm::dot(glm::dvec3(rz), this->Dir) < 0.0) // rays run from the near plane to the far one
    {
      this->Dir = -this->Dir;
    }
  }
  else
  {
    if (e.w == 0.0)
    {
      return false;
    }
    this->EyeIndex = glm::dvec3(e) / e.w;
    // The ray through the image centre: the intersection of the planes X = W/2 w and
    // Y = H/2 w, pointing away from the eye (clip w grows along it).
    this->Dir =
      glm::cross(glm::dvec3(rx - 0.5 * this->W * rw), glm::dvec3(ry - 0.5 * this->H * rw));
    if (glm::dot(glm::dvec3(rw), this->Dir) < 0.0)
    {
      this->Dir = -this->Dir;
    }
  }
  if (!(glm::length(this->Dir) > 0.0) || this->W <= 0 || this->H <= 0)
  {
    return false;
  }

  // Principal axis: the largest component of the view direction in index space.
  const glm::dvec3 ad = glm::abs(this->Dir);
  this->Principal = ad.x >= ad.y && ad.x >= ad.z ? 0 : (ad.y >= ad.z ? 1 : 2);
  const int a = this->Principal, u = this->AxisU(), v = this->AxisV();

  // One map per slice: invert the projection restricted to the slice plane.
  const int n = volume.Dimensions[a];
  this->Slices.resize(std::max(n, 0));
  for (int c = 0; c < n; ++c)
  {
    const glm::dmat3 h(glm::dvec3(this->P[u][0], this->P[u][1], this->P[u][3]),
      glm::dvec3(this->P[v][0], this->P[v][1], this->P[v][3]),
      glm::dvec3(this->P[a][0] * c + this->P[3][0], this->P[a][1] * c + this->P[3][1],
        this->P[a][3] * c + this->P[3][3]));
    glm::dmat3 g;
    if (this->Parallel)
    {
      // Affine: [A b; 0 1]^-1 = [A^-1, -A^-1 b; 0 1], keeping Q exactly 1.
      const glm::dmat2 ai = glm::inverse(glm::dmat2(h[0][0], h[0][1], h[1][0], h[1][1]));
      const glm::dvec2 t = -(ai * glm::dvec2(h[2][0], h[2][1]));
      g = glm::dmat3(glm::dvec3(ai[0][0], ai[0][1], 0.0), glm::dvec3(ai[1][0], ai[1][1], 0.0),
        glm::dvec3(t.x, t.y, 1.0));
    }
    else
    {
      g = glm::inverse(h);
    }
    SliceMap& m = this->Slices[c];
    m.U = { g[0][0], g[1][0], g[2][0] };
    m.V = { g[0][1], g[1][1], g[2][1] };
    m.Q = { g[0][2], g[1][2], g[2][2] };
    // Depth: z_ndc = Zrow . (U, V, Q), since Wrow . (U, V, Q) = 1 by construction.
    const glm::dvec3 zr(this->P[u][2], this->P[v][2], this->P[a][2] * c + this->P[3][2]);
    m.Z = { glm::dot(zr, glm::dvec3(m.U.S, m.V.S, m.Q.S)),
      glm::dot(zr, glm::dvec3(m.U.T, m.V.T, m.Q.T)),
      glm::dot(zr, glm::dvec3(m.U.C, m.V.C, m.Q.C)) };
  }
  this->Spacing = this->SampleSpacing(0, 0);
  return std::isfinite(this->Spacing);
}

namespace
{

// The rays of row t: the ray of pixel (s, t) is the intersection of the planes X = s' W and
// Y = t' W (s' = s + 0.5, t' = t + 0.5), so its direction cross(rx - s' rw, ry - t' rw) is
// linear along the row: First - s' PerPixel, with b = ry - t' rw, First = cross(rx, b) and
// PerPixel = cross(rw, b); and so is its data-space direction.
struct RowDirections
{
  glm::dvec3 First, PerPixel;         // index space
  glm::dvec3 DataFirst, DataPerPixel; // data space

  RowDirections(const glm::dmat4& p, const glm::dmat3& indexToData, int t)
  {
    const glm::dvec3 rx(Row(p, 0)), rw(Row(p, 3));
    const glm::dvec3 b = glm::dvec3(Row(p, 1)) - (t + 0.5) * rw;
    this->First = glm::cross(rx, b);
    this->PerPixel = glm::cross(rw, b);
    this->DataFirst = indexToData * this->First;
    this->DataPerPixel = indexToData * this->PerPixel;
  }
  // The spacing of pixel s's ray between slices of `axis`.
  double Spacing(int s, int axis) const
  {
    const double sp = s + 0.5;
    const double along = std::abs(this->First[axis] - sp * this->PerPixel[axis]);
    return along > 0.0 ? glm::length(this->DataFirst - sp * this->DataPerPixel) / along
                       : std::numeric_limits<double>::infinity();
  }
};

} // namespace

double ViewSetup::SampleSpacing(int s, int t) const
{
  return RowDirections(this->P, this->IndexToDataLinear, t).Spacing(s, this->Principal);
}

void ViewSetup::RowSpacings(int t, double* spacings) const
{
  const RowDirections row(this->P, this->IndexToDataLinear, t);
  for (int s = 0; s < this->W; ++s)
    spacings[s] = row.Spacing(s, this->Principal);
}

PixelRect ViewSetup::Footprint(const IndexBox& box) const
{
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (int corner = 0; corner < 8; ++corner)
  {
    const glm::dvec4 q((corner & 1) ? box.Hi.x : box.Lo.x, (corner & 2) ? box.Hi.y : box.Lo.y,
      (corner & 4) ? box.Hi.z : box.Lo.z, 1.0);
    const glm::dvec4 p = this->P * q;
    if (!(p.w > 0.0))
    {
      return { 0, 0, this->W, this->H }; // part of the box is behind the eye
    }
    const double x = p.x / p.w, y = p.y / p.w;
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  }
  // Pixel s is covered when its centre s + 1/2 lies in [x0, x1]; one pixel of margin.
  return { Floor(x0 - 0.5, 0, this->W), Floor(y0 - 0.5, 0, this->H), Floor(x1 + 1.5, 0, this->W),
    Floor(y1 + 1.5, 0, this->H) };
}

bool ViewSetup::SegmentRows(
  int c, double u0, double u1, double v0, double v1, int& t0, int& t1, int* s0, int* s1) const
{
  // The segment is flat: its four corners bound its projection, and its depth, a
  // linear-fractional function of the point, takes its extremes there too. A corner's
  // homogeneous point is P (c e_a + u e_u + v e_v + e_w): the slice's origin in P plus u and v
  // times P's columns, of which only y, z and w are needed. (This form takes about a third of
  // the multiplications of P times each corner; on a minified volume, where a segment holds
  // one or two samples, SegmentRows was a seventh of the engine's time. The rows it gives
  // bound the segment's pixels either way: the scanner decides which pixels are in it.)
  const glm::dvec4 origin = this->P[3] + double(c) * this->P[this->Principal];
  const glm::dvec4& alongU = this->P[this->AxisU()];
  const glm::dvec4& alongV = this->P[this->AxisV()];
  const double us[2] = { u0, u1 }, vs[2] = { v0, v1 };
  const double margin = 1e-9;
  double y0 = std::numeric_limits<double>::infinity(), y1 = -y0, x0 = y0, x1 = -y0;
  bool depthInside = true;
  const bool columns = s0 && s1;
  for (const double v : vs)
  {
    const double ry = origin.y + v * alongV.y, rz = origin.z + v * alongV.z,
                 rw = origin.w + v * alongV.w;
    for (const double u : us)
    {
      const double w = rw + u * alongU.w;
      if (!(w > 0.0))
      {
        t0 = 0; // part of the segment is behind the eye
        t1 = this->H;
        if (columns)
          *s0 = 0, *s1 = this->W;
        return false;
      }
      const double y = (ry + u * alongU.y) / w;
      y0 = std::min(y0, y);
      y1 = std::max(y1, y);
      depthInside = depthInside && std::abs((rz + u * alongU.z) / w) < 1.0 - margin;
      if (columns)
      {
        const double x = (origin.x + v * alongV.x + u * alongU.x) / w;
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
      }
    }
  }
  if (columns)
  {
    *s0 = Floor(x0 - 0.5, 0, this->W);
    *s1 = Floor(x1 + 1.5, 0, this->W);
  }
  // The rows whose centres t + 1/2 lie in [y0, y1], widened by RowMargin against round-off
  // (more would add rows that the scanner finds empty: on a minified volume, where a segment
  // spans three or four rows, a row more on each side meant 99 k scanned rows where 71 k
  // remain, on the CT head at 100x100).
  t0 = Ceil(y0 - 0.5 - RowMargin, 0, this->H);
  t1 = Floor(y1 - 0.5 + RowMargin, -1, this->H - 1) + 1;
  return depthInside;
}

std::vector<glm::dvec4> ViewSetup::SlicePlanes(
  const Volume& volume, const std::vector<glm::dvec4>& world) const
{
  // A plane is a row vector: P (M q) = (M^T P) q for q in index space.
  const glm::dmat4 indexToWorld = volume.DataToWorld * volume.IndexToData;
  std::vector<glm::dvec4> out;
  for (std::size_t i = 0; i < world.size() && i < std::size_t(MaximumClipPlanes); ++i)
  {
    const glm::dvec4& p = world[i];
    const glm::dvec4 q = glm::transpose(indexToWorld) * p;
    out.push_back({ q[this->Principal], q[this->AxisU()], q[this->AxisV()], q.w });
  }
  return out;
}

} // namespace slicecast
