add_test(NAME deploy_sim_profile_starts_records_and_stops
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_deploy_sim.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE_DIR:slamnav-sim>)
set_tests_properties(deploy_sim_profile_starts_records_and_stops PROPERTIES TIMEOUT 120)
add_test(NAME replay_into_services_matches_offline
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_replay_matches_offline.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE_DIR:slamnav-sim>)
set_tests_properties(replay_into_services_matches_offline PROPERTIES TIMEOUT 300)
add_test(NAME explore_small_room_end_to_end
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_explore_small_room.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE_DIR:slamnav-sim>)
set_tests_properties(explore_small_room_end_to_end PROPERTIES TIMEOUT 300)
add_test(NAME explore_small_room_mapper_killed_and_restarted
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_explore_small_room.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE_DIR:slamnav-sim> kill-mapper)
set_tests_properties(explore_small_room_mapper_killed_and_restarted PROPERTIES TIMEOUT 300)
add_test(NAME explore_small_room_with_a_person_walking
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_explore_small_room.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE_DIR:slamnav-sim> person)
set_tests_properties(explore_small_room_with_a_person_walking PROPERTIES TIMEOUT 300)
add_test(NAME explore_small_room_over_a_lossy_link
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_explore_small_room.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE_DIR:slamnav-sim> lossy)
set_tests_properties(explore_small_room_over_a_lossy_link PROPERTIES TIMEOUT 300)
add_test(NAME explore_small_room_on_fused_odometry
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_explore_small_room.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE_DIR:slamnav-sim> fused)
set_tests_properties(explore_small_room_on_fused_odometry PROPERTIES TIMEOUT 300)
add_test(NAME deploy_profile_params_expand_and_unknown_ones_are_refused
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_profile_params.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE_DIR:slamnav-sim>)
set_tests_properties(deploy_profile_params_expand_and_unknown_ones_are_refused PROPERTIES TIMEOUT 60)
add_test(NAME debian_package_holds_the_programs_and_runs_unpacked
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_package.sh ${CMAKE_BINARY_DIR})
set_tests_properties(debian_package_holds_the_programs_and_runs_unpacked PROPERTIES TIMEOUT 180)
add_test(NAME chaos_small_room_services_killed_and_a_flood_of_bad_messages
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_chaos_small_room.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE_DIR:slamnav-sim>)
set_tests_properties(chaos_small_room_services_killed_and_a_flood_of_bad_messages PROPERTIES TIMEOUT 400)
add_test(NAME follow_wall_room_end_to_end
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_follow_wall_room.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE_DIR:slamnav-sim>)
set_tests_properties(follow_wall_room_end_to_end PROPERTIES TIMEOUT 300)
add_test(NAME furniture_room_depth_layer_avoids_what_the_lidar_misses
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_furniture_room_depth.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE_DIR:slamnav-sim>)
set_tests_properties(furniture_room_depth_layer_avoids_what_the_lidar_misses PROPERTIES TIMEOUT 300)
add_test(NAME replay_on_fused_odometry_same_at_any_speed
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_replay_fused_odometry.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE_DIR:slamnav-sim>)
set_tests_properties(replay_on_fused_odometry_same_at_any_speed PROPERTIES TIMEOUT 300)
