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
