#pragma once
// The ICP mapper (thesis 3.5) as a plain library: odometry in, scans in, a pose per scan and
// a growing map out. Time comes from the inputs' timestamps only.
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "clock_check.hpp"
#include "mapper_config.hpp"
#include "scan_map.hpp"
#include "scan_matcher.hpp"
#include "slamnav/common/laser_scan.hpp"
#include "slamnav/common/odometry_buffer.hpp"

namespace slamnav::mapper {

enum class TrackingStatus { kOk, kDegraded, kLost };

struct ScanUpdate {
  int64_t utime = 0;
  Pose2 pose;   // robot pose in the map frame at the scan's start
  Pose2 prior;  // what odometry alone said
  TrackingStatus status = TrackingStatus::kOk;
  MatchQuality fit;
  bool matched = false;    // a good match corrected the pose
  bool recovered = false;  // ... found by the wider search after poor matches
  bool searched = false;   // ... from the prior search's pose, not the prior's (config.search)
  bool map_updated = false;
  bool odometry_refused = false;  // the odometry step was impossible: matched from the last pose
  bool odometry_stood = false;    // the odometry stood since the last scan: matched from there
  bool unplaced = false;          // a saved map's scan before any odometry: no pose to tell
  int poor_in_a_row = 0;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity() * 1e-2;
};

// How the scans of a run went, for stats.json and SERVICE_STATUS. Every scan is one of matched,
// recovered or poor; lost counts the poor scans while the status was lost.
struct TrackingCounts {
  long matched = 0;           // a good match (or the first scans, which start the map)
  long recovered = 0;         // a good match found only by the wider search
  long poor = 0;              // no good match: the prior stands
  long lost = 0;              // poor scans with the status lost
  long odometry_refused = 0;  // scans whose odometry step was impossible
  long searched = 0;          // matched from the prior search's pose (config.search)
  long clock_broken = 0;      // scans taken while the scans' clock was broken (ClockCheck)
  long scans() const { return matched + recovered + poor; }
};
// By name, as stats.json and SERVICE_STATUS give them.
std::map<std::string, long> to_map(const TrackingCounts& counts);
// "matched=... recovered=... poor=... lost=... odometry_refused=..."
std::string to_string(const TrackingCounts& counts);
// "name=count ..." in name order.
std::string to_string(const std::map<std::string, long>& counts);

// Whether an odometry step over dt_us is one the robot can make (max_odometry_speed and
// max_odometry_turn_rate over at least odometry_min_dt, or kBrokenClockStepS when the clock that
// measured dt_us is broken).
bool possible_odometry_step(const Pose2& step, int64_t dt_us, const MapperConfig& config,
                            bool clock_broken);
// The prior search's window (config.search) for a prior `motion` away from the pose it starts
// from: the base half-widths, growing with the step's length and turn, at most the maxima.
SearchWindow prior_search_window(const PriorSearchConfig& config, const Pose2& motion);
// The robot's motion from the scan's first sample to its last, from the odometry's over the
// same span before the scan's start; none when that step is impossible.
Pose2 motion_during(const LaserScan& scan, const OdometryBuffer& odometry,
                    const MapperConfig& config);
// The scan as points in the robot frame at the scan's start: range-filtered, deskewed with the
// odometry, prefiltered. Every mapper prepares its scans so.
std::vector<Eigen::Vector2d> scan_points(const LaserScan& scan, const OdometryBuffer& odometry,
                                         const MapperConfig& config);
// The same, deskewed by `motion` (the robot's from the scan's first sample to its last) however
// it was found: a mapper without odometry estimates it.
std::vector<Eigen::Vector2d> scan_points(const LaserScan& scan, const Pose2& motion,
                                         const MapperConfig& config);

// Whether a mapper keeps its map up to date as it goes (the service publishes it), or draws it
// only when asked (offline runs, once at the end).
enum class LiveMap { kOff, kOn };

class Mapper {
 public:
  explicit Mapper(const MapperConfig& config);
  // Goes on from a saved map: the pose is map_from_odom applied to the odometry pose.
  Mapper(const MapperConfig& config, ScanMap map, const Pose2& map_from_odom);

  void on_odometry(int64_t utime, const Pose2& odometry_pose);
  ScanUpdate on_scan(const LaserScan& scan);

  const ScanMap& map() const { return map_; }
  // Matches from now on against `map` (a submap in the same frame) and hands back the map it
  // matched against until now; the pose and odometry state go on unchanged.
  ScanMap swap_map(ScanMap map);
  const MapperConfig& config() const { return config_; }
  const TrackingCounts& counts() const { return counts_; }
  // map_T_odom after the last scan: where the odometry frame lies in the map.
  const Pose2& map_from_odom() const { return map_from_odom_; }

  // Writes map.cells (raw state and map_from_odom in one file), map_from_odom.txt (a copy to
  // read), visual.{png,yaml} and pathing.{png,yaml} into `dir`, each atomically.
  // `odom_from_driver`: where the odometry the mapper was given has the origin of the odometry
  // its driver gives now (OdometryStitcher::odometry_from_driver, after a restarted base), so
  // the saved map_from_odom is the driver's, which a restarted mapper is given.
  void save(const std::string& dir, const Pose2& odom_from_driver = Pose2()) const;
  // Throws std::runtime_error when `dir` holds no complete saved map.
  static Mapper load(const std::string& dir, const MapperConfig& config);
  static bool has_saved_map(const std::string& dir);
  // A map folder a service may save into: absent, empty, or holding a whole save (a version 2
  // map.cells, or a version 1 one with map_from_odom.txt). Throws std::invalid_argument naming
  // the folder when it is a file, or holds half a save (a damaged save that would be
  // overwritten).
  static void check_map_folder(const std::string& dir);

  // The scan as points in the robot frame at the scan's start (range-filtered, deskewed).
  std::vector<Eigen::Vector2d> scan_points(const LaserScan& scan) const;

 private:
  // A scan's pose with the odometry there: what the next odometry step starts from.
  struct OdometryAnchor {
    Pose2 pose, odometry;
    int64_t utime = 0;
  };
  // The prior from the odometry step since `from`; nullopt when that step is impossible.
  std::optional<Pose2> odometry_prior(const LaserScan& scan, const Pose2& odometry,
                                      const OdometryAnchor& from) const;
  // The last scan; with stall_aware_prior the last scan at which the odometry moved, and
  // nullopt while it stands still.
  std::optional<OdometryAnchor> prior_anchor(bool odometry_moved) const;
  // The odometry differs from the anchor's (true when there is no anchor yet).
  bool moved_since_anchor(const Pose2& odometry) const;
  // Where the prior search looks: around `centre` (the prior; while the odometry stands, the
  // last step repeated), over a window for a step of `motion`. `stood`: the prior is only the
  // last pose (the odometry stands), no likelier than `centre`.
  struct PriorGuess {
    Pose2 centre, motion;
    bool stood = false;
  };
  // Matches the scan from `prior` (and a wider search when that is poor); changes no state.
  ScanUpdate localise(const std::vector<Eigen::Vector2d>& points, const Pose2& prior,
                      const PriorGuess& guess, bool widen);
  // A match good enough to correct the pose, from `from`.
  bool good_match(const MatchResult& m, const Pose2& from) const;
  // The prior search (config.search): replaces `m`, the match from the prior (good or not),
  // by ICP from the search's best pose when that lies in another basin and fits clearly better.
  bool replaced_by_search(const std::vector<Eigen::Vector2d>& points, const PriorGuess& guess,
                          bool prior_good, MatchResult& m);
  // Counts poor matches in a row and sets the status.
  void judge(ScanUpdate& update);
  // A scan on a saved map before any odometry: not matched, nothing changed.
  ScanUpdate waiting_for_odometry(const LaserScan& scan) const;
  void count(const ScanUpdate& update);

  MapperConfig config_;
  ScanMap map_;
  std::unique_ptr<ScanMatcher> matcher_;
  OdometryBuffer odometry_;
  Pose2 map_from_odom_;
  std::optional<Pose2> last_pose_, last_odometry_;
  Pose2 last_step_;                       // between the last two scans' poses
  std::optional<OdometryAnchor> anchor_;  // the last scan at which the odometry moved
  ClockCheck clock_;  // whether odometry steps can be judged by the scans' stamps
  int64_t last_scan_utime_ = 0;
  int poor_in_a_row_ = 0;
  bool frame_known_;  // a saved map: map_from_odom_ came with it
  TrackingCounts counts_;
};

const char* to_string(TrackingStatus status);

// Writes a map folder as Mapper::save describes it.
void save_map_folder(const std::string& dir, const ScanMap& map, const Pose2& map_from_odom);

struct SavedMap {
  ScanMap map;
  Pose2 map_from_odom;
};
// Reads what save_map_folder wrote; throws std::runtime_error naming the file that is wrong.
SavedMap load_map_folder(const std::string& dir, const MapConfig& config);

}  // namespace slamnav::mapper
