// Procedural volumes, transfer functions and cameras for the engine tests.
#pragma once

#include "PerRayRenderer.h"
#include "Renderer.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace slicecast
{
namespace testing
{

/// A volume that owns its scalars (the engine's Volume only borrows them).
struct OwnedVolume
{
  std::vector<std::uint8_t> Bytes;
  Volume View;
};

/// Random-ish smooth data of the given type: a blob in the middle, noise, empty corners,
/// and for floating types a few NaN voxels when `withNaN`.
OwnedVolume MakeVolume(
  ScalarType type, std::array<int, 3> dims, std::uint32_t seed, bool withNaN = false);

/// A volume and a scene over it with a transfer function from MakeTransferFunction.
struct TestScene
{
  OwnedVolume Data;
  VolumeScene Scene;
};
std::unique_ptr<TestScene> MakeScene(ScalarType type, std::array<int, 3> dims, std::uint32_t seed,
  int leafSize, std::uint32_t transferSeed, bool opaque);

/// A 10^3 block of one value, slices 0.5 apart along z (so 4.5 data units through along z,
/// 9 along x and y), coloured (1, 0.5, 0.25) with opacity 0.2 per unit distance 2: the
/// scene of the Beer-Lambert tests, whose answer is known without the engine.
struct UniformBlock
{
  std::vector<std::uint8_t> Data;
  VolumeScene Scene;
};
std::unique_ptr<UniformBlock> MakeUniformBlock();
/// The uniform block seen along z, parallel (16x16 pixels): its rays cross the slices 0.5 apart.
Camera UniformBlockCamera();

/// The centre of a volume in world coordinates.
glm::dvec3 WorldCentre(const Volume& v);

/// A transfer function over `mapping` with transparent stretches, colour ramps and an
/// opaque band; `opaque` raises opacities so that rays terminate.
TransferFunction MakeTransferFunction(
  const ScalarMapping& mapping, std::uint32_t seed, bool opaque);

/// A camera looking at `centre` from direction `from` (world units), parallel or perspective.
Camera MakeCamera(const glm::dvec3& centre, const glm::dvec3& from, double distance, bool parallel,
  int width, int height, double viewAngleDegrees = 30.0);

/// Renders one view with the object-order renderer and with the per-ray walk, and expects the
/// two images to agree within `tolerance` and the walk's to cover more than 1 / coverDivisor of
/// the image, so that an empty image cannot pass. Returns the object-order image; its counters
/// in `counters` unless null.
RGBAImage ExpectMatchesPerRayWalk(const VolumeScene& scene, const Camera& camera,
  const RenderSettings& settings, const std::string& what, float tolerance = 1e-5f,
  int coverDivisor = 20, FrameCounters* counters = nullptr);

/// A smooth volume without noise (uint16, anisotropic spacing): two overlapping Gaussian blobs
/// and a gentle ramp.
OwnedVolume MakeSmoothVolume(std::array<int, 3> dims);

/// Peak signal-to-noise ratio of two images over all four channels, peak 1 (0 for images of
/// different sizes, infinite for equal ones).
double PSNR(const RGBAImage& a, const RGBAImage& b);

/// Largest absolute difference of any channel of two images of one size.
float MaxDifference(const RGBAImage& a, const RGBAImage& b);
/// Number of pixels with any non-zero channel.
int CoveredPixels(const RGBAImage& image);

} // namespace testing
} // namespace slicecast
