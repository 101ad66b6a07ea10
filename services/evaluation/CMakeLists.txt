find_package(ZLIB REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)

# Readers of real logs, metrics and the offline runner.
# Trajectory and map-accuracy files (the simulator writes them, the evaluation reads them).
add_library(slamnav_trajectory_io dataset.cpp line_reader.cpp trajectory_io.cpp map_accuracy.cpp)
slamnav_set_warnings(slamnav_trajectory_io)
target_include_directories(slamnav_trajectory_io PUBLIC ${PROJECT_SOURCE_DIR}/services)
target_link_libraries(slamnav_trajectory_io PUBLIC slamnav::core slamnav::map_io ZLIB::ZLIB)

add_library(slamnav_evaluation
  carmen_reader.cpp
  wheel_logs_reader.cpp
  mrclam_reader.cpp
  rplidar_c1_reader.cpp
  lcm_log_reader.cpp
  g2o_reader.cpp
  read_dataset.cpp
  metrics.cpp
  odometry_noise.cpp
  offline_runner.cpp
  plot.cpp)
slamnav_set_warnings(slamnav_evaluation)
target_include_directories(slamnav_evaluation PUBLIC ${PROJECT_SOURCE_DIR}/services)
# The LCM log reader decodes the messages (slamnav::node): a tool library, not an algorithm.
target_link_libraries(slamnav_evaluation PUBLIC slamnav_trajectory_io slamnav::node nlohmann_json::nlohmann_json
  PRIVATE opencv_core opencv_imgproc)

# The methods by name: the evaluation tools plus every service's algorithm library.
add_library(slamnav_offline_methods offline_methods.cpp)
slamnav_set_warnings(slamnav_offline_methods)
target_link_libraries(slamnav_offline_methods PUBLIC slamnav_evaluation slamnav_mapper slamnav_landmarks)

slamnav_add_executable(slamnav-offline offline_main.cpp)
target_link_libraries(slamnav-offline PRIVATE slamnav_offline_methods)
slamnav_add_executable(slamnav-eval eval_main.cpp)
target_link_libraries(slamnav-eval PRIVATE slamnav_evaluation)
slamnav_add_executable(slamnav-log log_main.cpp)
target_link_libraries(slamnav-log PRIVATE slamnav_evaluation slamnav_bridge)
slamnav_add_executable(slamnav-run-summary run_summary_main.cpp)
target_link_libraries(slamnav-run-summary PRIVATE slamnav_evaluation)
