# TestChainVTKPython: the Python package dig from VTK's own Python, no ParaView: the interpreter
# VTK was found with (Python3_EXECUTABLE; with ParaView's VTK, Debian's python3 imports
# ParaView's vtkmodules), VTK's Python modules and the build's dig package on PYTHONPATH.
set(dig_vtk_pythonpath "${CMAKE_BINARY_DIR}/${DIG_PYTHON_DESTINATION}")
if (VTK_PREFIX_PATH AND VTK_PYTHONPATH)
  list(APPEND dig_vtk_pythonpath "${VTK_PREFIX_PATH}/${VTK_PYTHONPATH}")
endif ()
string(REPLACE ";" ":" dig_vtk_pythonpath "${dig_vtk_pythonpath}")

function (dig_add_vtk_python_test name interpreter)
  add_test(NAME ${name}
    COMMAND "${interpreter}" "${CMAKE_CURRENT_SOURCE_DIR}/TestChainVTKPython.py"
      "${PROJECT_SOURCE_DIR}/Data")
  set_tests_properties(${name} PROPERTIES LABELS "python" TIMEOUT 120
    ENVIRONMENT "PYTHONPATH=${dig_vtk_pythonpath};VTK_SMP_BACKEND_IN_USE=STDThread"
    FAIL_REGULAR_EXPRESSION "FAIL:")
endfunction ()

dig_add_vtk_python_test(TestChainVTKPython "${Python3_EXECUTABLE}")
# The same script under pvpython, the interpreter ParaView users script with (the ParaView
# configuration only).
if (DIG_BUILD_PLUGIN)
  find_program(DIG_PVPYTHON pvpython)
  if (DIG_PVPYTHON)
    dig_add_vtk_python_test(TestChainVTKPython-pvpython "${DIG_PVPYTHON}")
  endif ()
endif ()
