#pragma once
// slamnav's LCM messages as JSON in Foxglove's well-known schemas (foxglove.Grid, LaserScan,
// PoseInFrame, PosesInFrame, FrameTransforms, SceneUpdate), or as their own fields where no
// well-known schema fits (service and navigation status), each with its JSON schema.
// Frames: "map" (the mapper's world), "odom" (wheel odometry), "base_link" (the robot).
#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>

#include "bridge/frontier_clusters.hpp"
#include "slamnav/common/occupancy_map.hpp"
#include "slamnav/common/pose2.hpp"
#include "slamnav/landmarks_t.hpp"
#include "slamnav/laser_scan_t.hpp"
#include "slamnav/navigation_command_t.hpp"
#include "slamnav/navigation_status_t.hpp"
#include "slamnav/path_t.hpp"
#include "slamnav/service_status_t.hpp"

namespace slamnav::bridge {

inline constexpr const char* kMapFrame = "map";
inline constexpr const char* kOdomFrame = "odom";
inline constexpr const char* kBaseFrame = "base_link";

// The JSON schema (as text) of a schema name below; throws std::invalid_argument for a name
// this file does not define.
std::string schema_of(const std::string& schema_name);

// foxglove.Grid, as JSON text: one int8 field "occupancy" (0 free .. 100 occupied, -1
// unknown, as ROS's OccupancyGrid), rows along +y from the map's origin.
std::string grid_payload(const OccupancyMap& map, int64_t utime);
// foxglove.LaserScan, as JSON text, in base_link at the sensor's mount. Foxglove's scan has
// evenly spaced angles; each sample goes to the nearest of nsamples bins between the first
// and last angle, and a bin with no valid sample is null. Ranges to the millimetre.
std::string laser_scan_payload(const laser_scan_t& scan);
nlohmann::json pose_in_frame(int64_t utime, const Pose2& pose, const std::string& frame);
nlohmann::json path_message(const path_t& path);
// foxglove.FrameTransforms: map -> odom -> base_link at utime.
nlohmann::json frame_transforms(int64_t utime, const Pose2& map_from_odom,
                                const Pose2& odom_from_base);
// foxglove.SceneUpdate: one entity "landmarks" with a sphere per landmark.
nlohmann::json landmarks_scene(const landmarks_t& landmarks);
// foxglove.SceneUpdate: one entity "frontiers" with a sphere at each cluster's centroid.
nlohmann::json frontiers_scene(const std::vector<FrontierCluster>& clusters, int64_t utime);
nlohmann::json service_status_message(const service_status_t& status);
nlohmann::json navigation_status_message(const navigation_status_t& status);

// A client's command (schema "slamnav.navigation_command_t": command, x, y, and optionally
// theta, use_theta, strategy, waypoints_x, waypoints_y). Throws std::invalid_argument naming
// the field that is missing, of the wrong type, not finite, or an unknown command.
navigation_command_t navigation_command_from_json(const nlohmann::json& message, int64_t utime);
// What a client published on `topic`, as the command to send: clients may publish only on
// NAVIGATION_COMMAND. Throws std::invalid_argument for another topic, a payload that is not
// JSON, or a command navigation_command_from_json refuses.
navigation_command_t command_from_client(const std::string& topic, const std::string& payload,
                                         int64_t utime);

// Standard base64 (RFC 4648), as JSON carries Foxglove's bytes fields.
std::string base64(const uint8_t* data, size_t size);

}  // namespace slamnav::bridge
