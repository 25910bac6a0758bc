# pvpython tests: the plugin as users load it, from paraview.simple.
find_program(DIG_PVPYTHON pvpython REQUIRED)

function (dig_add_python_test name)
  add_test(NAME ${name}
    COMMAND "${DIG_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/${name}.py" "$<TARGET_FILE:DIG>"
      "${PROJECT_SOURCE_DIR}/Data")
  set_tests_properties(${name} PROPERTIES LABELS "python"
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR};VTK_SMP_BACKEND_IN_USE=STDThread")
endfunction ()

dig_add_python_test(TestNaiveVoxelizePython)
dig_add_python_test(TestRepairChainPython)
dig_add_python_test(TestGeodesicChainPython)
dig_add_python_test(TestFullChainPython)
