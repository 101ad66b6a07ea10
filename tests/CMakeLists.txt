include(GoogleTest)

# A GoogleTest executable registered test by test with CTest.
function(slamnav_add_gtest target)
  add_executable(${target} ${ARGN})
  slamnav_set_warnings(${target})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_link_libraries(${target} PRIVATE slamnav::node GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 120 LABELS unit)
endfunction()

add_subdirectory(support)
add_subdirectory(common)
add_subdirectory(services)
add_subdirectory(deploy)

# Every shipped config loads with its service (catches a renamed or removed key).
foreach(service lidar base imu odometry status sim mapper landmarks planner controller bridge)
  add_test(NAME config_${service}_yaml_loads
           COMMAND slamnav-${service} --check-config --config ${PROJECT_SOURCE_DIR}/deploy/config/${service}.yaml)
endforeach()

# And the variants, each with its service.
foreach(variant lidar-x4 mapper-hector controller-omni mapper-fused controller-fused)
  string(REGEX REPLACE "-.*" "" service ${variant})
  string(REPLACE "-" "_" test_name ${variant})
  add_test(NAME config_${test_name}_yaml_loads
           COMMAND slamnav-${service} --check-config --config ${PROJECT_SOURCE_DIR}/deploy/config/${variant}.yaml)
endforeach()

# Every shipped scenario loads with the simulator.
file(GLOB scenarios CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/deploy/scenarios/*.yaml)
foreach(scenario ${scenarios})
  get_filename_component(scenario_name ${scenario} NAME_WE)
  add_test(NAME scenario_${scenario_name}_loads
           COMMAND slamnav-sim --check-config --config ${scenario})
endforeach()

# Every program explains itself: --help lists its options (and a subcommand's), and a
# mistyped option is one line naming the program and the option, exit 2.
# Each case is "program[:subcommand]=option,option,...".
set(service_options "--config,--lcm-url,--log-level,--check-config")
set(help_cases
  "lidar=--device,${service_options}" "base=--device,${service_options}" "status=--once"
  "imu=--bus,${service_options}" "odometry=${service_options}"
  "sim=--speed,--world,--print-start" "mapper=--map-dir,--load-map,${service_options}"
  "landmarks=${service_options}" "planner=--explore,${service_options}" "controller=${service_options}"
  "bridge=--listen,${service_options}"
  "offline=--method,--input,--format,--out" "run-summary=--log,--map,--out" "lcm-relay=--a,--b,--drop"
  "base-calibrate=straight,spin" "eval=relations,ate,rpe,make-relations,compare,map-distances"
  "log=convert,poses,mcap" "nav=explore,go,follow,follow-wall,stop,wait"
  "eval:relations=--trajectory,--relations,--json" "eval:rpe=--distances" "log:convert=--input,--format"
  "nav:explore=--strategy" "nav:follow-wall=--side,--distance" "nav:wait=--timeout" "base-calibrate:spin=--turns")
# A bad value is refused as a bad option is.
add_test(NAME bad_value_eval_rpe_negative_distance
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/support/check_bad_option.sh $<TARGET_FILE:slamnav-eval>
                 rpe --trajectory t.txt --reference r.txt --distances 1,-5)
add_test(NAME bad_value_eval_rpe_nan_distance
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/support/check_bad_option.sh $<TARGET_FILE:slamnav-eval>
                 rpe --trajectory t.txt --reference r.txt --distances nan)
foreach(case ${help_cases})
  string(REPLACE "=" ";" parts "${case}")
  list(GET parts 0 command)
  list(GET parts 1 options)
  string(REPLACE "," ";" options "${options}")
  string(REPLACE ":" ";" command "${command}")
  list(GET command 0 program)
  set(args $<TARGET_FILE:slamnav-${program}>)
  set(name ${program})
  list(LENGTH command words)
  if(words GREATER 1)
    list(GET command 1 sub)
    list(APPEND args ${sub})
    set(name ${program}_${sub})
  else()
    add_test(NAME bad_option_${program}_names_itself
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/support/check_bad_option.sh $<TARGET_FILE:slamnav-${program}>)
  endif()
  add_test(NAME help_${name}_lists_its_options
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/support/check_help.sh ${args} -- ${options})
endforeach()
