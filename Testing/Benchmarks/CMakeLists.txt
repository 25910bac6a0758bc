# Benchmarks: executables run by hand, never by ctest (the CI runs `ctest --label-exclude
# benchmark`; nothing here is a test).
add_executable(BenchmarkGeodesicBFS BenchmarkGeodesicBFS.cxx)
target_link_libraries(BenchmarkGeodesicBFS PRIVATE DIGTestSupport)
