# dig: the whole chain from the command line (the README's main job).
add_executable(dig dig.cxx)
target_link_libraries(dig PRIVATE DIG::Filters VTK::IOXML VTK::IOGeometry VTK::IOPLY VTK::CommonCore)
install(TARGETS dig RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
# dig's volume input (readers, options, the ObjectSurface stage), apart from dig.cxx.
add_library(DIGVolumeInput STATIC digVolumeInput.cxx)
target_include_directories(DIGVolumeInput PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(DIGVolumeInput PUBLIC DIG::Filters VTK::IOImage VTK::IOXML VTK::CommonCore)
target_link_libraries(dig PRIVATE DIGVolumeInput)
