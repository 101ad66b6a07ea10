// slamnav-sim: the robot and its world, so the whole stack runs with no hardware.
// By default it runs an emulated RPLIDAR and ODrive for the real drivers; --direct publishes
// laser_scan_t and wheel_odometry_t on LCM itself. SIM_CLOCK carries the simulated time that
// every process follows, so --speed 10 looks like 1x to all of them.
#include <spdlog/spdlog.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "base_config.hpp"
#include "emulated_devices.hpp"
#include "odometry.hpp"
#include "odometry_message.hpp"
#include "render.hpp"
#include "sim_pace.hpp"
#include "simulation.hpp"
#include "slamnav/common/channels.hpp"
#include "slamnav/common/lcm_codec.hpp"
#include "slamnav/common/lcm_convert.hpp"
#include "slamnav/common/lcm_node.hpp"
#include "slamnav/common/service.hpp"
#include "slamnav/ground_truth_t.hpp"
#include "slamnav/pose_estimate_t.hpp"
#include "slamnav/sim_clock_t.hpp"
#include "slamnav/velocity_command_t.hpp"
#include "slamnav/wheel_odometry_t.hpp"
#include "trajectory_io.hpp"

namespace {

using namespace slamnav;

// Simulated time starts here (1 s), not at 0, so "no time yet" stays distinguishable.
constexpr int64_t kEpochUs = 1'000'000;
constexpr int64_t kClockPeriodUs = 10'000;  // SIM_CLOCK at 100 Hz simulated
constexpr int64_t kTruthPeriodUs = 20'000;  // GROUND_TRUTH at 50 Hz simulated

struct Options {
  double speed = 1.0;     // 0 = as fast as the machine goes (needs a duration)
  double max_lead = 0.0;  // s of simulated time ahead of the newest POSE_ESTIMATE; 0 = no lockstep
  double max_lag = 0.0;   // s of simulated time a scheduling wait may span; 0 = no bound
  std::string log;        // also write every published message to this LCM log
  double duration = 0.0;  // simulated seconds; 0 = until stopped
  std::string out;
  // Direct mode integrates odometry as slamnav-base would with its default config.
  base::BaseConfig base;
  // Emulator mode: device links for slamnav-lidar and slamnav-base; empty = direct mode.
  std::string device_dir;
};

class SimService {
 public:
  SimService(sim::Simulation& simulation, LcmNode& node, const Options& options)
      : sim_(simulation),
        node_(node),
        options_(options),
        odometry_(options.base.wheelbase),
        script_(simulation.config().command_steps()),
        pace_(pace_config(options)) {
    if (options_.max_lead > 0.0) {
      node_.subscribe<pose_estimate_t>(channels::kPoseEstimate, [this](const pose_estimate_t& p) {
        pace_.on_stack_time(p.utime - kEpochUs, monotonic_us());
      });
    }
    if (!options_.log.empty()) {
      log_ = std::make_unique<lcm::LogFile>(options_.log, "w");
      if (!log_->good()) throw std::runtime_error(options_.log + ": cannot create the LCM log");
    }
    if (!options_.device_dir.empty()) {
      std::filesystem::create_directories(options_.device_dir);
      devices_ = std::make_unique<sim::EmulatedDevices>(
          sim_,
          sim::DevicePaths{options_.device_dir + "/ttyUSB0", options_.device_dir + "/ttyACM0"},
          kEpochUs);
      spdlog::info("emulated RPLIDAR on {0}/ttyUSB0 and ODrive on {0}/ttyACM0",
                   options_.device_dir);
      return;  // the base service drives the motors; the drivers publish the sensor data
    }
    if (script_.empty()) {
      node_.subscribe<velocity_command_t>(
          channels::kVelocityCommand,
          [this](const velocity_command_t& c) { sim_.set_command(c.v, c.omega); });
    }
  }

  // Advances the simulation as far as its pace allows at monotonic wall time `wall_us`.
  // Returns false when the scenario's duration is over.
  bool advance(int64_t wall_us) {
    if (first_wall_us_ < 0) first_wall_us_ = wall_us;
    last_wall_us_ = wall_us;
    const int64_t end =
        options_.duration > 0.0 ? static_cast<int64_t>(options_.duration * 1e6) : INT64_MAX;
    // Unpaced: a chunk of 0.1 s per call, so commands and signals are still handled.
    const auto target =
        options_.speed > 0.0 ? pace_.target(wall_us, sim_.utime()) : sim_.utime() + 100'000;
    announce_pause(options_.speed > 0.0 && pace_.holding());
    while (sim_.utime() < std::min(target, end)) {
      out_ = {};
      if (devices_) {
        publish_script_command();
        devices_->before_step();
        sim_.step(physics_step_us(), out_);
        devices_->after_step();
        out_.encoders.clear();  // the drivers read the emulators instead
        out_.scans.clear();
      } else {
        apply_script();
        sim_.step(physics_step_us(), out_);
      }
      publish(out_);
    }
    return sim_.utime() < end;
  }

  void finish() {
    if (options_.out.empty()) return;
    std::filesystem::create_directories(options_.out);
    sim::render_world(options_.out + "/world.png", sim_.world(), truth_);
    eval::Trajectory t;
    for (const auto& s : truth_) t.push_back({kEpochUs + s.utime, s.pose});
    eval::write_trajectory(options_.out + "/ground_truth.txt", t);
    eval::write_spans(options_.out + "/spans.txt", sim_.world().spans);
    std::ofstream(options_.out + "/sim.json")
        << "{\"world\": \"" << sim_.world().name << "\", \"duration_s\": " << sim_.utime() * 1e-6
        << ", \"collisions\": " << sim_.collisions()
        << ", \"real_time_factor\": " << real_time_factor()
        << ", \"held_for_the_stack_s\": " << pace_.held_wall_us() * 1e-6
        << ", \"time_not_caught_up_s\": " << pace_.dropped_sim_us() * 1e-6
        << ", \"stack_silences\": " << pace_.silences() << ", \"wheel_slips\": " << sim_.slips()
        << ", \"odometry_stalls\": " << sim_.stalls()
        << ", \"true_wheelbase_m\": " << sim_.true_robot().wheelbase
        << ", \"true_circumferences_m\": [" << sim_.true_robot().left_circumference << ", "
        << sim_.true_robot().right_circumference << "]}\n";
    if (pace_.held_wall_us() > 0 || pace_.dropped_sim_us() > 0) {
      spdlog::info(
          "{:.1f}x real time on average; waited {:.1f} s (wall) for the stack; {:.1f} s of "
          "simulated time not caught up",
          real_time_factor(), pace_.held_wall_us() * 1e-6, pace_.dropped_sim_us() * 1e-6);
    }
    spdlog::info("wrote {}/world.png, ground_truth.txt, spans.txt", options_.out);
  }

 private:
  // Held for the stack: one SIM_CLOCK tick of speed 0, so no node's clock runs on past the
  // simulation's time meanwhile.
  void announce_pause(bool holding) {
    if (holding && !paused_) {
      sim_clock_t c{};
      c.utime = kEpochUs + sim_.utime();
      c.speed = 0.0;
      emit(channels::kSimClock, c);
    }
    paused_ = holding;
  }

  double real_time_factor() const {
    const int64_t wall = last_wall_us_ - first_wall_us_;
    return wall > 0 ? static_cast<double>(sim_.utime()) / static_cast<double>(wall) : 0.0;
  }

  static sim::PaceConfig pace_config(const Options& options) {
    sim::PaceConfig c;
    c.speed = options.speed > 0.0 ? options.speed : 1.0;
    c.max_lead_us = static_cast<int64_t>(options.max_lead * 1e6);
    c.max_lag_us = static_cast<int64_t>(options.max_lag * 1e6);
    return c;
  }

  int64_t physics_step_us() const { return static_cast<int64_t>(1e6 / sim_.config().physics_rate); }

  // The scripted (v, omega) at the current time; (0, 0) after the script.
  std::pair<double, double> script_command() const {
    double t = 0.0;
    for (const auto& s : script_) {
      t += s.duration;
      if (sim_.utime() * 1e-6 < t) return {s.v, s.omega};
    }
    return {0.0, 0.0};
  }

  // Direct mode: an open-loop scenario drives the simulated motors itself.
  void apply_script() {
    if (script_.empty()) return;
    const auto [v, omega] = script_command();
    sim_.set_command(v, omega);
  }

  // Emulator mode: the scenario speaks as a teleop would, at 20 Hz of simulated time, and
  // the base service drives the emulated ODrive.
  void publish_script_command() {
    if (script_.empty() || sim_.utime() < next_script_us_) return;
    next_script_us_ = sim_.utime() + 50'000;
    const auto [v, omega] = script_command();
    velocity_command_t c{};
    c.utime = kEpochUs + sim_.utime();
    c.v = v;
    c.omega = omega;
    c.source = "scenario";
    node_.publish(channels::kVelocityCommand, c);
  }

  // Publishes, and writes the message into the log with its own time when --log is given.
  template <class Msg>
  void emit(const char* channel, const Msg& msg) {
    node_.publish(channel, msg);
    if (log_) write_log_event(*log_, channel, msg.utime, msg, options_.log);
  }

  void publish(const sim::StepOutput& out) {
    for (const auto& e : out.encoders) {
      const double lc = options_.base.left_circumference;
      const double rc = options_.base.right_circumference;
      odometry_.update(e.left_turns * lc, e.right_turns * rc, e.left_velocity * lc,
                       e.right_velocity * rc, kEpochUs + e.utime);
      emit(channels::kWheelOdometry, base::to_message(odometry_.state()));
    }
    for (auto scan : out.scans) {
      scan.utime += kEpochUs;
      emit(channels::kLidarScan, to_message(scan));
    }
    for (const auto& s : out.truth) {
      truth_.push_back(s);
      if (s.utime >= next_clock_us_) {
        sim_clock_t c{};
        c.utime = kEpochUs + s.utime;
        c.speed = options_.speed > 0.0 ? pace_.speed_now() : 0.0;
        emit(channels::kSimClock, c);
        next_clock_us_ += kClockPeriodUs;
      }
      if (s.utime >= next_truth_us_) {
        ground_truth_t g{};
        g.utime = kEpochUs + s.utime;
        g.x = s.pose.x;
        g.y = s.pose.y;
        g.theta = s.pose.theta;
        g.v = s.v;
        g.omega = s.omega;
        g.in_collision = s.in_collision;
        g.collisions = sim_.collisions();
        emit(channels::kGroundTruth, g);
        next_truth_us_ += kTruthPeriodUs;
      }
    }
  }

  sim::Simulation& sim_;
  LcmNode& node_;
  Options options_;
  base::DiffDriveOdometry odometry_;
  std::vector<sim::CommandStep> script_;
  std::vector<sim::TruthSample> truth_;
  sim::StepOutput out_;
  int64_t next_clock_us_ = 0;
  int64_t next_truth_us_ = 0;
  std::unique_ptr<sim::EmulatedDevices> devices_;
  std::unique_ptr<lcm::LogFile> log_;
  int64_t next_script_us_ = 0;
  sim::SimPace pace_;
  int64_t first_wall_us_ = -1, last_wall_us_ = -1;
  bool paused_ = false;
};

}  // namespace

int main(int argc, char** argv) {
  return run_guarded("slamnav-sim", [&] {
    CLI::App app{"Simulated robot, LIDAR and world (direct mode: scans and odometry on LCM)"};
    ServiceOptions service;
    add_service_options(app, service);
    Options options;
    std::string world;
    app.add_option("--speed", options.speed,
                   "simulated seconds per wall-clock second (default 1; 0 = as fast as possible, "
                   "with --duration)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--max-lead", options.max_lead,
                   "lockstep: simulated seconds the simulation may run ahead of the newest "
                   "POSE_ESTIMATE (0, the default: follow the wall clock alone)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--max-lag", options.max_lag,
                   "simulated seconds a wait of this machine's scheduler may span: the speed is "
                   "lowered on a busy machine to keep it (0, the default: no bound)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--log", options.log, "also write every published message to this LCM log");
    app.add_option("--duration", options.duration,
                   "simulated seconds to run (default: until stopped)");
    app.add_option("--world", world,
                   std::string("overrides the scenario's world: ") + sim::builtin_world_names() +
                       ", or a map_server map.yaml");
    app.add_option("--out", options.out,
                   "write world.png with the true trajectory, ground_truth.txt, spans.txt");
    options.device_dir = "/tmp/slamnav-sim";
    bool direct = false;
    app.add_option(
        "--devices", options.device_dir,
        "emulator mode (the default): an RPLIDAR on DIR/ttyUSB0 and an ODrive on DIR/ttyACM0 for "
        "slamnav-lidar and slamnav-base (default DIR: /tmp/slamnav-sim)");
    app.add_flag("--direct", direct,
                 "direct mode: publish scans and wheel odometry on LCM, no emulators");
    bool print_start = false;
    app.add_flag("--print-start", print_start,
                 "print the robot's start pose \"x y theta\" (world frame) and exit: the mapper's "
                 "--initial-pose");
    slamnav::parse_options(app, argc, argv);

    if (direct) options.device_dir.clear();
    auto config = start_service<sim::SimConfig>("sim", service);
    if (options.duration <= 0.0) options.duration = config.duration;
    if (options.speed == 0.0 && options.duration <= 0.0) {
      throw std::invalid_argument(
          "--speed 0 needs a duration (--duration or the scenario's 'duration')");
    }
    if (!world.empty()) config.world = world;
    sim::Simulation simulation(sim::load_world(config.world), config);
    if (print_start) {
      std::printf("%.3f %.3f %.6f\n", simulation.pose().x, simulation.pose().y,
                  simulation.pose().theta);
      return 0;
    }
    LcmNode node("sim", resolve_lcm_url(service.lcm_url));
    LcmNode::install_signal_handlers();
    SimService sim_service(simulation, node, options);
    node.set_state(service_status_t::STATE_OK);
    while (node.spin_once(1) && sim_service.advance(monotonic_us())) {
    }
    sim_service.finish();
    return 0;
  });
}
