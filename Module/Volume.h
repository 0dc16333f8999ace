// A volume as the engine sees it: a borrowed block of scalars and where its voxels sit.
#pragma once

#include "Scalars.h"

#include <glm/glm.hpp>

#include <array>
#include <cstddef>

namespace slicecast
{

/// One-component point scalars on a regular grid, x fastest, borrowed from the caller (the
/// VTK glue hands over the vtkDataArray's memory; nothing is copied).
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
  glm::dmat4 IndexToData{ 1.0 };
  glm::dmat4 DataToWorld{ 1.0 };

  std::ptrdiff_t Stride(int axis) const
  {
    return axis == 0 ? 1
                     : (axis == 1 ? std::ptrdiff_t(this->Dimensions[0])
                                  : std::ptrdiff_t(this->Dimensions[0]) * this->Dimensions[1]);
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
      this->Dimensions[2] >= 2;
  }
};

/// The smallest and largest non-NaN scalar of the volume; {0, 0} when it has none.
std::array<double, 2> ScalarRange(const Volume& volume);

/// Number of NaN voxels (always 0 for integer types). Samples that touch them are transparent.
std::size_t CountNaN(const Volume& volume);

} // namespace slicecast
