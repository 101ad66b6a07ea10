add_library(slamnav_status_board status_board.cpp)
slamnav_set_warnings(slamnav_status_board)
target_include_directories(slamnav_status_board PUBLIC ${PROJECT_SOURCE_DIR}/services)
target_link_libraries(slamnav_status_board PUBLIC slamnav::node)

slamnav_add_executable(slamnav-status main.cpp)
target_link_libraries(slamnav-status PRIVATE slamnav_status_board)

slamnav_add_executable(slamnav-lcm-relay relay_main.cpp)
