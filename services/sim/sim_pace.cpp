#include "sim_pace.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace slamnav::sim {

SimPace::SimPace(const PaceConfig& config) : config_(config), speed_now_(config.speed) {
  if (!(config_.speed > 0.0)) throw std::invalid_argument("SimPace: speed must be > 0");
  if (config_.max_step_us <= 0) throw std::invalid_argument("SimPace: max_step must be > 0");
}

void SimPace::on_stack_time(int64_t sim_us, int64_t wall_us) {
  if (sim_us <= stack_sim_us_) return;
  stack_sim_us_ = sim_us;
  stack_wall_us_ = wall_us;
  silent_ = false;
}

double SimPace::bounded_speed(int64_t wall_step) {
  if (config_.max_lag_us <= 0) return config_.speed;
  const double step = static_cast<double>(wall_step);
  longest_wait_us_ = std::max(
      step, longest_wait_us_ * std::exp(-step / static_cast<double>(config_.lag_memory_us)));
  if (longest_wait_us_ <= 0.0) return config_.speed;
  return std::min(config_.speed, static_cast<double>(config_.max_lag_us) / longest_wait_us_);
}

int64_t SimPace::target(int64_t wall_us, int64_t sim_us) {
  if (last_wall_us_ < 0) last_wall_us_ = wall_us;
  const int64_t wall_step = std::max<int64_t>(0, wall_us - last_wall_us_);
  last_wall_us_ = wall_us;
  speed_now_ = bounded_speed(wall_step);
  carry_us_ += static_cast<double>(wall_step) * speed_now_;
  auto step = static_cast<int64_t>(carry_us_);
  if (step > config_.max_step_us) {
    dropped_sim_us_ += step - config_.max_step_us;
    step = config_.max_step_us;
    carry_us_ = 0.0;
  } else {
    carry_us_ -= static_cast<double>(step);
  }
  int64_t target = sim_us + step;
  holding_ = false;
  if (config_.max_lead_us <= 0 || stack_sim_us_ < 0) return target;
  const int64_t limit = stack_sim_us_ + config_.max_lead_us;
  if (target <= limit) return target;
  if (wall_us - stack_wall_us_ > config_.max_hold_wall_us) {
    if (!silent_) ++silences_;
    silent_ = true;
    return target;
  }
  held_wall_us_ += wall_step;
  holding_ = true;
  carry_us_ = 0.0;  // time waited is not made up afterwards
  return std::max(sim_us, limit);
}

}  // namespace slamnav::sim
