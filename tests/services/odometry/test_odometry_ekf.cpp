// The fusion filter against what it is for: the gyro's bias learnt while standing, a slipping
// wheel outvoted by the gyro, turns followed without lag, and the circle test with a cable
// under one wheel, in the simulator with its IMU model.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "base/odometry.hpp"
#include "odometry/odometry_ekf.hpp"
#include "odometry/visual_odometry.hpp"
#include "sim/simulation.hpp"
#include "slamnav/common/config.hpp"

namespace slamnav::odometry {
namespace {

constexpr double kWheelbase = 0.5;

// Wheel readings of a robot driving (v, omega) exactly, at 50 Hz, from `from` for `seconds`;
// `slip` (m) is added to the right wheel's count at `slip_at` s.
struct WheelDriver {
  base::DiffDriveOdometry odometry{kWheelbase};
  double left = 0.0, right = 0.0;
  int64_t utime = 1'000'000;
  WheelOdometry step(double v, double omega, double dt = 0.02, double slip = 0.0) {
    left += (v - omega * kWheelbase / 2.0) * dt;
    right += (v + omega * kWheelbase / 2.0) * dt + slip;
    utime += static_cast<int64_t>(std::llround(dt * 1e6));
    odometry.update(left, right, 0.0, 0.0, utime);
    return odometry.state();
  }
};

TEST(OdometryEkf, StandingStillTheGyrosBiasIsLearntAndTheHeadingHolds) {
  OdometryEkf ekf{FusionConfig{}};
  WheelDriver wheels;
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.003);
  const double bias = 0.01;
  for (int i = 0; i < 500; ++i) {  // 10 s
    const WheelOdometry w = wheels.step(0.0, 0.0);
    ekf.add_wheels(w);
    ekf.add_gyro(w.utime + 5'000, bias + noise(rng));
    ekf.add_gyro(w.utime + 15'000, bias + noise(rng));
  }
  EXPECT_NEAR(ekf.gyro_bias(), bias, 0.001);
  EXPECT_LT(std::abs(ekf.pose().theta), 0.001) << "the bias did not turn the standing robot";
}

// Driving straight, the right wheel counts 1 cm it did not travel (a cable, a bump): the
// wheels alone turn 0.02 rad, the gyro saw nothing.
TEST(OdometryEkf, ASlippingWheelIsOutvotedByTheGyro) {
  OdometryEkf ekf{FusionConfig{}};
  WheelDriver wheels;
  std::mt19937 rng(4);
  std::normal_distribution<double> noise(0.0, 0.003);
  WheelOdometry w;
  for (int i = 0; i < 500; ++i) {
    w = wheels.step(0.2, 0.0, 0.02, i == 250 ? 0.01 : 0.0);
    ekf.add_wheels(w);
    ekf.add_gyro(w.utime + 10'000, noise(rng));
  }
  EXPECT_NEAR(w.pose.theta, 0.02, 1e-3) << "the wheels alone";
  EXPECT_LT(std::abs(ekf.pose().theta), 0.002) << "fused";
  EXPECT_GE(ekf.counts().wheel_outliers, 1);
  EXPECT_NEAR(ekf.pose().x, 2.0, 0.02);
}

// A quarter turn on the spot and on an arc: the fused heading follows the wheels and the gyro
// where they agree.
TEST(OdometryEkf, TurnsAreFollowedWithoutLag) {
  OdometryEkf ekf{FusionConfig{}};
  WheelDriver wheels;
  WheelOdometry w;
  double truth = 0.0;
  const auto drive = [&](double v, double omega, int steps) {
    for (int i = 0; i < steps; ++i) {
      w = wheels.step(v, omega);
      truth += omega * 0.02;
      ekf.add_wheels(w);
      ekf.add_gyro(w.utime + 10'000, omega);
      EXPECT_LT(std::abs(wrap_angle(ekf.pose().theta - truth)), 0.01) << "at " << w.utime;
    }
  };
  drive(0.0, 0.5, static_cast<int>(M_PI / 2 / 0.5 / 0.02));
  drive(0.2, 0.2, 200);
  drive(0.0, 0.0, 50);
  EXPECT_LT(std::abs(wrap_angle(ekf.pose().theta - truth)), 0.005);
  EXPECT_LT((ekf.pose().translation() - w.pose.translation()).norm(), 0.01);
}

// With no gyro (none configured, or it died) the fused odometry is the wheels'.
TEST(OdometryEkf, WithoutAGyroItIsTheWheelOdometry) {
  OdometryEkf ekf{FusionConfig{}};
  WheelDriver wheels;
  WheelOdometry w;
  for (int i = 0; i < 300; ++i) {
    w = wheels.step(0.2, i < 150 ? 0.4 : -0.1, 0.02, i == 200 ? 0.01 : 0.0);
    ekf.add_wheels(w);
  }
  EXPECT_NEAR(wrap_angle(ekf.pose().theta - w.pose.theta), 0.0, 1e-9);
  EXPECT_LT((ekf.pose().translation() - w.pose.translation()).norm(), 1e-9);
  EXPECT_EQ(ekf.counts().wheel_outliers, 0);
}

// Visual odometry's steps as VisualOdometry gives them: a frame every 0.1 s, a keyframe every
// fifth, ending an increment that turned `turn` with sigma `sigma`.
struct VisualDriver {
  int frames = 0;
  int64_t keyframe = 0;
  VisualStep step(int64_t utime, double turn, double sigma = 0.002) {
    VisualStep s;
    if (frames++ % 5 != 0) {
      s.keyframe_utime = keyframe;
      return s;
    }
    if (keyframe != 0) {
      VisualIncrement inc;
      inc.from_utime = keyframe;
      inc.to_utime = utime;
      inc.motion = Pose2(0.1, 0.0, turn);
      inc.covariance = Eigen::Vector3d(1e-4, 1e-4, sigma * sigma).asDiagonal();
      s.increment = inc;
    }
    keyframe = s.keyframe_utime = utime;
    return s;
  }
};

// Driving straight with no gyro, one wheel counts `slip` m it did not travel: the wheels turn
// by slip / wheelbase, what the camera saw did not turn.
OdometryEkf slip_without_a_gyro(double slip, WheelOdometry& w) {
  OdometryEkf ekf{FusionConfig{}};
  WheelDriver wheels;
  VisualDriver camera;
  for (int i = 0; i < 500; ++i) {
    w = wheels.step(0.2, 0.0, 0.02, i == 250 ? slip : 0.0);
    ekf.add_wheels(w);
    if (i % 5 == 0) ekf.add_frame(w.utime, camera.step(w.utime, 0.0));
  }
  return ekf;
}

TEST(OdometryEkf, WithNoGyroTheVisualTurnsUndoAWheelSlip) {
  WheelOdometry w;
  const OdometryEkf ekf = slip_without_a_gyro(0.01, w);
  EXPECT_NEAR(w.pose.theta, 0.02, 1e-3) << "the wheels alone";
  EXPECT_LT(std::abs(ekf.pose().theta), 0.003) << "fused";
  EXPECT_EQ(ekf.counts().visual_turns, 19) << "every increment: 100 frames, a keyframe in 5";
}

TEST(OdometryEkf, WithNoGyroAnExactVisualTurnFarFromTheWheelsIsTakenAsASlip) {
  WheelOdometry w;
  const OdometryEkf ekf = slip_without_a_gyro(0.05, w);  // 0.1 rad: beyond the gate
  EXPECT_NEAR(w.pose.theta, 0.1, 1e-3);
  EXPECT_LT(std::abs(ekf.pose().theta), 0.005);
  EXPECT_EQ(ekf.counts().visual_slips, 1);
}

TEST(OdometryEkf, WithAGyroAVisualTurnItContradictsIsNotUsed) {
  OdometryEkf ekf{FusionConfig{}};
  WheelDriver wheels;
  VisualDriver camera;
  WheelOdometry w;
  for (int i = 0; i < 500; ++i) {
    w = wheels.step(0.2, 0.0);
    ekf.add_wheels(w);
    ekf.add_gyro(w.utime + 10'000, 0.0);
    // One wrong match: a 0.1 rad turn that never was.
    if (i % 5 == 0) ekf.add_frame(w.utime, camera.step(w.utime, i == 250 ? 0.1 : 0.0));
  }
  EXPECT_LT(std::abs(ekf.pose().theta), 0.002);
  EXPECT_EQ(ekf.counts().visual_outliers, 1);
  EXPECT_EQ(ekf.counts().visual_slips, 0);
}

TEST(OdometryEkf, AnIncrementFromAnotherKeyframeThanTheClonesIsNotUsed) {
  OdometryEkf ekf{FusionConfig{}};
  WheelDriver wheels;
  WheelOdometry w = wheels.step(0.2, 0.0);
  ekf.add_wheels(w);
  VisualStep first;
  first.keyframe_utime = w.utime;
  ekf.add_frame(w.utime, first);
  w = wheels.step(0.2, 0.0);
  ekf.add_wheels(w);
  VisualStep other;
  other.keyframe_utime = w.utime;
  other.increment = VisualIncrement{w.utime - 5'000'000, w.utime, Pose2(0.1, 0.0, 0.5),
                                    Eigen::Matrix3d::Identity() * 1e-6};
  ekf.add_frame(w.utime, other);
  EXPECT_NEAR(ekf.pose().theta, 0.0, 1e-9);
  EXPECT_EQ(ekf.counts().visual_turns + ekf.counts().visual_outliers, 0);
}

// The circle test (deploy/scenarios/circle_10_laps.yaml) with its cable under the outer
// wheel's track only, so each crossing turns the wheel odometry by slip / wheelbase, and the
// simulated IMU or depth camera (or both) on: the mean heading error at the stops, wheels
// alone and fused.
struct StopHeadingErrors {
  double wheels = 0.0, fused = 0.0;
  FusionCounts counts;
};

struct Sources {
  bool gyro = true;
  bool depth = false;
  int laps = 10;
};

StopHeadingErrors circle_with_cable_under_one_wheel(int seed, const Sources& sources = {}) {
  sim::SimConfig config =
      config::load_file<sim::SimConfig>(SLAMNAV_SCENARIOS "/circle_10_laps.yaml");
  config.seed = seed;
  config.cable.from = {2.0, 7.1};  // the outer wheel passes y = 7.26, the inner 6.74
  config.cable.to = {2.0, 7.4};
  config.imu.enabled = sources.gyro;
  config.depth_camera.enabled = sources.depth;
  sim::Simulation sim(sim::builtin_world(config.world), config);
  base::DiffDriveOdometry wheels(config.robot.wheelbase);
  OdometryEkf ekf{FusionConfig{}};
  VisualOdometryConfig vo_config;
  vo_config.enabled = true;
  VisualOdometry vo(vo_config);
  const double start = sim.pose().theta;
  StopHeadingErrors errors;
  int stops = 0;
  for (const sim::CommandStep& c : config.command_steps()) {
    if (stops == sources.laps) break;
    sim.set_command(c.v, c.omega);
    const auto steps = static_cast<int>(std::llround(c.duration / 0.01));
    for (int i = 0; i < steps; ++i) {
      sim::StepOutput out;
      sim.step(10'000, out);
      for (const auto& e : out.encoders) {
        wheels.update(e.left_turns * config.robot.left_circumference,
                      e.right_turns * config.robot.right_circumference, 0.0, 0.0, e.utime);
        ekf.add_wheels(wheels.state());
      }
      for (const auto& g : out.imu) ekf.add_gyro(g.utime, g.gyro_z);
      for (const auto& frame : out.depth) ekf.add_frame(frame.utime, vo.add(frame));
    }
    if (c.v != 0.0 || c.omega != 0.0) continue;
    const double truth = wrap_angle(sim.pose().theta - start);
    errors.wheels += std::abs(wrap_angle(wheels.state().pose.theta - truth));
    errors.fused += std::abs(wrap_angle(ekf.pose().theta - truth));
    ++stops;
  }
  EXPECT_EQ(stops, sources.laps);
  errors.wheels /= stops;
  errors.fused /= stops;
  errors.counts = ekf.counts();
  std::printf(
      "circle, cable under one wheel, seed %d, %s%s: mean heading error at %d stops %.4f rad "
      "wheels, %.4f rad fused; %ld wheel turns gated, %ld visual turns used, %ld gated\n",
      seed, sources.gyro ? "gyro " : "", sources.depth ? "depth" : "", stops, errors.wheels,
      errors.fused, errors.counts.wheel_outliers, errors.counts.visual_turns,
      errors.counts.visual_outliers);
  return errors;
}

TEST(OdometryEkf, TheCircleTestWithACableUnderOneWheel) {
  for (int seed = 1; seed <= 3; ++seed) {
    const StopHeadingErrors e = circle_with_cable_under_one_wheel(seed);
    EXPECT_GT(e.wheels, 0.03) << "seed " << seed << ": the wheels alone drift";
    EXPECT_LE(e.fused, e.wheels / 3.0) << "seed " << seed;
    EXPECT_LT(e.fused, 0.02) << "seed " << seed;
  }
}

// The same with the depth camera's visual odometry as well, three laps: its turns are used
// (the gyro gates the few wrong ones) and the heading stays within the gyro's alone's order
// (docs/odometry.md has both, seeds 1-4).
TEST(OdometryEkf, TheCircleTestWithTheGyroAndTheDepthCamera) {
  const StopHeadingErrors e = circle_with_cable_under_one_wheel(1, {true, true, 3});
  EXPECT_GT(e.wheels, 0.03) << "the wheels alone drift";
  EXPECT_LE(e.fused, e.wheels / 3.0);
  EXPECT_LT(e.fused, 0.01);
  EXPECT_GT(e.counts.visual_turns, 100) << "of some 180 increments in three laps";
}

}  // namespace
}  // namespace slamnav::odometry
