// The AVX2 kernel against the scalar code it repeats lane by lane.
#include "ScanlineSampler.h"
#include "EngineTestData.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

using namespace slicecast;
using namespace slicecast::testing;

namespace
{

// Sets the voxels of the volume's three far faces (x, y or z at its last index) to the middle
// of the data range, so that the slices holding the last voxels of the volume are drawn: those
// are the slices where the renderer keeps the scalar kernel, since the AVX2 one reads past
// the voxel it needs.
void FillFarFaces(OwnedVolume& vol)
{
  const std::array<int, 3> n = vol.View.Dimensions;
  DispatchScalarType(vol.View.Type, [&](auto tag) {
    using T = decltype(tag);
    T* data = reinterpret_cast<T*>(vol.Bytes.data());
    const T value =
      static_cast<T>(std::is_floating_point<T>::value ? 1.2 : (sizeof(T) == 1 ? 60 : 1500));
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i)
          if (i == n[0] - 1 || j == n[1] - 1 || k == n[2] - 1)
            data[(std::size_t(k) * n[1] + j) * n[0] + i] = value;
  });
}

template <class T, Interpolation I, bool Perspective>
void ExpectKernelsAgree(const OwnedVolume& vol, std::mt19937& rng)
{
  const std::array<int, 3> n = vol.View.Dimensions;
  const Volume& v = vol.View;
  VolumeScene scene;
  ASSERT_TRUE(scene.SetVolume(v, 4));
  const EntryLookup lookup(scene.Mapping());
  std::uniform_real_distribution<float> position(-3.0f, 30.0f), slope(-1.5f, 1.5f), q(0.5f, 2.0f);
  for (int axis = 0; axis < 3; ++axis)
  {
    const int au = (axis + 1) % 3, av = (axis + 2) % 3;
    const SliceResampler<T, I> resampler(v.Stride(au), v.Stride(av), n[au], n[av],
      axis % 2 ? NearestVoxel::Closest : NearestVoxel::LowerCorner);
    // Slice 0: the kernel may read past the stencil there without leaving the volume.
    const T* slice = static_cast<const T*>(v.Scalars);
    for (int trial = 0; trial < 200; ++trial)
    {
      RowPoints row;
      row.U0 = position(rng);
      row.dU = slope(rng);
      row.V0 = position(rng);
      row.dV = slope(rng);
      row.Q0 = Perspective ? q(rng) : 1.0f;
      row.dQ = Perspective ? slope(rng) * 0.01f : 0.0f;
      const int s = static_cast<int>(rng() % 40), count = 1 + static_cast<int>(rng() % 21);
      int scalar[32], vector[32];
      float scalarValues[32], vectorValues[32];
      SampleRun<T, I, Perspective>(resampler, lookup, slice, row, s, count, scalar, scalarValues);
      SampleRunAVX2<T, I, Perspective>(
        resampler, lookup, slice, row, s, count, vector, vectorValues);
      for (int i = 0; i < count; ++i)
      {
        ASSERT_EQ(0, std::memcmp(&scalarValues[i], &vectorValues[i], sizeof(float)))
          << ScalarTypeName(v.Type) << " axis " << axis << " pixel " << s + i;
        ASSERT_EQ(scalar[i], vector[i])
          << ScalarTypeName(v.Type) << " axis " << axis << " pixel " << s + i;
      }
      // The lanes of the last eight past the run sample its last pixel again, not the pixels
      // beyond it (whose voxels, under minification, lie in cache lines nothing else reads).
      for (int i = count; i < (count + 7) / 8 * 8; ++i)
      {
        ASSERT_EQ(0, std::memcmp(&vectorValues[count - 1], &vectorValues[i], sizeof(float)))
          << ScalarTypeName(v.Type) << " axis " << axis << " slot " << i << " of " << count;
        ASSERT_EQ(vector[count - 1], vector[i]);
      }
    }
  }
}

bool HasAVX2()
{
  return BestInstructionSet() == InstructionSet::AVX2;
}

} // namespace

// Lane by lane, the kernel's table entries are the scalar code's, for points inside and
// outside the slice (clamped alike), both interpolations, both projections and every scalar
// type it serves, NaN voxels included.
TEST(ScanlineSampler, AVX2KernelGivesTheScalarEntries)
{
  if (!HasAVX2())
    GTEST_SKIP() << "this CPU has no AVX2";
  std::mt19937 rng(7);
  for (ScalarType type : { ScalarType::Int8, ScalarType::UInt8, ScalarType::Int16,
         ScalarType::UInt16, ScalarType::Int32, ScalarType::Float32 })
  {
    const OwnedVolume vol = MakeVolume(type, { 23, 19, 17 }, 3u, true);
    DispatchScalarType(type, [&](auto tag) {
      using T = decltype(tag);
      if constexpr (HasVectorKernel<T>())
      {
        ExpectKernelsAgree<T, Interpolation::Linear, false>(vol, rng);
        ExpectKernelsAgree<T, Interpolation::Linear, true>(vol, rng);
        ExpectKernelsAgree<T, Interpolation::Nearest, false>(vol, rng);
        ExpectKernelsAgree<T, Interpolation::Nearest, true>(vol, rng);
      }
      else
      {
        ADD_FAILURE() << ScalarTypeName(type) << " has no AVX2 kernel";
      }
    });
  }
}

// Whole frames are the same bytes with the AVX2 kernels and without them: every scalar type
// (those without a kernel fall back), all six principal axes, both projections and
// interpolations, samples between slices, pre-integration (half the views), shading under a
// white light (the views from the positive side), NaN voxels, and
// the slices at the volume's end.
TEST(ObjectOrderRenderer, ImageIsBitIdenticalWithAndWithoutAVX2)
{
  if (!HasAVX2())
    GTEST_SKIP() << "this CPU has no AVX2";
  for (ScalarType type : { ScalarType::Int8, ScalarType::UInt8, ScalarType::Int16,
         ScalarType::UInt16, ScalarType::Int32, ScalarType::UInt32, ScalarType::Int64,
         ScalarType::UInt64, ScalarType::Float32, ScalarType::Float64 })
  {
    OwnedVolume vol = MakeVolume(type, { 23, 19, 17 }, 11u, true);
    FillFarFaces(vol);
    VolumeScene scene;
    ASSERT_TRUE(scene.SetVolume(vol.View, 4));
    ASSERT_TRUE(scene.SetTransferFunction(MakeTransferFunction(scene.Mapping(), 2u, true)));
    for (Interpolation interpolation : { Interpolation::Linear, Interpolation::Nearest })
      for (bool parallel : { true, false })
        for (double distance : { 0.0, 0.5, 0.3 }) // one sample per slice, two, three or four
          for (int axis = 0; axis < 3; ++axis)
            for (double sign : { -1.0, 1.0 })
            {
              glm::dvec3 from(0.3, -0.2, 0.25);
              from[axis] = sign;
              const Camera cam = MakeCamera(WorldCentre(vol.View), from, 45.0, parallel, 41, 37);
              RGBAImage images[2];
              FrameCounters counters[2];
              for (int k = 0; k < 2; ++k)
              {
                RenderSettings settings;
                settings.Interpolate = interpolation;
                settings.SampleDistance = distance;
                settings.PreIntegrate = (axis + (sign > 0)) % 2 == 1; // half the views
                settings.Light.Shade = sign > 0;
                settings.Light.Lights.push_back(DirectionalLight{});
                settings.Instructions = k == 0 ? InstructionSet::Scalar : InstructionSet::AVX2;
                ObjectOrderRenderer renderer;
                ASSERT_TRUE(renderer.Render(scene, cam, settings, images[k]));
                counters[k] = renderer.Counters();
              }
              const std::string what = std::string(ScalarTypeName(type)) +
                (parallel ? " parallel" : " perspective") +
                (interpolation == Interpolation::Linear ? " linear" : " nearest") + " axis " +
                std::to_string(axis) + (sign > 0 ? "+" : "-") + " distance " +
                std::to_string(distance) + ((axis + (sign > 0)) % 2 == 1 ? " pre-integrated" : "") +
                (sign > 0 ? " shaded" : "");
              EXPECT_GT(CoveredPixels(images[0]), cam.Width * cam.Height / 10) << what;
              EXPECT_EQ(0,
                std::memcmp(images[0].Pixels.data(), images[1].Pixels.data(),
                  images[0].Pixels.size() * sizeof(glm::vec4)))
                << what;
              EXPECT_EQ(counters[0].Samples, counters[1].Samples) << what;
            }
  }
}

// A sample's light is its four voxels' factors weighted bilinearly and summed in their order,
// and a sample between slices that of both slices interpolated by w: SampleLight's SSE2 sums
// and LightFactors::Apply give the bits of the plain formulas, for gray and coloured tables.
TEST(SampleLight, LightsAreTheFourVoxelsWeightedInOrder)
{
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> code(0, NormalCode::Count - 1), word(0, 65535);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  ShadingTable gray, colour;
  gray.Monochrome = true;
  gray.Gray.resize(NormalCode::Count);
  for (ShadingTable::GrayEntry& e : gray.Gray)
    e = { static_cast<std::uint16_t>(word(rng)), static_cast<std::uint16_t>(word(rng)) };
  colour.Entries.resize(NormalCode::Count);
  for (ShadingTable::Entry& e : colour.Entries)
    e = { { unit(rng), unit(rng), unit(rng) }, { unit(rng), unit(rng), unit(rng) } };
  // Two slices of 6x5 voxels, u along x, v along y.
  const int nu = 6, nv = 5;
  std::vector<std::uint16_t> normals(2 * nu * nv);
  for (std::uint16_t& n : normals)
    n = static_cast<std::uint16_t>(code(rng));
  const SliceResampler<std::int16_t, Interpolation::Linear> resampler(1, nu, nu, nv);
  const std::ptrdiff_t second = nu * nv;
  for (const ShadingTable* table : { &gray, &colour })
  {
    SampleLight light;
    light.Shades = table;
    light.Normals = normals.data();
    // The plain formula at (u, v) on the slice whose voxel (0, 0) is at `slice`.
    auto expected = [&](std::ptrdiff_t slice, float u, float v) {
      const int iu = std::clamp(static_cast<int>(u), 0, nu - 2);
      const int iv = std::clamp(static_cast<int>(v), 0, nv - 2);
      const float fu = u - static_cast<float>(iu), fv = v - static_cast<float>(iv);
      const float w[4] = { (1.0f - fu) * (1.0f - fv), fu * (1.0f - fv), (1.0f - fu) * fv, fu * fv };
      const std::ptrdiff_t p = slice + iu + std::ptrdiff_t(iv) * nu;
      const std::ptrdiff_t q[4] = { p, p + 1, p + nu, p + 1 + nu };
      LightFactors f;
      if (table->Monochrome)
      {
        float d = 0.0f, s = 0.0f;
        for (int k = 0; k < 4; ++k)
        {
          d += w[k] * static_cast<float>(table->Gray[normals[q[k]]].Diffuse);
          s += w[k] * static_cast<float>(table->Gray[normals[q[k]]].Specular);
        }
        f.Diffuse = glm::vec3(d * (1.0f / ShadingTable::GrayScale));
        f.Specular = glm::vec3(s * (1.0f / ShadingTable::GrayScale));
        return f;
      }
      f.Diffuse = glm::vec3(0.0f);
      for (int k = 0; k < 4; ++k)
      {
        f.Diffuse += w[k] * table->Entries[normals[q[k]]].Diffuse;
        f.Specular += w[k] * table->Entries[normals[q[k]]].Specular;
      }
      return f;
    };
    auto same = [](const LightFactors& a, const LightFactors& b) {
      return a.Opacity == b.Opacity && a.Diffuse == b.Diffuse && a.Specular == b.Specular;
    };
    for (int i = 0; i < 2000; ++i)
    {
      const float u = unit(rng) * (nu - 1), v = unit(rng) * (nv - 1);
      const float w = i % 2 ? 0.5f : unit(rng);
      const LightFactors at = light.At(resampler, second, u, v);
      ASSERT_TRUE(same(at, expected(second, u, v))) << u << " " << v;
      const LightFactors both = LightBetween(light, resampler, 0, second, 1, u, v, w);
      ASSERT_TRUE(same(both, expected(0, u, v).Lerp(expected(second, u, v), w))) << w;
      // Apply: opacity times the factor, colour times diffuse plus opacity times specular.
      const float a = unit(rng);
      const glm::vec4 premultiplied(unit(rng) * a, unit(rng) * a, unit(rng) * a, a);
      const glm::vec4 p = premultiplied * both.Opacity;
      const glm::vec4 plain(glm::vec3(p) * both.Diffuse + p.a * both.Specular, p.a);
      const glm::vec4 lit = both.Apply(premultiplied);
      ASSERT_EQ(0, std::memcmp(&lit, &plain, sizeof(lit)));
    }
  }
}

// The engine's exp, which the perspective opacity correction uses, is within a few ulp of
// the C library's over every argument a sample can give, and exactly 1 at 0.
TEST(ExpNonPositive, MatchesTheLibraryExp)
{
  EXPECT_EQ(ExpNonPositive(0.0f), 1.0f);
  EXPECT_EQ(CorrectedOpacity(0.0f, 1.7f), 0.0f);
  double worst = 0.0;
  for (int i = 0; i <= 200000; ++i)
  {
    const float x = -87.0f * static_cast<float>(i) / 200000.0f;
    const double exact = std::exp(static_cast<double>(x));
    worst = std::max(worst, std::abs(ExpNonPositive(x) - exact) / exact);
  }
  EXPECT_LT(worst, 4e-7) << "relative error";
}

// The AVX2 opacity correction gives the scalar code's bits, NaN entries included.
TEST(ScanlineSampler, AVX2OpacityCorrectionGivesTheScalarAlphas)
{
  if (!HasAVX2())
    GTEST_SKIP() << "this CPU has no AVX2";
  std::mt19937 rng(3);
  std::vector<float> logT(300);
  std::uniform_real_distribution<float> log(-17.0f, 0.0f), units(0.2f, 6.0f);
  for (float& l : logT)
    l = rng() % 4 == 0 ? 0.0f : log(rng);
  for (int trial = 0; trial < 500; ++trial)
  {
    const int n = 1 + static_cast<int>(rng() % 30);
    int entries[40];
    float u[40], scalar[40], vector[40];
    for (int i = 0; i < 40; ++i)
    {
      entries[i] = rng() % 9 == 0 ? -1 : static_cast<int>(rng() % logT.size());
      u[i] = units(rng);
    }
    CorrectRun(logT.data(), entries, u, n, scalar);
    CorrectRunAVX2(logT.data(), entries, u, n, vector);
    for (int i = 0; i < n; ++i)
      ASSERT_EQ(0, std::memcmp(&scalar[i], &vector[i], sizeof(float)))
        << "trial " << trial << " lane " << i;
  }
}

// The AVX2 correction of pre-integrated segments' means gives the scalar code's bits, with
// per-pixel units (perspective) and with one for the run (parallel).
TEST(ScanlineSampler, AVX2SegmentCorrectionGivesTheScalarAlphas)
{
  if (!HasAVX2())
    GTEST_SKIP() << "this CPU has no AVX2";
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> log(-17.0f, 0.0f), units(0.2f, 6.0f);
  for (int trial = 0; trial < 500; ++trial)
  {
    const int n = 1 + static_cast<int>(rng() % 30);
    float means[40], u[40], scalar[40], vector[40];
    for (int i = 0; i < 40; ++i)
    {
      means[i] = rng() % 5 == 0 ? 0.0f : log(rng);
      u[i] = units(rng);
    }
    const float* perPixel = trial % 2 == 0 ? u : nullptr;
    const float common = units(rng);
    CorrectMeansRun(means, perPixel, common, n, scalar);
    CorrectMeansRunAVX2(means, perPixel, common, n, vector);
    for (int i = 0; i < n; ++i)
      ASSERT_EQ(0, std::memcmp(&scalar[i], &vector[i], sizeof(float)))
        << "trial " << trial << " lane " << i;
  }
}
