# cmake -P TestInstall.cmake (variables from Testing/Install/CMakeLists.txt):
#  1. cmake --install the build into WORK_DIR/stage, then move it to WORK_DIR/prefix: everything
#     installed must be relative to its prefix;
#  2. check the files the package promises, that every installed header's includes are installed,
#     and that no CMake file or RUNPATH names the build;
#  3. configure, build and run Examples/DIGChain against the moved prefix (find_package(DIG)) on
#     Data/mug.vtp: the topology table must say Genus 1;
#  4. the installed dig starts; with the plugin, pvpython loads the installed plugin and runs a
#     filter; with the Python package, VTK's Python imports the installed dig and runs a filter.
# MODULE_LIBDIR and HEADERS_DIR say where the configuration installs the module; PLUGIN_PATH is
# empty without the plugin, PYTHON_DIR without the Python package.
cmake_minimum_required(VERSION 3.16)

# run(<what> <command>...): runs the command, fails the test with its output if it fails.
function (run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if (NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif ()
  set(run_output "${out}" PARENT_SCOPE)
endfunction ()

string(TIMESTAMP start "%s")
set(stage "${WORK_DIR}/stage")
set(prefix "${WORK_DIR}/prefix")
file(REMOVE_RECURSE "${WORK_DIR}")

# 1. Install, then move the tree.
run("cmake --install" "${CMAKE_COMMAND}" --install "${DIG_BINARY_DIR}" --prefix "${stage}")
file(RENAME "${stage}" "${prefix}")
message(STATUS "installed to ${stage}, moved to ${prefix}")

# 2. What the package promises.
file(GLOB class_headers RELATIVE "${DIG_SOURCE_DIR}/Filters" "${DIG_SOURCE_DIR}/Filters/vtk*.h")
set(expected
  bin/dig
  "${MODULE_LIBDIR}/${FILTERS_LIBRARY}"
  lib/cmake/DIG/DIGConfig.cmake
  lib/cmake/DIG/DIGConfigVersion.cmake
  lib/cmake/DIG/DIG-targets.cmake
  "${HEADERS_DIR}/DIGFiltersModule.h"
  "${HEADERS_DIR}/digVoxelSet.h"
  "${HEADERS_DIR}/digDIGExtract.h")
foreach (header IN LISTS class_headers)
  list(APPEND expected "${HEADERS_DIR}/${header}")
endforeach ()
set(binaries bin/dig "${MODULE_LIBDIR}/${FILTERS_LIBRARY}")
if (PLUGIN_PATH)
  get_filename_component(plugin_dir "${PLUGIN_PATH}" DIRECTORY)
  list(APPEND expected "${PLUGIN_PATH}" "${plugin_dir}/../dig.plugins.xml")
  list(APPEND binaries "${PLUGIN_PATH}")
endif ()
if (PYTHON_DIR)
  list(APPEND expected "${PYTHON_DIR}/dig/__init__.py" "${PYTHON_DIR}/dig/${PYTHON_MODULE}")
  list(APPEND binaries "${PYTHON_DIR}/dig/${PYTHON_MODULE}")
endif ()
foreach (file IN LISTS expected)
  if (NOT EXISTS "${prefix}/${file}")
    message(FATAL_ERROR "not installed: ${file}")
  endif ()
endforeach ()
# Compile-closed: every header of the module that an installed header includes is installed too.
file(GLOB installed_headers "${prefix}/${HEADERS_DIR}/*.h")
foreach (header IN LISTS installed_headers)
  file(STRINGS "${header}" includes REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]")
  foreach (line IN LISTS includes)
    string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*[<\"]([^>\"]+)[>\"].*" "\\1" included "${line}")
    if (EXISTS "${DIG_SOURCE_DIR}/Filters/${included}" AND
        NOT EXISTS "${prefix}/${HEADERS_DIR}/${included}")
      get_filename_component(name "${header}" NAME)
      message(FATAL_ERROR "the installed ${name} includes ${included}, which is not installed")
    endif ()
  endforeach ()
endforeach ()
file(GLOB cmake_files "${prefix}/lib/cmake/DIG/*.cmake")
foreach (file IN LISTS cmake_files)
  file(READ "${file}" text)
  foreach (path IN ITEMS "${DIG_BINARY_DIR}" "${DIG_SOURCE_DIR}" "${stage}")
    string(FIND "${text}" "${path}" at)
    if (NOT at EQUAL -1)
      message(FATAL_ERROR "${file} names ${path}: the installed package is not relocatable")
    endif ()
  endforeach ()
endforeach ()
find_program(READELF readelf)
if (READELF)
  foreach (file IN LISTS binaries)
    run("readelf ${file}" "${READELF}" -d "${prefix}/${file}")
    string(REGEX MATCH "(RUN|R)PATH\\)[^[]*(\\[[^]]*\\])" rpath "${run_output}")
    set(rpath "${CMAKE_MATCH_2}")
    message(STATUS "${file}: ${rpath}")
    string(FIND "${rpath}" "${DIG_BINARY_DIR}" at)
    if (NOT at EQUAL -1)
      message(FATAL_ERROR "${file} has a build-tree RUNPATH: ${rpath}")
    endif ()
  endforeach ()
endif ()

# 3. The example project, against the moved prefix only.
set(example "${WORK_DIR}/example")
run("configuring Examples/DIGChain" "${CMAKE_COMMAND}"
  -S "${DIG_SOURCE_DIR}/Examples/DIGChain" -B "${example}" -G "${GENERATOR}"
  "-DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM}"
  "-DCMAKE_C_COMPILER=${C_COMPILER}" "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}"
  "-DCMAKE_BUILD_TYPE=${BUILD_TYPE}" "-DCMAKE_PREFIX_PATH=${prefix}")
file(STRINGS "${example}/CMakeCache.txt" dig_dir REGEX "^DIG_DIR:")
if (NOT dig_dir STREQUAL "DIG_DIR:PATH=${prefix}/lib/cmake/DIG")
  message(FATAL_ERROR "the example found DIG elsewhere: ${dig_dir}")
endif ()
run("building Examples/DIGChain" "${CMAKE_COMMAND}" --build "${example}")
run("dig_chain" "${example}/dig_chain" "${DIG_SOURCE_DIR}/Data/mug.vtp")
message(STATUS "dig_chain Data/mug.vtp:\n${run_output}")
if (NOT run_output MATCHES "\n  Genus +1\n")
  message(FATAL_ERROR "dig_chain did not find genus 1 on the mug")
endif ()

# 4. The installed dig, plugin and Python package (no semicolons in the Python: CMake would split
# the argument).
run("installed dig --help" "${prefix}/bin/dig" --help)
if (PLUGIN_PATH AND PVPYTHON)
  run("pvpython LoadPlugin" "${PVPYTHON}" -c "
from paraview.simple import *
path = r'${prefix}/${PLUGIN_PATH}'
LoadPlugin(path, remote=False, ns=globals())
for name in ('NaiveVoxelize', 'GracefulRepair', 'VoxelTopology', 'GeodesicBFS', 'DIGExtract'):
    assert name in globals(), name + ' missing after LoadPlugin'
voxels = NaiveVoxelize(Input=Sphere(), Resolution=32)
voxels.UpdatePipeline()
cells = voxels.GetDataInformation().GetNumberOfCells()
assert cells > 0, 'NaiveVoxelize gave no voxels'
print('pvpython loaded', path, 'and ran NaiveVoxelize on a sphere:', cells, 'cells')
")
  message(STATUS "${run_output}")
elseif (PLUGIN_PATH)
  message(STATUS "pvpython not found: the plugin load is not checked")
endif ()
if (PYTHON_DIR)
  # The installed package alone: the build's dig is not on the path, VTK's Python modules are.
  set(ENV{PYTHONPATH} "${prefix}/${PYTHON_DIR}:${VTK_PYTHONPATH}")
  run("import the installed dig" "${PYTHON}" -c "
import dig
from vtkmodules.vtkFiltersSources import vtkSphereSource
assert dig.__file__.startswith(r'${prefix}/'), 'imported ' + dig.__file__
sphere = vtkSphereSource()
voxelize = dig.vtkNaiveVoxelize()
voxelize.SetInputConnection(sphere.GetOutputPort())
voxelize.SetResolution(32)
voxelize.SetOutputType(dig.vtkNaiveVoxelize.VOXEL_LIST)
voxelize.Update()
voxels = voxelize.GetOutput().GetNumberOfPoints()
assert voxels > 0, 'vtkNaiveVoxelize gave no voxels'
print('python imported', dig.__file__, 'and ran vtkNaiveVoxelize on a sphere:', voxels, 'voxels')
")
  message(STATUS "${run_output}")
endif ()

string(TIMESTAMP end "%s")
math(EXPR seconds "${end} - ${start}")
message(STATUS "TestInstall passed in ${seconds} s")
