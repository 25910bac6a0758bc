# What dig is made of, in a library of its own so that the tests drive the same readers and the
# same chain in process: the mesh readers (digMeshReader), the volume input (digVolumeInput:
# readers, options, the ObjectSurface stage), VTK's messages collected (digMessages), the chain
# and the worth of its topology table (digChain).
add_library(DIGApplication STATIC digChain.cxx digMeshReader.cxx digMessages.cxx
  digVolumeInput.cxx)
target_include_directories(DIGApplication PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
# zlib (Debian's zlib1g-dev): compressed volumes are inflated to check their length.
find_package(ZLIB REQUIRED)
target_link_libraries(DIGApplication
  PUBLIC DIG::Filters VTK::CommonCore VTK::CommonDataModel
  PRIVATE VTK::IOXML VTK::IOLegacy VTK::IOImage VTK::FiltersGeometry ZLIB::ZLIB)
set_property(TARGET DIGApplication PROPERTY POSITION_INDEPENDENT_CODE ON)

# dig: the whole chain from the command line (the README's main job).
add_executable(dig dig.cxx)
target_link_libraries(dig PRIVATE DIGApplication DIG::Filters VTK::IOXML VTK::CommonCore)
install(TARGETS dig RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
