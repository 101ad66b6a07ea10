// Grids from the network: what the data cannot fill is refused before it is allocated.
#include "slamnav/common/grid_message.hpp"

#include <gtest/gtest.h>

#include "slamnav/common/process_stats.hpp"

namespace slamnav {
namespace {

TEST(GridMessage, AMapSurvivesARoundTripRawAndCompressed) {
  OccupancyMap map(GridGeometry(0.05, {1.0, -2.0}, 30, 20), kCellUnknown);
  map.cells()[7] = kCellOccupied;
  for (const bool compress : {false, true}) {
    const OccupancyMap back = from_message(to_message(map, "visual", 5, compress));
    EXPECT_EQ(back.cells(), map.cells());
    EXPECT_EQ(back.geometry().width(), 30);
  }
}

// The hardening issue's case: 20 000 x 20 000 cells in 4 bytes cost ~400 MB in the planner
// and the controller before zlib refused them.
TEST(GridMessage, AHugeGridInAFewBytesIsRefusedWithoutAllocatingIt) {
  occupancy_grid_t msg{};
  msg.kind = "pathing";
  msg.resolution = 0.05f;
  msg.width = 20000;
  msg.height = 20000;
  msg.encoding = occupancy_grid_t::ENCODING_ZLIB;
  msg.data.assign(4, 0);
  msg.ndata = 4;
  const double peak_before = peak_resident_mb();
  EXPECT_THROW(from_message(msg), std::invalid_argument);
  msg.encoding = occupancy_grid_t::ENCODING_RAW;
  EXPECT_THROW(from_message(msg), std::invalid_argument);
  EXPECT_LT(peak_resident_mb() - peak_before, 50.0);
}

// The bound is zlib's own: the most compressible grid (all one value) still decodes.
TEST(GridMessage, AnAllUnknownGridCompressedAsFarAsZlibGoesStillDecodes) {
  OccupancyMap map(GridGeometry(0.05, {0.0, 0.0}, 4000, 4000), kCellUnknown);
  const occupancy_grid_t msg = to_message(map, "visual", 1, true);
  EXPECT_EQ(from_message(msg).cells().size(), 16'000'000u);
}

}  // namespace
}  // namespace slamnav
