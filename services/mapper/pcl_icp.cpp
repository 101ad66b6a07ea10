// The reference matcher: PCL's ICP with 2D transformation estimation, against a cloud of the
// map's reference points (rebuilt, with its k-d tree, whenever the reference changes).
#include <pcl/console/print.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/icp.h>
#include <pcl/registration/transformation_estimation_2D.h>

#include <cmath>

#include "scan_matcher.hpp"

namespace slamnav::mapper {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

class PclIcp : public ScanMatcher {
 public:
  explicit PclIcp(const MatchConfig& config) : config_(config) {
    pcl::console::setVerbosityLevel(
        pcl::console::L_ALWAYS);  // "not enough correspondences" is a poor match here
    icp_.setTransformationEstimation(
        std::make_shared<
            pcl::registration::TransformationEstimation2D<pcl::PointXYZ, pcl::PointXYZ>>());
    icp_.setMaximumIterations(config.max_iterations);
    icp_.setMaxCorrespondenceDistance(config.max_correspondence);
    icp_.setTransformationEpsilon(1e-10);
    icp_.setEuclideanFitnessEpsilon(1e-8);
  }

  MatchResult match(const ScanMap& map, const std::vector<Eigen::Vector2d>& points,
                    const Pose2& guess) override {
    if (!target_ || version_ != map.reference_version()) rebuild_target(map);
    auto source = std::make_shared<Cloud>();
    source->reserve(points.size());
    for (const auto& p : points)
      source->push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()), 0.0f));
    icp_.setInputSource(source);
    Eigen::Matrix4f initial = Eigen::Matrix4f::Identity();
    initial.topLeftCorner<2, 2>() = guess.rotation().cast<float>();
    initial(0, 3) = static_cast<float>(guess.x);
    initial(1, 3) = static_cast<float>(guess.y);
    Cloud aligned;
    icp_.align(aligned, initial);
    MatchResult result;
    result.pose = guess;
    if (icp_.hasConverged()) {
      const Eigen::Matrix4f t = icp_.getFinalTransformation();
      result.pose = Pose2(t(0, 3), t(1, 3), std::atan2(t(1, 0), t(0, 0)));
    }
    result.iterations = config_.max_iterations;
    result.fit = evaluate_match(map, points, result.pose, config_.inlier_distance);
    return result;
  }

 private:
  void rebuild_target(const ScanMap& map) {
    target_ = std::make_shared<Cloud>();
    target_->reserve(map.reference_size());
    for (const auto& r : map.reference()) {
      if (!r.removed) {
        target_->push_back(pcl::PointXYZ(static_cast<float>(r.position.x()),
                                         static_cast<float>(r.position.y()), 0.0f));
      }
    }
    icp_.setInputTarget(target_);
    version_ = map.reference_version();
  }

  MatchConfig config_;
  pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> icp_;
  Cloud::Ptr target_;
  uint64_t version_ = 0;
};

}  // namespace

std::unique_ptr<ScanMatcher> make_pcl_icp(const MatchConfig& config) {
  return std::make_unique<PclIcp>(config);
}

}  // namespace slamnav::mapper
