#pragma once
// A depth camera's frame as the algorithms take it (depth_image_t's fields, docs/channels.md):
// z-depth in millimetres, rows from the top, 0 = no return; pinhole intrinsics in pixels; the
// camera's pose on the robot (x forward, y left, z up from the floor; pitch positive down).
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

namespace slamnav {

struct DepthImage {
  int64_t utime = 0;
  std::string camera;
  int width = 0, height = 0;
  double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;
  double mount_x = 0.0, mount_y = 0.0, mount_z = 0.0, mount_yaw = 0.0, mount_pitch = 0.0;
  std::vector<int16_t> depth_mm;  // width * height
  int16_t at(int u, int v) const { return depth_mm[static_cast<size_t>(v) * width + u]; }
};

// Why a frame cannot be used ("" when it can): sizes that disagree with its depths or exceed
// 4096 x 4096, focal lengths under a pixel, a principal point off the image, a mount not
// finite or more than 10 m from the robot. Outside bytes: checked before any pixel is read.
std::string depth_frame_problem(const DepthImage& frame);

// The camera's optical frame (x right, y down, z forward) in the robot's frame (x forward,
// y left, z up from the floor): its mount, yaw and pitch.
Eigen::Isometry3d optical_to_robot(const DepthImage& frame);

// Pixel (u, v) at z-depth `depth` (m) as a point in the robot's frame: the pinhole model and
// optical_to_robot.
Eigen::Vector3d depth_point(const DepthImage& frame, int u, int v, double depth);

}  // namespace slamnav
