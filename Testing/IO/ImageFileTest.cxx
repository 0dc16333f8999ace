// slicecast::WriteImageFile / ReadImageFile, with whichever back end this build uses
// (OpenImageIO with Debian's VTK, VTK's PNG with the OSMesa one): a round trip keeps every
// byte and the row order, a four-channel image keeps its first three, and bad paths fail
// with a message, before anything is rendered where the format is unknown.
#include "ImageFile.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace
{

class ImageFile : public ::testing::Test
{
protected:
  void SetUp() override
  {
    this->Dir = fs::temp_directory_path() / ("slicecast-imagefile-" + std::to_string(::getpid()));
    fs::create_directories(this->Dir);
  }
  void TearDown() override { fs::remove_all(this->Dir); }
  fs::path Dir;
};

// A pattern in which every row and every channel differ, so that a flip or a channel swap
// shows: value (x * 7 + y * 31 + c * 85) mod 256.
std::vector<unsigned char> Pattern(int w, int h, int channels)
{
  std::vector<unsigned char> p(std::size_t(w) * h * channels);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < channels; ++c)
        p[(std::size_t(y) * w + x) * channels + c] =
          static_cast<unsigned char>((x * 7 + y * 31 + c * 85) % 256);
  return p;
}

TEST_F(ImageFile, RoundTripKeepsEveryByteAndRowOrder)
{
  const int w = 37, h = 23;
  const std::vector<unsigned char> rgb = Pattern(w, h, 3);
  const std::string path = (this->Dir / "pattern.png").string();
  std::string error;
  ASSERT_TRUE(slicecast::WriteImageFile(path, rgb.data(), w, h, 3, error)) << error;
  std::vector<unsigned char> back;
  int bw = 0, bh = 0;
  ASSERT_TRUE(slicecast::ReadImageFile(path, back, bw, bh, error)) << error;
  EXPECT_EQ(bw, w);
  EXPECT_EQ(bh, h);
  EXPECT_EQ(back, rgb) << slicecast::ImageFileBackend();
}

TEST_F(ImageFile, FourChannelsKeepTheFirstThree)
{
  const int w = 16, h = 9;
  const std::vector<unsigned char> rgba = Pattern(w, h, 4), rgb = Pattern(w, h, 3);
  const std::string path = (this->Dir / "rgba.png").string();
  std::string error;
  ASSERT_TRUE(slicecast::WriteImageFile(path, rgba.data(), w, h, 4, error)) << error;
  std::vector<unsigned char> back;
  int bw = 0, bh = 0;
  ASSERT_TRUE(slicecast::ReadImageFile(path, back, bw, bh, error)) << error;
  EXPECT_EQ(back, rgb);
}

TEST_F(ImageFile, BadPathsFailWithAMessage)
{
  const std::vector<unsigned char> rgb = Pattern(4, 4, 3);
  std::string error;
  EXPECT_FALSE(slicecast::WriteImageFile(
    (this->Dir / "no/such/folder/x.png").string(), rgb.data(), 4, 4, 3, error));
  EXPECT_FALSE(error.empty());
  std::vector<unsigned char> back;
  int w = 0, h = 0;
  error.clear();
  EXPECT_FALSE(slicecast::ReadImageFile((this->Dir / "missing.png").string(), back, w, h, error));
  EXPECT_FALSE(error.empty());
  const fs::path garbage = this->Dir / "garbage.png";
  std::ofstream(garbage) << "not a PNG";
  error.clear();
  EXPECT_FALSE(slicecast::ReadImageFile(garbage.string(), back, w, h, error));
  EXPECT_FALSE(error.empty());
}

TEST_F(ImageFile, KnowsWhatItCannotWrite)
{
  std::string error;
  EXPECT_TRUE(slicecast::CanWriteImageFile("x.png", error)) << error;
  EXPECT_TRUE(slicecast::CanWriteImageFile("X.PNG", error)) << error;
  EXPECT_FALSE(slicecast::CanWriteImageFile("x.nosuchformat", error));
  EXPECT_FALSE(error.empty());
  const std::vector<unsigned char> rgb = Pattern(4, 4, 3);
  EXPECT_FALSE(
    slicecast::WriteImageFile((this->Dir / "x.nosuchformat").string(), rgb.data(), 4, 4, 3, error));
  EXPECT_FALSE(fs::exists(this->Dir / "x.nosuchformat"));
}

} // namespace
