# TestInstall: cmake --install into a scratch prefix, move it (relocatable?), build
# Examples/DIGChain against it with find_package(DIG), run it on Data/mug.vtp (Genus 1), and load
# the installed plugin in pvpython.
find_program(DIG_PVPYTHON pvpython)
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
    "-DPLUGIN_PATH=${DIG_PLUGIN_PATH}"
    "-DFILTERS_LIBRARY=$<TARGET_FILE_NAME:DIG::Filters>"
    "-DPVPYTHON=${DIG_PVPYTHON}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/TestInstall.cmake")
set_tests_properties(TestInstall PROPERTIES LABELS "install" TIMEOUT 300
  ENVIRONMENT "VTK_SMP_BACKEND_IN_USE=STDThread")
