#include "slamnav/common/grid_message.hpp"

#include <zlib.h>

#include <stdexcept>

namespace slamnav {

occupancy_grid_t to_message(const OccupancyMap& map, const std::string& kind, int64_t utime,
                            bool compress) {
  const GridGeometry& g = map.geometry();
  occupancy_grid_t msg;
  msg.utime = utime;
  msg.kind = kind;
  msg.resolution = static_cast<float>(g.resolution());
  msg.origin_x = g.origin().x();
  msg.origin_y = g.origin().y();
  msg.width = g.width();
  msg.height = g.height();
  const auto& cells = map.cells();
  if (compress) {
    uLongf size = compressBound(static_cast<uLong>(cells.size()));
    msg.data.resize(size);
    if (compress2(msg.data.data(), &size, cells.data(), static_cast<uLong>(cells.size()),
                  Z_BEST_SPEED) != Z_OK) {
      throw std::runtime_error("occupancy_grid_t: zlib compression failed");
    }
    msg.data.resize(size);
    msg.encoding = occupancy_grid_t::ENCODING_ZLIB;
  } else {
    msg.data = cells;
    msg.encoding = occupancy_grid_t::ENCODING_RAW;
  }
  msg.ndata = static_cast<int32_t>(msg.data.size());
  return msg;
}

namespace {

// zlib cannot expand data by more than about 1032:1 (RFC 1950/1951: a 258-byte match per
// 2 bits at best), so a grid claiming more cells than that from its bytes is refused before
// its cells are allocated.
constexpr int64_t kZlibMaxRatio = 1032;
constexpr int64_t kZlibOverheadBytes = 64;

void check_size_before_allocating(const occupancy_grid_t& msg) {
  const int64_t cells = static_cast<int64_t>(msg.width) * msg.height;
  const auto bytes = static_cast<int64_t>(msg.data.size());
  if (msg.encoding == occupancy_grid_t::ENCODING_RAW && bytes != cells)
    throw std::invalid_argument("occupancy_grid_t: raw data is not width * height bytes");
  if (msg.encoding == occupancy_grid_t::ENCODING_ZLIB &&
      cells > (bytes + kZlibOverheadBytes) * kZlibMaxRatio) {
    throw std::invalid_argument("occupancy_grid_t: " + std::to_string(msg.width) + " x " +
                                std::to_string(msg.height) + " cells cannot come from " +
                                std::to_string(bytes) + " bytes of zlib data");
  }
}

}  // namespace

OccupancyMap from_message(const occupancy_grid_t& msg) {
  if (msg.width <= 0 || msg.height <= 0 || !(msg.resolution > 0.0f)) {
    throw std::invalid_argument("occupancy_grid_t: size " + std::to_string(msg.width) + " x " +
                                std::to_string(msg.height) + " at resolution " +
                                std::to_string(msg.resolution) + " is not a grid");
  }
  if (msg.ndata != static_cast<int32_t>(msg.data.size()))
    throw std::invalid_argument("occupancy_grid_t: ndata disagrees with data");
  check_size_before_allocating(msg);
  OccupancyMap map(
      GridGeometry(msg.resolution, {msg.origin_x, msg.origin_y}, msg.width, msg.height),
      kCellUnknown);
  auto& cells = map.cells();
  if (msg.encoding == occupancy_grid_t::ENCODING_RAW) {
    cells = msg.data;  // its size was checked before the allocation
  } else if (msg.encoding == occupancy_grid_t::ENCODING_ZLIB) {
    uLongf size = static_cast<uLongf>(cells.size());
    const int rc =
        uncompress(cells.data(), &size, msg.data.data(), static_cast<uLong>(msg.data.size()));
    if (rc != Z_OK || size != cells.size())
      throw std::invalid_argument("occupancy_grid_t: corrupt zlib data or wrong size");
  } else {
    throw std::invalid_argument("occupancy_grid_t: unknown encoding " +
                                std::to_string(msg.encoding));
  }
  return map;
}

}  // namespace slamnav
