slamnav_add_gtest(test_status_board test_status_board.cpp)
target_link_libraries(test_status_board PRIVATE slamnav_status_board)

# A service given a bad config prints one line naming the key and exits non-zero.
add_test(NAME status_bad_config_is_one_clear_line
         COMMAND ${PROJECT_SOURCE_DIR}/tests/support/expect_config_error.sh
                 $<TARGET_FILE:slamnav-status> "stale_after: must be > 0" "stale_after: -2\n")
add_test(NAME status_unknown_config_key_is_one_clear_line
         COMMAND ${PROJECT_SOURCE_DIR}/tests/support/expect_config_error.sh
                 $<TARGET_FILE:slamnav-status> "unknown key 'print_perod'" "print_perod: 2\n")
