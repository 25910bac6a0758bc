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

# --- Install and packaging -----------------------------------------------------------------------
# paraview_plugin_build above installs the module (library in the plugin folder, headers under
# include/DIG_plugins, the DIG and DIGPlugins exports) and the plugin (DIG.so, dig.plugins.xml);
# this adds the package files that find_package(DIG) reads, and dig's relative RPATH.
include(CMakePackageConfigHelpers)
set(DIG_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/DIG")
set(DIG_PLUGIN_DIR
  "${CMAKE_INSTALL_LIBDIR}/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins/DIG")
set(DIG_PARAVIEW_VERSION "${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}")
set(DIG_PLUGIN_PATH "${DIG_PLUGIN_DIR}/DIG${CMAKE_SHARED_MODULE_SUFFIX}")
file(RELATIVE_PATH DIG_CONFIG_TO_PREFIX "/prefix/${DIG_INSTALL_CMAKEDIR}" "/prefix")
# Written next to the build tree's own exports, so the build folder is a usable DIG_DIR as well.
configure_file(cmake/DIGConfig.cmake.in "${CMAKE_BINARY_DIR}/${DIG_INSTALL_CMAKEDIR}/DIGConfig.cmake"
  @ONLY)
write_basic_package_version_file("${CMAKE_BINARY_DIR}/${DIG_INSTALL_CMAKEDIR}/DIGConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES
    "${CMAKE_BINARY_DIR}/${DIG_INSTALL_CMAKEDIR}/DIGConfig.cmake"
    "${CMAKE_BINARY_DIR}/${DIG_INSTALL_CMAKEDIR}/DIGConfigVersion.cmake"
  DESTINATION "${DIG_INSTALL_CMAKEDIR}")
# libDIGFilters.so lives in the plugin folder; the installed dig finds it relative to itself.
file(RELATIVE_PATH _dig_bin_to_plugin "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${DIG_PLUGIN_DIR}")
set_property(TARGET dig PROPERTY INSTALL_RPATH "$ORIGIN/${_dig_bin_to_plugin}")

if (BUILD_TESTING)
  include(CTest)
  enable_testing()
  add_subdirectory(Testing)
endif ()
