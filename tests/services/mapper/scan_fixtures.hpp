#pragma once
// Scans of the simulator's analytic worlds, exact or with noise, for the mapper's tests.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "sim/ideal_scan.hpp"
#include "sim/world.hpp"
#include "slamnav/common/laser_scan.hpp"

namespace slamnav::testing {

inline LaserScan scan_of(const sim::World& world, const Pose2& pose, int samples = 650,
                         double noise = 0.0, unsigned seed = 1,
                         const sim::Circle* extra = nullptr) {
  std::mt19937 rng(seed);
  return sim::ideal_scan(world, pose, samples, noise, rng, extra);
}

// A 4 x 3 m room with a pillar: corners and walls in every direction.
inline sim::World test_room() {
  sim::World w;
  w.name = "test_room";
  w.wall(-2.0, -1.5, 2.0, -1.5);
  w.wall(2.0, -1.5, 2.0, 1.5);
  w.wall(2.0, 1.5, -2.0, 1.5);
  w.wall(-2.0, 1.5, -2.0, -1.5);
  w.box(0.8, 0.4, 1.1, 0.7);
  w.box(-1.4, -1.0, -1.0, -0.8);
  return w;
}

// A 40 x 2 m corridor with nothing on its walls: along it only its end walls tell where a scan
// is, and only the west one is within the LIDAR's 25 m from the west half.
inline sim::World bare_corridor() {
  sim::World w;
  w.name = "bare_corridor";
  w.wall(-20.0, -1.0, 20.0, -1.0);
  w.wall(20.0, -1.0, 20.0, 1.0);
  w.wall(20.0, 1.0, -20.0, 1.0);
  w.wall(-20.0, 1.0, -20.0, -1.0);
  return w;
}

// A hall of 24 x 16 m with a few pillars: far walls, as in the carmen logs' halls.
inline sim::World hall() {
  sim::World w;
  w.name = "hall";
  w.wall(-12.0, -8.0, 12.0, -8.0);
  w.wall(12.0, -8.0, 12.0, 8.0);
  w.wall(12.0, 8.0, -12.0, 8.0);
  w.wall(-12.0, 8.0, -12.0, -8.0);
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{
           {-6.0, 3.0}, {-1.0, -4.0}, {3.0, 2.5}, {7.0, -3.0}, {8.5, 5.0}, {-8.0, -5.5}})
    w.box(x, y, x + 0.5, y + 0.5);
  return w;
}

// A 2 m wide corridor round a block (16 x 8 m by default: a 56 m centre line), with boxes along
// the walls so that no stretch is a featureless corridor.
inline sim::World ring_world(double half_x = 10.0, double half_y = 6.0) {
  sim::World w;
  w.name = "ring";
  const double x = half_x, y = half_y;
  w.wall(-x, -y, x, -y);
  w.wall(x, -y, x, y);
  w.wall(x, y, -x, y);
  w.wall(-x, y, -x, -y);
  w.box(-x + 2, -y + 2, x - 2, y - 2);
  for (double bx = -x + 3.0; bx <= x - 3.0; bx += 3.5) {
    w.box(bx, -y, bx + 0.4, -y + 0.3);
    w.box(bx + 1.0, y - 0.3, bx + 1.3, y);
  }
  for (double by = -y + 3.0; by <= y - 3.0; by += 3.0) {
    w.box(-x, by, -x + 0.3, by + 0.5);
    w.box(x - 0.3, by + 1.0, x, by + 1.4);
  }
  return w;
}

// Counter-clockwise round the centre line of ring_world(half_x, half_y), 0.25 m per scan,
// turning on the spot at the corners by 15 degrees per scan, a little more than once round.
inline std::vector<Pose2> ring_path(double half_x = 10.0, double half_y = 6.0) {
  std::vector<Pose2> path;
  const double x = half_x - 1.0, y = half_y - 1.0;
  const std::vector<Eigen::Vector2d> corners = {{-x, -y}, {x, -y},  {x, y},
                                                {-x, y},  {-x, -y}, {x, -y}};
  for (size_t c = 0; c + 1 < corners.size(); ++c) {
    const Eigen::Vector2d a = corners[c], b = corners[c + 1];
    const double heading = std::atan2(b.y() - a.y(), b.x() - a.x());
    for (int k = 1; c > 0 && k < 6; ++k)
      path.emplace_back(a.x(), a.y(), heading - M_PI / 2 + k * M_PI / 12);
    const int steps = static_cast<int>((b - a).norm() / 0.25);
    for (int i = 0; i < steps; ++i) {
      const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / steps);
      path.emplace_back(p.x(), p.y(), heading);
    }
  }
  return path;
}

// Wheel odometry whose heading gains `bias` rad per metre driven; it stands still from scan
// `stall_from` for `stall_scans` scans and then catches up in one step.
inline std::vector<Pose2> odometry_of(const std::vector<Pose2>& truth, double bias,
                                      int stall_from = -1, int stall_scans = 0) {
  std::vector<Pose2> odometry = {truth.front()};
  for (size_t i = 1; i < truth.size(); ++i) {
    Pose2 step = between(truth[i - 1], truth[i]);
    step.theta += bias * step.translation().norm();
    odometry.push_back(odometry.back() * step);
  }
  std::vector<Pose2> reported = odometry;
  for (int k = 0; k < stall_scans; ++k)
    reported[static_cast<size_t>(stall_from + k)] = odometry[static_cast<size_t>(stall_from - 1)];
  return reported;
}

// The largest position error of `estimate` with its first pose put on the truth's.
inline double worst_error(const std::vector<Pose2>& estimate, const std::vector<Pose2>& truth) {
  double worst = 0.0;
  const Pose2 align = truth.front() * estimate.front().inverse();
  for (size_t i = 0; i < truth.size(); ++i)
    worst = std::max(worst, ((align * estimate[i]).translation() - truth[i].translation()).norm());
  return worst;
}

// Feeds a mapper scans [from, to) of the path through `world` (360 samples, 1 cm noise), one
// every 0.2 s, each after its odometry; returns the poses it gave.
template <class M>
std::vector<Pose2> drive(M& mapper, const sim::World& world, const std::vector<Pose2>& truth,
                         const std::vector<Pose2>& odometry, size_t from = 0,
                         size_t to = SIZE_MAX) {
  std::vector<Pose2> poses;
  for (size_t i = from; i < std::min(to, truth.size()); ++i) {
    const int64_t t = static_cast<int64_t>(i) * 200'000;
    mapper.on_odometry(t, odometry[i]);
    LaserScan scan = scan_of(world, truth[i], 360, 0.01, static_cast<unsigned>(i));
    scan.utime = t;
    poses.push_back(mapper.on_scan(scan).pose);
  }
  return poses;
}

}  // namespace slamnav::testing
