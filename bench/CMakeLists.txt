# Benchmark programs are named bench_<area>; scripts/bench runs them and collects their figures.
add_library(slamnav_bench_support bench_support.cpp)
slamnav_set_warnings(slamnav_bench_support)
target_include_directories(slamnav_bench_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(slamnav_bench_support PUBLIC slamnav::node benchmark::benchmark)

function(slamnav_add_bench target)
  slamnav_add_executable(${target} ${ARGN})
  target_link_libraries(${target} PRIVATE slamnav_bench_support)
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endfunction()

slamnav_add_bench(bench_common bench_common.cpp)
slamnav_add_bench(bench_lidar bench_lidar.cpp)
target_link_libraries(bench_lidar PRIVATE slamnav_lidar)
slamnav_add_bench(bench_base bench_base.cpp)
target_include_directories(bench_base PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(bench_base PRIVATE slamnav_emulators)
target_compile_definitions(bench_base PRIVATE SLAMNAV_BASE_BIN="$<TARGET_FILE:slamnav-base>")
add_dependencies(bench_base slamnav-base)
slamnav_add_bench(bench_eval bench_eval.cpp)
target_include_directories(bench_eval PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(bench_eval PRIVATE slamnav_offline_methods slamnav_sim)
target_compile_definitions(bench_eval PRIVATE
  SLAMNAV_OFFLINE_BIN="$<TARGET_FILE:slamnav-offline>"
  SLAMNAV_SIM_BIN="$<TARGET_FILE:slamnav-sim>"
  SLAMNAV_SCENARIOS="${PROJECT_SOURCE_DIR}/deploy/scenarios"
  SLAMNAV_CONFIG_DIR="${PROJECT_SOURCE_DIR}/deploy/config"
  SLAMNAV_DATASETS="${PROJECT_SOURCE_DIR}/../shared/datasets"
  SLAMNAV_DOCS="${PROJECT_SOURCE_DIR}/docs")
add_dependencies(bench_eval slamnav-offline slamnav-sim)
slamnav_add_bench(bench_mapper bench_mapper.cpp)
target_link_libraries(bench_mapper PRIVATE slamnav_mapper slamnav_sim slamnav_evaluation slamnav_offline_methods)
target_compile_definitions(bench_mapper PRIVATE SLAMNAV_DATASETS="${PROJECT_SOURCE_DIR}/../shared/datasets")
slamnav_add_bench(bench_landmarks bench_landmarks.cpp)
target_link_libraries(bench_landmarks PRIVATE slamnav_landmarks slamnav_sim)
slamnav_add_bench(bench_planner bench_planner.cpp)
target_link_libraries(bench_planner PRIVATE slamnav_planner slamnav_mapper slamnav_sim)
slamnav_add_bench(bench_controller bench_controller.cpp)
target_link_libraries(bench_controller PRIVATE slamnav_controller)
slamnav_add_bench(bench_bridge bench_bridge.cpp)
target_include_directories(bench_bridge PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(bench_bridge PRIVATE slamnav_bridge)
target_compile_definitions(bench_bridge PRIVATE SLAMNAV_BIN_DIR="$<TARGET_FILE_DIR:slamnav-bridge>"
  SLAMNAV_ROOT="${PROJECT_SOURCE_DIR}")
add_dependencies(bench_bridge slamnav-bridge slamnav-sim slamnav-mapper slamnav-planner
  slamnav-controller slamnav-lidar slamnav-base)
slamnav_add_bench(bench_odometry bench_odometry.cpp)
target_link_libraries(bench_odometry PRIVATE slamnav_odometry)
slamnav_add_bench(bench_vo bench_vo.cpp)
target_link_libraries(bench_vo PRIVATE slamnav_odometry slamnav_sim)
