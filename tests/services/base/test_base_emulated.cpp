// The ODrive base driver against the emulator over a pseudo-terminal.
#include <gtest/gtest.h>
#include <poll.h>

#include <atomic>
#include <cmath>
#include <cstdlib>

#include "base/odrive_base.hpp"
#include "emulators/odrive_emulator.hpp"
#include "slamnav/common/process_stats.hpp"
#include "wait_for.hpp"

using slamnav::base::BaseConfig;
using slamnav::base::OdriveBase;
using slamnav::emulators::OdriveEmulator;

namespace {

class BaseEmulated : public ::testing::Test {
 protected:
  BaseEmulated() {
    char pattern[] = "/tmp/slamnav-base-XXXXXX";
    link = std::string(mkdtemp(pattern)) + "/ttyACM0";
    config.device = link;
    config.reply_timeout = 0.05;
  }
  std::string link;
  BaseConfig config;
};

// Reads odometry until `done` holds (bounded at 5 s).
template <class Pred>
std::optional<slamnav::WheelOdometry> read_until(OdriveBase& base, Pred done) {
  std::optional<slamnav::WheelOdometry> last;
  const int64_t deadline = slamnav::monotonic_us() + 5'000'000;
  while (slamnav::monotonic_us() < deadline) {
    if (auto s = base.read_odometry(slamnav::monotonic_us())) last = s;
    if (last && done(*last)) break;
  }
  return last;
}

}  // namespace

TEST_F(BaseEmulated, ConnectPutsBothAxesInClosedLoop) {
  OdriveEmulator odrive(link);
  OdriveBase base(config);
  base.connect();
  EXPECT_EQ(odrive.axis_state(0), 8);
  EXPECT_EQ(odrive.axis_state(1), 8);
  base.disconnect();
  // The idle request is on its way through the pty: wait for the emulator to act on it.
  EXPECT_TRUE(slamnav::testing::wait_for([&] { return odrive.axis_state(0) == 1; }, 2.0))
      << "idle after disconnect";
}

TEST_F(BaseEmulated, OdometryIntegratesAKnownWheelMotion) {
  OdriveEmulator odrive(link);
  OdriveBase base(config);
  base.connect();
  ASSERT_TRUE(base.read_odometry(slamnav::monotonic_us()));
  const double left0 = odrive.position_turns(0);
  const double right0 = odrive.position_turns(1);
  // The robot is pushed along an arc: left wheel 1.0 turn/s, right 1.25 turn/s forward
  // (the right motor is mounted mirrored: direction -1).
  odrive.set_external_velocities(1.0, -1.25);
  const auto state = read_until(base, [](const auto& s) { return s.left_distance > 1.0; });
  ASSERT_TRUE(state);
  odrive.set_external_velocities(0.0, 0.0);
  // Truth from the wheel travel the odometry saw (quantised to 1/90 turn per wheel).
  const double dl = state->left_distance;
  const double dr = state->right_distance;
  EXPECT_NEAR(dl, (odrive.position_turns(0) - left0) * config.left_circumference, 0.012);
  EXPECT_NEAR(dr, -(odrive.position_turns(1) - right0) * config.right_circumference, 0.012);
  const double theta = (dr - dl) / config.wheelbase;
  const double radius = config.wheelbase / 2 * (dr + dl) / (dr - dl);
  EXPECT_NEAR(state->pose.theta, theta, 0.03);
  EXPECT_NEAR(state->pose.x, radius * std::sin(theta), 0.015);
  EXPECT_NEAR(state->pose.y, radius * (1 - std::cos(theta)), 0.015);
  EXPECT_NEAR(state->v, (1.0 * 0.501 + 1.25 * 0.496) / 2, 0.01);
}

TEST_F(BaseEmulated, DriveSendsWheelVelocitiesWithDirections) {
  OdriveEmulator odrive(link);
  OdriveBase base(config);
  base.connect();
  base.drive(0.2, 0.0);
  // Wait until the emulator has both commands (bounded).
  const int64_t deadline = slamnav::monotonic_us() + 2'000'000;
  while (odrive.velocity_commands().size() < 2 && slamnav::monotonic_us() < deadline) {
    base.read_odometry(slamnav::monotonic_us());
  }
  const auto commands = odrive.velocity_commands();
  ASSERT_GE(commands.size(), 2u);
  EXPECT_NEAR(commands[0].turns_s, 0.2 / 0.501, 1e-5);
  EXPECT_NEAR(commands[1].turns_s, -0.2 / 0.496, 1e-5);
}

TEST_F(BaseEmulated, GarbageAndLostBytesOnlyCostSomeReads) {
  OdriveEmulator odrive(link);
  OdriveBase base(config);
  base.connect();
  slamnav::emulators::OdriveFaults faults;
  faults.garbage_probability = 0.2;
  faults.drop_probability = 0.1;
  odrive.set_faults(faults);
  int ok = 0;
  for (int i = 0; i < 200; ++i) ok += base.read_odometry(slamnav::monotonic_us()).has_value();
  EXPECT_GT(ok, 100);
  EXPECT_GT(base.stats().bad_lines, 0u);
}

TEST_F(BaseEmulated, MissingRepliesTimeOutAndASilentDeviceIsNotAnOdrive) {
  OdriveEmulator odrive(link);
  slamnav::emulators::OdriveFaults mute;
  mute.mute = true;
  odrive.set_faults(mute);
  OdriveBase base(config);
  try {
    base.connect();
    FAIL();
  } catch (const slamnav::DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("no ODrive answered on " + link), std::string::npos)
        << e.what();
  }
}

TEST_F(BaseEmulated, SlowRepliesAreNotMistakenForLaterAnswers) {
  OdriveEmulator odrive(link);
  OdriveBase base(config);
  base.connect();
  slamnav::emulators::OdriveFaults slow;
  slow.reply_delay_s = 0.08;  // beyond the 50 ms timeout
  odrive.set_faults(slow);
  for (int i = 0; i < 5; ++i) EXPECT_FALSE(base.read_odometry(slamnav::monotonic_us()));
  odrive.set_faults({});
  odrive.set_external_velocity(0, 2.0);
  const auto s = read_until(base, [](const auto& st) { return st.left_distance > 0.2; });
  ASSERT_TRUE(s);
  EXPECT_GT(base.stats().timeouts, 4u);
}

TEST_F(BaseEmulated, StaleFeedbackHoldsTheOdometryThenItCatchesUpInOneStep) {
  OdriveEmulator odrive(link);
  OdriveBase base(config);
  base.connect();
  odrive.set_external_velocity(0, 1.0);
  const auto moving = read_until(base, [](const auto& s) { return s.left_distance > 0.1; });
  ASSERT_TRUE(moving);
  slamnav::emulators::OdriveFaults stale;
  stale.stale_feedback = true;
  odrive.set_faults(stale);
  const double frozen_at = odrive.position_turns(0);
  const auto held = read_until(base, [&](const auto&) {
    return odrive.position_turns(0) > frozen_at + 0.1;  // the wheel turns on meanwhile
  });
  ASSERT_TRUE(held);
  EXPECT_LT(held->left_distance, (frozen_at + 0.01) * config.left_circumference);
  odrive.set_faults({});
  odrive.set_external_velocity(0, 0.0);
  const auto caught_up = read_until(base, [&](const auto& s) {
    return s.left_distance > (frozen_at + 0.09) * config.left_circumference;
  });
  ASSERT_TRUE(caught_up);
  EXPECT_NEAR(caught_up->left_distance, odrive.position_turns(0) * config.left_circumference,
              0.012);
}

TEST_F(BaseEmulated, UnplugThrowsAndReplugReconnectsWithoutAJump) {
  OdriveEmulator odrive(link);
  OdriveBase base(config);
  base.connect();
  odrive.set_external_velocities(1.0, -1.0);
  const auto before = read_until(base, [](const auto& s) { return s.left_distance > 0.3; });
  ASSERT_TRUE(before);
  odrive.unplug();
  bool lost = false;
  const int64_t deadline = slamnav::monotonic_us() + 3'000'000;
  while (!lost && slamnav::monotonic_us() < deadline) {
    try {
      base.read_odometry(slamnav::monotonic_us());
    } catch (const slamnav::SerialError&) {
      lost = true;
    }
  }
  ASSERT_TRUE(lost);
  base.disconnect();
  odrive.replug();  // a rebooted ODrive: encoder counts restart at zero
  // As the service does: retry until the device is back.
  ASSERT_TRUE(slamnav::testing::wait_for(
      [&] {
        try {
          base.connect();
          return true;
        } catch (const slamnav::SerialError&) {
          return false;
        }
      },
      3.0));
  const auto after = base.read_odometry(slamnav::monotonic_us());
  ASSERT_TRUE(after);
  EXPECT_NEAR(after->left_distance, before->left_distance, 0.05) << "no jump back to zero";
}

TEST_F(BaseEmulated, TheOdrivesOwnWatchdogIdlesTheAxesWhenTheHostGoesQuiet) {
  OdriveEmulator odrive(link);
  config.odrive_watchdog = 0.1;
  OdriveBase base(config);
  base.connect();
  base.drive(0.1, 0.0);
  // The host is silent now; the emulator's clock runs on until its watchdog trips.
  EXPECT_TRUE(slamnav::testing::wait_for([&] { return odrive.axis_state(0) == 1; }, 2.0));
}

// At 10x the emulator's clock runs ten times faster than the wall clock; the watchdog still
// waits its timeout of wall time (1 s of the emulator's clock for 0.1 s), as the real one does.
TEST_F(BaseEmulated, TheWatchdogOfAFasterClockWaitsItsTimeoutOfWallTime) {
  std::atomic<int64_t> now{1'000'000};
  slamnav::emulators::OdriveEmulatorConfig emulator_config;
  emulator_config.clock_speed = 10.0;
  emulator_config.max_accel = 1e6;  // at speed at once: the position shows each step's time
  OdriveEmulator odrive(link, emulator_config, [&] { return now.load(); });
  config.odrive_watchdog = 0.1;
  OdriveBase base(config);
  base.connect();
  base.drive(0.1, 0.0);  // the last command, at 1.0 s of its clock
  // Its clock moves on only once both commands are in: a step of physics before them would
  // spend the 0.1 s at rest, and the frozen clock would never move the wheel.
  ASSERT_TRUE(
      slamnav::testing::wait_for([&] { return odrive.velocity_commands().size() >= 2; }, 2.0));
  now += 100'000;
  ASSERT_TRUE(slamnav::testing::wait_for([&] { return odrive.velocity_turns_s(0) != 0.0; }, 2.0));
  const double start = odrive.position_turns(0);
  // 0.5 s of its clock since the command: moved on (its physics ran), still in closed loop.
  now += 400'000;
  ASSERT_TRUE(slamnav::testing::wait_for(
      [&] {
        return std::abs(odrive.position_turns(0) - start) >
               0.35 * std::abs(odrive.velocity_turns_s(0));
      },
      2.0));
  EXPECT_EQ(odrive.axis_state(0), 8) << "tripped after 0.05 s of wall time at 10x";
  // 1.2 s of its clock: past 0.1 s x 10.
  now += 700'000;
  EXPECT_TRUE(slamnav::testing::wait_for([&] { return odrive.axis_state(0) == 1; }, 2.0));
}

TEST_F(BaseEmulated, AnAxisIdledByTheWatchdogIsClearedAndPutBackIntoClosedLoop) {
  OdriveEmulator odrive(link);
  config.odrive_watchdog = 0.1;
  OdriveBase base(config);
  base.connect();
  EXPECT_TRUE(base.recover_axes().empty()) << "nothing to recover while both axes run";
  base.drive(0.1, 0.0);
  ASSERT_TRUE(slamnav::testing::wait_for(
      [&] { return odrive.axis_state(0) == 1 && odrive.axis_state(1) == 1; }, 2.0));
  const auto recovered = base.recover_axes();
  ASSERT_EQ(recovered.size(), 2u);
  EXPECT_NE(recovered[0].find("error 0x"), std::string::npos) << recovered[0];
  EXPECT_EQ(odrive.axis_state(0), 8);
  EXPECT_EQ(odrive.axis_state(1), 8);
  // And it drives again: the wheels turn forward.
  base.drive(0.2, 0.0);
  EXPECT_TRUE(
      slamnav::testing::wait_for([&] { return std::abs(odrive.velocity_turns_s(0)) > 0.1; }, 2.0));
}

// A driver that died without idling the axes (SIGKILL) leaves the ODrive's watchdog error
// latched: the driver started again in its place clears it and puts both axes in closed loop.
TEST_F(BaseEmulated, ADriverStartedAfterOneThatDiedClearsTheLatchedWatchdogError) {
  OdriveEmulator odrive(link);
  config.odrive_watchdog = 0.1;
  {
    OdriveBase dead(config);
    dead.connect();
    dead.drive(0.1, 0.0);
    ASSERT_TRUE(slamnav::testing::wait_for(
        [&] { return odrive.axis_state(0) == 1 && odrive.axis_state(1) == 1; }, 2.0));
    ASSERT_NE(odrive.axis_error(0), 0u);
  }  // its port closes as a killed process's would
  ASSERT_NE(odrive.setpoint_turns_s(0), 0.0) << "the dead driver's setpoint is still there";
  OdriveBase again(config);
  again.connect();
  EXPECT_EQ(odrive.axis_state(0), 8);
  EXPECT_EQ(odrive.axis_state(1), 8);
  EXPECT_EQ(odrive.axis_error(0), 0u);
  // Back in closed loop at a zero setpoint: nothing moves before the new driver's first command.
  EXPECT_EQ(odrive.setpoint_turns_s(0), 0.0);
  EXPECT_EQ(odrive.setpoint_turns_s(1), 0.0);
}
