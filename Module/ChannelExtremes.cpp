#include "ChannelExtremes.h"

#include <algorithm>

namespace slicecast
{

ChannelExtremes::ChannelExtremes(const VolumeScene& scene, BlendMode blend)
  : Mode(scene.Components())
  , Channels(scene.ChannelCount())
  , Maximum(blend == BlendMode::Maximum)
  , Scene(scene)
{
  for (int k = 0; k < this->Channels; ++k)
  {
    if (k == 0 || this->Mode == ComponentMode::Independent)
      this->Projections.emplace_back(blend, scene.ChannelTransfer(k), scene.ChannelMapping(k));
    this->Lookups.emplace_back(scene.ChannelMapping(k));
  }
}

void ChannelExtremes::Take(RayTally* tallies, const int* entries, const float* values) const
{
  if (this->Mode == ComponentMode::Independent)
  {
    for (int k = 0; k < this->Channels; ++k)
      if (entries[k] >= 0)
        this->Projections[k].Extreme(tallies[k], values[k]);
    return;
  }
  if (entries[0] < 0 || !this->Projections[0].Extreme(tallies[0], values[0]))
    return;
  for (int k = 1; k < this->Channels; ++k) // the tuple at the new extreme
  {
    tallies[k].Value = values[k];
    tallies[k].Taken = entries[k] >= 0 ? 1 : 0;
  }
}

glm::vec4 ChannelExtremes::Pixel(const RayTally* tallies) const
{
  if (this->Mode == ComponentMode::Independent)
  {
    glm::vec3 rgb(0.0f);
    float sum = 0.0f;
    for (int k = 0; k < this->Channels; ++k)
    {
      const glm::vec4 p = this->Projections[k].Pixel(tallies[k]) * this->Scene.ChannelWeight(k);
      rgb += glm::vec3(p);
      sum += p.a;
    }
    return glm::vec4(glm::min(rgb, glm::vec3(1.0f)), std::min(sum, 1.0f));
  }
  if (tallies[0].Taken == 0)
    return glm::vec4(0.0f);
  const glm::vec4 p = this->Projections[0].Pixel(tallies[0]);
  if (this->Mode == ComponentMode::ColorAndOpacity)
  {
    if (tallies[1].Taken == 0)
      return glm::vec4(0.0f);
    const int e = this->Lookups[1].operator()<float>(tallies[1].Value);
    return glm::vec4(this->Scene.ChannelTransfer(1).Color[e] * p.a, p.a);
  }
  const glm::vec3 rgb = glm::clamp(
    glm::vec3(tallies[1].Value, tallies[2].Value, tallies[3].Value) * (1.0f / 255.0f), 0.0f, 1.0f);
  return glm::vec4(rgb * p.a, p.a);
}

} // namespace slicecast
