#include "EngineTestData.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace slicecast
{
namespace testing
{

OwnedVolume MakeVolume(ScalarType type, std::array<int, 3> dims, std::uint32_t seed, bool withNaN)
{
  OwnedVolume out;
  out.View.Type = type;
  out.View.Dimensions = dims;
  const std::size_t n = std::size_t(dims[0]) * dims[1] * dims[2];
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> noise(-0.08, 0.08);
  DispatchScalarType(type, [&](auto tag) {
    using T = decltype(tag);
    out.Bytes.resize(n * sizeof(T));
    T* data = reinterpret_cast<T*>(out.Bytes.data());
    // Values in [lo, hi] of the type's usable range, signed types reaching below zero.
    const double lo = std::is_signed<T>::value ? -100.0 : 0.0;
    const double hi = std::is_floating_point<T>::value ? 2.5 : (sizeof(T) == 1 ? 120.0 : 3000.0);
    const glm::dvec3 c = (glm::dvec3(dims[0], dims[1], dims[2]) - 1.0) * 0.5;
    for (int k = 0; k < dims[2]; ++k)
      for (int j = 0; j < dims[1]; ++j)
        for (int i = 0; i < dims[0]; ++i)
        {
          const glm::dvec3 p = (glm::dvec3(i, j, k) - c) / glm::max(c, glm::dvec3(1.0));
          const double r = glm::length(p);
          double f = r < 1.0 ? 0.5 + 0.5 * std::cos(3.0 * r) * std::sin(2.0 * p.x + 1.0) : 0.0;
          f = std::clamp(f + (r < 1.0 ? noise(rng) : 0.0), 0.0, 1.0);
          data[(std::size_t(k) * dims[1] + j) * dims[0] + i] = static_cast<T>(lo + f * (hi - lo));
        }
    if (std::is_floating_point<T>::value && withNaN)
    {
      for (int m = 0; m < 5; ++m)
        data[rng() % n] = std::numeric_limits<T>::quiet_NaN();
    }
  });
  out.View.Scalars = out.Bytes.data();
  // Anisotropic spacing and an offset origin.
  out.View.IndexToData = glm::dmat4(1.0);
  out.View.IndexToData[0][0] = 1.0;
  out.View.IndexToData[1][1] = 0.8;
  out.View.IndexToData[2][2] = 1.3;
  out.View.IndexToData[3] = glm::dvec4(-3.0, 2.0, 1.0, 1.0);
  return out;
}

std::unique_ptr<TestScene> MakeScene(ScalarType type, std::array<int, 3> dims, std::uint32_t seed,
  int leafSize, std::uint32_t transferSeed, bool opaque)
{
  auto t = std::make_unique<TestScene>();
  t->Data = MakeVolume(type, dims, seed);
  if (!t->Scene.SetVolume(t->Data.View, leafSize) ||
    !t->Scene.SetTransferFunction(MakeTransferFunction(t->Scene.Mapping(), transferSeed, opaque)))
  {
    return nullptr;
  }
  return t;
}

std::unique_ptr<UniformBlock> MakeUniformBlock()
{
  auto b = std::make_unique<UniformBlock>();
  b->Data.assign(10 * 10 * 10, 7);
  Volume v;
  v.Scalars = b->Data.data();
  v.Dimensions = { 10, 10, 10 };
  v.IndexToData[2][2] = 0.5;
  TransferFunction tf;
  tf.Color = { glm::vec3(1.0f, 0.5f, 0.25f) };
  tf.Opacity = { 0.2f };
  tf.UnitDistance = 2.0;
  if (!b->Scene.SetVolume(v, 4) || !b->Scene.SetTransferFunction(tf))
  {
    return nullptr;
  }
  return b;
}

Camera UniformBlockCamera()
{
  return MakeCamera(glm::dvec3(4.5, 4.5, 2.25), { 0.0, 0.0, 1.0 }, 30.0, true, 16, 16, 20.0);
}

glm::dvec3 WorldCentre(const Volume& v)
{
  const glm::dvec3 centre =
    (glm::dvec3(v.Dimensions[0], v.Dimensions[1], v.Dimensions[2]) - 1.0) * 0.5;
  return glm::dvec3(v.DataToWorld * v.IndexToData * glm::dvec4(centre, 1.0));
}

TransferFunction MakeTransferFunction(const ScalarMapping& mapping, std::uint32_t seed, bool opaque)
{
  TransferFunction tf;
  const int n = mapping.TableSize;
  tf.Color.resize(n);
  tf.Opacity.resize(n);
  std::mt19937 rng(seed);
  const double start = std::uniform_real_distribution<double>(0.15, 0.35)(rng);
  for (int i = 0; i < n; ++i)
  {
    const double x = n > 1 ? double(i) / (n - 1) : 0.0;
    double a = x < start ? 0.0 : (x - start) / (1.0 - start);
    if (x > 0.55 && x < 0.62)
      a = 0.0; // a transparent band inside the visible range
    tf.Opacity[i] = static_cast<float>(std::min(1.0, opaque ? 4.0 * a : 0.15 * a));
    tf.Color[i] = glm::vec3(x, 1.0 - x, 0.5 + 0.5 * std::sin(6.0 * x));
  }
  tf.UnitDistance = 1.0;
  return tf;
}

Camera MakeCamera(const glm::dvec3& centre, const glm::dvec3& from, double distance, bool parallel,
  int width, int height, double viewAngleDegrees)
{
  const glm::dvec3 dir = glm::normalize(from);
  const glm::dvec3 eye = centre + distance * dir;
  glm::dvec3 up(0.0, 0.0, 1.0);
  if (std::abs(glm::dot(up, dir)) > 0.9)
    up = glm::dvec3(0.0, 1.0, 0.0);
  const glm::dmat4 view = glm::lookAt(eye, centre, up);
  const double aspect = double(width) / height;
  const double nearPlane = std::max(0.1, distance * 0.01), farPlane = distance * 4.0 + 100.0;
  glm::dmat4 proj;
  if (parallel)
  {
    const double h = distance * std::tan(glm::radians(viewAngleDegrees) * 0.5);
    proj = glm::ortho(-h * aspect, h * aspect, -h, h, nearPlane, farPlane);
  }
  else
  {
    proj = glm::perspective(glm::radians(viewAngleDegrees), aspect, nearPlane, farPlane);
  }
  Camera camera;
  camera.WorldToClip = proj * view;
  camera.Width = width;
  camera.Height = height;
  camera.Parallel = parallel;
  return camera;
}

RGBAImage ExpectMatchesPerRayWalk(const VolumeScene& scene, const Camera& camera,
  const RenderSettings& settings, const std::string& what, float tolerance, int coverDivisor,
  FrameCounters* counters)
{
  RGBAImage objectOrder, perRay;
  ObjectOrderRenderer renderer;
  const bool rendered = renderer.Render(scene, camera, settings, objectOrder);
  EXPECT_TRUE(rendered) << what;
  EXPECT_TRUE(RenderPerRay(scene, camera, settings, perRay)) << what;
  if (rendered)
  {
    EXPECT_LE(MaxDifference(objectOrder, perRay), tolerance) << what;
    EXPECT_GT(CoveredPixels(perRay), camera.Width * camera.Height / coverDivisor) << what;
  }
  if (counters)
    *counters = renderer.Counters();
  return objectOrder;
}

float MaxDifference(const RGBAImage& a, const RGBAImage& b)
{
  if (a.Width != b.Width || a.Height != b.Height)
    return std::numeric_limits<float>::infinity();
  float d = 0.0f;
  for (std::size_t i = 0; i < a.Pixels.size(); ++i)
    for (int c = 0; c < 4; ++c)
      d = std::max(d, std::abs(a.Pixels[i][c] - b.Pixels[i][c]));
  return d;
}

int CoveredPixels(const RGBAImage& image)
{
  return static_cast<int>(std::count_if(image.Pixels.begin(), image.Pixels.end(),
    [](const glm::vec4& p) { return p.r != 0.0f || p.g != 0.0f || p.b != 0.0f || p.a != 0.0f; }));
}

// Peak signal-to-noise ratio over all four channels, peak 1.
double PSNR(const RGBAImage& a, const RGBAImage& b)
{
  if (a.Width != b.Width || a.Height != b.Height || a.Pixels.empty())
    return 0.0;
  double sum = 0.0;
  for (std::size_t i = 0; i < a.Pixels.size(); ++i)
    for (int c = 0; c < 4; ++c)
    {
      const double d = double(a.Pixels[i][c]) - double(b.Pixels[i][c]);
      sum += d * d;
    }
  const double mse = sum / (4.0 * a.Pixels.size());
  return mse > 0.0 ? 10.0 * std::log10(1.0 / mse) : std::numeric_limits<double>::infinity();
}

// A smooth volume without noise: two overlapping Gaussian blobs and a gentle ramp.
OwnedVolume MakeSmoothVolume(std::array<int, 3> dims)
{
  OwnedVolume out;
  out.View.Type = ScalarType::UInt16;
  out.View.Dimensions = dims;
  out.Bytes.resize(std::size_t(dims[0]) * dims[1] * dims[2] * sizeof(std::uint16_t));
  auto* data = reinterpret_cast<std::uint16_t*>(out.Bytes.data());
  const glm::dvec3 n(dims[0] - 1, dims[1] - 1, dims[2] - 1);
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i)
      {
        const glm::dvec3 p = glm::dvec3(i, j, k) / n; // [0, 1]^3
        const double a =
          std::exp(-glm::dot(p - glm::dvec3(0.4, 0.5, 0.5), p - glm::dvec3(0.4, 0.5, 0.5)) / 0.04);
        const double b = std::exp(
          -glm::dot(p - glm::dvec3(0.65, 0.45, 0.6), p - glm::dvec3(0.65, 0.45, 0.6)) / 0.02);
        const double f = std::min(1.0, 0.8 * a + 0.6 * b + 0.05 * p.x);
        data[(std::size_t(k) * dims[1] + j) * dims[0] + i] =
          static_cast<std::uint16_t>(std::lround(f * 1000.0));
      }
  out.View.Scalars = out.Bytes.data();
  out.View.IndexToData[0][0] = 1.0;
  out.View.IndexToData[1][1] = 0.9;
  out.View.IndexToData[2][2] = 1.2;
  out.View.IndexToData[3] = glm::dvec4(-3.0, 2.0, 1.0, 1.0);
  return out;
}

} // namespace testing
} // namespace slicecast
