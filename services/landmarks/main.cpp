// slamnav-landmarks: LIDAR_SCAN + WHEEL_ODOMETRY -> corner landmarks -> FastSLAM 1/2 or
// SimpleSLAM -> pose_estimate_t and landmarks_t on every scan.
#include <spdlog/fmt/fmt.h>

#include "landmark_service_config.hpp"
#include "landmark_tracker.hpp"
#include "slamnav/common/channels.hpp"
#include "slamnav/common/lcm_convert.hpp"
#include "slamnav/common/lcm_node.hpp"
#include "slamnav/common/odometry_stitcher.hpp"
#include "slamnav/common/process_stats.hpp"
#include "slamnav/common/scan_hold.hpp"
#include "slamnav/common/service.hpp"
#include "slamnav/landmarks_t.hpp"
#include "slamnav/laser_scan_t.hpp"
#include "slamnav/pose_estimate_t.hpp"
#include "slamnav/wheel_odometry_t.hpp"

namespace {

using slamnav::landmarks::LandmarkServiceConfig;
using slamnav::landmarks::LandmarkTracker;

class LandmarkService {
 public:
  LandmarkService(const LandmarkServiceConfig& config, slamnav::LcmNode& node)
      : config_(config), tracker_(config.landmarks), node_(node) {
    node_.subscribe<slamnav::wheel_odometry_t>(
        config_.odometry_channel, [this](const slamnav::wheel_odometry_t& m) {
          tracker_.on_odometry(m.utime, odometry_.continued(slamnav::from_message(m)).pose);
          if (const auto scan = hold_.on_odometry(m.utime)) on_scan(*scan);
        });
    node_.subscribe<slamnav::laser_scan_t>(
        slamnav::channels::kLidarScan, [this](const slamnav::laser_scan_t& m) {
          for (const auto& scan : hold_.on_scan(slamnav::from_message(m))) on_scan(scan);
        });
    // The last scan is held until a later message: a replay ends without one.
    node_.on_shutdown([this] {
      if (const auto scan = hold_.flush()) on_scan(*scan);
    });
  }

 private:
  void on_scan(const slamnav::LaserScan& scan) {
    const int64_t t0 = slamnav::monotonic_us();
    const auto u = tracker_.on_scan(scan);
    const double ms = static_cast<double>(slamnav::monotonic_us() - t0) / 1e3;
    slamnav::PoseEstimate p;
    p.utime = scan.utime;
    p.pose = u.estimate.pose;
    p.covariance = u.estimate.covariance;
    p.source = config_.landmarks.filter.method;
    p.match_quality = u.observations.empty() ? 0.0f : 1.0f;
    node_.publish(config_.pose_channel, slamnav::to_message(p));
    node_.publish(slamnav::channels::kLandmarks, landmarks_message(scan.utime, u));
    node_.set_detail(fmt::format("{} observations={} landmarks={} {:.3f} ms",
                                 config_.landmarks.filter.method, u.observations.size(),
                                 tracker_.landmarks().size(), ms));
  }

  slamnav::landmarks_t landmarks_message(int64_t utime,
                                         const slamnav::landmarks::TrackerUpdate& u) const {
    slamnav::landmarks_t m{};
    m.utime = utime;
    m.source = config_.landmarks.filter.method;
    for (const auto& l : tracker_.landmarks()) {
      m.ids.push_back(l.id);
      m.x.push_back(l.mean.x());
      m.y.push_back(l.mean.y());
      m.covariance.push_back({l.covariance(0, 0), l.covariance(0, 1), l.covariance(1, 1)});
    }
    m.nlandmarks = static_cast<int32_t>(m.ids.size());
    for (size_t i = 0; i < u.observations.size(); ++i) {
      m.observed_ids.push_back(u.estimate.associations[i]);
      m.ranges.push_back(static_cast<float>(u.observations[i].range));
      m.bearings.push_back(static_cast<float>(u.observations[i].bearing));
    }
    m.nobservations = static_cast<int32_t>(u.observations.size());
    return m;
  }

  LandmarkServiceConfig config_;
  LandmarkTracker tracker_;
  slamnav::LcmNode& node_;
  slamnav::OdometryStitcher odometry_;  // a restarted base driver's odometry continued
  slamnav::ScanHold hold_;              // a scan waits for the odometry of its time
};

}  // namespace

int main(int argc, char** argv) {
  return slamnav::run_guarded("slamnav-landmarks", [&] {
    CLI::App app{"Landmark SLAM: corners, FastSLAM 1/2, SimpleSLAM"};
    slamnav::ServiceOptions options;
    slamnav::add_service_options(app, options);
    slamnav::parse_options(app, argc, argv);
    const auto config = slamnav::start_service<LandmarkServiceConfig>("landmarks", options);
    slamnav::LcmNode node("landmarks", slamnav::resolve_lcm_url(options.lcm_url));
    slamnav::LcmNode::install_signal_handlers();
    LandmarkService service(config, node);
    return node.run();
  });
}
