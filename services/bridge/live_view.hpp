#pragma once
// What slamnav-bridge publishes, and when: each LCM message becomes a JSON payload on the
// channel of its topic (docs/view.md lists them). Maps go out only when they changed, on
// average at most max_map_rate times a second of wall time with bursts of two (a map that
// comes a little early is not held back a period); one over that waits, superseded by any
// newer one, and tick() sends it once the rate allows. Scans, poses (with their transforms), ground
// truth and landmarks go out as they come up to max_stream_rate a second each (a simulation at 10x
// would otherwise send ten times what a screen can show), the rest as they come; nothing is
// converted for a channel no client is subscribed to, except the maps (the server keeps the newest
// for a client that subscribes later). Transforms map -> odom -> base_link come with each pose
// estimate, from the odometry at the estimate's time.
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bridge/bridge_server.hpp"
#include "slamnav/common/channels.hpp"
#include "slamnav/common/odometry_buffer.hpp"
#include "slamnav/ground_truth_t.hpp"
#include "slamnav/landmarks_t.hpp"
#include "slamnav/laser_scan_t.hpp"
#include "slamnav/navigation_status_t.hpp"
#include "slamnav/occupancy_grid_t.hpp"
#include "slamnav/path_t.hpp"
#include "slamnav/pose_estimate_t.hpp"
#include "slamnav/service_status_t.hpp"
#include "slamnav/wheel_odometry_t.hpp"

namespace slamnav::bridge {

struct LiveViewConfig {
  double max_map_rate = 1.0;           // map frames per second of wall time, per map
  double max_stream_rate = 20.0;       // scan, pose, ground truth, landmark frames per second
  int64_t max_map_cells = 25'000'000;  // a bigger grid is refused before it is decoded
  int min_frontier_cells = 5;          // smaller frontier clusters are not shown
};

// The channel ids the bridge advertises; each topic is the LCM channel's name, "TF" the
// transforms.
enum ChannelId : uint32_t {
  kMapVisualChannel = 1,
  kMapPathingChannel,
  kScanChannel,
  kPoseChannel,
  kTransformsChannel,
  kPathChannel,
  kLandmarksChannel,
  kGroundTruthChannel,
  kServiceStatusChannel,
  kNavigationStatusChannel,
  kFrontiersChannel,
};
std::vector<ServerChannel> live_view_channels();

// Where the payloads go, and the clock the rate limits run on: a steady wall clock, as the
// limits are about the network and the screen, not the robot's time.
struct LiveViewPort {
  std::function<void(uint32_t channel_id, uint64_t time_ns, std::string payload)> send;
  std::function<bool(uint32_t channel_id)> wanted;  // some client is subscribed
  std::function<double()> now_s;
};

class LiveView {
 public:
  LiveView(LiveViewConfig config, LiveViewPort port);

  // Each throws std::invalid_argument for a message it cannot show.
  void on_map(const occupancy_grid_t& msg);
  void on_scan(const laser_scan_t& msg);
  void on_pose(const pose_estimate_t& msg);
  void on_odometry(const wheel_odometry_t& msg);
  void on_path(const path_t& msg);
  void on_landmarks(const landmarks_t& msg);
  void on_ground_truth(const ground_truth_t& msg);
  void on_service_status(const service_status_t& msg);
  void on_navigation_status(const navigation_status_t& msg);
  // Sends a map held back by the rate limit once its period is over.
  void tick();
  // How long until tick() has a held-back map to send (none: no map is held back), so the
  // caller need not wake up to ask.
  std::optional<double> seconds_until_map_due() const;

  uint64_t maps_sent() const { return maps_sent_; }
  uint64_t maps_unchanged() const { return maps_unchanged_; }

 private:
  struct MapSlot {
    uint32_t channel_id = 0;
    std::optional<occupancy_grid_t> last_sent;
    std::optional<occupancy_grid_t> pending;
    double credit = kMapBurst;  // maps that may go out now (a token bucket)
    std::optional<double> credited_s;
  };
  static constexpr double kMapBurst = 2.0;
  void offer_map(MapSlot& slot, const occupancy_grid_t& msg);
  bool map_due(MapSlot& slot);
  void send_map(MapSlot& slot);
  // Whether a streamed channel's message goes out now (wanted, and its period is over).
  bool stream_due(uint32_t channel_id);
  void send(uint32_t channel_id, int64_t utime, const std::string& payload);

  LiveViewConfig config_;
  LiveViewPort port_;
  std::map<uint32_t, double> last_streamed_s_;
  MapSlot visual_;
  MapSlot pathing_;
  OdometryBuffer odometry_;
  uint64_t maps_sent_ = 0;
  uint64_t maps_unchanged_ = 0;
};

// The LCM channels the view shows, each with the method it goes to: f(channel, &LiveView::on_x)
// for each. One list for the service's subscriptions and the MCAP export.
template <class F>
void for_each_input(F&& f) {
  f(channels::kMapVisual, &LiveView::on_map);
  f(channels::kMapPathing, &LiveView::on_map);
  f(channels::kLidarScan, &LiveView::on_scan);
  f(channels::kWheelOdometry, &LiveView::on_odometry);
  f(channels::kPoseEstimate, &LiveView::on_pose);
  f(channels::kPath, &LiveView::on_path);
  f(channels::kLandmarks, &LiveView::on_landmarks);
  f(channels::kGroundTruth, &LiveView::on_ground_truth);
  f(channels::kServiceStatus, &LiveView::on_service_status);
  f(channels::kNavigationStatus, &LiveView::on_navigation_status);
}

}  // namespace slamnav::bridge
