# Two repairs of lcm-gen 1.3.1's C++, run on every generated header in DIR:
# - It declares `int64_t msg_hash;` in decode() and fills it through a pointer; after inlining
#   GCC 12 warns it "may be used uninitialized" (an error under -Werror). Initialising it
#   changes nothing at run time.
# - Its string decoder checks a length only against the bytes left, then assigns length - 1
#   characters: a length of 0 or less from the network threw std::length_error out of the
#   decoder, past the subscription's check of the message. Such a length is now refused as
#   any malformed message is (decode returns -1).
file(GLOB_RECURSE headers ${DIR}/*.hpp)
foreach(header ${headers})
  file(READ ${header} text)
  string(REPLACE "int64_t msg_hash;" "int64_t msg_hash = 0;" fixed "${text}")
  string(REGEX REPLACE "if\\(__([A-Za-z0-9_]+)_len__ > maxlen - pos\\) return -1;"
         "if(__\\1_len__ < 1 || __\\1_len__ > maxlen - pos) return -1;" fixed "${fixed}")
  if(NOT fixed STREQUAL text)
    file(WRITE ${header} "${fixed}")
  endif()
endforeach()
