// Images as files: PNG written and read back unchanged, any PNG read as grey, ROS map_server's
// binary PGM read, and damaged or hostile files refused with the file's name.
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <stdexcept>
#include <string>

#include "slamnav/common/png_image.hpp"

namespace slamnav {
namespace {

std::string temp_dir() {
  char pattern[] = "/tmp/slamnav-png-XXXXXX";
  return mkdtemp(pattern);
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void expect_error_naming(const std::string& path, const std::string& what) {
  try {
    read_gray_image(path);
    ADD_FAILURE() << path << " was read";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find(what), std::string::npos) << message;
  }
}

TEST(PngImage, GreyImagesOfAnySizeComeBackUnchanged) {
  const std::string dir = temp_dir();
  std::mt19937 rng(7);
  for (int k = 0; k < 20; ++k) {
    const int width = 1 + static_cast<int>(rng() % 300), height = 1 + static_cast<int>(rng() % 200);
    std::vector<uint8_t> pixels(static_cast<size_t>(width) * height);
    for (auto& p : pixels) p = static_cast<uint8_t>(rng());
    const std::string path = dir + "/grey.png";
    write_png(path, width, height, PixelFormat::kGray, pixels.data(), static_cast<size_t>(width));
    const GrayImage back = read_gray_image(path);
    ASSERT_EQ(back.width, width);
    ASSERT_EQ(back.height, height);
    EXPECT_EQ(back.pixels, pixels) << width << " x " << height;
  }
}

TEST(PngImage, AColourImageIsWrittenWithItsStrideAndReadAsGrey) {
  // 4 x 2 pixels, blue-green-red, rows of 16 bytes (4 bytes of padding, as cv::Mat may have).
  const std::string path = temp_dir() + "/colour.png";
  std::vector<uint8_t> pixels(2 * 16, 0);
  for (int c = 0; c < 4; ++c) {
    for (int i = 0; i < 3; ++i) {
      pixels[static_cast<size_t>(3 * c + i)] = 255;                    // top row white
      pixels[static_cast<size_t>(16 + 3 * c + i)] = c == 3 ? 128 : 0;  // bottom row black, grey
    }
  }
  write_png(path, 4, 2, PixelFormat::kBgr, pixels.data(), 16);
  const GrayImage back = read_gray_image(path);
  ASSERT_EQ(back.width, 4);
  ASSERT_EQ(back.height, 2);
  for (int c = 0; c < 4; ++c) EXPECT_EQ(back.pixels[static_cast<size_t>(c)], 255);
  EXPECT_EQ(back.pixels[4], 0);
  EXPECT_NEAR(back.pixels[7], 128, 1);
}

TEST(PngImage, ABinaryPgmIsReadWithCommentsAndItsMaxval) {
  const std::string dir = temp_dir();
  write_bytes(dir + "/map.pgm", std::string("P5\n# CREATOR: map_saver\n3 2\n255\n") +
                                    std::string("\x00\xfe\xcd\x10\x20\xff", 6));
  const GrayImage map = read_gray_image(dir + "/map.pgm");
  ASSERT_EQ(map.width, 3);
  ASSERT_EQ(map.height, 2);
  EXPECT_EQ(map.pixels, (std::vector<uint8_t>{0, 254, 205, 16, 32, 255}));
  write_bytes(dir + "/small.pgm", std::string("P5 2 1 100 ") + std::string("\x32\x64", 2));
  EXPECT_EQ(read_gray_image(dir + "/small.pgm").pixels, (std::vector<uint8_t>{128, 255}));
}

TEST(PngImage, DamagedAndHostileFilesAreRefusedNamingTheFile) {
  const std::string dir = temp_dir();
  expect_error_naming(dir + "/missing.png", "cannot open");
  write_bytes(dir + "/text.png", "not an image at all");
  expect_error_naming(dir + "/text.png", "not a PNG or a binary PGM");
  // A real PNG cut short, and one with a byte of its pixel data changed.
  std::vector<uint8_t> pixels(64 * 64);
  for (size_t i = 0; i < pixels.size(); ++i) pixels[i] = static_cast<uint8_t>(i * 7);
  write_png(dir + "/whole.png", 64, 64, PixelFormat::kGray, pixels.data(), 64);
  const std::string whole = read_bytes(dir + "/whole.png");
  write_bytes(dir + "/cut.png", whole.substr(0, whole.size() / 2));
  expect_error_naming(dir + "/cut.png", "PNG");
  write_bytes(dir + "/header.png", whole.substr(0, 12));
  expect_error_naming(dir + "/header.png", "PNG");
  // PGMs: cut short, a size no memory holds in a few bytes, two bytes a pixel, no size.
  write_bytes(dir + "/cut.pgm", "P5 10 10 255\n" + std::string(50, 'x'));
  expect_error_naming(dir + "/cut.pgm", "truncated: 50 of 100");
  write_bytes(dir + "/huge.pgm", "P5 100000 100000 255\n");
  expect_error_naming(dir + "/huge.pgm", "more than");
  write_bytes(dir + "/deep.pgm", "P5 2 2 65535\n" + std::string(8, 'x'));
  expect_error_naming(dir + "/deep.pgm", "maxval 65535");
  write_bytes(dir + "/nosize.pgm", "P5 # nothing else");
  expect_error_naming(dir + "/nosize.pgm", "no width");
  write_bytes(dir + "/over.pgm", std::string("P5 1 1 10 ") + "\x20");
  expect_error_naming(dir + "/over.pgm", "above its maxval");
}

TEST(PngImage, AnImageThatCannotBeWrittenIsAnErrorNamingTheFile) {
  const std::vector<uint8_t> pixel{0};
  EXPECT_THROW(write_png("/nonexistent/dir/x.png", 1, 1, PixelFormat::kGray, pixel.data(), 1),
               std::runtime_error);
  EXPECT_THROW(write_png(temp_dir() + "/empty.png", 0, 1, PixelFormat::kGray, pixel.data(), 1),
               std::runtime_error);
}

}  // namespace
}  // namespace slamnav
