#pragma once
#include <string>

#include "dataset.hpp"

namespace slamnav::eval {

// A PNG of an estimated trajectory (red) over its reference (black), same scale, with a
// 1 m scale bar. The estimate should already be aligned to the reference.
void write_trajectory_plot(const std::string& path, const Trajectory& estimate,
                           const Trajectory& reference, const std::string& title);

}  // namespace slamnav::eval
