# Planning algorithms (no LCM): cost map, A*, A*+, RRT*, frontiers and the navigation stages.
add_library(slamnav_planner cost_map.cpp grid_planner.cpp coarse_heuristic.cpp rrt_star.cpp phi_star.cpp frontiers.cpp viewpoints.cpp navigator.cpp)
slamnav_set_warnings(slamnav_planner)
target_include_directories(slamnav_planner PUBLIC ${PROJECT_SOURCE_DIR}/services)
target_link_libraries(slamnav_planner PUBLIC slamnav::core slamnav::map_io)

slamnav_add_executable(slamnav-planner main.cpp)
target_link_libraries(slamnav-planner PRIVATE slamnav_planner)

slamnav_add_executable(slamnav-nav nav_main.cpp)
target_link_libraries(slamnav-nav PRIVATE slamnav_planner)
