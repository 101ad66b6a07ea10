// slamnav-mapper: LIDAR_SCAN + WHEEL_ODOMETRY -> POSE_ESTIMATE on every scan, MAP_VISUAL and
// MAP_PATHING every publish_period of scan time, and the map saved into map_dir. The config's
// method picks the library: the icp Mapper, the GraphMapper, the GmappingMapper or the
// HectorMapper (each with its live map).
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include "gmapping.hpp"
#include "graph_mapper.hpp"
#include "hector.hpp"
#include "mapper.hpp"
#include "mapper_service_config.hpp"
#include "slamnav/common/channels.hpp"
#include "slamnav/common/depth_frame_check.hpp"
#include "slamnav/common/grid_message.hpp"
#include "slamnav/common/lcm_convert.hpp"
#include "slamnav/common/lcm_node.hpp"
#include "slamnav/common/odometry_stitcher.hpp"
#include "slamnav/common/process_stats.hpp"
#include "slamnav/common/scan_hold.hpp"
#include "slamnav/common/service.hpp"
#include "slamnav/common/time_units.hpp"
#include "slamnav/laser_scan_t.hpp"
#include "slamnav/pose_estimate_t.hpp"
#include "slamnav/wheel_odometry_t.hpp"

namespace {

using slamnav::mapper::GmappingMapper;
using slamnav::mapper::GraphMapper;
using slamnav::mapper::HectorMapper;
using slamnav::mapper::LiveMap;
using slamnav::mapper::Mapper;
using slamnav::mapper::MapperServiceConfig;
using slamnav::mapper::TrackingStatus;

bool resumes(const MapperServiceConfig& config) {
  if (!config.resume || config.map_dir.empty() || !Mapper::has_saved_map(config.map_dir))
    return false;
  spdlog::info("resuming from the map saved in {}", config.map_dir);
  return true;
}

Mapper make_icp_mapper(const MapperServiceConfig& config) {
  if (!config.load_map.empty()) {
    spdlog::info("localising in the map in {}", config.load_map);
    return Mapper::load(config.load_map, config.mapper);
  }
  if (resumes(config)) return Mapper::load(config.map_dir, config.mapper);
  return Mapper(config.mapper);
}

GraphMapper make_graph_mapper(const MapperServiceConfig& config) {
  if (resumes(config)) return GraphMapper::load(config.map_dir, config.mapper, LiveMap::kOn);
  return GraphMapper(config.mapper, LiveMap::kOn);
}

// Methods that start anew: a saved map in map_dir with resume on is refused rather than
// overwritten. `missing` is what a saved map lacks for the method.
void refuse_resume(const MapperServiceConfig& config, const std::string& missing) {
  if (config.resume && !config.map_dir.empty() && Mapper::has_saved_map(config.map_dir)) {
    throw std::runtime_error("method " + config.method + " cannot resume the map saved in " +
                             config.map_dir + " (a saved map holds no " + missing +
                             "): move it away or set resume: false");
  }
}

GmappingMapper make_gmapping_mapper(const MapperServiceConfig& config) {
  refuse_resume(config, "particles");
  return GmappingMapper(config.mapper, LiveMap::kOn);
}

HectorMapper make_hector_mapper(const MapperServiceConfig& config) {
  refuse_resume(config, "log-odds grids");
  return HectorMapper(config.mapper, LiveMap::kOn);
}

std::string counts_of(const Mapper& mapper) {
  return slamnav::mapper::to_string(mapper.counts());
}

std::string counts_of(const GraphMapper& mapper) {
  auto counts = slamnav::mapper::to_map(mapper.counts());
  counts.merge(slamnav::mapper::to_map(mapper.graph_counts()));
  return slamnav::mapper::to_string(counts);
}

std::string counts_of(const GmappingMapper& mapper) {
  auto counts = slamnav::mapper::to_map(mapper.counts());
  counts.merge(slamnav::mapper::to_map(mapper.filter_counts()));
  return slamnav::mapper::to_string(counts);
}

std::string counts_of(const HectorMapper& mapper) {
  auto counts = slamnav::mapper::to_map(mapper.counts());
  counts.merge(slamnav::mapper::to_map(mapper.hector_counts()));
  return slamnav::mapper::to_string(counts);
}

int8_t to_service_state(TrackingStatus s) {
  switch (s) {
    case TrackingStatus::kOk:
      return slamnav::service_status_t::STATE_OK;
    case TrackingStatus::kDegraded:
      return slamnav::service_status_t::STATE_DEGRADED;
    case TrackingStatus::kLost:
      return slamnav::service_status_t::STATE_LOST;
  }
  return slamnav::service_status_t::STATE_LOST;
}

int8_t to_message_status(TrackingStatus s) {
  switch (s) {
    case TrackingStatus::kOk:
      return slamnav::pose_estimate_t::STATUS_OK;
    case TrackingStatus::kDegraded:
      return slamnav::pose_estimate_t::STATUS_DEGRADED;
    case TrackingStatus::kLost:
      return slamnav::pose_estimate_t::STATUS_LOST;
  }
  return slamnav::pose_estimate_t::STATUS_LOST;
}

template <class M>
class MapperService {
 public:
  MapperService(const MapperServiceConfig& config, M mapper, std::string source,
                slamnav::LcmNode& node)
      : config_(config),
        mapper_(std::move(mapper)),
        source_(std::move(source)),
        node_(node),
        depth_(config.depth_obstacles, config.mapper.map.resolution) {
    node_.subscribe<slamnav::wheel_odometry_t>(config_.odometry_channel, this,
                                               &MapperService::on_odometry);
    if (config_.depth_obstacles.enabled) {
      node_.subscribe<slamnav::depth_image_t>(slamnav::channels::kDepthImage, this,
                                              &MapperService::on_depth);
    }
    node_.subscribe<slamnav::laser_scan_t>(
        slamnav::channels::kLidarScan, [this](const slamnav::laser_scan_t& m) {
          for (const auto& scan : hold_.on_scan(slamnav::from_message(m))) on_scan(scan);
        });
    node_.on_shutdown([this] {
      if (const auto scan = hold_.flush()) on_scan(*scan);
      if (!save()) rescue();
    });
  }

  // Whether the map is where map_dir says at the end (or nothing was to be saved): else the
  // process exits 1.
  bool map_kept() const { return !final_save_failed_; }

 private:
  void on_scan(const slamnav::LaserScan& scan) {
    const int64_t t0 = slamnav::monotonic_us();
    const auto update = mapper_.on_scan(scan);
    const double ms = static_cast<double>(slamnav::monotonic_us() - t0) / 1e3;
    if (update.unplaced) return;  // no pose to publish before the first odometry
    publish_pose(update);
    if (config_.depth_obstacles.enabled) depth_.on_pose(update.utime, update.pose);
    if (update.status == TrackingStatus::kLost && last_status_ != TrackingStatus::kLost) {
      node_.report_error(fmt::format("lost: {} poor matches in a row (quality {:.2f})",
                                     update.poor_in_a_row, update.fit.quality));
    }
    last_status_ = update.status;
    node_.set_state(saving_fails_ && update.status == TrackingStatus::kOk
                        ? slamnav::service_status_t::STATE_DEGRADED
                        : to_service_state(update.status));
    if (scan.utime - last_publish_ >= slamnav::to_microseconds(config_.publish_period)) {
      publish_maps(scan.utime);
      last_publish_ = scan.utime;
    }
    if (!config_.map_dir.empty() &&
        scan.utime - last_save_ >= slamnav::to_microseconds(config_.save_period)) {
      if (last_save_ != 0) save();
      last_save_ = scan.utime;
    }
    node_.set_detail(fmt::format("{} q={:.2f} {:.2f} ms ref={} mem={:.1f} MB {}",
                                 slamnav::mapper::to_string(update.status), update.fit.quality, ms,
                                 mapper_.map().reference_size(),
                                 static_cast<double>(mapper_.map().memory_bytes()) / 1e6,
                                 counts_of(mapper_)) +
                     depth_detail());
  }

  std::string depth_detail() const {
    if (!config_.depth_obstacles.enabled) return "";
    return fmt::format(" depth frames {} ({} dropped), {} cells blocking", depth_.frames_used(),
                       depth_.frames_dropped(), depth_.layer().blocking_cells());
  }

  void on_depth(const slamnav::depth_image_t& m) {
    if (auto frame = depth_check_.accept(m, node_)) depth_.on_frame(std::move(*frame));
  }

  void publish_pose(const slamnav::mapper::ScanUpdate& u) {
    slamnav::PoseEstimate p;
    p.utime = u.utime;
    p.pose = u.pose;
    p.covariance = u.covariance;
    p.source = source_;
    p.status = to_message_status(u.status);
    p.match_quality = static_cast<float>(u.fit.quality);
    node_.publish(slamnav::channels::kPoseEstimate, slamnav::to_message(p));
  }

  void publish_maps(int64_t utime) {
    const auto& map = mapper_.map();
    auto visual = map.visual_map(config_.publish_margin);
    auto pathing = map.pathing_map(config_.publish_margin);
    if (config_.depth_obstacles.enabled) {
      // In the visual map too: the controller's crash check measures clearance in it.
      depth_.layer().block(visual, 0.0);
      depth_.layer().block(pathing, config_.mapper.map.robot_radius);
    }
    node_.publish(slamnav::channels::kMapVisual, slamnav::to_message(visual, "visual", utime));
    node_.publish(slamnav::channels::kMapPathing, slamnav::to_message(pathing, "pathing", utime));
  }

  void on_odometry(const slamnav::wheel_odometry_t& m) {
    const int restarts = odometry_.restarts();
    const auto pose = odometry_.continued(slamnav::from_message(m)).pose;
    mapper_.on_odometry(m.utime, pose);
    if (config_.depth_obstacles.enabled) depth_.on_odometry(m.utime, pose);
    if (const auto scan = hold_.on_odometry(m.utime)) on_scan(*scan);
    // The base restarted: the saved map is related to its old frame. Saved now, a mapper killed
    // before the next save_period resumes in the new one (the chaos run met that).
    if (odometry_.restarts() != restarts) save();
  }

  // False when the save failed (reported; the service is degraded until a save succeeds).
  bool save() {
    if (config_.map_dir.empty() || mapper_.map().reference_size() == 0) return true;
    try {
      mapper_.save(config_.map_dir, odometry_.odometry_from_driver());
      saving_fails_ = false;
      return true;
    } catch (const std::exception& e) {
      node_.report_error("saving the map into " + config_.map_dir + " failed: " + e.what());
      saving_fails_ = true;
      return false;
    }
  }

  // The last save failed (the folder was removed, replaced by a file or its disk is full): the
  // map goes beside it, or into the temporary folder, rather than being lost with the process.
  void rescue() {
    final_save_failed_ = true;
    const std::string name = fmt::format("{}.unsaved-{}", config_.map_dir, ::getpid());
    const std::string spare =
        (std::filesystem::temp_directory_path() / std::filesystem::path(name).filename()).string();
    for (const std::string& dir : {name, spare}) {
      try {
        mapper_.save(dir, odometry_.odometry_from_driver());
        node_.report_error("the map is saved in " + dir + " instead of " + config_.map_dir);
        return;
      } catch (const std::exception& e) {
        node_.report_error("saving the map into " + dir + " failed too: " + e.what());
      }
    }
  }

  MapperServiceConfig config_;
  M mapper_;
  std::string source_;  // POSE_ESTIMATE's source
  slamnav::LcmNode& node_;
  slamnav::OdometryStitcher odometry_;  // a restarted base driver's odometry continued
  slamnav::mapper::DepthObstacles depth_;
  slamnav::DepthFrameCheck depth_check_;
  slamnav::ScanHold hold_;  // a scan waits for the odometry of its time
  int64_t last_publish_ = INT64_MIN / 2;
  int64_t last_save_ = 0;
  bool saving_fails_ = false;
  bool final_save_failed_ = false;
  TrackingStatus last_status_ = TrackingStatus::kOk;
};

// The node's exit code, or 1 when the map could not be saved where it was asked to be.
template <class M>
int finish(slamnav::LcmNode& node, const MapperService<M>& service) {
  const int code = node.run();
  return service.map_kept() ? code : 1;
}

}  // namespace

int main(int argc, char** argv) {
  return slamnav::run_guarded("slamnav-mapper", [&] {
    CLI::App app{"ICP mapper: pose estimates and occupancy maps from scans and odometry"};
    slamnav::ServiceOptions options;
    slamnav::add_service_options(app, options);
    std::string map_dir, load_map;
    app.add_option("--map-dir", map_dir,
                   "save (and resume) the map here (overrides the config's map_dir)");
    app.add_option("--load-map", load_map, "localise in this saved map (overrides load_map)");
    std::vector<double> initial_pose;
    app.add_option("--initial-pose", initial_pose,
                   "x y theta of the robot in a new map (overrides mapper.initial_pose)")
        ->expected(3);
    slamnav::parse_options(app, argc, argv);

    auto config = slamnav::start_service<MapperServiceConfig>("mapper", options);
    if (!map_dir.empty()) config.map_dir = map_dir;
    if (!load_map.empty()) config.load_map = load_map;
    if (!initial_pose.empty()) config.mapper.initial_pose = initial_pose;
    if (!config.map_dir.empty()) Mapper::check_map_folder(config.map_dir);
    slamnav::LcmNode node("mapper", slamnav::resolve_lcm_url(options.lcm_url));
    slamnav::LcmNode::install_signal_handlers();
    // A map to localise in is matched by icp whatever the method: that adds nothing to a graph.
    if (config.method == "graph" && config.load_map.empty()) {
      MapperService<GraphMapper> service(config, make_graph_mapper(config), "graph", node);
      return finish(node, service);
    }
    if (config.method == "gmapping" && config.load_map.empty()) {
      MapperService<GmappingMapper> service(config, make_gmapping_mapper(config), "gmapping", node);
      return finish(node, service);
    }
    if (config.method == "hector" && config.load_map.empty()) {
      MapperService<HectorMapper> service(config, make_hector_mapper(config), "hector", node);
      return finish(node, service);
    }
    MapperService<Mapper> service(config, make_icp_mapper(config), config.mapper.match.matcher,
                                  node);
    return finish(node, service);
  });
}
