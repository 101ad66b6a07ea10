slamnav_add_gtest(test_common
  test_pose2.cpp
  test_odometry_stitcher.cpp
  test_grid2.cpp
  test_config.cpp
  test_node_clock.cpp
  test_pose_extrapolator.cpp
  test_odometry_buffer.cpp
  test_scan_hold.cpp
  test_files_and_figures.cpp
  test_lcm_node.cpp
  test_lcm_types.cpp
  test_lcm_convert.cpp
  test_lcm_sizes.cpp
  test_lcm_log.cpp
  test_grid_message.cpp
  test_png_image.cpp
  test_serial_port.cpp)

slamnav_add_gtest(test_lcm_multiprocess test_lcm_multiprocess.cpp)
target_compile_definitions(test_lcm_multiprocess PRIVATE
  SLAMNAV_ECHO_BIN="$<TARGET_FILE:slamnav-test-echo>")
add_dependencies(test_lcm_multiprocess slamnav-test-echo)

# The Java jar that lcm-spy decodes with must hold a class for every .lcm type.
get_property(jar GLOBAL PROPERTY SLAMNAV_LCM_JAR_PATH)
if(jar)
  add_test(NAME lcmtypes_jar_has_every_type
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_jar_types.sh ${jar} ${PROJECT_SOURCE_DIR}/lcmtypes)
endif()
target_link_libraries(test_common PRIVATE slamnav::map_io)
