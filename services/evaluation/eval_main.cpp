// slamnav-eval relations --trajectory T --relations R [--json]
// slamnav-eval ate --trajectory T --reference R [--json]
// slamnav-eval rpe --trajectory T --reference R [--distances 1,5,10] [--json]
// slamnav-eval make-relations --reference R --out F [--window N] [--random N] [--seed S]
// slamnav-eval map-distances --map MAP.yaml --spans SPANS.txt [--json]
// slamnav-eval compare --trajectory T --reference R [--tolerance 1e-6]
#include <spdlog/spdlog.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "map_accuracy.hpp"
#include "metrics.hpp"
#include "slamnav/common/service.hpp"
#include "trajectory_io.hpp"

namespace {

using namespace slamnav::eval;

nlohmann::json to_json(const MeanStd& m) {
  return {{"mean", m.mean}, {"std", m.std}};
}

// Under half of what could be scored matched: the figure speaks for part of the run only.
void warn_if_few(size_t matched, size_t total, const char* what) {
  if (matched * 2 < total) {
    spdlog::warn("only {} of {} {} matched: the figures cover part of the run only", matched, total,
                 what);
  }
}

void print_relations(const RelationsResult& r, bool json) {
  warn_if_few(r.matched, r.total, "relations");
  if (json) {
    nlohmann::json j = {{"matched", r.matched},
                        {"total", r.total},
                        {"translational_error_m", to_json(r.translational_m)},
                        {"rotational_error_deg", to_json(r.rotational_deg)},
                        {"squared",
                         {{"translational_error_m2", to_json(r.translational_sq_m2)},
                          {"rotational_error_deg2", to_json(r.rotational_sq_deg2)}}}};
    std::printf("%s\n", j.dump(2).c_str());
    return;
  }
  std::printf("relations: %zu matched of %zu\n", r.matched, r.total);
  std::printf("translational error (m):     %.4f +- %.4f\n", r.translational_m.mean,
              r.translational_m.std);
  std::printf("rotational error (deg):      %.4f +- %.4f\n", r.rotational_deg.mean,
              r.rotational_deg.std);
  std::printf("squared translational (m2):  %.6f +- %.6f\n", r.translational_sq_m2.mean,
              r.translational_sq_m2.std);
  std::printf("squared rotational (deg2):   %.4f +- %.4f\n", r.rotational_sq_deg2.mean,
              r.rotational_sq_deg2.std);
}

void print_ate(const AteResult& a, bool json) {
  if (json) {
    nlohmann::json j = {{"matched", a.matched},
                        {"rmse_m", a.rmse_m},
                        {"mean_m", a.mean_m},
                        {"max_m", a.max_m},
                        {"rotational_mean_deg", a.rotational_mean_deg},
                        {"alignment", {a.alignment.x, a.alignment.y, a.alignment.theta}}};
    std::printf("%s\n", j.dump(2).c_str());
    return;
  }
  std::printf(
      "ate: %zu poses matched\nrmse (m): %.4f\nmean (m): %.4f\nmax (m):  %.4f\nrotational mean "
      "(deg): %.4f\n",
      a.matched, a.rmse_m, a.mean_m, a.max_m, a.rotational_mean_deg);
}

struct Args {
  std::string trajectory, relations, reference, out, map_path, spans_path;
  bool json = false;
  std::vector<double> distances{1.0, 5.0, 10.0};
  RelationsOptions options;
  double tolerance = 1e-6;
};

struct Subcommands {
  CLI::App *relations, *ate, *rpe, *make_relations, *compare, *map_distances;
};

CLI::Validator path_length() {
  return CLI::Validator(
      [](const std::string& text) {
        double d = 0.0;
        return CLI::detail::lexical_cast(text, d) && d > 0.0 && std::isfinite(d)
                   ? std::string{}
                   : "'" + text + "' is not a path length (m, > 0)";
      },
      "LENGTH>0");
}

// The subcommands that score a trajectory against a reference.
void add_scoring(CLI::App& app, Args& a, Subcommands& s) {
  s.relations = app.add_subcommand("relations", "Kuemmerle et al. 2009 relations error");
  s.relations->add_option("--trajectory", a.trajectory)->required();
  s.relations->add_option("--relations", a.relations)->required();
  s.relations->add_flag("--json", a.json);
  s.ate = app.add_subcommand("ate", "absolute trajectory error after the best SE(2) alignment");
  s.ate->add_option("--trajectory", a.trajectory)->required();
  s.ate->add_option("--reference", a.reference)->required();
  s.ate->add_flag("--json", a.json);
  s.rpe = app.add_subcommand("rpe", "relative pose error over fixed path lengths");
  s.rpe->add_option("--trajectory", a.trajectory)->required();
  s.rpe->add_option("--reference", a.reference)->required();
  s.rpe->add_option("--distances", a.distances, "path lengths (m, each > 0)")
      ->delimiter(',')
      ->check(path_length());
  s.rpe->add_flag("--json", a.json);
  s.compare = app.add_subcommand("compare", "same poses at the same times? (exit 1 when not)");
  s.compare->add_option("--trajectory", a.trajectory)->required();
  s.compare->add_option("--reference", a.reference)->required();
  s.compare->add_option("--tolerance", a.tolerance,
                        "largest difference allowed (m, rad; default 1e-6)");
}

// The subcommands that make relations and measure maps.
void add_tools(CLI::App& app, Args& a, Subcommands& s) {
  s.make_relations = app.add_subcommand("make-relations", "relations from a reference trajectory");
  s.make_relations->add_option("--reference", a.reference)->required();
  s.make_relations->add_option("--out", a.out)->required();
  s.make_relations->add_option("--window", a.options.window,
                               "every pair up to N poses apart (default 5)");
  s.make_relations->add_option("--random", a.options.random_pairs,
                               "random long pairs (default 1000)");
  s.make_relations->add_option("--seed", a.options.seed);
  s.map_distances =
      app.add_subcommand("map-distances", "wall-to-wall distances in a map against the truth");
  s.map_distances->add_option("--map", a.map_path, "map_server YAML")->required();
  s.map_distances->add_option("--spans", a.spans_path, "'name x y direction length' per line")
      ->required();
  s.map_distances->add_flag("--json", a.json);
}

int run_compare(const Args& a) {
  const auto x = read_trajectory(a.trajectory), y = read_trajectory(a.reference);
  const TrajectoryDifference d = compare_trajectories(x, y);
  std::printf("compare: %zu and %zu poses, %zu without a partner, largest difference %.3g\n",
              x.size(), y.size(), d.unpaired, d.largest);
  return d.unpaired == 0 && d.largest <= a.tolerance ? 0 : 1;
}

void run_map_distances(const Args& a) {
  const auto errors = map_accuracy(slamnav::load_map(a.map_path), read_spans(a.spans_path));
  nlohmann::json j = nlohmann::json::array();
  size_t measured = 0;
  for (const auto& e : errors) {
    measured += e.measured ? 1 : 0;
    if (a.json) {
      j.push_back({{"name", e.name},
                   {"truth_m", e.truth},
                   {"measured_m", e.measured ? nlohmann::json(*e.measured) : nlohmann::json()},
                   {"error_m", e.measured ? nlohmann::json(e.error()) : nlohmann::json()}});
    } else if (e.measured) {
      std::printf("%-20s truth %.3f m  map %.3f m  error %+.3f m\n", e.name.c_str(), e.truth,
                  *e.measured, e.error());
    } else {
      std::printf("%-20s truth %.3f m  map: no wall found\n", e.name.c_str(), e.truth);
    }
  }
  if (a.json) std::printf("%s\n", j.dump(2).c_str());
  const double worst = largest_span_error(errors);  // throws when no span was measured
  warn_if_few(measured, errors.size(), "spans");
  if (!a.json) std::printf("largest error: %.3f m (of %zu spans)\n", worst, measured);
}

void run_ate(const Args& a) {
  const auto estimate = read_trajectory(a.trajectory);
  const auto ate = absolute_trajectory_error(estimate, read_trajectory(a.reference));
  warn_if_few(ate.matched, estimate.size(), "poses");
  print_ate(ate, a.json);
}

void run_rpe(const Args& a) {
  const auto est = read_trajectory(a.trajectory);
  const auto ref = read_trajectory(a.reference);
  nlohmann::json j = nlohmann::json::array();
  size_t pairs = 0;
  for (double d : a.distances) {
    const auto r = relative_pose_error(est, ref, d);
    pairs += r.pairs;
    if (r.pairs == 0 && !a.json) {
      std::printf("rpe over %.1f m: no pair of poses that far apart along the reference\n", d);
    } else if (a.json) {
      j.push_back({{"distance_m", d},
                   {"pairs", r.pairs},
                   {"translational_rmse_m", r.translational_rmse_m},
                   {"rotational_mean_deg", r.rotational_mean_deg}});
    } else {
      std::printf(
          "rpe over %.1f m: %zu pairs, translational rmse %.4f m, rotational mean %.4f deg\n", d,
          r.pairs, r.translational_rmse_m, r.rotational_mean_deg);
    }
  }
  if (a.json) std::printf("%s\n", j.dump(2).c_str());
  if (pairs == 0) throw std::invalid_argument("rpe: no pair of poses matched at any distance");
}

void run_make_relations(const Args& a) {
  const auto rels = make_relations(read_trajectory(a.reference), a.options);
  write_relations(a.out, rels);
  std::printf("%zu relations written to %s\n", rels.size(), a.out.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  return slamnav::run_guarded("slamnav-eval", [&] {
    CLI::App app{"Accuracy metrics for slamnav trajectories"};
    app.require_subcommand(1);
    Args args;
    Subcommands sub{};
    add_scoring(app, args, sub);
    add_tools(app, args, sub);
    slamnav::parse_options(app, argc, argv);
    slamnav::init_logging("eval", "info");
    if (sub.compare->parsed()) return run_compare(args);
    if (sub.map_distances->parsed()) {
      run_map_distances(args);
    } else if (sub.relations->parsed()) {
      print_relations(
          relations_error(read_trajectory(args.trajectory), read_relations(args.relations)),
          args.json);
    } else if (sub.ate->parsed()) {
      run_ate(args);
    } else if (sub.rpe->parsed()) {
      run_rpe(args);
    } else {
      run_make_relations(args);
    }
    return 0;
  });
}
