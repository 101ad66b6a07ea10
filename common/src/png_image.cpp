#include "slamnav/common/png_image.hpp"

#include <png.h>

#include <cctype>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace slamnav {
namespace {

// A header may claim any size in a few bytes: no larger than the largest map the mapper draws
// (ScanMap::kMaxWindowCells).
constexpr long long kMaxPixels = 100'000'000;

void check_size(const std::string& path, long long width, long long height) {
  if (width <= 0 || height <= 0) throw std::runtime_error(path + ": the image has no pixels");
  if (width * height > kMaxPixels) {
    throw std::runtime_error(path + ": the image is " + std::to_string(width) + " x " +
                             std::to_string(height) + " pixels, more than the " +
                             std::to_string(kMaxPixels) + " an image may have");
  }
}

bool starts_with(const std::string& bytes, const char* magic) {
  return bytes.rfind(magic, 0) == 0;
}

// The header fields of a binary PGM: "P5", width, height, maxval, whitespace and '#' comments
// between them, then one whitespace byte before the pixels.
class PgmHeader {
 public:
  PgmHeader(const std::string& path, const std::string& bytes) : path_(path), bytes_(bytes) {
    pos_ = 2;  // past "P5"
    width = field("width");
    height = field("height");
    maxval = field("maxval");
    if (pos_ >= bytes_.size() || !std::isspace(static_cast<unsigned char>(bytes_[pos_])))
      fail("no whitespace before the pixels");
    data = pos_ + 1;
  }
  long long width = 0, height = 0, maxval = 0;
  size_t data = 0;

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(path_ + ": not a valid binary PGM: " + what);
  }
  long long field(const char* name) {
    while (pos_ < bytes_.size()) {
      const char c = bytes_[pos_];
      if (c == '#') {
        while (pos_ < bytes_.size() && bytes_[pos_] != '\n') ++pos_;
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        ++pos_;
      } else {
        break;
      }
    }
    long long value = 0;
    size_t digits = 0;
    while (pos_ < bytes_.size() && std::isdigit(static_cast<unsigned char>(bytes_[pos_]))) {
      if (++digits > 9) fail(std::string("the ") + name + " has too many digits");
      value = 10 * value + (bytes_[pos_++] - '0');
    }
    if (digits == 0) fail(std::string("no ") + name);
    return value;
  }
  const std::string& path_;
  const std::string& bytes_;
  size_t pos_ = 0;
};

GrayImage read_pgm(const std::string& path, const std::string& bytes) {
  const PgmHeader h(path, bytes);
  if (h.maxval < 1 || h.maxval > 255) {
    throw std::runtime_error(path + ": a PGM with maxval " + std::to_string(h.maxval) +
                             " (only 1-255, one byte a pixel, is read)");
  }
  check_size(path, h.width, h.height);
  const auto count = static_cast<size_t>(h.width * h.height);
  if (bytes.size() - h.data < count) {
    throw std::runtime_error(path +
                             ": the PGM is truncated: " + std::to_string(bytes.size() - h.data) +
                             " of " + std::to_string(count) + " pixel bytes");
  }
  GrayImage image{static_cast<int>(h.width), static_cast<int>(h.height), {}};
  image.pixels.resize(count);
  for (size_t i = 0; i < count; ++i) {
    const long long v = static_cast<unsigned char>(bytes[h.data + i]);
    if (v > h.maxval) throw std::runtime_error(path + ": a PGM pixel above its maxval");
    image.pixels[i] = static_cast<uint8_t>((v * 255 + h.maxval / 2) / h.maxval);
  }
  return image;
}

GrayImage read_png(const std::string& path, const std::string& bytes) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&png, bytes.data(), bytes.size()))
    throw std::runtime_error(path + ": not a readable PNG: " + png.message);
  const long long width = png.width, height = png.height;
  if (width <= 0 || height <= 0 || width * height > kMaxPixels) {
    png_image_free(&png);
    check_size(path, width, height);
  }
  png.format = PNG_FORMAT_GRAY;
  GrayImage image{static_cast<int>(png.width), static_cast<int>(png.height), {}};
  image.pixels.resize(PNG_IMAGE_SIZE(png));
  // Transparent pixels read as map_server's unknown grey.
  const png_color unknown{205, 205, 205};
  if (!png_image_finish_read(&png, &unknown, image.pixels.data(), 0, nullptr))
    throw std::runtime_error(path + ": a damaged PNG: " + png.message);
  return image;
}

}  // namespace

GrayImage read_gray_image(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open the image");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw std::runtime_error(path + ": cannot read the image");
  if (starts_with(bytes, "\x89PNG")) return read_png(path, bytes);
  if (starts_with(bytes, "P5")) return read_pgm(path, bytes);
  throw std::runtime_error(path + ": not a PNG or a binary PGM image");
}

void write_png(const std::string& path, int width, int height, PixelFormat format,
               const uint8_t* pixels, size_t stride) {
  check_size(path, width, height);
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(width);
  png.height = static_cast<png_uint_32>(height);
  png.format = format == PixelFormat::kGray ? PNG_FORMAT_GRAY : PNG_FORMAT_BGR;
  if (!png_image_write_to_file(&png, path.c_str(), 0, pixels, static_cast<png_int_32>(stride),
                               nullptr))
    throw std::runtime_error(path + ": cannot write the image: " + png.message);
}

}  // namespace slamnav
