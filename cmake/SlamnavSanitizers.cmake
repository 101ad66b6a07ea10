# SLAMNAV_FUZZ: every target is compiled with libFuzzer's coverage instrumentation, AddressSanitizer
# and UndefinedBehaviorSanitizer (an error aborts, so a fuzzer or a test sees it as a crash);
# the fuzz targets link libFuzzer's main (tests/fuzz). Set before any target is declared.
if(SLAMNAV_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SLAMNAV_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
