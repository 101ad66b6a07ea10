find_package(PCL REQUIRED COMPONENTS common registration kdtree search filters)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
find_package(Ceres REQUIRED)

# The ICP mapper's algorithms (no LCM): the service, the offline runner and the benches link it.
add_library(slamnav_mapper
  cell_store.cpp
  clock_check.cpp
  depth_layer.cpp
  drawing_tally.cpp
  scan_map.cpp
  scan_map_file.cpp
  point_to_line_icp.cpp
  correlative_search.cpp
  pcl_icp.cpp
  prefilter.cpp
  graph_optimizer.cpp
  loop_search.cpp
  graph_file.cpp
  graph_resume.cpp
  submap_walls.cpp
  graph_mapper.cpp
  patch_grid.cpp
  gmapping_matcher.cpp
  gmapping.cpp
  log_odds_grid.cpp
  hector_matcher.cpp
  hector.cpp
  mapper.cpp)
slamnav_set_warnings(slamnav_mapper)
target_include_directories(slamnav_mapper PUBLIC ${PROJECT_SOURCE_DIR}/services)
target_include_directories(slamnav_mapper SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(slamnav_mapper PUBLIC slamnav::core slamnav::map_io
  PRIVATE ${PCL_LIBRARIES} opencv_core opencv_imgproc Ceres::ceres)
# GCC 12 reports -Warray-bounds inside Eigen's SSE code as PCL instantiates it (not our code).
set_source_files_properties(pcl_icp.cpp prefilter.cpp PROPERTIES COMPILE_OPTIONS "-Wno-array-bounds;-Wno-stringop-overread")

slamnav_add_executable(slamnav-mapper main.cpp)
target_link_libraries(slamnav-mapper PRIVATE slamnav_mapper)
