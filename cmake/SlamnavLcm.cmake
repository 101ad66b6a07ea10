# Generates C++ headers (and, when javac exists, a jar) from .lcm files with lcm-gen.
# Debian's liblcm-dev 1.3.1 ships no CMake module, hence this function.
#
#   slamnav_lcm_library(TARGET name PACKAGE pkg JAR_NAME jar FILES a.lcm b.lcm ...)
#
# creates an INTERFACE library `TARGET` whose include directory holds <pkg>/<type>.hpp,
# and, when Java is available, a custom target `TARGET_java` building ${CMAKE_BINARY_DIR}/<jar>.
find_program(LCM_GEN_EXECUTABLE lcm-gen REQUIRED)
find_package(Java COMPONENTS Development QUIET)
set(SLAMNAV_LCM_JAR /usr/share/java/lcm.jar CACHE FILEPATH "LCM's Java runtime")

function(slamnav_lcm_library)
  cmake_parse_arguments(ARG "" "TARGET;PACKAGE;JAR_NAME" "FILES" ${ARGN})
  set(cpp_dir ${CMAKE_CURRENT_BINARY_DIR}/cpp)
  set(headers "")
  set(classes "")
  foreach(lcm_file ${ARG_FILES})
    get_filename_component(type_name ${lcm_file} NAME_WE)
    list(APPEND headers ${cpp_dir}/${ARG_PACKAGE}/${type_name}.hpp)
    list(APPEND classes ${ARG_PACKAGE}/${type_name}.class)
  endforeach()
  list(TRANSFORM ARG_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/ OUTPUT_VARIABLE lcm_paths)

  add_custom_command(
    OUTPUT ${headers}
    COMMAND ${LCM_GEN_EXECUTABLE} --cpp --cpp-hpath ${cpp_dir} ${lcm_paths}
    COMMAND ${CMAKE_COMMAND} -DDIR=${cpp_dir} -P ${PROJECT_SOURCE_DIR}/cmake/FixLcmCpp.cmake
    DEPENDS ${lcm_paths} ${PROJECT_SOURCE_DIR}/cmake/FixLcmCpp.cmake
    COMMENT "lcm-gen C++ for ${ARG_TARGET}")
  add_custom_target(${ARG_TARGET}_cpp DEPENDS ${headers})
  add_library(${ARG_TARGET} INTERFACE)
  add_dependencies(${ARG_TARGET} ${ARG_TARGET}_cpp)
  # SYSTEM: warnings inside lcm-gen's code are not ours to fix (and -Werror must not trip on them).
  target_include_directories(${ARG_TARGET} SYSTEM INTERFACE ${cpp_dir})
  target_link_libraries(${ARG_TARGET} INTERFACE PkgConfig::LCM)
  # LCM 1.3.1's lcm_coretypes.h decodes doubles through int64_t* (and floats through
  # int32_t*): with strict aliasing GCC may drop those stores and a decoded message reads
  # back zeros. Every user of the generated types is compiled without that assumption.
  target_compile_options(${ARG_TARGET} INTERFACE -fno-strict-aliasing)

  if(Java_JAVAC_EXECUTABLE AND Java_JAR_EXECUTABLE AND EXISTS ${SLAMNAV_LCM_JAR})
    set(java_dir ${CMAKE_CURRENT_BINARY_DIR}/java)
    set(jar ${CMAKE_BINARY_DIR}/${ARG_JAR_NAME})
    add_custom_command(
      OUTPUT ${jar}
      COMMAND ${CMAKE_COMMAND} -E rm -rf ${java_dir}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${java_dir}/src ${java_dir}/classes
      COMMAND ${LCM_GEN_EXECUTABLE} --java --jpath ${java_dir}/src ${lcm_paths}
      COMMAND ${CMAKE_COMMAND} -DSRC_DIR=${java_dir}/src -DCLASSES_DIR=${java_dir}/classes
              -DJAVAC=${Java_JAVAC_EXECUTABLE} -DLCM_JAR=${SLAMNAV_LCM_JAR}
              -P ${PROJECT_SOURCE_DIR}/cmake/CompileJava.cmake
      COMMAND ${Java_JAR_EXECUTABLE} cf ${jar} -C ${java_dir}/classes .
      DEPENDS ${lcm_paths} ${PROJECT_SOURCE_DIR}/cmake/CompileJava.cmake
      COMMENT "lcm-gen Java and ${ARG_JAR_NAME}")
    add_custom_target(${ARG_TARGET}_java ALL DEPENDS ${jar})
    set_property(GLOBAL PROPERTY SLAMNAV_LCM_JAR_PATH ${jar})
  else()
    message(STATUS "javac or ${SLAMNAV_LCM_JAR} not found: no Java message jar (lcm-spy cannot decode)")
  endif()
endfunction()
