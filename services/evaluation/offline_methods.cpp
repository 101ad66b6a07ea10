#include "offline_methods.hpp"

#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <fstream>
#include <stdexcept>

#include "landmarks/landmark_tracker.hpp"
#include "mapper/gmapping.hpp"
#include "mapper/graph_mapper.hpp"
#include "mapper/hector.hpp"
#include "mapper/mapper.hpp"

namespace slamnav::eval {
namespace {

// Dead reckoning: the odometry pose at the scan's time (the last reading, carried forward).
class OdometryMethod : public OfflineMethod {
 public:
  void on_odometry(int64_t, const OdometryReading& odometry) override { pose_ = odometry.pose; }
  Pose2 on_scan(const LaserScan&) override { return pose_; }
  Pose2 on_landmarks(int64_t, const std::vector<LandmarkObservation>&) override { return pose_; }

 private:
  Pose2 pose_;
};

// A mapper library fed from the log: odometry in, a pose per scan out, its map saved.
template <class M>
class ScanMapperMethod : public OfflineMethod {
 public:
  explicit ScanMapperMethod(const mapper::MapperConfig& config) : mapper_(config) {}
  void on_odometry(int64_t utime, const OdometryReading& odometry) override {
    mapper_.on_odometry(utime, odometry.pose);
  }
  Pose2 on_scan(const LaserScan& scan) override { return pose_ = mapper_.on_scan(scan).pose; }
  Pose2 on_landmarks(int64_t, const std::vector<LandmarkObservation>&) override { return pose_; }
  void write_outputs(const std::string& dir) const override { mapper_.save(dir); }
  std::map<std::string, long> counts() const override { return mapper::to_map(mapper_.counts()); }
  bool needs_scans() const override { return true; }

 protected:
  M mapper_;
  Pose2 pose_;
};

// The ICP mapper service's library.
using MapperMethod = ScanMapperMethod<mapper::Mapper>;

// The graph mapper: the same front end, submaps, loop closure and a pose graph. Its trajectory
// is every scan's pose after the last optimisation.
class GraphMethod : public ScanMapperMethod<mapper::GraphMapper> {
 public:
  using ScanMapperMethod::ScanMapperMethod;
  std::optional<std::vector<Pose2>> finish() override {
    mapper_.finish();
    return mapper_.scan_poses();
  }
  std::map<std::string, long> counts() const override {
    auto c = ScanMapperMethod::counts();
    c.merge(mapper::to_map(mapper_.graph_counts()));
    return c;
  }
};

// GMapping: its trajectory is the best particle's at the end of the run.
class GmappingMethod : public ScanMapperMethod<mapper::GmappingMapper> {
 public:
  using ScanMapperMethod::ScanMapperMethod;
  std::optional<std::vector<Pose2>> finish() override { return mapper_.scan_poses(); }
  std::map<std::string, long> counts() const override {
    auto c = ScanMapperMethod::counts();
    c.merge(mapper::to_map(mapper_.filter_counts()));
    return c;
  }
};

// Hector: no odometry at all (the readings reach it only for map_from_odom); its poses are
// final as they come.
class HectorMethod : public ScanMapperMethod<mapper::HectorMapper> {
 public:
  using ScanMapperMethod::ScanMapperMethod;
  std::map<std::string, long> counts() const override {
    auto c = ScanMapperMethod::counts();
    c.merge(mapper::to_map(mapper_.hector_counts()));
    return c;
  }
};

// The landmark service's library: corners from scans, or a log's own landmark observations.
class LandmarkMethod : public OfflineMethod {
 public:
  explicit LandmarkMethod(const landmarks::LandmarkSlamConfig& config) : tracker_(config) {}
  void on_odometry(int64_t utime, const OdometryReading& odometry) override {
    tracker_.on_odometry(utime, odometry.pose);
  }
  Pose2 on_scan(const LaserScan& scan) override {
    return pose_ = tracker_.on_scan(scan).estimate.pose;
  }
  Pose2 on_landmarks(int64_t utime, const std::vector<LandmarkObservation>& seen) override {
    std::vector<landmarks::Observation> obs;
    const auto& x = tracker_.config().extraction;
    for (const auto& s : seen) {
      landmarks::Observation o;
      o.range = s.range;
      o.bearing = s.bearing;
      o.id = s.id;
      o.covariance =
          Eigen::Vector2d(x.range_sigma * x.range_sigma, x.bearing_sigma * x.bearing_sigma)
              .asDiagonal();
      obs.push_back(o);
    }
    return pose_ = tracker_.on_observations(utime, std::move(obs)).estimate.pose;
  }
  // landmarks.txt: "id x y cov_xx cov_xy cov_yy" per landmark of the best particle.
  void write_outputs(const std::string& dir) const override {
    std::ofstream out(dir + "/landmarks.txt");
    out << "# id x y cov_xx cov_xy cov_yy\n";
    for (const auto& l : tracker_.landmarks()) {
      out << l.id << ' ' << l.mean.x() << ' ' << l.mean.y() << ' ' << l.covariance(0, 0) << ' '
          << l.covariance(0, 1) << ' ' << l.covariance(1, 1) << '\n';
    }
  }
  std::map<std::string, long> counts() const override {
    const auto& c = tracker_.counts();
    return {{"observations_associated", c.associated},
            {"observations_new", c.new_landmarks},
            {"observations_rejected", c.rejected}};
  }

 private:
  landmarks::LandmarkTracker tracker_;
  Pose2 pose_;
};

MethodFactory landmarks_with(const std::string& method) {
  return [method](const OfflineConfig& config) {
    landmarks::LandmarkSlamConfig c = config.landmarks;
    c.filter.method = method;
    return std::make_unique<LandmarkMethod>(c);
  };
}

MethodFactory mapper_with(const std::string& matcher) {
  return [matcher](const OfflineConfig& config) {
    mapper::MapperConfig c = config.mapper;
    c.match.matcher = matcher;
    return std::make_unique<MapperMethod>(c);
  };
}

}  // namespace

const std::map<std::string, MethodFactory>& offline_methods() {
  static const std::map<std::string, MethodFactory> methods = {
      {"odometry", [](const OfflineConfig&) { return std::make_unique<OdometryMethod>(); }},
      {"icp", mapper_with("icp")},
      {"icp-pcl", mapper_with("icp-pcl")},
      {"graph",
       [](const OfflineConfig& config) { return std::make_unique<GraphMethod>(config.mapper); }},
      {"gmapping",
       [](const OfflineConfig& config) { return std::make_unique<GmappingMethod>(config.mapper); }},
      {"hector",
       [](const OfflineConfig& config) { return std::make_unique<HectorMethod>(config.mapper); }},
      {"fastslam1", landmarks_with("fastslam1")},
      {"fastslam2", landmarks_with("fastslam2")},
      {"simpleslam", landmarks_with("simpleslam")},
  };
  return methods;
}

std::string offline_method_names() {
  return config::join(config::names_of(offline_methods()));
}

const MethodFactory& offline_method(const std::string& name) {
  const auto it = offline_methods().find(name);
  if (it == offline_methods().end()) {
    throw std::invalid_argument("--method '" + name +
                                "' is not known (known methods: " + offline_method_names() + ")");
  }
  return it->second;
}

std::unique_ptr<OfflineMethod> make_offline_method(const std::string& name,
                                                   const OfflineConfig& config) {
  return offline_method(name)(config);
}

}  // namespace slamnav::eval
