// Volumes of several components: independent components with their own transfer functions
// and weights, colour and opacity from two components, and RGBA, against the per-ray walk and
// against one-component scenes that must give the same image.
#include "EngineTestData.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

using namespace slicecast;
using namespace slicecast::testing;

namespace
{

// Interleaves one-component volumes of one type (and one grid) into tuples.
struct Interleaved
{
  std::vector<std::uint8_t> Bytes;
  Volume View;
};

Interleaved Interleave(const std::vector<const OwnedVolume*>& parts)
{
  Interleaved out;
  out.View = parts[0]->View;
  out.View.Components = static_cast<int>(parts.size());
  const std::size_t n = out.View.VoxelCount();
  DispatchScalarType(out.View.Type, [&](auto tag) {
    using T = decltype(tag);
    out.Bytes.resize(n * parts.size() * sizeof(T));
    T* data = reinterpret_cast<T*>(out.Bytes.data());
    for (std::size_t k = 0; k < parts.size(); ++k)
    {
      const T* from = reinterpret_cast<const T*>(parts[k]->Bytes.data());
      for (std::size_t i = 0; i < n; ++i)
        data[i * parts.size() + k] = from[i];
    }
  });
  out.View.Scalars = out.Bytes.data();
  return out;
}

// A volume of one value everywhere, on the grid of `like`.
OwnedVolume Constant(const OwnedVolume& like, double value)
{
  OwnedVolume out = like;
  DispatchScalarType(like.View.Type, [&](auto tag) {
    using T = decltype(tag);
    T* data = reinterpret_cast<T*>(out.Bytes.data());
    for (std::size_t i = 0; i < like.View.VoxelCount(); ++i)
      data[i] = static_cast<T>(value);
  });
  out.View.Scalars = out.Bytes.data();
  return out;
}

} // namespace

// Independent 2, 3 and 4 components of several types, dependent colour and opacity, and RGBA:
// the object-order image is the per-ray walk's for the six principal axes, both projections
// and interpolations, shaded or not, with gradient opacity on one component.
TEST(Components, MatchPerRayWalkInEveryMode)
{
  struct Case
  {
    ScalarType Type;
    int Count;
    ComponentMode Mode;
  };
  const Case cases[] = { { ScalarType::UInt8, 2, ComponentMode::Independent },
    { ScalarType::Int16, 3, ComponentMode::Independent },
    { ScalarType::Float32, 4, ComponentMode::Independent },
    { ScalarType::UInt16, 2, ComponentMode::ColorAndOpacity },
    { ScalarType::UInt8, 4, ComponentMode::RGBA } };
  int trial = 0;
  for (const Case& k : cases)
  {
    std::vector<OwnedVolume> parts;
    for (int c = 0; c < k.Count; ++c)
      parts.push_back(MakeVolume(k.Type, { 23, 19, 17 }, 9u + 7u * c));
    std::vector<const OwnedVolume*> pointers;
    for (const OwnedVolume& p : parts)
      pointers.push_back(&p);
    const Interleaved vol = Interleave(pointers);
    VolumeScene scene;
    ASSERT_TRUE(scene.SetVolume(vol.View, 4, nullptr, k.Mode));
    std::vector<TransferFunction> tfs;
    std::vector<float> weights;
    const int functions = k.Mode == ComponentMode::RGBA ? 1 : k.Count;
    for (int c = 0; c < functions; ++c)
    {
      tfs.push_back(MakeTransferFunction(scene.ChannelMapping(c), 1u + c, c == 0));
      tfs.back().UnitDistance = 1.0 + 0.5 * c;
      if (c == 1) // gradient opacity on one component: 0 up to code 40, 1 from 120
      {
        tfs.back().GradientOpacity.resize(256);
        for (int g = 0; g < 256; ++g)
          tfs.back().GradientOpacity[g] = std::clamp((g - 40) / 80.0f, 0.0f, 1.0f);
      }
    }
    for (int c = 0; c < k.Count; ++c)
      weights.push_back(c == 2 ? 0.0f : 1.0f - 0.2f * c); // one weight of 0 among them
    std::string why;
    ASSERT_TRUE(scene.SetTransferFunctions(tfs, weights, &why)) << why;
    for (int axis = 0; axis < 3; ++axis)
      for (double sign : { -1.0, 1.0 })
      {
        ++trial;
        glm::dvec3 from(0.3, -0.2, 0.25);
        from[axis] = sign;
        const bool parallel = trial % 2 == 0;
        RenderSettings settings;
        settings.Interpolate = trial % 5 == 3 ? Interpolation::Nearest : Interpolation::Linear;
        settings.EarlyTermination = trial % 3 != 1;
        settings.MidSlices = trial % 4 == 0; // ignored with several components, both ways
        if (trial % 2 == 1)
        {
          settings.Light.Shade = true;
          settings.Light.ToEye = from;
          settings.Light.Lights.push_back(
            DirectionalLight{ from, glm::dvec3(0.2), glm::dvec3(0.8), glm::dvec3(0.5) });
          settings.ChannelMaterials[0] = glm::dvec4(0.3, 0.5, 0.6, 20.0);
        }
        ExpectMatchesPerRayWalk(scene,
          MakeCamera(WorldCentre(vol.View), from, 45.0, parallel, 41, 37), settings,
          std::string(ScalarTypeName(k.Type)) + " x" + std::to_string(k.Count) + " trial " +
            std::to_string(trial));
      }
  }
}

// Independent components whose second weighs nothing draw the first alone: the image of the
// one-component scene of the first, unshaded and shaded.
TEST(Components, ZeroWeightLeavesTheOtherComponentAlone)
{
  const OwnedVolume first = MakeVolume(ScalarType::Int16, { 26, 21, 18 }, 4u);
  const OwnedVolume second = MakeVolume(ScalarType::Int16, { 26, 21, 18 }, 44u);
  const Interleaved both = Interleave({ &first, &second });
  VolumeScene single, pair;
  ASSERT_TRUE(single.SetVolume(first.View, 4));
  ASSERT_TRUE(pair.SetVolume(both.View, 4));
  const TransferFunction tf = MakeTransferFunction(single.Mapping(), 3u, true);
  ASSERT_TRUE(single.SetTransferFunction(tf));
  ASSERT_TRUE(pair.SetTransferFunctions(
    { tf, MakeTransferFunction(pair.ChannelMapping(1), 5u, true) }, { 1.0f, 0.0f }));
  for (bool parallel : { true, false })
    for (bool shade : { false, true })
    {
      const glm::dvec3 from(0.4, 0.7, -0.3);
      const Camera cam = MakeCamera(WorldCentre(first.View), from, 50.0, parallel, 45, 39);
      RenderSettings settings;
      if (shade)
      {
        settings.Light.Shade = true;
        settings.Light.ToEye = from;
        settings.Light.Lights.push_back(
          DirectionalLight{ from, glm::dvec3(0.0), glm::dvec3(0.9), glm::dvec3(0.6) });
      }
      RGBAImage a, b;
      ObjectOrderRenderer renderer;
      ASSERT_TRUE(renderer.Render(single, cam, settings, a));
      ASSERT_TRUE(renderer.Render(pair, cam, settings, b));
      EXPECT_LE(MaxDifference(a, b), 1e-6f) << (shade ? "shaded" : "unshaded");
      EXPECT_GT(CoveredPixels(a), 45 * 39 / 20);
    }
}

// Dependent components with a constant colour channel, and RGBA with constant red, green and
// blue, draw what one component coloured with that colour draws.
TEST(Components, DependentModesColourTheOpacityComponent)
{
  const OwnedVolume shape = MakeVolume(ScalarType::UInt8, { 24, 22, 19 }, 6u);
  VolumeScene single;
  ASSERT_TRUE(single.SetVolume(shape.View, 4));
  TransferFunction tf = MakeTransferFunction(single.Mapping(), 2u, false);
  const glm::vec3 colour(200.0f / 255.0f, 100.0f / 255.0f, 50.0f / 255.0f);
  for (glm::vec3& c : tf.Color)
    c = colour;
  ASSERT_TRUE(single.SetTransferFunction(tf));
  const Camera cam = MakeCamera(WorldCentre(shape.View), { -0.5, 0.3, 0.6 }, 50.0, false, 43, 41);
  RGBAImage expected;
  ObjectOrderRenderer renderer;
  ASSERT_TRUE(renderer.Render(single, cam, RenderSettings{}, expected));
  ASSERT_GT(CoveredPixels(expected), 43 * 41 / 20);

  // RGBA: red, green, blue constant, opacity from the shape.
  const OwnedVolume r = Constant(shape, 200), g = Constant(shape, 100), b = Constant(shape, 50);
  const Interleaved rgba = Interleave({ &r, &g, &b, &shape });
  VolumeScene four;
  ASSERT_TRUE(four.SetVolume(rgba.View, 4, nullptr, ComponentMode::RGBA));
  ASSERT_TRUE(four.SetTransferFunctions({ tf }, {}));
  RGBAImage image;
  ASSERT_TRUE(renderer.Render(four, cam, RenderSettings{}, image));
  EXPECT_LE(MaxDifference(expected, image), 1e-6f);

  // Colour from a constant first component, opacity from the second.
  const OwnedVolume hue = Constant(shape, 7);
  const Interleaved two = Interleave({ &hue, &shape });
  VolumeScene pair;
  ASSERT_TRUE(pair.SetVolume(two.View, 4, nullptr, ComponentMode::ColorAndOpacity));
  TransferFunction colours;
  colours.Color.assign(pair.ChannelMapping(1).TableSize, colour);
  colours.Opacity.assign(pair.ChannelMapping(1).TableSize, 1.0f);
  ASSERT_TRUE(pair.SetTransferFunctions({ tf, colours }, {}));
  ASSERT_TRUE(renderer.Render(pair, cam, RenderSettings{}, image));
  EXPECT_LE(MaxDifference(expected, image), 1e-6f);
}

// What cannot be mixed is refused with a reason.
TEST(Components, RefusesWhatDoesNotFit)
{
  const OwnedVolume a = MakeVolume(ScalarType::Int16, { 8, 8, 8 }, 1u);
  const Interleaved three = Interleave({ &a, &a, &a });
  VolumeScene scene;
  std::string why;
  EXPECT_FALSE(scene.SetVolume(three.View, 4, &why, ComponentMode::RGBA));
  EXPECT_NE(why.find("RGBA"), std::string::npos);
  EXPECT_FALSE(scene.SetVolume(three.View, 4, &why, ComponentMode::ColorAndOpacity));
  ASSERT_TRUE(scene.SetVolume(three.View, 4, &why));
  EXPECT_FALSE(
    scene.SetTransferFunctions({ MakeTransferFunction(scene.Mapping(), 1u, false) }, {}, &why));
  EXPECT_FALSE(scene.IsReady());
}

// Maximum and minimum intensity of several components: independent (each its own extreme,
// added), colour and opacity, and RGBA (the opacity component's extreme and the tuple there),
// the object-order image against the per-ray walk, both projections and interpolations.
TEST(Components, ExtremeIntensityMatchesPerRayWalk)
{
  const ComponentMode modes[] = { ComponentMode::Independent, ComponentMode::ColorAndOpacity,
    ComponentMode::RGBA };
  int trial = 0;
  for (ComponentMode mode : modes)
  {
    const int count =
      mode == ComponentMode::ColorAndOpacity ? 2 : (mode == ComponentMode::RGBA ? 4 : 3);
    std::vector<OwnedVolume> parts;
    for (int c = 0; c < count; ++c)
      parts.push_back(MakeVolume(ScalarType::UInt8, { 25, 21, 18 }, 31u + 5u * c));
    std::vector<const OwnedVolume*> pointers;
    for (const OwnedVolume& p : parts)
      pointers.push_back(&p);
    const Interleaved vol = Interleave(pointers);
    VolumeScene scene;
    ASSERT_TRUE(scene.SetVolume(vol.View, 4, nullptr, mode));
    std::vector<TransferFunction> tfs;
    const int functions = mode == ComponentMode::RGBA ? 1 : count;
    for (int c = 0; c < functions; ++c)
    {
      tfs.push_back(MakeTransferFunction(scene.ChannelMapping(c), 3u + c, false));
      for (float& a : tfs.back().Opacity)
        a = std::min(1.0f, a + 0.05f); // every extreme shows
    }
    std::vector<float> weights(count, 1.0f);
    weights[1] = 0.5f;
    ASSERT_TRUE(scene.SetTransferFunctions(
      tfs, mode == ComponentMode::Independent ? weights : std::vector<float>{}));
    for (BlendMode blend : { BlendMode::Maximum, BlendMode::Minimum })
      for (bool parallel : { true, false })
      {
        ++trial;
        RenderSettings settings;
        settings.Blend = blend;
        settings.Interpolate = trial % 3 == 1 ? Interpolation::Nearest : Interpolation::Linear;
        const glm::dvec3 from(0.5 - 0.1 * trial, 0.3, -0.7);
        ExpectMatchesPerRayWalk(scene,
          MakeCamera(WorldCentre(vol.View), from, 50.0, parallel, 39, 35), settings,
          "mode " + std::to_string(static_cast<int>(mode)) + " trial " + std::to_string(trial),
          1e-6f);
      }
  }
}

// Independent components whose second weighs nothing, and RGBA of constant colour, give the
// one-component maximum and minimum images.
TEST(Components, ExtremeIntensityReducesToOneComponent)
{
  const OwnedVolume shape = MakeVolume(ScalarType::UInt8, { 24, 22, 19 }, 6u);
  const OwnedVolume other = MakeVolume(ScalarType::UInt8, { 24, 22, 19 }, 60u);
  VolumeScene single;
  ASSERT_TRUE(single.SetVolume(shape.View, 4));
  TransferFunction tf = MakeTransferFunction(single.Mapping(), 2u, false);
  for (float& a : tf.Opacity)
    a = std::min(1.0f, a + 0.05f);
  const glm::vec3 colour(200.0f / 255.0f, 100.0f / 255.0f, 50.0f / 255.0f);
  TransferFunction plain = tf;
  for (glm::vec3& c : plain.Color)
    c = colour;
  const Interleaved two = Interleave({ &shape, &other });
  VolumeScene pair;
  ASSERT_TRUE(pair.SetVolume(two.View, 4));
  ASSERT_TRUE(pair.SetTransferFunctions(
    { tf, MakeTransferFunction(pair.ChannelMapping(1), 5u, false) }, { 1.0f, 0.0f }));
  const OwnedVolume r = Constant(shape, 200), g = Constant(shape, 100), b = Constant(shape, 50);
  const Interleaved rgba = Interleave({ &r, &g, &b, &shape });
  VolumeScene four;
  ASSERT_TRUE(four.SetVolume(rgba.View, 4, nullptr, ComponentMode::RGBA));
  ASSERT_TRUE(four.SetTransferFunctions({ plain }, {}));
  const Camera cam = MakeCamera(WorldCentre(shape.View), { -0.5, 0.3, 0.6 }, 50.0, false, 43, 41);
  for (BlendMode blend : { BlendMode::Maximum, BlendMode::Minimum })
  {
    RenderSettings settings;
    settings.Blend = blend;
    ObjectOrderRenderer renderer;
    RGBAImage expected, image;
    ASSERT_TRUE(single.SetTransferFunction(tf));
    ASSERT_TRUE(renderer.Render(single, cam, settings, expected));
    ASSERT_GT(CoveredPixels(expected), 43 * 41 / 20);
    ASSERT_TRUE(renderer.Render(pair, cam, settings, image));
    EXPECT_LE(MaxDifference(expected, image), 1e-6f) << "independent";
    ASSERT_TRUE(single.SetTransferFunction(plain));
    ASSERT_TRUE(renderer.Render(single, cam, settings, expected));
    ASSERT_TRUE(renderer.Render(four, cam, settings, image));
    EXPECT_LE(MaxDifference(expected, image), 1e-6f) << "RGBA";
  }
}
