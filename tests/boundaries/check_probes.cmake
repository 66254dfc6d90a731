# Builds each probe (name|header|ALLOWED or FORBIDDEN) and checks the result:
# an allowed include builds; a forbidden one fails because the header is not
# found from that room, not for any other reason.
set(failures 0)
foreach(probe IN LISTS PROBES)
  string(REPLACE "|" ";" fields "${probe}")
  list(GET fields 0 name)
  list(GET fields 1 header)
  list(GET fields 2 expectation)
  execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD_DIR} --target ${name}
                  RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)
  # GCC's and clang's words for a header not found on the include path.
  string(FIND "${output}" "${header}: No such file or directory" notFound)
  if(notFound EQUAL -1)
    string(FIND "${output}" "'${header}' file not found" notFound)
  endif()
  if(expectation STREQUAL "ALLOWED" AND NOT result EQUAL 0)
    message(SEND_ERROR "${name}: including ${header} should build, but:\n${output}")
    math(EXPR failures "${failures} + 1")
  elseif(expectation STREQUAL "FORBIDDEN" AND (result EQUAL 0 OR notFound EQUAL -1))
    message(SEND_ERROR "${name}: including ${header} should fail with the header not found, but:\n${output}")
    math(EXPR failures "${failures} + 1")
  else()
    message(STATUS "${name}: ${expectation} as expected")
  endif()
endforeach()
if(failures GREATER 0)
  message(FATAL_ERROR "${failures} room boundary probe(s) failed")
endif()
