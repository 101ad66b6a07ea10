#include "navigator.hpp"

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <stdexcept>

#include "frontiers.hpp"
#include "slamnav/common/process_stats.hpp"
#include "slamnav/common/time_units.hpp"
#include "viewpoints.hpp"

namespace slamnav::planner {

const char* to_string(Stage s) {
  switch (s) {
    case Stage::kIdle:
      return "idle";
    case Stage::kExploring:
      return "exploring";
    case Stage::kReturning:
      return "returning";
    case Stage::kDriving:
      return "driving";
    case Stage::kFollowing:
      return "following";
    case Stage::kDone:
      return "done";
    case Stage::kFailed:
      return "failed";
    case Stage::kWallFollowing:
      return "wall_following";
  }
  return "?";
}

namespace {

PlannedPath cleared_path() {
  PlannedPath p;
  p.cleared = true;
  return p;
}

}  // namespace

Navigator::Navigator(const PlannerConfig& planner, const NavigatorConfig& config)
    : planner_config_(planner),
      config_(config),
      grid_(planner),
      planner_(make_planner(planner.planner, planner)) {}

void Navigator::on_map(const OccupancyMap& pathing) {
  grid_.set_map(pathing);
}

void Navigator::begin(Stage stage, int64_t utime, const std::string& why) {
  status_ = NavigationStatus{};
  command_utime_ = utime;
  path_.clear();
  goal_.reset();
  failures_ = 0;
  no_target_since_.reset();
  new_command_ = true;
  last_check_.reset();
  set(stage, why);
}

void Navigator::set(Stage stage, const std::string& why) {
  status_.stage = stage;
  status_.detail = why;
}

const std::map<std::string, ExplorationStrategy>& exploration_strategies() {
  static const std::map<std::string, ExplorationStrategy> strategies = {
      {"frontier", {Exploration::kFrontier, "nearest frontier first"}},
      {"gain",
       {Exploration::kGain, "the viewpoint revealing the most unknown, discounted by its path"}},
      {"outside", {Exploration::kOutside, "a goal outside the known map"}},
  };
  return strategies;
}

std::vector<std::string> exploration_strategy_names() {
  return config::names_of(exploration_strategies());
}

void Navigator::explore(int64_t utime, const std::string& strategy) {
  if (!strategy.empty()) {
    if (!exploration_strategies().count(strategy)) {
      throw std::invalid_argument(fmt::format("unknown exploration strategy '{}' ({})", strategy,
                                              config::join(exploration_strategy_names())));
    }
    config_.exploration = strategy;
  }
  const ExplorationStrategy& chosen = exploration_strategies().at(config_.exploration);
  exploration_ = chosen.kind;
  begin(Stage::kExploring, utime, "exploring: " + chosen.description);
  start_.reset();
  excluded_goals_.clear();
  viewpoint_.reset();
}
namespace {
void require_finite(const std::vector<Eigen::Vector2d>& points, const char* what) {
  for (const auto& p : points) {
    if (!p.allFinite())
      throw std::invalid_argument(fmt::format("{} ({}, {}) is not finite", what, p.x(), p.y()));
  }
}
}  // namespace

void Navigator::go_to(int64_t utime, const Eigen::Vector2d& goal) {
  require_finite({goal}, "goal");
  begin(Stage::kDriving, utime, "driving to the goal");
  waypoints_ = {goal};
  next_waypoint_ = 0;
}
void Navigator::follow(int64_t utime, const std::vector<Eigen::Vector2d>& waypoints) {
  require_finite(waypoints, "waypoint");
  begin(Stage::kFollowing, utime, "following " + std::to_string(waypoints.size()) + " waypoints");
  waypoints_ = waypoints;
  next_waypoint_ = 0;
}
void Navigator::stop(int64_t utime) {
  begin(Stage::kIdle, utime, "stopped by command");
}

void Navigator::follow_wall(int64_t utime, const std::string& how) {
  begin(Stage::kWallFollowing, utime, "the controller follows the wall: " + how);
}

void Navigator::wall_following_ended(bool lap_closed, const std::string& why) {
  if (status_.stage != Stage::kWallFollowing) return;
  if (lap_closed) ++status_.goals_reached;
  set(lap_closed ? Stage::kDone : Stage::kFailed, why);
}

std::optional<PlannedPath> Navigator::on_pose(int64_t utime, const Pose2& pose) {
  if (pose_) {
    status_.distance_travelled += (pose.translation() - pose_->translation()).norm();
    const double dt = to_seconds(utime - pose_utime_);
    const bool active = status_.stage == Stage::kExploring || status_.stage == Stage::kReturning ||
                        status_.stage == Stage::kDriving || status_.stage == Stage::kFollowing;
    if (active && path_.empty() && dt > 0.0 && dt < 1.0) status_.planning_delay += dt;
  }
  pose_ = pose;
  pose_utime_ = utime;
  if (status_.stage == Stage::kExploring && !start_) start_ = pose.translation();
  status_.elapsed = to_seconds(utime - command_utime_);
  // Without a map there is nothing to check: the command stays new, so the first pose after
  // the first map plans at once instead of a replan_period later.
  if (!grid_.has_map()) return std::nullopt;
  if (!new_command_ && last_check_ && utime - *last_check_ < to_microseconds(config_.replan_period))
    return std::nullopt;
  last_check_ = utime;
  const bool was_new = new_command_;
  new_command_ = false;
  auto out = check(utime);
  const bool holds = status_.stage == Stage::kIdle || status_.stage == Stage::kWallFollowing;
  if (!out && was_new && holds) return cleared_path();  // stop: clear the path
  return out;
}

std::optional<PlannedPath> Navigator::check(int64_t utime) {
  if (!grid_.has_map() || !pose_) return std::nullopt;
  const Eigen::Vector2d here = pose_->translation();
  const bool at_goal = goal_ && (here - *goal_).norm() <= config_.goal_tolerance;
  const bool no_progress = stuck(utime);
  switch (status_.stage) {
    case Stage::kExploring:
      return check_exploring(utime, at_goal, no_progress);
    case Stage::kReturning:
      return check_returning(at_goal, no_progress);
    case Stage::kDriving:
    case Stage::kFollowing:
      return check_driving(at_goal, no_progress);
    default:
      return std::nullopt;
  }
}

std::optional<PlannedPath> Navigator::check_exploring(int64_t utime, bool at_goal,
                                                      bool no_progress) {
  // Heading back to the start while no target is reachable: look again at every check (the
  // start is no frontier to give up).
  const bool heading_back = no_target_since_.has_value();
  if (goal_ && no_progress && !heading_back) {  // give this frontier up, take the next
    excluded_goals_.push_back(grid_.map().geometry().world_to_cell(*goal_));
    status_.detail = "gave up a frontier the robot could not reach";
    return next_exploration_goal();
  }
  // A reached viewpoint is not chosen again, even if part of what it was to see stayed
  // unknown (cells between the LIDAR's rays far away).
  if (at_goal && viewpoint_) excluded_goals_.push_back(*viewpoint_);
  // The target got seen (no longer a frontier, or no longer outside the grown map), or
  // reached, or the way there is blocked: the next one.
  const bool target_gone = goal_ && !still_a_target(grid_.map().geometry().world_to_cell(*goal_));
  const bool blocked = goal_ && !heading_back && !at_goal && !target_gone && path_ahead_blocked();
  if (!goal_ || heading_back || at_goal || target_gone || blocked) {
    if (blocked) ++status_.replans;
    return next_exploration_goal();
  }
  return better_viewpoint(utime);
}

std::optional<PlannedPath> Navigator::check_returning(bool at_goal, bool no_progress) {
  if (no_progress && !at_goal) {
    ++status_.replans;
    return plan_to(*goal_);
  }
  if (at_goal) {
    set(Stage::kDone, "exploration complete and back at the start");
    path_.clear();
    goal_.reset();
    return cleared_path();
  }
  if (path_ahead_blocked()) {
    ++status_.replans;
    return plan_to(*goal_);
  }
  return std::nullopt;
}

// Driving to a goal, or along waypoints: each reached or given up in turn.
std::optional<PlannedPath> Navigator::check_driving(bool at_goal, bool no_progress) {
  if (no_progress && !at_goal) {  // reported, not retried forever
    ++status_.goals_failed;
    ++next_waypoint_;
    goal_.reset();
    if (next_waypoint_ >= waypoints_.size()) {
      set(Stage::kFailed, "stuck short of the goal");
      path_.clear();
      return cleared_path();
    }
    return plan_to(waypoints_[next_waypoint_]);
  }
  if (at_goal || !goal_) {
    if (goal_) {
      ++status_.goals_reached;
      ++next_waypoint_;
    }
    if (next_waypoint_ >= waypoints_.size()) {
      set(Stage::kIdle, goal_ ? "goal reached" : "nothing to do");
      goal_.reset();
      path_.clear();
      return cleared_path();
    }
    return plan_to(waypoints_[next_waypoint_]);
  }
  if (path_ahead_blocked()) {
    ++status_.replans;
    return plan_to(*goal_);
  }
  return std::nullopt;
}

bool Navigator::still_a_target(const Cell& goal) const {
  if (exploration_ == Exploration::kFrontier) return is_frontier(grid_.map(), goal);
  if (exploration_ == Exploration::kGain)
    return visible_unknown_area(grid_.map(), goal, config_.viewpoints) >=
           config_.viewpoints.min_gain;
  const GridGeometry& g = grid_.map().geometry();
  const bool on_edge =
      goal.col <= 0 || goal.row <= 0 || goal.col >= g.width() - 1 || goal.row >= g.height() - 1;
  return on_edge && grid_.passable(goal);
}

int Navigator::excluded_radius_cells() const {
  return static_cast<int>(
      std::lround(config_.given_up_radius / grid_.map().geometry().resolution()));
}

// Every reselect_period: a viewpoint scoring (1 + hysteresis) times the current goal's score
// replaces it (the map grew, and the goal is worth less than when it was chosen).
std::optional<PlannedPath> Navigator::better_viewpoint(int64_t utime) {
  if (exploration_ != Exploration::kGain || !viewpoint_ ||
      (last_choice_utime_ &&
       utime - *last_choice_utime_ < to_microseconds(config_.viewpoints.reselect_period)))
    return std::nullopt;
  last_choice_utime_ = utime;
  const Cell robot = grid_.map().geometry().world_to_cell(pose_->translation());
  const auto choice = choose_viewpoint(grid_, robot, config_.viewpoints, excluded_goals_,
                                       excluded_radius_cells(), viewpoint_);
  if (!choice.best || choice.best->cell == *viewpoint_) return std::nullopt;
  if (choice.current &&
      choice.best->score <= (1.0 + config_.viewpoints.hysteresis) * choice.current->score)
    return std::nullopt;
  return plan_to_viewpoint(*choice.best, utime);
}

std::optional<PlannedPath> Navigator::plan_to_viewpoint(const Viewpoint& v, int64_t utime) {
  const Eigen::Vector2d at = grid_.map().geometry().cell_center(v.cell);
  spdlog::debug("viewpoint ({:.2f}, {:.2f}): {:.1f} m² of unknown {:.1f} m away, score {:.3f}",
                at.x(), at.y(), v.gain, v.path, v.score);
  auto planned = plan_to(at);
  if (!planned || !planned->found) return planned;
  viewpoint_ = v.cell;
  last_choice_utime_ = utime;
  return planned;
}

std::optional<PlannedPath> Navigator::next_exploration_goal() {
  const Cell robot = grid_.map().geometry().world_to_cell(pose_->translation());
  if (exploration_ == Exploration::kGain) {
    viewpoint_.reset();
    // A viewpoint the planner finds no path to is excluded and the next one tried.
    for (int attempt = 0; attempt < config_.max_failures; ++attempt) {
      const auto choice = choose_viewpoint(grid_, robot, config_.viewpoints, excluded_goals_,
                                           excluded_radius_cells());
      if (!choice.best) break;
      auto planned = plan_to_viewpoint(*choice.best, pose_utime_);
      if (planned && planned->found) return exploration_target_found(std::move(planned));
      excluded_goals_.push_back(choice.best->cell);
    }
    return no_exploration_target("no viewpoint reveals enough");
  }
  if (exploration_ == Exploration::kOutside) {
    if (const auto out = nearest_way_out(grid_, robot, excluded_goals_, excluded_radius_cells())) {
      auto planned = plan_to(grid_.map().geometry().cell_center(*out));
      if (planned && planned->found) return exploration_target_found(std::move(planned));
    }
    return no_exploration_target("no way out of the known map");
  }
  const double cell_area =
      grid_.map().geometry().resolution() * grid_.map().geometry().resolution();
  const auto frontier =
      nearest_frontier(grid_, robot, static_cast<int>(config_.frontier_min_size),
                       static_cast<int>(std::ceil(config_.frontier_min_unknown_area / cell_area)),
                       excluded_goals_, excluded_radius_cells());
  if (frontier) {
    auto planned = plan_to(grid_.map().geometry().cell_center(*frontier));
    if (planned && planned->found) return exploration_target_found(std::move(planned));
  }
  return no_exploration_target("no frontier left");
}

std::optional<PlannedPath> Navigator::exploration_target_found(std::optional<PlannedPath> planned) {
  no_target_since_.reset();
  return planned;
}

std::optional<PlannedPath> Navigator::no_exploration_target(const std::string& why) {
  if (!no_target_since_) no_target_since_ = pose_utime_;
  if (to_seconds(pose_utime_ - *no_target_since_) < config_.closed_after)
    return head_back_still_looking(why);
  no_target_since_.reset();
  set(Stage::kReturning, why + ": returning to the start");
  return plan_to(home());
}

Eigen::Vector2d Navigator::home() const {
  return start_.value_or(pose_->translation());
}

// The drive back to the start is owed once the area is closed, so it starts at once; the looking
// goes on meanwhile, and a target that appears (the person walked on) is explored. Standing
// still for the hold cost closed_after on every exploration.
std::optional<PlannedPath> Navigator::head_back_still_looking(const std::string& why) {
  status_.detail = why + " reachable now: heading back to the start, still looking";
  viewpoint_.reset();
  if ((pose_->translation() - home()).norm() <= config_.goal_tolerance) {  // there: stand
    goal_.reset();
    failures_ = 0;
    if (path_.empty()) return std::nullopt;
    path_.clear();
    return cleared_path();
  }
  const bool on_the_way = goal_ && *goal_ == home() && !path_.empty();
  if (on_the_way) {
    if (!path_ahead_blocked()) return std::nullopt;
    ++status_.replans;
  }
  auto planned = plan_to(home());
  failures_ = 0;  // a way home blocked now is no failure yet: it is planned again
  return planned;
}

// True once per stall: the robot has not moved stuck_distance in stuck_after while it had a goal.
bool Navigator::stuck(int64_t utime) {
  if (!goal_ || (pose_->translation() - progress_point_).norm() >= config_.stuck_distance) {
    progress_point_ = pose_->translation();
    progress_utime_ = utime;
    return false;
  }
  if (to_seconds(utime - progress_utime_) < config_.stuck_after) return false;
  progress_utime_ = utime;
  return true;
}

std::optional<PlannedPath> Navigator::plan_to(const Eigen::Vector2d& goal) {
  const int64_t t0 = monotonic_us();
  const PlanResult r = planner_->plan(grid_, pose_->translation(), goal);
  PlannedPath out;
  out.goal = goal;
  out.planning_time = to_seconds(monotonic_us() - t0);
  ++status_.paths_planned;
  goal_ = goal;
  if (!r.found) {
    path_.clear();
    if (++failures_ >= config_.max_failures) {
      ++status_.goals_failed;
      if (status_.stage == Stage::kDriving || status_.stage == Stage::kFollowing) {
        ++next_waypoint_;  // reported, not retried forever
        failures_ = 0;
        goal_.reset();
        set(next_waypoint_ >= waypoints_.size() ? Stage::kFailed : status_.stage,
            "unreachable goal: " + r.reason);
      } else if (status_.stage == Stage::kReturning) {
        set(Stage::kFailed, "cannot return to the start: " + r.reason);
      }
    }
    return out;
  }
  failures_ = 0;
  path_ = r.path;
  out.found = true;
  out.points = r.path;
  out.length = r.length;
  return out;
}

// Only the check_distance metres ahead of the robot count: farther blockages may clear before
// the robot gets there, and replanning for them stands the robot still. Ahead of the robot,
// not of the path's start: a path is kept while it stays clear, and walls seen on its later
// part (one planned through unknown space) must still replan it.
bool Navigator::path_ahead_blocked() const {
  if (path_.size() < 2 || !pose_) return false;
  const GridGeometry& g = grid_.map().geometry();
  const Cell robot = g.world_to_cell(pose_->translation());
  const double from = distance_along(path_, pose_->translation());
  const double to = std::min(from + config_.check_distance, path_length(path_));
  const auto clear = [&](const Cell& c) {
    return !g.contains(c) || grid_.passable(c) || grid_.near_robot(c, robot);
  };
  // The path's corners between the two distances, and the two ends.
  std::vector<Eigen::Vector2d> ahead{point_along(path_, from)};
  double at = 0.0;
  for (size_t k = 1; k < path_.size(); ++k) {
    at += (path_[k] - path_[k - 1]).norm();
    if (at > from && at < to) ahead.push_back(path_[k]);
  }
  ahead.push_back(point_along(path_, to));
  for (size_t k = 1; k < ahead.size(); ++k) {
    const bool open = walk_cells_crossed(
        g.to_cell_units(ahead[k - 1]), g.to_cell_units(ahead[k]),
        [&](const Cell& c, double) { return clear(c); },
        [&](const Cell& s1, const Cell& s2) { return clear(s1) && clear(s2); });
    if (!open) return true;
  }
  return false;
}

}  // namespace slamnav::planner
