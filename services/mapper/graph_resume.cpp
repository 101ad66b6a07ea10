#include "graph_resume.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include <spdlog/spdlog.h>

#include "drawing_tally.hpp"
#include "loop_search.hpp"

namespace slamnav::mapper {
namespace {

// What resuming a saved graph allocates, at most, before anything is drawn: the live map of
// every inserted scan, the front end's map of its window, each submap's search grid over its
// scans' reach, and the largest submap's own drawing (they are drawn one at a time, each freed
// once its grid is built). A resumed graph may take this many bytes per byte of its file (a
// whole save takes a few: its scans' points fill most of it), and at least
// kMinResumeBudgetBytes.
constexpr uint64_t kResumeBytesPerFileByte = 192;
constexpr uint64_t kMinResumeBudgetBytes = 256ull << 20;

uint64_t mb(double bytes) {
  return static_cast<uint64_t>(bytes) >> 20;
}

class ResumeBudget {
 public:
  explicit ResumeBudget(const std::string& path)
      : path_(path),
        budget_(std::max(
            kMinResumeBudgetBytes,
            kResumeBytesPerFileByte * static_cast<uint64_t>(std::filesystem::file_size(path)))) {}
  // Throws once `bytes` beside what was counted before exceed the budget: a hostile file's
  // counting stops there.
  void check(double bytes) const {
    if (counted_ + bytes <= static_cast<double>(budget_)) return;
    throw std::runtime_error(path_ + ": its scans spread over more memory than a graph of its " +
                             "size needs (" + std::to_string(mb(counted_ + bytes)) +
                             " MB or more; at most " +
                             std::to_string(mb(static_cast<double>(budget_))) + " MB)");
  }
  void count(double bytes) {
    check(bytes);
    counted_ += bytes;
  }
  double counted() const { return counted_; }
  // Bytes that may still be counted.
  double left() const { return static_cast<double>(budget_) - counted_; }

 private:
  std::string path_;
  uint64_t budget_;
  double counted_ = 0.0;
};

// Bytes of the scans `ids` drawn as `how` draws them, each counted against `budget` as it comes.
double drawing_bytes(const SavedGraph& saved, const std::vector<int>& ids, const MapConfig& how,
                     const ResumeBudget& budget) {
  const auto block = static_cast<double>(SparseCellStore::block_bytes(ScanMap::block_cells(how)));
  DrawingTally tally(how, static_cast<size_t>(std::max(0.0, budget.left()) / block) + 1);
  for (int id : ids) {
    const auto& n = saved.nodes[static_cast<size_t>(id)];
    tally.add(n.global, n.sensor, n.points);
    budget.check(tally.bytes());
  }
  return tally.bytes();
}

// Bytes of a submap's search grid: over its scans' points (its reference points are among
// them) within loop_grid_reach of any of its scans.
double search_grid_bytes(const SavedGraph& saved, const SavedGraph::Submap& s,
                         const MapperConfig& config) {
  std::vector<Eigen::Vector2d> near, points;
  for (int id : s.scan_ids) {
    const auto& n = saved.nodes[static_cast<size_t>(id)];
    near.push_back(n.global.translation());
    for (const auto& p : n.points) points.push_back(n.global.transform(p));
  }
  const auto& g = config.graph;
  return SubmapSearchGrid::bytes_over(points, near, g.loop_grid_reach, config.map.nearest_radius,
                                      g.loop_grid_resolution, g.loop_levels);
}

}  // namespace

void check_resume_fits(const SavedGraph& saved, const MapperConfig& config,
                       const std::string& path) {
  ResumeBudget budget(path);
  std::vector<int> drawn;  // the scans with points (the inserted ones)
  for (size_t i = 0; i < saved.nodes.size(); ++i)
    if (!saved.nodes[i].points.empty()) drawn.push_back(static_cast<int>(i));
  const double live = drawing_bytes(saved, drawn, config.map, budget);
  budget.count(live);
  budget.count(drawing_bytes(saved, saved.window, config.map, budget));
  double grids = 0.0;
  for (const auto& s : saved.submaps) {
    const double grid = search_grid_bytes(saved, s, config);
    budget.count(grid);
    grids += grid;
  }
  double largest_submap = 0.0;
  for (const auto& s : saved.submaps)
    largest_submap = std::max(largest_submap,
                              drawing_bytes(saved, s.scan_ids, submap_drawing(config.map), budget));
  budget.count(largest_submap);
  spdlog::debug("{}: resuming takes about {} MB (the map {}, search grids {}, a submap {})", path,
                mb(budget.counted()), mb(live), mb(grids), mb(largest_submap));
}

MapConfig submap_drawing(MapConfig how) {
  how.ray_clearing = false;
  return how;
}

}  // namespace slamnav::mapper
