#pragma once
// 8-bit images as PNG files through libpng's simplified API, for the maps (map_server images),
// plots and world pictures. Not OpenCV's imgcodecs: that library brings GDAL and some hundred
// other libraries into every process that saves a map, about 40 MB of resident memory each
// (docs/deploy.md, "What each service costs").
#include <cstdint>
#include <string>
#include <vector>

namespace slamnav {

struct GrayImage {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> pixels;  // row-major, row 0 at the top
};

// Any PNG (grey, colour, palette, 16-bit, with alpha) as 8-bit grey, or a binary PGM (P5,
// maxval up to 255: ROS map_server's own format). Throws std::runtime_error naming the file
// and what is wrong with it (missing, not a PNG or PGM, truncated, too large).
GrayImage read_gray_image(const std::string& path);

enum class PixelFormat { kGray, kBgr };  // kBgr: 3 bytes a pixel, blue first (OpenCV's order)
// Writes `pixels` (row-major, `stride` bytes a row, row 0 at the top) as a PNG file at `path`.
// Throws std::runtime_error naming the file when it cannot be written.
void write_png(const std::string& path, int width, int height, PixelFormat format,
               const uint8_t* pixels, size_t stride);

}  // namespace slamnav
