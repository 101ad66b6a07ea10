slamnav_add_gtest(test_bridge test_foxglove_protocol.cpp test_foxglove_messages.cpp
  test_client_queue.cpp test_live_view.cpp test_bridge_server.cpp test_mcap.cpp
  test_frontier_clusters.cpp)
target_link_libraries(test_bridge PRIVATE slamnav_bridge)

# A bad listen address is one line naming the key, before anything binds.
add_test(NAME bridge_bad_listen_port_is_one_clear_line
         COMMAND ${PROJECT_SOURCE_DIR}/tests/support/expect_config_error.sh
                 $<TARGET_FILE:slamnav-bridge> "listen: the port must be a number from 0 to 65535"
                 "listen: 127.0.0.1:99999\n")
add_test(NAME bridge_listen_without_port_is_one_clear_line
         COMMAND ${PROJECT_SOURCE_DIR}/tests/support/expect_config_error.sh
                 $<TARGET_FILE:slamnav-bridge> "listen: expected HOST:PORT" "listen: localhost\n")

# The page in headless Chromium against the simulator, mapper and bridge (processes).
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
slamnav_add_gtest(test_live_view_page test_live_view_page.cpp)
target_compile_definitions(test_live_view_page PRIVATE SLAMNAV_BIN_DIR="$<TARGET_FILE_DIR:slamnav-bridge>")
target_link_libraries(test_live_view_page PRIVATE slamnav_bridge opencv_core opencv_imgcodecs)
add_dependencies(test_live_view_page slamnav-bridge slamnav-sim slamnav-mapper)
