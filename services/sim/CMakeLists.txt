find_package(OpenCV REQUIRED COMPONENTS core imgproc)

add_library(slamnav_sim world.cpp simulation.cpp imu_model.cpp depth_camera.cpp omni_drive.cpp render.cpp emulated_devices.cpp ideal_scan.cpp sim_pace.cpp)
slamnav_set_warnings(slamnav_sim)
target_include_directories(slamnav_sim PUBLIC ${PROJECT_SOURCE_DIR}/services)
target_link_libraries(slamnav_sim PUBLIC slamnav::core slamnav::map_io slamnav_trajectory_io slamnav_emulators PRIVATE opencv_core opencv_imgproc)

# The run: pacing, script, odometry as the base integrates it, the run's files.
add_library(slamnav_sim_runner sim_runner.cpp)
slamnav_set_warnings(slamnav_sim_runner)
target_link_libraries(slamnav_sim_runner PUBLIC slamnav_sim slamnav_base PRIVATE nlohmann_json::nlohmann_json)

slamnav_add_executable(slamnav-sim main.cpp)
target_link_libraries(slamnav-sim PRIVATE slamnav_sim_runner)
