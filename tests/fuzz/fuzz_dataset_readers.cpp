// A log file of each format slamnav reads (the first byte picks the format; the rest is the
// file): the reader must read it or throw ReadError, nothing else. Checked beyond "no crash":
// every scan has as many angles as ranges, and every pose read is finite.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include <fstream>
#include <iterator>
#include <string>

#include "evaluation/readers.hpp"
#include "fuzz_support.hpp"
#include "slamnav/common/channels.hpp"
#include "slamnav/common/lcm_codec.hpp"
#include "slamnav/common/lcm_convert.hpp"

using namespace slamnav::eval;

namespace {

struct Format {
  const char* name;
  const char* file;
};
constexpr Format kFormats[] = {{"auto", "run.log"},
                               {"carmen", "run.clf"},
                               {"slambot", "run.dat"},
                               {"breezyslam", "run.dat"},
                               {"rplidar-c1", "scans.json"},
                               {"lcm", "run.lcm"},
                               {"mrclam", "Robot1_Odometry.dat"}};

bool finite(const slamnav::Pose2& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
}

// An LCM log of two scans and their odometry, as lcm-logger records the stack, behind the byte
// that picks the lcm reader.
std::string lcm_log_seed() {
  const std::string path = slamnav::fuzz::scratch_dir() + "/seed.lcm";
  {
    lcm::LogFile log(path, "w");
    for (int i = 0; i < 2; ++i) {
      slamnav::LaserScan scan;
      scan.utime = 1'000'000 + 100'000 * i;
      scan.sensor = "rplidar_a3";
      scan.range_min = 0.15f;
      scan.range_max = 25.0f;
      for (int k = 0; k < 8; ++k) scan.push_back(2.0f, 0.785f * static_cast<float>(k), 47);
      slamnav::WheelOdometry odometry;
      odometry.utime = scan.utime;
      odometry.pose = slamnav::Pose2(0.01 * i, 0.0, 0.0);
      slamnav::write_log_event(log, slamnav::channels::kWheelOdometry, odometry.utime,
                               slamnav::to_message(odometry), path);
      slamnav::write_log_event(log, slamnav::channels::kLidarScan, scan.utime,
                               slamnav::to_message(scan), path);
    }
  }
  std::ifstream in(path, std::ios::binary);
  return '\5' + std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  slamnav::fuzz::write_seeds_if_asked([](const auto& write) { write("lcm_log", lcm_log_seed()); });
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const Format& format = kFormats[data[0] % (sizeof(kFormats) / sizeof(kFormats[0]))];
  const std::string path = slamnav::fuzz::write_input(format.file, data + 1, size - 1);
  try {
    const Dataset d = read_dataset(path, format.name);
    for (const Event& e : d.events) {
      if (e.kind == Event::Kind::kScan && e.scan.ranges.size() != e.scan.angles.size())
        __builtin_trap();
      if (e.kind == Event::Kind::kOdometry && !finite(e.odometry.pose)) __builtin_trap();
    }
    for (const StampedPose& p : d.reference)
      if (!finite(p.pose)) __builtin_trap();
  } catch (const ReadError&) {
  }
  return 0;
}
