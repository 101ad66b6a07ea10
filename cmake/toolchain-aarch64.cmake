# Cross build for arm64 Debian 12 (the Raspberry Pi 4's 64-bit OS) from an amd64 Debian machine:
# Debian's aarch64-linux-gnu compilers against a sysroot of the arm64 -dev packages
# (scripts/cross-build makes it), host programs (lcm-gen, javac) from the host, and the tests run
# under qemu-aarch64 with the sysroot's loader and libraries.
#   cmake -DCMAKE_TOOLCHAIN_FILE=cmake/toolchain-aarch64.cmake -DSLAMNAV_SYSROOT=DIR ...
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)

if(NOT SLAMNAV_SYSROOT)
  set(SLAMNAV_SYSROOT "$ENV{SLAMNAV_SYSROOT}")
endif()
if(NOT IS_DIRECTORY "${SLAMNAV_SYSROOT}/usr/lib/aarch64-linux-gnu")
  message(FATAL_ERROR "SLAMNAV_SYSROOT='${SLAMNAV_SYSROOT}' is no arm64 sysroot "
                      "(no usr/lib/aarch64-linux-gnu in it): make one with scripts/cross-build")
endif()
# try_compile projects see the toolchain file again, without the cache: pass the sysroot on.
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES SLAMNAV_SYSROOT)

set(CMAKE_SYSROOT "${SLAMNAV_SYSROOT}")
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

set(ENV{PKG_CONFIG_SYSROOT_DIR} "${SLAMNAV_SYSROOT}")
set(ENV{PKG_CONFIG_LIBDIR}
    "${SLAMNAV_SYSROOT}/usr/lib/aarch64-linux-gnu/pkgconfig:${SLAMNAV_SYSROOT}/usr/share/pkgconfig")

set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64 -L "${SLAMNAV_SYSROOT}")
