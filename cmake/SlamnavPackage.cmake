# What `make install` and the Debian package hold (scripts/package, docs/deploy.md): the
# programs in bin/, the live view's page in share/slamnav/web (where slamnav-bridge looks,
# beside bin/), the message jar for lcm-spy, the shipped configs in /etc/slamnav (conffiles: an
# upgrade keeps the robot's own) and the systemd unit. The runtime dependencies are read off
# the binaries by dpkg-shlibdeps, so they follow whatever the build linked.
include(GNUInstallDirs)

set(slamnav_programs
  slamnav-lidar slamnav-base slamnav-base-calibrate slamnav-imu slamnav-odometry slamnav-mapper
  slamnav-landmarks slamnav-planner slamnav-nav slamnav-controller slamnav-bridge slamnav-status
  slamnav-lcm-relay slamnav-sim slamnav-offline slamnav-eval slamnav-log slamnav-run-summary)
install(TARGETS ${slamnav_programs} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${CMAKE_BINARY_DIR}/share/slamnav/web DESTINATION ${CMAKE_INSTALL_DATADIR}/slamnav)
get_property(slamnav_jar GLOBAL PROPERTY SLAMNAV_LCM_JAR_PATH)
if(slamnav_jar)
  install(FILES ${slamnav_jar} DESTINATION ${CMAKE_INSTALL_DATADIR}/slamnav)
endif()

file(GLOB slamnav_configs ${PROJECT_SOURCE_DIR}/deploy/config/*.yaml)
install(FILES ${slamnav_configs} DESTINATION /etc/slamnav)
install(FILES ${PROJECT_SOURCE_DIR}/deploy/systemd/slamnav@.service DESTINATION /lib/systemd/system)
set(slamnav_conffiles "")
foreach(config ${slamnav_configs})
  get_filename_component(name ${config} NAME)
  string(APPEND slamnav_conffiles "/etc/slamnav/${name}\n")
endforeach()
file(WRITE ${CMAKE_BINARY_DIR}/debian/conffiles "${slamnav_conffiles}")

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME slamnav)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "Autonomous navigation for small differential-drive robots with a 2D LIDAR")
set(CPACK_PACKAGE_CONTACT "slamnav developers <slamnav@localhost>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # slamnav_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
if(CMAKE_CROSSCOMPILING)
  # Read off the arm64 programs by scripts/cross-build --package, against its sysroot.
  set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE arm64)
  set(CPACK_PROJECT_CONFIG_FILE ${PROJECT_SOURCE_DIR}/cmake/SlamnavCrossDepends.cmake)
  set(CPACK_SLAMNAV_DEPENDS_FILE ${CMAKE_BINARY_DIR}/debian/shlibs-depends)
else()
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
endif()
# lcm-logger records runs (deploy/slamnav --record); not needed to run the services.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "liblcm-bin")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA ${CMAKE_BINARY_DIR}/debian/conffiles)
set(CPACK_STRIP_FILES ON)
include(CPack)
