#include "slamnav/common/diff_drive.hpp"

#include <cmath>

namespace slamnav {

Pose2 drive_wheels(const Pose2& pose, double left, double right, double wheelbase) {
  const double dtheta = (right - left) / wheelbase;
  const double distance = (left + right) / 2.0;
  const double mid = pose.theta + dtheta / 2.0;
  return {pose.x + distance * std::cos(mid), pose.y + distance * std::sin(mid),
          wrap_angle(pose.theta + dtheta)};
}

}  // namespace slamnav
