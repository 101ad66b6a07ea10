add_subdirectory(status)
add_subdirectory(lidar)
add_subdirectory(base)
add_subdirectory(evaluation)
