# Read by cpack in a cross build (SlamnavPackage.cmake): the dependencies scripts/cross-build
# --package worked out with dpkg-shlibdeps against the sysroot.
if(NOT EXISTS "${CPACK_SLAMNAV_DEPENDS_FILE}")
  message(FATAL_ERROR "${CPACK_SLAMNAV_DEPENDS_FILE} is missing: make the arm64 package with "
                      "scripts/cross-build arm64 --package")
endif()
file(READ "${CPACK_SLAMNAV_DEPENDS_FILE}" CPACK_DEBIAN_PACKAGE_DEPENDS)
string(STRIP "${CPACK_DEBIAN_PACKAGE_DEPENDS}" CPACK_DEBIAN_PACKAGE_DEPENDS)
