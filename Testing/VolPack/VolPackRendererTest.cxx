// SliceCastVolPackTest: the VolPack peer renders what the benchmark asks for — registered
// with the VTK camera, with opacity per unit data distance, the two modes alike.
#include "VolPackRenderer.h"

#include <gtest/gtest.h>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace
{
using slicecast::VolPackMode;
using slicecast::VolPackRenderer;
using slicecast::VolPackScene;
using slicecast::VolPackView;

const VolPackMode Modes[] = { VolPackMode::DynamicOctree, VolPackMode::PreClassified };

const char* Name(VolPackMode mode)
{
  return mode == VolPackMode::DynamicOctree ? "dynamic" : "pre-classified";
}

void ToRowMajor(const glm::dmat4& m, double out[16])
{
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      out[4 * r + c] = m[c][r];
    }
  }
}

// A VTK-style parallel camera looking at `focus` along `direction` (world), with
// vtkCamera's composite projection: OpenGL ortho * look-at, NDC in [-1,1]^3.
VolPackView MakeView(const VolPackScene& scene, glm::dvec3 direction, glm::dvec3 up,
  double parallelScale, int width, int height, glm::dvec3 focus)
{
  VolPackView view;
  glm::dmat4 indexToWorld(1.0);
  for (int a = 0; a < 3; ++a)
  {
    indexToWorld[a][a] = scene.Spacing[a];
  }
  direction = glm::normalize(direction);
  const double distance = 500.0;
  const glm::dmat4 worldToEye = glm::lookAt(focus - distance * direction, focus, up);
  const double aspect = static_cast<double>(width) / height;
  const glm::dmat4 eyeToClip = glm::ortho(-parallelScale * aspect, parallelScale * aspect,
    -parallelScale, parallelScale, distance - 300.0, distance + 300.0);
  ToRowMajor(indexToWorld, view.IndexToWorld);
  ToRowMajor(eyeToClip * worldToEye, view.WorldToClip);
  view.Width = width;
  view.Height = height;
  return view;
}

glm::dvec3 VolumeCentre(const VolPackScene& scene)
{
  return glm::dvec3((scene.Dims[0] - 1) * scene.Spacing[0], (scene.Dims[1] - 1) * scene.Spacing[1],
           (scene.Dims[2] - 1) * scene.Spacing[2]) *
    0.5;
}

// A volume with its voxels and transfer function, owned together.
struct TestVolume
{
  std::vector<unsigned char> Voxels;
  std::unique_ptr<VolPackScene> Scene = std::make_unique<VolPackScene>();

  TestVolume(int n, glm::dvec3 spacing)
    : Voxels(static_cast<size_t>(n) * n * n, 0)
  {
    Scene->Dims[0] = Scene->Dims[1] = Scene->Dims[2] = n;
    for (int a = 0; a < 3; ++a)
    {
      Scene->Spacing[a] = spacing[a];
    }
    Scene->Scalars = Voxels.data();
  }
  unsigned char& At(int i, int j, int k)
  {
    const int n = Scene->Dims[0];
    return Voxels[(static_cast<size_t>(k) * n + j) * n + i];
  }
};

// Intensity-weighted centroid of the image, in pixel-index coordinates (pixel s covers
// [s, s+1) in continuous coordinates, so its index is its centre minus 0.5).
glm::dvec2 Centroid(const std::vector<unsigned char>& rgb, int width, int height, double* mass)
{
  glm::dvec2 sum(0.0);
  double total = 0;
  for (int t = 0; t < height; ++t)
  {
    for (int s = 0; s < width; ++s)
    {
      const double w = rgb[3 * (static_cast<size_t>(t) * width + s)];
      sum += w * glm::dvec2(s, t);
      total += w;
    }
  }
  *mass = total;
  return total > 0 ? sum / total : glm::dvec2(-1);
}

// Where `world` lands, in the same pixel-index coordinates.
glm::dvec2 Project(const VolPackView& view, glm::dvec3 world)
{
  glm::dmat4 worldToClip;
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      worldToClip[c][r] = view.WorldToClip[4 * r + c];
    }
  }
  const glm::dvec4 clip = worldToClip * glm::dvec4(world, 1.0);
  return glm::dvec2((clip.x / clip.w + 1) * 0.5 * view.Width - 0.5,
    (clip.y / clip.w + 1) * 0.5 * view.Height - 0.5);
}

double Psnr(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b)
{
  double sum = 0;
  for (size_t i = 0; i < a.size(); ++i)
  {
    const double d = static_cast<double>(a[i]) - b[i];
    sum += d * d;
  }
  const double mse = sum / a.size();
  return mse == 0 ? 99.0 : 10.0 * std::log10(255.0 * 255.0 / mse);
}

struct Direction
{
  glm::dvec3 Forward, Up;
};

const Direction Directions[] = {
  { { 1, 0, 0 }, { 0, 0, 1 } },
  { { -1, 0, 0 }, { 0, 1, 0 } },
  { { 0, 1, 0 }, { 0, 0, 1 } },
  { { 0, -1, 0 }, { 1, 0, 0 } },
  { { 0, 0, 1 }, { 0, 1, 0 } },
  { { 0, 0, -1 }, { 1, 0, 0 } },
  { { 1, 0.7, 0.4 }, { 0, 0, 1 } },
  { { -0.5, 1, 0.8 }, { 0, 0, 1 } },
  { { 0.3, -0.4, -1 }, { 0, 1, 0 } },
  { { -0.9, -0.6, 0.5 }, { 0.3, 0, 1 } },
};

// An off-centre bright cube on a transparent background: its image is point-symmetric
// about the projection of the cube's centre, so the centroid must land there.
void CheckRegistration(glm::dvec3 spacing, int width, int height)
{
  TestVolume volume(64, spacing);
  const int lo[3] = { 40, 12, 30 }, size = 12;
  for (int k = lo[2]; k < lo[2] + size; ++k)
  {
    for (int j = lo[1]; j < lo[1] + size; ++j)
    {
      for (int i = lo[0]; i < lo[0] + size; ++i)
      {
        volume.At(i, j, k) = 200;
      }
    }
  }
  VolPackScene& scene = *volume.Scene;
  for (int v = 0; v < 256; ++v)
  {
    scene.Opacity[v] = v >= 100 ? 0.3f : 0.0f;
    scene.Color[v][0] = scene.Color[v][1] = scene.Color[v][2] = 1.0f;
  }
  VolPackRenderer renderer;
  std::string error;
  ASSERT_TRUE(renderer.SetScene(scene, &error)) << error;
  const glm::dvec3 cubeCentre = (glm::dvec3(lo[0], lo[1], lo[2]) + 0.5 * (size - 1)) * spacing;
  // The focus is off the volume centre too, so an error in the translation shows.
  const glm::dvec3 focus = VolumeCentre(scene) + glm::dvec3(3.0, -2.0, 1.5);
  for (const Direction& d : Directions)
  {
    const VolPackView view = MakeView(scene, d.Forward, d.Up, 45.0, width, height, focus);
    const glm::dvec2 expected = Project(view, cubeCentre);
    for (VolPackMode mode : Modes)
    {
      std::vector<unsigned char> rgb;
      ASSERT_TRUE(renderer.Render(view, mode, rgb, &error)) << error;
      ASSERT_EQ(rgb.size(), static_cast<size_t>(width) * height * 3);
      double mass = 0;
      const glm::dvec2 got = Centroid(rgb, width, height, &mass);
      ASSERT_GT(mass, 0) << Name(mode);
      // Measured errors are about 0.02 pixels; half a pixel (the pixel-centre convention)
      // must show, so the bound is tighter than the benchmark's 1.5 pixels.
      EXPECT_NEAR(got.x, expected.x, 0.25)
        << Name(mode) << " direction " << d.Forward.x << "," << d.Forward.y << "," << d.Forward.z;
      EXPECT_NEAR(got.y, expected.y, 0.25)
        << Name(mode) << " direction " << d.Forward.x << "," << d.Forward.y << "," << d.Forward.z;
    }
  }
}

// The lit cube's centroid is where the VTK camera projects the cube's centre: the image
// is registered with the view, along every axis in both senses and obliquely.
TEST(VolPackRenderer, RegisteredWithTheCamera)
{
  CheckRegistration({ 1.0, 1.0, 1.0 }, 101, 87);
}

// The same with anisotropic spacing, which VolPack only sees through the MODEL matrix.
TEST(VolPackRenderer, RegisteredWithAnisotropicSpacing)
{
  CheckRegistration({ 0.9, 1.3, 0.7 }, 96, 111);
}

// Dynamic classification and the pre-classified volume composite the same samples, so
// they give nearly the same image of a soft, coloured volume; with anisotropic spacing the
// pre-classified volume is reclassified for the view's opacity correction.
void CheckModesAgree(glm::dvec3 spacing)
{
  TestVolume volume(72, spacing);
  for (int k = 0; k < 72; ++k)
  {
    for (int j = 0; j < 72; ++j)
    {
      for (int i = 0; i < 72; ++i)
      {
        const double r = glm::length(glm::dvec3(i - 33, j - 38, k - 35));
        double v = r < 30 ? 255.0 * (1.0 - r / 30.0) : 0.0;
        if (i > 45 && i < 58 && j > 10 && j < 20 && k > 20 && k < 60)
        {
          v = 230;
        }
        volume.At(i, j, k) = static_cast<unsigned char>(v);
      }
    }
  }
  VolPackScene& scene = *volume.Scene;
  for (int v = 0; v < 256; ++v)
  {
    const float x = v / 255.0f;
    scene.Opacity[v] = v < 20 ? 0.0f : 0.15f * x;
    scene.Color[v][0] = x;
    scene.Color[v][1] = 1.0f - x;
    scene.Color[v][2] = 0.5f + 0.5f * x * x;
  }
  VolPackRenderer renderer;
  std::string error;
  ASSERT_TRUE(renderer.SetScene(scene, &error)) << error;
  for (const Direction& d : Directions)
  {
    const VolPackView view = MakeView(scene, d.Forward, d.Up, 50.0, 121, 97, VolumeCentre(scene));
    std::vector<unsigned char> dynamic, classified;
    ASSERT_TRUE(renderer.Render(view, VolPackMode::DynamicOctree, dynamic, &error)) << error;
    ASSERT_TRUE(renderer.Render(view, VolPackMode::PreClassified, classified, &error)) << error;
    double mass = 0;
    Centroid(dynamic, view.Width, view.Height, &mass);
    ASSERT_GT(mass, 0);
    EXPECT_GT(Psnr(dynamic, classified), 30.0)
      << "direction " << d.Forward.x << "," << d.Forward.y << "," << d.Forward.z;
  }
}

TEST(VolPackRenderer, ModesAgree)
{
  CheckModesAgree({ 1.0, 1.0, 1.0 });
}

TEST(VolPackRenderer, ModesAgreeWithAnisotropicSpacing)
{
  CheckModesAgree({ 1.0, 1.3, 0.8 });
}

// A uniform slab of opacity a per unit distance, seen through a thickness L in data
// units, has alpha 1-(1-a)^L: checked face-on and tilted (VolPack's view correction plus
// ours), with isotropic and anisotropic spacing. White voxels over black make R = alpha.
TEST(VolPackRenderer, OpacityPerUnitDistance)
{
  struct Case
  {
    glm::dvec3 Spacing;
    double TiltDegrees;
  };
  const Case cases[] = { { { 1, 1, 1 }, 0 }, { { 1, 1, 1 }, 40 }, { { 0.5, 0.5, 0.5 }, 0 },
    { { 0.5, 0.5, 0.5 }, 35 }, { { 1, 1, 2 }, 0 }, { { 1, 1, 2 }, 40 }, { { 1.5, 1.0, 0.6 }, 30 } };
  const double a = 0.1;
  const int first = 28, slices = 8;
  for (const Case& c : cases)
  {
    TestVolume volume(64, c.Spacing);
    for (int k = first; k < first + slices; ++k)
    {
      for (int j = 0; j < 64; ++j)
      {
        for (int i = 0; i < 64; ++i)
        {
          volume.At(i, j, k) = 100;
        }
      }
    }
    VolPackScene& scene = *volume.Scene;
    for (int v = 0; v < 256; ++v)
    {
      scene.Opacity[v] = v == 100 ? static_cast<float>(a) : 0.0f;
      scene.Color[v][0] = scene.Color[v][1] = scene.Color[v][2] = 1.0f;
    }
    VolPackRenderer renderer;
    std::string error;
    ASSERT_TRUE(renderer.SetScene(scene, &error)) << error;
    const double tilt = glm::radians(c.TiltDegrees);
    const glm::dvec3 forward(std::sin(tilt), 0.0, std::cos(tilt));
    // Thickness of the slab along the ray: slices samples apart by the z spacing.
    const double thickness = slices * c.Spacing.z / std::cos(tilt);
    const double expected = 1.0 - std::pow(1.0 - a, thickness);
    const glm::dvec3 focus(31.5 * c.Spacing.x, 31.5 * c.Spacing.y, (first + 3.5) * c.Spacing.z);
    const VolPackView view =
      MakeView(scene, forward, { 0, 1, 0 }, 20.0 * c.Spacing.x, 41, 41, focus);
    for (VolPackMode mode : Modes)
    {
      std::vector<unsigned char> rgb;
      ASSERT_TRUE(renderer.Render(view, mode, rgb, &error)) << error;
      const double alpha = rgb[3 * (20 * 41 + 20)] / 255.0;
      EXPECT_NEAR(alpha, expected, 0.05)
        << Name(mode) << " spacing " << c.Spacing.x << "," << c.Spacing.y << "," << c.Spacing.z
        << " tilt " << c.TiltDegrees;
    }
  }
}

// Bad input is refused with a reason, never rendered.
TEST(VolPackRenderer, RejectsBadInput)
{
  VolPackRenderer renderer;
  std::string error;
  std::vector<unsigned char> rgb;
  auto scene = std::make_unique<VolPackScene>();
  scene->Dims[0] = scene->Dims[1] = scene->Dims[2] = 8;
  EXPECT_FALSE(renderer.SetScene(*scene, &error)); // null scalars
  EXPECT_FALSE(error.empty());

  TestVolume volume(8, { 1, 1, 1 });
  const VolPackView view =
    MakeView(*volume.Scene, { 0, 0, 1 }, { 0, 1, 0 }, 5, 16, 16, VolumeCentre(*volume.Scene));
  error.clear();
  EXPECT_FALSE(renderer.Render(view, VolPackMode::DynamicOctree, rgb, &error)); // no scene
  EXPECT_FALSE(error.empty());

  ASSERT_TRUE(renderer.SetScene(*volume.Scene, &error)) << error;
  for (VolPackMode mode : Modes)
  {
    VolPackView empty = view;
    empty.Width = 0;
    error.clear();
    EXPECT_FALSE(renderer.Render(empty, mode, rgb, &error)) << Name(mode);
    EXPECT_FALSE(error.empty());
    empty = view;
    empty.Height = 0;
    error.clear();
    EXPECT_FALSE(renderer.Render(empty, mode, rgb, &error)) << Name(mode);
    EXPECT_FALSE(error.empty());
  }
  EXPECT_TRUE(renderer.Render(view, VolPackMode::PreClassified, rgb, &error)) << error;
}

} // namespace
