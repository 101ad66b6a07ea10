// slamnav-base-calibrate: the thesis's two calibration runs on the real base.
//   straight --distance 10   push the robot 10 m straight along a tape, press Enter
//   spin --turns 10          spin it 10 times in place back onto its mark, press Enter
// The motors are set idle so the robot can be pushed; the encoders are read before and after.
#include <spdlog/fmt/fmt.h>

#include <cstdio>
#include <iostream>

#include "base_config.hpp"
#include "calibration.hpp"
#include "odrive_client.hpp"
#include "slamnav/common/service.hpp"

namespace {

using slamnav::base::BaseConfig;
using slamnav::base::WheelTurns;

WheelTurns read_turns(slamnav::odrive::OdriveClient& client, const BaseConfig& c) {
  const auto left = client.feedback(c.left_axis);
  const auto right = client.feedback(c.right_axis);
  if (!left || !right)
    throw slamnav::DeviceError("no encoder reading from the ODrive on " + c.device);
  return {left->position_turns * c.left_direction, right->position_turns * c.right_direction};
}

void wait_for_enter(const std::string& prompt) {
  std::fprintf(stderr, "%s\n", prompt.c_str());
  std::string line;
  if (!std::getline(std::cin, line)) throw std::runtime_error("standard input closed before Enter");
}

}  // namespace

int main(int argc, char** argv) {
  return slamnav::run_guarded("slamnav-base-calibrate", [&] {
    CLI::App app{"Calibrate wheel circumferences and wheelbase of the ODrive base"};
    app.require_subcommand(1);
    std::string config_path;
    app.add_option("--config", config_path,
                   "base YAML config (device, axes, directions, circumferences)");
    double distance = 10.0;
    double turns = 10.0;
    auto* straight = app.add_subcommand("straight", "push the robot a measured distance straight");
    straight->add_option("--distance", distance, "metres driven (default 10)");
    auto* spin = app.add_subcommand("spin", "spin the robot in place a counted number of turns");
    spin->add_option("--turns", turns, "full turns, counter-clockwise positive (default 10)");
    slamnav::parse_options(app, argc, argv);

    const auto config = slamnav::config::load_file<BaseConfig>(config_path);
    slamnav::SerialPort port;
    port.open(config.device, config.baud);
    slamnav::odrive::OdriveClient client(port, std::max(config.reply_timeout, 0.1),
                                         config.use_checksum);
    for (int axis : {config.left_axis, config.right_axis})
      client.write(fmt::format("axis{}.requested_state", axis), "1");

    const WheelTurns start = read_turns(client, config);
    if (straight->parsed()) {
      wait_for_enter(fmt::format("Push the robot {:.3f} m straight, then press Enter.", distance));
      const WheelTurns end = read_turns(client, config);
      const auto c = slamnav::base::circumferences_from_straight_run(
          {end.left - start.left, end.right - start.right}, distance);
      std::printf("left_circumference: %.5f\nright_circumference: %.5f\n", c.left, c.right);
    } else {
      wait_for_enter(fmt::format(
          "Spin the robot {:.1f} full turns in place back onto its mark, then press Enter.",
          turns));
      const WheelTurns end = read_turns(client, config);
      const double wheelbase = slamnav::base::wheelbase_from_spins(
          {end.left - start.left, end.right - start.right},
          {config.left_circumference, config.right_circumference}, turns);
      std::printf("wheelbase: %.5f\n", wheelbase);
    }
    return 0;
  });
}
