// slamnav-base-calibrate against the ODrive emulator: the wheels are "pushed" by the
// emulator between the tool's two encoder readings.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "child_process.hpp"
#include "emulators/odrive_emulator.hpp"
#include "wait_for.hpp"

namespace {

std::string make_config(const std::string& dir, const std::string& device) {
  const std::string path = dir + "/base.yaml";
  std::ofstream(path) << "device: " << device
                      << "\nleft_circumference: 0.5\nright_circumference: 0.5\n"
                      << "wheelbase: 0.5\n";
  return path;
}

}  // namespace

TEST(BaseCalibrate, StraightRunPrintsBothCircumferences) {
  char pattern[] = "/tmp/slamnav-calib-XXXXXX";
  const std::string dir = mkdtemp(pattern);
  slamnav::emulators::OdriveEmulator odrive(dir + "/ttyACM0");
  const std::string config = make_config(dir, dir + "/ttyACM0");
  slamnav::testing::ChildProcess tool(
      {SLAMNAV_CALIBRATE_BIN, "--config", config, "straight", "--distance", "10"}, true);
  // The prompt comes after the tool has read the start position.
  const std::string prompt = tool.read_output_until("press Enter", 5000);
  ASSERT_NE(prompt.find("press Enter"), std::string::npos) << prompt;
  EXPECT_EQ(odrive.axis_state(0), 1) << "motors idle so the robot can be pushed";
  // Push: left wheel 20 turns (501 mm wheel over 10 m would be 19.96), right mirrored.
  const double left0 = odrive.position_turns(0);
  const double right0 = odrive.position_turns(1);
  odrive.set_external_velocity(0, 40.0);
  odrive.set_external_velocity(1, -40.0 * 501.0 / 496.0);
  ASSERT_TRUE(
      slamnav::testing::wait_for([&] { return odrive.position_turns(0) - left0 >= 19.96; }, 5.0));
  odrive.set_external_velocity(0, 0.0);
  odrive.set_external_velocity(1, 0.0);
  const double left_turns = odrive.position_turns(0) - left0;
  const double right_turns = right0 - odrive.position_turns(1);
  tool.write_stdin("\n");
  const std::string out = tool.read_output(5000);
  EXPECT_EQ(tool.wait(), 0) << out;
  double left = 0, right = 0;
  const auto result = out.find("left_circumference:");
  ASSERT_NE(result, std::string::npos) << out;
  ASSERT_EQ(std::sscanf(out.c_str() + result, "left_circumference: %lf\nright_circumference: %lf",
                        &left, &right),
            2)
      << out;
  // The tool may have read the start a hall state away from left0: 1/90 turn of 20.
  EXPECT_NEAR(left, 10.0 / left_turns, 10.0 / left_turns * 0.002);
  EXPECT_NEAR(right, 10.0 / right_turns, 10.0 / right_turns * 0.002);
}
