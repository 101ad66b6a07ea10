#pragma once
// Scan matchers: align a scan (points in the robot frame) to the map's reference cloud,
// starting from a guess (the odometry prior). One interface, two implementations:
//  - "icp": ours, point-to-line Gauss-Newton with Cauchy weights; the nearest reference point
//    is one grid lookup (ScanMap's nearest field), so an iteration is O(scan points).
//  - "icp-pcl": pcl::IterativeClosestPoint with 2D transformation estimation (the reference).
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "mapper_config.hpp"
#include "scan_map.hpp"

namespace slamnav::mapper {

struct MatchQuality {
  double quality = 0.0;  // share of the covered points within inlier_distance of their match
  double overlap = 0.0;  // share of all the scan's points that are inliers
  int covered = 0;       // points with a reference point within reach
  double rms = 0.0;      // m, over the inliers
};

struct MatchResult {
  Pose2 pose;
  MatchQuality fit;
  int iterations = 0;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity() * 1e-2;
};

// How well `points` (robot frame) placed at `pose` fit the map; the same judge for every matcher.
MatchQuality evaluate_match(const ScanMap& map, const std::vector<Eigen::Vector2d>& points,
                            const Pose2& pose, double inlier_distance);

class ScanMatcher {
 public:
  virtual ~ScanMatcher() = default;
  // The map's normals must be fresh (ScanMap::refresh_normals).
  virtual MatchResult match(const ScanMap& map, const std::vector<Eigen::Vector2d>& points,
                            const Pose2& guess) = 0;
};

class PointToLineIcp : public ScanMatcher {
 public:
  explicit PointToLineIcp(const MatchConfig& config) : config_(config) {}
  MatchResult match(const ScanMap& map, const std::vector<Eigen::Vector2d>& points,
                    const Pose2& guess) override;

 private:
  MatchConfig config_;
};

// Throws std::invalid_argument for an unknown matcher name.
std::unique_ptr<ScanMatcher> make_matcher(const MatchConfig& config);
std::unique_ptr<ScanMatcher> make_pcl_icp(const MatchConfig& config);

// The poses a correlative search tries: every step within the half-widths around a guess.
struct SearchWindow {
  double xy = 0.5;      // m, half-width
  double theta = 0.35;  // rad, half-width
  double step_xy = 0.05;
  double step_theta = 0.02;
  int points = 120;  // scan points scored (evenly thinned)
};
SearchWindow recovery_window(const RecoveryConfig& config);

// Correlative search: scores every pose of the window around `guess` by how near the points
// fall to reference points (exp(-d^2 / sigma^2), sigma^2 the larger of two cells squared and
// the translation step squared, so a coarse step does not miss); returns the best. For
// recovery after poor matches, and coarse, as the prior search before each match.
Pose2 correlative_search(const ScanMap& map, const std::vector<Eigen::Vector2d>& points,
                         const Pose2& guess, const SearchWindow& window);

}  // namespace slamnav::mapper
