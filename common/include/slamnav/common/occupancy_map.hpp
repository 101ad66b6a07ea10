#pragma once
// Occupancy maps as files, in the ROS map_server convention: a greyscale image (row 0 at the
// top, i.e. the largest y) and a YAML file with image, resolution, origin [x, y, yaw],
// negate, occupied_thresh and free_thresh. Cells hold 0 (free) .. 100 (occupied), 255 unknown.
#include <cstdint>
#include <string>

#include "slamnav/common/grid2.hpp"

namespace slamnav {

inline constexpr uint8_t kCellFree = 0;
inline constexpr uint8_t kCellOccupied = 100;
inline constexpr uint8_t kCellUnknown = 255;

using OccupancyMap = Grid2<uint8_t>;

struct MapFileOptions {
  double occupied_thresh = 0.65;  // a pixel darker than this (as occupancy probability) is occupied
  double free_thresh = 0.196;     // lighter than this is free; between is unknown
};

// Loads `yaml_path` and the image it names (relative to the YAML's folder). Throws
// std::runtime_error naming the file and the key or pixel problem.
OccupancyMap load_map(const std::string& yaml_path);
// Writes `stem`.png and `stem`.yaml; each file is written to a temporary name and renamed,
// so a reader (or a crash) never sees half a map.
void save_map(const OccupancyMap& map, const std::string& stem, const MapFileOptions& options = {});

}  // namespace slamnav
