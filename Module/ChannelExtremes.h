// Maximum and minimum intensity of a scene of several components.
#pragma once

#include "IntensityProjection.h"
#include "SliceResampler.h"
#include "VolumeScene.h"

#include <glm/glm.hpp>

#include <vector>

namespace slicecast
{

/// Maximum and minimum intensity of several components, as both renderers take them. Per
/// pixel `Count()` tallies: independent components each keep their own extreme; dependent
/// ones keep channel 0's (the opacity component) and the other channels' values at it.
class ChannelExtremes
{
public:
  /// `blend`: BlendMode::Maximum or BlendMode::Minimum.
  ChannelExtremes(const VolumeScene& scene, BlendMode blend);
  int Count() const { return this->Channels; }
  bool Independent() const { return this->Mode == ComponentMode::Independent; }
  /// Takes a sample (channels' entries, -1 for NaN, and values) into a pixel's tallies.
  void Take(RayTally* tallies, const int* entries, const float* values) const;
  /// The premultiplied pixel of a finished ray: independent, colour the sum of colour_k a_k
  /// and opacity the sum of a_k, a_k the extreme's opacity times the weight, each at most 1,
  /// as the fixed-point mapper adds them; dependent, the opacity component's extreme
  /// classified, coloured as composite colours it.
  glm::vec4 Pixel(const RayTally* tallies) const;

private:
  ComponentMode Mode;
  int Channels;
  bool Maximum;
  std::vector<IntensityProjection> Projections; // one per channel (dependent: channel 0's)
  std::vector<EntryLookup> Lookups;
  const VolumeScene& Scene;
};

} // namespace slicecast
