// slamnav-controller: PATH + POSE_ESTIMATE + WHEEL_ODOMETRY (+ MAP_VISUAL for the crash check)
// -> VELOCITY_COMMAND on every odometry reading, from the last estimate moved on by the odometry
// since its time (estimates arrive late). Stops on lost localisation, an estimate older than
// estimate_max_age, a stale or empty path, and a STOP command.
#include <spdlog/fmt/fmt.h>

#include "controller_config.hpp"
#include "mpc_controller.hpp"
#include "slamnav/common/channels.hpp"
#include "slamnav/common/grid_message.hpp"
#include "slamnav/common/lcm_convert.hpp"
#include "slamnav/common/lcm_node.hpp"
#include "slamnav/common/pose_extrapolator.hpp"
#include "slamnav/common/process_stats.hpp"
#include "slamnav/common/service.hpp"
#include "slamnav/navigation_command_t.hpp"
#include "slamnav/occupancy_grid_t.hpp"
#include "slamnav/path_t.hpp"
#include "slamnav/pose_estimate_t.hpp"
#include "slamnav/velocity_command_t.hpp"
#include "slamnav/wheel_odometry_t.hpp"

namespace {

using slamnav::controller::ControllerConfig;
using slamnav::controller::MpcController;

class ControllerService {
 public:
  ControllerService(const ControllerConfig& config, slamnav::LcmNode& node)
      : mpc_(config), node_(node) {
    node_.subscribe<slamnav::path_t>(slamnav::channels::kPath, [this](const slamnav::path_t& p) {
      mpc_.set_path(p.status == slamnav::path_t::STATUS_OK ? slamnav::points_of(p)
                                                           : std::vector<Eigen::Vector2d>{},
                    p.utime);
    });
    node_.subscribe<slamnav::occupancy_grid_t>(
        slamnav::channels::kMapVisual,
        [this](const slamnav::occupancy_grid_t& m) { mpc_.set_map(slamnav::from_message(m)); });
    node_.subscribe<slamnav::navigation_command_t>(
        slamnav::channels::kNavigationCommand, [this](const slamnav::navigation_command_t& c) {
          if (c.command == slamnav::navigation_command_t::COMMAND_STOP) mpc_.stop();
        });
    node_.subscribe<slamnav::pose_estimate_t>(slamnav::channels::kPoseEstimate, this,
                                              &ControllerService::on_pose);
    node_.subscribe<slamnav::wheel_odometry_t>(slamnav::channels::kWheelOdometry, this,
                                               &ControllerService::on_odometry);
  }

 private:
  void on_pose(const slamnav::pose_estimate_t& p) {
    const bool lost = p.status == slamnav::pose_estimate_t::STATUS_LOST;
    mpc_.set_lost(lost);
    if (lost) return;
    pose_.add_estimate(p.utime, slamnav::from_message(p).pose);
    mpc_.set_estimate_utime(p.utime);
  }

  void on_odometry(const slamnav::wheel_odometry_t& o) {
    pose_.add_odometry(o.utime, slamnav::from_message(o).pose);
    const auto pose = pose_.now();
    if (!pose) return;
    const int64_t t0 = slamnav::monotonic_us();
    const auto c = mpc_.step(o.utime, *pose);
    const double ms = static_cast<double>(slamnav::monotonic_us() - t0) / 1e3;
    slamnav::velocity_command_t out{};
    out.utime = o.utime;
    out.v = c.v;
    out.omega = c.omega;
    out.source = "controller";
    node_.publish(slamnav::channels::kVelocityCommand, out);
    node_.set_detail(fmt::format("v={:.3f} omega={:.3f} {} target={} {:.3f} ms", c.v, c.omega,
                                 c.stop_reason.empty() ? "driving" : "stopped: " + c.stop_reason,
                                 mpc_.target_index(), ms));
  }

  MpcController mpc_;
  slamnav::PoseExtrapolator pose_;
  slamnav::LcmNode& node_;
};

}  // namespace

int main(int argc, char** argv) {
  return slamnav::run_guarded("slamnav-controller", [&] {
    CLI::App app{"MPC path follower: velocity commands from the path and the pose"};
    slamnav::ServiceOptions options;
    slamnav::add_service_options(app, options);
    slamnav::parse_options(app, argc, argv);
    const auto config = slamnav::start_service<ControllerConfig>("controller", options);
    slamnav::LcmNode node("controller", slamnav::resolve_lcm_url(options.lcm_url));
    slamnav::LcmNode::install_signal_handlers();
    ControllerService service(config, node);
    return node.run();
  });
}
