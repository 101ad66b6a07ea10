#include "simulation.hpp"

#include <cmath>

#include "slamnav/common/diff_drive.hpp"
#include "slamnav/common/time_units.hpp"

namespace slamnav::sim {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

bool segments_cross(const Eigen::Vector2d& p1, const Eigen::Vector2d& p2, const Eigen::Vector2d& q1,
                    const Eigen::Vector2d& q2) {
  const double d1 = cross(q2 - q1, p1 - q1);
  const double d2 = cross(q2 - q1, p2 - q1);
  const double d3 = cross(p2 - p1, q1 - p1);
  const double d4 = cross(p2 - p1, q2 - p1);
  return d1 * d2 < 0.0 && d3 * d4 < 0.0;
}

double approach(double current, double target, double max_step) {
  return current + std::clamp(target - current, -max_step, max_step);
}

// Draws the robot's true geometry around the nominal one (odometry_errors), once per run.
RobotConfig draw_true_robot(const SimConfig& config, std::mt19937& rng) {
  RobotConfig robot = config.robot;
  const OdometryErrorsConfig& e = config.odometry_errors;
  if (!e.enabled) return robot;
  std::normal_distribution<double> gauss(0.0, 1.0);
  robot.left_circumference *= 1.0 + e.circumference_error * gauss(rng);
  robot.right_circumference *= 1.0 + e.circumference_error * gauss(rng);
  robot.wheelbase *= 1.0 + e.wheelbase_error * gauss(rng);
  return robot;
}

}  // namespace

std::vector<CommandStep> SimConfig::command_steps() const {
  std::vector<CommandStep> steps;
  for (size_t i = 0; i + 2 < commands.size(); i += 3)
    steps.push_back({commands[i], commands[i + 1], commands[i + 2]});
  return steps;
}

Simulation::Simulation(World world, SimConfig config)
    : world_(std::move(world)),
      config_(std::move(config)),
      rng_(static_cast<uint32_t>(config_.seed)),
      robot_(draw_true_robot(config_, rng_)),
      mount_(config_.lidar.mount_x, config_.lidar.mount_y, config_.lidar.mount_theta),
      physics_dt_us_(static_cast<int64_t>(std::llround(1e6 / config_.physics_rate))),
      encoder_period_us_(static_cast<int64_t>(std::llround(1e6 / config_.odometry_rate))) {
  pose_ = config_.start.size() == 3 ? Pose2(config_.start[0], config_.start[1], config_.start[2])
                                    : world_.start;
  scan_.sensor = "sim_" + config_.lidar.model;
  scan_.range_min = static_cast<float>(config_.lidar.range_min);
  scan_.range_max = static_cast<float>(config_.lidar.range_max);
  scan_.sensor_pose = mount_;
  if (config_.robot.base == "omni") omni_.emplace(config_.robot.omni_radius);
  if (config_.imu.enabled) imu_.emplace(config_.imu, config_.seed);
  if (config_.depth_camera.enabled) depth_camera_.emplace(config_.depth_camera, config_.seed);
}

void Simulation::set_command(double v, double omega, double vy) {
  const auto& r = config_.robot;
  cmd_v_ = std::isfinite(v) ? std::clamp(v, -r.max_speed, r.max_speed) : 0.0;
  cmd_vy_ = omni_ && std::isfinite(vy) ? std::clamp(vy, -r.max_speed, r.max_speed) : 0.0;
  cmd_omega_ = std::isfinite(omega) ? std::clamp(omega, -r.max_omega, r.max_omega) : 0.0;
}

void Simulation::set_wheel_speeds(double left, double right) {
  external_wheels_ = true;
  left_speed_ = std::isfinite(left) ? left : 0.0;
  right_speed_ = std::isfinite(right) ? right : 0.0;
}

void Simulation::step(int64_t dt_us, StepOutput& out) {
  const int64_t end = utime_ + dt_us;
  while (utime_ + physics_dt_us_ <= end) physics_step(to_seconds(physics_dt_us_), out);
}

// The motors turn at the rates the nominal geometry asks for; the true wheels turn that into
// ground speed.
void Simulation::move_wheels(double dt) {
  if (external_wheels_) return;
  const RobotConfig& nominal = config_.robot;
  const double b = nominal.wheelbase;
  const double step = nominal.max_accel * dt;
  const double left_scale = robot_.left_circumference / nominal.left_circumference;
  const double right_scale = robot_.right_circumference / nominal.right_circumference;
  left_speed_ = approach(left_speed_, (cmd_v_ - cmd_omega_ * b / 2.0) * left_scale, step);
  right_speed_ = approach(right_speed_, (cmd_v_ + cmd_omega_ * b / 2.0) * right_scale, step);
}

// A slipping wheel turns `metres` further than the ground it covers.
void Simulation::slip_wheel(bool left, double metres) {
  if (external_wheels_)
    (left ? left_ground_loss_ : right_ground_loss_) += metres;
  else
    (left ? left_travel_ : right_travel_) +=
        std::copysign(metres, left ? left_speed_ : right_speed_);
}

void Simulation::slip_at_random(double dl, double dr) {
  const OdometryErrorsConfig& e = config_.odometry_errors;
  if (!e.enabled || e.slips_per_m <= 0.0) return;
  for (const auto& [left, d] : {std::pair{true, dl}, std::pair{false, dr}}) {
    if (uniform_(rng_) >= e.slips_per_m * std::abs(d)) continue;
    slip_wheel(left, std::abs(e.slip_distance * gauss_(rng_)));
    ++slips_;
  }
}

void Simulation::stall_at_random() {
  const OdometryErrorsConfig& e = config_.odometry_errors;
  if (!e.enabled || feedback_stalled()) return;
  if (uniform_(rng_) >= e.stalls_per_s / config_.odometry_rate) return;
  const double seconds = 0.1 + uniform_(rng_) * (e.stall_max - 0.1);
  stalled_until_us_ = utime_ + to_microseconds(seconds);
  ++stalls_;
}

void Simulation::cross_cable(const Pose2& before, const Pose2& after) {
  if (!config_.cable.enabled) return;
  const Eigen::Vector2d a(config_.cable.from[0], config_.cable.from[1]);
  const Eigen::Vector2d c(config_.cable.to[0], config_.cable.to[1]);
  const double half = robot_.wheelbase / 2.0;
  // A wheel crossing the cable spins a little without moving the robot.
  if (segments_cross(before.transform({0, half}), after.transform({0, half}), a, c))
    slip_wheel(true, config_.cable.slip);
  if (segments_cross(before.transform({0, -half}), after.transform({0, -half}), a, c))
    slip_wheel(false, config_.cable.slip);
}

// The person walks on unless the robot stands within yield_distance ahead of them; kept waiting
// give_way_after, they turn back.
void Simulation::walk_person(double dt) {
  const PersonConfig& p = config_.person;
  Eigen::Vector2d heading;
  const auto at = person_after(p, person_walked_, &heading);
  if (!at) return;
  if (p.yield_distance > 0.0) {
    const Eigen::Vector2d to_robot = pose_.translation() - at->centre;
    const double gap = to_robot.norm() - at->radius - config_.robot.radius;
    if (gap < p.yield_distance && to_robot.dot(person_direction_ * heading) > 0.0) {
      person_waited_ += dt;
      if (p.give_way_after > 0.0 && person_waited_ >= p.give_way_after) {
        person_direction_ = -person_direction_;
        person_waited_ = 0.0;
      }
      return;
    }
  }
  person_waited_ = 0.0;
  person_walked_ += person_direction_ * p.speed * dt;
  person_distance_ += p.speed * dt;
  if (p.walk_distance > 0.0 && person_distance_ > p.walk_distance) person_walked_ = NAN;  // left
}

Pose2 Simulation::drive_differential(double dt, double& dl, double& dr) {
  move_wheels(dt);
  const auto slip = [](double d, double& loss) {
    const double taken = std::min(std::abs(d), loss);
    loss -= taken;
    return d - std::copysign(taken, d);
  };
  dl = slip(left_speed_ * dt, left_ground_loss_);
  dr = slip(right_speed_ * dt, right_ground_loss_);
  body_v_ = (left_speed_ + right_speed_) / 2.0;
  body_omega_ = (right_speed_ - left_speed_) / robot_.wheelbase;
  return drive_wheels(pose_, dl, dr, robot_.wheelbase);
}

// The wheels follow the command together, the one with the most to change at max_accel (so
// the body's velocity changes along a straight line and does not swerve); the body moves as
// the three wheel speeds drive it.
Pose2 Simulation::drive_omni(double dt) {
  const Eigen::Vector3d change = omni_->wheel_speeds({cmd_v_, cmd_vy_, cmd_omega_}) - omni_speeds_;
  const double largest = change.cwiseAbs().maxCoeff();
  const double step = config_.robot.max_accel * dt;
  omni_speeds_ += largest > step ? change * (step / largest) : change;
  const Eigen::Vector3d twist = omni_->twist(omni_speeds_);
  body_v_ = twist(0);
  body_omega_ = twist(2);
  return twist_step(pose_, twist(0), twist(1), twist(2), dt);
}

void Simulation::physics_step(double dt, StepOutput& out) {
  const int64_t t0 = utime_;
  const int64_t t1 = utime_ + physics_dt_us_;
  double dl = 0.0, dr = 0.0;
  const Pose2 before = pose_;
  Pose2 after = omni_ ? drive_omni(dt) : drive_differential(dt, dl, dr);
  person_walked_before_ = person_walked_;
  walk_person(dt);
  const auto walking = person();
  const Circle* moving = walking ? &*walking : nullptr;
  const double clearance_after = world_.clearance(after.translation(), moving);
  const bool touching = clearance_after < config_.robot.radius;
  if (touching && !in_collision_) ++collisions_;
  if (touching && clearance_after < world_.clearance(before.translation(), moving)) {
    // Pressing on: the footprint stops at the obstacle, the wheels spin; turning on the spot
    // and backing off still work (the round footprint can always turn).
    after = Pose2(before.x, before.y, after.theta);
  } else if (!omni_) {
    cross_cable(before, after);
    slip_at_random(dl, dr);
  }
  // One contact is one collision: it ends only 1 cm clear, so sliding along a wall counts once.
  in_collision_ = touching || (in_collision_ && clearance_after < config_.robot.radius + 0.01);
  left_travel_ += dl;
  right_travel_ += dr;
  sample_lidar(before, after, t0, t1, out);
  pose_ = after;
  utime_ = t1;
  if (imu_) {
    // The body's motion over the step as it really was (slips and contact included).
    const double turn = wrap_angle(after.theta - before.theta);
    const Eigen::Vector2d moved = after.translation() - before.translation();
    const double mid = before.theta + 0.5 * turn;
    const double v = (moved.x() * std::cos(mid) + moved.y() * std::sin(mid)) / dt;
    const double omega = turn / dt;
    ImuReading reading;
    if (imu_->sample(utime_, dt, omega, v, v - imu_v_, reading)) out.imu.push_back(reading);
    imu_v_ = v;
  }
  if (depth_camera_) {
    DepthImage frame;
    if (depth_camera_->sample(utime_, world_, pose_, moving, frame))
      out.depth.push_back(std::move(frame));
  }
  if (!omni_) read_encoders(out);
  out.truth.push_back({utime_, pose_, body_v_, body_omega_, in_collision_});
}

void Simulation::read_encoders(StepOutput& out) {
  while (next_encoder_us_ <= utime_) {
    left_travel_ += config_.robot.encoder_noise * gauss_(rng_);
    right_travel_ += config_.robot.encoder_noise * gauss_(rng_);
    stall_at_random();
    if (!feedback_stalled()) last_reading_ = encoder_reading();
    last_reading_.utime = next_encoder_us_;
    out.encoders.push_back(last_reading_);
    next_encoder_us_ += encoder_period_us_;
  }
}

EncoderReading Simulation::encoder_reading() const {
  const double states = robot_.encoder_states_per_turn;
  EncoderReading r;
  r.left_turns = std::floor(left_travel_ / robot_.left_circumference * states) / states;
  r.right_turns = std::floor(right_travel_ / robot_.right_circumference * states) / states;
  r.left_velocity = left_speed_ / robot_.left_circumference;
  r.right_velocity = right_speed_ / robot_.right_circumference;
  return r;
}

std::optional<Circle> Simulation::person() const {
  return person_after(config_.person, person_walked_);
}

void Simulation::sample_lidar(const Pose2& from, const Pose2& to, int64_t t0, int64_t t1,
                              StepOutput& out) {
  const auto& l = config_.lidar;
  const double rate = l.samples_per_turn * l.rotation_hz;  // samples per second
  for (;;) {
    const auto t = to_microseconds(static_cast<double>(lidar_sample_) / rate);
    if (t >= t1) break;
    const uint64_t k = lidar_sample_ % static_cast<uint64_t>(l.samples_per_turn);
    if (k == 0) {
      if (!scan_.ranges.empty()) {
        scan_.scan_duration = static_cast<float>(to_seconds(t - scan_.utime));
        out.scans.push_back(scan_);
      }
      scan_.clear();
      scan_.utime = t;
    }
    ++lidar_sample_;
    if (t < t0) continue;
    // The turret turns clockwise, as an RPLIDAR's does; angles are counter-clockwise.
    const double angle = wrap_angle(-2.0 * M_PI * static_cast<double>(k) / l.samples_per_turn);
    const double f = static_cast<double>(t - t0) / static_cast<double>(t1 - t0);
    const Pose2 sensor = interpolate(from, to, f) * mount_;
    const double jitter = l.angle_jitter * gauss_(rng_);
    const auto person = person_after(
        config_.person, person_walked_before_ + f * (person_walked_ - person_walked_before_));
    const auto hit = world_.cast(sensor.translation(), sensor.theta + angle + jitter, l.range_max,
                                 person ? &*person : nullptr);
    const bool dropped = uniform_(rng_) < l.dropout;
    if (!hit || dropped) continue;
    const double range = *hit + l.noise_sigma(*hit) * gauss_(rng_);
    if (range < l.range_min || range > l.range_max) continue;
    scan_.push_back(static_cast<float>(range), static_cast<float>(angle), 200);
  }
}

}  // namespace slamnav::sim
