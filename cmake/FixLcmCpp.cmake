# lcm-gen 1.3.1 declares `int64_t msg_hash;` in decode() and fills it through a pointer;
# after inlining GCC 12 warns it "may be used uninitialized" (an error under -Werror).
# Initialising it changes nothing at run time. Runs on every generated header in DIR.
file(GLOB_RECURSE headers ${DIR}/*.hpp)
foreach(header ${headers})
  file(READ ${header} text)
  string(REPLACE "int64_t msg_hash;" "int64_t msg_hash = 0;" fixed "${text}")
  if(NOT fixed STREQUAL text)
    file(WRITE ${header} "${fixed}")
  endif()
endforeach()
