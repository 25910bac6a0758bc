cmake_minimum_required(VERSION 3.16)
# C as well as CXX: ParaView's HDF5 lookup compiles a C test.
project(DIG VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

find_package(ParaView 5.11 REQUIRED)

include(GNUInstallDirs)
set(BUILD_SHARED_LIBS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

option(BUILD_TESTING "Build the DIG tests" ON)

# The plugin folder must not be the top-level source folder (paraview_plugin_build adds it as a
# subdirectory), so the scanned file is Plugin/paraview.plugin, a link to the top-level one that
# the layout asks for: one source of truth.
set("_paraview_plugin_default_DIG" ON)
paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS dig_plugins
  REQUIRES_MODULES dig_required_modules)
foreach (module IN LISTS dig_required_modules)
  if (NOT TARGET "${module}")
    message(FATAL_ERROR "The DIG plugin needs ${module}, which this ParaView does not provide.")
  endif ()
endforeach ()

paraview_plugin_build(
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
  PLUGINS_FILE_NAME "dig.plugins.xml"
  PLUGINS ${dig_plugins}
  TARGET DIG_plugins
  INSTALL_EXPORT DIGPlugins
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/DIG")

add_subdirectory(Applications)

if (BUILD_TESTING)
  include(CTest)
  enable_testing()
  add_subdirectory(Testing)
endif ()
