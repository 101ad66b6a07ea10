// slamnav-run-summary --log RUN.lcm [--sim-dir DIR] [--map MAP.yaml] --out DIR
// The summary of a recorded navigation run (the demo's): completion, collisions, time,
// distance, paths, planning delay, position error, map distance errors, CPU per service.
// Writes DIR/summary.md and DIR/summary.json (keys in docs/deploy.md).
#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>
#include <lcm/lcm-cpp.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>

#include "map_accuracy.hpp"
#include "metrics.hpp"
#include "plot.hpp"
#include "slamnav/common/channels.hpp"
#include "slamnav/common/lcm_codec.hpp"
#include "slamnav/common/lcm_convert.hpp"
#include "slamnav/common/lcm_log.hpp"
#include "slamnav/common/service.hpp"
#include "slamnav/common/time_units.hpp"
#include "slamnav/ground_truth_t.hpp"
#include "slamnav/navigation_status_t.hpp"
#include "slamnav/pose_estimate_t.hpp"
#include "slamnav/service_status_t.hpp"
#include "trajectory_io.hpp"

namespace {

using namespace slamnav;

struct StatusSample {
  int64_t wall_us = 0;  // the logger's clock
  std::string name;
  double cpu_pct = 0.0, rss_mb = 0.0;
};

struct Recorded {
  eval::Trajectory estimate, truth;
  // The logger's clock at the first and last GROUND_TRUTH: while the simulation ran.
  int64_t first_truth_wall_us = 0, last_truth_wall_us = 0;
  std::optional<navigation_status_t> navigation;
  bool explored = false;              // an EXPLORING status was seen
  std::optional<double> exploring_s;  // the command's elapsed time when it stopped exploring
  std::vector<StatusSample> statuses;
  int collisions = 0;
};

Recorded read_log(const std::string& path) {
  LcmLogReader log(path);
  Recorded r;
  while (const lcm::LogEvent* e = log.next()) {
    const std::string ch = e->channel;
    if (ch == channels::kPoseEstimate) {
      pose_estimate_t m;
      if (decode_exact(e->data, e->datalen, m))
        r.estimate.push_back({m.utime, from_message(m).pose});
    } else if (ch == channels::kGroundTruth) {
      ground_truth_t m;
      if (decode_exact(e->data, e->datalen, m)) {
        r.truth.push_back({m.utime, Pose2(m.x, m.y, m.theta)});
        if (r.first_truth_wall_us == 0) r.first_truth_wall_us = e->timestamp;
        r.last_truth_wall_us = e->timestamp;
        r.collisions = m.collisions;
      }
    } else if (ch == channels::kNavigationStatus) {
      navigation_status_t m;
      if (!decode_exact(e->data, e->datalen, m)) continue;
      r.navigation = m;
      // Statuses come on every change, so the first one after exploring has the exact time.
      if (m.stage == navigation_status_t::STAGE_EXPLORING)
        r.explored = true;
      else if (r.explored && !r.exploring_s)
        r.exploring_s = m.elapsed;
    } else if (ch == channels::kServiceStatus) {
      service_status_t m;
      if (!decode_exact(e->data, e->datalen, m)) continue;
      r.statuses.push_back({e->timestamp, m.name, m.cpu_pct, m.rss_mb});
    }
  }
  if (log.damaged()) spdlog::warn("{}", log.damage_note());
  return r;
}

double distance(const eval::Trajectory& t) {
  double d = 0.0;
  for (size_t i = 1; i < t.size(); ++i)
    d += (t[i].pose.translation() - t[i - 1].pose.translation()).norm();
  return d;
}

// Completion, time, distance and the navigation's own figures.
nlohmann::json navigation_summary(const Recorded& r) {
  nlohmann::json j;
  const auto& nav = r.navigation;
  j["completed"] = nav && nav->stage == navigation_status_t::STAGE_DONE;
  j["stage_detail"] = nav ? nav->detail : "no NAVIGATION_STATUS recorded";
  j["collisions"] = r.collisions;
  j["duration_s"] =
      r.truth.size() > 1 ? to_seconds(r.truth.back().utime - r.truth.front().utime) : 0.0;
  j["distance_m"] = distance(r.truth);
  // Until the map was complete, without the drive back to the start.
  j["exploring_s"] = r.exploring_s ? nlohmann::json(*r.exploring_s) : nlohmann::json();
  j["paths"] = nav ? nav->paths_planned : 0;
  j["replans"] = nav ? nav->replans : 0;
  j["planning_delay_s"] = nav ? nav->planning_delay : 0.0;
  return j;
}

// The live pose estimates against the truth (ATE, and the plot into `out`).
nlohmann::json accuracy_summary(const Recorded& r, const std::string& out) {
  if (r.estimate.empty() || r.truth.empty()) return nullptr;
  nlohmann::json ate = nullptr;
  try {
    ate = eval::absolute_trajectory_error(r.estimate, r.truth).rmse_m;
  } catch (const std::invalid_argument& e) {
    spdlog::warn("{}", e.what());
  }
  eval::write_trajectory_plot(out + "/trajectory.png", r.estimate, r.truth,
                              "estimate (red) against the truth (black)");
  return ate;
}

// A map cell farther than this from every surface of the world is an obstacle that is not
// there: well beyond the few centimetres a mapped wall lies off, within the half metre a
// walking person keeps from a wall.
constexpr double kStrayTolerance = 0.2;  // m

// Where the walking person was in the run's last kPersonRecentS (the simulator's
// person_track.txt; none without it): in view when the map was saved, or so lately that too few
// beams have passed through their cells since to clear them (nine passes undo a cell's hits).
constexpr double kPersonRecentS = 5.0;
// A map cell this close to one of those places, and not on a surface of the world, is the
// person's: their radius (0.25-0.3 m) and the stray tolerance.
constexpr double kPersonReach = 0.5;  // m

std::vector<Eigen::Vector2d> person_at_the_end(const std::string& sim_dir, int64_t end_utime) {
  const std::string path = sim_dir + "/person_track.txt";
  std::vector<Eigen::Vector2d> centres;
  if (!std::filesystem::exists(path)) return centres;
  for (const auto& s : eval::read_trajectory(path))
    if (s.utime >= end_utime - to_microseconds(kPersonRecentS))
      centres.push_back(s.pose.translation());
  return centres;
}

// The explored area of the final map, its spans against the world's and its obstacles that are
// not in the world (the simulator's world_map, when it wrote one). Spans and stray obstacles
// leave out the cells of the person where they were at the end (person_obstacle_m2).
void add_map_summary(nlohmann::json& j, const std::string& map_path, const std::string& sim_dir,
                     int64_t end_utime) {
  j["map_distance_error_max_m"] = nullptr;
  j["explored_area_m2"] = nullptr;
  j["stray_obstacle_m2"] = nullptr;
  j["person_obstacle_m2"] = nullptr;
  nlohmann::json spans = nlohmann::json::array();
  if (!map_path.empty()) {
    OccupancyMap map = load_map(map_path);
    j["explored_area_m2"] = eval::free_area_m2(map);
    if (!sim_dir.empty()) {
      const std::string surfaces_path = sim_dir + "/world_map.yaml";
      std::optional<OccupancyMap> surfaces;
      if (std::filesystem::exists(surfaces_path)) surfaces = load_map(surfaces_path);
      const auto person = person_at_the_end(sim_dir, end_utime);
      if (surfaces && !person.empty()) {
        auto [without, area] =
            eval::without_obstacles_near(map, person, kPersonReach, *surfaces, kStrayTolerance);
        map = std::move(without);
        j["person_obstacle_m2"] = area;
      }
      double worst = 0.0;
      for (const auto& e : eval::map_accuracy(map, eval::read_spans(sim_dir + "/spans.txt"))) {
        spans.push_back({{"name", e.name},
                         {"truth_m", e.truth},
                         {"map_m", e.measured ? nlohmann::json(*e.measured) : nlohmann::json()}});
        if (e.measured) worst = std::max(worst, std::abs(e.error()));
      }
      j["map_distance_error_max_m"] = worst;
      if (surfaces)
        j["stray_obstacle_m2"] = eval::stray_obstacle_area(map, *surfaces, kStrayTolerance);
    }
  }
  j["map_distances"] = spans;
}

// Per service, over the statuses sent while the simulation ran (a restarted service's count
// together): its mean CPU (100 = one core of this machine), that share at the robot's own pace
// (times wall time over simulated time: a run at 10x does ten seconds of work a second), and
// its peak resident memory.
nlohmann::json load_summary(const Recorded& r, double simulated_s) {
  struct Load {
    double cpu_sum = 0.0, rss_peak = 0.0;
    int n = 0;
  };
  std::map<std::string, Load> loads;
  for (const auto& s : r.statuses) {
    if (s.wall_us < r.first_truth_wall_us || s.wall_us > r.last_truth_wall_us) continue;
    Load& l = loads[s.name];
    l.cpu_sum += s.cpu_pct;
    l.rss_peak = std::max(l.rss_peak, s.rss_mb);
    ++l.n;
  }
  const double wall_s = to_seconds(r.last_truth_wall_us - r.first_truth_wall_us);
  nlohmann::json services = nlohmann::json::object();
  double rss_total = 0.0, realtime_total = 0.0;
  for (const auto& [name, load] : loads) {
    const double mean = load.cpu_sum / load.n;
    nlohmann::json s = {{"cpu_pct_mean", mean}, {"rss_mb_peak", load.rss_peak}};
    s["cpu_pct_at_1x"] = nullptr;
    if (simulated_s > 0.0 && wall_s > 0.0) {
      s["cpu_pct_at_1x"] = mean * wall_s / simulated_s;
      realtime_total += mean * wall_s / simulated_s;
    }
    rss_total += load.rss_peak;
    services[name] = s;
  }
  return {{"wall_s", wall_s},
          {"per_service", services},
          {"rss_mb_peak_sum", rss_total},
          {"cpu_pct_at_1x_sum",
           simulated_s > 0.0 && wall_s > 0.0 ? nlohmann::json(realtime_total) : nlohmann::json()}};
}

void write_markdown(const nlohmann::json& j, const std::string& path) {
  std::ofstream md(path);
  md << "# slamnav run\n\n| what | value |\n|---|---|\n";
  for (const char* k :
       {"completed", "stage_detail", "collisions", "duration_s", "exploring_s", "distance_m",
        "paths", "replans", "planning_delay_s", "ate_m", "map_distance_error_max_m",
        "explored_area_m2", "stray_obstacle_m2", "person_obstacle_m2"}) {
    md << "| " << k << " | " << j.at(k).dump() << " |\n";
  }
  md << "\n| service | CPU % of a core (mean) | at 1x | peak RSS (MB) |\n|---|---|---|---|\n";
  const auto figure = [](const nlohmann::json& v) {
    return v.is_number() ? fmt::format("{:.2f}", v.get<double>()) : std::string("-");
  };
  for (const auto& [name, s] : j.at("load").at("per_service").items())
    md << "| " << name << " | " << figure(s.at("cpu_pct_mean")) << " | "
       << figure(s.at("cpu_pct_at_1x")) << " | " << figure(s.at("rss_mb_peak")) << " |\n";
  md << "\nMap distances: " << j.at("map_distances").dump() << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  return run_guarded("slamnav-run-summary", [&] {
    CLI::App app{"Summary of a recorded navigation run"};
    std::string log_path, sim_dir, map_path, out;
    app.add_option("--log", log_path, "the run's LCM log")->required();
    app.add_option("--sim-dir", sim_dir, "the simulator's --out folder (spans.txt)");
    app.add_option("--map", map_path,
                   "the final visual map (map_server YAML), in world coordinates");
    app.add_option("--out", out, "output folder")->required();
    slamnav::parse_options(app, argc, argv);
    slamnav::init_logging("run-summary", "info");
    const Recorded r = read_log(log_path);
    std::filesystem::create_directories(out);
    nlohmann::json j = navigation_summary(r);
    j["ate_m"] = accuracy_summary(r, out);
    add_map_summary(j, map_path, sim_dir, r.truth.empty() ? 0 : r.truth.back().utime);
    j["load"] = load_summary(r, j.at("duration_s").get<double>());
    std::ofstream(out + "/summary.json") << j.dump(2) << "\n";
    write_markdown(j, out + "/summary.md");
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
  });
}
