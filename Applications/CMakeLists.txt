# dig: the whole chain from the command line (the README's main job).
add_executable(dig dig.cxx)
target_link_libraries(dig PRIVATE DIG::Filters VTK::IOXML VTK::IOGeometry VTK::IOPLY VTK::CommonCore)
install(TARGETS dig RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
