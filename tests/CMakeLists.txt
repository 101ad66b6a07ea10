include(GoogleTest)

# A GoogleTest executable registered test by test with CTest.
function(slamnav_add_gtest target)
  add_executable(${target} ${ARGN})
  slamnav_set_warnings(${target})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_link_libraries(${target} PRIVATE slamnav::common GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 120)
endfunction()

add_subdirectory(support)
add_subdirectory(common)
add_subdirectory(services)
add_subdirectory(deploy)

# Every shipped config loads with its service (catches a renamed or removed key).
foreach(service lidar base status sim mapper landmarks planner controller)
  add_test(NAME config_${service}_yaml_loads
           COMMAND slamnav-${service} --check-config --config ${PROJECT_SOURCE_DIR}/deploy/config/${service}.yaml)
endforeach()
