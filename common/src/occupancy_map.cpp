#include "slamnav/common/occupancy_map.hpp"

#include "slamnav/common/atomic_file.hpp"
#include "slamnav/common/png_image.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace slamnav {
namespace {

template <class T>
T required(const YAML::Node& yaml, const char* key, const std::string& path) {
  if (!yaml[key]) throw std::runtime_error(path + ": missing key '" + key + "'");
  try {
    return yaml[key].as<T>();
  } catch (const YAML::Exception&) {
    throw std::runtime_error(path + ": key '" + std::string(key) + "' has the wrong type");
  }
}

}  // namespace

OccupancyMap load_map(const std::string& yaml_path) {
  YAML::Node yaml;
  try {
    yaml = YAML::LoadFile(yaml_path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(yaml_path + ": cannot read the map YAML: " + e.what());
  }
  const auto image_name = required<std::string>(yaml, "image", yaml_path);
  const auto resolution = required<double>(yaml, "resolution", yaml_path);
  const auto origin = required<std::vector<double>>(yaml, "origin", yaml_path);
  if (origin.size() != 3) throw std::runtime_error(yaml_path + ": origin must be [x, y, yaw]");
  if (std::abs(origin[2]) > 1e-9)
    throw std::runtime_error(yaml_path + ": a rotated origin (yaw != 0) is not supported");
  const bool negate = yaml["negate"] ? yaml["negate"].as<int>() != 0 : false;
  const double occupied = yaml["occupied_thresh"] ? yaml["occupied_thresh"].as<double>() : 0.65;
  const double free = yaml["free_thresh"] ? yaml["free_thresh"].as<double>() : 0.196;

  const auto image_path = (std::filesystem::path(yaml_path).parent_path() / image_name).string();
  const GrayImage image = read_gray_image(image_path);
  OccupancyMap map(GridGeometry(resolution, {origin[0], origin[1]}, image.width, image.height),
                   kCellUnknown);
  for (int r = 0; r < image.height; ++r) {
    for (int c = 0; c < image.width; ++c) {
      const double value = image.pixels[static_cast<size_t>(r) * image.width + c] / 255.0;
      const double p = negate ? value : 1.0 - value;  // map_server: dark = occupied
      uint8_t cell = kCellUnknown;
      if (p > occupied)
        cell = kCellOccupied;
      else if (p < free)
        cell = kCellFree;
      map.at({c, image.height - 1 - r}) = cell;  // image row 0 is the top (largest y)
    }
  }
  return map;
}

void save_map(const OccupancyMap& map, const std::string& stem, const MapFileOptions& options) {
  const auto& g = map.geometry();
  std::vector<uint8_t> image(g.cell_count());
  for (int r = 0; r < g.height(); ++r) {
    for (int c = 0; c < g.width(); ++c) {
      const uint8_t cell = map.at({c, g.height() - 1 - r});
      // map_server's trinary look: occupied black, free white, unknown grey.
      image[static_cast<size_t>(r) * g.width() + c] =
          cell == kCellUnknown ? 205
                               : static_cast<uint8_t>(std::lround(255.0 * (1.0 - cell / 100.0)));
    }
  }
  const std::string png = stem + ".png";
  write_atomically(png, [&](const std::string& tmp) {
    write_png(tmp, g.width(), g.height(), PixelFormat::kGray, image.data(),
              static_cast<size_t>(g.width()));
  });
  std::ostringstream yaml;
  yaml << "image: " << std::filesystem::path(png).filename().string() << "\n"
       << "resolution: " << g.resolution() << "\n"
       << "origin: [" << g.origin().x() << ", " << g.origin().y() << ", 0.0]\n"
       << "negate: 0\noccupied_thresh: " << options.occupied_thresh
       << "\nfree_thresh: " << options.free_thresh << "\n";
  write_text_atomically(stem + ".yaml", yaml.str());
}

}  // namespace slamnav
