#pragma once
// The mapper's map (thesis 3.5): a 5 cm grid whose cells count the beam ends seen in them and,
// beyond the thesis, keep log-odds evidence that beams passing through lower. The first point
// seen in a cell joins the reference cloud the scan matcher aligns against. Each cell also
// knows the reference point nearest to its centre (within `nearest_radius`), so a matcher's
// nearest-neighbour query is one cell lookup.
#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cell_store.hpp"
#include "mapper_config.hpp"
#include "slamnav/common/occupancy_map.hpp"
#include "slamnav/common/pose2.hpp"

namespace slamnav::mapper {

struct ReferencePoint {
  Eigen::Vector2d position;
  Eigen::Vector2d normal = Eigen::Vector2d::Zero();  // unit; zero when too few neighbours
  bool removed = false;  // its cell was cleared by passing beams (a moved obstacle)
  bool normal_dirty = true;
  // Its neighbours that made its line were cleared since its normal was computed: it lies on
  // no surface now (the matcher keeps the normal until a new neighbour comes).
  bool alone = false;
  bool alone_dirty = false;
};

class ScanMap {
 public:
  explicit ScanMap(const MapConfig& config);
  ScanMap(const ScanMap& other);
  ScanMap& operator=(const ScanMap& other);
  ScanMap(ScanMap&&) = default;
  ScanMap& operator=(ScanMap&&) = default;

  const MapConfig& config() const { return config_; }
  double resolution() const { return config_.resolution; }
  static constexpr int kFarthestCell = 1 << 29;  // cell_of clamps to +-this
  // The most cells a dense window of the map may hold: a 500 m x 500 m building at 5 cm, 100 MB.
  // A map spread wider (stray cells 1000 km apart) cannot be drawn, and is not loaded.
  static constexpr int64_t kMaxWindowCells = 100'000'000;
  Cell cell_of(const Eigen::Vector2d& p) const;
  // Cells along each side of a sparse store's blocks (1 m).
  static int block_cells(const MapConfig& config);
  // Cells from a point's cell within which its nearest reference point is looked for.
  static int nearest_reach_cells(const MapConfig& config);
  // A cell at or beyond the clamp of cell_of (nothing is mapped there: integrate skips it, a
  // map file holding one is refused).
  static bool beyond_any_map(const Cell& c);
  Eigen::Vector2d center_of(const Cell& c) const {
    return {(c.col + 0.5) * config_.resolution, (c.row + 0.5) * config_.resolution};
  }

  // Adds one scan seen from `sensor_origin`: beam ends count as hits; with ray clearing the
  // cells on the way lose evidence. New reference points are added only when
  // `add_reference` (a good match, or the first scan). Points are in the map frame.
  void integrate(const Eigen::Vector2d& sensor_origin, const std::vector<Eigen::Vector2d>& points,
                 bool add_reference);

  // The reference point nearest to `p` as the grid knows it; nullptr when none within reach
  // or when it was removed.
  const ReferencePoint* nearest(const Eigen::Vector2d& p) const;
  // Recomputes the normals that new neighbours made stale. Matchers call it before matching.
  void refresh_normals();

  const std::vector<ReferencePoint>& reference() const { return reference_; }
  size_t reference_size() const { return reference_.size() - removed_count_; }
  // Bumped whenever the reference cloud changes (matchers that build an index rebuild it).
  uint64_t reference_version() const { return reference_version_; }

  bool is_obstacle(const MapCell& cell) const;
  // Dense windows over every cell ever written (plus `margin` cells), in the
  // occupancy_grid_t values: visual = 0 free .. 100 obstacle (hit counts below the obstacle
  // threshold show as 100 * hits / obstacle_hits), 255 unknown; pathing = 100 within
  // robot_radius of an obstacle, else 0 where seen and 255 where not.
  // Both throw std::runtime_error when the window would hold more than kMaxWindowCells.
  OccupancyMap visual_map(int margin = 0) const;
  OccupancyMap pathing_map(int margin = 0) const;
  const CellStore& cells() const { return *store_; }
  size_t memory_bytes() const;

  // Raw state (counts, evidence, reference points) for restarts, with where the odometry frame
  // lies in the map: binary, one atomic write, so the two cannot come from different saves.
  void save_raw(const std::string& path, const Pose2& map_from_odom) const;
  // Throws std::runtime_error naming the file and what is wrong with it. Sets `map_from_odom`
  // when the file holds it (version 2; version 1 files keep it in map_from_odom.txt beside).
  static ScanMap load_raw(const std::string& path, const MapConfig& config,
                          std::optional<Pose2>* map_from_odom = nullptr);
  // The raw file's format version: 1, 2, or 0 for a file that is no scan map (or none).
  static int raw_version(const std::string& path);

 private:
  void add_reference_point(const Cell& cell, MapCell& map_cell, const Eigen::Vector2d& p);
  void mark_traversed(const Eigen::Vector2d& sensor_origin);
  void clear_along(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Cell& from,
                   const Cell& to, double keep);
  double grazing_reach(const Eigen::Vector2d& origin, const std::vector<Eigen::Vector2d>& points,
                       size_t i) const;
  bool runs_along_own_surface(const MapCell& cell, const Eigen::Vector2d& beam_direction) const;
  void lower_evidence(MapCell& cell);
  // Calls f(index) for the reference point of each cell within a normal's reach of `cell`.
  template <class F>
  void for_each_point_near(const Cell& cell, F&& f);
  // Queues the points near `cell` that used a point removed there for the alone check.
  void check_alone_near(const Cell& cell);
  Eigen::Vector2d line_normal(const ReferencePoint& point) const;
  void compute_normal(ReferencePoint& point) const;

  MapConfig config_;
  std::unique_ptr<CellStore> store_;
  std::vector<ReferencePoint> reference_;
  std::vector<int32_t> dirty_normals_;
  std::vector<int32_t> alone_checks_;
  size_t removed_count_ = 0;
  uint64_t reference_version_ = 0;
  int nearest_reach_cells_;
  int normal_reach_cells_;
};

// Why a map whose cells span `bounds` is refused: wider than kMaxWindowCells can draw.
std::string window_too_large(const CellBounds& bounds);

}  // namespace slamnav::mapper
