// Test helper process: floods the bus with malformed messages on every channel of the stack
// until SIGTERM. Each is one of: random bytes; a well-formed encoding of the channel's type cut
// short; or one with bytes after its end. Every receiver must refuse all of them (decode_exact)
// and go on: none is a valid message, so none may change what the stack does.
#include <lcm/lcm-cpp.hpp>

#include <random>
#include <string>
#include <vector>

#include "slamnav/common/channels.hpp"
#include "slamnav/common/lcm_node.hpp"
#include "slamnav/common/service.hpp"
#include "slamnav/landmarks_t.hpp"
#include "slamnav/laser_scan_t.hpp"
#include "slamnav/navigation_command_t.hpp"
#include "slamnav/navigation_status_t.hpp"
#include "slamnav/occupancy_grid_t.hpp"
#include "slamnav/path_t.hpp"
#include "slamnav/pose_estimate_t.hpp"
#include "slamnav/service_status_t.hpp"
#include "slamnav/sim_clock_t.hpp"
#include "slamnav/velocity_command_t.hpp"
#include "slamnav/wheel_odometry_t.hpp"

namespace {

struct Target {
  const char* channel;
  std::vector<uint8_t> valid;  // a default message of the channel's type, encoded
};

template <class Msg>
Target target(const char* channel) {
  Msg msg{};
  std::vector<uint8_t> bytes(static_cast<size_t>(msg.getEncodedSize()));
  msg.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  return {channel, bytes};
}

std::vector<uint8_t> malformed(const Target& t, std::mt19937& rng) {
  std::vector<uint8_t> bytes = t.valid;
  switch (rng() % 3) {
    case 0:
      bytes.resize(rng() % 3000);
      for (auto& b : bytes) b = static_cast<uint8_t>(rng());
      break;
    case 1:
      bytes.resize(bytes.size() - 1 - rng() % bytes.size());
      break;
    default:
      for (size_t n = 1 + rng() % 64; n > 0; --n) bytes.push_back(static_cast<uint8_t>(rng()));
  }
  return bytes;
}

}  // namespace

int main(int argc, char** argv) {
  return slamnav::run_guarded("slamnav-test-flood", [&] {
    CLI::App app{"Floods the bus with malformed messages (for tests)"};
    slamnav::ServiceOptions options;
    slamnav::add_service_options(app, options);
    double rate = 20.0;
    unsigned seed = 1;
    app.add_option("--rate", rate, "messages per second on each channel");
    app.add_option("--seed", seed);
    app.parse(argc, argv);
    slamnav::init_logging("flood", options.log_level);
    namespace ch = slamnav::channels;
    const std::vector<Target> targets = {
        target<slamnav::laser_scan_t>(ch::kLidarScan),
        target<slamnav::wheel_odometry_t>(ch::kWheelOdometry),
        target<slamnav::velocity_command_t>(ch::kVelocityCommand),
        target<slamnav::pose_estimate_t>(ch::kPoseEstimate),
        target<slamnav::occupancy_grid_t>(ch::kMapVisual),
        target<slamnav::occupancy_grid_t>(ch::kMapPathing),
        target<slamnav::landmarks_t>(ch::kLandmarks),
        target<slamnav::path_t>(ch::kPath),
        target<slamnav::navigation_command_t>(ch::kNavigationCommand),
        target<slamnav::navigation_status_t>(ch::kNavigationStatus),
        target<slamnav::service_status_t>(ch::kServiceStatus),
        target<slamnav::sim_clock_t>(ch::kSimClock)};
    slamnav::LcmNode node("flood", slamnav::resolve_lcm_url(options.lcm_url));
    slamnav::LcmNode::install_signal_handlers();
    std::mt19937 rng(seed);
    uint64_t sent = 0;
    node.every(1.0 / rate, [&] {
      for (const Target& t : targets) {
        const std::vector<uint8_t> bytes = malformed(t, rng);
        node.lcm().publish(t.channel, bytes.data(), static_cast<unsigned>(bytes.size()));
        ++sent;
      }
      node.set_detail("sent=" + std::to_string(sent));
    });
    return node.run();
  });
}
