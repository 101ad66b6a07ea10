#include "sim_runner.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <climits>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "evaluation/map_accuracy.hpp"
#include "evaluation/trajectory_io.hpp"
#include "render.hpp"
#include "slamnav/common/time_units.hpp"

namespace slamnav::sim {
namespace {

PaceConfig pace_config(const RunnerOptions& options) {
  PaceConfig c;
  c.speed = options.speed > 0.0 ? options.speed : 1.0;
  c.max_lead_us = to_microseconds(options.max_lead);
  c.max_lag_us = to_microseconds(options.max_lag);
  return c;
}

// Unpaced runs advance this much simulated time per call, so commands and signals are still
// handled between chunks.
constexpr int64_t kUnpacedChunkUs = 100'000;

// The world's surfaces at the mappers' 5 cm, for checking a final map against.
constexpr double kSurfaceMapResolution = 0.05;

}  // namespace

SimRunner::SimRunner(Simulation& simulation, const RunnerOptions& options, SimSink& sink,
                     EmulatedDevices* devices)
    : sim_(simulation),
      options_(options),
      sink_(sink),
      devices_(devices),
      odometry_(options.base.wheelbase),
      script_(simulation.config().command_steps()),
      pace_(pace_config(options)) {}

bool SimRunner::advance(int64_t wall_us) {
  if (first_wall_us_ < 0) first_wall_us_ = wall_us;
  last_wall_us_ = wall_us;
  const bool paced = options_.speed > 0.0;
  const int64_t end = options_.duration > 0.0 ? to_microseconds(options_.duration) : INT64_MAX;
  if (paced) paced_us_ = pace_.target(wall_us, paced_us_);
  const int64_t target = paced ? paced_us_ : sim_.utime() + kUnpacedChunkUs;
  announce_pause(paced && pace_.holding());
  while (sim_.utime() < std::min(target, end)) {
    if (devices_) {
      step_with_devices();
    } else {
      step_direct();
    }
  }
  return sim_.utime() < end;
}

void SimRunner::on_stack_time(int64_t utime, int64_t wall_us) {
  pace_.on_stack_time(utime - kEpochUs, wall_us);
}

void SimRunner::on_velocity_command(double v, double omega, double vy) {
  if (follows_commands()) sim_.set_command(v, omega, vy);
}

int64_t SimRunner::physics_step_us() const {
  return static_cast<int64_t>(1e6 / sim_.config().physics_rate);
}

// The scripted (v, omega) at the current time; (0, 0) after the script.
std::pair<double, double> SimRunner::script_command() const {
  double t = 0.0;
  for (const auto& s : script_) {
    t += s.duration;
    if (to_seconds(sim_.utime()) < t) return {s.v, s.omega};
  }
  return {0.0, 0.0};
}

// Direct mode: an open-loop scenario drives the simulated motors itself, and the sink gets
// the odometry and the scans.
void SimRunner::step_direct() {
  if (!script_.empty()) {
    const auto [v, omega] = script_command();
    sim_.set_command(v, omega);
  }
  out_ = {};
  sim_.step(physics_step_us(), out_);
  publish(out_);
}

// Emulator mode: the scenario speaks as a teleop would and the base service drives the
// emulated ODrive; the drivers read the sensors from the emulators.
void SimRunner::step_with_devices() {
  if (!script_.empty() && sim_.utime() >= next_script_us_) {
    next_script_us_ = sim_.utime() + kScriptPeriodUs;
    const auto [v, omega] = script_command();
    sink_.command(kEpochUs + sim_.utime(), v, omega);
  }
  out_ = {};
  devices_->before_step();
  sim_.step(physics_step_us(), out_);
  devices_->after_step();
  out_.encoders.clear();
  out_.scans.clear();
  publish(out_);
}

// Held for the stack: one clock tick of speed 0, so no node's clock runs on past the
// simulation's time meanwhile.
void SimRunner::announce_pause(bool holding) {
  if (holding && !paused_) sink_.clock(kEpochUs + sim_.utime(), 0.0);
  paused_ = holding;
}

void SimRunner::publish(const StepOutput& out) {
  for (const auto& e : out.encoders) {
    const double lc = options_.base.left_circumference;
    const double rc = options_.base.right_circumference;
    odometry_.update(e.left_turns * lc, e.right_turns * rc, e.left_velocity * lc,
                     e.right_velocity * rc, kEpochUs + e.utime);
    sink_.wheel_odometry(odometry_.state());
  }
  for (auto scan : out.scans) {
    scan.utime += kEpochUs;
    sink_.scan(scan);
  }
  for (auto reading : out.imu) {
    reading.utime += kEpochUs;
    sink_.imu(reading);
  }
  for (auto frame : out.depth) {
    frame.utime += kEpochUs;
    sink_.depth(frame);
  }
  for (const auto& s : out.truth) publish_clock_and_truth(s);
}

void SimRunner::publish_clock_and_truth(const TruthSample& sample) {
  truth_.push_back(sample);
  if (sample.utime >= next_clock_us_) {
    sink_.clock(kEpochUs + sample.utime, options_.speed > 0.0 ? pace_.speed_now() : 0.0);
    next_clock_us_ += kClockPeriodUs;
  }
  if (sample.utime >= next_truth_us_) {
    TruthSample stamped = sample;
    stamped.utime += kEpochUs;
    sink_.truth(stamped, sim_.collisions());
    if (const auto person = sim_.person())
      person_track_.push_back({stamped.utime, Pose2(person->centre.x(), person->centre.y(), 0.0)});
    next_truth_us_ += kTruthPeriodUs;
  }
}

double SimRunner::real_time_factor() const {
  const int64_t wall = last_wall_us_ - first_wall_us_;
  return wall > 0 ? static_cast<double>(sim_.utime()) / static_cast<double>(wall) : 0.0;
}

std::string SimRunner::summary_json() const {
  const nlohmann::ordered_json j = {
      {"world", sim_.world().name},
      {"duration_s", to_seconds(sim_.utime())},
      {"collisions", sim_.collisions()},
      {"real_time_factor", real_time_factor()},
      {"held_for_the_stack_s", to_seconds(pace_.held_wall_us())},
      {"time_not_caught_up_s", to_seconds(pace_.dropped_sim_us())},
      {"stack_silences", pace_.silences()},
      {"wheel_slips", sim_.slips()},
      {"odometry_stalls", sim_.stalls()},
      {"true_wheelbase_m", sim_.true_robot().wheelbase},
      {"true_circumferences_m",
       {sim_.true_robot().left_circumference, sim_.true_robot().right_circumference}}};
  return j.dump(2) + "\n";
}

void SimRunner::write_outputs(const std::string& dir) const {
  std::filesystem::create_directories(dir);
  render_world(dir + "/world.png", sim_.world(), truth_);
  eval::Trajectory t;
  for (const auto& s : truth_) t.push_back({kEpochUs + s.utime, s.pose});
  eval::write_trajectory(dir + "/ground_truth.txt", t);
  eval::write_spans(dir + "/spans.txt", sim_.world().spans);
  if (!person_track_.empty()) eval::write_trajectory(dir + "/person_track.txt", person_track_);
  save_map(sim_.world().surface_map(kSurfaceMapResolution), dir + "/world_map");
  std::ofstream json(dir + "/sim.json");
  json << summary_json();
  if (!json) throw std::runtime_error(dir + "/sim.json: cannot write");
  if (pace_.held_wall_us() > 0 || pace_.dropped_sim_us() > 0) {
    spdlog::info(
        "{:.1f}x real time on average; waited {:.1f} s (wall) for the stack; {:.1f} s of "
        "simulated time not caught up",
        real_time_factor(), to_seconds(pace_.held_wall_us()), to_seconds(pace_.dropped_sim_us()));
  }
  spdlog::info("wrote {}/world.png, world_map.yaml, ground_truth.txt, spans.txt, sim.json{}", dir,
               person_track_.empty() ? "" : ", person_track.txt");
}

}  // namespace slamnav::sim
