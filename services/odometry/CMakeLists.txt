# Odometry fusion: wheels, a gyro and visual odometry from depth frames in one filter (no LCM).
find_package(OpenCV REQUIRED COMPONENTS core rgbd)
add_library(slamnav_odometry odometry_ekf.cpp visual_odometry.cpp)
slamnav_set_warnings(slamnav_odometry)
target_include_directories(slamnav_odometry PUBLIC ${PROJECT_SOURCE_DIR}/services)
target_link_libraries(slamnav_odometry PUBLIC slamnav::core PRIVATE opencv_core opencv_rgbd)

slamnav_add_executable(slamnav-odometry main.cpp)
target_link_libraries(slamnav-odometry PRIVATE slamnav_odometry)
