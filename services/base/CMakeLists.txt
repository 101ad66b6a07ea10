add_library(slamnav_base
  calibration.cpp
  motion_limiter.cpp
  odometry.cpp
  odrive_ascii.cpp
  odrive_client.cpp
  odrive_base.cpp)
slamnav_set_warnings(slamnav_base)
target_include_directories(slamnav_base PUBLIC ${PROJECT_SOURCE_DIR}/services)
# A driver library (the ODrive client speaks over slamnav::node's serial port).
target_link_libraries(slamnav_base PUBLIC slamnav::node)


slamnav_add_executable(slamnav-base main.cpp)
target_link_libraries(slamnav-base PRIVATE slamnav_base)

slamnav_add_executable(slamnav-base-calibrate calibrate_main.cpp)
target_link_libraries(slamnav-base-calibrate PRIVATE slamnav_base)
