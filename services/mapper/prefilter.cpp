#include "prefilter.hpp"

#include <algorithm>

#include <pcl/filters/radius_outlier_removal.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace slamnav::mapper {

std::vector<Eigen::Vector2d> prefilter(const std::vector<Eigen::Vector2d>& points,
                                       const PrefilterConfig& config) {
  if (config.voxel <= 0.0 && config.outlier_radius <= 0.0) return points;
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->reserve(points.size());
  for (const auto& p : points)
    cloud->push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()), 0.0f));
  if (config.voxel > 0.0) {
    pcl::VoxelGrid<pcl::PointXYZ> grid;
    grid.setInputCloud(cloud);
    const auto leaf = static_cast<float>(config.voxel);
    grid.setLeafSize(leaf, leaf, 1.0f);
    auto out = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    grid.filter(*out);
    cloud = out;
  }
  if (config.outlier_radius > 0.0) {
    pcl::RadiusOutlierRemoval<pcl::PointXYZ> outliers;
    outliers.setInputCloud(cloud);
    outliers.setRadiusSearch(config.outlier_radius);
    outliers.setMinNeighborsInRadius(config.outlier_min_neighbours);
    auto out = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    outliers.filter(*out);
    cloud = out;
  }
  std::vector<Eigen::Vector2d> result;
  result.reserve(cloud->size());
  for (const auto& p : *cloud) result.emplace_back(p.x, p.y);
  return result;
}

std::vector<Eigen::Vector2d> evenly_thinned(const std::vector<Eigen::Vector2d>& points, int keep) {
  std::vector<Eigen::Vector2d> some;
  const size_t stride = std::max<size_t>(1, points.size() / static_cast<size_t>(keep));
  for (size_t i = 0; i < points.size(); i += stride) some.push_back(points[i]);
  return some;
}

}  // namespace slamnav::mapper
