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
dig_add_python_test(TestObjectSurfacePython)
dig_add_python_test(TestDIGExtractOutputsPython)


# The GUI hints of Plugin/DIGFilters.xml (point widget, sliders, spreadsheet port), as loaded.
dig_add_python_test(TestGUIHintsPython)
# What the GUI offers and shows, without the GUI: the Filters menu's input domains for every
# filter and output in both representations; DIGExtract's read-only results (current or
# unknown); a state file of the whole chain saved and loaded back with the same outputs.
dig_add_python_test(TestInputDomainsPython)
dig_add_python_test(TestExecutionResultsPython)
dig_add_python_test(TestStatePython)

# Rendering tests. Debian's ParaView renders through X11 only: pvbatch aborts without a display
# even with --force-offscreen-rendering ("bad X server connection"), so pvbatch and the paraview
# GUI run under run_with_xvfb.sh, a private Xvfb per test (Xvfb -displayfd: no display-number
# race between parallel tests, unlike xvfb-run -a).
find_program(DIG_PVBATCH pvbatch)
find_program(DIG_PARAVIEW paraview)
find_program(DIG_XVFB Xvfb)
set(dig_render_environment "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}"
  "VTK_SMP_BACKEND_IN_USE=STDThread" "OMPI_ALLOW_RUN_AS_ROOT=1" "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# dig_add_render_test(<name> LABELS <labels> COMMAND <args>...): a test run with an X display.
function (dig_add_render_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "LABELS;COMMAND")
  add_test(NAME ${name}
    COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/run_with_xvfb.sh" ${arg_COMMAND})
  set_property(TEST ${name} PROPERTY LABELS ${arg_LABELS})
  set_tests_properties(${name} PROPERTIES TIMEOUT 180
    ENVIRONMENT "${dig_render_environment}" FAIL_REGULAR_EXPRESSION "FAIL:")
endfunction ()

if (NOT DIG_XVFB)
  message(STATUS "DIG: Xvfb not found (package xvfb): no figure or GUI tests")
else ()
  if (DIG_PVBATCH)
    # The paper's Fig. 4 and Fig. 5 as PNGs in <build>/Testing/Python/Figures, measured.
    dig_add_render_test(MakeFigures LABELS "python;figures"
      COMMAND "${DIG_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/MakeFigures.py" "$<TARGET_FILE:DIG>"
        "${PROJECT_SOURCE_DIR}/Data" "${CMAKE_CURRENT_BINARY_DIR}/Figures")
    # B1 and chi against Resolution for a thin torus, and the Automatic answer (README).
    dig_add_render_test(MakeResolutionPlot LABELS "python;figures"
      COMMAND "${DIG_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/MakeResolutionPlot.py"
        "$<TARGET_FILE:DIG>" "${CMAKE_CURRENT_BINARY_DIR}/Figures")
  endif ()
  if (DIG_PARAVIEW)
    # The paraview GUI: plugin at start-up, the chain on the mug, a screenshot, measured. The
    # driver (pvpython) starts its own Xvfb through run_with_xvfb.sh and ends it on a hang.
    add_test(NAME TestGUIScreenshot
      COMMAND "${DIG_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestGUIScreenshot.py"
        "$<TARGET_FILE:DIG>" "${PROJECT_SOURCE_DIR}/Data" "${DIG_PARAVIEW}"
        "${CMAKE_CURRENT_SOURCE_DIR}/run_with_xvfb.sh" "${CMAKE_CURRENT_BINARY_DIR}/GUI")
    set_tests_properties(TestGUIScreenshot PROPERTIES LABELS "gui" TIMEOUT 180
      ENVIRONMENT "${dig_render_environment}" FAIL_REGULAR_EXPRESSION "FAIL:")

    # The paraview GUI driven through its widgets by ParaView's own test player (GUI/*.xml,
    # --test-script): menus, Apply, the Properties panel, state files, a picture of the window.
    function (dig_add_gui_test scenario)
      add_test(NAME TestGUI${scenario}
        COMMAND "${DIG_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestGUIPlayer.py"
          "$<TARGET_FILE:DIG>" "${PROJECT_SOURCE_DIR}/Data" "${DIG_PARAVIEW}"
          "${CMAKE_CURRENT_SOURCE_DIR}/run_with_xvfb.sh" "${CMAKE_CURRENT_BINARY_DIR}/GUI/${scenario}"
          ${scenario} ${ARGN})
      set_tests_properties(TestGUI${scenario} PROPERTIES LABELS "gui" TIMEOUT 180
        ENVIRONMENT "${dig_render_environment}" FAIL_REGULAR_EXPRESSION "FAIL:")
    endfunction ()
    dig_add_gui_test(ImageChain)
    dig_add_gui_test(VoxelListChain)
    dig_add_gui_test(MenuStates)
    dig_add_gui_test(PythonShell)
    dig_add_gui_test(StateFile "${CMAKE_CURRENT_BINARY_DIR}/GUI/ImageChain/chain.pvsm")
    set_tests_properties(TestGUIImageChain PROPERTIES FIXTURES_SETUP DIGGUIState)
    set_tests_properties(TestGUIStateFile PROPERTIES FIXTURES_REQUIRED DIGGUIState)
  endif ()
endif ()

# TestMPIChain: the chain on a mesh distributed over 2 MPI ranks (pvbatch under mpiexec) must
# give the table of a one-process run, which TestMPIChainReference computes first (fixture).
find_program(DIG_PVBATCH pvbatch)
find_program(DIG_MPIEXEC NAMES mpiexec mpirun)
if (DIG_PVBATCH AND DIG_MPIEXEC)
  set(dig_mpi_reference "${CMAKE_CURRENT_BINARY_DIR}/TestMPIChain-reference.json")
  # OpenMPI refuses to run as root without the two OMPI variables.
  set(dig_mpi_environment "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}"
    "VTK_SMP_BACKEND_IN_USE=STDThread" "OMPI_ALLOW_RUN_AS_ROOT=1" "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  add_test(NAME TestMPIChainReference
    COMMAND "${DIG_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/TestMPIChain.py" "$<TARGET_FILE:DIG>"
      "${PROJECT_SOURCE_DIR}/Data" --write-reference "${dig_mpi_reference}")
  set_tests_properties(TestMPIChainReference PROPERTIES LABELS "mpi" TIMEOUT 300
    FIXTURES_SETUP DIGMPIChainReference ENVIRONMENT "${dig_mpi_environment}")
  add_test(NAME TestMPIChain
    COMMAND "${DIG_MPIEXEC}" --oversubscribe -n 2
      "${DIG_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/TestMPIChain.py" "$<TARGET_FILE:DIG>"
      "${PROJECT_SOURCE_DIR}/Data" --compare "${dig_mpi_reference}")
  # Any VTK error or warning, on any rank, fails the test: ranks > 0 must stay quiet.
  set_tests_properties(TestMPIChain PROPERTIES LABELS "mpi" TIMEOUT 300
    FIXTURES_REQUIRED DIGMPIChainReference ENVIRONMENT "${dig_mpi_environment}"
    FAIL_REGULAR_EXPRESSION "ERR\\||WARN\\||FAIL:")
endif ()
