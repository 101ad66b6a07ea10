#pragma once
// A point against a line segment, one rule for the simulator's clearance, the planner's path
// checks and the controller's reference.
#include <Eigen/Core>

namespace slamnav {

// Where the foot of `p` on the line through `a` and `b` lies, as a fraction of a -> b: 0 at a,
// 1 at b, outside [0, 1] beyond them; 0 for a segment of no length.
inline double segment_fraction(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                               const Eigen::Vector2d& p) {
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  return length2 > 1e-18 ? (p - a).dot(ab) / length2 : 0.0;
}

}  // namespace slamnav
