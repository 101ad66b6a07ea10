#include "odometry_ekf.hpp"

#include <algorithm>
#include <cmath>

#include "slamnav/common/time_units.hpp"

namespace slamnav::odometry {

OdometryEkf::OdometryEkf(const FusionConfig& config) : config_(config) {}

double OdometryEkf::heading_sigma() const {
  return std::sqrt(std::max(0.0, p_(kTheta, kTheta)));
}

bool OdometryEkf::gyro_recent(int64_t utime) const {
  return gyro_ && to_seconds(utime - gyro_->utime) <= config_.gyro_timeout;
}

void OdometryEkf::add_wheels(const WheelOdometry& reading) {
  ++counts_.wheel_readings;
  if (!last_wheels_) {
    last_wheels_ = reading;
    utime_ = reading.utime;
    x_ = reading.pose.x;
    y_ = reading.pose.y;
    s_ << reading.pose.theta, 0.0, reading.pose.theta, reading.pose.theta;
    p_.setZero();
    p_(kBias, kBias) = config_.initial_bias_sigma * config_.initial_bias_sigma;
    return;
  }
  const WheelOdometry last = *last_wheels_;
  last_wheels_ = reading;
  const double dt = to_seconds(reading.utime - last.utime);
  if (!(dt > 0.0)) return;  // a repeated or older reading says nothing new
  if (reading.utime < utime_) ++counts_.late_readings;
  const double theta_before = s_(kThetaAtWheels);
  predict_to(reading.utime);
  const double dl = reading.left_distance - last.left_distance;
  const double dr = reading.right_distance - last.right_distance;
  const double wheel_turn = wrap_angle(reading.pose.theta - last.pose.theta);
  const double still = config_.standstill_speed * dt;
  const bool standing = std::abs(dl) <= still && std::abs(dr) <= still;
  if (gyro_recent(reading.utime)) {
    const double sigma = standing ? config_.standstill_turn_sigma : config_.wheel_turn_sigma;
    if (!update_turn(wheel_turn, kThetaAtWheels, sigma * sigma)) ++counts_.wheel_outliers;
  } else {
    s_(kTheta) = wrap_angle(s_(kTheta) + wheel_turn);  // the wheels alone
    if (!standing) p_(kTheta, kTheta) += config_.wheel_turn_walk * config_.wheel_turn_walk;
  }
  // The distance driven, along the heading's midpoint over the increment.
  const double distance = (dl + dr) / 2.0;
  const double mid = theta_before + 0.5 * wrap_angle(s_(kTheta) - theta_before);
  x_ += distance * std::cos(mid);
  y_ += distance * std::sin(mid);
  speed_ = distance / dt;
  move_clone(kThetaAtWheels);
}

void OdometryEkf::add_gyro(int64_t utime, double yaw_rate) {
  if (!started() || !std::isfinite(yaw_rate)) return;
  ++counts_.gyro_readings;
  if (utime < utime_) ++counts_.late_readings;
  predict_to(utime);
  gyro_ = Gyro{std::max(utime, utime_), yaw_rate};
}

void OdometryEkf::add_frame(int64_t utime, const VisualStep& step) {
  if (!started()) return;
  if (utime < utime_) ++counts_.late_readings;
  predict_to(utime);
  const auto& increment = step.increment;
  if (increment && keyframe_ && increment->from_utime == *keyframe_) {
    const double turn = increment->motion.theta;
    const double r = increment->covariance(2, 2);
    if (update_turn(turn, kThetaAtFrame, r)) {
      ++counts_.visual_turns;
    } else if (!gyro_recent(utime) && std::sqrt(r) <= config_.visual_trust_sigma) {
      // A slip since the keyframe: the heading is as uncertain as the disagreement.
      const double nu = wrap_angle(turn - (s_(kTheta) - s_(kThetaAtFrame)));
      p_(kTheta, kTheta) += nu * nu;
      update_turn(turn, kThetaAtFrame, r);
      ++counts_.visual_slips;
    } else {
      ++counts_.visual_outliers;
    }
  }
  if (step.keyframe_utime == utime) {
    move_clone(kThetaAtFrame);
    keyframe_ = utime;
  }
}

void OdometryEkf::predict_to(int64_t utime) {
  if (utime <= utime_) return;
  const double dt = to_seconds(utime - utime_);
  utime_ = utime;
  Covariance q = Covariance::Zero();
  q(kBias, kBias) = config_.bias_walk * config_.bias_walk * dt;
  if (!gyro_recent(utime)) {
    p_ += q;
    return;
  }
  s_(kTheta) = wrap_angle(s_(kTheta) + (gyro_->rate - s_(kBias)) * dt);
  Covariance f = Covariance::Identity();
  f(kTheta, kBias) = -dt;
  // White rate noise integrated over dt: its variance is sigma^2 dt / rate (one reading's
  // noise held for its period, at the gyro's rate of readings).
  q(kTheta, kTheta) = config_.gyro_sigma * config_.gyro_sigma * dt / config_.gyro_rate;
  p_ = f * p_ * f.transpose() + q;
}

bool OdometryEkf::update_turn(double turn, Index clone, double r) {
  Eigen::RowVector4d h = Eigen::RowVector4d::Zero();
  h(kTheta) = 1.0;
  h(clone) = -1.0;
  const double nu = wrap_angle(turn - (s_(kTheta) - s_(clone)));
  const double s = h * p_ * h.transpose() + r;
  if (nu * nu > config_.gate * config_.gate * s) return false;
  const State k = p_ * h.transpose() / s;
  s_ += k * nu;
  s_(kTheta) = wrap_angle(s_(kTheta));
  // Joseph form: stays symmetric and positive.
  const Covariance i_kh = Covariance::Identity() - k * h;
  p_ = i_kh * p_ * i_kh.transpose() + k * r * k.transpose();
  return true;
}

void OdometryEkf::move_clone(Index clone) {
  s_(clone) = s_(kTheta);
  p_.row(clone) = p_.row(kTheta);
  p_.col(clone) = p_.col(kTheta);
  p_(clone, clone) = p_(kTheta, kTheta);
}

}  // namespace slamnav::odometry
