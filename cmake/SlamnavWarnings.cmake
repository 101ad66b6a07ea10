# One place that sets the warning flags of every slamnav target.
function(slamnav_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
  if(SLAMNAV_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# A slamnav executable: warnings on, linked to the common library.
function(slamnav_add_executable target)
  add_executable(${target} ${ARGN})
  slamnav_set_warnings(${target})
  target_link_libraries(${target} PRIVATE slamnav::common)
endfunction()
