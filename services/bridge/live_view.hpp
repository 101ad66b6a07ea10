#pragma once
// What slamnav-bridge publishes, and when: each LCM message becomes a JSON payload on the
// channel of its topic (docs/view.md lists them). Maps go out only when they changed and at
// most max_map_rate times a second of wall time, the newest one when the period is over
// (tick); scans, poses and statuses as they come. Transforms map -> odom -> base_link come
// with each pose estimate, from the odometry at the estimate's time.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bridge/bridge_server.hpp"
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
  int64_t max_map_cells = 25'000'000;  // a bigger grid is refused before it is decoded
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
};
std::vector<ServerChannel> live_view_channels();

class LiveView {
 public:
  using Sink = std::function<void(uint32_t channel_id, uint64_t time_ns, std::string payload)>;
  LiveView(LiveViewConfig config, Sink sink);

  // `now_s`: seconds on a steady wall clock (rate limits are about the network, not the
  // robot's time). Each throws std::invalid_argument for a message it cannot show.
  void on_map(const occupancy_grid_t& msg, double now_s);
  void on_scan(const laser_scan_t& msg);
  void on_pose(const pose_estimate_t& msg);
  void on_odometry(const wheel_odometry_t& msg);
  void on_path(const path_t& msg);
  void on_landmarks(const landmarks_t& msg);
  void on_ground_truth(const ground_truth_t& msg);
  void on_service_status(const service_status_t& msg);
  void on_navigation_status(const navigation_status_t& msg);
  // Sends a map held back by the rate limit once its period is over.
  void tick(double now_s);

  uint64_t maps_sent() const { return maps_sent_; }
  uint64_t maps_unchanged() const { return maps_unchanged_; }

 private:
  struct MapSlot {
    uint32_t channel_id = 0;
    std::vector<uint8_t> last_cells;  // with its geometry, what was sent last
    std::string last_geometry;
    std::optional<occupancy_grid_t> pending;
    double last_sent_s = -1e300;
  };
  void offer_map(MapSlot& slot, const occupancy_grid_t& msg, double now_s);
  void send_map(MapSlot& slot, double now_s);
  void send(uint32_t channel_id, int64_t utime, const std::string& payload);

  LiveViewConfig config_;
  Sink sink_;
  MapSlot visual_;
  MapSlot pathing_;
  OdometryBuffer odometry_;
  uint64_t maps_sent_ = 0;
  uint64_t maps_unchanged_ = 0;
};

}  // namespace slamnav::bridge
