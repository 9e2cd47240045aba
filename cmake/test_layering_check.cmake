# Shows that the layering check catches a backward include: copies the rules, plants
# src/vprbench/metrics/backward.h including a technique/ header in a scratch tree, and expects the check
# to fail naming that file and the rule; then checks that a test file may include anything.
#   cmake -DSOURCE_DIR=<checkout> -P cmake/test_layering_check.cmake
# ctest runs this in the build folder: the scratch tree goes there.
set(scratch "${CMAKE_CURRENT_BINARY_DIR}/layering_scratch")
file(REMOVE_RECURSE "${scratch}")
file(MAKE_DIRECTORY "${scratch}/src/vprbench/metrics" "${scratch}/src/vprbench/technique")
file(WRITE "${scratch}/src/vprbench/technique/technique.h" "#pragma once\n")
file(WRITE "${scratch}/src/vprbench/metrics/allowed_test.cc" "#include \"vprbench/technique/technique.h\"\n")
execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${scratch} -P ${CMAKE_CURRENT_LIST_DIR}/check_layering.cmake
                RESULT_VARIABLE ok_result ERROR_VARIABLE ok_output)
if(NOT ok_result EQUAL 0)
  message(FATAL_ERROR "a test file including technique/ from metrics/ was refused:\n${ok_output}")
endif()
file(WRITE "${scratch}/src/vprbench/metrics/backward.h" "#pragma once\n#include \"vprbench/technique/technique.h\"\n")
execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${scratch} -P ${CMAKE_CURRENT_LIST_DIR}/check_layering.cmake
                RESULT_VARIABLE bad_result ERROR_VARIABLE bad_output)
file(REMOVE_RECURSE "${scratch}")
if(bad_result EQUAL 0)
  message(FATAL_ERROR "the layering check accepted metrics/ including technique/")
endif()
# CMake wraps long messages: compare with the white space folded.
string(REGEX REPLACE "[ \t\r\n]+" " " bad_output "${bad_output}")
if(NOT bad_output MATCHES "src/vprbench/metrics/backward.h includes vprbench/technique/: metrics may include only core, dataset, search")
  message(FATAL_ERROR "the layering check failed without naming the file and the rule:\n${bad_output}")
endif()
message(STATUS "backward include refused as expected")
