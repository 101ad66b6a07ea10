#pragma once
#include <string>
#include <vector>

#include "simulation.hpp"

namespace slamnav::sim {

// A PNG of the world (black) with the true trajectory (blue), `pixels_per_m` scale.
void render_world(const std::string& path, const World& world,
                  const std::vector<TruthSample>& truth, double pixels_per_m = 20.0);

}  // namespace slamnav::sim
