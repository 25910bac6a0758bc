# Benchmarks: executables run by hand, never by ctest (the CI runs `ctest --label-exclude
# benchmark`; nothing here is a test).
# What the benchmark programs share (timing, peak memory, process isolation, meshes, machine).
add_library(DIGBenchmarkSupport STATIC digBenchmarkSupport.cxx)
target_include_directories(DIGBenchmarkSupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(DIGBenchmarkSupport PUBLIC DIGTestSupport)

add_executable(BenchmarkGeodesicBFS BenchmarkGeodesicBFS.cxx)
target_link_libraries(BenchmarkGeodesicBFS PRIVATE DIGTestSupport)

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

# BenchmarkObjectSurface: a 512^3 label volume from the image to the DIGs and the genus
# (ObjectSurface -> GeodesicBFS -> DIGExtract), 1 and 2 threads, times and memory (run by hand).
add_executable(BenchmarkObjectSurface BenchmarkObjectSurface.cxx)
target_link_libraries(BenchmarkObjectSurface PRIVATE DIGTestSupport)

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
