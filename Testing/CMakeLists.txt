add_subdirectory(Cxx)
# pvpython, pvbatch and GUI tests: the plugin as users load it (the ParaView configuration only).
if (DIG_BUILD_PLUGIN)
  add_subdirectory(Python)
endif ()
# The Python package dig from VTK's own Python (both configurations, where VTK wraps Python).
if (DIG_WRAP_PYTHON)
  add_subdirectory(VTKPython)
endif ()
add_subdirectory(Benchmarks)
add_subdirectory(Install)
add_subdirectory(Applications)

# TestAlgorithmHeaders: the dig*.h algorithm headers include no VTK header (the VTK bridges
# excepted, see the script).
add_test(NAME TestAlgorithmHeaders
  COMMAND "${CMAKE_COMMAND}" "-DFILTERS_DIR=${PROJECT_SOURCE_DIR}/Filters"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/TestAlgorithmHeaders.cmake")
set_tests_properties(TestAlgorithmHeaders PROPERTIES TIMEOUT 30)

# TestFormatting: every C++ file of the tree is as the top-level .clang-format (VTK's style, 100
# columns) formats it; only where the clang-format of Debian 12 (14) is found, since other
# versions format some constructs differently.
find_program(DIG_CLANG_FORMAT NAMES clang-format-14 clang-format)
if (DIG_CLANG_FORMAT)
  execute_process(COMMAND "${DIG_CLANG_FORMAT}" --version OUTPUT_VARIABLE dig_clang_format_version)
  if (dig_clang_format_version MATCHES "version 14\\.")
    add_test(NAME TestFormatting
      COMMAND "${CMAKE_COMMAND}" "-DCLANG_FORMAT=${DIG_CLANG_FORMAT}"
        "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}" -P "${CMAKE_CURRENT_SOURCE_DIR}/TestFormatting.cmake")
    set_tests_properties(TestFormatting PROPERTIES TIMEOUT 60)
  else ()
    message(STATUS "DIG: TestFormatting needs clang-format 14 (found ${dig_clang_format_version})")
  endif ()
endif ()
