#pragma once
#include "planner_config.hpp"

namespace slamnav::planner {

struct PlannerServiceConfig {
  bool explore_on_start = false;  // begin exploring with the first pose (the simulated demo)
  PlannerConfig planner;
  NavigatorConfig navigator;
  template <class V>
  void visit(V& v) {
    v("explore_on_start", explore_on_start);
    v.section("planner", planner);
    v.section("navigator", navigator);
  }
};

}  // namespace slamnav::planner
