slamnav_add_gtest(test_mapper
  test_scan_matcher.cpp
  test_scan_map.cpp
  test_mapper.cpp)
target_link_libraries(test_mapper PRIVATE slamnav_mapper slamnav_sim slamnav_evaluation)
target_compile_definitions(test_mapper PRIVATE SLAMNAV_DATASETS="${PROJECT_SOURCE_DIR}/../shared/datasets")
