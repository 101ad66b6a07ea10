#pragma once
// The graph mapper: the ICP mapper as a front end that matches each scan into a local map of the
// last scans, small submaps that are searched for loop closures once finished, and a pose graph
// that keeps the whole map consistent (docs/mapper.md, "Submaps and loop closure"). Frames:
//  - local: the front end's frame, which drifts; every submap's grid is drawn in it;
//  - global: the optimised frame. A submap's pose P is its origin O (the local pose of the scan
//    that started it) in the global frame, so P O^-1 takes its local points to global ones.
// Graph nodes are the scans (ids 0, 1, ...) and the submaps (ids -1, -2, ...); constraints tie a
// scan to each submap it was inserted into and, after a loop closure, to a finished submap.
// Optimisation runs in a background thread: a solve started at scan k is applied at scan
// k + optimise_lag (waiting for it only if it is not done by then), so results depend on the
// scans alone and a replay equals the offline run at any speed. A finished submap's search grid
// and loop candidates' walls (SubmapWalls) are drawn in background threads too: what they hold
// does not depend on when they are done, only whether a scan waits for them. The front end always
// has stall_aware_prior and the prior search on, as real odometry needs.
#include <deque>
#include <future>
#include <map>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "graph_file.hpp"
#include "graph_optimizer.hpp"
#include "loop_search.hpp"
#include "mapper.hpp"
#include "submap_walls.hpp"

namespace slamnav::mapper {

// A background solve's outcome: every node's pose.
struct SolveResult {
  std::map<int, Pose2> poses;
  GraphSolution solution;
};

struct GraphCounts {
  long submaps = 0;
  long loop_searches = 0;  // scan x finished submap searches run
  long loops_found = 0;    // loop constraints added
  long loops_dropped = 0;  // of those, dropped by the optimiser as outliers
  long optimisations = 0;
  long restarts = 0;  // the front end was lost and started a new submap
  long redraws = 0;   // the live map was redrawn after a solve
};

// By name, as stats.json and SERVICE_STATUS give them.
std::map<std::string, long> to_map(const GraphCounts& counts);

class GraphMapper {
 public:
  explicit GraphMapper(const MapperConfig& config, LiveMap live = LiveMap::kOff);
  // Goes on from a saved map: the front end starts in it, and the live map and render() draw
  // the new scans on top of it; it is not a submap, so no loop closes into it.
  GraphMapper(const MapperConfig& config, SavedMap saved, LiveMap live);
  // Goes on with a saved graph: its scans at their optimised poses are the new local frame (so
  // the front end's local map and every submap are drawn anew there), every submap is finished
  // and searched for loops, and the first new scan is tied to the newest of them.
  GraphMapper(const MapperConfig& config, const SavedGraph& saved, LiveMap live);
  // As Mapper::load, for the saved map in `dir`: with the graph when the folder holds
  // graph.bin, else on top of its map.
  static GraphMapper load(const std::string& dir, const MapperConfig& config, LiveMap live);

  void on_odometry(int64_t utime, const Pose2& odometry_pose);
  // The front end's update with the pose (and prior) in the global frame.
  ScanUpdate on_scan(const LaserScan& scan);
  // Applies the solve in flight, solves once more when loops found since then wait, and brings
  // the live map up to date: afterwards map() is render() when nothing moved within tolerance.
  void finish();

  // Every scan's global pose, in the order the scans came.
  std::vector<Pose2> scan_poses() const;
  // The map of every matched scan at its optimised pose.
  ScanMap render() const;
  // With LiveMap::kOn: the map of every matched scan, drawn where it was when inserted and
  // redrawn in the background after a solve that moved a drawn scan by more than
  // graph.redraw_tolerance (applied a number of scans later set by graph.redraw_rate); the
  // front end's local map otherwise.
  const ScanMap& map() const;
  // graph.bin, then map.cells, map_from_odom.txt and the visual and pathing maps, as
  // Mapper::save: of the live map with LiveMap::kOn, of render() otherwise.
  void save(const std::string& dir,
            const Pose2& odom_from_driver = Pose2()) const;  // Mapper::save's
  SavedGraph saved_graph() const;

  const TrackingCounts& counts() const { return front_.counts(); }
  const GraphCounts& graph_counts() const { return graph_counts_; }
  size_t submap_count() const { return submaps_.size(); }

 private:
  struct Node {
    Pose2 local, global;
    ScanPoints points;   // robot frame, as matched
    double reach = 0.0;  // m, the farthest point from the robot
    Eigen::Vector2d sensor = Eigen::Vector2d::Zero();
    bool inserted = false;
    int64_t utime = 0;
    std::optional<Pose2> drawn;  // where it is in the live map
  };
  struct Submap {
    Pose2 origin;  // local frame
    Pose2 global;
    int first_scan = 0;                             // the scan that started it (its origin)
    double path_at_start = 0.0, path_at_end = 0.0;  // m driven when it was started, finished
    std::vector<int> scan_ids;                      // the scans inserted into it
    std::optional<ScanMap> map;                     // drawn in the local frame, while live
    std::unique_ptr<SubmapSearchGrid> grid;         // once finished and built
    // Built in the background from its finish on: no loop search needs it before the robot
    // has driven a submap's length further.
    std::future<std::unique_ptr<SubmapSearchGrid>> grid_building;
    bool finished() const { return grid || grid_building.valid(); }
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // of its reference points, local frame
    Pose2 local_to_global() const { return global * origin.inverse(); }
  };

  void start_submap(int node);
  bool full(const Submap& submap, double share) const;
  // The motion filter (GraphConfig::insert_distance): whether a matched scan at `local` goes
  // into the submaps and the local map.
  bool worth_inserting(const Pose2& local, int64_t utime) const;
  void insert(int node);
  // Inserts between the front end's local maps.
  int local_map_period() const;
  // The next local map, empty, with what it must hold when due still to draw.
  void start_next_local_map();
  // Some of what the next local map still lacks, so that the last of it is drawn
  // `inserts_left` inserts from now.
  void draw_next_local_map(int inserts_left);
  void restart_at(int node);
  // The poor scans since the last matched one (their prior stood: after an odometry stall, the
  // pose where the stall began) put where the matched scans either side say, by time.
  void place_poor_run_before(int matched);
  // A solve started before such a placement gives those scans their old poses: they follow
  // their submap again.
  void place_again_after_solve();
  enum class GridBuild { kNow, kInBackground };
  void finish_oldest_submap(GridBuild how);
  const SubmapSearchGrid& search_grid(Submap& submap);
  void add_node_constraints(int node, const ScanUpdate& update, const std::vector<size_t>& into);
  void search_loops(int node);
  bool try_loop(int node, size_t submap);
  // A solve of the graph as it is now, in the background.
  void start_solve();
  // The solve's poses for the nodes and submaps it covered, its correction of the newest one
  // it covered for those that came since, and its outliers dropped.
  void apply_solve();
  // A drawn scan's points lie further than redraw_tolerance from where they are now.
  bool live_map_moved() const;
  // The live map drawn anew at the current poses, in the background.
  void start_redraw();
  void apply_redraw();
  GraphConstraint constraint(int submap, int node, const Pose2& node_in_submap, double sigma_xy,
                             double sigma_theta, bool robust) const;
  LoopSearchWindow window_for(const Submap& submap) const;
  // The given scans drawn at their global (or local) poses.
  ScanMap draw(const std::vector<int>& nodes, bool global, const MapConfig& how) const;
  // Into the live map at its global pose.
  void draw_live(int node);
  // Submaps serve loop search and its ICP check only: walls, no ray clearing (it is what costs).
  MapConfig submap_config() const;
  // What drawing finished submap s's walls takes (in its local frame).
  SubmapWalls::Scans scans_of(size_t s) const;
  // Takes the front end's local frame to the global one (that of the oldest live submap).
  Pose2 local_to_global() const;

  MapperConfig config_;
  std::shared_ptr<const ScanMap> base_;  // a resumed run's saved map; empty otherwise
  std::optional<ScanMap> live_map_;
  Mapper front_;
  std::unique_ptr<ScanMatcher> refiner_;
  std::vector<size_t> live_;  // the submaps scans go into, oldest first (at most two)
  std::deque<int> window_;    // the scans of the front end's local map
  int inserted_since_redraw_ = 0;
  struct LastInsert {
    Pose2 pose;  // local frame
    int64_t utime = 0;
  };
  std::optional<LastInsert> last_insert_;
  std::optional<int> last_matched_;  // the newest scan with a good match
  std::vector<int> poor_run_;        // the poor scans after it
  std::vector<int> placed_during_solve_;
  // The front end's next local map, drawn a share at each insert (a whole redraw at once held
  // one scan in 30 for tens of ms): when due it is what drawing the window then would give.
  struct NextLocalMap {
    ScanMap map;
    std::deque<int> to_draw;  // in order
  };
  std::optional<NextLocalMap> next_local_;
  // The loop candidates' walls, kept for as many as one search tries.
  SubmapWalls walls_{submap_config(), static_cast<size_t>(config_.graph.loop_candidates)};
  std::vector<Submap> submaps_;
  std::vector<Node> nodes_;
  std::vector<GraphConstraint> constraints_;
  double path_ = 0.0, path_at_last_loop_ = 0.0;
  std::optional<double> last_searched_path_;
  struct Solve {
    int at_node = 0;     // the newest node it covers
    size_t submaps = 0;  // the submaps it covers
    // From std::async: destroying it waits for the solve to end.
    std::future<SolveResult> result;
  };
  std::optional<Solve> solving_;
  struct Redraw {
    int at_node = 0;                           // the newest node drawn
    int apply_at = 0;                          // the scan at which it is applied
    std::vector<std::pair<int, Pose2>> poses;  // where it drew each scan
    std::future<ScanMap> map;  // from std::async: destroying it waits for the drawing
  };
  std::optional<Redraw> redrawing_;
  int nodes_since_optimise_ = 0;
  bool loops_waiting_ = false;
  std::optional<size_t> resumed_from_;  // the newest saved submap, until the first new scan
  GraphCounts graph_counts_;
};

}  // namespace slamnav::mapper
