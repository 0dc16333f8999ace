// A volume as the engine sees it: a borrowed block of scalars and where its voxels sit.
#pragma once

#include "Scalars.h"

#include <glm/glm.hpp>

#include <array>
#include <cstddef>
#include <vector>

namespace slicecast
{

/// Point scalars on a regular grid, x fastest, borrowed from the caller (the VTK glue hands
/// over the vtkDataArray's memory; nothing is copied). Tuples of `Components` values are
/// interleaved, as VTK stores them; the volume reads its `Component`-th: every renderer and
/// structure of the engine sees one component, and a multi-component scene holds one such
/// view per component it reads (VolumeScene). Strides are in elements of the array.
///
/// `IndexToData` maps a continuous voxel index (i, j, k, 1) to the data's physical
/// coordinates (origin, spacing and the image's direction matrix). `DataToWorld` is the
/// prop's matrix (vtkVolume). Distances along rays, and so the opacity correction, are
/// measured in data coordinates, as vtkFixedPointVolumeRayCastMapper measures them.
struct Volume
{
  const void* Scalars = nullptr;
  ScalarType Type = ScalarType::UInt8;
  std::array<int, 3> Dimensions = { 0, 0, 0 };
  int Components = 1;
  int Component = 0; // 0 .. Components - 1
  glm::dmat4 IndexToData{ 1.0 };
  glm::dmat4 DataToWorld{ 1.0 };

  std::ptrdiff_t Stride(int axis) const
  {
    return this->Components *
      (axis == 0 ? 1
                 : (axis == 1 ? std::ptrdiff_t(this->Dimensions[0])
                              : std::ptrdiff_t(this->Dimensions[0]) * this->Dimensions[1]));
  }
  /// The component's value of voxel 0; voxel (i, j, k) is Stride(0) i + Stride(1) j + Stride(2) k
  /// elements further.
  template <class T>
  const T* First() const
  {
    return static_cast<const T*>(this->Scalars) + this->Component;
  }
  /// Elements of the array from First() to its end: what a reader past the last voxel may touch.
  std::size_t ElementsFromFirst() const
  {
    return this->VoxelCount() * this->Components - this->Component;
  }
  /// The same grid reading component k.
  Volume OfComponent(int k) const
  {
    Volume v = *this;
    v.Component = k;
    return v;
  }
  std::size_t VoxelCount() const
  {
    return std::size_t(this->Dimensions[0]) * this->Dimensions[1] * this->Dimensions[2];
  }
  /// True when the grid has at least two voxels along every axis, which the renderers need
  /// (a sample interpolates between neighbours on a slice).
  bool IsRenderable() const
  {
    return this->Scalars && this->Dimensions[0] >= 2 && this->Dimensions[1] >= 2 &&
      this->Dimensions[2] >= 2 && this->Components >= 1 && this->Component >= 0 &&
      this->Component < this->Components;
  }
};

/// How the components of a volume make a sample (vtkVolumeProperty's IndependentComponents).
enum class ComponentMode
{
  /// Each component classified by its own transfer function, its opacity times its weight
  /// a_k; the sample is (sum of colour_k a_k, sum of a_k^2 / sum of a_k), as in
  /// vtkFixedPointVolumeRayCastMapper. One component is the plain case.
  Independent,
  /// Two components: the colour of the first, the opacity of the second.
  ColorAndOpacity,
  /// Four components of 0 .. 255: the colour the first three (over 255), the opacity of the
  /// fourth through the transfer function.
  RGBA
};

/// The smallest and largest finite scalar of the volume's component (NaN and infinities left
/// out); {0, 0} when it has none.
std::array<double, 2> ScalarRange(const Volume& volume);

/// The voxels of the volume's component that are not finite (always none for integer types).
struct NonFiniteCount
{
  std::size_t NaN = 0;      // samples that touch them are transparent
  std::size_t Infinite = 0; // +Inf and -Inf: they take the classification table's ends
};
NonFiniteCount CountNonFinite(const Volume& volume);

/// A copy of a floating-point volume's scalars, every component's +Inf and -Inf replaced by
/// the component's largest and smallest finite value (0 when it has none), so that
/// interpolation next to them stays finite; returns the volume over the copy. A volume with
/// no infinities is returned as it is and `storage` left empty.
Volume WithoutInfinities(const Volume& volume, std::vector<unsigned char>& storage);

/// Samples are interpolated in float32, which cannot tell apart values of the wide types
/// that lie far from zero (1e9 + [0, 200] as double or int32, uint32 above 4e9, int64 above
/// 1e12). For such a volume: a float32 copy of every component less its smallest value
/// (`offsets`, in the data's units), whose values float32 holds to the table's precision;
/// returns the volume over the copy. Any other volume is returned as it is, with `storage`
/// left empty and offsets of 0. A component needs it when its integers exceed 2^24 in
/// magnitude, or when double values lie more than 256 of their ranges from zero.
Volume RelativeToSmallest(
  const Volume& volume, std::vector<unsigned char>& storage, std::array<double, 4>& offsets);

} // namespace slicecast
