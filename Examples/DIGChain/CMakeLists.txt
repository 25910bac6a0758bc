# An outside project that uses the installed DIG suite, built with ParaView or with VTK alone:
#   cmake -S . -B build -G Ninja -DCMAKE_PREFIX_PATH=<DIG install prefix>
#   cmake --build build && build/dig_chain mug.vtp
cmake_minimum_required(VERSION 3.16)
# C as well as CXX: find_package(DIG) finds ParaView or VTK, whose HDF5 and MPI lookups compile
# C tests.
project(DIGChain LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif ()

# DIG first: it finds the VTK (or ParaView) it was built with, and the VTK modules this program
# reads meshes with come from that same VTK.
find_package(DIG REQUIRED)
find_package(VTK REQUIRED COMPONENTS IOXML IOGeometry)

add_executable(dig_chain main.cxx)
target_link_libraries(dig_chain PRIVATE DIG::Filters VTK::IOXML VTK::IOGeometry)
