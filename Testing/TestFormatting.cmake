# Fails when a C++ source or header of the tree is not formatted as .clang-format says.
# -DCLANG_FORMAT=<program> -DSOURCE_DIR=<top-level source folder>
file(GLOB_RECURSE sources RELATIVE "${SOURCE_DIR}"
  "${SOURCE_DIR}/Applications/*.h" "${SOURCE_DIR}/Applications/*.cxx"
  "${SOURCE_DIR}/Filters/*.h" "${SOURCE_DIR}/Filters/*.cxx"
  "${SOURCE_DIR}/Plugin/*.h" "${SOURCE_DIR}/Plugin/*.cxx"
  "${SOURCE_DIR}/Testing/*.h" "${SOURCE_DIR}/Testing/*.cxx"
  "${SOURCE_DIR}/Examples/*.h" "${SOURCE_DIR}/Examples/*.cxx")
list(FILTER sources EXCLUDE REGEX "(^|/)build[^/]*/")
list(LENGTH sources count)
if (count EQUAL 0)
  message(FATAL_ERROR "no C++ files found below ${SOURCE_DIR}")
endif ()
execute_process(COMMAND "${CLANG_FORMAT}" --dry-run --Werror ${sources}
  WORKING_DIRECTORY "${SOURCE_DIR}" RESULT_VARIABLE result ERROR_VARIABLE errors)
if (NOT result EQUAL 0)
  string(REGEX MATCHALL "[^\n]*code should be clang-formatted[^\n]*" lines "${errors}")
  list(LENGTH lines bad)
  string(REPLACE ";" "\n" lines "${lines}")
  message(FATAL_ERROR "${bad} places are not formatted as .clang-format says (run "
    "clang-format -i on the files):\n${lines}")
endif ()
message(STATUS "${count} C++ files formatted as .clang-format says")
