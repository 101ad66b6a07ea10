// A saved map folder with one damaged file (the first byte picks map.cells or
// map_from_odom.txt; the rest is that file, the other one is whole): loading it gives the map or
// std::runtime_error naming the file, nothing else, and a map that loads can be drawn and
// matched against, as the mapper does with it.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz_support.hpp"
#include "mapper/mapper.hpp"

using namespace slamnav::mapper;

namespace {

// A whole save of a small room, written once: the file that is not fuzzed comes from it.
const std::string& whole_save() {
  static const std::string dir = [] {
    const std::string d = slamnav::fuzz::scratch_dir() + "/whole";
    std::filesystem::create_directories(d);
    ScanMap map{MapConfig{}};
    std::vector<Eigen::Vector2d> wall;
    for (int i = -20; i <= 20; ++i) wall.emplace_back(2.0, 0.05 * i);
    map.integrate({0.0, 0.0}, wall, true);
    save_map_folder(d, map, slamnav::Pose2(0.5, -0.25, 0.1));
    return d;
  }();
  return dir;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

// The whole save's two files, each behind the byte that picks it.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  slamnav::fuzz::write_seeds_if_asked([](const auto& write) {
    write("map_cells", '\0' + read_file(whole_save() + "/map.cells"));
    write("map_from_odom", '\1' + read_file(whole_save() + "/map_from_odom.txt"));
  });
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  static const std::string cells = read_file(whole_save() + "/map.cells");
  static const std::string odom = read_file(whole_save() + "/map_from_odom.txt");
  const bool damaged_cells = data[0] % 2 == 0;
  const std::string other = damaged_cells ? odom : cells;
  slamnav::fuzz::write_input(damaged_cells ? "map_from_odom.txt" : "map.cells",
                             reinterpret_cast<const uint8_t*>(other.data()), other.size());
  slamnav::fuzz::write_input(damaged_cells ? "map.cells" : "map_from_odom.txt", data + 1, size - 1);
  try {
    const SavedMap saved = load_map_folder(slamnav::fuzz::scratch_dir(), MapConfig{});
    saved.map.visual_map(1);
    saved.map.pathing_map(1);
    saved.map.nearest({0.0, 0.0});
  } catch (const std::runtime_error&) {
  }
  return 0;
}
