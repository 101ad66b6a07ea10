#pragma once
// A simulated run as slamnav-sim makes it, with no LCM: simulated time paced against the wall
// clock (SimPace), the scenario's scripted commands, the wheel odometry integrated as
// slamnav-base would, the simulated clock and the ground truth at their own rates, and the
// run's files at the end. slamnav-sim's main hands it a SimSink that publishes on LCM.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "base/base_config.hpp"
#include "base/odometry.hpp"
#include "emulated_devices.hpp"
#include "evaluation/dataset.hpp"
#include "sim_pace.hpp"
#include "simulation.hpp"

namespace slamnav::sim {

// Simulated time starts here (1 s), not at 0, so "no time yet" stays distinguishable.
constexpr int64_t kEpochUs = 1'000'000;
constexpr int64_t kClockPeriodUs = 10'000;   // the simulated clock at 100 Hz simulated
constexpr int64_t kTruthPeriodUs = 20'000;   // ground truth at 50 Hz simulated
constexpr int64_t kScriptPeriodUs = 50'000;  // scripted commands at 20 Hz (emulator mode)

struct RunnerOptions {
  double speed = 1.0;     // simulated s per wall s; 0 = as fast as the machine goes
  double max_lead = 0.0;  // s ahead of the stack's newest time; 0 = no lockstep
  double max_lag = 0.0;   // s a scheduling wait may span; 0 = no bound
  double duration = 0.0;  // simulated s; 0 = until stopped
  // Direct mode integrates odometry as slamnav-base would with this config.
  base::BaseConfig base;
};

// Where the run's messages go. Times are on the stack's clock (kEpochUs + simulated time).
class SimSink {
 public:
  virtual ~SimSink() = default;
  virtual void wheel_odometry(const WheelOdometry& state) = 0;
  virtual void scan(const LaserScan& scan) = 0;
  virtual void imu(const ImuReading& reading) = 0;
  virtual void depth(const DepthImage& /*frame*/) {}
  // speed 0: simulated time stands still (held for the stack, or run unpaced).
  virtual void clock(int64_t utime, double speed) = 0;
  virtual void truth(const TruthSample& sample, int collisions) = 0;
  // A scripted command, spoken as a teleop would (emulator mode: the base drives the motors).
  virtual void command(int64_t utime, double v, double omega) = 0;
};

class SimRunner {
 public:
  // With `devices`, the emulators carry the sensors and motors: the sink gets no odometry or
  // scans, and the scenario's script goes out as commands.
  SimRunner(Simulation& simulation, const RunnerOptions& options, SimSink& sink,
            EmulatedDevices* devices = nullptr);

  // Advances as far as the pace allows at monotonic wall time `wall_us`; false once the
  // duration is over.
  bool advance(int64_t wall_us);
  // The stack reached `utime` (its clock): the lockstep's reference.
  void on_stack_time(int64_t utime, int64_t wall_us);
  // A velocity command from the stack; a scripted scenario ignores them.
  void on_velocity_command(double v, double omega, double vy = 0.0);
  // Direct mode without a script: the simulated motors follow the stack's commands.
  bool follows_commands() const { return devices_ == nullptr && script_.empty(); }

  // world.png with the true trajectory, ground_truth.txt, spans.txt, sim.json and, with a
  // walking person, person_track.txt (their centre, as a trajectory) into `dir`.
  void write_outputs(const std::string& dir) const;
  // sim.json's content: the world, duration, collisions, pacing and odometry errors.
  std::string summary_json() const;
  double real_time_factor() const;
  const SimPace& pace() const { return pace_; }

 private:
  int64_t physics_step_us() const;
  std::pair<double, double> script_command() const;
  void step_direct();
  void step_with_devices();
  void announce_pause(bool holding);
  void publish(const StepOutput& out);
  void publish_clock_and_truth(const TruthSample& sample);

  Simulation& sim_;
  RunnerOptions options_;
  SimSink& sink_;
  EmulatedDevices* devices_;
  base::DiffDriveOdometry odometry_;
  std::vector<CommandStep> script_;
  std::vector<TruthSample> truth_;
  eval::Trajectory person_track_;  // the walking person's centre at each truth sample (theta 0)
  StepOutput out_;
  SimPace pace_;
  // The simulated time the pace has reached. The physics runs in whole steps and may be up to
  // one step beyond it; pacing from the physics' time instead would add that overshoot at
  // every call and run fast whenever a call's share of time is under one step.
  int64_t paced_us_ = 0;
  int64_t next_clock_us_ = 0;
  int64_t next_truth_us_ = 0;
  int64_t next_script_us_ = 0;
  int64_t first_wall_us_ = -1, last_wall_us_ = -1;
  bool paused_ = false;
};

}  // namespace slamnav::sim
