add_subdirectory(status)
add_subdirectory(lidar)
