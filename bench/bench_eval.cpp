// The benchmark table: every offline method on every dataset in ../shared/datasets, scored
// against the reference where there is one, written to docs/benchmarks.md with the published
// figures of the peers beside it. Each run is the real slamnav-offline process, so wall time
// and peak memory are that run's alone.
#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "bench_support.hpp"
#include "child_process.hpp"
#include "evaluation/map_accuracy.hpp"
#include "evaluation/metrics.hpp"
#include "evaluation/offline_methods.hpp"
#include "evaluation/plot.hpp"
#include "evaluation/readers.hpp"
#include "evaluation/trajectory_io.hpp"
#include "sim/sim_config.hpp"
#include "slamnav/common/occupancy_map.hpp"

namespace fs = std::filesystem;
using namespace slamnav::eval;

namespace {

struct Case {
  std::string name;       // short dataset name
  std::string input;      // the log
  std::string kind;       // "semi-real", "real", "simulated", "no reference"
  std::string reference;  // "simulated": the simulator's ground truth file
};

struct Row {
  Case c;
  std::string method;
  bool by_index = false;  // the log's timestamps do not increase: scored scan by scan
  std::optional<RelationsResult> relations;
  std::optional<AteResult> ate;
  nlohmann::json stats;
  std::optional<double> poor_share;   // mapper methods: poor matches over all scans
  std::optional<double> crisp_share;  // methods that write a map: crisp occupied cells
};

// Rows whose mapper lost more scans than this are flagged: their other figures say little.
constexpr double kPoorShareFlag = 0.05;

// The share of poor matches from stats.json's counts (mapper methods only).
std::optional<double> poor_share_of(const nlohmann::json& stats) {
  const auto& c = stats.value("counts", nlohmann::json::object());
  if (!c.contains("scans_poor")) return std::nullopt;
  const double all =
      c.value("scans_matched", 0.0) + c.value("scans_recovered", 0.0) + c.value("scans_poor", 0.0);
  return all > 0.0 ? std::optional<double>(c.value("scans_poor", 0.0) / all) : std::nullopt;
}

// The crisp share of the run's visual map, when it wrote one with an occupied cell.
std::optional<double> crisp_share_of(const fs::path& out) {
  if (!fs::exists(out / "visual.yaml")) return std::nullopt;
  try {
    return crisp_share(slamnav::load_map((out / "visual.yaml").string()));
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
}

std::string percent_cell(const std::optional<double>& share, bool flag_above = false) {
  if (!share) return "-";
  return fmt::format("{:.1f}", 100.0 * *share) +
         (flag_above && *share > kPoorShareFlag ? " ⚠" : "");
}

// Runs every scenario headless (direct mode, unpaced), logging scans and odometry.
std::vector<Case> simulated_cases(const fs::path& scenarios, const fs::path& work) {
  std::vector<Case> cases;
  if (!fs::exists(scenarios)) return cases;
  for (const auto& e : fs::directory_iterator(scenarios)) {
    if (e.path().extension() != ".yaml") continue;
    // Closed-loop scenarios (no scripted commands) need the navigation services: not a log to
    // replay.
    if (slamnav::config::load_file<slamnav::sim::SimConfig>(e.path().string()).commands.empty())
      continue;
    const std::string name = "sim-" + e.path().stem().string();
    const fs::path out = work / name;
    slamnav::testing::ChildProcess sim({SLAMNAV_SIM_BIN, "--direct", "--config", e.path().string(),
                                        "--speed", "0", "--log", (out.string() + ".lcm"), "--out",
                                        out.string(), "--lcm-url", "memq://", "--log-level",
                                        "warn"});
    if (sim.wait() != 0) {
      std::fprintf(stderr, "bench_eval: scenario %s failed\n", e.path().c_str());
      continue;
    }
    cases.push_back(
        {name, out.string() + ".lcm", "simulated", (out / "ground_truth.txt").string()});
  }
  std::sort(cases.begin(), cases.end(),
            [](const Case& a, const Case& b) { return a.name < b.name; });
  return cases;
}

std::vector<Case> find_cases(const fs::path& root) {
  std::vector<Case> cases;
  auto sorted = [](const fs::path& dir) {
    std::vector<fs::path> files;
    if (fs::exists(dir)) {
      for (const auto& e : fs::directory_iterator(dir)) files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    return files;
  };
  for (const auto& f : sorted(root / "carmen-corrected")) {
    std::string name = f.filename().string();
    name = name.substr(0, name.find("-corrected"));
    cases.push_back({name, f.string(), "semi-real", ""});
  }
  for (const auto& f : sorted(root / "utias-mrclam6")) {
    const std::string file = f.filename().string();
    if (file.find("_Odometry.dat") != std::string::npos) {
      cases.push_back({"mrclam6-" + file.substr(0, 6), f.string(), "real", ""});
    }
  }
  for (const auto& dir : {"rplidar-a1-slambot", "hokuyo-breezyslam"}) {
    for (const auto& f : sorted(root / dir)) {
      std::string name = f.filename().string();
      cases.push_back({name.substr(0, name.find('.')), f.string(), "no reference", ""});
    }
  }
  return cases;
}

// The reference trajectory of a case. Also says whether its scan times increase.
std::optional<Trajectory> reference_of(const Case& c, bool& clock_broken) {
  if (c.kind == "no reference") return std::nullopt;
  if (c.kind == "simulated") return read_trajectory(c.reference);
  const Dataset d = read_dataset(c.input);
  clock_broken = d.clock_broken();
  if (c.kind == "semi-real") {
    if (clock_broken) {
      // Broken clock: the corrected pose of each scan, in the log's order.
      Trajectory t;
      for (const auto& e : d.events) {
        if (e.kind == Event::Kind::kOdometry) t.push_back({e.utime, e.odometry.pose});
      }
      return t;
    }
    // The corrected poses at the scans' times: what the odometry method reports without noise.
    Trajectory t;
    for (const auto& e : d.events) {
      if (e.kind == Event::Kind::kScan) {
        if (const auto p = pose_at(d.reference, e.utime, 0)) t.push_back({e.utime, *p});
      }
    }
    return t;
  }
  return d.reference;
}

// Scan i at i * 0.1 s: for logs whose own clock cannot match poses.
Trajectory stamped_by_index(Trajectory t) {
  for (size_t i = 0; i < t.size(); ++i) t[i].utime = static_cast<int64_t>(i) * 100000;
  return t;
}

// The reference at the estimate's times: relations between the poses a method reports.
Trajectory sampled_at(const Trajectory& reference, const Trajectory& estimate) {
  Trajectory out;
  for (const auto& p : estimate) {
    if (const auto r = pose_at(reference, p.utime)) out.push_back({p.utime, *r});
  }
  return out;
}

std::string cell(double v, const char* format = "{:.3f}") {
  return fmt::format(fmt::runtime(format), v);
}

std::string table(const std::vector<Row>& rows, const std::string& commit,
                  const std::string& noise_yaml) {
  std::string md = "# Benchmarks\n\n";
  md += "Generated by `scripts/bench` (bench_eval) at commit `" + commit +
        "`. Do not edit by hand.\n\n";
  md +=
      "Each row is one run of `slamnav-offline` on one log. *Semi-real*: the carmen-corrected logs "
      "have real\n"
      "scans and a GMapping-corrected trajectory but no raw odometry, so odometry is rebuilt from "
      "the corrected\n"
      "increments with seeded noise (model below) and methods are scored against the corrected "
      "trajectory.\n"
      "*Real*: MRCLAM with its own odometry, scored against Vicon ground truth. *Simulated*: the "
      "scenarios in\n"
      "`deploy/scenarios/` run headless by `slamnav-sim` (direct mode), scored against its ground "
      "truth.\n"
      "Relations are generated from the\n"
      "reference (`slamnav-eval make-relations`: every pair up to 5 scans apart plus 1000 random "
      "pairs, seed 1);\n"
      "the published tables use the hand-checked Freiburg relations, which weigh local motion "
      "more, so compare\n"
      "our rows with each other first. ATE is after the best SE(2) alignment.\n\n";
  md +=
      "*Poor (%)*: the mapper's scans without a good match (the odometry prior stood), over all "
      "its scans;\n"
      "⚠ marks a run over 5 %, whose map and trajectory are not to be trusted. *Crisp (%)*: a "
      "reference-free\n"
      "map figure, the share of occupied cells of the final visual map that have free space on one "
      "side only\n"
      "(a wall seen from a room); speckles in free space, walls drawn twice and smeared bands "
      "lower it.\n\n";
  md +=
      "| dataset | kind | method | scans | trans. error (m) | rot. error (deg) | ATE RMSE (m) | "
      "poor (%) | crisp (%) | wall (s) | x real time | per-scan median (ms) | peak RSS (MB) |\n";
  md += "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    const auto& s = r.stats;
    const double duration = s.value("data_duration_s", 0.0);
    const std::string realtime = r.by_index || duration <= 0.0
                                     ? "-"
                                     : fmt::format("{:.0f}", s.value("realtime_factor", 0.0));
    md += fmt::format(
        "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {:.2f} | {} | {:.3f} | {:.1f} |\n",
        r.c.name + (r.by_index ? " †" : ""), r.c.kind, r.method, s.value("scans", 0),
        r.relations ? fmt::format("{:.3f} ± {:.3f}", r.relations->translational_m.mean,
                                  r.relations->translational_m.std)
                    : "-",
        r.relations ? fmt::format("{:.2f} ± {:.2f}", r.relations->rotational_deg.mean,
                                  r.relations->rotational_deg.std)
                    : "-",
        r.ate ? cell(r.ate->rmse_m) : "-", percent_cell(r.poor_share, true),
        percent_cell(r.crisp_share), s.value("wall_time_s", 0.0), realtime,
        s["per_scan_ms"].value("median", 0.0), s.value("peak_rss_mb", 0.0));
  }
  md +=
      "\n† The log's clock is broken (over 1 % of its scans are not later than the one before: "
      "repeated,\n"
      "all-zero or decreasing timestamps), so its poses are matched scan by scan rather than by "
      "time, and\n"
      "× real time is not given; `slamnav-offline` still writes the log's own times.\n";
  md +=
      "\n## Published figures (mean translational error on Intel, Freiburg relations)\n\n"
      "| method | Intel trans. error (m) | source |\n|---|---|---|\n"
      "| scan matching | 0.220 | Kümmerle et al. 2009 |\n"
      "| GMapping | 0.070 | Kümmerle et al. 2009 |\n"
      "| graph mapping | 0.031 | Kümmerle et al. 2009 |\n"
      "| Cartographer | 0.0229 (0.453°) | Hess et al. 2016 |\n\n"
      "Speed: Cartographer processed Intel's 2691 s of data in 179 s (15× real time) and MIT "
      "CSAIL's 424 s in 35 s.\n\n";
  md +=
      "## Odometry noise of the semi-real rows\n\n```yaml\n" + noise_yaml +
      "```\n\n"
      "Per increment between consecutive odometry readings: translation scaled by 1 + N(0, "
      "trans_per_m) plus\n"
      "N(0, trans_per_rad·|Δθ|) along the motion; rotation + N(0, rot_per_rad·|Δθ| + rot_per_m·d)\n"
      "(`services/evaluation/odometry_noise.hpp`).\n\n";
  md +=
      "Plots of each run's trajectory (red, aligned) over its reference (black): "
      "`docs/benchmarks/`; the\n"
      "maps of the mapper's runs on the logs without a reference: "
      "`docs/benchmarks/<log>-<method>-map.png`.\n";
  return md;
}

// One slamnav-offline run of `method` on a log with the given noise config; its trajectory.
std::optional<Trajectory> run_method(const Case& c, const std::string& method,
                                     const fs::path& config, const fs::path& out) {
  slamnav::testing::ChildProcess run({SLAMNAV_OFFLINE_BIN, "--method", method, "--input", c.input,
                                      "--out", out.string(), "--config", config.string(),
                                      "--log-level", "error"});
  if (run.wait() != 0) {
    std::fprintf(stderr, "bench_eval: %s on %s (%s) failed\n", method.c_str(), c.name.c_str(),
                 config.c_str());
    return std::nullopt;
  }
  return read_trajectory((out / "trajectory.txt").string());
}

// The semi-real logs with a working clock, run by odometry, icp, graph and gmapping on both
// odometry profiles with three seeds each: the ATE's mean and range over the seeds.
std::string profile_table(const std::vector<Case>& cases, const fs::path& work) {
  const std::vector<std::string> methods = {"odometry", "icp", "graph", "gmapping"};
  const std::vector<std::string> profiles = {"mild", "realistic"};
  const std::vector<int> seeds = {1, 2, 3};
  std::map<std::pair<std::string, int>, fs::path> configs;
  for (const auto& profile : profiles) {
    for (int seed : seeds) {
      OfflineConfig config;
      config.odometry_noise.enabled = true;
      config.odometry_noise.profile = profile;
      config.odometry_noise.seed = seed;
      const fs::path file = work / fmt::format("noise-{}-{}.yaml", profile, seed);
      std::ofstream(file) << slamnav::config::to_yaml(config) << "\n";
      configs[{profile, seed}] = file;
    }
  }
  std::string md =
      "\n## Both odometry profiles, three seeds each\n\n"
      "ATE RMSE (m) on the semi-real logs with a working clock: mean over seeds 1-3 [smallest - "
      "largest].\n*Mild*: the white noise above. *Realistic*: the same plus wheel radius and "
      "wheelbase errors drawn once\nper run, slips and stalls (docs/evaluation.md).\n\n"
      "| dataset | method | mild | realistic |\n|---|---|---|---|\n";
  for (const auto& c : cases) {
    if (c.kind != "semi-real") continue;
    bool clock_broken = false;
    const auto reference = reference_of(c, clock_broken);
    if (!reference || clock_broken) continue;
    for (const auto& method : methods) {
      std::string row = "| " + c.name + " | " + method + " |";
      for (const auto& profile : profiles) {
        std::vector<double> ate;
        for (int seed : seeds) {
          const fs::path out = work / fmt::format("{}-{}-{}-{}", c.name, method, profile, seed);
          if (const auto t = run_method(c, method, configs.at({profile, seed}), out))
            ate.push_back(absolute_trajectory_error(*t, *reference).rmse_m);
        }
        if (ate.size() != seeds.size()) {
          row += " failed |";
          continue;
        }
        double mean = 0.0;
        for (double a : ate) mean += a / static_cast<double>(ate.size());
        slamnav::bench::report_figure(fmt::format("eval.{}.{}.{}.ate_m", c.name, method, profile),
                                      mean, "m");
        row += fmt::format(" {:.3f} [{:.3f} - {:.3f}] |", mean,
                           *std::min_element(ate.begin(), ate.end()),
                           *std::max_element(ate.begin(), ate.end()));
      }
      md += row + "\n";
      std::printf("%s\n", row.c_str());
    }
  }
  return md;
}

}  // namespace

int main(int argc, char** argv) {
  const fs::path datasets = argc > 1 ? argv[1] : SLAMNAV_DATASETS;
  const fs::path docs = argc > 2 ? argv[2] : SLAMNAV_DOCS;
  const char* commit_env = std::getenv("SLAMNAV_COMMIT");
  const std::string commit = commit_env ? commit_env : "unknown";
  const fs::path work = fs::temp_directory_path() / "slamnav-bench-eval";
  fs::create_directories(work);
  fs::create_directories(docs / "benchmarks");

  OfflineConfig noisy;
  noisy.odometry_noise.enabled = true;
  const std::string noise_yaml = slamnav::config::to_yaml(noisy);
  std::ofstream(work / "noise.yaml") << noise_yaml << "\n";

  std::vector<Row> rows;
  auto cases = find_cases(datasets);
  for (auto& c : simulated_cases(SLAMNAV_SCENARIOS, work)) cases.push_back(c);
  for (const auto& c : cases) {
    bool clock_broken = false;
    auto reference = reference_of(c, clock_broken);
    if (reference && clock_broken) reference = stamped_by_index(*reference);
    for (const auto& [method, factory] : offline_methods()) {
      const fs::path out = work / (c.name + "-" + method);
      std::vector<std::string> args = {SLAMNAV_OFFLINE_BIN, "--method",    method,
                                       "--input",           c.input,       "--out",
                                       out.string(),        "--log-level", "warn"};
      const bool landmark_log = c.name.rfind("mrclam", 0) == 0;
      if (landmark_log && method.rfind("icp", 0) == 0) continue;  // no scans to match
      if (c.kind == "semi-real")
        args.insert(args.end(), {"--config", (work / "noise.yaml").string()});
      if (landmark_log)
        args.insert(args.end(), {"--config", SLAMNAV_CONFIG_DIR "/offline-mrclam.yaml"});
      slamnav::testing::ChildProcess run(args);
      if (run.wait() != 0) {
        std::fprintf(stderr, "bench_eval: %s on %s failed\n", method.c_str(), c.name.c_str());
        continue;
      }
      Row row{c, method, clock_broken, std::nullopt, std::nullopt, {}, std::nullopt, std::nullopt};
      std::ifstream stats(out / "stats.json");
      row.stats = nlohmann::json::parse(stats);
      row.poor_share = poor_share_of(row.stats);
      row.crisp_share = crisp_share_of(out);
      if (!reference && fs::exists(out / "visual.png")) {
        fs::copy_file(out / "visual.png",
                      docs / "benchmarks" / (c.name + "-" + method + "-map.png"),
                      fs::copy_options::overwrite_existing);
      }
      const std::string figure = "eval." + c.name + "." + method;
      if (row.poor_share)
        slamnav::bench::report_figure(figure + ".poor_pct", 100.0 * *row.poor_share, "%");
      if (row.crisp_share)
        slamnav::bench::report_figure(figure + ".crisp_pct", 100.0 * *row.crisp_share, "%");
      slamnav::bench::report_figure(figure + ".per_scan_ms",
                                    row.stats["per_scan_ms"].value("median", 0.0), "ms");
      if (reference) {
        Trajectory estimate = read_trajectory((out / "trajectory.txt").string());
        if (clock_broken) estimate = stamped_by_index(estimate);  // as the reference was
        row.relations =
            relations_error(estimate, make_relations(sampled_at(*reference, estimate), {}));
        row.ate = absolute_trajectory_error(estimate, *reference);
        Trajectory aligned = estimate;
        for (auto& p : aligned) p.pose = row.ate->alignment * p.pose;
        write_trajectory_plot((docs / "benchmarks" / (c.name + "-" + method + ".png")).string(),
                              aligned, *reference, c.name + " / " + method);
        slamnav::bench::report_figure("eval." + c.name + "." + method + ".ate_m", row.ate->rmse_m,
                                      "m");
        slamnav::bench::report_figure("eval." + c.name + "." + method + ".relations_m",
                                      row.relations->translational_m.mean, "m");
      }
      std::printf("%-28s %-10s %s\n", c.name.c_str(), method.c_str(),
                  row.ate ? fmt::format("ATE {:.3f} m", row.ate->rmse_m).c_str() : "no reference");
      rows.push_back(std::move(row));
    }
  }
  std::ofstream(docs / "benchmarks.md")
      << table(rows, commit, noise_yaml) << profile_table(cases, work);
  std::printf("wrote %s (%zu runs)\n", (docs / "benchmarks.md").c_str(), rows.size());
  return 0;
}
