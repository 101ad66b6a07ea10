slamnav_add_gtest(test_base
  test_odrive_ascii.cpp
  test_odometry.cpp
  test_motion_limiter.cpp
  test_calibration.cpp)
target_link_libraries(test_base PRIVATE slamnav_base)

slamnav_add_gtest(test_base_emulated test_base_emulated.cpp)
target_link_libraries(test_base_emulated PRIVATE slamnav_base slamnav_emulators)

slamnav_add_gtest(test_base_service test_base_service.cpp)
target_link_libraries(test_base_service PRIVATE slamnav_emulators)
target_compile_definitions(test_base_service PRIVATE SLAMNAV_BASE_BIN="$<TARGET_FILE:slamnav-base>")
add_dependencies(test_base_service slamnav-base)

slamnav_add_gtest(test_base_calibrate test_base_calibrate.cpp)
target_link_libraries(test_base_calibrate PRIVATE slamnav_emulators)
target_compile_definitions(test_base_calibrate PRIVATE SLAMNAV_CALIBRATE_BIN="$<TARGET_FILE:slamnav-base-calibrate>")
add_dependencies(test_base_calibrate slamnav-base-calibrate)
