#pragma once
// Wheel odometry, a gyro and visual odometry fused in a Kalman filter over the heading and the
// gyro's bias, s = (theta, b, theta_w, theta_f), theta_w the heading at the last wheel reading
// and theta_f at the last depth frame (delayed-state clones, so an increment can be compared
// with what the others turned over the same span):
//   gyro reading g at t: theta += (g_last - b) (t - t_last), b a random walk;
//   wheel reading: z = dtheta of the wheels since the last one = theta - theta_w, then the
//   clone is moved to now;
//   depth frame ending a visual odometry increment: z = its turn since its keyframe =
//   theta - theta_f, with its own variance; a frame that is a keyframe moves that clone to now.
// The position is the wheels' distance driven along the fused heading (its midpoint over each
// increment): encoders count distance exactly (their counts are cumulative), while a turn rate
// read from 20 ms of a hoverboard's hall sensors is quantised to about 0.3 rad/s, so rates
// are not filtered. The gyro's bias is learnt wherever the wheels say how far the robot turned,
// most tightly while they stand still. A wheel turn the gyro contradicts beyond the gate (a
// slip) is not used, so one slipping wheel cannot turn the fused heading. With no gyro reading
// within gyro_timeout the heading follows the wheels, and the visual turns, where they come,
// correct it (a slip is then undone at the next frame). A visual turn beyond the gate is not
// used either. Time comes from the readings only: replayed at any speed the result is the
// same.
#include <Eigen/Core>
#include <cstdint>
#include <optional>

#include "fusion_config.hpp"
#include "slamnav/common/diff_drive.hpp"
#include "slamnav/common/pose2.hpp"
#include "visual_odometry.hpp"

namespace slamnav::odometry {

struct FusionCounts {
  long wheel_readings = 0;
  long gyro_readings = 0;
  long wheel_outliers = 0;   // wheel turns beyond the gate, not used
  long visual_turns = 0;     // visual odometry turns used
  long visual_outliers = 0;  // visual turns beyond the gate, not used
  long visual_slips = 0;     // exact visual turns beyond the gate with no gyro: wheel slips
  long late_readings = 0;    // stamped before the filter's time: applied at its time
};

class OdometryEkf {
 public:
  using State = Eigen::Vector4d;
  using Covariance = Eigen::Matrix4d;
  enum Index { kTheta = 0, kBias, kThetaAtWheels, kThetaAtFrame };

  explicit OdometryEkf(const FusionConfig& config);

  // The first reading starts the filter at its pose (the fused frame is the wheels' frame).
  void add_wheels(const WheelOdometry& reading);
  // Gyro readings before the first wheel reading are not used (no time base yet).
  void add_gyro(int64_t utime, double yaw_rate);
  // A depth frame at `utime` and what the visual odometry made of it. An increment is used when
  // it starts at the keyframe the clone was taken at; a keyframe moves the clone (frames before
  // the first wheel reading are not used).
  void add_frame(int64_t utime, const VisualStep& step);

  bool started() const { return last_wheels_.has_value(); }
  Pose2 pose() const { return Pose2(x_, y_, s_(kTheta)); }
  double speed() const { return speed_; }
  double yaw_rate() const { return gyro_ ? gyro_->rate - s_(kBias) : 0.0; }
  double gyro_bias() const { return s_(kBias); }
  double heading_sigma() const;
  int64_t utime() const { return utime_; }
  const FusionCounts& counts() const { return counts_; }

 private:
  struct Gyro {
    int64_t utime = 0;
    double rate = 0.0;
  };
  bool gyro_recent(int64_t utime) const;
  // Turns the heading on to `utime` at the last gyro rate (no-op without a recent gyro, or for
  // a time at or before the filter's).
  void predict_to(int64_t utime);
  // A turn since a clone (kThetaAtWheels or kThetaAtFrame) as a measurement of theta - clone,
  // with variance r: false (and unused) beyond the gate.
  bool update_turn(double turn, Index clone, double r);
  void move_clone(Index clone);

  FusionConfig config_;
  State s_ = State::Zero();
  Covariance p_ = Covariance::Zero();
  double x_ = 0.0, y_ = 0.0, speed_ = 0.0;
  int64_t utime_ = 0;
  std::optional<WheelOdometry> last_wheels_;
  std::optional<Gyro> gyro_;
  std::optional<int64_t> keyframe_;  // the frame clone's keyframe
  FusionCounts counts_;
};

}  // namespace slamnav::odometry
