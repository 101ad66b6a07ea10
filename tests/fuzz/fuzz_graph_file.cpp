// A saved graph (graph.bin) with damage: resuming the graph mapper from it gives a mapper or
// std::runtime_error naming the file, nothing else, and a mapper that resumes draws its map and
// takes the next scan, as the service does.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz_support.hpp"
#include "mapper/graph_mapper.hpp"

using namespace slamnav::mapper;

namespace {

// Three scans of one wall in a submap, each tied to it: what a short run saves.
SavedGraph small_graph() {
  SavedGraph g;
  std::vector<Eigen::Vector2d> wall;
  for (int i = -20; i <= 20; ++i) wall.emplace_back(2.0, 0.05 * i);
  SavedGraph::Submap submap;
  for (int i = 0; i < 3; ++i) {
    const slamnav::Pose2 pose(0.1 * i, 0.0, 0.0);
    g.nodes.push_back({pose, pose, Eigen::Vector2d(0.1, 0.0), true, wall});
    submap.scan_ids.push_back(i);
    g.constraints.push_back({-1, i, pose, slamnav::information_of(0.02, 0.01), false});
    g.window.push_back(i);
  }
  g.submaps.push_back(submap);
  g.path = 0.2;
  return g;
}

std::string whole_file() {
  const std::string path = slamnav::fuzz::scratch_dir() + "/whole-graph.bin";
  save_graph(path, small_graph());
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

slamnav::LaserScan wall_scan() {
  slamnav::LaserScan scan;
  scan.utime = 1'000'000;
  scan.range_min = 0.1f;
  scan.range_max = 10.0f;
  for (int i = 0; i < 100; ++i) {
    scan.angles.push_back(-0.5f + 0.01f * static_cast<float>(i));
    scan.ranges.push_back(2.0f / std::cos(scan.angles.back()));
  }
  return scan;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  slamnav::fuzz::write_seeds_if_asked(
      [](const auto& write) { write("small_graph", whole_file()); });
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  slamnav::fuzz::write_input("graph.bin", data, size);
  try {
    GraphMapper graph =
        GraphMapper::load(slamnav::fuzz::scratch_dir(), MapperConfig{}, LiveMap::kOn);
    graph.map().visual_map(1);
    graph.on_odometry(1'000'000, slamnav::Pose2());
    graph.on_scan(wall_scan());
  } catch (const std::runtime_error&) {
  }
  return 0;
}
