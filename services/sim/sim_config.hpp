#pragma once
// Everything a simulated run depends on; a scenario file is this struct in YAML, so the same
// file and seed give the same run.
#include <algorithm>
#include <string>
#include <vector>

#include "slamnav/common/config.hpp"

namespace slamnav::sim {

struct RobotConfig {
  // "differential" (the hoverboard), or "omni": three omni wheels at 120 degrees (the Hector
  // robot's), driven by (v, vy, omega) commands in direct mode, with no encoders (no odometry).
  std::string base = "differential";
  double omni_radius = 0.15;          // m from the centre to each omni wheel
  double wheelbase = 0.52;            // m, true unless odometry_errors draws it
  double left_circumference = 0.501;  // m, as wheelbase (the thesis measured 501 / 496 mm)
  double right_circumference = 0.496;
  double radius = 0.30;              // footprint: 60 cm wide
  double max_speed = 0.2;            // m/s (direct mode; with emulators the base service clamps)
  double max_omega = 1.0;            // rad/s
  double max_accel = 0.5;            // m/s^2 the motors follow commands with
  int encoder_states_per_turn = 90;  // hall sensors: 15 pole pairs x 6 states
  double encoder_noise = 0.0005;     // m, sigma of each wheel's travel per reading
  template <class V>
  void visit(V& v) {
    v("base", base, config::one_of({"differential", "omni"}));
    v("omni_radius", omni_radius, config::in_range(0.02, 2.0));
    v("wheelbase", wheelbase, config::in_range(0.05, 5.0));
    v("left_circumference", left_circumference, config::in_range(0.05, 5.0));
    v("right_circumference", right_circumference, config::in_range(0.05, 5.0));
    v("radius", radius, config::in_range(0.05, 2.0));
    v("max_speed", max_speed, config::in_range(0.0, 5.0));
    v("max_omega", max_omega, config::in_range(0.0, 20.0));
    v("max_accel", max_accel, config::in_range(0.01, 50.0));
    v("encoder_states_per_turn", encoder_states_per_turn, config::in_range(1, 100000));
    v("encoder_noise", encoder_noise, config::in_range(0.0, 0.1));
  }
};

// The simulated LIDAR. `model` picks the device emulated in emulator mode (its serial
// protocol) and names the sensor; the numbers are the sensor's (defaults: the RPLIDAR A3 as
// the thesis read it; docs/simulator.md gives the YDLIDAR X4's).
struct LidarConfig {
  std::string model = "rplidar_a3";  // or "ydlidar_x4"
  double rotation_hz = 10.0;
  int samples_per_turn = 650;         // ~6500 samples/s as the thesis read them
  double range_min = 0.15;            // m
  double range_max = 25.0;            // m
  double range_noise = 0.008;         // m sigma (thesis Table 3.1: 5.1-11.0 mm at 5 m)
  double range_noise_fraction = 0.0;  // sigma as a share of the range, where above range_noise
  double dropout = 0.01;              // share of samples with no return
  double angle_jitter = 0.0005;       // rad sigma
  double mount_x = 0.0;               // sensor pose on the robot
  double mount_y = 0.0;
  double mount_theta = 0.0;
  // Emulator mode: [at, for] the device is unplugged `at` s of simulated time for `for` s (as a
  // USB cable pulled out and plugged back), empty = never.
  std::vector<double> unplug = {};
  template <class V>
  void visit(V& v) {
    v("model", model, config::one_of({"rplidar_a3", "ydlidar_x4"}));
    v("rotation_hz", rotation_hz, config::in_range(1.0, 50.0));
    v("samples_per_turn", samples_per_turn, config::in_range(16, 100000));
    v("range_min", range_min, config::in_range(0.0, 10.0));
    v("range_max", range_max, config::in_range(0.5, 100.0));
    v("range_noise", range_noise, config::in_range(0.0, 1.0));
    v("range_noise_fraction", range_noise_fraction, config::in_range(0.0, 0.2));
    v("dropout", dropout, config::in_range(0.0, 1.0));
    v("angle_jitter", angle_jitter, config::in_range(0.0, 0.1));
    v("mount_x", mount_x);
    v("mount_y", mount_y);
    v("mount_theta", mount_theta);
    v("unplug", unplug, [](const std::vector<double>& u) {
      return u.empty() || (u.size() == 2 && u[0] >= 0.0 && u[1] > 0.0)
                 ? std::string{}
                 : std::string("must be [at, for] in s (at >= 0, for > 0) or empty");
    });
  }
  // Sigma of one range reading at `range` (m).
  double noise_sigma(double range) const {
    return std::max(range_noise, range_noise_fraction * range);
  }
};

// A cable taped across the floor: a wheel crossing it slips, so its encoder counts `slip`
// metres that the ground did not move (the thesis's 3.5 mm cable disturbance).
struct CableConfig {
  bool enabled = false;
  std::vector<double> from = {0.0, 0.0};  // m
  std::vector<double> to = {0.0, 0.0};
  double slip = 0.01;  // m of encoder travel per wheel crossing
  template <class V>
  void visit(V& v) {
    v("enabled", enabled);
    v("from", from, points());
    v("to", to, points());
    v("slip", slip, config::in_range(0.0, 0.5));
  }
  static config::Check<std::vector<double>> points() {
    return [](const std::vector<double>& p) {
      return p.size() == 2 ? std::string{} : std::string("must be [x, y]");
    };
  }
};

// A person walking back and forth along a path (a moving obstacle the LIDAR sees as a
// circle). With yield_distance 0 their position is a function of simulated time alone; else
// they stop while the robot is within yield_distance ahead of them (they wait for it to pass,
// as people in a corridor do) and walk on when it has. With give_way_after, one kept waiting
// that long turns back and walks the other way: in a doorway a robot that waits for them to
// pass would otherwise wait for ever.
struct PersonConfig {
  bool enabled = false;
  std::vector<double> path = {};  // x1, y1, x2, y2, ... (m), at least two points
  double speed = 1.0;             // m/s
  double radius = 0.2;            // m
  double yield_distance = 0.0;    // m between their edge and the robot's; 0 = never stop
  // m walked along the path (back and forth) before they leave the world; 0 = they walk the
  // whole run. A run whose final map should show what a person left behind, not where they
  // are at its end, lets them leave.
  double walk_distance = 0.0;
  double give_way_after = 0.0;  // s of waiting before they turn back; 0 = they wait for ever
  template <class V>
  void visit(V& v) {
    v("enabled", enabled);
    v("path", path, [](const std::vector<double>& p) {
      return p.empty() || (p.size() >= 4 && p.size() % 2 == 0)
                 ? std::string{}
                 : std::string("must be x, y pairs, at least two points");
    });
    v("speed", speed, config::in_range(0.0, 5.0));
    v("radius", radius, config::in_range(0.01, 2.0));
    v("yield_distance", yield_distance, config::in_range(0.0, 10.0));
    v("walk_distance", walk_distance, config::in_range(0.0, 1e6));
    v("give_way_after", give_way_after, config::in_range(0.0, 1e6));
  }
};

// What makes real wheel odometry drift where encoder noise alone does not (docs/simulator.md):
// the robot's true wheels and wheelbase differ from `robot`'s nominal values (which the base
// is configured with), drawn once per run from the seed, as UMBmark measures on uncalibrated
// differential drives; a wheel slips now and then; the encoder feedback stalls for a moment
// and then catches up in one step, as real odometry streams do.
struct OdometryErrorsConfig {
  bool enabled = false;
  double circumference_error = 0.005;  // sigma of each wheel's relative error
  double wheelbase_error = 0.02;       // sigma of the wheelbase's relative error
  double slips_per_m = 0.02;           // expected slips per metre a wheel travels
  double slip_distance = 0.03;         // m, sigma of the ground a slipping wheel loses
  double stalls_per_s = 0.02;          // expected stalls of the encoder feedback per second
  double stall_max = 0.5;              // s, a stall lasts 0.1 s .. this
  template <class V>
  void visit(V& v) {
    v("enabled", enabled);
    v("circumference_error", circumference_error, config::in_range(0.0, 0.2));
    v("wheelbase_error", wheelbase_error, config::in_range(0.0, 0.5));
    v("slips_per_m", slips_per_m, config::in_range(0.0, 10.0));
    v("slip_distance", slip_distance, config::in_range(0.0, 1.0));
    v("stalls_per_s", stalls_per_s, config::in_range(0.0, 10.0));
    v("stall_max", stall_max, config::in_range(0.1, 10.0));
  }
};

// An IMU on the robot (imu_model.hpp), off unless enabled. The defaults are an MPU-6050 after
// its start-up calibration: the zero-rate offset left is about 0.3 deg/s, the noise at 100 Hz
// about 0.2 deg/s with the vibration of a driving base.
struct ImuConfig {
  bool enabled = false;
  double rate = 100.0;           // Hz
  double gyro_noise = 0.003;     // rad/s, sigma of each reading
  double gyro_bias = 0.005;      // rad/s, sigma of the bias drawn at the start
  double gyro_bias_walk = 2e-5;  // rad/s per sqrt(s): the bias's drift (40 deg/h in 100 s)
  double accel_noise = 0.05;     // m/s², sigma of each reading
  template <class V>
  void visit(V& v) {
    v("enabled", enabled);
    v("rate", rate, config::in_range(1.0, 2000.0));
    v("gyro_noise", gyro_noise, config::in_range(0.0, 1.0));
    v("gyro_bias", gyro_bias, config::in_range(0.0, 1.0));
    v("gyro_bias_walk", gyro_bias_walk, config::in_range(0.0, 0.1));
    v("accel_noise", accel_noise, config::in_range(0.0, 10.0));
  }
};

// A depth camera on the robot (depth_camera.hpp), off unless enabled: a pinhole of width x
// height pixels over hfov, on the camera mast looking forward and down, z-depth with noise
// growing with its square (a stereo camera's), no return outside range_min .. range_max.
struct DepthCameraConfig {
  bool enabled = false;
  double rate = 10.0;  // Hz
  int width = 160;
  int height = 120;
  double hfov = 1.5;          // rad across the width (86 deg, a RealSense D435's depth)
  double mount_x = 0.15;      // m ahead of the base's centre
  double mount_z = 0.45;      // m above the floor
  double mount_pitch = 0.35;  // rad, looking down (20 deg)
  double range_min = 0.2;     // m
  double range_max = 4.0;     // m
  double noise = 0.002;       // sigma at 1 m (m); at z metres noise x z²
  template <class V>
  void visit(V& v) {
    v("enabled", enabled);
    v("rate", rate, config::in_range(0.5, 100.0));
    v("width", width, config::in_range(8, 1280));
    v("height", height, config::in_range(8, 960));
    v("hfov", hfov, config::in_range(0.1, 3.0));
    v("mount_x", mount_x, config::in_range(-2.0, 2.0));
    v("mount_z", mount_z, config::in_range(0.01, 3.0));
    v("mount_pitch", mount_pitch, config::in_range(-1.5, 1.5));
    v("range_min", range_min, config::in_range(0.0, 10.0));
    v("range_max", range_max, config::in_range(0.1, 30.0));
    v("noise", noise, config::in_range(0.0, 1.0));
  }
};

// Open-loop driving for scenarios: each step holds (v, omega) for `duration` seconds.
struct CommandStep {
  double duration = 0.0;
  double v = 0.0;
  double omega = 0.0;
};

struct SimConfig {
  std::string world = "office";    // a built-in world
  std::vector<double> start = {};  // [x, y, theta]; empty = the world's own start
  int seed = 1;
  double duration = 0.0;  // simulated seconds to run; 0 = until stopped (--duration overrides)
  double physics_rate = 200.0;  // Hz of integration
  double odometry_rate = 50.0;  // Hz of encoder readings
  RobotConfig robot;
  LidarConfig lidar;
  CableConfig cable;
  PersonConfig person;
  OdometryErrorsConfig odometry_errors;
  ImuConfig imu;
  DepthCameraConfig depth_camera;
  std::vector<double> commands = {};  // flat list of (duration, v, omega) steps, open loop
  template <class V>
  void visit(V& v) {
    v("world", world);
    v("start", start, [](const std::vector<double>& s) {
      return s.empty() || s.size() == 3 ? std::string{}
                                        : std::string("must be [x, y, theta] or empty");
    });
    v("seed", seed, config::non_negative<int>());
    v("duration", duration, config::non_negative<double>());
    v("physics_rate", physics_rate, config::in_range(20.0, 5000.0));
    v("odometry_rate", odometry_rate, config::in_range(1.0, 1000.0));
    v.section("robot", robot);
    v.section("lidar", lidar);
    v.section("cable", cable);
    v.section("person", person);
    v.section("odometry_errors", odometry_errors);
    v.section("imu", imu);
    v.section("depth_camera", depth_camera);
    v("commands", commands, [](const std::vector<double>& c) {
      return c.size() % 3 == 0 ? std::string{}
                               : std::string("must be a list of (duration, v, omega) triples");
    });
  }
  std::vector<CommandStep> command_steps() const;
};

}  // namespace slamnav::sim
