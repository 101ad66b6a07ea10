// slamnav-sim: the robot and its world, so the whole stack runs with no hardware.
// By default it runs an emulated LIDAR (RPLIDAR or X4) and ODrive for the real drivers; --direct
// publishes laser_scan_t and wheel_odometry_t on LCM itself. SIM_CLOCK carries the simulated time
// that every process follows, so --speed 10 looks like 1x to all of them.
#include <spdlog/spdlog.h>

#include <cstdio>
#include <filesystem>

#include "emulated_devices.hpp"
#include "sim_runner.hpp"
#include "simulation.hpp"
#include "slamnav/common/channels.hpp"
#include "slamnav/common/lcm_codec.hpp"
#include "slamnav/common/lcm_convert.hpp"
#include "slamnav/common/lcm_node.hpp"
#include "slamnav/common/service.hpp"
#include "slamnav/depth_image_t.hpp"
#include "slamnav/ground_truth_t.hpp"
#include "slamnav/imu_t.hpp"
#include "slamnav/pose_estimate_t.hpp"
#include "slamnav/sim_clock_t.hpp"
#include "slamnav/velocity_command_t.hpp"
#include "slamnav/wheel_odometry_t.hpp"

namespace {

using namespace slamnav;

struct Options {
  sim::RunnerOptions run;
  std::string log;  // also write every published message to this LCM log
  std::string out;
  // Emulator mode: device links for slamnav-lidar and slamnav-base; empty = direct mode.
  std::string device_dir = "/tmp/slamnav-sim";
  bool direct = false;
  std::string world;  // overrides the scenario's
  bool print_start = false;
};

void add_options(CLI::App& app, Options& options) {
  app.add_option("--speed", options.run.speed,
                 "simulated seconds per wall-clock second (default 1; 0 = as fast as possible, "
                 "with --duration)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--max-lead", options.run.max_lead,
                 "lockstep: simulated seconds the simulation may run ahead of the newest "
                 "POSE_ESTIMATE (0, the default: follow the wall clock alone)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--max-lag", options.run.max_lag,
                 "simulated seconds a wait of this machine's scheduler may span: the speed is "
                 "lowered on a busy machine to keep it (0, the default: no bound)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--log", options.log, "also write every published message to this LCM log");
  app.add_option("--duration", options.run.duration,
                 "simulated seconds to run (default: until stopped)");
  app.add_option("--world", options.world,
                 std::string("overrides the scenario's world: ") + sim::builtin_world_names() +
                     ", or a map_server map.yaml");
  app.add_option("--out", options.out,
                 "write world.png with the true trajectory, ground_truth.txt, spans.txt, sim.json");
  app.add_option(
      "--devices", options.device_dir,
      "emulator mode (the default): an RPLIDAR on DIR/ttyUSB0 and an ODrive on DIR/ttyACM0 for "
      "slamnav-lidar and slamnav-base (default DIR: /tmp/slamnav-sim)");
  app.add_flag("--direct", options.direct,
               "direct mode: publish scans and wheel odometry on LCM, no emulators");
  app.add_flag("--print-start", options.print_start,
               "print the robot's start pose \"x y theta\" (world frame) and exit: the mapper's "
               "--initial-pose");
}

// The simulated IMU as a driver would report it: gravity in the acceleration, no orientation.
imu_t imu_message(const sim::ImuReading& r) {
  imu_t m{};
  m.utime = r.utime;
  m.sensor = "sim_imu";
  m.angular_velocity[2] = r.gyro_z;
  m.linear_acceleration[0] = r.accel_x;
  m.linear_acceleration[1] = r.accel_y;
  m.linear_acceleration[2] = 9.81;
  m.orientation[0] = 1.0;
  m.orientation_covariance[0] = -1.0;
  return m;
}

// The runner's messages on LCM (and into the --log file with their own times).
class LcmSimSink : public sim::SimSink {
 public:
  LcmSimSink(LcmNode& node, const std::string& log_path) : node_(node), log_path_(log_path) {
    if (log_path.empty()) return;
    log_ = std::make_unique<lcm::LogFile>(log_path, "w");
    if (!log_->good()) throw std::runtime_error(log_path + ": cannot create the LCM log");
  }
  void wheel_odometry(const WheelOdometry& state) override {
    emit(channels::kWheelOdometry, to_message(state));
  }
  void scan(const LaserScan& scan) override { emit(channels::kLidarScan, to_message(scan)); }
  void imu(const sim::ImuReading& r) override { emit(channels::kImu, imu_message(r)); }
  void depth(const DepthImage& f) override { emit(channels::kDepthImage, to_message(f)); }
  void clock(int64_t utime, double speed) override {
    sim_clock_t c{};
    c.utime = utime;
    c.speed = speed;
    emit(channels::kSimClock, c);
  }
  void truth(const sim::TruthSample& s, int collisions) override {
    ground_truth_t g{};
    g.utime = s.utime;
    g.x = s.pose.x;
    g.y = s.pose.y;
    g.theta = s.pose.theta;
    g.v = s.v;
    g.omega = s.omega;
    g.in_collision = s.in_collision;
    g.collisions = collisions;
    emit(channels::kGroundTruth, g);
  }
  // Not logged: a teleop's command, which the stack's own log records.
  void command(int64_t utime, double v, double omega) override {
    velocity_command_t c{};
    c.utime = utime;
    c.v = v;
    c.omega = omega;
    c.source = "scenario";
    node_.publish(channels::kVelocityCommand, c);
  }

 private:
  template <class Msg>
  void emit(const char* channel, const Msg& msg) {
    node_.publish(channel, msg);
    if (log_) write_log_event(*log_, channel, msg.utime, msg, log_path_);
  }

  LcmNode& node_;
  std::string log_path_;
  std::unique_ptr<lcm::LogFile> log_;
};

// Wires the runner to LCM: pose estimates for the lockstep, velocity commands for the motors.
class SimService {
 public:
  SimService(sim::Simulation& simulation, LcmNode& node, const Options& options)
      : sink_(node, options.log), omni_(simulation.omni()) {
    if (!options.device_dir.empty()) {
      if (omni_)
        throw std::invalid_argument(
            "robot.base omni: the emulated ODrive drives a differential base; run the omni "
            "robot with --direct");
      if (simulation.config().imu.enabled)
        throw std::invalid_argument(
            "imu.enabled: the emulated MPU-6050 sits behind an in-process bus no driver can reach; "
            "run the IMU "
            "with --direct");
      if (simulation.config().depth_camera.enabled)
        throw std::invalid_argument(
            "depth_camera.enabled: there is no emulated depth camera for a driver to read; run "
            "the depth camera with --direct");
      std::filesystem::create_directories(options.device_dir);
      devices_ = std::make_unique<sim::EmulatedDevices>(
          simulation,
          sim::DevicePaths{options.device_dir + "/ttyUSB0", options.device_dir + "/ttyACM0"},
          sim::kEpochUs, options.run.speed > 0.0 ? options.run.speed : 1.0);
      spdlog::info("emulated {1} on {0}/ttyUSB0 and ODrive on {0}/ttyACM0", options.device_dir,
                   simulation.config().lidar.model);
    }
    runner_ = std::make_unique<sim::SimRunner>(simulation, options.run, sink_, devices_.get());
    if (options.run.max_lead > 0.0) {
      node.subscribe<pose_estimate_t>(channels::kPoseEstimate, [this](const pose_estimate_t& p) {
        runner_->on_stack_time(p.utime, monotonic_us());
      });
    }
    if (runner_->follows_commands()) {
      node.subscribe<velocity_command_t>(
          channels::kVelocityCommand, [this](const velocity_command_t& c) {
            // A differential drive, as the base service's, cannot move sideways.
            if (c.vy != 0.0 && !omni_) {
              if (!refused_sideways_++)
                spdlog::warn(
                    "refused a command from '{}' with vy = {} m/s: the simulated robot is "
                    "a differential drive (later ones are refused too)",
                    c.source, c.vy);
              return;
            }
            runner_->on_velocity_command(c.v, c.omega, c.vy);
          });
    }
  }
  sim::SimRunner& runner() { return *runner_; }

 private:
  LcmSimSink sink_;
  std::unique_ptr<sim::EmulatedDevices> devices_;
  std::unique_ptr<sim::SimRunner> runner_;
  bool omni_;
  long refused_sideways_ = 0;  // commands with vy != 0 to a differential drive
};

}  // namespace

int main(int argc, char** argv) {
  return run_guarded("slamnav-sim", [&] {
    CLI::App app{"Simulated robot, LIDAR and world (direct mode: scans and odometry on LCM)"};
    ServiceOptions service;
    add_service_options(app, service);
    Options options;
    add_options(app, options);
    slamnav::parse_options(app, argc, argv);

    if (options.direct) options.device_dir.clear();
    auto config = start_service<sim::SimConfig>("sim", service);
    if (options.run.duration <= 0.0) options.run.duration = config.duration;
    if (options.run.speed == 0.0 && options.run.duration <= 0.0) {
      throw std::invalid_argument(
          "--speed 0 needs a duration (--duration or the scenario's 'duration')");
    }
    if (!options.world.empty()) config.world = options.world;
    sim::Simulation simulation(sim::load_world(config.world), config);
    if (options.print_start) {
      std::printf("%.3f %.3f %.6f\n", simulation.pose().x, simulation.pose().y,
                  simulation.pose().theta);
      return 0;
    }
    LcmNode node("sim", resolve_lcm_url(service.lcm_url));
    LcmNode::install_signal_handlers();
    SimService sim_service(simulation, node, options);
    node.set_state(service_status_t::STATE_OK);
    while (node.spin_once(1) && sim_service.runner().advance(monotonic_us())) {
    }
    if (!options.out.empty()) sim_service.runner().write_outputs(options.out);
    return 0;
  });
}
