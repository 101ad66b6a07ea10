slamnav_add_gtest(test_evaluation
  test_readers.cpp
  test_metrics.cpp
  test_map_accuracy.cpp)
target_link_libraries(test_evaluation PRIVATE slamnav_evaluation)
target_compile_definitions(test_evaluation PRIVATE SLAMNAV_DATASETS="${PROJECT_SOURCE_DIR}/../shared/datasets")

slamnav_add_gtest(test_evaluation_tools test_evaluation_tools.cpp)
target_link_libraries(test_evaluation_tools PRIVATE slamnav_evaluation)
target_compile_definitions(test_evaluation_tools PRIVATE
  SLAMNAV_BIN_DIR="$<TARGET_FILE_DIR:slamnav-offline>"
  SLAMNAV_DATASETS="${PROJECT_SOURCE_DIR}/../shared/datasets")
add_dependencies(test_evaluation_tools slamnav-offline slamnav-eval slamnav-log)
