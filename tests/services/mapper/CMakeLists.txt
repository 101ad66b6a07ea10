slamnav_add_gtest(test_mapper
  test_clock_check.cpp
  test_scan_matcher.cpp
  test_scan_map.cpp
  test_cell_store.cpp
  test_drawing_tally.cpp
  test_submap_walls.cpp
  test_graph_optimizer.cpp
  test_loop_search.cpp
  test_graph_mapper.cpp
  test_gmapping.cpp
  test_hector.cpp
  test_mapper.cpp)
target_link_libraries(test_mapper PRIVATE slamnav_mapper slamnav_sim slamnav_evaluation)
target_compile_definitions(test_mapper PRIVATE SLAMNAV_DATASETS="${PROJECT_SOURCE_DIR}/../shared/datasets")

slamnav_add_gtest(test_mapper_service test_mapper_service.cpp)
target_link_libraries(test_mapper_service PRIVATE slamnav::map_io slamnav_mapper)
target_compile_definitions(test_mapper_service PRIVATE SLAMNAV_BIN_DIR="$<TARGET_FILE_DIR:slamnav-mapper>")
add_dependencies(test_mapper_service slamnav-mapper slamnav-sim)

slamnav_add_gtest(test_mapper_scenarios test_mapper_scenarios.cpp)
target_link_libraries(test_mapper_scenarios PRIVATE slamnav_evaluation)
target_compile_definitions(test_mapper_scenarios PRIVATE
  SLAMNAV_BIN_DIR="$<TARGET_FILE_DIR:slamnav-mapper>"
  SLAMNAV_SCENARIOS="${PROJECT_SOURCE_DIR}/deploy/scenarios"
  SLAMNAV_DEPLOY="${PROJECT_SOURCE_DIR}/deploy")
add_dependencies(test_mapper_scenarios slamnav-sim slamnav-offline slamnav-mapper slamnav-landmarks)

slamnav_add_gtest(test_depth_layer test_depth_layer.cpp)
target_link_libraries(test_depth_layer PRIVATE slamnav_mapper slamnav_sim)
