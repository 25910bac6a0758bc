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

# TestDigApplication: dig on hostile meshes, options and folders (issue 13): documented exit
# status, one clear message, outputs never lost; each case in a child process with a time limit.
find_package(GTest REQUIRED)
add_executable(TestDigApplication TestDigApplication.cxx)
target_link_libraries(TestDigApplication PRIVATE DIGTestSupport GTest::gtest
  VTK::IOLegacy VTK::IOXML VTK::FiltersCore)
target_compile_definitions(TestDigApplication PRIVATE
  "DIG_HOSTILE_DIR=\"${PROJECT_SOURCE_DIR}/Testing/Data/Hostile\"")
add_test(NAME TestDigApplication
  COMMAND TestDigApplication "$<TARGET_FILE:dig>" "${CMAKE_CURRENT_BINARY_DIR}/TestDigApplication")
set_tests_properties(TestDigApplication PROPERTIES LABELS "application" TIMEOUT 300
  ENVIRONMENT "VTK_SMP_BACKEND_IN_USE=STDThread")

# TestDigVolume: dig on the shipped label volume (Data/labels.vti): the ObjectSurface table and
# the DIG table per label, the volume options' errors.
add_test(NAME TestDigVolume
  COMMAND "${CMAKE_COMMAND}"
    "-DDIG=$<TARGET_FILE:dig>"
    "-DVOLUME=${PROJECT_SOURCE_DIR}/Data/labels.vti"
    "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/TestDigVolume"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/TestDigVolume.cmake")
set_tests_properties(TestDigVolume PROPERTIES LABELS "application" TIMEOUT 120
  ENVIRONMENT "VTK_SMP_BACKEND_IN_USE=STDThread")
