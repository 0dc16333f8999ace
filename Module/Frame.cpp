#include "Frame.h"

#include "WorkerPool.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace slicecast
{
namespace
{

// Channel k's SampleLight: off unless the frame composites and either shades or has gradient
// opacity in the channel's transfer function; then the channel's gradients (built on first
// use) and, to shade, `shades` built for the settings' lights with the channel's material
// (channel 0's is the settings' own, the others' RenderSettings::ChannelMaterials) and the
// scene's matrix.
SampleLight PrepareLight(
  const VolumeScene& scene, const RenderSettings& settings, int k, ShadingTable& shades)
{
  SampleLight light;
  const TransferFunction& tf = scene.ChannelTransfer(k);
  const bool gradientOpacity = !tf.GradientOpacity.empty();
  if (settings.Blend != BlendMode::Composite || (!settings.Light.Shade && !gradientOpacity))
  {
    return light;
  }
  const GradientField& field = scene.ChannelGradients(k, settings.Threads);
  light.Normals = field.Normals.data();
  light.Magnitudes = field.Magnitudes.data();
  light.Components = scene.ChannelVolume(k).Components;
  if (gradientOpacity)
  {
    light.GradientOpacity = tf.GradientOpacity.data();
  }
  if (settings.Light.Shade)
  {
    Lighting lighting = settings.Light;
    if (k > 0)
    {
      const glm::dvec4& m = settings.ChannelMaterials[k - 1];
      lighting.Ambient = m.x, lighting.Diffuse = m.y, lighting.Specular = m.z,
      lighting.SpecularPower = m.w;
    }
    shades.Build(lighting, scene.GetVolume().DataToWorld);
    light.Shades = &shades;
  }
  return light;
}

// The channels' classification: channel 0's table `first` and the others' in `others`, built
// for `spacing` (parallel) or per unit distance (perspective), with the scene's weights and
// unit distances.
ChannelTables PrepareChannels(const VolumeScene& scene, const ClassificationTable& first,
  std::vector<ClassificationTable>& others, bool parallel, double spacing)
{
  ChannelTables t;
  t.Mode = scene.Components();
  t.Count = scene.ChannelCount();
  t.Tables[0] = &first;
  t.Weights[0] = scene.ChannelWeight(0);
  const bool tables = t.Mode != ComponentMode::RGBA; // RGBA's colour channels are read as they are
  others.resize(tables ? t.Count - 1 : 0);
  for (int k = 1; k < t.Count && tables; ++k)
  {
    const TransferFunction& tf = scene.ChannelTransfer(k);
    others[k - 1].Build(tf, parallel ? spacing : tf.UnitDistance);
    t.Tables[k] = &others[k - 1];
    t.Weights[k] = scene.ChannelWeight(k);
    t.UnitRatio[k] = static_cast<float>(scene.Transfer().UnitDistance / tf.UnitDistance);
  }
  return t;
}

// The largest spacing between consecutive slices along a ray of the view: the parallel
// spacing, or for perspective the largest over the rays through the image's corners, edge
// midpoints and centre (the spacing grows with the ray's angle to the principal axis, which
// is largest towards the image's edges).
double LargestRaySpacing(const ViewSetup& view)
{
  if (view.IsParallel())
    return view.ParallelSpacing();
  const int w = view.Width(), h = view.Height();
  double largest = 0.0;
  for (int s : { 0, (w - 1) / 2, w - 1 })
    for (int t : { 0, (h - 1) / 2, h - 1 })
    {
      const double d = view.SampleSpacing(s, t);
      if (d < HUGE_VAL)
        largest = std::max(largest, d);
    }
  return largest > 0.0 ? largest : view.ParallelSpacing();
}

// N for a ray whose slices lie `ratio` sample distances apart, where slices are not skipped:
// ceil(ratio) above 1 (with a hair of slack, so that a spacing equal to the distance is one
// sample, not two; at most MaximumSamplesPerSlice), 2 above HalfwayFrom with `halfway`
// (RenderSettings::HalfwaySamples), else 1.
int SamplesForRatio(double ratio, bool halfway)
{
  if (ratio > 1.0 + 1e-9 && ratio < HUGE_VAL)
    return static_cast<int>(
      std::min<double>(RenderSettings::MaximumSamplesPerSlice, std::ceil(ratio - 1e-9)));
  return halfway && ratio > RenderSettings::HalfwayFrom ? 2 : 1;
}

// Samples per slice spacing (N) and slices per sample (k) for RenderSettings::SampleDistance,
// HalfwaySamples, MidSlices and SliceStride at a ray spacing of `spacing`; samples between
// slices only where `between` (composite, one component).
void ChooseSampling(
  const RenderSettings& settings, bool between, double spacing, int& perSlice, int& perSample)
{
  perSlice = 1;
  perSample = std::max(1, settings.SliceStride);
  const double distance = settings.SampleDistance;
  if (distance > 0.0 && distance < HUGE_VAL && spacing > 0.0)
  {
    const double ratio = spacing / distance;
    const bool samplesEach = ratio > 1.0 + 1e-9; // the slices lie further apart than the distance
    if (!samplesEach)
      perSample = std::max(perSample, static_cast<int>(std::floor(1.0 / ratio + 1e-9)));
    if (samplesEach || perSample == 1)
      perSlice = SamplesForRatio(ratio, settings.HalfwaySamples);
  }
  if (settings.MidSlices)
  {
    perSlice = std::max(perSlice, 2);
    perSample = 1; // MidSlices' samples need both neighbouring slices, whatever the blend mode
  }
  if (!between)
    perSlice = 1;
  if (perSlice > 1)
    perSample = 1;
}

} // namespace

bool Frame::Prepare(const VolumeScene& scene, const Camera& camera, const RenderSettings& settings)
{
  if (!scene.IsReady() || !this->View.Compute(scene.GetVolume(), camera))
  {
    return false;
  }
  const int channels = scene.ChannelCount();
  const bool extreme = settings.Blend == BlendMode::Maximum || settings.Blend == BlendMode::Minimum;
  this->LargestSpacing = LargestRaySpacing(this->View);
  ChooseSampling(settings, settings.Blend == BlendMode::Composite && channels == 1,
    this->LargestSpacing, this->SamplesPerSlice, this->SlicesPerSample);
  this->PreIntegrated = settings.PreIntegrate && settings.Blend == BlendMode::Composite &&
    channels == 1 && this->SlicesPerSample == 1;
  this->Share = this->BetweenSlices() ? 1.0 / this->SamplesPerSlice : this->SlicesPerSample;
  this->Weights = BetweenWeights(this->SamplesPerSlice);
  this->SampleDistance = settings.SampleDistance;
  this->MidSlices = settings.MidSlices;
  this->HalfwaySamples = settings.HalfwaySamples;
  this->Threads = ResolveThreadCount(settings.Threads);
  this->UnitDistance = scene.Transfer().UnitDistance;
  this->Planes = this->View.SlicePlanes(scene.GetVolume(), settings.ClipPlanes);

  // 1. Classification, for the spacing a sample stands for: one number for a parallel view;
  // per ray for perspective, where the tables are per unit distance and PixelUnits scale them.
  const double spacing =
    camera.Parallel ? this->View.ParallelSpacing() * this->Share : this->UnitDistance;
  this->Table.Build(scene.Transfer(), spacing);
  if (this->PreIntegrated)
    this->Integrals.Build(this->Table);
  this->Mix = PrepareChannels(scene, this->Table, this->OtherTables, camera.Parallel, spacing);

  // 2. Shading and gradient opacity, every channel's for independent components.
  this->Light = PrepareLight(scene, settings, 0, this->Shades);
  this->ChannelsLit = false;
  if (channels > 1 && scene.Components() == ComponentMode::Independent)
  {
    this->ChannelLight[0] = this->Light;
    this->ChannelsLit = this->Light.IsOn();
    for (int k = 1; k < channels; ++k)
    {
      this->ChannelLight[k] = PrepareLight(scene, settings, k, this->ChannelShades[k - 1]);
      this->ChannelsLit = this->ChannelsLit || this->ChannelLight[k].IsOn();
    }
  }

  // 3. The other blend modes.
  this->Projection = IntensityProjection(settings.Blend, scene.Transfer(), scene.Mapping(),
    settings.AverageLo - scene.ChannelOffset(0), settings.AverageHi - scene.ChannelOffset(0));
  this->Extremes =
    channels > 1 && extreme ? std::make_unique<ChannelExtremes>(scene, settings.Blend) : nullptr;

  if (!camera.Parallel)
  {
    this->PixelUnits.resize(std::size_t(camera.Width) * camera.Height);
    if (this->BetweenSlices())
      this->PixelSamples.resize(this->PixelUnits.size());
  }
  return true;
}

void Frame::ComputePixelUnits(int t0, int t1)
{
  const int w = this->View.Width();
  const bool between = this->BetweenSlices();
  const double distance = this->SampleDistance > 0.0 ? this->SampleDistance : HUGE_VAL;
  // MidSlices gives every ray two samples per spacing at least; HalfwaySamples those whose
  // slices lie more than HalfwayFrom of the distance apart (as ChooseSampling).
  const int least = std::min(this->SamplesPerSlice, this->MidSlices ? 2 : 1);
  const bool halfway = this->HalfwaySamples && distance < HUGE_VAL;
  std::vector<double> spacings(w);
  for (int t = t0; t < t1; ++t)
  {
    this->View.RowSpacings(t, spacings.data());
    for (int s = 0; s < w; ++s)
    {
      const std::size_t p = std::size_t(t) * w + s;
      const double spacing = spacings[s];
      if (!between)
      {
        this->PixelUnits[p] = static_cast<float>(spacing / this->UnitDistance * this->Share);
        continue;
      }
      // This ray's N, by the frame's rule (ChooseSampling) at its own spacing.
      const double ratio = spacing / distance;
      const int perSlice =
        std::clamp(SamplesForRatio(ratio, halfway), least, this->SamplesPerSlice);
      this->PixelSamples[p] = static_cast<std::uint8_t>(perSlice);
      this->PixelUnits[p] = static_cast<float>(spacing / this->UnitDistance / perSlice);
    }
  }
}

const float* BetweenWeights(int perSlice)
{
  constexpr int Most = RenderSettings::MaximumSamplesPerSlice;
  static const std::array<std::array<float, Most + 1>, Most + 1> table = [] {
    std::array<std::array<float, Most + 1>, Most + 1> t{};
    for (int n = 1; n <= Most; ++n)
      for (int j = 0; j < n; ++j)
        t[n][j] = BetweenWeight(j, n);
    return t;
  }();
  return table[std::clamp(perSlice, 1, Most)].data();
}

} // namespace slicecast
