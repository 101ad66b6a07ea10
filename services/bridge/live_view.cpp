#include "bridge/live_view.hpp"

#include <stdexcept>

#include "bridge/foxglove_messages.hpp"
#include "slamnav/common/channels.hpp"
#include "slamnav/common/grid_message.hpp"

namespace slamnav::bridge {

namespace {

ServerChannel channel(ChannelId id, const char* topic, const char* schema_name,
                      bool latest_only = false) {
  return {{id, topic, "json", schema_name, schema_of(schema_name), "jsonschema"}, latest_only};
}

std::string geometry_key(const occupancy_grid_t& msg) {
  return std::to_string(msg.resolution) + " " + std::to_string(msg.origin_x) + " " +
         std::to_string(msg.origin_y) + " " + std::to_string(msg.width) + " " +
         std::to_string(msg.height);
}

}  // namespace

std::vector<ServerChannel> live_view_channels() {
  return {channel(kMapVisualChannel, channels::kMapVisual, "foxglove.Grid", true),
          channel(kMapPathingChannel, channels::kMapPathing, "foxglove.Grid", true),
          channel(kScanChannel, channels::kLidarScan, "foxglove.LaserScan", true),
          channel(kPoseChannel, channels::kPoseEstimate, "foxglove.PoseInFrame"),
          channel(kTransformsChannel, "TF", "foxglove.FrameTransforms"),
          channel(kPathChannel, channels::kPath, "foxglove.PosesInFrame", true),
          channel(kLandmarksChannel, channels::kLandmarks, "foxglove.SceneUpdate", true),
          channel(kGroundTruthChannel, channels::kGroundTruth, "foxglove.PoseInFrame", true),
          channel(kServiceStatusChannel, channels::kServiceStatus, "slamnav.service_status_t"),
          channel(kNavigationStatusChannel, channels::kNavigationStatus,
                  "slamnav.navigation_status_t")};
}

LiveView::LiveView(LiveViewConfig config, Sink sink) : config_(config), sink_(std::move(sink)) {
  visual_.channel_id = kMapVisualChannel;
  pathing_.channel_id = kMapPathingChannel;
}

void LiveView::on_map(const occupancy_grid_t& msg, double now_s) {
  if (static_cast<int64_t>(msg.width) * msg.height > config_.max_map_cells)
    throw std::invalid_argument("occupancy_grid_t of " + std::to_string(msg.width) + " x " +
                                std::to_string(msg.height) + " cells is over max_map_cells (" +
                                std::to_string(config_.max_map_cells) + ")");
  if (msg.kind == "visual")
    offer_map(visual_, msg, now_s);
  else if (msg.kind == "pathing")
    offer_map(pathing_, msg, now_s);
  else
    throw std::invalid_argument("occupancy_grid_t kind '" + msg.kind +
                                "' is neither visual nor pathing");
}

void LiveView::offer_map(MapSlot& slot, const occupancy_grid_t& msg, double now_s) {
  slot.pending = msg;
  if (now_s - slot.last_sent_s >= 1.0 / config_.max_map_rate) send_map(slot, now_s);
}

void LiveView::tick(double now_s) {
  for (MapSlot* slot : {&visual_, &pathing_})
    if (slot->pending && now_s - slot->last_sent_s >= 1.0 / config_.max_map_rate)
      send_map(*slot, now_s);
}

void LiveView::send_map(MapSlot& slot, double now_s) {
  const occupancy_grid_t msg = std::move(*slot.pending);
  slot.pending.reset();
  const OccupancyMap map = from_message(msg);
  std::string geometry = geometry_key(msg);
  if (map.cells() == slot.last_cells && geometry == slot.last_geometry) {
    ++maps_unchanged_;
    return;
  }
  send(slot.channel_id, msg.utime, grid_message(map, msg.utime).dump());
  slot.last_cells = map.cells();
  slot.last_geometry = std::move(geometry);
  slot.last_sent_s = now_s;
  ++maps_sent_;
}

void LiveView::on_scan(const laser_scan_t& msg) {
  send(kScanChannel, msg.utime, laser_scan_message(msg).dump());
}

void LiveView::on_odometry(const wheel_odometry_t& msg) {
  odometry_.push(msg.utime, {msg.x, msg.y, msg.theta});
}

void LiveView::on_pose(const pose_estimate_t& msg) {
  const Pose2 map_from_base(msg.x, msg.y, msg.theta);
  send(kPoseChannel, msg.utime, pose_in_frame(msg.utime, map_from_base, kMapFrame).dump());
  // Without odometry the odom frame is the map frame.
  const Pose2 odom_from_base = odometry_.at(msg.utime).value_or(map_from_base);
  send(
      kTransformsChannel, msg.utime,
      frame_transforms(msg.utime, map_from_base * odom_from_base.inverse(), odom_from_base).dump());
}

void LiveView::on_path(const path_t& msg) {
  send(kPathChannel, msg.utime, path_message(msg).dump());
}

void LiveView::on_landmarks(const landmarks_t& msg) {
  send(kLandmarksChannel, msg.utime, landmarks_scene(msg).dump());
}

void LiveView::on_ground_truth(const ground_truth_t& msg) {
  send(kGroundTruthChannel, msg.utime,
       pose_in_frame(msg.utime, {msg.x, msg.y, msg.theta}, kMapFrame).dump());
}

void LiveView::on_service_status(const service_status_t& msg) {
  send(kServiceStatusChannel, msg.utime,
       service_status_message(msg).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
}

void LiveView::on_navigation_status(const navigation_status_t& msg) {
  send(kNavigationStatusChannel, msg.utime,
       navigation_status_message(msg).dump(-1, ' ', false,
                                           nlohmann::json::error_handler_t::replace));
}

void LiveView::send(uint32_t channel_id, int64_t utime, const std::string& payload) {
  sink_(channel_id, static_cast<uint64_t>(std::max<int64_t>(utime, 0)) * 1000, payload);
}

}  // namespace slamnav::bridge
