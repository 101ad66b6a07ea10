#include "mapper.hpp"

#include "prefilter.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <spdlog/spdlog.h>

#include "slamnav/common/atomic_file.hpp"
#include "slamnav/common/time_units.hpp"

namespace slamnav::mapper {

const char* to_string(TrackingStatus status) {
  switch (status) {
    case TrackingStatus::kOk:
      return "ok";
    case TrackingStatus::kDegraded:
      return "degraded";
    case TrackingStatus::kLost:
      return "lost";
  }
  return "?";
}

std::map<std::string, long> to_map(const TrackingCounts& c) {
  return {{"scans_matched", c.matched},
          {"scans_recovered", c.recovered},
          {"scans_poor", c.poor},
          {"scans_lost", c.lost},
          {"odometry_refused", c.odometry_refused},
          {"scans_searched", c.searched},
          {"scans_clock_broken", c.clock_broken}};
}

std::string to_string(const std::map<std::string, long>& counts) {
  std::string out;
  for (const auto& [name, n] : counts)
    out += (out.empty() ? "" : " ") + name + "=" + std::to_string(n);
  return out;
}

std::string to_string(const TrackingCounts& c) {
  return to_string(to_map(c));
}

Mapper::Mapper(const MapperConfig& config) : Mapper(config, ScanMap(config.map), Pose2()) {}

Mapper::Mapper(const MapperConfig& config, ScanMap map, const Pose2& map_from_odom)
    : config_(config),
      map_(std::move(map)),
      matcher_(make_matcher(config.match)),
      odometry_(config.odometry_buffer),
      map_from_odom_(map_from_odom),
      frame_known_(map_.reference_size() > 0) {}

ScanMap Mapper::swap_map(ScanMap map) {
  std::swap(map, map_);
  return map;
}

void Mapper::on_odometry(int64_t utime, const Pose2& odometry_pose) {
  odometry_.push(utime, odometry_pose);
}

bool possible_odometry_step(const Pose2& step, int64_t dt_us, const MapperConfig& config,
                            bool clock_broken) {
  const double min_dt =
      clock_broken ? std::max(config.odometry_min_dt, kBrokenClockStepS) : config.odometry_min_dt;
  const double dt = std::max(to_seconds(dt_us), min_dt);
  const double distance = step.translation().norm();
  // A scan stamped a little before the last is jitter; one well before it, a clock that jumped.
  return to_seconds(dt_us) > -min_dt && std::isfinite(distance) && std::isfinite(step.theta) &&
         distance <= config.max_odometry_speed * dt &&
         std::abs(wrap_angle(step.theta)) <= config.max_odometry_turn_rate * dt;
}

SearchWindow prior_search_window(const PriorSearchConfig& c, const Pose2& motion) {
  const double d = motion.translation().norm();
  const double turn = std::abs(wrap_angle(motion.theta));
  SearchWindow w;
  w.xy = std::min(c.window_xy_max, c.window_xy + c.window_xy_per_m * d);
  w.theta = std::min(c.window_theta_max,
                     c.window_theta + c.window_theta_per_rad * turn + c.window_theta_per_m * d);
  w.step_xy = c.step_xy;
  w.step_theta = c.step_theta;
  w.points = c.points;
  return w;
}

Pose2 motion_during(const LaserScan& scan, const OdometryBuffer& odometry,
                    const MapperConfig& config) {
  if (scan.scan_duration <= 0.0f) return Pose2();
  const auto duration_us = to_microseconds(static_cast<double>(scan.scan_duration));
  // The motion over the same span before the scan's start (constant velocity): the odometry up
  // to the start is all a scan waits for (scan_hold.hpp), so what came after it on the wire
  // cannot change the result, and a log read in order has no more anyway.
  int64_t start_us = 0;
  // A damaged stamp or duration puts the start beyond any clock: nothing to deskew by.
  if (__builtin_sub_overflow(scan.utime, duration_us, &start_us)) return Pose2();
  const auto a = odometry.at(start_us);
  const auto b = odometry.at(scan.utime);
  if (!a || !b) return Pose2();
  const Pose2 motion = between(*a, *b);
  // The span is the scan's own duration, not a difference of stamps: no clock to doubt.
  return possible_odometry_step(motion, duration_us, config, false) ? motion : Pose2();
}

std::vector<Eigen::Vector2d> scan_points(const LaserScan& scan, const OdometryBuffer& odometry,
                                         const MapperConfig& config) {
  return scan_points(scan, config.deskew ? motion_during(scan, odometry, config) : Pose2(), config);
}

std::vector<Eigen::Vector2d> scan_points(const LaserScan& scan, const Pose2& motion,
                                         const MapperConfig& config) {
  std::vector<Eigen::Vector2d> points;
  points.reserve(scan.size());
  const auto n = scan.size();
  const bool moving = std::abs(motion.x) + std::abs(motion.y) + std::abs(motion.theta) > 1e-9;
  for (size_t i = 0; i < n; ++i) {
    const double r = scan.ranges[i];
    if (!std::isfinite(r) || !std::isfinite(scan.angles[i]) || r < config.range_min ||
        r > config.range_max)
      continue;
    if (scan.range_max > 0.0f && r >= scan.range_max) continue;  // "no return" readings
    const Eigen::Vector2d in_sensor{r * std::cos(scan.angles[i]), r * std::sin(scan.angles[i])};
    Eigen::Vector2d p = scan.sensor_pose.transform(in_sensor);
    // Samples come evenly in time over the revolution; the robot moved meanwhile.
    if (moving)
      p = interpolate(Pose2(), motion, static_cast<double>(i) / static_cast<double>(n))
              .transform(p);
    points.push_back(p);
  }
  return prefilter(points, config.prefilter);
}

std::vector<Eigen::Vector2d> Mapper::scan_points(const LaserScan& scan) const {
  return mapper::scan_points(scan, odometry_, config_);
}

std::optional<Pose2> Mapper::odometry_prior(const LaserScan& scan, const Pose2& odometry,
                                            const OdometryAnchor& from) const {
  const Pose2 step = between(from.odometry, odometry);
  const int64_t dt_us = scan.utime - from.utime;
  if (!possible_odometry_step(step, dt_us, config_, clock_.broken())) {
    spdlog::warn(
        "odometry step of {:.3f} m, {:.3f} rad in {:.3f} s is impossible "
        "(limits {} m/s, {} rad/s): matching from the last pose",
        step.translation().norm(), step.theta, to_seconds(dt_us), config_.max_odometry_speed,
        config_.max_odometry_turn_rate);
    return std::nullopt;
  }
  return from.pose * step;
}

std::optional<Mapper::OdometryAnchor> Mapper::prior_anchor(bool odometry_moved) const {
  if (!last_pose_ || !last_odometry_) return std::nullopt;
  if (!config_.stall_aware_prior)
    return OdometryAnchor{*last_pose_, *last_odometry_, last_scan_utime_};
  if (!anchor_ || !odometry_moved) return std::nullopt;
  return anchor_;
}

bool Mapper::moved_since_anchor(const Pose2& odometry) const {
  if (!anchor_) return true;
  const Pose2 step = between(anchor_->odometry, odometry);
  return !(step.translation().norm() < 1e-9 && std::abs(step.theta) < 1e-9);
}

ScanUpdate Mapper::on_scan(const LaserScan& scan) {
  clock_.on_scan(scan.utime);
  const std::optional<Pose2> odometry = odometry_.at(scan.utime);
  // A saved map knows where the odometry frame lies in it; before the first odometry a scan has
  // no prior there (matched from the map's origin it went wrong, and the odometry frame was
  // then moved to that wrong pose: a mapper restarted mid-run was lost for good).
  if (frame_known_ && !odometry && !last_pose_) return waiting_for_odometry(scan);
  // Scans came before any odometry (a base that started late): the odometry frame starts
  // where the robot was then, not at the map's origin.
  if (odometry && last_pose_ && !last_odometry_) map_from_odom_ = *last_pose_ * odometry->inverse();
  Pose2 prior;
  Pose2 motion;        // how far the prior may be off: the odometry step, or the last one
  bool stood = false;  // the odometry stands: a turning robot probably still turns
  bool refused = false;
  const bool odometry_moved = odometry && moved_since_anchor(*odometry);
  const auto anchor = odometry ? prior_anchor(odometry_moved) : std::nullopt;
  if (anchor) {
    const auto from_odometry = odometry_prior(scan, *odometry, *anchor);
    refused = !from_odometry;
    prior = from_odometry ? *from_odometry : *last_pose_;
    if (from_odometry) motion = between(anchor->odometry, *odometry);
  } else if (odometry && last_pose_ && last_odometry_) {
    prior = *last_pose_;  // stalled odometry says nothing of the motion since the last scan
    motion = last_step_;
    stood = true;
  } else if (odometry) {
    // A new map with an initial pose: put the odometry frame where that pose says.
    if (map_.reference_size() == 0 && !config_.initial_pose.empty())
      map_from_odom_ = config_.initial() * odometry->inverse();
    prior = map_from_odom_ * *odometry;
  } else if (last_pose_) {
    prior = *last_pose_;
  } else if (map_.reference_size() == 0) {
    prior = config_.initial();
  }
  const auto points = scan_points(scan);
  const PriorGuess guess{stood ? prior * last_step_ : prior, motion, stood};
  ScanUpdate update = localise(points, prior, guess, refused);
  judge(update);
  update.utime = scan.utime;
  update.odometry_refused = refused;
  update.odometry_stood = stood;
  if (config_.update_map &&
      (update.matched || map_.reference_size() < static_cast<size_t>(config_.match.min_points))) {
    const Eigen::Vector2d origin = update.pose.transform(scan.sensor_pose.translation());
    std::vector<Eigen::Vector2d> world;
    transform_points(update.pose, points, world);
    map_.integrate(origin, world, true);
    update.map_updated = true;
  }
  if (last_pose_) last_step_ = between(*last_pose_, update.pose);
  last_pose_ = update.pose;
  last_scan_utime_ = scan.utime;
  if (odometry_moved) anchor_ = OdometryAnchor{update.pose, *odometry, scan.utime};
  if (odometry) {
    last_odometry_ = *odometry;
    map_from_odom_ = update.pose * odometry->inverse();
  }
  count(update);
  return update;
}

void Mapper::count(const ScanUpdate& update) {
  if (clock_.broken()) ++counts_.clock_broken;
  if (update.odometry_refused) ++counts_.odometry_refused;
  if (update.searched) ++counts_.searched;
  if (update.recovered) {
    ++counts_.recovered;
  } else if (update.matched) {
    ++counts_.matched;
  } else {
    ++counts_.poor;
    if (update.status == TrackingStatus::kLost) ++counts_.lost;
  }
}

bool Mapper::good_match(const MatchResult& m, const Pose2& from) const {
  const double jump = (m.pose.translation() - from.translation()).norm();
  return m.fit.covered >= config_.match.min_points && m.fit.quality >= config_.match.min_quality &&
         m.fit.overlap >= config_.match.min_overlap && jump <= config_.match.max_correction;
}

bool Mapper::replaced_by_search(const std::vector<Eigen::Vector2d>& points, const PriorGuess& guess,
                                bool prior_good, MatchResult& m) {
  // The search's match replaces the prior's only with an overlap larger by more than min_gain
  // (one rule, ties kept). A standing odometry is as likely a stall as a stop: there the prior's
  // match has no head start, and any larger overlap wins.
  const double min_gain = guess.stood ? 0.0 : config_.search.min_gain;
  // A match from the search could not gain enough over this one.
  if (prior_good && m.fit.overlap + min_gain >= 1.0) return false;
  const SearchWindow window = prior_search_window(config_.search, guess.motion);
  const Pose2 start = correlative_search(map_, points, guess.centre, window);
  const Pose2 off = between(m.pose, start);
  // Within a step of the prior's match: ICP from there ends in the same basin.
  if (off.translation().norm() <= window.step_xy && std::abs(off.theta) <= window.step_theta)
    return false;
  MatchResult again = matcher_->match(map_, points, start);
  spdlog::trace("prior search: overlap {:.3f} from the prior, {:.3f} from {:.3f} m, {:.3f} rad off",
                m.fit.overlap, again.fit.overlap,
                (again.pose.translation() - m.pose.translation()).norm(),
                wrap_angle(again.pose.theta - m.pose.theta));
  if (!good_match(again, guess.centre) || again.fit.overlap < config_.search.min_overlap)
    return false;
  if (prior_good && again.fit.overlap <= m.fit.overlap + min_gain) return false;
  m = again;
  return true;
}

ScanUpdate Mapper::localise(const std::vector<Eigen::Vector2d>& points, const Pose2& prior,
                            const PriorGuess& guess, bool widen) {
  ScanUpdate u;
  u.prior = prior;
  u.pose = prior;
  if (map_.reference_size() < static_cast<size_t>(config_.match.min_points)) {
    u.matched = true;  // nothing to match against yet: the first scan starts the map
    u.fit.quality = 1.0;
    return u;
  }
  map_.refresh_normals();
  // Without a prior from odometry the robot may be anywhere near its last pose: look wide first.
  const bool wide_first = widen && config_.recovery.enabled;
  MatchResult m;
  bool ok = false;
  if (!wide_first) {
    m = matcher_->match(map_, points, prior);
    ok = good_match(m, prior);
    if (config_.search.enabled && replaced_by_search(points, guess, ok, m)) {
      ok = true;
      u.searched = true;
    }
  }
  if (!ok && config_.recovery.enabled) {  // a poor match: before counting it, look wider
    const Pose2 start = correlative_search(map_, points, prior, recovery_window(config_.recovery));
    MatchResult again = matcher_->match(map_, points, start);
    ok = good_match(again, start) && again.fit.overlap >= config_.recovery.min_overlap;
    if (ok || wide_first) m = again;
    u.recovered = ok;
  }
  u.fit = m.fit;
  spdlog::trace("match quality {:.3f} overlap {:.3f} covered {}", m.fit.quality, m.fit.overlap,
                m.fit.covered);
  u.covariance = m.covariance;
  if (ok) {
    u.pose = m.pose;
    u.matched = true;
  } else {
    spdlog::debug("poor match: quality {:.2f} of {} covered points, jump {:.3f} m", m.fit.quality,
                  m.fit.covered, (m.pose.translation() - prior.translation()).norm());
  }
  return u;
}

ScanUpdate Mapper::waiting_for_odometry(const LaserScan& scan) const {
  ScanUpdate u;
  u.utime = scan.utime;
  u.pose = map_from_odom_;  // where the odometry frame starts: no better guess before odometry
  u.status = TrackingStatus::kDegraded;
  u.unplaced = true;
  return u;
}

void Mapper::judge(ScanUpdate& u) {
  // A poor match: the prior stands and the scan adds nothing to the map.
  poor_in_a_row_ = u.matched ? 0 : poor_in_a_row_ + 1;
  u.poor_in_a_row = poor_in_a_row_;
  u.status = poor_in_a_row_ == 0                    ? TrackingStatus::kOk
             : poor_in_a_row_ >= config_.lost_after ? TrackingStatus::kLost
                                                    : TrackingStatus::kDegraded;
}

void save_map_folder(const std::string& dir, const ScanMap& map, const Pose2& map_from_odom) {
  std::filesystem::create_directories(dir);
  map.save_raw(dir + "/map.cells", map_from_odom);
  // A copy to read: map.cells holds the map_from_odom that is loaded.
  write_text_atomically(dir + "/map_from_odom.txt", std::to_string(map_from_odom.x) + " " +
                                                        std::to_string(map_from_odom.y) + " " +
                                                        std::to_string(map_from_odom.theta) + "\n");
  save_map(map.visual_map(), dir + "/visual");
  save_map(map.pathing_map(), dir + "/pathing");
}

void Mapper::save(const std::string& dir, const Pose2& odom_from_driver) const {
  save_map_folder(dir, map_, map_from_odom_ * odom_from_driver);
}

bool Mapper::has_saved_map(const std::string& dir) {
  const std::string cells = dir + "/map.cells";
  return std::filesystem::exists(cells) &&
         (ScanMap::raw_version(cells) == 2 || std::filesystem::exists(dir + "/map_from_odom.txt"));
}

void Mapper::check_map_folder(const std::string& dir) {
  namespace fs = std::filesystem;
  if (!fs::exists(dir)) return;
  if (!fs::is_directory(dir))
    throw std::invalid_argument("map folder " + dir + " is a file, not a folder");
  const bool cells = fs::exists(dir + "/map.cells");
  const bool pose = fs::exists(dir + "/map_from_odom.txt");
  if (cells == pose || (cells && ScanMap::raw_version(dir + "/map.cells") == 2)) return;
  throw std::invalid_argument(
      "map folder " + dir + " holds " +
      (cells ? "map.cells but no map_from_odom.txt" : "map_from_odom.txt but no map.cells") +
      ": half a save; restore the missing file or move the folder away "
      "(nothing was changed)");
}

SavedMap load_map_folder(const std::string& dir, const MapConfig& config) {
  std::optional<Pose2> held;
  ScanMap map = ScanMap::load_raw(dir + "/map.cells", config, &held);
  if (held) return {std::move(map), *held};
  const std::string pose_file = dir + "/map_from_odom.txt";  // a version 1 save
  std::ifstream in(pose_file);
  Pose2 map_from_odom;
  if (!(in >> map_from_odom.x >> map_from_odom.y >> map_from_odom.theta)) {
    throw std::runtime_error(pose_file + ": expected three numbers: x y theta");
  }
  return {std::move(map), map_from_odom};
}

Mapper Mapper::load(const std::string& dir, const MapperConfig& config) {
  SavedMap saved = load_map_folder(dir, config.map);
  return Mapper(config, std::move(saved.map), saved.map_from_odom);
}

}  // namespace slamnav::mapper
