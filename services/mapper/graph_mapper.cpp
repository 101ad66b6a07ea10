#include "graph_mapper.hpp"

#include "graph_resume.hpp"
#include "prefilter.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <filesystem>

#include <spdlog/spdlog.h>

namespace slamnav::mapper {
namespace {

int submap_id(size_t index) {
  return -1 - static_cast<int>(index);
}

// A scan's constraint to a submap it was inserted into (or matched in), not a loop's.
bool ties_to_its_submap(const GraphConstraint& c, int scan) {
  return c.to == scan && !c.robust && c.from < 0;
}

const ScanPoints& no_points() {
  static const ScanPoints none = std::make_shared<const std::vector<Eigen::Vector2d>>();
  return none;
}

Eigen::Vector2d centre_of(const ScanMap& map) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  size_t n = 0;
  for (const auto& r : map.reference()) {
    if (r.removed) continue;
    sum += r.position;
    ++n;
  }
  return n ? Eigen::Vector2d(sum / static_cast<double>(n)) : sum;
}

// How far a scan's points move from `a` to `b`, at most: the translation, and the turn at the
// farthest point.
double moved_by(const Pose2& a, const Pose2& b, double reach) {
  return (b.translation() - a.translation()).norm() +
         std::abs(wrap_angle(b.theta - a.theta)) * reach;
}

MapperConfig front_end(MapperConfig config) {
  config.stall_aware_prior = true;
  config.search.enabled = true;
  return config;
}
// A loop's translation information in the submap's frame, from the match's covariance (drawing
// frame, rotated by `frame_theta` from the submap's): sigma_xy across the direction the scan
// fixes best, and as much weaker along the other as the match is there. A corridor's length,
// which the scan cannot tell, then pulls nothing.
Eigen::Matrix2d along_what_the_scan_fixes(const Eigen::Matrix3d& covariance, double frame_theta,
                                          double sigma_xy) {
  const Eigen::Matrix2d r = Pose2(0, 0, frame_theta).rotation();
  const Eigen::Matrix2d h = r.transpose() * covariance.inverse().topLeftCorner<2, 2>() * r;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(0.5 * (h + h.transpose()));
  const Eigen::Vector2d l = eig.eigenvalues().cwiseMax(0.0);  // ascending
  if (!(l(1) > 0.0)) return Eigen::Matrix2d::Zero();
  const Eigen::Vector2d weak = eig.eigenvectors().col(0), strong = eig.eigenvectors().col(1);
  return (strong * strong.transpose() + (l(0) / l(1)) * weak * weak.transpose()) /
         (sigma_xy * sigma_xy);
}

// The saved scans `ids` drawn at their global poses.
ScanMap draw_saved(const SavedGraph& saved, const std::vector<int>& ids, const MapConfig& how) {
  ScanMap map(how);
  for (int id : ids) {
    const auto& n = saved.nodes[static_cast<size_t>(id)];
    draw_scan(map, n.global, n.sensor, n.points);
  }
  return map;
}

// m, the farthest of a scan's points from the robot.
double reach_of(const std::vector<Eigen::Vector2d>& points) {
  double r = 0.0;
  for (const auto& p : points) r = std::max(r, p.norm());
  return r;
}

}  // namespace

std::map<std::string, long> to_map(const GraphCounts& c) {
  return {{"submaps", c.submaps},
          {"loop_searches", c.loop_searches},
          {"loops_found", c.loops_found},
          {"loops_dropped", c.loops_dropped},
          {"optimisations", c.optimisations},
          {"restarts", c.restarts},
          {"redraws", c.redraws}};
}

GraphMapper::GraphMapper(const MapperConfig& config, LiveMap live)
    : GraphMapper(config, SavedMap{ScanMap(config.map), Pose2()}, live) {}

GraphMapper::GraphMapper(const MapperConfig& config, SavedMap saved, LiveMap live)
    : config_(config),
      base_(std::make_shared<const ScanMap>(saved.map)),
      front_(front_end(config), std::move(saved.map), saved.map_from_odom),
      refiner_(make_matcher(config.match)) {
  start_next_local_map();
  if (live == LiveMap::kOn) live_map_.emplace(*base_);
}

GraphMapper::GraphMapper(const MapperConfig& config, const SavedGraph& saved, LiveMap live)
    : config_(config),
      base_(std::make_shared<const ScanMap>(config.map)),
      front_(front_end(config), draw_saved(saved, saved.window, config.map), saved.map_from_odom),
      refiner_(make_matcher(config.match)),
      window_(saved.window.begin(), saved.window.end()),
      constraints_(saved.constraints),
      path_(saved.path),
      path_at_last_loop_(saved.path_at_last_loop) {
  start_next_local_map();
  for (const auto& n : saved.nodes) {
    Node node;
    node.local = node.global = n.global;
    node.sensor = n.sensor;
    node.inserted = n.inserted;
    node.reach = reach_of(n.points);
    node.points = std::make_shared<const std::vector<Eigen::Vector2d>>(n.points);
    nodes_.push_back(std::move(node));
  }
  for (const auto& s : saved.submaps) {
    Submap submap;
    submap.origin = submap.global = s.global;
    submap.first_scan = s.first_scan;
    submap.path_at_start = s.path_at_start;
    submap.scan_ids = s.scan_ids;
    submap.map.emplace(draw(s.scan_ids, false, submap_config()));
    live_.push_back(submaps_.size());
    submaps_.push_back(std::move(submap));
    finish_oldest_submap(GridBuild::kNow);  // one thread, not one per saved submap
    submaps_.back().path_at_end = s.path_at_end;
  }
  graph_counts_.submaps = static_cast<long>(submaps_.size());
  if (!submaps_.empty()) resumed_from_ = submaps_.size() - 1;
  if (live == LiveMap::kOn) {
    live_map_.emplace(render());
    for (auto& n : nodes_)
      if (n.inserted) n.drawn = n.global;
  }
}

GraphMapper GraphMapper::load(const std::string& dir, const MapperConfig& config, LiveMap live) {
  const std::string graph = dir + "/graph.bin";
  if (std::filesystem::exists(graph)) {
    SavedGraph saved = load_graph(graph);
    check_resume_fits(saved, config, graph);
    return GraphMapper(config, saved, live);
  }
  return GraphMapper(config, load_map_folder(dir, config.map), live);
}

void GraphMapper::on_odometry(int64_t utime, const Pose2& odometry_pose) {
  front_.on_odometry(utime, odometry_pose);
}

void GraphMapper::start_submap(int id) {
  const Node& node = nodes_[static_cast<size_t>(id)];
  Submap s;
  s.origin = node.local;
  s.global = node.global;
  s.first_scan = id;
  s.path_at_start = path_;
  s.map.emplace(submap_config());
  live_.push_back(submaps_.size());
  submaps_.push_back(std::move(s));
  ++graph_counts_.submaps;
}

bool GraphMapper::full(const Submap& s, double share) const {
  return static_cast<double>(s.scan_ids.size()) >= share * config_.graph.submap_scans ||
         path_ - s.path_at_start >= share * config_.graph.submap_length;
}

void GraphMapper::insert(int id) {
  const Node& node = nodes_[static_cast<size_t>(id)];
  if (live_.size() == 1 && full(submaps_[live_.front()], 0.5)) start_submap(id);
  std::vector<Eigen::Vector2d> world;
  transform_points(node.local, *node.points, world);
  for (size_t s : live_) {
    submaps_[s].map->integrate(node.local.transform(node.sensor), world, true);
    submaps_[s].scan_ids.push_back(id);
  }
  // The front end matches against the last local_map_scans scans, redrawn now and then so that
  // nothing older (and perhaps inconsistent) is in it.
  window_.push_back(id);
  if (static_cast<int>(window_.size()) > config_.graph.local_map_scans) window_.pop_front();
  next_local_->to_draw.push_back(id);
  draw_next_local_map(local_map_period() - ++inserted_since_redraw_);
  if (inserted_since_redraw_ >= local_map_period()) {
    front_.swap_map(std::move(next_local_->map));
    inserted_since_redraw_ = 0;
    start_next_local_map();
  }
}

bool GraphMapper::worth_inserting(const Pose2& local, int64_t utime) const {
  if (!last_insert_) return true;
  const auto& g = config_.graph;
  const Pose2 step = between(last_insert_->pose, local);
  return step.translation().norm() >= g.insert_distance || std::abs(step.theta) >= g.insert_angle ||
         static_cast<double>(utime - last_insert_->utime) * 1e-6 >= g.insert_period;
}

int GraphMapper::local_map_period() const {
  return std::max(1, config_.graph.local_map_scans / 2);
}

void GraphMapper::start_next_local_map() {
  // The window when the map is due: the newest of today's that stay, then the inserts to come.
  const size_t stay =
      static_cast<size_t>(std::max(0, config_.graph.local_map_scans - local_map_period()));
  const auto from =
      window_.size() > stay ? window_.end() - static_cast<long>(stay) : window_.begin();
  next_local_.emplace(NextLocalMap{ScanMap(config_.map), {from, window_.end()}});
}

void GraphMapper::draw_next_local_map(int inserts_left) {
  auto& next = *next_local_;
  // An even share of what is left, so that all of it is drawn by the insert it is due at.
  const size_t share = inserts_left <= 0
                           ? next.to_draw.size()
                           : (next.to_draw.size() + static_cast<size_t>(inserts_left)) /
                                 (static_cast<size_t>(inserts_left) + 1);
  for (size_t i = 0; i < share; ++i) {
    const Node& n = nodes_[static_cast<size_t>(next.to_draw.front())];
    draw_scan(next.map, n.local, n.sensor, *n.points);
    next.to_draw.pop_front();
  }
}

void GraphMapper::place_poor_run_before(int matched) {
  const std::vector<int> run = std::move(poor_run_);
  poor_run_.clear();
  if (run.empty() || !last_matched_) return;
  const Node& a = nodes_[static_cast<size_t>(*last_matched_)];
  const Node& b = nodes_[static_cast<size_t>(matched)];
  const auto span = static_cast<double>(b.utime - a.utime);
  if (!(span > 0.0)) return;  // a broken clock: no time to go by
  const Pose2 to_global = b.global * b.local.inverse();
  for (int id : run) {
    Node& n = nodes_[static_cast<size_t>(id)];
    const double t = std::clamp(static_cast<double>(n.utime - a.utime) / span, 0.0, 1.0);
    n.local = interpolate(a.local, b.local, t);
    n.global = to_global * n.local;
    for (auto& c : constraints_)
      if (ties_to_its_submap(c, id))
        c.measurement = between(submaps_[static_cast<size_t>(-1 - c.from)].origin, n.local);
    if (solving_ && id <= solving_->at_node) placed_during_solve_.push_back(id);
  }
}

void GraphMapper::place_again_after_solve() {
  for (int id : placed_during_solve_) {
    const auto c = std::find_if(constraints_.begin(), constraints_.end(),
                                [&](const auto& k) { return ties_to_its_submap(k, id); });
    if (c != constraints_.end())
      nodes_[static_cast<size_t>(id)].global =
          submaps_[static_cast<size_t>(-1 - c->from)].global * c->measurement;
  }
  placed_during_solve_.clear();
}

void GraphMapper::restart_at(int id) {
  while (!live_.empty()) finish_oldest_submap(GridBuild::kInBackground);
  nodes_[static_cast<size_t>(id)].inserted = true;
  start_submap(id);
  window_.clear();
  insert(id);
  front_.swap_map(draw({id}, false, config_.map));
  inserted_since_redraw_ = 0;
  start_next_local_map();
  ++graph_counts_.restarts;
}

ScanUpdate GraphMapper::on_scan(const LaserScan& scan) {
  ScanUpdate update = front_.on_scan(scan);
  if (update.unplaced) return update;  // no node: it has no pose
  const int id = static_cast<int>(nodes_.size());
  Node node;
  node.local = update.pose;
  auto points = std::make_shared<std::vector<Eigen::Vector2d>>(front_.scan_points(scan));
  node.reach = reach_of(*points);
  node.points = std::move(points);
  node.sensor = scan.sensor_pose.translation();
  node.utime = update.utime;
  node.inserted = update.map_updated && worth_inserting(update.pose, update.utime);
  if (!nodes_.empty())
    path_ += (node.local.translation() - nodes_.back().local.translation()).norm();
  const Pose2 to_global = local_to_global();
  node.global = to_global * node.local;
  nodes_.push_back(std::move(node));
  if (live_.empty()) start_submap(id);
  std::vector<size_t> into = {live_.front()};
  // Lost: nothing near matches any more. Start afresh from this scan; loops tie it back later.
  // Not while the odometry stands: a stalled odometry that catches up gives a good prior again,
  // and the poor scans meanwhile are put between the matches either side.
  const bool lost = update.poor_in_a_row > 0 && update.poor_in_a_row % config_.lost_after == 0 &&
                    !update.odometry_stood;
  if (lost) {
    restart_at(id);
    into = live_;
  } else if (nodes_.back().inserted) {
    insert(id);
    into = live_;
  }
  if (nodes_.back().inserted) {
    last_insert_ = {nodes_.back().local, update.utime};
    draw_live(id);
  }
  add_node_constraints(id, update, into);
  if (resumed_from_) {
    add_node_constraints(id, update, {*resumed_from_});
    resumed_from_.reset();
  }
  if (lost) {
    poor_run_.clear();
    last_matched_.reset();
  } else if (update.matched) {
    place_poor_run_before(id);
    last_matched_ = id;
  } else {
    poor_run_.push_back(id);
  }
  if (live_.size() == 2 && full(submaps_[live_.front()], 1.0))
    finish_oldest_submap(GridBuild::kInBackground);
  if (!last_searched_path_ || path_ - *last_searched_path_ >= config_.graph.loop_spacing) {
    last_searched_path_ = path_;
    search_loops(id);
  }
  // Drawn nowhere, its points are not needed after its loop search.
  if (!nodes_.back().inserted) nodes_.back().points = no_points();
  ++nodes_since_optimise_;
  if (redrawing_ && id >= redrawing_->apply_at) apply_redraw();
  if (solving_ && id - solving_->at_node >= config_.graph.optimise_lag) apply_solve();
  if (!solving_ && loops_waiting_ && nodes_since_optimise_ >= config_.graph.optimise_every)
    start_solve();
  update.pose = nodes_.back().global;
  update.prior = to_global * update.prior;
  return update;
}

GraphConstraint GraphMapper::constraint(int submap, int node, const Pose2& node_in_submap,
                                        double sigma_xy, double sigma_theta, bool robust) const {
  return {submap, node, node_in_submap, information_of(sigma_xy, sigma_theta), robust};
}

void GraphMapper::add_node_constraints(int id, const ScanUpdate& update,
                                       const std::vector<size_t>& into) {
  const auto& g = config_.graph;
  const Node& node = nodes_[static_cast<size_t>(id)];
  const double sxy = update.matched ? g.match_sigma_xy : g.poor_sigma_xy;
  const double sth = update.matched ? g.match_sigma_theta : g.poor_sigma_theta;
  for (size_t s : into) {
    const Pose2 in_submap = between(submaps_[s].origin, node.local);
    constraints_.push_back(constraint(submap_id(s), id, in_submap, sxy, sth, false));
  }
}

void GraphMapper::finish_oldest_submap(GridBuild how) {
  Submap& done = submaps_[live_.front()];
  std::vector<Eigen::Vector2d> scanned_from;
  for (int id : done.scan_ids)
    scanned_from.push_back(nodes_[static_cast<size_t>(id)].local.translation());
  done.centre = centre_of(*done.map);
  // The task takes the map and frees it once the grid is built (a task's captures live as
  // long as its future): it is redrawn from its scans when a loop candidate needs checking.
  auto build = [map = std::move(*done.map), scanned_from = std::move(scanned_from),
                g = config_.graph]() mutable {
    const ScanMap drawn = std::move(map);
    return std::make_unique<SubmapSearchGrid>(drawn, scanned_from, g.loop_grid_reach,
                                              g.loop_grid_resolution, g.loop_levels,
                                              g.loop_score_sigma);
  };
  done.map.reset();
  if (how == GridBuild::kNow)
    done.grid = build();
  else
    done.grid_building = std::async(std::launch::async, std::move(build));
  done.path_at_end = path_;
  live_.erase(live_.begin());
}

const SubmapSearchGrid& GraphMapper::search_grid(Submap& submap) {
  if (!submap.grid) submap.grid = submap.grid_building.get();
  return *submap.grid;
}

LoopSearchWindow GraphMapper::window_for(const Submap& submap) const {
  const auto& g = config_.graph;
  const double driven = std::min(path_ - submap.path_at_end, path_ - path_at_last_loop_);
  return {
      std::min(g.loop_window_xy + g.loop_window_xy_per_m * driven, g.loop_window_xy_max),
      std::min(g.loop_window_theta + g.loop_window_theta_per_m * driven, g.loop_window_theta_max)};
}

void GraphMapper::search_loops(int id) {
  const Node& node = nodes_[static_cast<size_t>(id)];
  if (static_cast<int>(node.points->size()) < config_.match.min_points) return;
  // Nearest submaps first; one loop per scan is enough to tie it in.
  std::vector<std::pair<double, size_t>> near;
  for (size_t s = 0; s < submaps_.size(); ++s) {
    // The submap finished last is tied to this scan through the chain of submaps already.
    if (!submaps_[s].finished() || path_ - submaps_[s].path_at_end < config_.graph.submap_length)
      continue;
    const Eigen::Vector2d centre = submaps_[s].local_to_global().transform(submaps_[s].centre);
    const double d = (centre - node.global.translation()).norm();
    if (d <= config_.graph.loop_search_radius + window_for(submaps_[s]).xy) near.push_back({d, s});
  }
  std::sort(near.begin(), near.end());
  if (near.size() > static_cast<size_t>(config_.graph.loop_candidates))
    near.resize(static_cast<size_t>(config_.graph.loop_candidates));
  for (const auto& [d, s] : near) walls_.prepare(s, scans_of(s));
  for (const auto& [d, s] : near) {
    if (try_loop(id, s)) break;
  }
}

bool GraphMapper::try_loop(int id, size_t s) {
  const auto& g = config_.graph;
  const Node& node = nodes_[static_cast<size_t>(id)];
  Submap& submap = submaps_[s];
  ++graph_counts_.loop_searches;
  // The scan's pose in the submap's drawing (local) frame, from the current global estimate.
  const Pose2 guess = submap.local_to_global().inverse() * node.global;
  const auto found = search_grid(submap).search(evenly_thinned(*node.points, g.loop_points), guess,
                                                window_for(submap), g.loop_min_score);
  if (!found.found) return false;
  const ScanMap& drawn = walls_.walls(s, scans_of(s));
  const MatchResult refined = refiner_->match(drawn, *node.points, found.pose);
  const MatchQuality fit =
      evaluate_match(drawn, *node.points, refined.pose, config_.match.inlier_distance);
  const double moved = (refined.pose.translation() - found.pose.translation()).norm();
  if (fit.covered < config_.match.min_points || fit.quality < config_.match.min_quality ||
      fit.overlap < g.loop_min_overlap || moved > g.loop_max_refinement)
    return false;
  const Pose2 z = between(submap.origin, refined.pose);
  GraphConstraint loop = constraint(submap_id(s), id, z, g.loop_sigma_xy, g.loop_sigma_theta, true);
  loop.information.topLeftCorner<2, 2>() =
      along_what_the_scan_fixes(refined.covariance, submap.origin.theta, g.loop_sigma_xy);
  constraints_.push_back(loop);
  ++graph_counts_.loops_found;
  // A loop the current poses already agree with changes little; it waits for the next solve.
  const double chi2 =
      constraint_residual(loop, submap.global, nodes_[static_cast<size_t>(id)].global)
          .squaredNorm();
  if (chi2 >= g.loop_solve_chi2) loops_waiting_ = true;
  path_at_last_loop_ = path_;
  spdlog::debug(
      "loop: scan {} in submap {} from scan {} at {:.3f} {:.3f} {:.4f} (score {:.2f}, overlap "
      "{:.2f})",
      id, s, submap.first_scan, z.x, z.y, z.theta, found.score, fit.overlap);
  return true;
}

void GraphMapper::start_solve() {
  std::map<int, Pose2> poses;
  for (size_t s = 0; s < submaps_.size(); ++s) poses[submap_id(s)] = submaps_[s].global;
  for (size_t n = 0; n < nodes_.size(); ++n) poses[static_cast<int>(n)] = nodes_[n].global;
  PoseGraphOptions options;
  options.huber_scale = config_.graph.huber_scale;
  Solve solve;
  solve.at_node = static_cast<int>(nodes_.size()) - 1;
  solve.submaps = submaps_.size();
  solve.result = std::async(std::launch::async, [poses = std::move(poses), options,
                                                 constraints = constraints_]() mutable {
    SolveResult r;
    r.solution = optimise_pose_graph(poses, constraints, submap_id(0), options);
    r.poses = std::move(poses);
    return r;
  });
  solving_ = std::move(solve);
  loops_waiting_ = false;
  nodes_since_optimise_ = 0;
}

void GraphMapper::apply_solve() {
  Solve solve = std::move(*solving_);
  solving_.reset();
  SolveResult result = solve.result.get();
  const auto& poses = result.poses;
  const auto& solution = result.solution;
  // Dropped loops stay out of later solves too; constraints added since are kept.
  std::vector<bool> drop(constraints_.size(), false);
  for (size_t i : solution.rejected) drop[i] = true;
  std::vector<GraphConstraint> kept;
  for (size_t i = 0; i < constraints_.size(); ++i)
    if (!drop[i]) kept.push_back(constraints_[i]);
  constraints_ = std::move(kept);
  graph_counts_.loops_dropped += static_cast<long>(solution.rejected.size());
  const size_t last = static_cast<size_t>(solve.at_node);
  const Pose2 correction = poses.at(solve.at_node) * nodes_[last].global.inverse();
  for (size_t s = 0; s < submaps_.size(); ++s) {
    submaps_[s].global =
        s < solve.submaps ? poses.at(submap_id(s)) : correction * submaps_[s].global;
  }
  for (size_t n = 0; n < nodes_.size(); ++n) {
    nodes_[n].global = n <= last ? poses.at(static_cast<int>(n)) : correction * nodes_[n].global;
  }
  place_again_after_solve();
  ++graph_counts_.optimisations;
  if (live_map_ && !redrawing_ && live_map_moved()) start_redraw();
}

bool GraphMapper::live_map_moved() const {
  return std::any_of(nodes_.begin(), nodes_.end(), [&](const Node& n) {
    return n.drawn && moved_by(*n.drawn, n.global, n.reach) > config_.graph.redraw_tolerance;
  });
}

void GraphMapper::start_redraw() {
  Redraw redraw;
  std::vector<ScanToDraw> scans;
  for (size_t n = 0; n < nodes_.size(); ++n) {
    const Node& node = nodes_[n];
    if (!node.drawn) continue;
    scans.push_back({node.global, node.sensor, node.points});
    redraw.poses.emplace_back(static_cast<int>(n), node.global);
  }
  redraw.at_node = static_cast<int>(nodes_.size()) - 1;
  redraw.apply_at =
      redraw.at_node + std::max(1, static_cast<int>(std::ceil(static_cast<double>(scans.size()) /
                                                              config_.graph.redraw_rate)));
  redraw.map = std::async(std::launch::async, [scans = std::move(scans), base = base_] {
    ScanMap map = *base;
    draw_scans(map, scans);
    return map;
  });
  redrawing_ = std::move(redraw);
}

void GraphMapper::apply_redraw() {
  Redraw redraw = std::move(*redrawing_);
  redrawing_.reset();
  live_map_ = redraw.map.get();
  // The scans drawn since it started go on top, where they are now.
  for (const auto& [n, pose] : redraw.poses) nodes_[static_cast<size_t>(n)].drawn = pose;
  for (size_t n = static_cast<size_t>(redraw.at_node) + 1; n < nodes_.size(); ++n)
    if (nodes_[n].drawn) draw_live(static_cast<int>(n));
  ++graph_counts_.redraws;
}

void GraphMapper::finish() {
  if (solving_) apply_solve();
  if (loops_waiting_) {
    start_solve();
    apply_solve();
  }
  if (redrawing_) apply_redraw();
  if (live_map_ && live_map_moved()) {
    start_redraw();
    apply_redraw();
  }
}

std::vector<Pose2> GraphMapper::scan_poses() const {
  std::vector<Pose2> out;
  out.reserve(nodes_.size());
  for (const auto& n : nodes_) out.push_back(n.global);
  return out;
}

SubmapWalls::Scans GraphMapper::scans_of(size_t s) const {
  return [this, s] {
    std::vector<ScanToDraw> scans;
    for (int id : submaps_[s].scan_ids) {
      const Node& n = nodes_[static_cast<size_t>(id)];
      scans.push_back({n.local, n.sensor, n.points});
    }
    return scans;
  };
}

MapConfig GraphMapper::submap_config() const {
  return submap_drawing(config_.map);
}

ScanMap GraphMapper::draw(const std::vector<int>& ids, bool global, const MapConfig& how) const {
  ScanMap map(how);
  for (int id : ids) {
    const Node& n = nodes_[static_cast<size_t>(id)];
    draw_scan(map, global ? n.global : n.local, n.sensor, *n.points);
  }
  return map;
}

void GraphMapper::draw_live(int id) {
  if (!live_map_) return;
  Node& n = nodes_[static_cast<size_t>(id)];
  draw_scan(*live_map_, n.global, n.sensor, *n.points);
  n.drawn = n.global;
}

const ScanMap& GraphMapper::map() const {
  return live_map_ ? *live_map_ : front_.map();
}

ScanMap GraphMapper::render() const {
  ScanMap map = *base_;
  for (const auto& n : nodes_)
    if (n.inserted) draw_scan(map, n.global, n.sensor, *n.points);
  return map;
}

SavedGraph GraphMapper::saved_graph() const {
  SavedGraph g;
  g.map_from_odom = local_to_global() * front_.map_from_odom();
  g.path = path_;
  g.path_at_last_loop = path_at_last_loop_;
  for (const auto& n : nodes_) {
    SavedGraph::Node s{n.local, n.global, n.sensor, n.inserted, {}};
    if (n.inserted) s.points = *n.points;  // the others are drawn nowhere
    g.nodes.push_back(std::move(s));
  }
  for (size_t i = 0; i < submaps_.size(); ++i) {
    const Submap& s = submaps_[i];
    const bool live = std::find(live_.begin(), live_.end(), i) != live_.end();
    g.submaps.push_back({s.origin, s.global, s.first_scan, s.path_at_start,
                         live ? path_ : s.path_at_end, s.scan_ids});
  }
  g.constraints = constraints_;
  g.window.assign(window_.begin(), window_.end());
  return g;
}

void GraphMapper::save(const std::string& dir, const Pose2& odom_from_driver) const {
  std::filesystem::create_directories(dir);
  // graph.bin holds all a resume reads (its own map_from_odom too), so a save killed between the
  // files resumes from the newer graph; map.cells is then the older save's.
  SavedGraph graph = saved_graph();
  graph.map_from_odom = graph.map_from_odom * odom_from_driver;
  save_graph(dir + "/graph.bin", graph);
  if (live_map_)
    save_map_folder(dir, *live_map_, graph.map_from_odom);
  else
    save_map_folder(dir, render(), graph.map_from_odom);
}

Pose2 GraphMapper::local_to_global() const {
  return live_.empty() ? Pose2() : submaps_[live_.front()].local_to_global();
}

}  // namespace slamnav::mapper
