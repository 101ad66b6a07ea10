#include "depth_layer.hpp"

#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <cmath>

namespace slamnav::mapper {

namespace {

constexpr int64_t kKeyOffset = 1 << 30;  // cells of either sign in one key
constexpr double kThickness = 0.10;      // m, the least depth of what is seen

}  // namespace

DepthLayer::DepthLayer(const DepthLayerConfig& config, double resolution)
    : config_(config), resolution_(resolution) {}

int64_t DepthLayer::key(const Eigen::Vector2d& p) const {
  const auto col = static_cast<int64_t>(std::floor(p.x() / resolution_)) + kKeyOffset;
  const auto row = static_cast<int64_t>(std::floor(p.y() / resolution_)) + kKeyOffset;
  return row * (2 * kKeyOffset) + col;
}

Eigen::Vector2d DepthLayer::centre(int64_t k) const {
  const int64_t col = k % (2 * kKeyOffset) - kKeyOffset;
  const int64_t row = k / (2 * kKeyOffset) - kKeyOffset;
  return {(static_cast<double>(col) + 0.5) * resolution_,
          (static_cast<double>(row) + 0.5) * resolution_};
}

void DepthLayer::passed_through_obstacles(const Eigen::Vector3d& camera, const Eigen::Vector3d& end,
                                          std::unordered_set<int64_t>& through) const {
  const Eigen::Vector3d step = end - camera;
  const double length = step.head<2>().norm();
  const int steps = static_cast<int>(std::ceil(2.0 * length / resolution_));
  for (int i = 1; i < steps; ++i) {  // the end's own cell is the point's
    const Eigen::Vector3d p = camera + step * (static_cast<double>(i) / steps);
    const int64_t k = key(p.head<2>());
    const auto it = evidence_.find(k);
    if (it == evidence_.end()) continue;
    // Seen only as a surface (a box's top from above) it is taken to be kThickness deep; a ray
    // grazing its edge clears nothing.
    const double margin = 0.5 * resolution_;
    const double bottom = std::min(it->second.bottom, it->second.top - kThickness);
    if (p.z() > bottom + margin && p.z() < it->second.top - margin) through.insert(k);
  }
}

void DepthLayer::add(const DepthImage& frame, const Pose2& pose) {
  std::unordered_map<int64_t, std::pair<double, double>> obstacle;  // cell -> lowest, highest
  std::unordered_set<int64_t> seen_through;
  const Eigen::Vector2d lens = pose.transform(Eigen::Vector2d(frame.mount_x, frame.mount_y));
  const Eigen::Vector3d camera(lens.x(), lens.y(), frame.mount_z);
  for (int v = config_.stride / 2; v < frame.height; v += config_.stride) {
    for (int u = config_.stride / 2; u < frame.width; u += config_.stride) {
      const int16_t mm = frame.depth_mm[static_cast<size_t>(v) * frame.width + u];
      if (mm <= 0 || mm > config_.max_range * 1000.0) continue;
      const Eigen::Vector3d body = depth_point(frame, u, v, mm / 1000.0);
      const Eigen::Vector2d at = pose.transform(Eigen::Vector2d(body.x(), body.y()));
      const int64_t k = key(at);
      passed_through_obstacles(camera, {at.x(), at.y(), body.z()}, seen_through);
      if (body.z() < config_.min_height) {
        seen_through.insert(k);  // its floor, seen
      } else if (body.z() <= config_.max_height) {
        auto [it, fresh] = obstacle.emplace(k, std::make_pair(body.z(), body.z()));
        if (!fresh) {
          it->second.first = std::min(it->second.first, body.z());
          it->second.second = std::max(it->second.second, body.z());
        }
      }
    }
  }
  const int most = config_.hits + 1;
  for (const auto& [k, heights] : obstacle) {
    auto [it, fresh] = evidence_.emplace(k, Evidence{0, heights.first, heights.second});
    Evidence& e = it->second;
    e.frames = std::min(e.frames + 1, most);
    e.bottom = std::min(e.bottom, heights.first);
    e.top = std::max(e.top, heights.second);
  }
  for (const int64_t k : seen_through) {
    if (obstacle.count(k)) continue;
    const auto it = evidence_.find(k);
    if (it != evidence_.end() && --it->second.frames <= 0) evidence_.erase(it);
  }
}

std::vector<Eigen::Vector2d> DepthLayer::obstacles() const {
  std::vector<Eigen::Vector2d> out;
  for (const auto& [k, e] : evidence_)
    if (e.frames >= config_.hits) out.push_back(centre(k));
  return out;
}

size_t DepthLayer::blocking_cells() const {
  return static_cast<size_t>(std::count_if(evidence_.begin(), evidence_.end(), [&](const auto& kv) {
    return kv.second.frames >= config_.hits;
  }));
}

void DepthLayer::block(OccupancyMap& pathing, double robot_radius) const {
  const GridGeometry& g = pathing.geometry();
  const int reach = static_cast<int>(std::floor(robot_radius / g.resolution() + 1e-6));
  for (const Eigen::Vector2d& p : obstacles()) {
    const Cell c = g.world_to_cell(p);
    fill_disc(pathing, c, reach, kCellOccupied);
  }
}

DepthObstacles::DepthObstacles(const DepthLayerConfig& config, double resolution)
    : layer_(config, resolution) {}

void DepthObstacles::on_odometry(int64_t utime, const Pose2& odometry_pose) {
  odometry_.push(utime, odometry_pose);
}

void DepthObstacles::on_frame(DepthImage frame) {
  if (waiting_.size() >= kMaxWaiting) {
    waiting_.pop_front();
    ++dropped_;
  }
  waiting_.push_back(std::move(frame));
}

std::optional<Pose2> DepthObstacles::pose_at(int64_t utime, int64_t scan_utime,
                                             const Pose2& scan_pose) const {
  const auto at_frame = odometry_.at(utime);
  const auto at_scan = odometry_.at(scan_utime);
  if (at_frame && at_scan) return scan_pose * between(*at_scan, *at_frame);
  if (std::llabs(utime - scan_utime) <= kNearScanUs) return scan_pose;
  return std::nullopt;
}

void DepthObstacles::on_pose(int64_t utime, const Pose2& map_pose) {
  while (!waiting_.empty() && waiting_.front().utime <= utime) {
    const DepthImage& f = waiting_.front();
    if (const auto pose = pose_at(f.utime, utime, map_pose)) {
      layer_.add(f, *pose);
      ++used_;
    } else {
      ++dropped_;
    }
    waiting_.pop_front();
  }
}

}  // namespace slamnav::mapper
