# libFuzzer targets for every parser of outside bytes (docs/reliability.md). Built only with
# SLAMNAV_FUZZ=ON, by clang, with the whole tree instrumented (scripts/fuzz sets it up).
function(slamnav_add_fuzzer name)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  slamnav_set_warnings(fuzz_${name})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
endfunction()

slamnav_add_fuzzer(lidar_stream slamnav_lidar)
slamnav_add_fuzzer(odrive_replies slamnav_base)
slamnav_add_fuzzer(imu_replies slamnav_imu)
slamnav_add_fuzzer(dataset_readers slamnav_evaluation)
slamnav_add_fuzzer(trajectory_files slamnav_evaluation)
slamnav_add_fuzzer(config slamnav_lidar slamnav_base slamnav_mapper slamnav_landmarks
  slamnav_planner slamnav_controller slamnav_odometry slamnav_imu slamnav_bridge slamnav_sim
  slamnav_offline_methods)
slamnav_add_fuzzer(map_folder slamnav_mapper)
slamnav_add_fuzzer(map_image slamnav::map_io)
slamnav_add_fuzzer(lcm_handlers slamnav_mapper slamnav_landmarks slamnav_planner
  slamnav_controller slamnav_odometry slamnav_bridge slamnav::node)
slamnav_add_fuzzer(foxglove_client slamnav_bridge)
slamnav_add_fuzzer(graph_file slamnav_mapper)
