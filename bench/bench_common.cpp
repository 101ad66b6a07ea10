// Costs of the shared geometry every algorithm leans on.
#include <benchmark/benchmark.h>

#include <random>

#include "bench_support.hpp"
#include "slamnav/common/grid2.hpp"
#include "slamnav/common/pose2.hpp"

namespace {

void BM_PoseCompose(benchmark::State& state) {
  slamnav::Pose2 a(1.0, 2.0, 0.3);
  const slamnav::Pose2 step(0.01, 0.0, 0.001);
  for (auto _ : state) {
    a = a * step;
    benchmark::DoNotOptimize(a);
  }
}
BENCHMARK(BM_PoseCompose);

void BM_TransformScan650(benchmark::State& state) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> d(-10, 10);
  std::vector<Eigen::Vector2d> in(650), out;
  for (auto& p : in) p = {d(rng), d(rng)};
  const slamnav::Pose2 pose(0.5, -0.2, 0.7);
  for (auto _ : state) {
    slamnav::transform_points(pose, in, out);
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_TransformScan650);

void BM_WorldToCell(benchmark::State& state) {
  const slamnav::GridGeometry grid(0.05, {-15, -15}, 600, 600);
  Eigen::Vector2d p(0.123, -4.56);
  for (auto _ : state) {
    benchmark::DoNotOptimize(grid.world_to_cell(p));
    p.x() += 1e-6;
  }
}
BENCHMARK(BM_WorldToCell);

}  // namespace

int main(int argc, char** argv) {
  const auto ns = slamnav::bench::run_benchmarks(argc, argv);
  auto figure = [&](const char* bench, const char* name) {
    if (auto it = ns.find(bench); it != ns.end())
      slamnav::bench::report_figure(name, it->second, "ns");
  };
  figure("BM_PoseCompose", "common.pose_compose_ns");
  figure("BM_TransformScan650", "common.transform_scan650_ns");
  figure("BM_WorldToCell", "common.world_to_cell_ns");
  return 0;
}
