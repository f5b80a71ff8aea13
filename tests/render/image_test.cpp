#include "render/image.hpp"

#include <gtest/gtest.h>
#include <stb_image.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>

namespace sr = ssfsrvm::render;

namespace {

sr::Image gradientImage(int w, int h) {
  sr::Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      img.set(x, y, sr::Rgba8{static_cast<std::uint8_t>(x * 255 / std::max(1, w - 1)), static_cast<std::uint8_t>(y * 255 / std::max(1, h - 1)),
                              static_cast<std::uint8_t>((x * 7 + y * 13) % 256), static_cast<std::uint8_t>(255 - x)});
  return img;
}

}  // namespace

TEST(Image, FillAndAccess) {
  sr::Image img(4, 3, sr::Rgba8{10, 20, 30, 40});
  EXPECT_EQ(img.rgba.size(), 4u * 3u * 4u);
  EXPECT_EQ(img.at(3, 2), (sr::Rgba8{10, 20, 30, 40}));
  img.set(1, 2, sr::Rgba8{1, 2, 3, 4});
  EXPECT_EQ(img.at(1, 2), (sr::Rgba8{1, 2, 3, 4}));
  EXPECT_FALSE(img.empty());
  EXPECT_TRUE(sr::Image{}.empty());
}

TEST(Image, FlipRowsReversesRowOrder) {
  for (int h : {1, 4, 5}) {
    sr::Image img = gradientImage(6, h);
    const sr::Image original = img;
    sr::flipRows(img);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < 6; ++x) EXPECT_EQ(img.at(x, y), original.at(x, h - 1 - y));
    sr::flipRows(img);
    EXPECT_EQ(img.rgba, original.rgba);
  }
}

TEST(Image, PngRoundTripThroughStbImage) {
  const sr::Image img = gradientImage(37, 23);  // odd width: no row padding may creep in
  const std::string path = (std::filesystem::path(::testing::TempDir()) / "ssfsrvm_image_roundtrip.png").string();
  sr::writePng(img, path);

  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 4);
  ASSERT_NE(data, nullptr) << stbi_failure_reason();
  EXPECT_EQ(w, 37);
  EXPECT_EQ(h, 23);
  EXPECT_EQ(n, 4);
  EXPECT_TRUE(std::equal(img.rgba.begin(), img.rgba.end(), data));
  stbi_image_free(data);

  const sr::Image back = sr::readPng(path);  // the library's own reader agrees
  EXPECT_EQ(back.rgba, img.rgba);
  std::remove(path.c_str());
}

TEST(Image, WriteAndReadFailuresThrow) {
  EXPECT_THROW(sr::writePng(sr::Image{}, "/tmp/never.png"), std::invalid_argument);
  EXPECT_THROW(sr::writePng(sr::Image(2, 2), "/nonexistent-dir/x.png"), std::runtime_error);
  EXPECT_THROW(sr::readPng("/nonexistent-dir/x.png"), std::runtime_error);
}

TEST(ImageStats, FractionDifferingAndDominantColour) {
  sr::Image img(10, 10, sr::Rgba8{200, 200, 200, 255});
  for (int x = 0; x < 10; ++x) img.set(x, 0, sr::Rgba8{0, 0, 0, 255});     // 10 % dark
  img.set(5, 5, sr::Rgba8{205, 200, 200, 255});                            // below tolerance
  EXPECT_EQ(sr::mostFrequentColour(img), (sr::Rgba8{200, 200, 200, 255}));
  EXPECT_DOUBLE_EQ(sr::fractionDiffering(img, sr::Rgba8{200, 200, 200, 255}, 8), 0.10);
  EXPECT_DOUBLE_EQ(sr::fractionDiffering(img, sr::Rgba8{200, 200, 200, 255}, 8, sr::PixelRect{0, 1, -1, -1}), 0.0);
  EXPECT_DOUBLE_EQ(sr::fractionDiffering(img, sr::Rgba8{200, 200, 200, 255}, 8, sr::PixelRect{0, 0, 10, 1}), 1.0);

  sr::Image other = img;
  EXPECT_DOUBLE_EQ(sr::fractionDiffering(img, other), 0.0);
  other.set(9, 9, sr::Rgba8{0, 255, 0, 255});
  EXPECT_DOUBLE_EQ(sr::fractionDiffering(img, other), 0.01);
  EXPECT_THROW((void)sr::fractionDiffering(img, sr::Image(3, 3)), std::invalid_argument);
}

TEST(ImageStats, ChannelStdDev) {
  sr::Image img(2, 1);
  img.set(0, 0, sr::Rgba8{0, 10, 100, 255});
  img.set(1, 0, sr::Rgba8{100, 10, 100, 255});
  const auto sd = sr::channelStdDev(img);
  EXPECT_DOUBLE_EQ(sd[0], 50.0);
  EXPECT_DOUBLE_EQ(sd[1], 0.0);
  EXPECT_DOUBLE_EQ(sd[2], 0.0);
  EXPECT_DOUBLE_EQ(sd[3], 0.0);
}
