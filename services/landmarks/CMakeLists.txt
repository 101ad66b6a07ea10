# Landmark SLAM algorithms (no LCM): corner extraction, FastSLAM 1/2, SimpleSLAM.
add_library(slamnav_landmarks
  corner_extractor.cpp
  landmark_slam.cpp
  fastslam.cpp
  simple_slam.cpp)
slamnav_set_warnings(slamnav_landmarks)
target_include_directories(slamnav_landmarks PUBLIC ${PROJECT_SOURCE_DIR}/services)
target_link_libraries(slamnav_landmarks PUBLIC slamnav::core)

slamnav_add_executable(slamnav-landmarks main.cpp)
target_link_libraries(slamnav-landmarks PRIVATE slamnav_landmarks)
