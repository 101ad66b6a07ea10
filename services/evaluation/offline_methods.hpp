#pragma once
// Every localisation method slamnav-offline and the benchmarks can run, by name, with the
// one config file that sets them all up. Each method is the library its service runs.
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "landmarks/landmark_config.hpp"
#include "mapper/mapper_config.hpp"
#include "odometry_noise.hpp"
#include "offline_runner.hpp"

namespace slamnav::eval {

struct OfflineConfig {
  OdometryNoise odometry_noise;
  // methods icp and icp-pcl (the matcher is set by the method name), graph and gmapping
  mapper::MapperConfig mapper;
  landmarks::LandmarkSlamConfig
      landmarks;  // fastslam1, fastslam2, simpleslam (filter.method set by the name)
  template <class V>
  void visit(V& v) {
    v.section("odometry_noise", odometry_noise);
    v.section("mapper", mapper);
    v.section("landmarks", landmarks);
  }
};

using MethodFactory = std::function<std::unique_ptr<OfflineMethod>(const OfflineConfig&)>;
const std::map<std::string, MethodFactory>& offline_methods();
// Both throw std::invalid_argument listing the known methods.
const MethodFactory& offline_method(const std::string& name);
std::unique_ptr<OfflineMethod> make_offline_method(const std::string& name,
                                                   const OfflineConfig& config);
std::string offline_method_names();

}  // namespace slamnav::eval
