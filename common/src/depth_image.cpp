#include "slamnav/common/depth_image.hpp"

#include <spdlog/fmt/fmt.h>

#include <cmath>

namespace slamnav {

std::string depth_frame_problem(const DepthImage& f) {
  const auto pixels = static_cast<long long>(f.depth_mm.size());
  constexpr int kMaxSide = 4096;
  if (f.width <= 0 || f.height <= 0 || f.width > kMaxSide || f.height > kMaxSide)
    return fmt::format("{} x {} pixels (1 to {} each way)", f.width, f.height, kMaxSide);
  if (pixels != static_cast<long long>(f.width) * f.height)
    return fmt::format("{} depths for {} x {} pixels", pixels, f.width, f.height);
  const double finite[] = {f.fx,      f.fy,      f.cx,        f.cy,         f.mount_x,
                           f.mount_y, f.mount_z, f.mount_yaw, f.mount_pitch};
  for (const double x : finite)
    if (!std::isfinite(x)) return "an intrinsic or the mount is not a finite number";
  if (f.fx < 1.0 || f.fy < 1.0)
    return fmt::format("focal lengths {} and {} pixels (at least 1)", f.fx, f.fy);
  if (f.cx < 0.0 || f.cx > f.width || f.cy < 0.0 || f.cy > f.height)
    return fmt::format("principal point ({}, {}) off the image", f.cx, f.cy);
  if (std::abs(f.mount_x) > 10.0 || std::abs(f.mount_y) > 10.0 || std::abs(f.mount_z) > 10.0)
    return fmt::format("mounted at ({}, {}, {}) m, more than 10 m from the robot", f.mount_x,
                       f.mount_y, f.mount_z);
  return "";
}

Eigen::Isometry3d optical_to_robot(const DepthImage& f) {
  // Optical (right, down, forward) -> camera axes (forward, left, up); then pitched down (a
  // turn about the camera's left axis by +pitch tips forward towards -z) and yawed.
  Eigen::Matrix3d axes;
  axes << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = (Eigen::AngleAxisd(f.mount_yaw, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(f.mount_pitch, Eigen::Vector3d::UnitY()))
                   .toRotationMatrix() *
               axes;
  t.translation() = Eigen::Vector3d(f.mount_x, f.mount_y, f.mount_z);
  return t;
}

Eigen::Vector3d depth_point(const DepthImage& f, int u, int v, double depth) {
  const Eigen::Vector3d optical((u - f.cx) / f.fx * depth, (v - f.cy) / f.fy * depth, depth);
  return optical_to_robot(f) * optical;
}

}  // namespace slamnav
