cmake_minimum_required(VERSION 3.16)
# C as well as CXX: ParaView's HDF5 lookup and VTK's MPI lookup compile C tests.
project(DIG VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

include(GNUInstallDirs)
set(BUILD_SHARED_LIBS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

option(BUILD_TESTING "Build the DIG tests" ON)

# Two configurations of one source tree. With ParaView 5.11: the plugin, the module DIG::Filters
# inside it, dig, the Python package and every test. With VTK alone (9.1 or later,
# DIG_BUILD_PLUGIN OFF): the same without the plugin and its pvpython/GUI tests. Left unset,
# DIG_BUILD_PLUGIN follows whether ParaView is found; set ON, ParaView is required.
if (NOT DEFINED DIG_BUILD_PLUGIN)
  find_package(ParaView 5.11 QUIET)
  set(dig_plugin_default "${ParaView_FOUND}")
  if (NOT ParaView_FOUND)
    message(STATUS "DIG: ParaView 5.11 not found (ParaView_DIR=${ParaView_DIR}): "
      "DIG_BUILD_PLUGIN defaults to OFF")
  endif ()
endif ()
option(DIG_BUILD_PLUGIN "Build the ParaView plugin and its pvpython/GUI tests (needs ParaView 5.11)"
  "${dig_plugin_default}")

# The VTK modules the suite links: the module's own (Filters/vtk.module), dig's readers, and the
# tests' and benchmarks' sources and filters.
set(dig_vtk_components
  CommonCore CommonDataModel CommonExecutionModel CommonMisc FiltersCore ParallelCore
  IOXML IOGeometry IOPLY IOImage)
set(dig_vtk_optional_components Python)
if (BUILD_TESTING)
  list(APPEND dig_vtk_components
    CommonTransforms FiltersGeneral FiltersSources ImagingCore ImagingHybrid)
  list(APPEND dig_vtk_optional_components ParallelMPI ImagingStencil)
endif ()

if (DIG_BUILD_PLUGIN)
  if (NOT ParaView_FOUND)
    find_package(ParaView 5.11 REQUIRED)
  endif ()
  # ParaView's config finds its own VTK (lib/cmake/paraview-5.11/vtk) with every component.
  message(STATUS "DIG: ParaView ${ParaView_VERSION} (VTK ${VTK_VERSION}): building the plugin, "
    "the module DIG::Filters, dig and all tests")
else ()
  find_package(VTK 9.1 QUIET
    COMPONENTS ${dig_vtk_components}
    OPTIONAL_COMPONENTS ${dig_vtk_optional_components})
  if (NOT VTK_FOUND)
    message(FATAL_ERROR "DIG: VTK 9.1 or later not found (VTK_DIR=${VTK_DIR}). Set VTK_DIR to the "
      "folder of vtk-config.cmake: Debian's libvtk9-dev has /usr/lib/<arch>/cmake/vtk-9.1, "
      "ParaView 5.11 ships its VTK's in <prefix>/lib/<arch>/cmake/paraview-5.11/vtk.\n"
      "${VTK_NOT_FOUND_MESSAGE}")
  endif ()
  message(STATUS "DIG: VTK ${VTK_VERSION} alone (${VTK_DIR}), DIG_BUILD_PLUGIN OFF: building the "
    "module DIG::Filters, dig, the C++ tests and benchmarks; no ParaView plugin, no pvpython or "
    "GUI tests")
endif ()

# The Python package `dig` (vtk_module_wrap_python) wherever the VTK found wraps Python.
if (VTK_WRAP_PYTHON AND Python3_EXECUTABLE)
  set(dig_python_default ON)
else ()
  set(dig_python_default OFF)
endif ()
option(DIG_WRAP_PYTHON "Build the Python package dig for VTK's Python (vtkmodules)"
  "${dig_python_default}")
if (DIG_WRAP_PYTHON AND NOT (VTK_WRAP_PYTHON AND Python3_EXECUTABLE))
  message(FATAL_ERROR "DIG_WRAP_PYTHON: the VTK found (${VTK_DIR}) has no Python wrapping, or "
    "its Python (VTK's Python component) was not found")
endif ()
if (NOT DIG_WRAP_PYTHON)
  message(STATUS "DIG: no Python package dig (VTK_WRAP_PYTHON ${VTK_WRAP_PYTHON})")
endif ()

set(DIG_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/DIG")
if (DIG_BUILD_PLUGIN)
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

  set(DIG_PARAVIEW_VERSION "${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}")
  set(DIG_PLUGIN_DIR "${CMAKE_INSTALL_LIBDIR}/paraview-${DIG_PARAVIEW_VERSION}/plugins/DIG")
  set(DIG_PLUGIN_PATH "${DIG_PLUGIN_DIR}/DIG${CMAKE_SHARED_MODULE_SUFFIX}")
  # The plugin build puts the module's library in the plugin folder.
  set(DIG_MODULE_LIBDIR "${DIG_PLUGIN_DIR}")
  set(DIG_HEADERS_DIR "${CMAKE_INSTALL_INCLUDEDIR}/DIG_plugins")
  paraview_plugin_build(
    RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY_SUBDIRECTORY "paraview-${DIG_PARAVIEW_VERSION}/plugins"
    PLUGINS_FILE_NAME "dig.plugins.xml"
    PLUGINS ${dig_plugins}
    TARGET DIG_plugins
    INSTALL_EXPORT DIGPlugins
    CMAKE_DESTINATION "${DIG_INSTALL_CMAKEDIR}")
else ()
  # The module alone, built and exported (DIG-targets.cmake) as paraview_plugin_build would.
  set(DIG_MODULE_LIBDIR "${CMAKE_INSTALL_LIBDIR}")
  set(DIG_HEADERS_DIR "${CMAKE_INSTALL_INCLUDEDIR}/DIG")
  vtk_module_scan(
    MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
    REQUEST_MODULES DIG::Filters
    PROVIDES_MODULES dig_modules
    REQUIRES_MODULES dig_required_modules
    HIDE_MODULES_FROM_CACHE ON)
  foreach (module IN LISTS dig_required_modules)
    if (NOT TARGET "${module}")
      message(FATAL_ERROR "DIG::Filters needs ${module}, which this VTK does not provide.")
    endif ()
  endforeach ()
  vtk_module_build(
    MODULES ${dig_modules}
    PACKAGE DIG
    INSTALL_EXPORT DIG
    HEADERS_DESTINATION "${DIG_HEADERS_DIR}"
    CMAKE_DESTINATION "${DIG_INSTALL_CMAKEDIR}")
endif ()

if (DIG_WRAP_PYTHON)
  add_subdirectory(Wrapping/Python)
endif ()

add_subdirectory(Applications)

# --- Install and packaging -----------------------------------------------------------------------
# The module's build (paraview_plugin_build or vtk_module_build above) installs the library, the
# headers and the DIG export (with the plugin: the DIGPlugins export, DIG.so, dig.plugins.xml);
# this adds the package files that find_package(DIG) reads, and dig's relative RPATH.
include(CMakePackageConfigHelpers)
set(DIG_VTK_VERSION "${VTK_MAJOR_VERSION}.${VTK_MINOR_VERSION}")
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
# The installed dig finds libDIGFilters.so relative to itself.
file(RELATIVE_PATH _dig_bin_to_module "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${DIG_MODULE_LIBDIR}")
set_property(TARGET dig PROPERTY INSTALL_RPATH "$ORIGIN/${_dig_bin_to_module}")

if (BUILD_TESTING)
  include(CTest)
  enable_testing()
  add_subdirectory(Testing)
endif ()
