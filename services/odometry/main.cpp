// slamnav-odometry: WHEEL_ODOMETRY + IMU (+ DEPTH_IMAGE) -> FUSED_ODOMETRY, on every wheel
// reading: the wheel odometry with its heading fused with the gyro's and the depth camera's
// visual odometry (odometry_ekf.hpp, visual_odometry.hpp), as a wheel_odometry_t, so a
// consumer takes it by its odometry channel alone. The wheel distances and speeds are the
// wheels'; the pose, v and omega are the filter's.
#include <spdlog/fmt/fmt.h>

#include "odometry_ekf.hpp"
#include "odometry_service_config.hpp"
#include "slamnav/common/channels.hpp"
#include "slamnav/common/depth_frame_check.hpp"
#include "slamnav/common/lcm_convert.hpp"
#include "slamnav/common/lcm_node.hpp"
#include "slamnav/common/odometry_stitcher.hpp"
#include "slamnav/common/service.hpp"
#include "slamnav/depth_image_t.hpp"
#include "slamnav/imu_t.hpp"
#include "slamnav/wheel_odometry_t.hpp"
#include "visual_odometry.hpp"

namespace {

using slamnav::odometry::OdometryEkf;
using slamnav::odometry::OdometryServiceConfig;
using slamnav::odometry::VisualOdometry;

class OdometryService {
 public:
  OdometryService(const OdometryServiceConfig& config, slamnav::LcmNode& node)
      : filter_(config.fusion), visual_(config.visual_odometry), node_(node) {
    node_.subscribe<slamnav::wheel_odometry_t>(
        slamnav::channels::kWheelOdometry,
        [this](const slamnav::wheel_odometry_t& m) { on_wheels(m); });
    node_.subscribe<slamnav::imu_t>(slamnav::channels::kImu, [this](const slamnav::imu_t& m) {
      filter_.add_gyro(m.utime, m.angular_velocity[2]);
    });
    if (config.visual_odometry.enabled)
      node_.subscribe<slamnav::depth_image_t>(
          slamnav::channels::kDepthImage, [this](const slamnav::depth_image_t& m) { on_depth(m); });
    visual_enabled_ = config.visual_odometry.enabled;
    node_.every(1.0, [this] { report(); });
  }

 private:
  void on_wheels(const slamnav::wheel_odometry_t& m) {
    const slamnav::WheelOdometry wheels = stitcher_.continued(slamnav::from_message(m));
    filter_.add_wheels(wheels);
    slamnav::WheelOdometry fused = wheels;
    fused.pose = filter_.pose();
    fused.v = filter_.speed();
    fused.omega = filter_.counts().gyro_readings > 0 ? filter_.yaw_rate() : wheels.omega;
    node_.publish(slamnav::channels::kFusedOdometry, slamnav::to_message(fused));
  }

  void on_depth(const slamnav::depth_image_t& m) {
    if (const auto frame = depth_check_.accept(m, node_))
      filter_.add_frame(frame->utime, visual_.add(*frame));
  }

  void report() {
    const auto& c = filter_.counts();
    std::string detail = fmt::format(
        "wheels {} gyro {} slips gated {} late {}; gyro bias {:.4f} rad/s, heading sigma "
        "{:.4f} rad",
        c.wheel_readings, c.gyro_readings, c.wheel_outliers, c.late_readings, filter_.gyro_bias(),
        filter_.heading_sigma());
    if (visual_enabled_) {
      const auto& v = visual_.counts();
      detail += fmt::format(
          "; depth frames {}, visual turns: {} used, {} gated, {} slips (refused: {} unmatched, "
          "{} off the floor, {} poor overlap, {} jumps)",
          v.frames, c.visual_turns, c.visual_outliers, c.visual_slips, v.not_converged, v.off_plane,
          v.poor_overlap, v.jumps);
    }
    node_.set_detail(detail);
  }

  OdometryEkf filter_;
  VisualOdometry visual_;
  bool visual_enabled_ = false;
  slamnav::DepthFrameCheck depth_check_;
  slamnav::LcmNode& node_;
  slamnav::OdometryStitcher stitcher_;  // a restarted base driver's odometry continued
};

}  // namespace

int main(int argc, char** argv) {
  return slamnav::run_guarded("slamnav-odometry", [&] {
    CLI::App app{"Odometry fusion: wheel odometry, a gyro and visual odometry into FUSED_ODOMETRY"};
    slamnav::ServiceOptions options;
    slamnav::add_service_options(app, options);
    slamnav::parse_options(app, argc, argv);
    const auto config = slamnav::start_service<OdometryServiceConfig>("odometry", options);
    slamnav::LcmNode node("odometry", slamnav::resolve_lcm_url(options.lcm_url));
    slamnav::LcmNode::install_signal_handlers();
    OdometryService service(config, node);
    return node.run();
  });
}
