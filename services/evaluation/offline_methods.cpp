#include "offline_methods.hpp"

#include <stdexcept>

#include "mapper.hpp"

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

// The ICP mapper service's library, fed from the log.
class MapperMethod : public OfflineMethod {
 public:
  explicit MapperMethod(const mapper::MapperConfig& config) : mapper_(config) {}
  void on_odometry(int64_t utime, const OdometryReading& odometry) override {
    mapper_.on_odometry(utime, odometry.pose);
  }
  Pose2 on_scan(const LaserScan& scan) override { return pose_ = mapper_.on_scan(scan).pose; }
  Pose2 on_landmarks(int64_t, const std::vector<LandmarkObservation>&) override { return pose_; }
  void write_outputs(const std::string& dir) const override { mapper_.save(dir); }

 private:
  mapper::Mapper mapper_;
  Pose2 pose_;
};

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
  };
  return methods;
}

std::string offline_method_names() {
  std::string known;
  for (const auto& [n, f] : offline_methods()) known += (known.empty() ? "" : ", ") + n;
  return known;
}

std::unique_ptr<OfflineMethod> make_offline_method(const std::string& name, const OfflineConfig& config) {
  const auto it = offline_methods().find(name);
  if (it == offline_methods().end()) {
    throw std::invalid_argument("--method '" + name + "' is not known (known methods: " + offline_method_names() + ")");
  }
  return it->second(config);
}

}  // namespace slamnav::eval
