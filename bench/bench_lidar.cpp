// Cost of turning RPLIDAR bytes into scans: parse + assemble one second of the A3 at
// 16 000 samples/s (ultra capsules, as in its Sensitivity mode), on one core.
#include <benchmark/benchmark.h>

#include <cmath>

#include "bench_support.hpp"
#include "lidar/rplidar_protocol.hpp"
#include "lidar/scan_assembler.hpp"
#include "lidar/scan_stream_parser.hpp"

namespace {

using namespace slamnav::rplidar;

constexpr int kSamplesPerSecond = 16000;
constexpr double kRotationHz = 10.0;

// One second of ultra capsules as the device sends them: a room of 1..5 m ranges.
std::vector<uint8_t> one_second_of_ultra() {
  std::vector<uint8_t> out;
  const int capsules = kSamplesPerSecond / 96;
  auto distance = [](int i) {
    return static_cast<uint32_t>(
        3000 + 2000 * std::sin(i * 2 * M_PI * kRotationHz / kSamplesPerSecond * 4));
  };
  for (int c = 0; c < capsules; ++c) {
    uint32_t d[96];
    for (int k = 0; k < 96; ++k) d[k] = distance(c * 96 + k);
    const double start_deg = std::fmod(360.0 * kRotationHz * c * 96 / kSamplesPerSecond, 360.0);
    std::vector<uint8_t> frame(132);
    encode_ultra_capsule(static_cast<uint16_t>(std::lround(start_deg * 64)) % (360 * 64), c == 0, d,
                         distance((c + 1) * 96), frame.data());
    out.insert(out.end(), frame.begin(), frame.end());
  }
  return out;
}

void BM_ParseAndAssembleOneSecond(benchmark::State& state) {
  const auto bytes = one_second_of_ultra();
  std::vector<Measurement> measurements;
  std::vector<slamnav::LaserScan> scans;
  for (auto _ : state) {
    ScanStreamParser parser(ans::kUltraCapsuled);
    ScanAssembler assembler(AssemblerConfig{});
    scans.clear();
    // Arrives in 512-byte reads, as from the USB adapter.
    for (size_t pos = 0; pos < bytes.size(); pos += 512) {
      measurements.clear();
      parser.feed(bytes.data() + pos, std::min<size_t>(512, bytes.size() - pos), measurements);
      assembler.add(measurements, static_cast<int64_t>(pos), scans);
    }
    benchmark::DoNotOptimize(scans.data());
  }
  state.counters["scans"] = static_cast<double>(scans.size());
}
BENCHMARK(BM_ParseAndAssembleOneSecond)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  const auto ns = slamnav::bench::run_benchmarks(argc, argv);
  if (auto it = ns.find("BM_ParseAndAssembleOneSecond"); it != ns.end()) {
    // CPU time to process one second of data, as a share of one core.
    slamnav::bench::report_figure("lidar.parse_cpu_pct", it->second / 1e9 * 100.0, "%");
    slamnav::bench::report_figure("lidar.parse_ns_per_sample", it->second / kSamplesPerSecond,
                                  "ns");
  }
  return 0;
}
