#pragma once
// OccupancyMap <-> occupancy_grid_t (MAP_VISUAL, MAP_PATHING), raw or zlib-compressed.
#include <string>

#include "slamnav/common/occupancy_map.hpp"
#include "slamnav/occupancy_grid_t.hpp"

namespace slamnav {

occupancy_grid_t to_message(const OccupancyMap& map, const std::string& kind, int64_t utime,
                            bool compress = true);
// Throws std::invalid_argument naming what disagrees (size, encoding, a corrupt zlib stream);
// a size the data could not fill is refused before the grid is allocated.
OccupancyMap from_message(const occupancy_grid_t& msg);

}  // namespace slamnav
