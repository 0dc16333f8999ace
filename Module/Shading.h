// Shading and gradient opacity: per-voxel gradients stored compactly, and the per-frame
// tables that turn a voxel's gradient into diffuse and specular light.
#pragma once

#include "Volume.h"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace slicecast
{

/// Unit directions in 16 bits: the octahedral map (the sphere folded onto the octahedron
/// |x| + |y| + |z| = 1, the lower half unfolded over the corners of the square) quantized
/// to 256 x 256 codes, within 1 degree of the direction (0.91 at worst over 20000 random
/// directions, NormalCode test). Code 0 is kept for "no direction" (a zero gradient); the
/// corner it would stand for, -z, is also code 0xFFFF.
namespace NormalCode
{
constexpr std::uint16_t Zero = 0;
constexpr int Count = 65536;
std::uint16_t Encode(const glm::dvec3& direction);
/// The unit direction of a code (0 for Zero).
glm::vec3 Decode(std::uint16_t code);
} // namespace NormalCode

/// The gradient of every voxel, by central differences (one-sided on the volume's faces) in
/// index space, taken to data space through the volume's IndexToData (spacing and direction
/// matrix, so anisotropic spacing is honoured): the normal, which points down the gradient
/// (out of bright structures), as a NormalCode and the magnitude in 8 bits. Three bytes a
/// voxel, computed once per data change.
///
/// Memory layout: two arrays in the volume's voxel order (x fastest), so that a sample's
/// four voxels on a slice sit at the same offsets in both as in the scalars.
struct GradientField
{
  std::vector<std::uint16_t> Normals;
  std::vector<std::uint8_t> Magnitudes;
  /// Magnitude code = round(min(255, |gradient| * MagnitudeScale)), the gradient in scalar
  /// units per mean voxel spacing: code 255 stands for a quarter of the scalar range, as in
  /// vtkFixedPointVolumeRayCastMapper, whose gradient-opacity table covers [0, range / 4]
  /// (MaximumMagnitude) in 256 entries.
  double MagnitudeScale = 1.0;
  double MaximumMagnitude = 1.0;

  /// Builds from the volume with `threads` threads (at least 1). NaN voxels, and the
  /// neighbours whose differences they enter, get the zero gradient.
  void Build(const Volume& volume, int threads = 1);
  bool IsBuilt() const { return !this->Normals.empty(); }
  std::size_t MemoryBytes() const { return this->Normals.size() * 3; }
};

/// A directional light, in world coordinates; its colours times its intensity. (A VTK light's
/// ambient colour is black unless set, so by default the ambient term is 0, as in VTK.)
struct DirectionalLight
{
  glm::dvec3 Direction{ 0.0, 0.0, 1.0 }; // from the surface toward the light
  glm::dvec3 Ambient{ 0.0 };
  glm::dvec3 Diffuse{ 1.0 };
  glm::dvec3 Specular{ 1.0 };
};

/// What shading needs of a frame: the material (vtkVolumeProperty's ambient, diffuse,
/// specular and specular power), the lights that are on, the view direction (world, from
/// the surface toward the eye) and two-sided lighting.
struct Lighting
{
  bool Shade = false;
  double Ambient = 0.1, Diffuse = 0.7, Specular = 0.2, SpecularPower = 10.0;
  std::vector<DirectionalLight> Lights;
  glm::dvec3 ToEye{ 0.0, 0.0, 1.0 };
  bool TwoSided = false;
};

/// Per NormalCode of a frame: the diffuse factor (ambient included) and the specular light,
/// both per colour channel, for the normal that the code gives in data space seen through
/// the prop's matrix, as vtkEncodedGradientShader computes them for
/// vtkFixedPointVolumeRayCastMapper: summed over the lights, ambient Ka I, diffuse
/// Kd I (n.l) where n.l > 0, specular Ks I (n.h)^p where also n.h > 0.001, h halfway between
/// the light and the eye; with two-sided lighting a normal facing away from the eye is
/// turned round first. One view direction for the whole frame, perspective too. A shaded
/// sample of colour c and opacity a adds (c a diffuse + a specular, a), not clamped (the
/// pixel is, at the end, as there). The zero normal gets the ambient light only.
///
/// Memory layout: one 24-byte entry a code, diffuse and specular together, so that a voxel's
/// lookup touches one cache line. A sample reads four entries, and waiting for them was most
/// of a shaded frame's time with the 1.5 MB table, which outgrows the L2 cache; so when every
/// light is gray (VTK's default white lights are), the table is `Gray` instead: per code the
/// two factors in 16-bit fixed point (units of 1 / GrayScale, up to 16), 256 KB in all.
struct ShadingTable
{
  struct Entry
  {
    glm::vec3 Diffuse;
    glm::vec3 Specular;
  };
  struct GrayEntry
  {
    std::uint16_t Diffuse, Specular;
  };
  static constexpr float GrayScale = 4096.0f;
  bool Monochrome = false;
  std::vector<Entry> Entries;  // when not Monochrome
  std::vector<GrayEntry> Gray; // when Monochrome
  const Entry& operator[](std::uint16_t code) const { return this->Entries[code]; }
  /// Entry `code` as colours, whichever table holds it (for tests and the slow paths).
  Entry At(std::uint16_t code) const
  {
    if (!this->Monochrome)
      return this->Entries[code];
    const GrayEntry& g = this->Gray[code];
    return { glm::vec3(g.Diffuse / GrayScale), glm::vec3(g.Specular / GrayScale) };
  }

  /// `dataToWorld`: the volume's DataToWorld; normals go to world space by its inverse
  /// transpose.
  void Build(const Lighting& lighting, const glm::dmat4& dataToWorld);
};

} // namespace slicecast
