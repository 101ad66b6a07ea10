#pragma once
// Corner landmarks from one scan (thesis 3.3): line segments grown along consecutive points
// (Algorithm 1: enough points, enough real length, every point within epsilon of the line),
// then a corner wherever two consecutive segments meet at an angle between the limits with
// their nearest ends close together (Algorithm 2). Spikes are an option.
#include <Eigen/Core>
#include <vector>

#include "landmark_config.hpp"
#include "landmark_types.hpp"
#include "slamnav/common/laser_scan.hpp"

namespace slamnav::landmarks {

struct Segment {
  Eigen::Vector2d first, last;          // end points projected on the line (robot frame)
  Eigen::Vector2d point;                // a point on the fitted line (the centroid)
  Eigen::Vector2d direction;            // unit, from first towards last
  int first_index = 0, last_index = 0;  // into the scan's usable points
};

struct Extraction {
  std::vector<Eigen::Vector2d> points;  // the scan's usable points, robot frame, in scan order
  std::vector<Segment> segments;
  std::vector<Observation> corners;
  std::vector<Eigen::Vector2d> corner_points;  // robot frame, same order as `corners`
};

class CornerExtractor {
 public:
  explicit CornerExtractor(const ExtractionConfig& config) : config_(config) {}
  // Samples with NaN or out-of-range ranges are skipped.
  Extraction extract(const LaserScan& scan) const;
  std::vector<Segment> segments(const std::vector<Eigen::Vector2d>& points) const;

 private:
  void add_corner(const Segment& a, const Segment& b, Extraction& out) const;
  void add_spikes(Extraction& out) const;
  Observation observe(const Eigen::Vector2d& p) const;
  ExtractionConfig config_;
};

}  // namespace slamnav::landmarks
