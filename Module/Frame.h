// The state of one frame: the view, the classification and shading tables, the lights, the
// clipping planes in slice terms and the per-pixel sample spacings, prepared once.
#pragma once

#include "ChannelExtremes.h"
#include "IntensityProjection.h"
#include "RenderSettings.h"
#include "ScanlineSampler.h"
#include "Shading.h"
#include "TransferFunction.h"
#include "ViewSetup.h"
#include "VolumeScene.h"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace slicecast
{

/// Where the samples between two slice samples lie for N samples per spacing: entry j (1 .. N -
/// 1) is BetweenWeight(j, N); entry 0 is 0. For N up to RenderSettings::MaximumSamplesPerSlice.
const float* BetweenWeights(int perSlice);

/// What every ray of a frame is sampled, classified, lit and clipped with, prepared once from
/// the scene, the camera and the settings (Prepare), then only read: by every band of the
/// object-order renderer, and by the per-ray reference, so that both take the same samples
/// with the same numbers.
///
/// Sampling (RenderSettings::SampleDistance, HalfwaySamples, MidSlices, SliceStride): a ray takes
/// `SamplesPerSlice` samples per slice spacing (the slice's and those between it and the
/// previous slice: composite frames of one component only), or one every `SlicesPerSample`
/// slices; each sample stands for `Share` slice spacings in the opacity correction.
///
/// Not copyable: the channel mix and the lights point into the frame's own tables. Memory is
/// reused from frame to frame.
class Frame
{
public:
  Frame() = default;
  Frame(const Frame&) = delete;
  Frame& operator=(const Frame&) = delete;

  /// Prepares everything but the pixel units (ComputePixelUnits). Returns false when the scene
  /// is not ready or the camera is degenerate (then nothing else is prepared).
  bool Prepare(const VolumeScene& scene, const Camera& camera, const RenderSettings& settings);
  /// Perspective: the pixel units of rows [t0, t1) (several threads may fill disjoint rows).
  void ComputePixelUnits(int t0, int t1);

  ViewSetup View;
  int SamplesPerSlice = 1; // N >= 1; above 1 only for composite frames of one component
  int SlicesPerSample = 1; // k >= 1; 1 where SamplesPerSlice is above 1
  double Share = 1.0;      // slice spacings per sample: 1 / SamplesPerSlice, or SlicesPerSample
  const float* Weights = nullptr; // BetweenWeights(SamplesPerSlice)
  /// Pre-integrated classification (RenderSettings::PreIntegrate, where it applies): samples
  /// are classified as the segments they end (ClassifySegment, with Integrals), on the path of
  /// samples between slices whatever SamplesPerSlice is, since a segment reads both slices.
  bool PreIntegrated = false;
  SegmentIntegrals Integrals; // of Table; built only when PreIntegrated
  /// Whether samples are taken between slices (SamplesPerSlice above 1), or the samples on
  /// slices need the slice before them (PreIntegrated).
  bool BetweenSlices() const { return this->SamplesPerSlice > 1 || this->PreIntegrated; }
  /// The largest data-space distance between consecutive slices along a ray of the view.
  double LargestSpacing = 1.0;
  int Threads = 1; // RenderSettings::Threads resolved (ResolveThreadCount)

  /// Channel 0's classification for the frame's spacing (parallel) or per unit distance
  /// (perspective); several components: every channel's, with their weights (Mix).
  ClassificationTable Table;
  std::vector<ClassificationTable> OtherTables; // channels 1 .. (not RGBA)
  ChannelTables Mix;

  /// Shading and gradient opacity of channel 0 (off when neither is on), and with independent
  /// components every channel's (ChannelLight[0] is Light), lit when any is (ChannelsLit).
  ShadingTable Shades;
  SampleLight Light;
  std::array<ShadingTable, 3> ChannelShades;
  std::array<SampleLight, 4> ChannelLight;
  bool ChannelsLit = false;

  /// The clipping planes in slice terms (ViewSetup::SlicePlanes).
  std::vector<glm::dvec4> Planes;
  /// The blend modes other than composite: one component's arithmetic (Projection), and
  /// several components' maximum or minimum (Extremes, null otherwise).
  IntensityProjection Projection;
  std::unique_ptr<ChannelExtremes> Extremes;

  /// Perspective: per pixel (rows bottom to top), the spacing of its ray's samples in unit
  /// distances of channel 0, Share included; empty for parallel views, whose spacing is in
  /// the tables.
  std::vector<float> PixelUnits;
  /// Perspective with samples between slices: per pixel, its ray's N (1 .. SamplesPerSlice),
  /// which follows the ray's own spacing, so that the rays near the image's centre, which
  /// cross the slices closest, take no more samples than they need; Share is 1 / N there.
  std::vector<std::uint8_t> PixelSamples;

private:
  double UnitDistance = 1.0;
  double SampleDistance = 0.0; // RenderSettings::SampleDistance
  bool MidSlices = false;      // RenderSettings::MidSlices
  bool HalfwaySamples = false; // RenderSettings::HalfwaySamples
};

} // namespace slicecast
