# An outside project that uses the installed DIG suite:
#   cmake -S . -B build -G Ninja -DCMAKE_PREFIX_PATH=<DIG install prefix>
#   cmake --build build && build/dig_chain mug.vtp
cmake_minimum_required(VERSION 3.16)
# C as well as CXX: find_package(DIG) finds ParaView, whose HDF5 lookup compiles a C test.
project(DIGChain LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif ()

find_package(DIG REQUIRED)

add_executable(dig_chain main.cxx)
# DIG::Filters brings ParaView's VTK core; the readers come from VTK's IO modules.
target_link_libraries(dig_chain PRIVATE DIG::Filters VTK::IOXML VTK::IOGeometry)
