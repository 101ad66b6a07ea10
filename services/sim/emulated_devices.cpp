#include "emulated_devices.hpp"

#include <cmath>

namespace slamnav::sim {
namespace {
// The base's default wiring: left wheel on axis 0, right on axis 1 mounted mirrored.
constexpr int kLeftAxis = 0;
constexpr int kRightAxis = 1;
constexpr double kRightDirection = -1.0;
constexpr int64_t kHistoryUs = 1'000'000;
}  // namespace

WorldRangeSource::WorldRangeSource(const World& world, const SimConfig& config, int64_t epoch_us,
                                   uint32_t seed)
    : world_(world),
      lidar_(config.lidar),
      person_(config.person),
      epoch_us_(epoch_us),
      rng_(seed) {}

void WorldRangeSource::record(int64_t utime, const Pose2& sensor_pose) {
  std::lock_guard<std::mutex> lock(mutex_);
  history_.emplace_back(utime, sensor_pose);
  while (!history_.empty() && history_.front().first < utime - kHistoryUs) history_.pop_front();
}

Pose2 WorldRangeSource::pose_at(int64_t utime) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (history_.empty()) return {};
  if (utime <= history_.front().first) return history_.front().second;
  for (size_t i = 1; i < history_.size(); ++i) {
    if (history_[i].first >= utime) {
      const auto& [t0, p0] = history_[i - 1];
      const auto& [t1, p1] = history_[i];
      return interpolate(
          p0, p1,
          static_cast<double>(utime - t0) / static_cast<double>(std::max<int64_t>(1, t1 - t0)));
    }
  }
  return history_.back().second;
}

double WorldRangeSource::range(double angle_rad, int64_t utime) {
  const Pose2 sensor = pose_at(utime);
  // The person's position depends on time alone: no state shared with the sim thread.
  const auto person = person_at(person_, utime - epoch_us_);
  const auto hit = world_.cast(sensor.translation(),
                               sensor.theta + angle_rad + lidar_.angle_jitter * gauss_(rng_),
                               lidar_.range_max, person ? &*person : nullptr);
  if (!hit || uniform_(rng_) < lidar_.dropout) return 0.0;
  return *hit + lidar_.range_noise * gauss_(rng_);
}

EmulatedDevices::EmulatedDevices(Simulation& simulation, const DevicePaths& paths, int64_t epoch_us)
    : sim_(simulation),
      epoch_us_(epoch_us),
      now_us_(epoch_us + simulation.utime()),
      source_(simulation.world(), simulation.config(), epoch_us,
              static_cast<uint32_t>(simulation.config().seed) + 17) {
  const auto clock = [this] { return now_us_.load(); };
  emulators::RplidarEmulatorConfig lidar;
  lidar.rotation_hz = sim_.config().lidar.rotation_hz;
  lidar.range_min_m = sim_.config().lidar.range_min;
  // The device's typical mode samples at the simulated LIDAR's rate.
  const double us = 1e6 / (sim_.config().lidar.samples_per_turn * lidar.rotation_hz);
  for (auto& m : lidar.modes) {
    if (m.id == lidar.typical_mode) {
      m.us_per_sample = us;
      m.max_distance_m = sim_.config().lidar.range_max;
    }
  }
  lidar_ = std::make_unique<emulators::RplidarEmulator>(paths.lidar, source_, lidar, clock);
  emulators::OdriveEmulatorConfig odrive;
  odrive.states_per_turn = sim_.config().robot.encoder_states_per_turn;
  odrive_ = std::make_unique<emulators::OdriveEmulator>(paths.base, odrive, clock);
}

void EmulatedDevices::before_step() {
  const auto& r = sim_.config().robot;
  sim_.set_wheel_speeds(
      odrive_->velocity_turns_s(kLeftAxis) * r.left_circumference,
      odrive_->velocity_turns_s(kRightAxis) * kRightDirection * r.right_circumference);
}

void EmulatedDevices::after_step() {
  now_us_ = epoch_us_ + sim_.utime();
  source_.record(now_us_, sim_.sensor_pose());
}

}  // namespace slamnav::sim
