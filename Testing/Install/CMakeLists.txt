# TestInstall: cmake --install into a scratch prefix, move it (relocatable?), build
# Examples/DIGChain against it with find_package(DIG), run it on Data/mug.vtp (Genus 1), and load
# the installed plugin in pvpython and the installed Python package in VTK's Python.
if (DIG_BUILD_PLUGIN)
  find_program(DIG_PVPYTHON pvpython)
endif ()
set(dig_install_python_args)
if (DIG_WRAP_PYTHON)
  set(dig_install_python_args
    "-DPYTHON=${Python3_EXECUTABLE}"
    "-DPYTHON_DIR=${DIG_PYTHON_DESTINATION}"
    "-DPYTHON_MODULE=$<TARGET_FILE_NAME:DIGFiltersPython>"
    "-DVTK_PYTHONPATH=${VTK_PREFIX_PATH}/${VTK_PYTHONPATH}")
endif ()
add_test(NAME TestInstall
  COMMAND "${CMAKE_COMMAND}"
    "-DDIG_BINARY_DIR=${PROJECT_BINARY_DIR}"
    "-DDIG_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/TestInstall"
    "-DGENERATOR=${CMAKE_GENERATOR}"
    "-DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}"
    "-DC_COMPILER=${CMAKE_C_COMPILER}"
    "-DCXX_COMPILER=${CMAKE_CXX_COMPILER}"
    "-DBUILD_TYPE=${CMAKE_BUILD_TYPE}"
    "-DMODULE_LIBDIR=${DIG_MODULE_LIBDIR}"
    "-DHEADERS_DIR=${DIG_HEADERS_DIR}"
    "-DPLUGIN_PATH=${DIG_PLUGIN_PATH}"
    "-DFILTERS_LIBRARY=$<TARGET_FILE_NAME:DIG::Filters>"
    "-DPVPYTHON=${DIG_PVPYTHON}"
    ${dig_install_python_args}
    -P "${CMAKE_CURRENT_SOURCE_DIR}/TestInstall.cmake")
set_tests_properties(TestInstall PROPERTIES LABELS "install" TIMEOUT 300
  ENVIRONMENT "VTK_SMP_BACKEND_IN_USE=STDThread")
