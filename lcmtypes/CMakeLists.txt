# Every .lcm file here is one message type; see docs/channels.md for who sends it where.
file(GLOB lcm_files RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS *.lcm)
slamnav_lcm_library(TARGET slamnav_lcmtypes PACKAGE slamnav JAR_NAME slamnav_lcmtypes.jar FILES ${lcm_files})
add_library(slamnav::lcmtypes ALIAS slamnav_lcmtypes)
