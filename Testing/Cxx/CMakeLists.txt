find_package(GTest REQUIRED)

# Helpers shared by the tests: generated meshes with known topology and independent oracles,
# the chain runner (digTestChain.h), the GeodesicBFS tests' brute-force BFS and checks (which
# use GoogleTest's assertions), the reference level graph builder (digTestLevelGraph.h).
add_library(DIGTestSupport STATIC digTestMeshes.cxx digTestTopology.cxx digTestChain.cxx
  digTestGeodesicBFS.cxx digTestLevelGraph.cxx)
target_include_directories(DIGTestSupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(DIGTestSupport PUBLIC DIG::Filters GTest::gtest VTK::CommonCore VTK::CommonDataModel
  VTK::FiltersCore VTK::FiltersSources VTK::FiltersGeneral VTK::ImagingCore VTK::CommonTransforms)
find_package(ZLIB REQUIRED) # digtest::StoredGzip's checksum
target_link_libraries(DIGTestSupport PRIVATE ZLIB::ZLIB)
target_compile_definitions(DIGTestSupport PUBLIC "DIG_DATA_DIR=\"${PROJECT_SOURCE_DIR}/Data\""
  "DIG_TESTING_DATA_DIR=\"${PROJECT_SOURCE_DIR}/Testing/Data\"")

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
dig_add_test(TestSimplePoint TestSimplePoint.cxx)
dig_add_test(TestTopologyRepair TestTopologyRepair.cxx)
dig_add_test(TestResolutionSearch TestResolutionSearch.cxx)

# Readers and writers the test-support meshes need (ReadMesh, MakeDataMeshes, TestMeshes).
target_link_libraries(DIGTestSupport PUBLIC VTK::IOXML VTK::IOGeometry VTK::IOPLY VTK::IOLegacy
  DIGApplication) # ReadMesh: dig's own readers

# Regenerates Data/mug.vtp, Data/icosahedron.vtp and Data/torus.stl; run by hand, not by ctest.
add_executable(MakeDataMeshes MakeDataMeshes.cxx)
target_link_libraries(MakeDataMeshes PRIVATE DIGTestSupport)

dig_add_test(TestMeshes TestMeshes.cxx)
dig_add_test(TestPipeline TestPipeline.cxx LIBRARIES VTK::IOXML VTK::IOGeometry)
# The GeodesicBFS tests by suite: the algorithm against a brute-force BFS, Lemma 3, the filter.
dig_add_test(TestGeodesicBFS TestGeodesicBFS.cxx)
dig_add_test(TestGeodesicBFSLemma3 TestGeodesicBFSLemma3.cxx)
dig_add_test(TestGeodesicBFSFilter TestGeodesicBFSFilter.cxx)
# The DIGExtract tests share the handle shapes (implicit surfaces).
add_library(DIGExtractTestSupport STATIC digHandleShapes.cxx)
target_link_libraries(DIGExtractTestSupport PUBLIC DIGTestSupport)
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
target_sources(DIGTestSupport PRIVATE digTestVolumes.cxx)
dig_add_test(TestObjectSurface TestObjectSurface.cxx)
add_executable(MakeDataVolumes MakeDataVolumes.cxx) # regenerates Data/labels.vti; run by hand
target_link_libraries(MakeDataVolumes PRIVATE DIGTestSupport)
dig_add_test(TestVolumeInput TestVolumeInput.cxx LIBRARIES DIGApplication VTK::IOImage)

# dig::GatherPolyData and friends (Filters/digParallel.h): serially (no controller, dummy
# controller) and on 2 MPI ranks (mpiexec; OpenMPI refuses root without the two variables).
# ParaView's VTK and Debian's have MPI; a VTK without it skips both tests.
if (TARGET VTK::ParallelMPI AND TARGET MPI::MPI_C)
  dig_add_test(TestParallelGather TestParallelGather.cxx
    LIBRARIES VTK::ParallelCore VTK::ParallelMPI)
  find_program(DIG_MPIEXEC NAMES mpiexec mpirun)
  if (DIG_MPIEXEC)
    add_test(NAME TestParallelGatherMPI
      COMMAND "${DIG_MPIEXEC}" --oversubscribe -n 2 "$<TARGET_FILE:TestParallelGather>" --mpi)
    set_tests_properties(TestParallelGatherMPI PROPERTIES LABELS "mpi" TIMEOUT 300
      ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;VTK_SMP_BACKEND_IN_USE=STDThread")
  endif ()
else ()
  message(STATUS "DIG: the VTK found has no MPI (VTK::ParallelMPI): no TestParallelGather")
endif ()

# dig's mesh readers (Applications/digMeshReader.h): formats, exact cells, broken files.
dig_add_test(TestMeshReaders TestMeshReaders.cxx
  LIBRARIES DIGApplication VTK::IOLegacy VTK::IOXML VTK::IOGeometry VTK::IOPLY VTK::FiltersCore)
# The filters on bad input: missing points, no memory, scale factor, NaN seed, abort, one error.
dig_add_test(TestRobustness TestRobustness.cxx LIBRARIES DIGApplication)
# Fuzz test: dig's readers and chain on thousands of corrupted copies of the shipped meshes,
# seeded, 40 s (longer on a loaded machine, until 2000 cases ran); no crash, no hang, a clear
# error or a result (TestFuzzMeshes.cxx).
add_executable(TestFuzzMeshes TestFuzzMeshes.cxx)
target_link_libraries(TestFuzzMeshes PRIVATE DIGTestSupport DIGApplication VTK::FiltersCore)
add_test(NAME TestFuzzMeshes COMMAND TestFuzzMeshes --seconds 40 --minimum-cases 2000)
set_tests_properties(TestFuzzMeshes PROPERTIES LABELS "fuzz" TIMEOUT 240
  ENVIRONMENT "VTK_SMP_BACKEND_IN_USE=STDThread" FAIL_REGULAR_EXPRESSION "FAIL:")
# Plugin/DIGFilters.xml's ranges against the classes' clamps.
dig_add_test(TestPropertyRanges TestPropertyRanges.cxx LIBRARIES VTK::IOXMLParser)
target_compile_definitions(TestPropertyRanges PRIVATE
  "DIG_PLUGIN_XML=\"${PROJECT_SOURCE_DIR}/Plugin/DIGFilters.xml\"")
