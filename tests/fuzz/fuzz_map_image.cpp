// A map_server map whose image file is damaged (PNG or binary PGM, the YAML whole): loading it
// gives the map or std::runtime_error naming the file, nothing else.
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "fuzz_support.hpp"
#include "slamnav/common/occupancy_map.hpp"

namespace {

// A small room saved as a map: its PNG, and the same pixels as a PGM.
std::string seed_png() {
  slamnav::OccupancyMap map(slamnav::GridGeometry(0.05, {0.0, 0.0}, 24, 16), slamnav::kCellFree);
  for (int c = 0; c < 24; ++c) map.at({c, 0}) = map.at({c, 15}) = slamnav::kCellOccupied;
  for (int r = 0; r < 16; ++r) map.at({0, r}) = slamnav::kCellUnknown;
  const std::string stem = slamnav::fuzz::scratch_dir() + "/seed";
  slamnav::save_map(map, stem);
  std::ifstream in(stem + ".png", std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string seed_pgm() {
  std::string pgm = "P5\n# map_saver\n6 4\n255\n";
  for (int i = 0; i < 24; ++i) pgm += static_cast<char>(i % 3 == 0 ? 0 : (i % 3 == 1 ? 254 : 205));
  return pgm;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  slamnav::fuzz::write_seeds_if_asked([](const auto& write) {
    write("png", seed_png());
    write("pgm", seed_pgm());
  });
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string yaml = [] {
    const std::string path = slamnav::fuzz::scratch_dir() + "/map.yaml";
    std::ofstream(path) << "image: map.img\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\n";
    return path;
  }();
  slamnav::fuzz::write_input("map.img", data, size);
  try {
    const slamnav::OccupancyMap map = slamnav::load_map(yaml);
    if (map.cells().size() != map.geometry().cell_count()) __builtin_trap();
  } catch (const std::runtime_error&) {
  }
  return 0;
}
