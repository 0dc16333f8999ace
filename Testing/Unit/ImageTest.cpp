// The final image's colour window and level, against values worked by hand and against the
// same mapping done the long way (unpremultiply, window, premultiply).
#include "Image.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

using namespace slicecast;

namespace
{

RGBAImage OnePixel(glm::vec4 p)
{
  RGBAImage image;
  image.Reset(1, 1);
  image.At(0, 0) = p;
  return image;
}

} // namespace

// Values worked by hand: window 0.5 and level 0.25 double the colour (bias 0); window -1 and
// level 0.5 invert it (c -> a - c); the colour clamps at 1; alpha never changes.
TEST(ColorWindowLevel, MatchesValuesWorkedByHand)
{
  RGBAImage image = OnePixel({ 0.2f, 0.4f, 0.6f, 0.8f });
  ApplyColorWindowLevel(image, 0.5f, 0.25f);
  EXPECT_NEAR(image.At(0, 0).r, 0.4f, 1e-6f);
  EXPECT_NEAR(image.At(0, 0).g, 0.8f, 1e-6f);
  EXPECT_EQ(image.At(0, 0).b, 1.0f); // 1.2, clamped
  EXPECT_EQ(image.At(0, 0).a, 0.8f);

  image = OnePixel({ 0.2f, 0.4f, 0.6f, 0.8f });
  ApplyColorWindowLevel(image, -1.0f, 0.5f);
  EXPECT_NEAR(image.At(0, 0).r, 0.6f, 1e-6f);
  EXPECT_NEAR(image.At(0, 0).g, 0.4f, 1e-6f);
  EXPECT_NEAR(image.At(0, 0).b, 0.2f, 1e-6f);
  EXPECT_EQ(image.At(0, 0).a, 0.8f);

  // A level above the colour darkens it to 0, not below.
  image = OnePixel({ 0.1f, 0.1f, 0.1f, 0.5f });
  ApplyColorWindowLevel(image, 0.2f, 0.9f);
  EXPECT_EQ(image.At(0, 0), glm::vec4(0.0f, 0.0f, 0.0f, 0.5f));
}

// Window 1 and level 0.5 are the identity, bit for bit, and so is a window of 0 (ignored);
// transparent black stays transparent black under any window and level.
TEST(ColorWindowLevel, IdentityAndTransparentPixels)
{
  const glm::vec4 p(0.123f, 0.456f, 0.0789f, 0.6f);
  for (float window : { 1.0f, 0.0f })
  {
    RGBAImage image = OnePixel(p);
    ApplyColorWindowLevel(image, window, window == 1.0f ? 0.5f : 0.3f);
    EXPECT_EQ(image.At(0, 0), p) << window;
  }
  RGBAImage empty = OnePixel(glm::vec4(0.0f));
  ApplyColorWindowLevel(empty, 0.3f, 0.1f);
  EXPECT_EQ(empty.At(0, 0), glm::vec4(0.0f));
}

// Random premultiplied pixels: the result is the unpremultiplied colour put through the
// window, (x - level) / window + 0.5, premultiplied again and clamped to [0, 1].
TEST(ColorWindowLevel, EqualsWindowingTheUnpremultipliedColour)
{
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  RGBAImage image;
  image.Reset(13, 7);
  for (glm::vec4& p : image.Pixels)
  {
    p.a = u(rng);
    p.r = p.a * u(rng), p.g = p.a * u(rng), p.b = p.a * u(rng);
  }
  const RGBAImage before = image;
  const float windows[] = { 0.7f, 1.6f, -0.8f };
  const float levels[] = { 0.35f, 0.6f, 0.45f };
  for (int w = 0; w < 3; ++w)
  {
    image = before;
    ApplyColorWindowLevel(image, windows[w], levels[w]);
    int changed = 0;
    for (std::size_t i = 0; i < image.Pixels.size(); ++i)
    {
      const glm::vec4& in = before.Pixels[i];
      for (int c = 0; c < 3; ++c)
      {
        const double x = in.a > 0.0f ? double(in[c]) / in.a : 0.0;
        const double expected = std::clamp(in.a * ((x - levels[w]) / windows[w] + 0.5), 0.0, 1.0);
        EXPECT_NEAR(image.Pixels[i][c], expected, 2e-6)
          << "window " << windows[w] << " pixel " << i;
        changed += std::abs(image.Pixels[i][c] - in[c]) > 1e-3f;
      }
      EXPECT_EQ(image.Pixels[i].a, in.a);
    }
    EXPECT_GT(changed, 100) << "window " << windows[w];
  }
}

// The bytes the window's texture and RenderImage take: rounded to nearest and clamped (NaN to
// 0), and at scale 2 each pixel a 2 x 2 block of exactly the bytes scale 1 gives (the window
// shows the engine's image texel on pixel only if the blocks hold it unchanged), on an odd
// size: a row's first four pixels are converted sixteen channels at a time, the rest one by
// one.
TEST(ImageBytes, BlocksHoldThePixelsBytes)
{
  std::mt19937 rng(17);
  std::uniform_real_distribution<float> value(-0.2f, 1.2f);
  RGBAImage image;
  image.Reset(7, 5);
  for (glm::vec4& p : image.Pixels)
    p = glm::vec4(value(rng), value(rng), value(rng), value(rng));
  image.At(0, 0) = glm::vec4(0.6f / 255.0f, 1.4f / 255.0f, -1.0f, 2.0f);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  image.At(1, 0) = glm::vec4(nan, 0.0f, 1.0f, 1e30f);
  image.At(6, 0) = glm::vec4(nan, -1e30f, 1.0f, 1e30f);
  std::vector<std::uint8_t> bytes;
  image.ToBytes(bytes);
  ASSERT_EQ(bytes.size(), 7u * 5 * 4);
  EXPECT_EQ(bytes[0], 1); // to nearest: 0.6 up, 1.4 down
  EXPECT_EQ(bytes[1], 1);
  EXPECT_EQ(bytes[2], 0);
  EXPECT_EQ(bytes[3], 255);
  for (int i : { 1, 6 })
  {
    EXPECT_EQ(bytes[4 * i], 0); // NaN
    EXPECT_EQ(bytes[4 * i + 1], 0);
    EXPECT_EQ(bytes[4 * i + 2], 255);
    EXPECT_EQ(bytes[4 * i + 3], 255);
  }
  for (std::size_t i = 0; i < image.Pixels.size(); ++i)
    for (int c = 0; c < 4; ++c)
    {
      const float v = image.Pixels[i][c];
      const float clamped = std::isnan(v) ? 0.0f : std::clamp(v, 0.0f, 1.0f);
      ASSERT_EQ(bytes[4 * i + c], std::uint8_t(clamped * 255.0f + 0.5f)) << i << " " << c;
    }

  std::vector<std::uint8_t> doubled(14u * 10 * 4, 0x5a);
  image.ToBytes(doubled.data(), 2);
  for (int t = 0; t < 10; ++t)
    for (int s = 0; s < 14; ++s)
      for (int c = 0; c < 4; ++c)
        ASSERT_EQ(doubled[(std::size_t(t) * 14 + s) * 4 + c],
          bytes[(std::size_t(t / 2) * 7 + s / 2) * 4 + c])
          << "texel " << s << "," << t;
}
