// The mapper's speed and accuracy, ours against PCL's ICP on the same scans and maps:
//  - simulated: 650-point scans of the office against a reference cloud of the whole office
//    (mapped from a grid of true poses), guesses off by ~5 cm / 2 degrees;
//  - real: Intel Research Lab scans (carmen-corrected) against a map built at the corrected poses;
//  - the whole per-scan update (match + map update with ray clearing) along a simulated drive;
//  - the graph mapper's two heavy steps: one loop search of a scan against one submap (Intel,
//    the widest window the graph mapper uses) and one solve of a 1000-node pose graph (intel.g2o);
//  - one GMapping update (30 particles, 650-point scans) along the office corridor, and the
//    memory its particles take.
#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <cstdio>
#include <random>

#include "bench_support.hpp"
#include "evaluation/odometry_noise.hpp"
#include "evaluation/offline_methods.hpp"
#include "evaluation/offline_runner.hpp"
#include "evaluation/pose_graph.hpp"
#include "evaluation/readers.hpp"
#include "mapper/gmapping.hpp"
#include "mapper/graph_optimizer.hpp"
#include "mapper/hector.hpp"
#include "mapper/loop_search.hpp"
#include "mapper/mapper.hpp"
#include "sim/ideal_scan.hpp"
#include "sim/world.hpp"
#include "slamnav/common/process_stats.hpp"

namespace {

using namespace slamnav;
using bench::median;
using bench::percentile;
using mapper::MapperConfig;
using mapper::ScanMap;

LaserScan scan_of(const sim::World& world, const Pose2& pose, std::mt19937& rng) {
  return sim::ideal_scan(world, pose, 650, 0.008, rng);
}

struct Query {
  std::vector<Eigen::Vector2d> points;  // robot frame
  Pose2 truth, guess;
};

struct Result {
  std::vector<double> ms, error_mm, error_mdeg;
};

Result run_matcher(const std::string& name, const ScanMap& map, const std::vector<Query>& queries) {
  mapper::MatchConfig c;
  c.matcher = name;
  auto matcher = mapper::make_matcher(c);
  Result r;
  matcher->match(map, queries.front().points,
                 queries.front().guess);  // builds PCL's k-d tree outside the timing
  for (const auto& q : queries) {
    const int64_t t0 = monotonic_us();
    const auto m = matcher->match(map, q.points, q.guess);
    r.ms.push_back(static_cast<double>(monotonic_us() - t0) / 1e3);
    r.error_mm.push_back((m.pose.translation() - q.truth.translation()).norm() * 1e3);
    r.error_mdeg.push_back(std::abs(wrap_angle(m.pose.theta - q.truth.theta)) * 180.0 / M_PI * 1e3);
  }
  return r;
}

Pose2 perturbed(const Pose2& p, std::mt19937& rng) {
  std::normal_distribution<double> xy(0.0, 0.05), th(0.0, 2.0 * M_PI / 180.0);
  return Pose2(p.x + xy(rng), p.y + xy(rng), wrap_angle(p.theta + th(rng)));
}

// Four copies of the office side by side (60 x 60 m, ~44 000 reference points: the size of
// the thesis's final map), so the reference is as large as a real one.
sim::World four_offices() {
  const sim::World office = sim::office_world();
  sim::World w = office;
  for (const Eigen::Vector2d& shift :
       {Eigen::Vector2d(31.0, 0.0), Eigen::Vector2d(0.0, 31.0), Eigen::Vector2d(31.0, 31.0)}) {
    for (auto s : office.segments) {
      s.a += shift;
      s.b += shift;
      w.segments.push_back(s);
    }
    for (auto c : office.circles) {
      c.centre += shift;
      w.circles.push_back(c);
    }
  }
  return w;
}

// The world mapped from true poses every 0.5 m wherever the robot fits.
ScanMap office_reference(const sim::World& world, std::vector<Pose2>& free_poses,
                         std::mt19937& rng) {
  MapperConfig c;
  mapper::Mapper helper(c);
  ScanMap map(c.map);
  const auto [lo, hi] = world.bounds();
  for (double x = lo.x() + 0.5; x < hi.x(); x += 0.5) {
    for (double y = lo.y() + 0.5; y < hi.y(); y += 0.5) {
      if (world.clearance({x, y}) < 0.4) continue;
      const Pose2 pose(x, y, 0.0);
      free_poses.push_back(pose);
      std::vector<Eigen::Vector2d> w;
      transform_points(pose, helper.scan_points(scan_of(world, pose, rng)), w);
      map.integrate(pose.translation(), w, true);
    }
  }
  map.refresh_normals();
  return map;
}

void report_pair(const std::string& label, const Result& ours, const Result& pcl, bool headline) {
  std::printf("%-10s %-8s %9.3f %9.3f %9.2f %9.2f %9.1f\n", label.c_str(), "icp", median(ours.ms),
              percentile(ours.ms, 0.95), median(ours.error_mm), percentile(ours.error_mm, 0.95),
              median(ours.error_mdeg));
  std::printf("%-10s %-8s %9.3f %9.3f %9.2f %9.2f %9.1f\n", label.c_str(), "icp-pcl",
              median(pcl.ms), percentile(pcl.ms, 0.95), median(pcl.error_mm),
              percentile(pcl.error_mm, 0.95), median(pcl.error_mdeg));
  const std::string prefix = headline ? "mapper." : "mapper." + label + ".";
  bench::report_figure(prefix + "icp_ms_median", median(ours.ms), "ms");
  bench::report_figure(prefix + "icp_pcl_ms_median", median(pcl.ms), "ms");
  bench::report_figure(prefix + "icp_speedup_vs_pcl", median(pcl.ms) / median(ours.ms), "x");
  bench::report_figure(prefix + "icp_error_mm_median", median(ours.error_mm), "mm");
  bench::report_figure(prefix + "icp_pcl_error_mm_median", median(pcl.error_mm), "mm");
}

void simulated(std::mt19937& rng) {
  const auto world = four_offices();
  std::vector<Pose2> free_poses;
  const ScanMap map = office_reference(world, free_poses, rng);
  std::printf("simulated offices: reference cloud of %zu points, %.1f MB of map\n",
              map.reference_size(), static_cast<double>(map.memory_bytes()) / 1e6);
  bench::report_figure("mapper.reference_points", static_cast<double>(map.reference_size()),
                       "points");
  MapperConfig c;
  mapper::Mapper helper(c);
  std::vector<Query> queries;
  std::uniform_int_distribution<size_t> pick(0, free_poses.size() - 1);
  std::uniform_real_distribution<double> heading(-M_PI, M_PI), shift(-0.2, 0.2);
  while (queries.size() < 300) {
    const Pose2& base = free_poses[pick(rng)];
    const Pose2 truth(base.x + shift(rng), base.y + shift(rng), heading(rng));
    if (world.clearance(truth.translation()) < 0.3) continue;
    queries.push_back(
        {helper.scan_points(scan_of(world, truth, rng)), truth, perturbed(truth, rng)});
  }
  report_pair("simulated", run_matcher("icp", map, queries), run_matcher("icp-pcl", map, queries),
              true);
}

void real(const std::string& datasets, std::mt19937& rng) {
  const auto data = eval::read_dataset(datasets + "/carmen-corrected/intel-corrected.log.gz");
  MapperConfig c;
  mapper::Mapper helper(c);
  ScanMap map(c.map);
  std::vector<Query> queries;
  Pose2 pose;
  for (const auto& e : data.events) {
    if (e.kind == eval::Event::Kind::kOdometry) pose = e.odometry.pose;  // the corrected pose
    if (e.kind != eval::Event::Kind::kScan) continue;
    auto points = helper.scan_points(e.scan);
    std::vector<Eigen::Vector2d> w;
    transform_points(pose, points, w);
    map.integrate(pose.translation(), w, true);
    queries.push_back({std::move(points), pose, perturbed(pose, rng)});
  }
  map.refresh_normals();
  std::printf("intel (real): %zu scans against a reference cloud of %zu points\n", queries.size(),
              map.reference_size());
  report_pair("intel", run_matcher("icp", map, queries), run_matcher("icp-pcl", map, queries),
              false);
}

// The full update per scan (prior, deskew, match, map update with ray clearing) along a drive
// down the office corridor at 0.2 m/s, 10 scans/s, with 5 % odometry scale error.
void scan_total(std::mt19937& rng) {
  const auto world = sim::office_world();
  MapperConfig c;
  c.initial_pose = {2.0, 15.0, 0.0};
  mapper::Mapper m(c);
  std::vector<double> ms;
  for (int i = 0; i < 800; ++i) {
    const int64_t t = i * 100000;
    const Pose2 truth(2.0 + 0.02 * i, 15.0 + 0.3 * std::sin(i * 0.01), 0.0);
    m.on_odometry(t, Pose2(0.021 * i, 0.0, 0.0));
    LaserScan scan = scan_of(world, truth, rng);
    scan.utime = t;
    const int64_t t0 = monotonic_us();
    m.on_scan(scan);
    ms.push_back(static_cast<double>(monotonic_us() - t0) / 1e3);
  }
  std::printf(
      "\nper-scan update along the corridor: median %.3f ms, p95 %.3f ms, max %.3f ms; map %.1f "
      "MB, %zu points\n",
      median(ms), percentile(ms, 0.95), *std::max_element(ms.begin(), ms.end()),
      static_cast<double>(m.map().memory_bytes()) / 1e6, m.map().reference_size());
  bench::report_figure("mapper.scan_total_ms_median", median(ms), "ms");
}

// GMapping with its defaults (30 particles, an update per metre) down the office corridor at
// 0.5 m/s, 10 scans/s, with 5 % odometry scale error: the time of the scans that were updates.
void gmapping_update(std::mt19937& rng) {
  const auto world = sim::office_world();
  MapperConfig c;
  c.initial_pose = {2.0, 15.0, 0.0};
  mapper::GmappingMapper m(c);
  std::vector<double> ms;
  for (int i = 0; i < 320; ++i) {
    const int64_t t = i * 100000;
    const Pose2 truth(2.0 + 0.05 * i, 15.0 + 0.3 * std::sin(i * 0.025), 0.0);
    m.on_odometry(t, Pose2(0.0525 * i, 0.0, 0.0));
    LaserScan scan = scan_of(world, truth, rng);
    scan.utime = t;
    const long before = m.filter_counts().updates;
    const int64_t t0 = monotonic_us();
    m.on_scan(scan);
    if (before > 0 && m.filter_counts().updates > before)
      ms.push_back(static_cast<double>(monotonic_us() - t0) / 1e3);
  }
  const double per_particle_kb = static_cast<double>(m.memory_bytes()) / c.gmapping.particles / 1e3;
  std::printf(
      "\ngmapping update (%d particles, %zu updates): median %.1f ms, max %.1f ms; %.0f kB "
      "per particle\n",
      c.gmapping.particles, ms.size(), median(ms), *std::max_element(ms.begin(), ms.end()),
      per_particle_kb);
  bench::report_figure("mapper.gmapping_ms_per_update", median(ms), "ms");
  bench::report_figure("mapper.gmapping_kb_per_particle", per_particle_kb, "kB");
}

// Hector with no odometry at all down the office corridor at 0.2 m/s, 10 scans/s (650-point
// scans): the time of every scan (match, and the map update once every 0.4 m), and its error.
void hector_scan(std::mt19937& rng) {
  const auto world = sim::office_world();
  MapperConfig c;
  c.initial_pose = {2.0, 15.0, 0.0};
  mapper::HectorMapper m(c);
  std::vector<double> ms;
  double worst_m = 0.0;
  for (int i = 0; i < 800; ++i) {
    const int64_t t = i * 100000;
    const Pose2 truth(2.0 + 0.02 * i, 15.0 + 0.3 * std::sin(i * 0.01), 0.0);
    LaserScan scan = scan_of(world, truth, rng);
    scan.utime = t;
    const int64_t t0 = monotonic_us();
    const auto u = m.on_scan(scan);
    ms.push_back(static_cast<double>(monotonic_us() - t0) / 1e3);
    worst_m = std::max(worst_m, (u.pose.translation() - truth.translation()).norm());
  }
  std::printf(
      "\nhector per scan, no odometry: median %.3f ms, p95 %.3f ms; worst error %.3f m; "
      "grids %.1f MB\n",
      median(ms), percentile(ms, 0.95), worst_m,
      static_cast<double>(m.pyramid().memory_bytes()) / 1e6);
  bench::report_figure("mapper.hector_ms_median", median(ms), "ms");
  bench::report_figure("mapper.hector_worst_error_m", worst_m, "m");
}

// Intel's first 40 scans as one submap at the corrected poses; each of them searched for again
// from a guess off by up to the window's half-width.
void loop_search(const std::string& datasets, std::mt19937& rng) {
  const auto data = eval::read_dataset(datasets + "/carmen-corrected/intel-corrected.log.gz");
  MapperConfig c;
  c.map.ray_clearing = false;
  mapper::Mapper helper(c);
  ScanMap map(c.map);
  std::vector<Query> queries;
  std::vector<Eigen::Vector2d> scanned_from;
  Pose2 pose;
  for (const auto& e : data.events) {
    if (e.kind == eval::Event::Kind::kOdometry) pose = e.odometry.pose;
    if (e.kind != eval::Event::Kind::kScan) continue;
    auto points = helper.scan_points(e.scan);
    std::vector<Eigen::Vector2d> w;
    transform_points(pose, points, w);
    map.integrate(pose.translation(), w, true);
    scanned_from.push_back(pose.translation());
    queries.push_back({std::move(points), pose, pose});
    if (queries.size() == 40) break;
  }
  const auto& g = c.graph;
  const int64_t b0 = monotonic_us();
  const mapper::SubmapSearchGrid grid(map, scanned_from, g.loop_grid_reach, g.loop_grid_resolution,
                                      g.loop_levels, g.loop_score_sigma);
  const double build_ms = static_cast<double>(monotonic_us() - b0) / 1e3;
  const mapper::LoopSearchWindow window{g.loop_window_xy_max, g.loop_window_theta_max};
  std::uniform_real_distribution<double> off(-0.8, 0.8);
  std::vector<double> ms;
  int found = 0;
  for (const auto& q : queries) {
    const Pose2 guess(q.truth.x + off(rng) * window.xy, q.truth.y + off(rng) * window.xy,
                      q.truth.theta + off(rng) * window.theta);
    std::vector<Eigen::Vector2d> some;
    for (size_t i = 0; i < q.points.size(); i += std::max<size_t>(1, q.points.size() / 200))
      some.push_back(q.points[i]);
    const int64_t t0 = monotonic_us();
    const auto m = grid.search(some, guess, window, g.loop_min_score);
    ms.push_back(static_cast<double>(monotonic_us() - t0) / 1e3);
    if (m.found && (m.pose.translation() - q.truth.translation()).norm() < 0.15) ++found;
  }
  std::printf(
      "\nloop search (Intel, 40-scan submap, window +-%.1f m +-%.2f rad): grid %.1f ms, %.1f MB; "
      "search median %.2f ms, p95 %.2f ms; %d of %zu found within 0.15 m\n",
      window.xy, window.theta, build_ms, static_cast<double>(grid.memory_bytes()) / 1e6, median(ms),
      percentile(ms, 0.95), found, queries.size());
  bench::report_figure("mapper.loop_search_ms", median(ms), "ms");
  bench::report_figure("mapper.loop_search_found_pct", 100.0 * found / queries.size(), "%");
  bench::report_figure("mapper.submap_grid_ms", build_ms, "ms");
}

// intel.g2o's first 1000 nodes and the constraints among them, from the file's initial guess.
void graph_optimise(const std::string& datasets) {
  const auto g = eval::read_g2o(datasets + "/posegraph-2d/intel.g2o.gz");
  std::map<int, Pose2> poses;
  for (const auto& [id, p] : g.vertices)
    if (id < 1000) poses[id] = p;
  std::vector<GraphConstraint> edges;
  for (const auto& e : g.edges)
    if (e.from < 1000 && e.to < 1000) edges.push_back(e);
  const int64_t t0 = monotonic_us();
  const auto solution = mapper::optimise_pose_graph(poses, edges, 0);
  const double ms = static_cast<double>(monotonic_us() - t0) / 1e3;
  std::printf(
      "pose graph (intel.g2o, %zu nodes, %zu constraints): %.1f ms, %d iterations, cost %.1f -> "
      "%.1f\n",
      poses.size(), edges.size(), ms, solution.iterations, solution.initial_cost,
      solution.final_cost);
  bench::report_figure("mapper.graph_optimise_ms", ms, "ms");
}

// The graph mapper's whole update per scan (front end, submaps, loop search; solves in the
// background) over the real Intel log with the realistic odometry profile (seed 1), run as
// `slamnav-offline --method graph` runs it: the time a scan takes, and the whole run.
void graph_scan(const std::string& datasets) {
  auto data = eval::read_dataset(datasets + "/carmen-corrected/intel-corrected.log.gz");
  eval::OfflineConfig config;
  config.odometry_noise.enabled = true;
  config.odometry_noise.profile = "realistic";
  eval::add_odometry_noise(data, config.odometry_noise);
  const auto method = eval::make_offline_method("graph", config);
  const auto run = eval::run_offline(data, *method);
  std::printf(
      "graph per scan (intel, realistic odometry, %zu scans): median %.2f ms, p95 %.2f ms, max "
      "%.1f ms; %ld loops; %.2f s in all\n",
      run.update_ms.size(), median(run.update_ms), percentile(run.update_ms, 0.95),
      *std::max_element(run.update_ms.begin(), run.update_ms.end()),
      run.counts.count("loops_found") ? run.counts.at("loops_found") : 0L, run.wall_s);
  bench::report_figure("mapper.graph_scan_ms_p95", percentile(run.update_ms, 0.95), "ms");
  bench::report_figure("mapper.graph_intel_s", run.wall_s, "s");
}

}  // namespace

int main(int argc, char** argv) {
  const std::string datasets = argc > 1 ? argv[1] : SLAMNAV_DATASETS;
  std::mt19937 rng(7);
  std::printf("%-10s %-8s %9s %9s %9s %9s %9s\n", "scans", "matcher", "ms_med", "ms_p95", "err_mm",
              "err_p95", "mdeg_med");
  simulated(rng);
  real(datasets, rng);
  scan_total(rng);
  loop_search(datasets, rng);
  graph_optimise(datasets);
  graph_scan(datasets);
  gmapping_update(rng);
  hector_scan(rng);
  return 0;
}
