// The image-order baselines: the octree-3D renderer and the reference image.
#include "ImageOrderRenderer.h"
#include "EngineTestData.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

using namespace slicecast;
using namespace slicecast::testing;

namespace
{

bool SameBits(const RGBAImage& a, const RGBAImage& b)
{
  return a.Width == b.Width && a.Height == b.Height &&
    std::memcmp(a.Pixels.data(), b.Pixels.data(), a.Pixels.size() * sizeof(glm::vec4)) == 0;
}

// A smooth transfer function (no steps), so that images of different samplings converge.
TransferFunction MakeSmoothTransferFunction(const ScalarMapping& mapping, float peak)
{
  TransferFunction tf;
  const int n = mapping.TableSize;
  tf.Color.resize(n);
  tf.Opacity.resize(n);
  for (int i = 0; i < n; ++i)
  {
    const double x = n > 1 ? double(i) / (n - 1) : 0.0;
    const double a = x < 0.2 ? 0.0 : (x - 0.2) / 0.8;
    tf.Opacity[i] = static_cast<float>(peak * a * a);
    tf.Color[i] = glm::vec3(x, 1.0 - x, 0.5 + 0.4 * std::sin(4.0 * x));
  }
  return tf;
}

} // namespace

// The octree only drops samples of zero opacity and keeps the lattice, so the image is the
// same bit for bit with and without it, for every scalar type, projection and interpolation.
TEST(ImageOrderRenderer, OctreeLeavesTheImageUnchanged)
{
  struct Case
  {
    ScalarType Type;
    bool Parallel;
    Interpolation Interp;
    int Leaf;
    double Step;
  };
  const Case cases[] = { { ScalarType::UInt8, true, Interpolation::Linear, 4, 1.0 },
    { ScalarType::Int16, false, Interpolation::Linear, 2, 0.7 },
    { ScalarType::Float32, true, Interpolation::Nearest, 8, 0.5 },
    { ScalarType::Float64, false, Interpolation::Nearest, 4, 1.3 },
    { ScalarType::UInt16, false, Interpolation::Linear, 8, 0.35 } };
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  for (const Case& k : cases)
  {
    const OwnedVolume vol = MakeVolume(k.Type, { 29, 23, 19 }, 5u, true);
    VolumeScene scene;
    ASSERT_TRUE(scene.SetVolume(vol.View, k.Leaf));
    ASSERT_TRUE(scene.SetTransferFunction(MakeTransferFunction(scene.Mapping(), 2u, false)));
    std::uint64_t skipped = 0, samplesWith = 0, samplesWithout = 0;
    for (int trial = 0; trial < 3; ++trial)
    {
      // The last trial puts the eye inside the volume: the near plane clips the rays.
      const double distance = trial == 2 ? 4.0 : 60.0;
      const Camera cam = MakeCamera(WorldCentre(vol.View), { d(rng), d(rng), d(rng) }, distance,
        k.Parallel && trial != 2, 37, 31, trial == 2 ? 60.0 : 30.0);
      RenderSettings settings;
      settings.Interpolate = k.Interp;
      ImageOrderSettings with, without;
      with.StepData = without.StepData = k.Step;
      without.UseOctree = false;
      ImageOrderRenderer a, b;
      RGBAImage octree, plain;
      ASSERT_TRUE(a.Render(scene, cam, settings, with, octree));
      ASSERT_TRUE(b.Render(scene, cam, settings, without, plain));
      const std::string what =
        std::string(ScalarTypeName(k.Type)) + " trial " + std::to_string(trial);
      EXPECT_TRUE(SameBits(octree, plain))
        << what << ": max difference " << MaxDifference(octree, plain);
      EXPECT_GT(CoveredPixels(plain), cam.Width * cam.Height / 20) << what;
      EXPECT_EQ(b.Counters().NodesVisited, 0u) << what;
      skipped += a.Counters().NodesSkippedEmpty;
      samplesWith += a.Counters().Samples;
      samplesWithout += b.Counters().Samples;
    }
    // The octree did skip (the eye-inside view may see no empty node).
    EXPECT_GT(skipped, 0u) << ScalarTypeName(k.Type);
    EXPECT_LT(samplesWith, samplesWithout) << ScalarTypeName(k.Type);
  }
}

// Rows are split over threads, never a pixel's samples: the image and the counts do not
// depend on the thread count.
TEST(ImageOrderRenderer, ImageIsBitIdenticalForOneTwoAndThreeThreads)
{
  const std::unique_ptr<TestScene> t =
    MakeScene(ScalarType::Int16, { 36, 31, 29 }, 21u, 4, 4u, true);
  ASSERT_TRUE(t);
  for (bool parallel : { true, false })
  {
    const Camera cam =
      MakeCamera(WorldCentre(t->Data.View), { 0.4, -1.0, 0.3 }, 70.0, parallel, 47, 61);
    RGBAImage images[3];
    FrameCounters counters[3];
    ImageOrderRenderer renderer; // one renderer whose thread count changes between frames
    for (int threads = 1; threads <= 3; ++threads)
    {
      RenderSettings settings;
      settings.Threads = threads;
      ASSERT_TRUE(
        renderer.Render(t->Scene, cam, settings, ImageOrderSettings{}, images[threads - 1]));
      counters[threads - 1] = renderer.Counters();
    }
    EXPECT_GT(CoveredPixels(images[0]), cam.Width * cam.Height / 10);
    EXPECT_GT(counters[0].PixelsTerminated, 0u);
    for (int i = 1; i < 3; ++i)
    {
      EXPECT_TRUE(SameBits(images[i], images[0])) << (i + 1) << " threads";
      EXPECT_EQ(counters[i].Samples, counters[0].Samples);
      EXPECT_EQ(counters[i].NodesVisited, counters[0].NodesVisited);
      EXPECT_EQ(counters[i].PixelsTerminated, counters[0].PixelsTerminated);
    }
  }
}

// Early termination only cuts rays that are already (nearly) opaque: those change by at most
// the remaining transparency, the others not at all, and fewer samples are taken.
TEST(ImageOrderRenderer, EarlyTerminationChangesOnlyOpaqueRays)
{
  const std::unique_ptr<TestScene> t =
    MakeScene(ScalarType::UInt8, { 40, 40, 40 }, 6u, 4, 5u, true);
  ASSERT_TRUE(t);
  const Camera cam = MakeCamera(WorldCentre(t->Data.View), { 0.2, 1.0, 0.3 }, 80.0, false, 48, 48);
  RenderSettings on, off;
  off.EarlyTermination = false;
  ImageOrderRenderer a, b;
  RGBAImage cut, full;
  ASSERT_TRUE(a.Render(t->Scene, cam, on, ImageOrderSettings{}, cut));
  ASSERT_TRUE(b.Render(t->Scene, cam, off, ImageOrderSettings{}, full));
  int terminated = 0;
  for (std::size_t i = 0; i < cut.Pixels.size(); ++i)
  {
    float d = 0.0f;
    for (int c = 0; c < 4; ++c)
      d = std::max(d, std::abs(cut.Pixels[i][c] - full.Pixels[i][c]));
    if (cut.Pixels[i].a >= on.TerminationOpacity)
    {
      ++terminated;
      EXPECT_LE(d, 1.0f - on.TerminationOpacity + 1e-5f) << "pixel " << i;
    }
    else
    {
      EXPECT_EQ(d, 0.0f) << "pixel " << i;
    }
  }
  EXPECT_EQ(std::uint64_t(terminated), a.Counters().PixelsTerminated);
  EXPECT_GT(terminated, cam.Width * cam.Height / 10);
  EXPECT_EQ(b.Counters().PixelsTerminated, 0u);
  EXPECT_LT(a.Counters().Samples, b.Counters().Samples * 3 / 4);
}

// Independent of the ray loop: a uniform translucent block seen along an axis gives
// alpha = 1 - (1 - a)^(length / unit distance), whatever the step (the last sample stands
// for the rest of the ray inside the box), for both interpolations.
TEST(ImageOrderRenderer, UniformBlockFollowsBeerLambert)
{
  const std::unique_ptr<UniformBlock> block = MakeUniformBlock(); // 4.5 units along z, 9 along x
  ASSERT_TRUE(block);
  const VolumeScene& scene = block->Scene;
  const glm::dvec3 centre(4.5, 4.5, 2.25);
  for (int axis : { 0, 2 })
  {
    glm::dvec3 from(0.0);
    from[axis] = axis == 0 ? -1.0 : 1.0;
    const double length = axis == 0 ? 9.0 : 4.5;
    const Camera cam = MakeCamera(centre, from, 30.0, true, 16, 16, 5.0); // inside every face
    for (double step : { 1.0, 0.3, 0.7, 2.0 })
      for (Interpolation interp : { Interpolation::Linear, Interpolation::Nearest })
      {
        RenderSettings settings;
        settings.EarlyTermination = false;
        settings.Interpolate = interp;
        ImageOrderSettings options;
        options.StepData = step;
        ImageOrderRenderer renderer;
        RGBAImage image;
        ASSERT_TRUE(renderer.Render(scene, cam, settings, options, image));
        const float expected = 1.0f - static_cast<float>(std::pow(0.8, length / 2.0));
        const glm::vec4 p = image.At(8, 8);
        EXPECT_NEAR(p.a, expected, 1e-3f) << "axis " << axis << " step " << step;
        EXPECT_NEAR(p.g, expected * 0.5f, 1e-3f) << "axis " << axis << " step " << step;
        EXPECT_EQ(
          renderer.Counters().Samples, 16u * 16u * std::uint64_t(std::ceil(length / step - 1e-9)))
          << "axis " << axis << " step " << step; // the view is inside the block's face
      }
  }
}

// The reference converges: halving its step changes the image very little, and the octree-3D
// renderer at a quarter of a data unit lies close to it.
TEST(RenderReference, ConvergesAsTheStepShrinks)
{
  const OwnedVolume vol = MakeSmoothVolume({ 32, 29, 27 });
  VolumeScene scene;
  ASSERT_TRUE(scene.SetVolume(vol.View, 4));
  ASSERT_TRUE(scene.SetTransferFunction(MakeSmoothTransferFunction(scene.Mapping(), 0.3f)));
  for (bool parallel : { true, false })
  {
    const Camera cam =
      MakeCamera(WorldCentre(vol.View), { 0.5, -0.8, 0.4 }, 60.0, parallel, 40, 36);
    RGBAImage fine, coarse, octree3D;
    ASSERT_TRUE(RenderReference(scene, cam, fine, 0.05));
    ASSERT_TRUE(RenderReference(scene, cam, coarse, 0.1, 2));
    EXPECT_GT(CoveredPixels(fine), cam.Width * cam.Height / 8);
    EXPECT_LT(MaxDifference(fine, coarse), 2e-3f);
    ImageOrderRenderer renderer;
    ImageOrderSettings options;
    options.StepData = 0.25;
    ASSERT_TRUE(renderer.Render(scene, cam, RenderSettings{}, options, octree3D));
    EXPECT_LT(MaxDifference(fine, octree3D), 3e-3f);
    EXPECT_GT(PSNR(fine, octree3D), 70.0);
  }
}

// Both engines use one camera convention: the object-order image (2D resampling on slices)
// and the image-order one (3D resampling along rays) of a smooth volume agree.
TEST(ImageOrderRenderer, AgreesWithTheObjectOrderRenderer)
{
  const OwnedVolume vol = MakeSmoothVolume({ 40, 36, 33 });
  VolumeScene scene;
  ASSERT_TRUE(scene.SetVolume(vol.View, 4));
  ASSERT_TRUE(scene.SetTransferFunction(MakeSmoothTransferFunction(scene.Mapping(), 0.5f)));
  for (bool parallel : { true, false })
    for (const glm::dvec3& from :
      { glm::dvec3(0.3, -1.0, 0.2), glm::dvec3(1.0, 0.4, -0.6), glm::dvec3(-0.2, 0.3, 1.0) })
    {
      const Camera cam = MakeCamera(WorldCentre(vol.View), from, 75.0, parallel, 64, 57);
      RenderSettings settings;
      settings.Interpolate = Interpolation::Linear;
      ObjectOrderRenderer objectOrder;
      ImageOrderRenderer imageOrder;
      RGBAImage a, b;
      ASSERT_TRUE(objectOrder.Render(scene, cam, settings, a));
      ImageOrderSettings options;
      options.StepData = 0.5;
      ASSERT_TRUE(imageOrder.Render(scene, cam, settings, options, b));
      EXPECT_GT(CoveredPixels(b), cam.Width * cam.Height / 10);
      EXPECT_GT(PSNR(a, b), 30.0) << (parallel ? "parallel" : "perspective");
      // A renderer shifted by one pixel would fail: the check has teeth.
      RGBAImage shifted = b;
      for (int t = 0; t < b.Height; ++t)
        for (int s = 0; s < b.Width; ++s)
          shifted.At(s, t) = b.At(std::min(s + 1, b.Width - 1), t);
      EXPECT_LT(PSNR(a, shifted), PSNR(a, b) - 3.0);
    }
}

// Scenes that are not ready and steps that are not positive are refused, leaving the image
// transparent.
TEST(ImageOrderRenderer, RefusesBadStepsAndScenes)
{
  const std::unique_ptr<TestScene> t =
    MakeScene(ScalarType::UInt8, { 12, 12, 12 }, 1u, 4, 1u, false);
  ASSERT_TRUE(t);
  const Camera cam = MakeCamera(WorldCentre(t->Data.View), { 1.0, 0.0, 0.0 }, 40.0, true, 8, 8);
  ImageOrderRenderer renderer;
  RGBAImage image;
  for (double step : { 0.0, -1.0, std::numeric_limits<double>::quiet_NaN() })
  {
    ImageOrderSettings options;
    options.StepData = step;
    EXPECT_FALSE(renderer.Render(t->Scene, cam, RenderSettings{}, options, image));
    EXPECT_EQ(CoveredPixels(image), 0);
  }
  EXPECT_FALSE(RenderReference(t->Scene, cam, image, 0.0));
  VolumeScene notReady;
  EXPECT_FALSE(renderer.Render(notReady, cam, RenderSettings{}, ImageOrderSettings{}, image));
  EXPECT_FALSE(RenderReference(notReady, cam, image));
}

// Sampling halfway between slices brings the object-order image closer to the reference
// where slice sampling aliases: a thin translucent shell seen at 45 degrees to the slices.
TEST(ObjectOrderRenderer, MidSlicesComeCloserToTheReference)
{
  const OwnedVolume vol = MakeSmoothVolume({ 48, 44, 40 });
  VolumeScene scene;
  ASSERT_TRUE(scene.SetVolume(vol.View, 4));
  TransferFunction shell;
  const int n = scene.Mapping().TableSize;
  shell.Color.assign(n, glm::vec3(0.9f, 0.7f, 0.4f));
  shell.Opacity.assign(n, 0.0f);
  for (int i = 0; i < n; ++i)
  {
    const double x = double(i) / (n - 1);
    if (x > 0.40 && x < 0.44)
      shell.Opacity[i] = 0.5f;
  }
  ASSERT_TRUE(scene.SetTransferFunction(shell));
  for (bool parallel : { true, false })
    for (const glm::dvec3& from : { glm::dvec3(1.0, 1.0, 0.3), glm::dvec3(-0.2, 1.0, -1.0) })
    {
      const Camera cam = MakeCamera(WorldCentre(vol.View), from, 80.0, parallel, 64, 60);
      RGBAImage reference, plain, mid;
      ASSERT_TRUE(RenderReference(scene, cam, reference, 0.05));
      RenderSettings settings;
      ObjectOrderRenderer renderer;
      ASSERT_TRUE(renderer.Render(scene, cam, settings, plain));
      settings.MidSlices = true;
      ASSERT_TRUE(renderer.Render(scene, cam, settings, mid));
      EXPECT_GT(CoveredPixels(reference), cam.Width * cam.Height / 10);
      const double plainDb = PSNR(reference, plain), midDb = PSNR(reference, mid);
      EXPECT_GT(midDb, plainDb + 1.0) << (parallel ? "parallel" : "perspective") << ": " << plainDb
                                      << " dB without, " << midDb << " dB with";
      // A quarter of a voxel between samples (RenderSettings::SampleDistance): four to seven
      // samples per spacing, closer still.
      RGBAImage fine;
      settings.MidSlices = false;
      settings.SampleDistance = 0.25;
      ASSERT_TRUE(renderer.Render(scene, cam, settings, fine));
      const double fineDb = PSNR(reference, fine);
      EXPECT_GT(fineDb, midDb + 0.5) << (parallel ? "parallel" : "perspective") << ": " << midDb
                                     << " dB with mid slices, " << fineDb << " dB at 0.25";
    }
}

// A plate one voxel thick, crossed obliquely: a ray's points on two consecutive slices may
// both miss it while the ray passes through it between them. Samples between slices are
// trilinear at their own points, so that they find the plate there, and the image comes
// closer to a fine reference with every halving of SampleDistance. (Interpolating along the
// ray between the two slice samples, as SliceCast did, cannot: the image got no better.)
TEST(ObjectOrderRenderer, SamplesBetweenSlicesFindAThinObliquePlate)
{
  const std::array<int, 3> dims = { 40, 36, 32 };
  OwnedVolume vol;
  vol.View.Type = ScalarType::UInt8;
  vol.View.Dimensions = dims;
  vol.Bytes.assign(std::size_t(dims[0]) * dims[1] * dims[2], 0);
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 4; j < dims[1] - 4; ++j)
      vol.Bytes[(std::size_t(k) * dims[1] + j) * dims[0] + 20] = 200; // the plate x = 20
  vol.View.Scalars = vol.Bytes.data();
  VolumeScene scene;
  ASSERT_TRUE(scene.SetVolume(vol.View, 4));
  TransferFunction plate;
  const int n = scene.Mapping().TableSize;
  plate.Color.assign(n, glm::vec3(1.0f, 0.8f, 0.6f));
  plate.Opacity.assign(n, 0.0f);
  for (int i = 0; i < n; ++i)
    if (double(i) / (n - 1) > 0.6)
      plate.Opacity[i] = 0.5f;
  ASSERT_TRUE(scene.SetTransferFunction(plate));
  for (bool parallel : { true, false })
  {
    // Principal axis z; the rays move 0.9 voxel along x per slice.
    const Camera cam =
      MakeCamera(WorldCentre(vol.View), { 0.9, 0.15, 1.0 }, 70.0, parallel, 48, 44);
    RGBAImage reference;
    ASSERT_TRUE(RenderReference(scene, cam, reference, 0.05));
    EXPECT_GT(CoveredPixels(reference), cam.Width * cam.Height / 20);
    double previous = 0.0;
    for (double distance : { 1.0, 0.5, 0.25, 0.125 })
    {
      RenderSettings settings;
      settings.SampleDistance = distance;
      ObjectOrderRenderer renderer;
      RGBAImage image;
      ASSERT_TRUE(renderer.Render(scene, cam, settings, image));
      const double db = PSNR(reference, image);
      if (distance < 1.0)
        EXPECT_GT(db, previous + 2.0) << (parallel ? "parallel" : "perspective") << ", distance "
                                      << distance << ": " << db << " dB after " << previous;
      previous = db;
    }
    EXPECT_GT(previous, 38.0) << (parallel ? "parallel" : "perspective");
  }
}
