// The MPC's time per control step (every pose update) while following the 2 m circle with a
// mapped wall beside it (crash check on), and its tracking error with perfect localisation.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "bench_support.hpp"
#include "controller/mpc_controller.hpp"
#include "slamnav/common/process_stats.hpp"

int main() {
  using namespace slamnav;
  controller::ControllerConfig c;
  c.stale_after = 1e3;
  controller::MpcController mpc(c);
  std::vector<Eigen::Vector2d> path;
  for (int i = 0; i <= 120; ++i) {
    const double a = -M_PI / 2 + 2.0 * M_PI * i / 120;
    path.emplace_back(std::cos(a), 1.0 + std::sin(a));
  }
  OccupancyMap map(GridGeometry(0.05, {-3.0, -2.0}, 120, 120), kCellFree);
  for (int r = 0; r < 120; ++r) map.at({110, r}) = kCellOccupied;  // a wall at x = 2.5
  mpc.set_map(map);
  mpc.set_path(path, 0);
  Pose2 pose;
  std::vector<double> ms;
  double sum2 = 0.0;
  int n = 0;
  for (int i = 0; i < 400 && !mpc.goal_reached(); ++i) {
    const int64_t t0 = monotonic_us();
    const auto cmd = mpc.step(i * 100000, pose);
    ms.push_back(static_cast<double>(monotonic_us() - t0) / 1e3);
    const double dt = 0.1;
    pose = controller::unicycle_step(pose, cmd.v, cmd.omega, dt);
    if (i > 10) {
      sum2 += std::pow(std::hypot(pose.x, pose.y - 1.0) - 1.0, 2);
      ++n;
    }
  }
  const double median = bench::median(ms);
  const double worst = *std::max_element(ms.begin(), ms.end());
  std::printf(
      "MPC: %zu steps (%d x %d candidates, horizon %d): median %.4f ms, max %.4f ms; circle RMS "
      "%.2f mm\n",
      ms.size(), c.v_samples, c.omega_samples, c.horizon, median, worst, std::sqrt(sum2 / n) * 1e3);
  bench::report_figure("controller.mpc_step_ms", median, "ms");
  bench::report_figure("controller.circle_rms_mm", std::sqrt(sum2 / n) * 1e3, "mm");
  return 0;
}
