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
