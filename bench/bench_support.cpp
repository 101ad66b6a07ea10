#include "bench_support.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace slamnav::bench {
namespace {

// The console table for people, plus the numbers for the figures.
class RecordingReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const auto& run : runs) {
      if (run.run_type != Run::RT_Iteration || run.iterations == 0) continue;
      const double ns = run.GetAdjustedRealTime() *
                        benchmark::GetTimeUnitMultiplier(benchmark::kNanosecond) /
                        benchmark::GetTimeUnitMultiplier(run.time_unit);
      times_ns[run.benchmark_name()] = ns;
    }
  }
  std::map<std::string, double> times_ns;
};

}  // namespace

void report_figure(const std::string& name, double value, const std::string& unit) {
  std::printf("FIGURE %s %.6g %s\n", name.c_str(), value, unit.c_str());
  std::fflush(stdout);
  if (const char* path = std::getenv("SLAMNAV_FIGURES"); path != nullptr && *path != '\0') {
    std::ofstream out(path, std::ios::app);
    out << name << ' ' << value << ' ' << unit << '\n';
  }
}

std::map<std::string, double> run_benchmarks(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  RecordingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return reporter.times_ns;
}

}  // namespace slamnav::bench
