#include "depth_camera.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace slamnav::sim {

namespace {

constexpr double kPoleHeight = 1.2;    // m: an office chair's back, a lamp
constexpr double kPersonHeight = 1.8;  // m
constexpr double kNone = std::numeric_limits<double>::infinity();

struct Ray {
  Eigen::Vector3d origin;
  Eigen::Vector3d dir;  // scaled so that its optical-axis component is 1: t is the z-depth
};

// The ray parameter where the ray meets a vertical surface at horizontal distance `s` along
// its floor projection, if the hit lies between the floor and `top`.
double vertical_hit(const Ray& ray, double s, double horizontal, double top) {
  const double t = s / horizontal;
  const double z = ray.origin.z() + t * ray.dir.z();
  return z >= 0.0 && z <= top ? t : kNone;
}

double segment_hit(const Ray& ray, const Segment& seg, double horizontal) {
  const auto s = ray_segment(ray.origin.head<2>(), ray.dir.head<2>() / horizontal, seg);
  return s ? vertical_hit(ray, *s, horizontal, World::kWallHeight) : kNone;
}

double circle_hit(const Ray& ray, const Circle& c, double horizontal, double top) {
  const auto s = ray_circle(ray.origin.head<2>(), ray.dir.head<2>() / horizontal, c);
  return s ? vertical_hit(ray, *s, horizontal, top) : kNone;
}

// The slab test: where the ray enters the box.
double solid_hit(const Ray& ray, const Solid& box) {
  double enter = 0.0, leave = kNone;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(ray.dir[i]) < 1e-12) {
      if (ray.origin[i] < box.min[i] || ray.origin[i] > box.max[i]) return kNone;
      continue;
    }
    double t0 = (box.min[i] - ray.origin[i]) / ray.dir[i];
    double t1 = (box.max[i] - ray.origin[i]) / ray.dir[i];
    if (t0 > t1) std::swap(t0, t1);
    enter = std::max(enter, t0);
    leave = std::min(leave, t1);
  }
  return enter <= leave && enter > 1e-9 ? enter : kNone;
}

}  // namespace

DepthCamera::DepthCamera(const DepthCameraConfig& config, int seed)
    : config_(config),
      focal_(0.5 * config.width / std::tan(0.5 * config.hfov)),
      rng_(static_cast<uint32_t>(seed) * 2654435761u + 29u),
      period_us_(std::llround(1e6 / config.rate)) {}

DepthImage DepthCamera::empty_frame() const {
  DepthImage f;
  f.camera = "sim_depth";
  f.width = config_.width;
  f.height = config_.height;
  f.fx = f.fy = focal_;
  f.cx = 0.5 * (config_.width - 1);  // pixel centres at whole coordinates (OpenCV's)
  f.cy = 0.5 * (config_.height - 1);
  f.mount_x = config_.mount_x;
  f.mount_z = config_.mount_z;
  f.mount_pitch = config_.mount_pitch;
  f.depth_mm.assign(static_cast<size_t>(f.width) * f.height, 0);
  return f;
}

double DepthCamera::pixel_depth(const World& world, const Pose2& pose, const Circle* person, int u,
                                int v) const {
  // Optical frame (x right, y down, z forward) -> the camera's body axes (x forward, y left,
  // z up), pitched down, then turned with the robot.
  const double right = (u - 0.5 * (config_.width - 1)) / focal_;
  const double down = (v - 0.5 * (config_.height - 1)) / focal_;
  const double p = config_.mount_pitch;
  const double forward = std::cos(p) - down * std::sin(p);
  const double up = -std::sin(p) - down * std::cos(p);
  const double left = -right;
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  Ray ray;
  ray.origin = {pose.x + c * config_.mount_x, pose.y + s * config_.mount_x, config_.mount_z};
  ray.dir = {c * forward - s * left, s * forward + c * left, up};
  const double horizontal = ray.dir.head<2>().norm();
  double best = ray.dir.z() < 0.0 ? -ray.origin.z() / ray.dir.z() : kNone;  // the floor
  if (horizontal > 1e-9) {
    for (const auto& seg : world.segments)
      if (!seg.solid_side) best = std::min(best, segment_hit(ray, seg, horizontal));
    for (const auto& circle : world.circles)
      best = std::min(best, circle_hit(ray, circle, horizontal, kPoleHeight));
    if (person) best = std::min(best, circle_hit(ray, *person, horizontal, kPersonHeight));
  }
  for (const auto& box : world.solids) best = std::min(best, solid_hit(ray, box));
  return best >= config_.range_min && best <= config_.range_max ? best : 0.0;
}

DepthImage DepthCamera::render(const World& world, const Pose2& pose, const Circle* person) const {
  DepthImage f = empty_frame();
  for (int v = 0; v < f.height; ++v)
    for (int u = 0; u < f.width; ++u)
      f.depth_mm[static_cast<size_t>(v) * f.width + u] =
          static_cast<int16_t>(std::lround(1000.0 * pixel_depth(world, pose, person, u, v)));
  return f;
}

bool DepthCamera::sample(int64_t utime, const World& world, const Pose2& pose, const Circle* person,
                         DepthImage& out) {
  if (utime < next_us_) return false;
  next_us_ = (next_us_ == 0 ? utime : next_us_) + period_us_;
  out = empty_frame();
  out.utime = utime;
  for (int v = 0; v < out.height; ++v) {
    for (int u = 0; u < out.width; ++u) {
      const double z = pixel_depth(world, pose, person, u, v);
      if (z <= 0.0) continue;
      const double noisy = z + config_.noise * z * z * gauss_(rng_);
      out.depth_mm[static_cast<size_t>(v) * out.width + u] =
          static_cast<int16_t>(std::clamp(std::lround(1000.0 * noisy), 1L, 32767L));
    }
  }
  return true;
}

}  // namespace slamnav::sim
