slamnav_add_gtest(test_odometry_ekf test_odometry_ekf.cpp)
target_link_libraries(test_odometry_ekf PRIVATE slamnav_odometry slamnav_sim slamnav_base)
target_compile_definitions(test_odometry_ekf PRIVATE
  SLAMNAV_SCENARIOS="${PROJECT_SOURCE_DIR}/deploy/scenarios")

slamnav_add_gtest(test_odometry_service test_odometry_service.cpp)
target_compile_definitions(test_odometry_service PRIVATE
  SLAMNAV_BIN_DIR="$<TARGET_FILE_DIR:slamnav-odometry>"
  SLAMNAV_SIM_BIN="$<TARGET_FILE:slamnav-sim>")
add_dependencies(test_odometry_service slamnav-odometry slamnav-sim)

slamnav_add_gtest(test_visual_odometry test_visual_odometry.cpp)
target_link_libraries(test_visual_odometry PRIVATE slamnav_odometry slamnav_sim)
