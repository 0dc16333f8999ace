// Gradients, normal codes, shading tables, and shaded rendering against the per-ray walk.
#include "EngineTestData.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <random>

using namespace slicecast;
using namespace slicecast::testing;

namespace
{

double AngleDegrees(const glm::dvec3& a, const glm::dvec3& b)
{
  return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0)) * 180.0 /
    3.14159265358979;
}

// A lighting with one white headlight from `toEye` and a material of known weights.
Lighting Headlight(const glm::dvec3& toEye)
{
  Lighting l;
  l.Shade = true;
  l.Ambient = 0.3;
  l.Diffuse = 0.6;
  l.Specular = 0.25;
  l.SpecularPower = 12.0;
  l.ToEye = toEye;
  DirectionalLight head;
  head.Direction = toEye;
  head.Ambient = glm::dvec3(0.5);
  l.Lights.push_back(head);
  return l;
}

// A gradient-opacity table that hides weak gradients: 0 up to code 60, 1 from code 160.
std::vector<float> Ramp()
{
  std::vector<float> go(256);
  for (int i = 0; i < 256; ++i)
    go[i] = std::clamp((i - 60) / 100.0f, 0.0f, 1.0f);
  return go;
}

} // namespace

// Every direction comes back within the code's precision, and only the zero vector maps to
// the zero code.
TEST(NormalCode, RoundTripsWithinItsPrecision)
{
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  double worst = 0.0;
  for (int i = 0; i < 20000; ++i)
  {
    glm::dvec3 d(g(rng), g(rng), g(rng));
    if (i < 6)
      d = glm::dvec3(0.0), d[i / 2] = i % 2 ? 1.0 : -1.0; // the axes, -z among them
    const std::uint16_t code = NormalCode::Encode(d);
    ASSERT_NE(code, NormalCode::Zero);
    worst = std::max(worst, AngleDegrees(glm::dvec3(NormalCode::Decode(code)), d));
  }
  EXPECT_LT(worst, 1.0);
  EXPECT_EQ(NormalCode::Encode(glm::dvec3(0.0)), NormalCode::Zero);
  EXPECT_EQ(NormalCode::Decode(NormalCode::Zero), glm::vec3(0.0f));
}

// A linear field f(x) = a.x in data space, on a grid with anisotropic spacing and a rotated
// direction matrix: every voxel's normal is -a (one-sided differences are exact for a
// linear field too) and its magnitude code |a| * mean spacing * 255 / (range / 4).
TEST(GradientField, LinearFieldHasItsGradientEverywhere)
{
  for (ScalarType type : { ScalarType::Float32, ScalarType::Int16 })
  {
    const std::array<int, 3> dims = { 9, 7, 6 };
    Volume v;
    v.Type = type;
    v.Dimensions = dims;
    const glm::dmat4 rotation =
      glm::rotate(glm::dmat4(1.0), 0.4, glm::normalize(glm::dvec3(1.0, 2.0, -0.5)));
    v.IndexToData = rotation * glm::scale(glm::dmat4(1.0), glm::dvec3(0.7, 1.1, 1.6));
    v.IndexToData[3] = glm::dvec4(2.0, -1.0, 0.5, 1.0);
    const glm::dvec3 a(3.0, -2.0, 1.5);
    std::vector<std::uint8_t> bytes;
    DispatchScalarType(type, [&](auto tag) {
      using T = decltype(tag);
      bytes.resize(v.VoxelCount() * sizeof(T));
      T* data = reinterpret_cast<T*>(bytes.data());
      for (int k = 0; k < dims[2]; ++k)
        for (int j = 0; j < dims[1]; ++j)
          for (int i = 0; i < dims[0]; ++i)
          {
            const glm::dvec3 x(v.IndexToData * glm::dvec4(i, j, k, 1.0));
            // Integers: scaled up and offset so that rounding stays small against the slope.
            data[(std::size_t(k) * dims[1] + j) * dims[0] + i] = static_cast<T>(
              std::is_integral<T>::value ? std::lround(100.0 * glm::dot(a, x)) : glm::dot(a, x));
          }
    });
    v.Scalars = bytes.data();
    const double scale = type == ScalarType::Int16 ? 100.0 : 1.0;
    GradientField field;
    field.Build(v, 2);
    ASSERT_EQ(field.Normals.size(), v.VoxelCount());
    const std::array<double, 2> range = ScalarRange(v);
    const double mean = (0.7 + 1.1 + 1.6) / 3.0;
    const double code = glm::length(a) * scale * mean * 255.0 / (0.25 * (range[1] - range[0]));
    ASSERT_LT(code, 250.0);
    double worstAngle = 0.0, worstCode = 0.0;
    for (std::size_t i = 0; i < v.VoxelCount(); ++i)
    {
      worstAngle =
        std::max(worstAngle, AngleDegrees(glm::dvec3(NormalCode::Decode(field.Normals[i])), -a));
      worstCode = std::max(worstCode, std::abs(field.Magnitudes[i] - code));
    }
    EXPECT_LT(worstAngle, type == ScalarType::Int16 ? 1.5 : 0.8) << ScalarTypeName(type);
    EXPECT_LE(worstCode, 1.0) << ScalarTypeName(type);
  }
}

// A constant volume has no gradient: the zero normal and magnitude 0 everywhere; a NaN voxel
// gives its neighbours no direction rather than garbage.
TEST(GradientField, ConstantAndNaNVoxelsHaveNoDirection)
{
  std::vector<float> data(5 * 5 * 5, 2.0f);
  data[62] = std::nanf("");
  Volume v;
  v.Type = ScalarType::Float32;
  v.Dimensions = { 5, 5, 5 };
  v.Scalars = data.data();
  GradientField field;
  field.Build(v);
  for (std::size_t i = 0; i < data.size(); ++i)
  {
    EXPECT_EQ(field.Normals[i], NormalCode::Zero) << i;
    EXPECT_EQ(field.Magnitudes[i], 0) << i;
  }
}

// The table's entries for a normal facing the headlight, one at 60 degrees, one facing away
// (lit only two-sided) and the zero normal, against the formulas of ShadingTable: with a
// white light (the 16-bit gray table, to within its step) and a light whose blue is half (the
// float colour table, whose red channel is checked).
TEST(ShadingTable, FollowsThePhongTermsOfTheFixedPointMapper)
{
  for (bool white : { true, false })
  {
    const glm::dvec3 toEye(0.0, 0.0, 1.0);
    Lighting l = Headlight(toEye);
    if (!white)
      l.Lights[0].Diffuse.b = l.Lights[0].Specular.b = 0.5;
    ShadingTable table;
    table.Build(l, glm::dmat4(1.0));
    EXPECT_EQ(table.Monochrome, white);
    const float step = white ? 0.5f / ShadingTable::GrayScale : 0.0f; // rounding to the gray table
    const float ambient = 0.3f * 0.5f;
    const std::uint16_t facing = NormalCode::Encode(toEye);
    EXPECT_NEAR(table.At(facing).Diffuse.x, ambient + 0.6f, 1e-3f);
    EXPECT_NEAR(table.At(facing).Specular.y, 0.25f, 1e-3f);
    const glm::dvec3 tilted(std::sin(3.14159265358979 / 3), 0.0, 0.5);
    const std::uint16_t at60 = NormalCode::Encode(tilted);
    const glm::dvec3 n(NormalCode::Decode(at60));
    EXPECT_NEAR(table.At(at60).Diffuse.x, ambient + 0.6 * n.z, 1e-5 + step);
    EXPECT_NEAR(table.At(at60).Specular.x, 0.25 * std::pow(n.z, 12.0), 1e-5 + step);
    const std::uint16_t away = NormalCode::Encode(-toEye);
    EXPECT_NEAR(table.At(away).Diffuse.x, ambient, 1e-6f + step);
    EXPECT_EQ(table.At(away).Specular.x, 0.0f);
    EXPECT_NEAR(table.At(NormalCode::Zero).Diffuse.x, ambient, 1e-6f + step);
    l.TwoSided = true;
    table.Build(l, glm::dmat4(1.0));
    EXPECT_NEAR(table.At(away).Diffuse.x, ambient + 0.6f, 1e-3f);
    // The prop's matrix turns the normals: a quarter turn about y takes the normal -x in data
    // space to +z in the world, facing the eye, and +z away from it.
    l.TwoSided = false;
    table.Build(l, glm::rotate(glm::dmat4(1.0), 3.14159265358979 / 2, glm::dvec3(0.0, 1.0, 0.0)));
    EXPECT_NEAR(
      table.At(NormalCode::Encode(glm::dvec3(-1.0, 0.0, 0.0))).Diffuse.x, ambient + 0.6f, 1e-3f);
    EXPECT_NEAR(table.At(facing).Diffuse.x, ambient, 1e-3f);
  }
}

// Independent of the shared sampling code: an opaque slab whose values rise along +z, seen
// from -z under a headlight, shows colour * (ambient + diffuse) + specular, the normal (-z)
// facing the eye; with gradient opacity that hides its gradient, nothing.
TEST(ObjectOrderRenderer, ShadedSlabShowsTheLitColour)
{
  const std::array<int, 3> dims = { 12, 12, 12 };
  std::vector<std::uint8_t> data(12 * 12 * 12);
  for (int k = 0; k < 12; ++k)
    for (int i = 0; i < 144; ++i)
      data[k * 144 + i] = static_cast<std::uint8_t>(10 * k);
  Volume v;
  v.Scalars = data.data();
  v.Dimensions = dims;
  VolumeScene scene;
  ASSERT_TRUE(scene.SetVolume(v, 4));
  TransferFunction tf;
  tf.Color.assign(scene.Mapping().TableSize, glm::vec3(0.8f, 0.5f, 0.2f));
  tf.Opacity.assign(scene.Mapping().TableSize, 1.0f);
  ASSERT_TRUE(scene.SetTransferFunction(tf));
  const glm::dvec3 centre(5.5);
  const Camera cam = MakeCamera(centre, { 0.0, 0.0, -1.0 }, 40.0, true, 21, 19);
  RenderSettings settings;
  settings.Light = Headlight({ 0.0, 0.0, -1.0 });
  RGBAImage image;
  ObjectOrderRenderer renderer;
  ASSERT_TRUE(renderer.Render(scene, cam, settings, image));
  const glm::vec4 p = image.At(10, 9);
  const glm::vec3 expected = glm::vec3(0.8f, 0.5f, 0.2f) * (0.3f * 0.5f + 0.6f) + glm::vec3(0.25f);
  EXPECT_NEAR(p.a, 1.0f, 1e-6f);
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(p[c], expected[c], 1e-3f) << c;
  // Magnitude 10 per voxel over a range of 110: code 255 * 10 / 27.5, about 93, which the
  // ramp keeps; a ramp from 0 at code 100 hides it.
  std::vector<float> hide(256, 0.0f);
  for (int i = 100; i < 256; ++i)
    hide[i] = 1.0f;
  tf.GradientOpacity = hide;
  ASSERT_TRUE(scene.SetTransferFunction(tf));
  ASSERT_TRUE(renderer.Render(scene, cam, settings, image));
  EXPECT_EQ(CoveredPixels(image), 0);
}

// Shaded (white and coloured lights), with gradient opacity, and both: the object-order image
// is the per-ray walk's for all six principal axes, both projections and interpolations, with
// and without MidSlices, and differs from the unlit image.
TEST(ObjectOrderRenderer, MatchesPerRayWalkShadedAndWithGradientOpacity)
{
  const OwnedVolume vol = MakeVolume(ScalarType::Int16, { 23, 19, 17 }, 9u);
  VolumeScene scene;
  ASSERT_TRUE(scene.SetVolume(vol.View, 4));
  TransferFunction tf = MakeTransferFunction(scene.Mapping(), 1u, true);
  int trial = 0;
  for (int mode = 0; mode < 3; ++mode) // shaded, gradient opacity, both
  {
    tf.GradientOpacity = mode >= 1 ? Ramp() : std::vector<float>{};
    ASSERT_TRUE(scene.SetTransferFunction(tf));
    for (int axis = 0; axis < 3; ++axis)
      for (double sign : { -1.0, 1.0 })
      {
        ++trial;
        glm::dvec3 from(0.3, -0.2, 0.25);
        from[axis] = sign;
        const bool parallel = trial % 2 == 0;
        const Camera cam = MakeCamera(WorldCentre(vol.View), from, 45.0, parallel, 41, 37);
        RenderSettings settings;
        settings.Interpolate = trial % 5 == 3 ? Interpolation::Nearest : Interpolation::Linear;
        settings.MidSlices = trial % 3 == 1;
        settings.EarlyTermination = trial % 4 != 2;
        if (mode != 1)
        {
          settings.Light = Headlight(from);
          settings.Light.TwoSided = trial % 2 == 1;
          if (trial % 3 == 0) // a coloured light: the colour table rather than the gray one
            settings.Light.Lights[0].Diffuse = glm::dvec3(1.0, 0.7, 0.4);
        }
        const std::string what = "mode " + std::to_string(mode) + " trial " + std::to_string(trial);
        const RGBAImage objectOrder = ExpectMatchesPerRayWalk(scene, cam, settings, what);
        RGBAImage unlit;
        ObjectOrderRenderer renderer;
        TransferFunction plain = tf;
        plain.GradientOpacity.clear();
        VolumeScene flat;
        ASSERT_TRUE(flat.SetVolume(vol.View, 4));
        ASSERT_TRUE(flat.SetTransferFunction(plain));
        RenderSettings off = settings;
        off.Light.Shade = false;
        ASSERT_TRUE(renderer.Render(flat, cam, off, unlit)) << what;
        EXPECT_GT(MaxDifference(objectOrder, unlit), 0.05f) << what;
      }
  }
}

// Shaded images do not depend on the thread count either.
TEST(ObjectOrderRenderer, ShadedImageIsBitIdenticalForOneAndThreeThreads)
{
  const OwnedVolume vol = MakeVolume(ScalarType::UInt8, { 30, 26, 22 }, 5u);
  VolumeScene scene;
  ASSERT_TRUE(scene.SetVolume(vol.View, 4));
  TransferFunction tf = MakeTransferFunction(scene.Mapping(), 2u, true);
  tf.GradientOpacity = Ramp();
  ASSERT_TRUE(scene.SetTransferFunction(tf));
  const Camera cam = MakeCamera(WorldCentre(vol.View), { 0.4, -0.7, 0.3 }, 50.0, false, 64, 70);
  RenderSettings settings;
  settings.Light = Headlight({ 0.4, -0.7, 0.3 });
  RGBAImage one, three;
  ObjectOrderRenderer renderer;
  settings.Threads = 1;
  ASSERT_TRUE(renderer.Render(scene, cam, settings, one));
  settings.Threads = 3;
  ASSERT_TRUE(renderer.Render(scene, cam, settings, three));
  EXPECT_EQ(MaxDifference(one, three), 0.0f);
  EXPECT_GT(CoveredPixels(one), 64 * 70 / 20);
}
