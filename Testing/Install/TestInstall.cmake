# cmake -P TestInstall.cmake (variables from Testing/Install/CMakeLists.txt):
#  1. cmake --install the build into WORK_DIR/stage, then move it to WORK_DIR/prefix: everything
#     installed must be relative to its prefix;
#  2. check the files the package promises, and that no CMake file or RUNPATH names the build;
#  3. configure, build and run Examples/DIGChain against the moved prefix (find_package(DIG)) on
#     Data/mug.vtp: the topology table must say Genus 1;
#  4. the installed dig starts, and pvpython loads the installed plugin and runs a filter.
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
get_filename_component(plugin_dir "${PLUGIN_PATH}" DIRECTORY)
file(GLOB class_headers RELATIVE "${DIG_SOURCE_DIR}/Filters" "${DIG_SOURCE_DIR}/Filters/vtk*.h")
set(expected
  bin/dig
  "${PLUGIN_PATH}"
  "${plugin_dir}/${FILTERS_LIBRARY}"
  "${plugin_dir}/../dig.plugins.xml"
  lib/cmake/DIG/DIGConfig.cmake
  lib/cmake/DIG/DIGConfigVersion.cmake
  include/DIG_plugins/DIGFiltersModule.h
  include/DIG_plugins/digVoxelSet.h
  include/DIG_plugins/digDIGExtract.h)
foreach (header IN LISTS class_headers)
  list(APPEND expected "include/DIG_plugins/${header}")
endforeach ()
foreach (file IN LISTS expected)
  if (NOT EXISTS "${prefix}/${file}")
    message(FATAL_ERROR "not installed: ${file}")
  endif ()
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
  foreach (file IN ITEMS bin/dig "${PLUGIN_PATH}" "${plugin_dir}/${FILTERS_LIBRARY}")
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

# 4. The installed dig and plugin (no semicolons in the Python: CMake would split the argument).
run("installed dig --help" "${prefix}/bin/dig" --help)
if (PVPYTHON)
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
else ()
  message(STATUS "pvpython not found: the plugin load is not checked")
endif ()

string(TIMESTAMP end "%s")
math(EXPR seconds "${end} - ${start}")
message(STATUS "TestInstall passed in ${seconds} s")
