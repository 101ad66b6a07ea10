#include "graph_mapper.hpp"

#include <algorithm>
#include <cmath>

#include <spdlog/spdlog.h>

namespace slamnav::mapper {
namespace {

int submap_id(size_t index) { return -1 - static_cast<int>(index); }

std::vector<Eigen::Vector2d> every_nth(const std::vector<Eigen::Vector2d>& points, int keep) {
  std::vector<Eigen::Vector2d> some;
  const size_t stride = std::max<size_t>(1, points.size() / static_cast<size_t>(keep));
  for (size_t i = 0; i < points.size(); i += stride) some.push_back(points[i]);
  return some;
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

}  // namespace

GraphMapper::GraphMapper(const MapperConfig& config)
    : config_(config), front_(config), refiner_(make_matcher(config.match)) {}

void GraphMapper::on_odometry(int64_t utime, const Pose2& odometry_pose) {
  front_.on_odometry(utime, odometry_pose);
}

void GraphMapper::start_submap(const Pose2& local, const Pose2& global) {
  Submap s;
  s.origin = local;
  s.global = global;
  submaps_.push_back(std::move(s));
  ++graph_counts_.submaps;
}

ScanUpdate GraphMapper::on_scan(const LaserScan& scan) {
  ScanUpdate update = front_.on_scan(scan);
  const int id = static_cast<int>(nodes_.size());
  Node node;
  node.local = update.pose;
  node.points = front_.scan_points(scan);
  node.sensor = scan.sensor_pose.translation();
  node.inserted = update.map_updated;
  if (submaps_.empty()) start_submap(node.local, node.local);
  const Pose2 to_global = submaps_[matching_].local_to_global();
  node.global = to_global * node.local;
  if (!nodes_.empty()) path_ += (node.local.translation() - nodes_.back().local.translation()).norm();
  if (node.inserted) {
    ++submaps_[matching_].scans;
    if (!growing_index_ && submaps_[matching_].scans >= (config_.graph.submap_scans + 1) / 2) {
      growing_.emplace(config_.map);
      growing_index_ = submaps_.size();
      start_submap(node.local, node.global);
    }
    if (growing_) {
      std::vector<Eigen::Vector2d> world;
      transform_points(node.local, node.points, world);
      growing_->integrate(node.local.transform(node.sensor), world, true);
      ++submaps_[*growing_index_].scans;
    }
  }
  nodes_.push_back(std::move(node));
  add_node_constraints(id, update);
  if (submaps_[matching_].scans >= config_.graph.submap_scans && growing_) finish_matching_submap();
  if (id % config_.graph.loop_every == 0) search_loops(id);
  ++nodes_since_optimise_;
  if (loops_waiting_ && nodes_since_optimise_ >= config_.graph.optimise_every) optimise();
  update.pose = nodes_.back().global;
  update.prior = to_global * update.prior;
  return update;
}

GraphConstraint GraphMapper::constraint(int submap, int node, const Pose2& node_in_submap,
                                        double sigma_xy, double sigma_theta, bool robust) const {
  GraphConstraint c;
  c.from = submap;
  c.to = node;
  c.measurement = node_in_submap;
  c.information = Eigen::Vector3d(1.0 / (sigma_xy * sigma_xy), 1.0 / (sigma_xy * sigma_xy),
                                  1.0 / (sigma_theta * sigma_theta))
                      .asDiagonal();
  c.robust = robust;
  return c;
}

void GraphMapper::add_node_constraints(int id, const ScanUpdate& update) {
  const auto& g = config_.graph;
  const Node& node = nodes_[static_cast<size_t>(id)];
  const double sxy = update.matched ? g.match_sigma_xy : g.poor_sigma_xy;
  const double sth = update.matched ? g.match_sigma_theta : g.poor_sigma_theta;
  std::vector<size_t> into = {matching_};
  if (node.inserted && growing_index_ && *growing_index_ != matching_)
    into.push_back(*growing_index_);
  for (size_t s : into) {
    const Pose2 in_submap = between(submaps_[s].origin, node.local);
    constraints_.push_back(constraint(submap_id(s), id, in_submap, sxy, sth, false));
  }
}

void GraphMapper::finish_matching_submap() {
  Submap& done = submaps_[matching_];
  done.map = front_.swap_map(std::move(*growing_));
  done.map->refresh_normals();
  done.grid = std::make_unique<SubmapSearchGrid>(*done.map, config_.graph.loop_levels,
                                                 config_.graph.loop_score_sigma);
  done.centre = centre_of(*done.map);
  done.path_at_end = path_;
  growing_.reset();
  matching_ = *growing_index_;
  growing_index_.reset();
}

LoopSearchWindow GraphMapper::window_for(const Submap& submap) const {
  const auto& g = config_.graph;
  const double driven = std::min(path_ - submap.path_at_end, path_ - path_at_last_loop_);
  return {std::min(g.loop_window_xy + g.loop_window_xy_per_m * driven, g.loop_window_xy_max),
          std::min(g.loop_window_theta + g.loop_window_theta_per_m * driven,
                   g.loop_window_theta_max)};
}

void GraphMapper::search_loops(int id) {
  const Node& node = nodes_[static_cast<size_t>(id)];
  if (static_cast<int>(node.points.size()) < config_.match.min_points) return;
  // Nearest submaps first; one loop per scan is enough to tie it in.
  std::vector<std::pair<double, size_t>> near;
  for (size_t s = 0; s < submaps_.size(); ++s) {
    if (!submaps_[s].grid) continue;
    const Eigen::Vector2d centre = submaps_[s].local_to_global().transform(submaps_[s].centre);
    const double d = (centre - node.global.translation()).norm();
    if (d <= config_.graph.loop_search_radius + window_for(submaps_[s]).xy) near.push_back({d, s});
  }
  std::sort(near.begin(), near.end());
  for (const auto& [d, s] : near) {
    if (try_loop(id, s)) break;
  }
}

bool GraphMapper::try_loop(int id, size_t s) {
  const auto& g = config_.graph;
  Node& node = nodes_[static_cast<size_t>(id)];
  Submap& submap = submaps_[s];
  ++graph_counts_.loop_searches;
  // The scan's pose in the submap's drawing (local) frame, from the current global estimate.
  const Pose2 guess = submap.local_to_global().inverse() * node.global;
  const auto found = submap.grid->search(every_nth(node.points, g.loop_points), guess,
                                         window_for(submap), g.loop_min_score);
  if (!found.found) return false;
  const MatchResult refined = refiner_->match(*submap.map, node.points, found.pose);
  const MatchQuality fit = evaluate_match(*submap.map, node.points, refined.pose,
                                          config_.match.inlier_distance);
  const double moved = (refined.pose.translation() - found.pose.translation()).norm();
  if (fit.covered < config_.match.min_points || fit.quality < config_.match.min_quality ||
      fit.overlap < g.loop_min_overlap || moved > g.loop_max_refinement)
    return false;
  constraints_.push_back(constraint(submap_id(s), id, between(submap.origin, refined.pose),
                                    g.loop_sigma_xy, g.loop_sigma_theta, true));
  ++graph_counts_.loops_found;
  loops_waiting_ = true;
  path_at_last_loop_ = path_;
  spdlog::debug("loop: scan {} in submap {} (score {:.2f}, overlap {:.2f})", id, s, found.score,
                fit.overlap);
  return true;
}

void GraphMapper::optimise() {
  std::map<int, Pose2> poses;
  for (size_t s = 0; s < submaps_.size(); ++s) poses[submap_id(s)] = submaps_[s].global;
  for (size_t n = 0; n < nodes_.size(); ++n) poses[static_cast<int>(n)] = nodes_[n].global;
  PoseGraphOptions options;
  options.huber_scale = config_.graph.huber_scale;
  const auto solution = optimise_pose_graph(poses, constraints_, submap_id(0), options);
  // Dropped loops stay out of later solves too.
  std::vector<bool> drop(constraints_.size(), false);
  for (size_t i : solution.rejected) drop[i] = true;
  std::vector<GraphConstraint> kept;
  for (size_t i = 0; i < constraints_.size(); ++i)
    if (!drop[i]) kept.push_back(constraints_[i]);
  constraints_ = std::move(kept);
  graph_counts_.loops_dropped += static_cast<long>(solution.rejected.size());
  for (size_t s = 0; s < submaps_.size(); ++s) submaps_[s].global = poses.at(submap_id(s));
  for (size_t n = 0; n < nodes_.size(); ++n) nodes_[n].global = poses.at(static_cast<int>(n));
  ++graph_counts_.optimisations;
  loops_waiting_ = false;
  nodes_since_optimise_ = 0;
}

void GraphMapper::finish() {
  if (loops_waiting_) optimise();
}

std::vector<Pose2> GraphMapper::scan_poses() const {
  std::vector<Pose2> out;
  out.reserve(nodes_.size());
  for (const auto& n : nodes_) out.push_back(n.global);
  return out;
}

ScanMap GraphMapper::render() const {
  ScanMap map(config_.map);
  std::vector<Eigen::Vector2d> world;
  for (const auto& n : nodes_) {
    if (!n.inserted) continue;
    transform_points(n.global, n.points, world);
    map.integrate(n.global.transform(n.sensor), world, true);
  }
  return map;
}

void GraphMapper::save(const std::string& dir) const {
  const Pose2 to_global = submaps_.empty() ? Pose2() : submaps_[matching_].local_to_global();
  save_map_folder(dir, render(), to_global * front_.map_from_odom());
}

}  // namespace slamnav::mapper
