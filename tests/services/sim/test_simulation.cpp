#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <utility>

#include "sim/simulation.hpp"

using namespace slamnav::sim;

namespace {

SimConfig quiet() {
  SimConfig c;
  c.robot.encoder_noise = 0.0;
  c.lidar.range_noise = 0.0;
  c.lidar.dropout = 0.0;
  c.lidar.angle_jitter = 0.0;
  return c;
}

// A quiet robot at the origin in open space, with a cable across its path at x = 2 m.
SimConfig with_cable_at_two_metres() {
  SimConfig c = quiet();
  c.start = {0, 0, 0};
  c.cable.enabled = true;
  c.cable.from = {2.0, -1.0};
  c.cable.to = {2.0, 1.0};
  c.cable.slip = 0.01;
  return c;
}

World open_space() {
  World w;
  w.box(-50, -50, 50, 50);
  return w;
}

StepOutput run(Simulation& s, double seconds) {
  StepOutput out;
  s.step(static_cast<int64_t>(seconds * 1e6), out);
  return out;
}

}  // namespace

TEST(Simulation, ConstantCommandDrivesTheExpectedArc) {
  SimConfig c = quiet();
  c.start = {2.0, 2.0, 0.0};
  Simulation s(open_space(), c);
  s.set_command(0.2, 0.2);  // radius 1 m
  const auto out = run(s, 12.0);
  // After the motors reached the command (0.5 s), samples lie on a circle of radius 1 m.
  const auto& a = out.truth[static_cast<size_t>(2.0 * c.physics_rate)];
  const auto& b = out.truth.back();
  EXPECT_NEAR(a.v, 0.2, 1e-9);
  EXPECT_NEAR(a.omega, 0.2, 1e-9);
  const double turned = slamnav::wrap_angle(b.pose.theta - a.pose.theta);
  const double chord = (b.pose.translation() - a.pose.translation()).norm();
  EXPECT_NEAR(chord, 2.0 * 1.0 * std::sin(std::abs(turned) / 2.0), 1e-6);
  EXPECT_NEAR(std::abs(turned), 0.2 * (b.utime - a.utime) * 1e-6, 1e-6);
}

TEST(Simulation, SameSeedSameRunOtherSeedOtherNoise) {
  SimConfig c;
  c.world = "small_room";
  auto go = [](SimConfig cfg) {
    Simulation s(small_room_world(), cfg);
    s.set_command(0.15, 0.1);
    return run(s, 5.0);
  };
  const auto a = go(c);
  const auto b = go(c);
  ASSERT_EQ(a.truth.size(), b.truth.size());
  ASSERT_EQ(a.scans.size(), b.scans.size());
  EXPECT_DOUBLE_EQ(a.truth.back().pose.x, b.truth.back().pose.x);
  EXPECT_EQ(a.scans.back().ranges, b.scans.back().ranges);
  c.seed = 2;
  const auto d = go(c);
  EXPECT_DOUBLE_EQ(d.truth.back().pose.x, a.truth.back().pose.x)
      << "noise is in the sensors, not the motion";
  EXPECT_NE(d.scans.back().ranges, a.scans.back().ranges);
}

// The IMU reads the true yaw rate plus its bias at its rate, and turning it on changes no
// other draw of the run.
TEST(Simulation, TheImuReadsTheTrueRatePlusItsBiasAndChangesNothingElse) {
  SimConfig c;
  c.world = "small_room";
  c.start = {0.0, 0.0, 0.0};
  const auto go = [](SimConfig cfg) {
    Simulation s(small_room_world(), cfg);
    s.set_command(0.0, 0.5);
    return std::pair{run(s, 5.0), s.gyro_bias()};
  };
  const auto [without, no_bias] = go(c);
  EXPECT_TRUE(without.imu.empty());
  EXPECT_EQ(no_bias, 0.0);
  c.imu.enabled = true;
  const auto [with, bias] = go(c);
  ASSERT_EQ(with.imu.size(), 500u) << "100 Hz for 5 s";
  EXPECT_EQ(with.encoders.size(), without.encoders.size());
  EXPECT_EQ(with.encoders.back().left_turns, without.encoders.back().left_turns);
  EXPECT_EQ(with.scans.back().ranges, without.scans.back().ranges);
  EXPECT_NE(bias, 0.0);
  // Turning on the spot at 0.5 rad/s once the motors are there (after 1 s).
  double sum = 0.0;
  for (size_t i = 100; i < with.imu.size(); ++i) sum += with.imu[i].gyro_z - 0.5;
  EXPECT_NEAR(sum / static_cast<double>(with.imu.size() - 100), bias, 0.001);
}

TEST(Simulation, EncoderErrorIsUnbiasedQuantisedAndGrowsAsARandomWalk) {
  // 20 seeded 10 m straight runs: encoder distance (turns x true circumference) minus truth.
  std::vector<double> errors;
  size_t readings = 0;
  for (int seed = 1; seed <= 20; ++seed) {
    SimConfig c;
    c.seed = seed;
    c.start = {0, 0, 0};
    Simulation s(open_space(), c);
    s.set_command(0.2, 0.0);
    const auto out = run(s, 50.0);
    readings = out.encoders.size();
    for (const auto& e : out.encoders) {
      ASSERT_NEAR(e.left_turns * 90.0, std::round(e.left_turns * 90.0), 1e-9) << "1/90 turn steps";
    }
    const double truth = out.truth.back().pose.x;
    errors.push_back(out.encoders.back().left_turns * c.robot.left_circumference - truth);
  }
  const double mean = std::accumulate(errors.begin(), errors.end(), 0.0) / errors.size();
  double var = 0.0;
  for (double e : errors) var += (e - mean) * (e - mean);
  const double sigma = std::sqrt(var / (errors.size() - 1));
  const double expected_sigma = 0.0005 * std::sqrt(static_cast<double>(readings));  // ~0.025 m
  EXPECT_NEAR(sigma, expected_sigma, expected_sigma * 0.6);
  // Quantisation floors by up to one state (5.6 mm) on top of the random walk.
  EXPECT_NEAR(mean, -0.0028, 3.0 * expected_sigma / std::sqrt(20.0) + 0.003);
}

TEST(Simulation, TheCableMakesBothWheelsSlip) {
  const SimConfig c = with_cable_at_two_metres();
  Simulation s(open_space(), c);
  s.set_command(0.2, 0.0);
  const auto out = run(s, 20.0);
  const double truth = out.truth.back().pose.x;
  const double left = out.encoders.back().left_turns * c.robot.left_circumference;
  EXPECT_NEAR(left - truth, 0.01, 0.006) << "one slip, less the quantisation";
}

TEST(Simulation, DrivingIntoAWallIsOneCollisionAndTheRobotStops) {
  SimConfig c = quiet();
  c.start = {1.0, 2.0, 0.0};
  Simulation s(small_room_world(), c);
  s.set_command(0.2, 0.0);
  const auto out = run(s, 30.0);
  EXPECT_EQ(s.collisions(), 1);
  EXPECT_TRUE(s.in_collision());
  EXPECT_LT(s.pose().x, 6.0 - 0.3 + 0.01) << "the footprint stops at the wall";
  // It can back off out of the contact; that is no new collision.
  const double at_wall = s.pose().x;
  s.set_command(-0.1, 0.0);
  run(s, 5.0);
  EXPECT_LT(s.pose().x, at_wall - 0.2);
  EXPECT_FALSE(s.in_collision());
  EXPECT_EQ(s.collisions(), 1);
}

TEST(Simulation, ScansMatchTheWorldFromTheSensor) {
  SimConfig c = quiet();
  c.start = {1.0, 1.0, 0.3};
  const World w = small_room_world();
  Simulation s(w, c);
  const auto out = run(s, 1.05);
  ASSERT_GE(out.scans.size(), 9u);
  const auto& scan = out.scans[3];
  EXPECT_EQ(scan.size(), 650u);
  EXPECT_NEAR(scan.scan_duration, 0.1, 0.002);
  for (size_t i = 0; i < scan.size(); i += 13) {
    const auto expected = w.cast({1.0, 1.0}, 0.3 + scan.angles[i], 25.0);
    ASSERT_TRUE(expected);
    EXPECT_NEAR(scan.ranges[i], *expected, 1e-5) << i;
  }
  EXPECT_GT(scan.angles[1], -0.02) << "first samples sweep clockwise from 0";
  EXPECT_LT(scan.angles[1], 0.0);
}

TEST(Simulation, WithEmulatedMotorsTheCableCostsGroundNotCounts) {
  Simulation s(open_space(), with_cable_at_two_metres());
  StepOutput out;
  for (int i = 0; i < 4000; ++i) {  // 20 s at 200 Hz, wheels driven from outside at 0.2 m/s
    s.set_wheel_speeds(0.2, 0.2);
    s.step(5000, out);
  }
  EXPECT_NEAR(s.pose().x, 0.2 * 20.0 - 0.01, 1e-6) << "both wheels slipped 1 cm on the cable";
}

TEST(Simulation, AWalkingPersonIsSeenWhereTheyAreAtEachScan) {
  SimConfig c = quiet();
  c.start = {1.0, 1.0, 0.0};
  c.person.enabled = true;
  c.person.path = {3.0, 0.5, 3.0, 3.5};  // across the small room, north and back
  c.person.speed = 1.0;
  const World w = small_room_world();
  Simulation s(w, c);
  const auto out = run(s, 3.0);
  int seen_moving = 0;
  for (const auto& scan : out.scans) {
    // The sample pointing straight east (angle 0) of each scan, taken at the scan's start.
    const auto person = person_at(c.person, scan.utime);
    ASSERT_TRUE(person);
    const auto expected = w.cast({1.0, 1.0}, 0.0, 25.0, &*person);
    ASSERT_TRUE(expected);
    EXPECT_NEAR(scan.ranges[0], *expected, 1e-5);
    seen_moving += std::abs(*expected - *w.cast({1.0, 1.0}, 0.0, 25.0)) > 1e-6;
  }
  EXPECT_GT(seen_moving, 0) << "the person crossed the east beam in 3 s";
  EXPECT_LT(seen_moving, static_cast<int>(out.scans.size())) << "and walked on";
  // Back and forth: at 1 m/s over a 3 m path they are back at the start after 6 s.
  EXPECT_NEAR(person_at(c.person, 6'000'000)->centre.y(), 0.5, 1e-9);
  EXPECT_NEAR(person_at(c.person, 3'000'000)->centre.y(), 3.5, 1e-9);
}

TEST(Simulation, APersonWhoHasWalkedTheirDistanceHasLeftAndNoBeamMeetsThem) {
  SimConfig c = quiet();
  c.person.enabled = true;
  c.person.path = {3.0, 0.5, 3.0, 3.5};
  c.person.speed = 1.0;
  c.person.walk_distance = 4.0;  // north, and a metre back
  ASSERT_TRUE(person_at(c.person, 3'900'000));
  EXPECT_NEAR(person_at(c.person, 3'900'000)->centre.y(), 2.6, 1e-9);
  EXPECT_FALSE(person_at(c.person, 4'100'000)) << "gone after 4 m";
  const World w = small_room_world();
  Simulation s(w, c);
  const auto out = run(s, 6.0);
  int met = 0, seen = 0;
  for (const auto& scan : out.scans) {
    if (scan.utime < 2'000'000)
      seen += std::abs(scan.ranges[0] - *w.cast({1.0, 1.0}, 0.0, 25.0)) > 1e-5;
    if (scan.utime < 4'200'000) continue;
    met += std::abs(scan.ranges[0] - *w.cast({1.0, 1.0}, 0.0, 25.0)) > 1e-5;
  }
  EXPECT_GT(seen, 0) << "the east beam met them on their way north";
  EXPECT_EQ(met, 0) << "the east beam meets only the wall once they have left";
}

TEST(Simulation, AYieldingPersonWaitsForTheRobotAheadAndWalksOnWhenItHasGone) {
  SimConfig c = quiet();
  c.start = {1.0, 2.0, M_PI / 2};  // facing north, in the person's way
  c.person.enabled = true;
  c.person.path = {5.0, 2.0, 0.5, 2.0};  // west along y = 2, through the robot
  c.person.speed = 1.0;
  c.person.yield_distance = 0.5;
  const World w = small_room_world();
  Simulation s(w, c);
  StepOutput out;
  for (int i = 0; i < 2000; ++i) s.step(5000, out);  // 10 s standing still
  const auto waiting = person_after(c.person, s.person_walked());
  ASSERT_TRUE(waiting);
  const double gap =
      (waiting->centre - s.pose().translation()).norm() - waiting->radius - c.robot.radius;
  EXPECT_NEAR(gap, 0.5, 0.01) << "stopped half a metre short";
  EXPECT_EQ(s.collisions(), 0);
  for (int i = 0; i < 4000 && s.pose().y < 3.2; ++i) {  // north, out of the way
    s.set_command(0.2, 0.0);
    s.step(5000, out);
  }
  s.set_command(0.0, 0.0);
  ASSERT_GE(s.pose().y, 3.2);
  const double walked = s.person_walked();
  for (int i = 0; i < 200; ++i) s.step(5000, out);
  EXPECT_NEAR(s.person_walked() - walked, 1.0, 0.01) << "walking on at 1 m/s";
  EXPECT_EQ(s.collisions(), 0);
}

// A robot that stands in their way (as one waiting for them to pass a door would): after
// give_way_after of waiting the person turns back; without it they wait for ever.
TEST(Simulation, APersonKeptWaitingTurnsBackAfterGiveWayAfter) {
  SimConfig c = quiet();
  c.start = {1.0, 2.0, M_PI / 2};
  c.person.enabled = true;
  c.person.path = {5.0, 2.0, 0.5, 2.0};  // west along y = 2, to the robot
  c.person.speed = 1.0;
  c.person.yield_distance = 0.5;
  const World w = small_room_world();
  const auto person_x_at = [&](double give_way_after, double seconds) {
    SimConfig k = c;
    k.person.give_way_after = give_way_after;
    Simulation s(w, k);
    StepOutput out;
    for (int i = 0; i < static_cast<int>(seconds / 0.005); ++i) s.step(5000, out);
    EXPECT_EQ(s.collisions(), 0);
    const auto at = person_after(k.person, s.person_walked());
    return at ? at->centre.x() : NAN;
  };
  // They stop with half a metre between them and the robot (x = 2.0) after 3 s of walking.
  const double stop_x = 1.0 + c.robot.radius + 0.5 + c.person.radius;
  EXPECT_NEAR(person_x_at(2.0, 4.5), stop_x, 0.02) << "waiting";
  EXPECT_NEAR(person_x_at(2.0, 6.0), stop_x + 1.0, 0.02) << "2 s of waiting, then 1 s back east";
  EXPECT_NEAR(person_x_at(0.0, 6.0), stop_x, 0.02) << "without give_way_after: still waiting";
}

TEST(Simulation, TheRobotNeverExceedsItsMaximumSpeed) {
  SimConfig c = quiet();
  c.start = {0, 0, 0};
  Simulation s(open_space(), c);
  s.set_command(5.0, 0.0);
  const auto out = run(s, 5.0);
  for (const auto& t : out.truth) ASSERT_LE(t.v, 0.2 + 1e-12);
  EXPECT_NEAR(out.truth.back().v, 0.2, 1e-12);
}

namespace {

// odometry_errors on, with each of its errors off until a test turns it on.
SimConfig with_odometry_errors() {
  SimConfig c = quiet();
  c.start = {0, 0, 0};
  c.odometry_errors.enabled = true;
  c.odometry_errors.circumference_error = 0.0;
  c.odometry_errors.wheelbase_error = 0.0;
  c.odometry_errors.slips_per_m = 0.0;
  c.odometry_errors.stalls_per_s = 0.0;
  return c;
}

// Ground each wheel covered, from the true body motion.
std::pair<double, double> wheel_ground(const StepOutput& out, double wheelbase, double dt) {
  double left = 0.0, right = 0.0;
  for (const auto& t : out.truth) {
    left += (t.v - t.omega * wheelbase / 2.0) * dt;
    right += (t.v + t.omega * wheelbase / 2.0) * dt;
  }
  return {left, right};
}

}  // namespace

TEST(Simulation, OdometryErrorsDrawTheTrueGeometryOncePerSeed) {
  SimConfig c = quiet();
  c.odometry_errors.enabled = true;
  const Simulation a(open_space(), c);
  const Simulation b(open_space(), c);
  EXPECT_EQ(a.true_robot().wheelbase, b.true_robot().wheelbase);
  EXPECT_NE(a.true_robot().wheelbase, c.robot.wheelbase);
  EXPECT_NE(a.true_robot().left_circumference, c.robot.left_circumference);
  c.seed = 2;
  const Simulation other(open_space(), c);
  EXPECT_NE(other.true_robot().left_circumference, a.true_robot().left_circumference);
  c.odometry_errors.enabled = false;
  const Simulation nominal(open_space(), c);
  EXPECT_EQ(nominal.true_robot().wheelbase, c.robot.wheelbase);
  EXPECT_EQ(nominal.true_robot().right_circumference, c.robot.right_circumference);
}

TEST(Simulation, AWrongCircumferenceScalesWhatTheEncoderCountsMeanOnTheGround) {
  SimConfig c = with_odometry_errors();
  c.odometry_errors.circumference_error = 0.02;
  c.odometry_errors.wheelbase_error = 0.05;
  Simulation s(open_space(), c);
  s.set_command(0.2, 0.1);
  const auto out = run(s, 20.0);
  const auto [left, right] = wheel_ground(out, s.true_robot().wheelbase, 1.0 / c.physics_rate);
  // What the base computes from the counts with the nominal circumferences.
  const double left_odometry = out.encoders.back().left_turns * c.robot.left_circumference;
  const double right_odometry = out.encoders.back().right_turns * c.robot.right_circumference;
  EXPECT_NEAR(left_odometry / left, c.robot.left_circumference / s.true_robot().left_circumference,
              2e-3);
  EXPECT_NEAR(right_odometry / right,
              c.robot.right_circumference / s.true_robot().right_circumference, 2e-3);
}

TEST(Simulation, ASlippingWheelCountsGroundItDidNotCover) {
  SimConfig c = with_odometry_errors();
  c.odometry_errors.slips_per_m = 2.0;
  c.odometry_errors.slip_distance = 0.02;
  Simulation s(open_space(), c);
  s.set_command(0.2, 0.0);
  const auto out = run(s, 20.0);
  const auto [left, right] = wheel_ground(out, s.true_robot().wheelbase, 1.0 / c.physics_rate);
  const double counted = out.encoders.back().left_turns * c.robot.left_circumference +
                         out.encoders.back().right_turns * c.robot.right_circumference;
  EXPECT_GT(s.slips(), 2);
  EXPECT_GT(counted - (left + right), 0.02) << s.slips() << " slips";
}

TEST(Simulation, AStalledEncoderRepeatsItsReadingThenCatchesUpInOneStep) {
  SimConfig c = with_odometry_errors();
  c.odometry_errors.stalls_per_s = 1.0;
  c.odometry_errors.stall_max = 0.5;
  Simulation s(open_space(), c);
  s.set_command(0.2, 0.0);
  StepOutput out = run(s, 20.0);
  while (s.feedback_stalled()) s.step(5000, out);  // end on fresh feedback
  ASSERT_GT(s.stalls(), 3);
  const auto& e = out.encoders;
  // Ground the left wheel covered between two times, from the truth (the wheels go straight).
  const auto ground = [&](int64_t from, int64_t to) {
    double m = 0.0;
    for (const auto& t : out.truth)
      if (t.utime > from && t.utime <= to) m += t.v / c.physics_rate;
    return m;
  };
  int stalled_runs = 0;
  for (size_t i = 1; i < e.size(); ++i) {
    if (e[i].left_turns != e[i - 1].left_turns) continue;
    size_t end = i;
    while (end < e.size() && e[end].left_turns == e[i - 1].left_turns) ++end;
    if (end - i < 4) continue;  // hall-state quantisation repeats a count now and then
    ASSERT_LT(end, e.size());
    const double jump = (e[end].left_turns - e[i - 1].left_turns) * c.robot.left_circumference;
    EXPECT_NEAR(jump, ground(e[i - 1].utime, e[end].utime), 0.006) << "at reading " << i;
    ++stalled_runs;
    i = end;
  }
  // Back-to-back stalls read as one.
  EXPECT_LE(stalled_runs, s.stalls());
  EXPECT_GE(stalled_runs, s.stalls() / 2);
  const auto [left, right] = wheel_ground(out, s.true_robot().wheelbase, 1.0 / c.physics_rate);
  EXPECT_NEAR(e.back().left_turns * c.robot.left_circumference, left, 0.006) << "caught up";
}

TEST(OmniWheels, WheelSpeedsAndTwistAreInverses) {
  const OmniWheels wheels(0.15);
  const Eigen::Vector3d twist(0.2, -0.1, 0.7);
  EXPECT_LT((wheels.twist(wheels.wheel_speeds(twist)) - twist).norm(), 1e-12);
  // Sideways: wheel 0 (on the x axis) rolls the whole of it, the others half of it back.
  const Eigen::Vector3d sideways = wheels.wheel_speeds({0.0, 0.2, 0.0});
  EXPECT_NEAR(sideways(0), 0.2, 1e-12);
  EXPECT_NEAR(sideways(1), -0.1, 1e-12);
  EXPECT_NEAR(sideways(2), -0.1, 1e-12);
  // Turning on the spot: every wheel rolls R omega.
  EXPECT_LT((wheels.wheel_speeds({0.0, 0.0, 2.0}) - Eigen::Vector3d::Constant(0.3)).norm(), 1e-12);
}

TEST(Simulation, AnOmniBaseDrivesSidewaysAndHasNoEncoders) {
  SimConfig c = quiet();
  c.robot.base = "omni";
  c.start = {2.0, 2.0, M_PI / 2};
  Simulation s(open_space(), c);
  s.set_command(0.0, 0.0, 0.2);  // left of a robot heading +y is -x
  const auto out = run(s, 5.0);
  EXPECT_TRUE(out.encoders.empty());
  const auto& end = out.truth.back().pose;
  // 0.2 m/s reached at max_accel (0.5 m/s^2) after 0.4 s: 0.04 m lost on the way.
  EXPECT_NEAR(end.x, 2.0 - (0.2 * 5.0 - 0.04), 1e-3);
  EXPECT_NEAR(end.y, 2.0, 1e-9);
  EXPECT_NEAR(end.theta, M_PI / 2, 1e-9);
}

TEST(Simulation, ADifferentialDriveDoesNotMoveSideways) {
  SimConfig c = quiet();
  c.start = {2.0, 2.0, 0.0};
  Simulation s(open_space(), c);
  s.set_command(0.0, 0.0, 0.2);
  const auto out = run(s, 2.0);
  EXPECT_NEAR(out.truth.back().pose.y, 2.0, 1e-12);
  EXPECT_FALSE(out.encoders.empty());
}
