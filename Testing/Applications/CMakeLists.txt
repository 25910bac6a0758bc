# TestDigProgress: dig on Data/mug.vtp with stderr not a terminal: a start and an end progress
# line for every stage on stderr, the topology table intact on stdout.
add_test(NAME TestDigProgress
  COMMAND "${CMAKE_COMMAND}"
    "-DDIG=$<TARGET_FILE:dig>"
    "-DMESH=${PROJECT_SOURCE_DIR}/Data/mug.vtp"
    "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/TestDigProgress"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/TestDigProgress.cmake")
set_tests_properties(TestDigProgress PROPERTIES LABELS "application" TIMEOUT 120
  ENVIRONMENT "VTK_SMP_BACKEND_IN_USE=STDThread")
