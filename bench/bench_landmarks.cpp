// Landmark SLAM costs: corner extraction per 650-sample scan of the simulated office, and each
// filter's time per landmark observation (50 particles for FastSLAM) on a simulated loop among
// 16 landmarks.
#include <algorithm>
#include <cstdio>
#include <random>

#include "bench_support.hpp"
#include "landmarks/corner_extractor.hpp"
#include "landmarks/landmark_slam.hpp"
#include "sim/ideal_scan.hpp"
#include "sim/world.hpp"
#include "slamnav/common/process_stats.hpp"

namespace {

using namespace slamnav;
using namespace slamnav::landmarks;
using slamnav::bench::median;

void corner_extraction() {
  const auto world = sim::office_world();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> x(1.0, 29.0), y(1.0, 29.0), th(-M_PI, M_PI);
  const CornerExtractor extractor{ExtractionConfig{}};
  std::vector<double> ms;
  size_t corners = 0;
  while (ms.size() < 300) {
    const Pose2 pose(x(rng), y(rng), th(rng));
    if (world.clearance(pose.translation()) < 0.3) continue;
    const LaserScan scan = sim::ideal_scan(world, pose, 650, 0.008, rng);
    const int64_t t0 = monotonic_us();
    const auto e = extractor.extract(scan);
    ms.push_back(static_cast<double>(monotonic_us() - t0) / 1e3);
    corners += e.corners.size();
  }
  std::printf("corner extraction: %zu scans, %.1f corners per scan, median %.4f ms\n", ms.size(),
              static_cast<double>(corners) / static_cast<double>(ms.size()), median(ms));
  bench::report_figure("landmarks.corner_extract_ms", median(ms), "ms");
}

void filter(const std::string& method, int particles) {
  FilterConfig c;
  c.method = method;
  c.particles = particles;
  auto slam = make_landmark_slam(c);
  std::vector<Eigen::Vector2d> marks;
  for (int i = 0; i < 16; ++i)
    marks.push_back({5.0 * std::cos(i * M_PI / 8), 5.0 * std::sin(i * M_PI / 8)});
  std::mt19937 rng(5);
  std::normal_distribution<double> g(0.0, 1.0);
  Pose2 truth(0.0, -3.5, 0.0), odometry;
  slam->on_odometry(odometry);
  double seconds = 0.0;
  size_t observations = 0;
  for (int i = 0; i < 2000; ++i) {
    const Pose2 step(0.02, 0.0, 2.0 * M_PI / 1100);
    truth = truth * step;
    const double turn_error = 0.005 * g(rng);  // drawn one by one: see fastslam.cpp
    const double travel_error = 0.05 * g(rng);
    odometry = odometry * Pose2(step.x * (1.0 + travel_error), 0.0, step.theta + turn_error);
    slam->on_odometry(odometry);
    std::vector<Observation> obs;
    for (const auto& m : marks) {
      if ((m - truth.translation()).norm() > 4.0) continue;
      const Predicted p = predict_observation(truth, m);
      Observation o;
      o.range = p.z.x() + 0.02 * g(rng);
      o.bearing = p.z.y() + 0.01 * g(rng);
      o.covariance = Eigen::Vector2d(0.02 * 0.02, 0.01 * 0.01).asDiagonal();
      obs.push_back(o);
    }
    const int64_t t0 = monotonic_us();
    slam->update(obs);
    seconds += static_cast<double>(monotonic_us() - t0) / 1e6;
    observations += obs.size();
  }
  const double ms_per_obs = seconds * 1e3 / static_cast<double>(observations);
  std::printf(
      "%-10s %3d particles: %zu observations, %.4f ms per observation, %zu landmarks mapped\n",
      method.c_str(), particles, observations, ms_per_obs, slam->landmarks().size());
  bench::report_figure("landmarks." + method + "_ms_per_obs", ms_per_obs, "ms");
}

}  // namespace

int main() {
  corner_extraction();
  filter("fastslam2", 50);
  filter("fastslam1", 50);
  filter("simpleslam", 1);
  return 0;
}
