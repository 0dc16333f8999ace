// View setup: the principal axis, the slices and how each maps pixels to resampling points.
#pragma once

#include "Volume.h"

#include <glm/glm.hpp>

#include <array>
#include <vector>

namespace slicecast
{

/// Clipping planes the engine honours (as vtkVolumeMapper allows); further ones are ignored.
constexpr int MaximumClipPlanes = 6;

/// The camera as the engine needs it: VTK's composite projection (world -> clip coordinates,
/// normalized device coordinates in [-1, 1]^3 after the divide) and the image size. Pixel
/// (s, t) covers [s, s + 1] x [t, t + 1] of the image, t upward, and its ray goes through the
/// pixel centre, as in vtkFixedPointVolumeRayCastMapper.
struct Camera
{
  glm::dmat4 WorldToClip{ 1.0 };
  int Width = 0;
  int Height = 0;
  bool Parallel = false;
};

/// Half-open rectangle of pixels.
struct PixelRect
{
  int X0 = 0, Y0 = 0, X1 = 0, Y1 = 0;
  bool IsEmpty() const { return this->X0 >= this->X1 || this->Y0 >= this->Y1; }
};

/// Index-space box, closed: [Lo, Hi] per axis.
struct IndexBox
{
  glm::dvec3 Lo{ 0.0 }, Hi{ 0.0 };
};

/// A quantity that is linear along a scanline: value(s) = At0 + s * PerPixel.
struct ScanlineForm
{
  double At0 = 0.0, PerPixel = 0.0;
  double At(int s) const { return this->At0 + s * this->PerPixel; }
};

/// One scanline of one slice: the homogeneous in-slice coordinates (U, V, Q) of the ray
/// through pixel s, and its depth Z in normalized device coordinates. The resampling point
/// is (U / Q, V / Q) on the slice; Q > 0 means it lies in front of the eye. For a parallel
/// projection Q is exactly 1 and the map is the paper's affine one, R + s S + t T.
struct ScanlineMap
{
  ScanlineForm U, V, Q, Z;
};

/// How one slice (a plane of voxels perpendicular to the principal axis) maps pixel centres
/// to resampling points: each of U, V, Q, Z is linear in the pixel centre (s + 1/2, t + 1/2).
///
/// In ALGORITHM.md's notation, for a parallel projection (Q = 1): the back-projected steps
/// are S = (U.S, V.S) and T = (U.T, V.T), the same on every slice, and (U.C, V.C) is the
/// slice's point for the pixel centre at the image origin, which moves by a constant vector
/// from slice to slice; the map is computed per slice by inverting the projection restricted
/// to the slice plane, not accumulated, so no error builds up over slices. For perspective
/// the same forms are the rows of the slice's inverse homography.
struct SliceMap
{
  struct Form
  {
    double S = 0.0, T = 0.0, C = 0.0;
    ScanlineForm Row(int t) const
    {
      return { this->T * (t + 0.5) + this->S * 0.5 + this->C, this->S };
    }
  };
  Form U, V, Q, Z;

  ScanlineMap Row(int t) const
  {
    return { this->U.Row(t), this->V.Row(t), this->Q.Row(t), this->Z.Row(t) };
  }
};

/// Everything about a view that does not change from node to node: computed once a frame.
///
/// Principal axis: the voxel axis most parallel to the view direction in index space (for
/// perspective, the direction of the ray through the image centre, so that a camera inside
/// the volume still gets slices facing it). Slices are the voxel
/// planes perpendicular to it; U and V are the in-slice axes, (Axis + 1) % 3 and
/// (Axis + 2) % 3. Samples lie on the slices, so the spacing along a ray is the distance
/// between slices along it; it is constant along each ray (parallel planes), and for a
/// parallel projection the same for every ray.
class ViewSetup
{
public:
  /// Returns false (and leaves the view empty) when the camera matrix is degenerate.
  bool Compute(const Volume& volume, const Camera& camera);

  int Width() const { return this->W; }
  int Height() const { return this->H; }
  bool IsParallel() const { return this->Parallel; }
  int Axis() const { return this->Principal; }
  int AxisU() const { return (this->Principal + 1) % 3; }
  int AxisV() const { return (this->Principal + 2) % 3; }
  int SliceCount() const { return static_cast<int>(this->Slices.size()); }
  const SliceMap& Slice(int c) const { return this->Slices[c]; }

  /// Index-space eye (perspective) and direction of projection (parallel: the rays' common
  /// direction; perspective: the ray through the image centre).
  const glm::dvec3& Eye() const { return this->EyeIndex; }
  const glm::dvec3& Direction() const { return this->Dir; }

  /// Front-to-back order for a split of `axis` at index `split`: true when the lower side
  /// (index < split) comes first. Valid for every ray: for perspective it is the side of the
  /// eye, for parallel the side the rays enter from.
  bool LowerFirst(int axis, double split) const
  {
    return this->Parallel ? this->Dir[axis] > 0.0 : this->EyeIndex[axis] < split;
  }

  /// Data-space distance between consecutive samples of the ray of pixel (s, t).
  double SampleSpacing(int s, int t) const;
  /// SampleSpacing of pixels 0 to Width() - 1 of row t, the same bits, into `spacings`: the
  /// rays' directions taken a step at a time along the row, not from the matrix for each.
  void RowSpacings(int t, double* spacings) const;
  /// The same for parallel views, where it is one number.
  double ParallelSpacing() const { return this->Spacing; }

  /// Pixels whose rays may meet the box: its projected bounding rectangle, widened by one
  /// pixel against round-off, clipped to the image. The whole image when part of the box
  /// lies behind the eye.
  PixelRect Footprint(const IndexBox& box) const;

  /// Rows of pixels whose rays may meet slice c inside [u0, u1] x [v0, v1]. Returns true
  /// when the whole rectangle lies in front of the eye and between the near and far planes.
  /// When `s0` and `s1` are given, the columns [s0, s1) too, with a pixel of margin
  /// (Footprint's); every row and column when part of the segment lies behind the eye.
  bool SegmentRows(int c, double u0, double u1, double v0, double v1, int& t0, int& t1,
    int* s0 = nullptr, int* s1 = nullptr) const;

  const glm::dmat4& IndexToDisplay() const { return this->P; }

  /// Clipping planes given in world space (a plane P keeps the points x with dot(P.xyz, x) +
  /// P.w >= 0), in this view's slice terms: for each, (a, b, c, d) such that the point (u, v)
  /// of slice k is kept when a k + b u + c v + d >= 0 (index space, principal axis first).
  /// The first MaximumClipPlanes only.
  std::vector<glm::dvec4> SlicePlanes(
    const Volume& volume, const std::vector<glm::dvec4>& world) const;

private:
  int W = 0, H = 0;
  bool Parallel = false;
  int Principal = 2;
  glm::dmat4 P{ 1.0 }; // index -> homogeneous display (pixels), depth in NDC
  glm::dmat3 IndexToDataLinear{ 1.0 };
  glm::dvec3 EyeIndex{ 0.0 }, Dir{ 0.0, 0.0, 1.0 };
  double Spacing = 1.0;
  std::vector<SliceMap> Slices;
};

} // namespace slicecast
