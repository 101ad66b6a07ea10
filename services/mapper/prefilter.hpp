#pragma once
// Optional point-cloud pre-filtering with PCL before matching and mapping (as the
// Cartographer seed did): a voxel grid thins dense near-range points, radius outlier removal
// drops isolated returns (dust, reflections). Off by default: see docs/mapper.md for what it
// measured.
#include <Eigen/Core>
#include <vector>

#include "mapper_config.hpp"

namespace slamnav::mapper {

std::vector<Eigen::Vector2d> prefilter(const std::vector<Eigen::Vector2d>& points,
                                       const PrefilterConfig& config);

// About `keep` points spread evenly over the scan (every n-th), for searches that score a subset.
std::vector<Eigen::Vector2d> evenly_thinned(const std::vector<Eigen::Vector2d>& points, int keep);

}  // namespace slamnav::mapper
