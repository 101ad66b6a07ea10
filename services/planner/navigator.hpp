#pragma once
// The navigation stage machine (thesis 2.1.2, 3.7.3, 4.3), owned by the planner service:
// exploring (frontiers, or a goal outside the known map) -> returning to the start -> done; driving
// to goals; following a fixed waypoint list. Each check (every replan_period of pose time) looks
// only at the first check_distance metres of the current path and replans when that part is
// blocked; a new path replaces the old one without a stop.
#include <optional>
#include <string>
#include <vector>

#include "grid_planner.hpp"
#include "planner_config.hpp"
#include "slamnav/common/pose2.hpp"
#include "viewpoints.hpp"

namespace slamnav::planner {

// In the order of navigation_status_t's STAGE_* values.
enum class Stage {
  kIdle,
  kExploring,
  kReturning,
  kDriving,
  kFollowing,
  kDone,
  kFailed,
  kWallFollowing
};
const char* to_string(Stage s);

struct NavigationStatus {
  Stage stage = Stage::kIdle;
  std::string detail;
  int paths_planned = 0;
  int replans = 0;
  int goals_reached = 0;
  int goals_failed = 0;
  double distance_travelled = 0.0;  // m
  double planning_delay = 0.0;      // s without a path while a stage wanted one
  double elapsed = 0.0;             // s since the command
};

struct PlannedPath {
  std::vector<Eigen::Vector2d> points;  // empty: stop
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();
  bool found = false;
  bool cleared = false;        // a stop, not a failed plan: the robot is to hold with no path
  double planning_time = 0.0;  // s of CPU
  double length = 0.0;
};

class Navigator {
 public:
  Navigator(const PlannerConfig& planner, const NavigatorConfig& config);

  void on_map(const OccupancyMap& pathing);
  // Returns a path to publish when the plan changed.
  std::optional<PlannedPath> on_pose(int64_t utime, const Pose2& pose);

  // `strategy`: a name of exploration_strategies(); empty keeps NavigatorConfig::exploration;
  // another name throws std::invalid_argument (the task in hand stays).
  void explore(int64_t utime, const std::string& strategy = "");
  // Throw std::invalid_argument for a goal or waypoint that is not finite (the task in hand
  // goes on).
  void go_to(int64_t utime, const Eigen::Vector2d& goal);
  void follow(int64_t utime, const std::vector<Eigen::Vector2d>& waypoints);
  void stop(int64_t utime);
  // The controller follows a wall (it steers from the scans): no path, and the stage ends
  // when the controller reports the lap's end with wall_following_ended.
  void follow_wall(int64_t utime, const std::string& how);
  void wall_following_ended(bool lap_closed, const std::string& why);

  const NavigationStatus& status() const { return status_; }
  const PlanningGrid& grid() const { return grid_; }

 private:
  std::optional<PlannedPath> check(int64_t utime);
  std::optional<PlannedPath> check_exploring(int64_t utime, bool at_goal, bool no_progress);
  std::optional<PlannedPath> check_returning(bool at_goal, bool no_progress);
  std::optional<PlannedPath> check_driving(bool at_goal, bool no_progress);
  std::optional<PlannedPath> plan_to(const Eigen::Vector2d& goal);
  std::optional<PlannedPath> next_exploration_goal();
  std::optional<PlannedPath> exploration_target_found(std::optional<PlannedPath> planned);
  // No exploration target is reachable: head back to the start, still looking, until none has
  // been for closed_after; then the area is closed (returning).
  std::optional<PlannedPath> no_exploration_target(const std::string& why);
  std::optional<PlannedPath> head_back_still_looking(const std::string& why);
  Eigen::Vector2d home() const;  // where exploring began, or here before it began
  std::optional<PlannedPath> better_viewpoint(int64_t utime);
  std::optional<PlannedPath> plan_to_viewpoint(const Viewpoint& v, int64_t utime);
  int excluded_radius_cells() const;
  bool still_a_target(const Cell& goal) const;
  bool path_ahead_blocked() const;
  bool stuck(int64_t utime);
  void begin(Stage stage, int64_t utime, const std::string& why);
  void set(Stage stage, const std::string& why);

  PlannerConfig planner_config_;
  NavigatorConfig config_;
  PlanningGrid grid_;
  std::unique_ptr<Planner> planner_;
  NavigationStatus status_;
  std::optional<Pose2> pose_;
  int64_t pose_utime_ = 0, command_utime_ = 0;
  std::optional<int64_t> last_check_;  // none: check at the next pose
  std::vector<Eigen::Vector2d> path_;
  std::optional<Eigen::Vector2d> goal_;
  std::optional<Eigen::Vector2d>
      start_;  // where exploring began (the first pose after the command)
  std::vector<Eigen::Vector2d> waypoints_;
  size_t next_waypoint_ = 0;
  int failures_ = 0;
  bool new_command_ = false;
  // No progress: where the robot last moved stuck_distance from, and when.
  Eigen::Vector2d progress_point_ = Eigen::Vector2d::Zero();
  int64_t progress_utime_ = 0;
  // Exploration goals the robot could not reach, and viewpoints it reached: none is chosen
  // within given_up_radius of them again.
  std::vector<Cell> excluded_goals_;
  std::optional<Cell> viewpoint_;                     // the "gain" strategy's current goal
  Exploration exploration_ = Exploration::kFrontier;  // config_.exploration, set by explore()
  std::optional<int64_t> no_target_since_;  // pose time since when no target was reachable
  std::optional<int64_t> last_choice_utime_;
};

}  // namespace slamnav::planner
