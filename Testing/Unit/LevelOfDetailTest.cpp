// The engine's level of detail and frame control: sampling every k-th slice
// (RenderSettings::SliceStride), and progress reports that can stop a frame
// (RenderSettings::Progress).
#include "EngineTestData.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <thread>

using namespace slicecast;
using namespace slicecast::testing;

namespace
{

// Every k-th slice along z of `v` (whose z count is a multiple of k plus one), with the z
// spacing k times as large: the slices a stride of k samples, as a volume of their own.
OwnedVolume EveryKthSlice(const OwnedVolume& v, int k)
{
  const std::array<int, 3> d = v.View.Dimensions;
  OwnedVolume out;
  out.View = v.View;
  out.View.Dimensions = { d[0], d[1], (d[2] - 1) / k + 1 };
  const std::size_t slice = std::size_t(d[0]) * d[1]; // bytes: UInt8
  out.Bytes.resize(slice * out.View.Dimensions[2]);
  for (int m = 0; m < out.View.Dimensions[2]; ++m)
    std::memcpy(&out.Bytes[m * slice], &v.Bytes[std::size_t(m) * k * slice], slice);
  out.View.Scalars = out.Bytes.data();
  out.View.IndexToData[2] *= double(k);
  return out;
}

bool SameBits(const RGBAImage& a, const RGBAImage& b)
{
  return a.Pixels.size() == b.Pixels.size() &&
    std::memcmp(a.Pixels.data(), b.Pixels.data(), a.Pixels.size() * sizeof(glm::vec4)) == 0;
}

} // namespace

// A stride of k samples the slices whose index is a multiple of k, each for k spacings: the
// image is that of the volume made of those slices alone (spacing k times as large), for
// strides 2 and 3, both projections, views from both sides, one and two threads.
TEST(SliceStride, EqualsRenderingEveryKthSliceAsAVolume)
{
  OwnedVolume full = MakeVolume(ScalarType::UInt8, { 21, 19, 25 }, 7u);
  full.Bytes[0] = 120; // the data's maximum on slice 0, so that both volumes map scalars alike
  for (int k : { 2, 3 })
  {
    const OwnedVolume sub = EveryKthSlice(full, k);
    VolumeScene a, b;
    ASSERT_TRUE(a.SetVolume(full.View, 4));
    ASSERT_TRUE(b.SetVolume(sub.View, 4));
    ASSERT_EQ(a.Mapping().Minimum, b.Mapping().Minimum);
    ASSERT_EQ(a.Mapping().TableSize, b.Mapping().TableSize);
    ASSERT_TRUE(a.SetTransferFunction(MakeTransferFunction(a.Mapping(), 2u, true)));
    ASSERT_TRUE(b.SetTransferFunction(MakeTransferFunction(b.Mapping(), 2u, true)));
    for (bool parallel : { true, false })
      for (double side : { 1.0, -1.0 })
      {
        const Camera cam =
          MakeCamera(WorldCentre(full.View), { 0.1, -0.1, side }, 60.0, parallel, 45, 41);
        RenderSettings strided, plain;
        strided.SliceStride = k;
        strided.Threads = parallel ? 1 : 2;
        ObjectOrderRenderer r1, r2, r3;
        RGBAImage withStride, ofSlices, everySlice;
        ASSERT_TRUE(r1.Render(a, cam, strided, withStride));
        ASSERT_TRUE(r2.Render(b, cam, plain, ofSlices));
        ASSERT_TRUE(r3.Render(a, cam, plain, everySlice));
        const std::string what = "stride " + std::to_string(k) +
          (parallel ? " parallel" : " perspective") + (side > 0 ? " from +z" : " from -z");
        ASSERT_EQ(r1.View().Axis(), 2) << what;
        ASSERT_EQ(r2.View().Axis(), 2) << what;
        EXPECT_LE(MaxDifference(withStride, ofSlices), 1e-5f) << what;
        EXPECT_GT(CoveredPixels(ofSlices), cam.Width * cam.Height / 10) << what;
        // It is not the image of every slice, and takes about 1/k of its samples.
        EXPECT_GT(MaxDifference(withStride, everySlice), 1e-2f) << what;
        const double ratio = double(r1.Counters().Samples) / r3.Counters().Samples;
        EXPECT_GT(ratio, 0.7 / k) << what;
        EXPECT_LT(ratio, 1.3 / k) << what;
      }
  }
}

// Independent of the renderer's other paths: a uniform block of 10 slices 0.5 apart seen
// along z is 2.5 unit distances thick. Stride 2 takes slices 0, 2, 4, 6, 8, each for 1.0: the
// same 2.5; stride 3 takes 0, 3, 6, 9, each for 1.5: 3 unit distances.
TEST(SliceStride, UniformBlockFollowsBeerLambert)
{
  const std::unique_ptr<UniformBlock> block = MakeUniformBlock();
  ASSERT_TRUE(block);
  const Camera cam =
    MakeCamera(glm::dvec3(4.5, 4.5, 2.25), { 0.0, 0.0, 1.0 }, 30.0, true, 16, 16, 20.0);
  for (int k : { 2, 3 })
  {
    RenderSettings settings;
    settings.EarlyTermination = false;
    settings.SliceStride = k;
    RGBAImage image;
    ObjectOrderRenderer renderer;
    ASSERT_TRUE(renderer.Render(block->Scene, cam, settings, image));
    const float expected = 1.0f - std::pow(0.8f, k == 2 ? 2.5f : 3.0f);
    EXPECT_NEAR(image.At(8, 8).a, expected, 1e-5f) << "stride " << k;
    EXPECT_NEAR(image.At(8, 8).g, expected * 0.5f, 1e-5f) << "stride " << k;
  }
}

// MidSlices samples need both neighbouring slices: with it on, the stride is ignored.
TEST(SliceStride, IgnoredWithMidSlices)
{
  const std::unique_ptr<TestScene> t =
    MakeScene(ScalarType::Int16, { 24, 22, 20 }, 3u, 4, 1u, false);
  ASSERT_TRUE(t);
  const Camera cam = MakeCamera(WorldCentre(t->Data.View), { 0.3, -1.0, 0.2 }, 50.0, false, 37, 33);
  RenderSettings mid, midStride;
  mid.MidSlices = midStride.MidSlices = true;
  midStride.SliceStride = 2;
  RGBAImage a, b;
  ObjectOrderRenderer renderer;
  ASSERT_TRUE(renderer.Render(t->Scene, cam, mid, a));
  ASSERT_TRUE(renderer.Render(t->Scene, cam, midStride, b));
  EXPECT_TRUE(SameBits(a, b));
  EXPECT_GT(CoveredPixels(a), 100);
}

// Progress comes on the calling thread only, in increasing fractions within (0, 1] and last
// with 1, many times a frame with one thread (with several, the count depends on the
// scheduler); it does not change the image. One and three threads.
TEST(RenderProgress, IncreasingFractionsEndingAtOneOnTheCallingThread)
{
  const std::unique_ptr<TestScene> t =
    MakeScene(ScalarType::Int16, { 48, 44, 40 }, 11u, 4, 4u, false);
  ASSERT_TRUE(t);
  const Camera cam =
    MakeCamera(WorldCentre(t->Data.View), { 0.4, -1.0, 0.3 }, 70.0, false, 97, 203);
  for (int threads : { 1, 3 })
  {
    RenderSettings quiet, reporting;
    quiet.Threads = reporting.Threads = threads;
    std::vector<double> fractions;
    bool otherThread = false;
    const std::thread::id caller = std::this_thread::get_id();
    reporting.Progress = [&](double f) {
      otherThread = otherThread || std::this_thread::get_id() != caller;
      fractions.push_back(f);
      return true;
    };
    ObjectOrderRenderer renderer;
    RGBAImage plain, reported;
    ASSERT_TRUE(renderer.Render(t->Scene, cam, quiet, plain));
    ASSERT_TRUE(renderer.Render(t->Scene, cam, reporting, reported));
    EXPECT_FALSE(renderer.Aborted());
    EXPECT_FALSE(otherThread) << threads << " threads";
    ASSERT_GE(fractions.size(), threads == 1 ? 10u : 1u) << threads << " threads";
    EXPECT_GT(fractions.front(), 0.0);
    for (std::size_t i = 1; i < fractions.size(); ++i)
      EXPECT_GT(fractions[i], fractions[i - 1]) << threads << " threads, report " << i;
    EXPECT_EQ(fractions.back(), 1.0);
    EXPECT_TRUE(SameBits(plain, reported)) << threads << " threads";
    EXPECT_GT(CoveredPixels(plain), 1000);
  }
}

// A report that returns false stops the frame: no report after it, Render returns false with
// the image transparent and the counters zero; the renderer's next frame is, bit for bit, the
// frame a fresh renderer draws. Stopped at the first report and half way, with one and three
// threads, with MidSlices (whose per-pixel state outlives a band) and without.
TEST(RenderProgress, StoppingLeavesNothingBehind)
{
  const std::unique_ptr<TestScene> t =
    MakeScene(ScalarType::UInt8, { 48, 44, 40 }, 5u, 4, 2u, true);
  ASSERT_TRUE(t);
  const Camera cam = MakeCamera(WorldCentre(t->Data.View), { 1.0, 0.3, -0.2 }, 70.0, true, 101, 89);
  for (int threads : { 1, 3 })
    for (bool mid : { false, true })
      for (double stopAt : { 0.0, 0.5 })
      {
        const std::string what = std::to_string(threads) + " threads" +
          (mid ? ", mid slices" : "") + ", stop at " + std::to_string(stopAt);
        RenderSettings settings;
        settings.Threads = threads;
        settings.MidSlices = mid;
        RGBAImage fresh;
        ObjectOrderRenderer freshRenderer;
        ASSERT_TRUE(freshRenderer.Render(t->Scene, cam, settings, fresh)) << what;

        int reports = 0, afterStop = 0;
        bool stopped = false;
        RenderSettings stopping = settings;
        stopping.Progress = [&](double f) {
          ++reports;
          afterStop += stopped;
          stopped = stopped || f >= stopAt;
          return !stopped;
        };
        ObjectOrderRenderer renderer;
        RGBAImage image;
        EXPECT_FALSE(renderer.Render(t->Scene, cam, stopping, image)) << what;
        EXPECT_TRUE(renderer.Aborted()) << what;
        EXPECT_TRUE(stopped) << what;
        EXPECT_EQ(afterStop, 0) << what;
        if (stopAt > 0.0 && threads == 1)
          EXPECT_GT(reports, 2) << what; // it did run for a while
        EXPECT_EQ(CoveredPixels(image), 0) << what;
        EXPECT_EQ(image.Width, cam.Width) << what;
        EXPECT_EQ(renderer.Counters().Samples, 0u) << what;

        ASSERT_TRUE(renderer.Render(t->Scene, cam, settings, image)) << what;
        EXPECT_FALSE(renderer.Aborted()) << what;
        EXPECT_TRUE(SameBits(image, fresh)) << what;
        EXPECT_EQ(renderer.Counters().Samples, freshRenderer.Counters().Samples) << what;
        EXPECT_GT(CoveredPixels(fresh), 1000) << what;
      }
}
