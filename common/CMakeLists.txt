# Three layers, so the build keeps the algorithms free of the transport:
#  - slamnav::core: poses, grids, config, logging, odometry buffer and extrapolator, time and
#    process helpers. Every algorithm library links only this (and map_io).
#  - slamnav::map_io: occupancy maps as PNG + YAML files (map_server convention).
#  - slamnav::node: LcmNode, the service helpers (options, run_guarded), LCM conversions, grid
#    messages, the serial port and the I2C bus. Only mains, drivers, bridges and tests link it.
add_library(slamnav_core
  src/atomic_file.cpp
  src/config.cpp
  src/depth_image.cpp
  src/diff_drive.cpp
  src/grid2.cpp
  src/logging.cpp
  src/node_clock.cpp
  src/odometry_buffer.cpp
  src/pose_extrapolator.cpp
  src/percentile.cpp
  src/pose2.cpp
  src/odometry_stitcher.cpp
  src/laser_scan.cpp
  src/resampling.cpp
  src/scan_hold.cpp
  src/process_stats.cpp)
add_library(slamnav::core ALIAS slamnav_core)
slamnav_set_warnings(slamnav_core)
target_include_directories(slamnav_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(slamnav_core PUBLIC Eigen3::Eigen spdlog::spdlog yaml-cpp Threads::Threads)

find_package(ZLIB REQUIRED)
find_package(PNG REQUIRED)
add_library(slamnav_map_io src/occupancy_map.cpp src/png_image.cpp)
add_library(slamnav::map_io ALIAS slamnav_map_io)
slamnav_set_warnings(slamnav_map_io)
target_link_libraries(slamnav_map_io PUBLIC slamnav::core PRIVATE PNG::PNG)

add_library(slamnav_node
  src/depth_frame_check.cpp
  src/grid_message.cpp
  src/i2c_bus.cpp
  src/lcm_node.cpp
  src/lcm_convert.cpp
  src/lcm_log.cpp
  src/lcm_sizes.cpp
  src/serial_baud.cpp
  src/serial_port.cpp
  src/service.cpp)
add_library(slamnav::node ALIAS slamnav_node)
slamnav_set_warnings(slamnav_node)
target_link_libraries(slamnav_node PUBLIC slamnav::core slamnav::map_io slamnav::lcmtypes CLI11::CLI11 PRIVATE ZLIB::ZLIB)
