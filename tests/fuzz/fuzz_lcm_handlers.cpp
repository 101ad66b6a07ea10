// Malformed LCM traffic into the services: an input is a run of messages, each
// [target byte][length, 2 bytes little-endian][payload]. The target picks a subscription of the
// mapper (icp, graph, gmapping and hector, and its depth obstacles), landmark SLAM, planner,
// controller, odometry fusion (its visual odometry too) or bridge; the payload is decoded as the
// node decodes it (decode_received) and handed to the service's library as its main hands it over.
// Exceptions are what the node reports for a bad message; anything else (a crash, a sanitizer
// report, an allocation over the limit) is a finding. Each input starts every service afresh, so a
// finding replays from its input alone.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <string>
#include <vector>

#include "bridge/live_view.hpp"
#include "controller/controller.hpp"
#include "fuzz_support.hpp"
#include "landmarks/landmark_tracker.hpp"
#include "mapper/depth_layer.hpp"
#include "mapper/gmapping.hpp"
#include "mapper/graph_mapper.hpp"
#include "mapper/hector.hpp"
#include "mapper/mapper.hpp"
#include "odometry/odometry_ekf.hpp"
#include "odometry/visual_odometry.hpp"
#include "planner/navigator.hpp"
#include "slamnav/common/grid_message.hpp"
#include "slamnav/common/lcm_codec.hpp"
#include "slamnav/common/lcm_convert.hpp"
#include "slamnav/common/pose_extrapolator.hpp"
#include "slamnav/depth_image_t.hpp"
#include "slamnav/imu_t.hpp"
#include "slamnav/navigation_command_t.hpp"

namespace {

// One subscription: what it does with a payload, and a well-formed payload for the seeds.
struct Handler {
  std::string name;
  std::function<void(const uint8_t*, size_t)> handle;
  std::string sample;
};

template <class Msg>
std::string encoded(const Msg& msg) {
  std::string bytes(static_cast<size_t>(msg.getEncodedSize()), '\0');
  msg.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  return bytes;
}

// Well-formed messages of each type, as the services send them, for the seeds.
slamnav::laser_scan_t sample(const slamnav::laser_scan_t*) {
  slamnav::LaserScan scan;
  scan.utime = 1'000'000;
  scan.sensor = "rplidar_a3";
  scan.range_min = 0.15f;
  scan.range_max = 25.0f;
  scan.scan_duration = 0.1f;
  for (int i = 0; i < 360; ++i) {
    const float a = static_cast<float>(i) * 3.14159265f / 180.0f;
    scan.push_back(2.0f / std::max(std::abs(std::cos(a)), std::abs(std::sin(a))), a, 47);
  }
  return slamnav::to_message(scan);
}
slamnav::wheel_odometry_t sample(const slamnav::wheel_odometry_t*) {
  slamnav::wheel_odometry_t m{};
  m.utime = 1'000'000;
  m.x = 0.1;
  m.left_distance = m.right_distance = 0.1;
  return m;
}
slamnav::occupancy_grid_t sample(const slamnav::occupancy_grid_t*) {
  slamnav::OccupancyMap map(slamnav::GridGeometry(0.05, {-1.0, -1.0}, 40, 40), slamnav::kCellFree);
  for (int i = 0; i < 40; ++i) map.at({i, 0}) = map.at({0, i}) = slamnav::kCellOccupied;
  for (int i = 20; i < 40; ++i) map.at({i, 30}) = slamnav::kCellUnknown;
  return slamnav::to_message(map, "pathing", 1'000'000);
}
slamnav::pose_estimate_t sample(const slamnav::pose_estimate_t*) {
  slamnav::pose_estimate_t m{};
  m.utime = 1'000'000;
  m.x = 0.2;
  m.source = "icp";
  return m;
}
slamnav::navigation_command_t sample(const slamnav::navigation_command_t*) {
  slamnav::navigation_command_t m{};
  m.utime = 1'000'000;
  m.command = slamnav::navigation_command_t::COMMAND_GO_TO;
  m.x = 0.5;
  m.y = 0.5;
  return m;
}
slamnav::path_t sample(const slamnav::path_t*) {
  slamnav::path_t m{};
  m.utime = 1'000'000;
  m.planner = "astar";
  m.x = {0.0, 0.5, 1.0};
  m.y = {0.0, 0.0, 0.5};
  m.npoints = 3;
  return m;
}
slamnav::landmarks_t sample(const slamnav::landmarks_t*) {
  slamnav::landmarks_t m{};
  m.utime = 1'000'000;
  m.source = "fastslam2";
  m.ids = {1};
  m.x = {1.0};
  m.y = {2.0};
  m.covariance = {{0.01, 0.0, 0.01}};
  m.nlandmarks = 1;
  return m;
}
slamnav::ground_truth_t sample(const slamnav::ground_truth_t*) {
  slamnav::ground_truth_t m{};
  m.utime = 1'000'000;
  return m;
}
slamnav::service_status_t sample(const slamnav::service_status_t*) {
  slamnav::service_status_t m{};
  m.utime = 1'000'000;
  m.name = "mapper";
  m.detail = "ok q=0.9";
  return m;
}
slamnav::imu_t sample(const slamnav::imu_t*) {
  slamnav::imu_t m{};
  m.utime = 1'010'000;
  m.sensor = "sim_imu";
  m.angular_velocity[2] = 0.1;
  m.linear_acceleration[2] = 9.81;
  m.orientation[0] = 1.0;
  m.orientation_covariance[0] = -1.0;
  return m;
}
slamnav::depth_image_t sample(const slamnav::depth_image_t*) {
  slamnav::depth_image_t m{};
  m.utime = 1'000'000;
  m.camera = "sim_depth";
  m.width = 16;
  m.height = 12;
  m.fx = m.fy = 8.6;
  m.cx = 8.0;
  m.cy = 6.0;
  m.mount_x = 0.15;
  m.mount_z = 0.45;
  m.mount_pitch = 0.35;
  m.size = m.width * m.height;
  for (int v = 0; v < m.height; ++v)
    for (int u = 0; u < m.width; ++u) m.depth_mm.push_back(static_cast<int16_t>(900 + 40 * v));
  return m;
}
slamnav::navigation_status_t sample(const slamnav::navigation_status_t*) {
  slamnav::navigation_status_t m{};
  m.utime = 1'000'000;
  m.detail = "exploring";
  return m;
}

// A handler that decodes its payload as Msg, as the node does, and gives it to `use`.
template <class Msg, class F>
Handler decoding(std::string name, F use) {
  return {std::move(name),
          [use](const uint8_t* data, size_t size) {
            Msg msg;
            if (!slamnav::decode_received(data, static_cast<int64_t>(size), msg)) return;
            use(msg);
          },
          encoded(sample(static_cast<const Msg*>(nullptr)))};
}

template <class M>
void add_mapper(const std::string& method, M& mapper, std::vector<Handler>& handlers) {
  handlers.push_back(decoding<slamnav::laser_scan_t>(
      method + "_scan",
      [&](const slamnav::laser_scan_t& m) { mapper.on_scan(slamnav::from_message(m)); }));
  handlers.push_back(decoding<slamnav::wheel_odometry_t>(
      method + "_odometry", [&](const slamnav::wheel_odometry_t& m) {
        mapper.on_odometry(m.utime, slamnav::from_message(m).pose);
      }));
}

void apply(slamnav::planner::Navigator& navigator, const slamnav::navigation_command_t& c) {
  using C = slamnav::navigation_command_t;
  if (c.command == C::COMMAND_STOP) navigator.stop(c.utime);
  if (c.command == C::COMMAND_EXPLORE) navigator.explore(c.utime, c.strategy);
  if (c.command == C::COMMAND_GO_TO) navigator.go_to(c.utime, {c.x, c.y});
  if (c.command == C::COMMAND_FOLLOW) navigator.follow(c.utime, slamnav::waypoints_of(c));
  if (c.command == C::COMMAND_FOLLOW_WALL) navigator.follow_wall(c.utime, c.side);
}

// As slamnav-controller's on_command.
void apply(slamnav::controller::Controller& controller, const slamnav::navigation_command_t& c) {
  using C = slamnav::navigation_command_t;
  if (c.command == C::COMMAND_STOP) controller.stop();
  if (c.command == C::COMMAND_GO_TO) controller.follow_paths();
  if (c.command != C::COMMAND_FOLLOW_WALL) return;
  try {
    controller.follow_wall(c.side, c.wall_distance);
  } catch (const std::invalid_argument&) {
  }
}

slamnav::mapper::DepthLayerConfig enabled_depth() {
  slamnav::mapper::DepthLayerConfig c;
  c.enabled = true;
  return c;
}

template <class T>
struct method_argument;
template <class C, class A>
struct method_argument<void (C::*)(const A&)> {
  using type = A;
};

slamnav::odometry::VisualOdometryConfig enabled_visual_odometry() {
  slamnav::odometry::VisualOdometryConfig c;
  c.enabled = true;
  return c;
}

struct Services {
  slamnav::mapper::Mapper icp{slamnav::mapper::MapperConfig{}};
  slamnav::mapper::GraphMapper graph{slamnav::mapper::MapperConfig{},
                                     slamnav::mapper::LiveMap::kOn};
  slamnav::mapper::GmappingMapper gmapping{slamnav::mapper::MapperConfig{},
                                           slamnav::mapper::LiveMap::kOn};
  slamnav::mapper::HectorMapper hector{slamnav::mapper::MapperConfig{},
                                       slamnav::mapper::LiveMap::kOn};
  slamnav::landmarks::LandmarkTracker landmarks{slamnav::landmarks::LandmarkSlamConfig{}};
  slamnav::planner::Navigator navigator{slamnav::planner::PlannerConfig{},
                                        slamnav::planner::NavigatorConfig{}};
  slamnav::controller::Controller controller{slamnav::controller::ControllerConfig{}};
  slamnav::odometry::OdometryEkf fusion{slamnav::odometry::FusionConfig{}};
  slamnav::odometry::VisualOdometry visual{enabled_visual_odometry()};
  slamnav::mapper::DepthObstacles depth{enabled_depth(), 0.05};
  slamnav::bridge::LiveView view{
      slamnav::bridge::LiveViewConfig{},
      {[](uint32_t, uint64_t, std::string) {}, [](uint32_t) { return true; }, [] { return 0.0; }}};
  std::vector<Handler> handlers;

  Services() {
    add_mapper("icp", icp, handlers);
    add_mapper("graph", graph, handlers);
    add_mapper("gmapping", gmapping, handlers);
    handlers.push_back(decoding<slamnav::laser_scan_t>(
        "landmarks_scan",
        [this](const slamnav::laser_scan_t& m) { landmarks.on_scan(slamnav::from_message(m)); }));
    handlers.push_back(decoding<slamnav::wheel_odometry_t>(
        "landmarks_odometry", [this](const slamnav::wheel_odometry_t& m) {
          landmarks.on_odometry(m.utime, slamnav::from_message(m).pose);
        }));
    handlers.push_back(decoding<slamnav::occupancy_grid_t>(
        "planner_map", [this](const slamnav::occupancy_grid_t& m) {
          navigator.on_map(slamnav::from_message(m));
        }));
    handlers.push_back(decoding<slamnav::pose_estimate_t>(
        "planner_pose", [this](const slamnav::pose_estimate_t& p) {
          navigator.on_pose(p.utime, slamnav::Pose2(p.x, p.y, p.theta));
        }));
    handlers.push_back(decoding<slamnav::navigation_command_t>(
        "planner_command",
        [this](const slamnav::navigation_command_t& c) { apply(navigator, c); }));
    handlers.push_back(decoding<slamnav::path_t>("controller_path", [this](
                                                                        const slamnav::path_t& p) {
      controller.set_path(p.status == slamnav::path_t::STATUS_OK ? slamnav::points_of(p)
                                                                 : std::vector<Eigen::Vector2d>{},
                          p.utime);
    }));
    handlers.push_back(decoding<slamnav::occupancy_grid_t>(
        "controller_map", [this](const slamnav::occupancy_grid_t& m) {
          controller.set_map(slamnav::from_message(m));
        }));
    handlers.push_back(decoding<slamnav::pose_estimate_t>(
        "controller_pose", [this](const slamnav::pose_estimate_t& p) {
          controller.on_estimate(p.utime, slamnav::from_message(p).pose,
                                 p.status == slamnav::pose_estimate_t::STATUS_LOST);
        }));
    handlers.push_back(decoding<slamnav::wheel_odometry_t>(
        "controller_odometry", [this](const slamnav::wheel_odometry_t& o) {
          controller.on_odometry(o.utime, slamnav::from_message(o).pose);
        }));
    slamnav::bridge::for_each_input([this](const char* channel, auto method) {
      using Msg = std::decay_t<typename method_argument<decltype(method)>::type>;
      handlers.push_back(decoding<Msg>(std::string("bridge_") + channel,
                                       [this, method](const Msg& m) { (view.*method)(m); }));
    });
    // Last, so the regression seeds' target bytes keep naming the handlers they named.
    add_mapper("hector", hector, handlers);
    handlers.push_back(decoding<slamnav::navigation_command_t>(
        "controller_command",
        [this](const slamnav::navigation_command_t& c) { apply(controller, c); }));
    handlers.push_back(decoding<slamnav::laser_scan_t>(
        "controller_scan",
        [this](const slamnav::laser_scan_t& m) { controller.on_scan(slamnav::from_message(m)); }));
    handlers.push_back(decoding<slamnav::navigation_status_t>(
        "planner_wall_status", [this](const slamnav::navigation_status_t& s) {
          navigator.wall_following_ended(s.stage == slamnav::navigation_status_t::STAGE_DONE,
                                         s.detail);
        }));
    handlers.push_back(decoding<slamnav::wheel_odometry_t>(
        "odometry_wheels", [this](const slamnav::wheel_odometry_t& m) {
          fusion.add_wheels(slamnav::from_message(m));
        }));
    handlers.push_back(decoding<slamnav::imu_t>("odometry_imu", [this](const slamnav::imu_t& m) {
      fusion.add_gyro(m.utime, m.angular_velocity[2]);
    }));
    // As slamnav-mapper's on_depth, then placed at once (as by the next scan's pose).
    handlers.push_back(
        decoding<slamnav::depth_image_t>("mapper_depth", [this](const slamnav::depth_image_t& m) {
          slamnav::DepthImage frame = slamnav::from_message(m);
          if (!slamnav::depth_frame_problem(frame).empty()) return;
          depth.on_frame(std::move(frame));
          depth.on_pose(m.utime, slamnav::Pose2(1.0, 2.0, 0.5));
        }));
    // As slamnav-odometry's on_depth: the visual odometry and the filter.
    handlers.push_back(
        decoding<slamnav::depth_image_t>("odometry_depth", [this](const slamnav::depth_image_t& m) {
          const slamnav::DepthImage frame = slamnav::from_message(m);
          if (!slamnav::depth_frame_problem(frame).empty()) return;
          fusion.add_frame(frame.utime, visual.add(frame));
        }));
  }
};

std::string record(size_t target, const std::string& payload) {
  std::string r(3, '\0');
  r[0] = static_cast<char>(target);
  r[1] = static_cast<char>(payload.size() & 0xff);
  r[2] = static_cast<char>(payload.size() >> 8);
  return r + payload.substr(0, 0xffff);
}

// A seed per subscription with its sample, and one with every sample in turn.
void write_seeds(const std::function<void(const std::string&, const std::string&)>& write) {
  const Services services;
  std::string all;
  for (size_t i = 0; i < services.handlers.size(); ++i) {
    const Handler& h = services.handlers[i];
    write(h.name, record(i, h.sample));
    all += record(i, h.sample);
  }
  write("all", all);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  slamnav::fuzz::write_seeds_if_asked(write_seeds);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Services services;
  size_t i = 0;
  while (i + 3 <= size) {
    const size_t target = data[i] % services.handlers.size();
    const size_t length = std::min<size_t>(data[i + 1] | (data[i + 2] << 8), size - i - 3);
    try {
      services.handlers[target].handle(data + i + 3, length);
    } catch (const std::exception&) {
    }
    i += 3 + length;
  }
  return 0;
}
