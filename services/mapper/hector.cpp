#include "hector.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>

namespace slamnav::mapper {
namespace {

// The velocity of the last two scans is extrapolated over at most this many of their gaps:
// a scan long after the last (a pause in the log) is matched from the last pose moved on at
// most twice the last step.
constexpr double kMaxExtrapolation = 2.0;
// A match resting on fewer points with a map gradient than this is poor.
constexpr int kMinFitPoints = 10;

Pose2 scaled(const Pose2& step, double f) {
  return Pose2(step.x * f, step.y * f, step.theta * f);
}

MapConfig drawn_map_config(const MapperConfig& config) {
  MapConfig c = config.map;
  c.obstacle_hits = config.hector.obstacle_hits;
  return c;
}

}  // namespace

std::map<std::string, long> to_map(const HectorCounts& counts) {
  return {{"hector_map_updates", counts.map_updates},
          {"hector_draws_refused", counts.draws_refused}};
}

HectorMapper::HectorMapper(const MapperConfig& config, LiveMap live)
    : config_(config), live_(live), pyramid_(config.hector), empty_map_(drawn_map_config(config)) {
  if (live_ == LiveMap::kOn) live_map_.emplace(drawn_map_config(config_));
}

void HectorMapper::on_odometry(int64_t, const Pose2& odometry_pose) {
  last_odometry_ = odometry_pose;
}

Pose2 HectorMapper::motion_over(int64_t duration_us) const {
  if (!config_.hector.constant_velocity || !last_ || !before_last_) return Pose2();
  const Pose2 step = between(before_last_->pose, last_->pose);
  // A broken clock does not tell the time between scans: one scan's step per scan, as in order.
  if (clock_.broken()) return step;
  const int64_t gap = last_->utime - before_last_->utime;
  const double f = gap > 0 && duration_us >= 0
                       ? std::min(kMaxExtrapolation, static_cast<double>(duration_us) / gap)
                       : 1.0;
  return scaled(step, f);
}

Pose2 HectorMapper::prior(int64_t utime) const {
  if (!last_) return config_.initial();
  return last_->pose * motion_over(utime - last_->utime);
}

bool HectorMapper::update_due(const Pose2& pose) const {
  if (!last_drawn_) return true;
  const Pose2 moved = between(*last_drawn_, pose);
  return moved.translation().norm() >= config_.hector.update_distance ||
         std::abs(wrap_angle(moved.theta)) >= config_.hector.update_angle;
}

void HectorMapper::draw(const DrawnScan& scan) {
  if (!pyramid_.draw(scan.pose, scan.sensor, scan.points)) {
    // Once: a pose gone astray refuses every scan after, and the count says how many.
    if (hector_counts_.draws_refused++ == 0) {
      spdlog::warn(
          "hector: a scan at ({:.1f}, {:.1f}) would grow the grid beyond {} cells: "
          "not drawn (later ones are counted in hector_draws_refused)",
          scan.pose.x, scan.pose.y, LogOddsGrid::kMaxCells);
    }
    return;
  }
  ++hector_counts_.map_updates;
  last_drawn_ = scan.pose;
  if (live_map_) {
    std::vector<Eigen::Vector2d> world;
    transform_points(scan.pose, scan.points, world);
    live_map_->integrate(scan.pose.transform(scan.sensor), world, true);
  } else {
    drawn_.push_back(scan);  // for render(); the live map already holds it
  }
}

ScanUpdate HectorMapper::judge(const LaserScan& scan, const Pose2& prior,
                               const GaussNewtonFit& fit) {
  ScanUpdate u;
  u.utime = scan.utime;
  u.prior = prior;
  u.pose = fit.pose;
  u.fit.quality = 1.0 - fit.residual_rms;
  u.fit.covered = fit.points;
  u.matched = fit.points >= kMinFitPoints && fit.residual_rms <= config_.hector.max_residual;
  u.covariance = fit_covariance(fit);
  if (clock_.broken()) ++counts_.clock_broken;
  poor_in_a_row_ = u.matched ? 0 : poor_in_a_row_ + 1;
  u.poor_in_a_row = poor_in_a_row_;
  u.status = u.matched                             ? TrackingStatus::kOk
             : poor_in_a_row_ < config_.lost_after ? TrackingStatus::kDegraded
                                                   : TrackingStatus::kLost;
  if (u.matched) {
    ++counts_.matched;
  } else {
    ++counts_.poor;
    if (u.status == TrackingStatus::kLost) ++counts_.lost;
  }
  return u;
}

ScanUpdate HectorMapper::on_scan(const LaserScan& scan) {
  DrawnScan drawn;
  drawn.sensor = scan.sensor_pose.translation();
  // Not deskewed: with no odometry the motion during the revolution would come from the last
  // poses, and deskewing with them feeds back (tried: the pose estimates then oscillate).
  drawn.points = scan_points(scan, Pose2(), config_);
  clock_.on_scan(scan.utime);
  const Pose2 start = prior(scan.utime);
  ScanUpdate u;
  if (pyramid_.empty()) {
    // The first scan starts the map where the config says the robot is.
    GaussNewtonFit first;
    first.pose = start;
    first.residual_rms = 0.0;
    first.points = static_cast<int>(drawn.points.size());
    u = judge(scan, start, first);
  } else {
    u = judge(scan, start, pyramid_.match(drawn.points, start));
  }
  drawn.pose = u.pose;
  if (config_.update_map && update_due(u.pose) && !drawn.points.empty()) {
    draw(drawn);
    u.map_updated = true;
  }
  before_last_ = last_;
  last_ = Stamped{scan.utime, u.pose};
  return u;
}

const ScanMap& HectorMapper::map() const {
  return live_map_ ? *live_map_ : empty_map_;
}

ScanMap HectorMapper::render() const {
  if (live_map_) return *live_map_;
  ScanMap map(drawn_map_config(config_));
  std::vector<Eigen::Vector2d> world;
  for (const auto& scan : drawn_) {
    transform_points(scan.pose, scan.points, world);
    map.integrate(scan.pose.transform(scan.sensor), world, true);
  }
  return map;
}

void HectorMapper::save(const std::string& dir, const Pose2& odom_from_driver) const {
  const Pose2 pose = last_ ? last_->pose : config_.initial();
  const Pose2 map_from_odom =
      (last_odometry_ ? pose * last_odometry_->inverse() : Pose2()) * odom_from_driver;
  if (live_map_) {
    save_map_folder(dir, *live_map_, map_from_odom);
  } else {
    save_map_folder(dir, render(), map_from_odom);
  }
}

size_t HectorMapper::memory_bytes() const {
  size_t bytes = pyramid_.memory_bytes();
  for (const auto& scan : drawn_) bytes += scan.points.capacity() * sizeof(Eigen::Vector2d);
  return bytes;
}

}  // namespace slamnav::mapper
