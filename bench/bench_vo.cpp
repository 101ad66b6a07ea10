// Visual odometry's cost per depth frame (160 x 120, the simulated camera's): the frame's depth
// ICP against the one before, its normals and the covariance, driving an arc in the furniture
// room. The frames are rendered before the timing.
#include <benchmark/benchmark.h>

#include "bench_support.hpp"
#include "odometry/visual_odometry.hpp"
#include "sim/depth_camera.hpp"
#include "sim/world.hpp"

namespace {

std::vector<slamnav::DepthImage> arc_frames() {
  const slamnav::sim::World room = slamnav::sim::furniture_room_world();
  slamnav::sim::DepthCameraConfig camera;
  camera.enabled = true;
  slamnav::sim::DepthCamera cam(camera, 1);
  std::vector<slamnav::DepthImage> frames;
  slamnav::Pose2 pose(1.5, 1.5, 0.0);
  for (int i = 0; i < 40; ++i) {
    slamnav::DepthImage f;
    cam.sample(1'000'000 + i * 100'000, room, pose, nullptr, f);
    frames.push_back(f);
    pose = pose * slamnav::Pose2(0.03, 0.0005, 0.03);
  }
  return frames;
}

void BM_VisualOdometryFrame(benchmark::State& state) {
  const auto frames = arc_frames();
  slamnav::odometry::VisualOdometryConfig config;
  config.enabled = true;
  slamnav::odometry::VisualOdometry vo(config);
  int64_t shift = 0;
  size_t i = 0;
  for (auto _ : state) {
    slamnav::DepthImage f = frames[i];
    f.utime += shift;
    benchmark::DoNotOptimize(vo.add(f));
    if (++i == frames.size()) {  // once round the arc, on in time: a gap, one restart
      i = 0;
      shift += 10'000'000;
    }
  }
}
BENCHMARK(BM_VisualOdometryFrame)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  const auto ns = slamnav::bench::run_benchmarks(argc, argv);
  if (auto it = ns.find("BM_VisualOdometryFrame"); it != ns.end())
    slamnav::bench::report_figure("vo.frame_ms", it->second / 1e6, "ms");
  return 0;
}
