// ScanMap's raw file: what a restarted mapper needs to go on where it stopped.
// Layout (little-endian): "SLAMNAV-SCANMAP 2\n", f64 resolution, f64 x, y, theta of
// map_from_odom, u64 cell count, u64 point count, then per cell i32 col, i32 row, u16 hits,
// f32 log-odds, then per reference point f64 x, f64 y, then "END\n". Removed reference points
// are not saved. Version 1 is the same without map_from_odom (read, no longer written).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "binary_file.hpp"
#include "scan_map.hpp"
#include "slamnav/common/atomic_file.hpp"

namespace slamnav::mapper {
namespace {

constexpr char kMagicV1[] = "SLAMNAV-SCANMAP 1\n";
constexpr char kMagicV2[] = "SLAMNAV-SCANMAP 2\n";
constexpr size_t kMagicBytes = sizeof(kMagicV1) - 1;
constexpr char kEnd[] = "END\n";
constexpr uint64_t kCellBytes = 2 * sizeof(int32_t) + sizeof(uint16_t) + sizeof(float);
constexpr uint64_t kPointBytes = 2 * sizeof(double);
// A loaded map may take this many bytes of memory per byte of its file, and at least
// kMinLoadBudgetBytes: a saved map takes about twice its file (its cells fill the blocks they
// fall in), one crafted to put each cell in a block of its own a thousand times.
constexpr uint64_t kLoadBytesPerFileByte = 64;
constexpr uint64_t kMinLoadBudgetBytes = 64ull << 20;
// What drawing a map costs per cell of its window, which the budget covers too: a few cells far
// apart make a window the drawn and pathing maps fill. The pathing map holds the visual map,
// the obstacle mask, the float distance transform and its work space: about 14 bytes.
constexpr uint64_t kDrawnBytesPerWindowCell = 16;

}  // namespace

int ScanMap::raw_version(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string magic(kMagicBytes, '\0');
  if (!in.read(magic.data(), static_cast<std::streamsize>(magic.size()))) return 0;
  return magic == kMagicV2 ? 2 : magic == kMagicV1 ? 1 : 0;
}

void ScanMap::save_raw(const std::string& path, const Pose2& map_from_odom) const {
  write_atomically(path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(tmp + ": cannot open for writing");
    std::vector<std::pair<Cell, MapCell>> cells;
    store_->for_each([&](const Cell& c, const MapCell& m) {
      if (m.hits > 0 || m.log_odds != 0.0f) cells.emplace_back(c, m);
    });
    out.write(kMagicV2, static_cast<std::streamsize>(kMagicBytes));
    put(out, config_.resolution);
    put(out, map_from_odom.x);
    put(out, map_from_odom.y);
    put(out, map_from_odom.theta);
    put(out, static_cast<uint64_t>(cells.size()));
    put(out, static_cast<uint64_t>(reference_size()));
    for (const auto& [c, m] : cells) {
      put(out, static_cast<int32_t>(c.col));
      put(out, static_cast<int32_t>(c.row));
      put(out, m.hits);
      put(out, m.log_odds);
    }
    for (const auto& p : reference_) {
      if (p.removed) continue;
      put(out, p.position.x());
      put(out, p.position.y());
    }
    out.write(kEnd, static_cast<std::streamsize>(std::strlen(kEnd)));
    if (!out.flush()) throw std::runtime_error(tmp + ": write failed");
  });
}

ScanMap ScanMap::load_raw(const std::string& path, const MapConfig& config,
                          std::optional<Pose2>* map_from_odom) {
  BinaryReader r{std::ifstream(path, std::ios::binary), path};
  if (!r.in) throw std::runtime_error(path + ": cannot open");
  const int version = raw_version(path);
  r.expect(version == 2 ? kMagicV2 : kMagicV1, "not a slamnav scan map (bad header)");
  const auto resolution = r.get<double>("the header");
  if (version == 2) {
    const auto x = r.get<double>("the header");  // one by one: argument order is unspecified
    const auto y = r.get<double>("the header");
    const auto theta = r.get<double>("the header");
    const Pose2 pose(x, y, theta);
    if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta))
      throw std::runtime_error(path + ": its map_from_odom is not finite");
    if (map_from_odom != nullptr) *map_from_odom = pose;
  }
  if (std::abs(resolution - config.resolution) > 1e-9) {
    throw std::runtime_error(path + ": resolution " + std::to_string(resolution) +
                             " m differs from the config's " + std::to_string(config.resolution) +
                             " m");
  }
  const auto cell_count = r.get<uint64_t>("the header");
  const auto point_count = r.get<uint64_t>("the header");
  // The counts must fit the file before anything is allocated for them: a damaged header
  // (or a damaged file) is refused, not read until it runs out.
  const auto body =
      static_cast<uint64_t>(std::filesystem::file_size(path)) - static_cast<uint64_t>(r.in.tellg());
  const uint64_t end_bytes = std::strlen(kEnd);
  if (cell_count > body / kCellBytes || point_count > body / kPointBytes ||
      cell_count * kCellBytes + point_count * kPointBytes + end_bytes != body) {
    throw std::runtime_error(path + ": its header counts " + std::to_string(cell_count) +
                             " cells and " + std::to_string(point_count) +
                             " points, which do not fit its " + std::to_string(body) +
                             " bytes (truncated or damaged)");
  }
  ScanMap map(config);
  CellBounds bounds;  // checked as the cells come, before a wide map allocates its blocks
  const uint64_t budget = std::max(kMinLoadBudgetBytes, kLoadBytesPerFileByte * (body + 1));
  const auto check_memory = [&](const char* what, uint64_t i) {
    const uint64_t blocks = map.store_->memory_bytes();
    const uint64_t drawn = static_cast<uint64_t>(bounds.window_cells()) * kDrawnBytesPerWindowCell;
    if (blocks + drawn <= budget) return;
    throw std::runtime_error(
        path + ": " + what + " " + std::to_string(i) + ": its cells spread over more memory " +
        "than a map of its size needs (" + std::to_string(blocks >> 20) + " MB of blocks and " +
        std::to_string(drawn >> 20) + " MB to draw its window of " +
        std::to_string(bounds.window_cells()) + " cells, for " + std::to_string(body) +
        " bytes; at most " + std::to_string(budget >> 20) + " MB)");
  };
  for (uint64_t i = 0; i < cell_count; ++i) {
    const Cell c{r.get<int32_t>("a cell"), r.get<int32_t>("a cell")};
    const auto hits = r.get<uint16_t>("a cell");
    const auto log_odds = r.get<float>("a cell");
    if (!std::isfinite(log_odds))
      throw std::runtime_error(path + ": cell " + std::to_string(i) + " has non-finite evidence");
    if (beyond_any_map(c))
      throw std::runtime_error(path + ": cell " + std::to_string(i) + " at (" +
                               std::to_string(c.col) + ", " + std::to_string(c.row) +
                               ") lies beyond any map");
    bounds.include(c);
    if (bounds.window_cells() > kMaxWindowCells)
      throw std::runtime_error(path + ": cell " + std::to_string(i) + ": " +
                               window_too_large(bounds));
    if (MapCell* m = map.store_->get(c)) {
      m->hits = hits;
      m->log_odds = log_odds;
    }
    check_memory("cell", i);
  }
  for (uint64_t i = 0; i < point_count; ++i) {
    const Eigen::Vector2d p{r.get<double>("a reference point"), r.get<double>("a reference point")};
    if (!p.allFinite())
      throw std::runtime_error(path + ": reference point " + std::to_string(i) + " is not finite");
    const Cell c = map.cell_of(p);
    if (beyond_any_map(c))
      throw std::runtime_error(path + ": reference point " + std::to_string(i) +
                               " lies beyond any map");
    bounds.include(c);
    if (bounds.window_cells() > kMaxWindowCells)
      throw std::runtime_error(path + ": reference point " + std::to_string(i) + ": " +
                               window_too_large(bounds));
    if (MapCell* m = map.store_->get(c)) map.add_reference_point(c, *m, p);
    check_memory("reference point", i);
  }
  r.expect(kEnd, "truncated (no end marker)");
  map.refresh_normals();
  return map;
}

}  // namespace slamnav::mapper
