#include "bridge/live_view.hpp"

#include <algorithm>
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

// A map is the same as the last one sent when its geometry, encoding and encoded bytes are: the
// comparison is made before decoding, so an unchanged map costs no decompression.
bool same_map(const occupancy_grid_t& a, const occupancy_grid_t& b) {
  return a.resolution == b.resolution && a.origin_x == b.origin_x && a.origin_y == b.origin_y &&
         a.width == b.width && a.height == b.height && a.encoding == b.encoding && a.data == b.data;
}

}  // namespace

std::vector<ServerChannel> live_view_channels() {
  return {
      channel(kMapVisualChannel, channels::kMapVisual, "foxglove.Grid", true),
      channel(kMapPathingChannel, channels::kMapPathing, "foxglove.Grid", true),
      channel(kScanChannel, channels::kLidarScan, "foxglove.LaserScan", true),
      channel(kPoseChannel, channels::kPoseEstimate, "foxglove.PoseInFrame"),
      channel(kTransformsChannel, "TF", "foxglove.FrameTransforms"),
      channel(kPathChannel, channels::kPath, "foxglove.PosesInFrame", true),
      channel(kLandmarksChannel, channels::kLandmarks, "foxglove.SceneUpdate", true),
      channel(kGroundTruthChannel, channels::kGroundTruth, "foxglove.PoseInFrame", true),
      channel(kServiceStatusChannel, channels::kServiceStatus, "slamnav.service_status_t"),
      channel(kNavigationStatusChannel, channels::kNavigationStatus, "slamnav.navigation_status_t"),
      channel(kFrontiersChannel, "FRONTIERS", "foxglove.SceneUpdate", true)};
}

LiveView::LiveView(LiveViewConfig config, LiveViewPort port)
    : config_(config), port_(std::move(port)) {
  visual_.channel_id = kMapVisualChannel;
  pathing_.channel_id = kMapPathingChannel;
}

void LiveView::on_map(const occupancy_grid_t& msg) {
  if (static_cast<int64_t>(msg.width) * msg.height > config_.max_map_cells)
    throw std::invalid_argument("occupancy_grid_t of " + std::to_string(msg.width) + " x " +
                                std::to_string(msg.height) + " cells is over max_map_cells (" +
                                std::to_string(config_.max_map_cells) + ")");
  if (msg.kind == "visual")
    offer_map(visual_, msg);
  else if (msg.kind == "pathing")
    offer_map(pathing_, msg);
  else
    throw std::invalid_argument("occupancy_grid_t kind '" + msg.kind +
                                "' is neither visual nor pathing");
}

void LiveView::offer_map(MapSlot& slot, const occupancy_grid_t& msg) {
  slot.pending = msg;
  if (map_due(slot)) send_map(slot);
}

bool LiveView::map_due(MapSlot& slot) {
  const double now = port_.now_s();
  if (slot.credited_s)
    slot.credit =
        std::min(kMapBurst, slot.credit + (now - *slot.credited_s) * config_.max_map_rate);
  slot.credited_s = now;
  return slot.credit >= 1.0;
}

std::optional<double> LiveView::seconds_until_map_due() const {
  std::optional<double> soonest;
  const double now = port_.now_s();
  for (const MapSlot* slot : {&visual_, &pathing_}) {
    if (!slot->pending || !slot->credited_s) continue;
    const double due = *slot->credited_s + (1.0 - slot->credit) / config_.max_map_rate;
    const double wait = std::max(0.0, due - now);
    soonest = std::min(soonest.value_or(wait), wait);
  }
  return soonest;
}

void LiveView::tick() {
  for (MapSlot* slot : {&visual_, &pathing_})
    if (slot->pending && map_due(*slot)) send_map(*slot);
}

void LiveView::send_map(MapSlot& slot) {
  occupancy_grid_t msg = std::move(*slot.pending);
  slot.pending.reset();
  if (slot.last_sent && same_map(msg, *slot.last_sent)) {
    ++maps_unchanged_;
    return;
  }
  const OccupancyMap map = from_message(msg);
  send(slot.channel_id, msg.utime, grid_payload(map, msg.utime));
  if (slot.channel_id == kMapPathingChannel)
    send(kFrontiersChannel, msg.utime,
         frontiers_scene(frontier_clusters(map, config_.min_frontier_cells), msg.utime).dump());
  slot.last_sent = std::move(msg);
  slot.credit -= 1.0;
  ++maps_sent_;
}

bool LiveView::stream_due(uint32_t channel_id) {
  if (!port_.wanted(channel_id)) return false;
  const double now = port_.now_s();
  const auto last = last_streamed_s_.find(channel_id);
  if (last != last_streamed_s_.end() && now - last->second < 1.0 / config_.max_stream_rate)
    return false;
  last_streamed_s_[channel_id] = now;
  return true;
}

void LiveView::on_scan(const laser_scan_t& msg) {
  if (!stream_due(kScanChannel)) return;
  send(kScanChannel, msg.utime, laser_scan_payload(msg));
}

void LiveView::on_odometry(const wheel_odometry_t& msg) {
  odometry_.push(msg.utime, {msg.x, msg.y, msg.theta});
}

void LiveView::on_pose(const pose_estimate_t& msg) {
  if (!stream_due(kPoseChannel)) return;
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
  if (!stream_due(kLandmarksChannel)) return;
  send(kLandmarksChannel, msg.utime, landmarks_scene(msg).dump());
}

void LiveView::on_ground_truth(const ground_truth_t& msg) {
  if (!stream_due(kGroundTruthChannel)) return;
  send(kGroundTruthChannel, msg.utime,
       pose_in_frame(msg.utime, {msg.x, msg.y, msg.theta}, kMapFrame).dump());
}

void LiveView::on_service_status(const service_status_t& msg) {
  if (!port_.wanted(kServiceStatusChannel)) return;
  send(kServiceStatusChannel, msg.utime,
       service_status_message(msg).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
}

void LiveView::on_navigation_status(const navigation_status_t& msg) {
  if (!port_.wanted(kNavigationStatusChannel)) return;
  send(kNavigationStatusChannel, msg.utime,
       navigation_status_message(msg).dump(-1, ' ', false,
                                           nlohmann::json::error_handler_t::replace));
}

void LiveView::send(uint32_t channel_id, int64_t utime, const std::string& payload) {
  port_.send(channel_id, static_cast<uint64_t>(std::max<int64_t>(utime, 0)) * 1000, payload);
}

}  // namespace slamnav::bridge
