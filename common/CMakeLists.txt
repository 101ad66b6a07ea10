add_library(slamnav_common
  src/atomic_file.cpp
  src/config.cpp
  src/grid2.cpp
  src/lcm_node.cpp
  src/lcm_convert.cpp
  src/logging.cpp
  src/node_clock.cpp
  src/odometry_buffer.cpp
  src/pose_extrapolator.cpp
  src/percentile.cpp
  src/pose2.cpp
  src/process_stats.cpp
  src/serial_baud.cpp
  src/serial_port.cpp
  src/service.cpp)
add_library(slamnav::common ALIAS slamnav_common)
slamnav_set_warnings(slamnav_common)
target_include_directories(slamnav_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(slamnav_common PUBLIC
  slamnav::lcmtypes Eigen3::Eigen spdlog::spdlog yaml-cpp CLI11::CLI11 Threads::Threads)

# Map files (PNG + YAML, map_server convention): worlds, saved maps, map accuracy.
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
find_package(ZLIB REQUIRED)
add_library(slamnav_map_io src/occupancy_map.cpp src/grid_message.cpp)
add_library(slamnav::map_io ALIAS slamnav_map_io)
slamnav_set_warnings(slamnav_map_io)
target_link_libraries(slamnav_map_io PUBLIC slamnav::common PRIVATE opencv_core opencv_imgcodecs ZLIB::ZLIB)
