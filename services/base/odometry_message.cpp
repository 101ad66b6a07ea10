#include "odometry_message.hpp"

namespace slamnav::base {

wheel_odometry_t to_message(const OdometryState& s) {
  wheel_odometry_t m{};
  m.utime = s.utime;
  m.left_distance = s.left_distance;
  m.right_distance = s.right_distance;
  m.left_velocity = s.left_velocity;
  m.right_velocity = s.right_velocity;
  m.x = s.pose.x;
  m.y = s.pose.y;
  m.theta = s.pose.theta;
  m.v = s.v;
  m.omega = s.omega;
  return m;
}

}  // namespace slamnav::base
