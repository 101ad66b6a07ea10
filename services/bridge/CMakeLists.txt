# The live view's library: Foxglove WebSocket protocol, messages as JSON, the server, MCAP (no LCM
# transport: it converts the generated LCM types and reads LCM log files).
add_library(slamnav_bridge
  foxglove_protocol.cpp
  foxglove_messages.cpp
  client_queue.cpp
  bridge_server.cpp
  bridge_config.cpp
  live_view.cpp
  frontier_clusters.cpp
  mcap_writer.cpp
  mcap_export.cpp)
slamnav_set_warnings(slamnav_bridge)
target_include_directories(slamnav_bridge PUBLIC ${PROJECT_SOURCE_DIR}/services)
# websocketpp on Debian's standalone asio, not Boost.
target_compile_definitions(slamnav_bridge PUBLIC ASIO_STANDALONE)
target_link_libraries(slamnav_bridge PUBLIC slamnav::node nlohmann_json::nlohmann_json
  PRIVATE slamnav_planner slamnav_status_board Threads::Threads)

slamnav_add_executable(slamnav-bridge main.cpp)
target_link_libraries(slamnav-bridge PRIVATE slamnav_bridge)

# The page, where the binary finds it: share/slamnav/web beside bin/ (as installed).
file(GLOB web_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/*)
set(web_out ${CMAKE_BINARY_DIR}/share/slamnav/web)
set(web_copies "")
foreach(f ${web_files})
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${web_out}/${name} COMMAND ${CMAKE_COMMAND} -E copy ${f} ${web_out}/${name}
                     DEPENDS ${f})
  list(APPEND web_copies ${web_out}/${name})
endforeach()
add_custom_target(slamnav_bridge_web ALL DEPENDS ${web_copies})
add_dependencies(slamnav-bridge slamnav_bridge_web)
