#pragma once
// The simulated robot in its world, with no LCM: step it with a time increment and it yields
// encoder readings and LIDAR revolutions at their own simulated times. Seeded: the same
// config, seed and commands give the same run, whatever the wall clock does.
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "depth_camera.hpp"
#include "imu_model.hpp"
#include "omni_drive.hpp"
#include "sim_config.hpp"
#include "slamnav/common/laser_scan.hpp"
#include "world.hpp"

namespace slamnav::sim {

struct EncoderReading {
  int64_t utime = 0;
  double left_turns = 0.0;  // wheel turns counted by the encoder (quantised), forward positive
  double right_turns = 0.0;
  double left_velocity = 0.0;  // turns/s
  double right_velocity = 0.0;
};

struct TruthSample {
  int64_t utime = 0;
  Pose2 pose;
  double v = 0.0;
  double omega = 0.0;
  bool in_collision = false;
};

struct StepOutput {
  std::vector<EncoderReading> encoders;
  std::vector<ImuReading> imu;    // with imu.enabled
  std::vector<DepthImage> depth;  // with depth_camera.enabled
  std::vector<LaserScan> scans;
  std::vector<TruthSample> truth;  // one per physics step
};

class Simulation {
 public:
  Simulation(World world, SimConfig config);

  // The body velocity the motors should reach (they follow at robot.max_accel); vy (sideways)
  // moves an omni base only.
  void set_command(double v, double omega, double vy = 0.0);
  bool omni() const { return omni_.has_value(); }
  // The wheels' ground speeds (m/s) come from outside instead (emulated motors): no ramp.
  void set_wheel_speeds(double left, double right);
  // Advances by dt_us of simulated time in physics steps; appends what the sensors produced.
  void step(int64_t dt_us, StepOutput& out);

  int64_t utime() const { return utime_; }
  const Pose2& pose() const { return pose_; }
  int collisions() const { return collisions_; }
  // The IMU's gyro bias now (rad/s; 0 without one).
  double gyro_bias() const { return imu_ ? imu_->bias() : 0.0; }
  bool in_collision() const { return in_collision_; }
  const World& world() const { return world_; }
  const SimConfig& config() const { return config_; }
  // The robot as it really is: config().robot unless odometry_errors drew it otherwise.
  const RobotConfig& true_robot() const { return robot_; }
  // The encoder feedback is stalled (odometry_errors): readings repeat the last one.
  bool feedback_stalled() const { return utime_ < stalled_until_us_; }
  int slips() const { return slips_; }
  int stalls() const { return stalls_; }
  // The sensor's pose at a time within the last physics step (for the LIDAR emulator).
  Pose2 sensor_pose() const { return pose_ * mount_; }
  // Metres the walking person has walked along their path (PersonConfig).
  double person_walked() const { return person_walked_; }
  // Where the walking person is now; none without one, or once they have left.
  std::optional<Circle> person() const;

 private:
  void physics_step(double dt, StepOutput& out);
  void move_wheels(double dt);
  // The differential drive's step: the pose after it, and each wheel's ground travel.
  Pose2 drive_differential(double dt, double& dl, double& dr);
  Pose2 drive_omni(double dt);
  void read_encoders(StepOutput& out);
  void sample_lidar(const Pose2& from, const Pose2& to, int64_t t0, int64_t t1, StepOutput& out);
  void cross_cable(const Pose2& before, const Pose2& after);
  void slip_wheel(bool left, double metres);
  void slip_at_random(double dl, double dr);
  void stall_at_random();
  // What the encoders count now (unstamped).
  EncoderReading encoder_reading() const;
  void walk_person(double dt);

  World world_;
  SimConfig config_;
  std::mt19937 rng_;
  RobotConfig robot_;
  std::normal_distribution<double> gauss_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  Pose2 mount_;
  int64_t utime_ = 0;
  // Where the person is along their back-and-forth path (m; person_after), now and at the step's
  // start: it counts down once they have turned back, and is NaN once they have left.
  double person_walked_ = 0.0, person_walked_before_ = 0.0;
  double person_direction_ = 1.0;  // +1 along the path, -1 after turning back
  double person_distance_ = 0.0;   // m walked in all, both ways (walk_distance)
  double person_waited_ = 0.0;     // s waited for the robot without a step
  int64_t physics_dt_us_;
  int64_t next_encoder_us_ = 0;
  int64_t encoder_period_us_;
  Pose2 pose_;
  double cmd_v_ = 0.0, cmd_omega_ = 0.0, cmd_vy_ = 0.0;
  std::optional<OmniWheels> omni_;                         // robot.base omni
  std::optional<ImuModel> imu_;                            // imu.enabled
  std::optional<DepthCamera> depth_camera_;                // depth_camera.enabled
  double imu_v_ = 0.0;                                     // the body's speed at the last step
  Eigen::Vector3d omni_speeds_ = Eigen::Vector3d::Zero();  // its wheels' ground speeds (m/s)
  double body_v_ = 0.0, body_omega_ = 0.0;                 // the last step's, for the truth
  bool external_wheels_ = false;
  // With emulated motors the encoder is the ODrive's: a slip is ground the wheel does not
  // cover, taken off its next motion.
  double left_ground_loss_ = 0.0, right_ground_loss_ = 0.0;
  double left_speed_ = 0.0, right_speed_ = 0.0;    // ground speed of each wheel (m/s)
  double left_travel_ = 0.0, right_travel_ = 0.0;  // encoder travel (m), includes slip and noise
  uint64_t lidar_sample_ = 0;                      // index of the next sample since start
  LaserScan scan_;
  bool in_collision_ = false;
  int collisions_ = 0;
  int64_t stalled_until_us_ = 0;
  EncoderReading last_reading_;
  int slips_ = 0, stalls_ = 0;
};

}  // namespace slamnav::sim
