# Benchmarks: executables run by hand (see each source's header and RESULTS.md). Each also has a
# ctest entry, <program>.Smoke, that runs it on a tiny case to show it still runs: labelled
# benchmark, so that `ctest --label-exclude benchmark` (setup.sh test, the CI) leaves them out
# and `ctest -L benchmark` runs them.
function (dig_add_benchmark_smoke program)
  cmake_parse_arguments(arg "" "FAIL_REGULAR_EXPRESSION" "" ${ARGN})
  add_test(NAME ${program}.Smoke COMMAND ${program} ${arg_UNPARSED_ARGUMENTS})
  set_tests_properties(${program}.Smoke PROPERTIES LABELS "benchmark" TIMEOUT 300
    ENVIRONMENT "VTK_SMP_BACKEND_IN_USE=STDThread")
  if (arg_FAIL_REGULAR_EXPRESSION)
    set_tests_properties(${program}.Smoke PROPERTIES
      FAIL_REGULAR_EXPRESSION "${arg_FAIL_REGULAR_EXPRESSION}")
  endif ()
endfunction ()

# What the benchmark programs share (timing, peak memory, process isolation, meshes, machine).
add_library(DIGBenchmarkSupport STATIC digBenchmarkSupport.cxx)
target_include_directories(DIGBenchmarkSupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(DIGBenchmarkSupport PUBLIC DIGTestSupport)

add_executable(BenchmarkGeodesicBFS BenchmarkGeodesicBFS.cxx)
target_link_libraries(BenchmarkGeodesicBFS PRIVATE DIGBenchmarkSupport)
dig_add_benchmark_smoke(BenchmarkGeodesicBFS 5 32 64 32) # runs, Resolution, torus nu, nv

# BenchmarkVoxelize: the DIG voxelization and whole chain against vtkVoxelModeller and, where the
# VTK in use has the ImagingStencil module, vtkPolyDataToImageStencil, on the same grid (run by
# hand; see the source's header and RESULTS.md). ParaView 5.11's VTK has no ImagingStencil: the
# stencil is then skipped.
# Its parts: the runs (digVoxelizeRuns), process isolation and raw results (digVoxelizeIsolation),
# the Markdown report (digVoxelizeReport).
add_executable(BenchmarkVoxelize BenchmarkVoxelize.cxx digVoxelizeRuns.cxx digVoxelizeIsolation.cxx
  digVoxelizeReport.cxx)
target_link_libraries(BenchmarkVoxelize PRIVATE DIGBenchmarkSupport VTK::ImagingHybrid VTK::ImagingCore)
if (TARGET VTK::ImagingStencil)
  target_link_libraries(BenchmarkVoxelize PRIVATE VTK::ImagingStencil)
  target_compile_definitions(BenchmarkVoxelize PRIVATE DIG_BENCHMARK_HAVE_STENCIL=1)
endif ()
# A configuration that fails or is refused is reported so (the program itself exits 0).
dig_add_benchmark_smoke(BenchmarkVoxelize --meshes sphere-2k --resolutions 16 --runs 2 --threads 1
  FAIL_REGULAR_EXPRESSION "failed|refused")

# BenchmarkObjectSurface: a 512^3 label volume from the image to the DIGs and the genus
# (ObjectSurface -> GeodesicBFS -> DIGExtract), 1 and 2 threads, times and memory (run by hand).
add_executable(BenchmarkObjectSurface BenchmarkObjectSurface.cxx)
target_link_libraries(BenchmarkObjectSurface PRIVATE DIGBenchmarkSupport)
dig_add_benchmark_smoke(BenchmarkObjectSurface --size 32 --runs 1 --threads 1)

# BenchmarkSurfaceVoxelizers: NaiveVoxelize (plain and filter) against the CPU conservative
# surface rule and, where Debian's libopenvdb-dev is installed, OpenVDB, on the same lattice.
add_executable(BenchmarkSurfaceVoxelizers BenchmarkSurfaceVoxelizers.cxx)
target_link_libraries(BenchmarkSurfaceVoxelizers PRIVATE DIGBenchmarkSupport)
# Found by its header and libraries: Debian's FindOpenVDB.cmake stops the configure when
# Boost.Iostreams is missing, and this dependency must stay optional.
find_path(DIG_OPENVDB_INCLUDE_DIR openvdb/openvdb.h)
find_path(DIG_IMATH_INCLUDE_DIR Imath/half.h)
find_library(DIG_OPENVDB_LIBRARY openvdb)
find_library(DIG_TBB_LIBRARY tbb)
if (DIG_OPENVDB_INCLUDE_DIR AND DIG_IMATH_INCLUDE_DIR AND DIG_OPENVDB_LIBRARY AND DIG_TBB_LIBRARY)
  target_include_directories(BenchmarkSurfaceVoxelizers PRIVATE "${DIG_OPENVDB_INCLUDE_DIR}"
    "${DIG_IMATH_INCLUDE_DIR}/Imath")
  target_link_libraries(BenchmarkSurfaceVoxelizers PRIVATE "${DIG_OPENVDB_LIBRARY}" "${DIG_TBB_LIBRARY}")
  target_compile_definitions(BenchmarkSurfaceVoxelizers PRIVATE DIG_BENCHMARK_HAVE_OPENVDB=1)
  message(STATUS "DIG: BenchmarkSurfaceVoxelizers measures OpenVDB too (${DIG_OPENVDB_LIBRARY})")
else ()
  message(STATUS "DIG: BenchmarkSurfaceVoxelizers without OpenVDB (no libopenvdb-dev)")
endif ()
dig_add_benchmark_smoke(BenchmarkSurfaceVoxelizers --meshes sphere-2k --resolutions 32 --runs 2
  --threads 1 FAIL_REGULAR_EXPRESSION "failed")

# BenchmarkVoxelTopology: dig::VoxelTopology's parts on a million-voxel ball shell, timed (run
# by hand); it exits 1 when the topology is wrong.
add_executable(BenchmarkVoxelTopology BenchmarkVoxelTopology.cxx)
target_link_libraries(BenchmarkVoxelTopology PRIVATE DIGBenchmarkSupport)
dig_add_benchmark_smoke(BenchmarkVoxelTopology --radius 20)
