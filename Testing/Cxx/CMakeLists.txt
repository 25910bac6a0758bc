find_package(GTest REQUIRED)

# Helpers shared by the tests: generated meshes with known topology and independent oracles.
add_library(DIGTestSupport STATIC digTestMeshes.cxx)
target_include_directories(DIGTestSupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(DIGTestSupport PUBLIC DIG::Filters VTK::CommonCore VTK::CommonDataModel
  VTK::FiltersCore VTK::FiltersSources VTK::FiltersGeneral VTK::ImagingCore VTK::CommonTransforms)
target_compile_definitions(DIGTestSupport PUBLIC "DIG_DATA_DIR=\"${PROJECT_SOURCE_DIR}/Data\"")

# dig_add_test(<name> <source>... [LABELS <label>...]): one GoogleTest executable, one ctest test.
function (dig_add_test name)
  cmake_parse_arguments(arg "" "" "LABELS;LIBRARIES" ${ARGN})
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE DIGTestSupport GTest::gtest_main ${arg_LIBRARIES})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS "${arg_LABELS}"
    ENVIRONMENT "VTK_SMP_BACKEND_IN_USE=STDThread")
endfunction ()

dig_add_test(TestNaiveVoxelize TestNaiveVoxelize.cxx)
dig_add_test(TestGracefulRepair TestGracefulRepair.cxx)
dig_add_test(TestVoxelTopology TestVoxelTopology.cxx)
dig_add_test(TestMeshTopology TestMeshTopology.cxx)

# Readers and writers the test-support meshes need (ReadMesh, MakeDataMeshes, TestMeshes).
target_link_libraries(DIGTestSupport PUBLIC VTK::IOXML VTK::IOGeometry VTK::IOPLY)

# Regenerates Data/mug.vtp, Data/icosahedron.vtp and Data/torus.stl; run by hand, not by ctest.
add_executable(MakeDataMeshes MakeDataMeshes.cxx)
target_link_libraries(MakeDataMeshes PRIVATE DIGTestSupport)

dig_add_test(TestMeshes TestMeshes.cxx)
dig_add_test(TestPipeline TestPipeline.cxx LIBRARIES VTK::IOXML VTK::IOGeometry)
dig_add_test(TestGeodesicBFS TestGeodesicBFS.cxx)
# The DIGExtract tests share the chain runner and the handle shapes (implicit surfaces).
add_library(DIGExtractTestSupport STATIC digDIGTestChain.cxx digHandleShapes.cxx)
target_link_libraries(DIGExtractTestSupport PUBLIC DIGTestSupport GTest::gtest)
dig_add_test(TestDIGExtract TestDIGExtract.cxx LIBRARIES DIGExtractTestSupport)
dig_add_test(TestHandleLoops TestHandleLoops.cxx LIBRARIES DIGExtractTestSupport)
dig_add_test(TestArticulation TestArticulation.cxx LIBRARIES DIGExtractTestSupport)
dig_add_test(TestDIGCurves TestDIGCurves.cxx LIBRARIES DIGExtractTestSupport)
# The genus from every seed (issue 12's acceptance): one ctest test per shape, so that they
# spread over the cores.
add_executable(TestDIGGenus TestDIGGenus.cxx)
target_link_libraries(TestDIGGenus PRIVATE DIGExtractTestSupport GTest::gtest_main)
foreach (shape TwoHandlesSideBySide DoubleTorusWithBothHolesEquidistant GenusThreePretzel
    GenusFourWithHandlesOfDifferentSizes MugWithAShortThickHandle)
  add_test(NAME TestDIGGenus.${shape} COMMAND TestDIGGenus --gtest_filter=DIGGenus.${shape})
  set_tests_properties(TestDIGGenus.${shape} PROPERTIES TIMEOUT 600
    ENVIRONMENT "VTK_SMP_BACKEND_IN_USE=STDThread")
endforeach ()

# dig::GatherPolyData and friends (Filters/digParallel.h): serially (no controller, dummy
# controller) and on 2 MPI ranks (mpiexec; OpenMPI refuses root without the two variables).
dig_add_test(TestParallelGather TestParallelGather.cxx
  LIBRARIES VTK::ParallelCore VTK::ParallelMPI)
find_program(DIG_MPIEXEC NAMES mpiexec mpirun)
if (DIG_MPIEXEC)
  add_test(NAME TestParallelGatherMPI
    COMMAND "${DIG_MPIEXEC}" --oversubscribe -n 2 "$<TARGET_FILE:TestParallelGather>" --mpi)
  set_tests_properties(TestParallelGatherMPI PROPERTIES LABELS "mpi" TIMEOUT 300
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;VTK_SMP_BACKEND_IN_USE=STDThread")
endif ()
