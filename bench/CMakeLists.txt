# Benchmark programs are named bench_<area>; scripts/bench runs them and collects their figures.
add_library(slamnav_bench_support bench_support.cpp)
slamnav_set_warnings(slamnav_bench_support)
target_include_directories(slamnav_bench_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(slamnav_bench_support PUBLIC slamnav::common benchmark::benchmark)

function(slamnav_add_bench target)
  slamnav_add_executable(${target} ${ARGN})
  target_link_libraries(${target} PRIVATE slamnav_bench_support)
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endfunction()

slamnav_add_bench(bench_common bench_common.cpp)
slamnav_add_bench(bench_lidar bench_lidar.cpp)
target_link_libraries(bench_lidar PRIVATE slamnav_lidar)
