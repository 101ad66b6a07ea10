# A tiny process for multi-process tests: republishes what it hears (see lcm_echo.cpp).
slamnav_add_executable(slamnav-test-echo lcm_echo.cpp)
# Floods the bus with malformed messages (the chaos test, tests/deploy).
slamnav_add_executable(slamnav-test-flood lcm_flood.cpp)
