# cmake -DFILTERS_DIR=<source>/Filters -P TestAlgorithmHeaders.cmake
# The algorithm layer (as TTK's base layer) is plain C++: every dig*.h header of Filters but the
# VTK bridges below includes no VTK header, directly or through another dig header (it includes
# no bridge). The one exception is the module's export header DIGFiltersModule.h, for
# DIGFILTERS_EXPORT; the only VTK header it brings is vtkABINamespace.h (macros only).
cmake_minimum_required(VERSION 3.16)

# The VTK side of Filters: the bridges to VTK's data objects and pipeline (digMeshInput,
# digVoxelDataIO, digPipelineHelpers, digPointCoordinates) and to its MPI controller
# (digParallel), and CollectVoxels (digCollectVoxels) and ForEachFixedChunk (digFixedChunks),
# templates over vtkSMPTools that sources share, and digSetMacros (a setter macro for the
# filters' headers). Only sources and other VTK-side headers include them.
set(bridges
  digCollectVoxels.h
  digFixedChunks.h
  digMeshInput.h
  digParallel.h
  digPipelineHelpers.h
  digPointCoordinates.h
  digSetMacros.h
  digVoxelDataIO.h)

foreach (bridge IN LISTS bridges)
  if (NOT EXISTS "${FILTERS_DIR}/${bridge}")
    message(FATAL_ERROR "the bridge ${bridge} is listed here but not in ${FILTERS_DIR}")
  endif ()
endforeach ()

file(GLOB headers RELATIVE "${FILTERS_DIR}" "${FILTERS_DIR}/dig*.h")
set(checked 0)
set(failures "")
foreach (header IN LISTS headers)
  if (header IN_LIST bridges)
    continue ()
  endif ()
  math(EXPR checked "${checked} + 1")
  file(STRINGS "${FILTERS_DIR}/${header}" includes REGEX "^[ \t]*#[ \t]*include")
  foreach (line IN LISTS includes)
    if (NOT line MATCHES "#[ \t]*include[ \t]*[<\"]([^>\"]+)[>\"]")
      continue ()
    endif ()
    set(included "${CMAKE_MATCH_1}")
    get_filename_component(name "${included}" NAME)
    if (name MATCHES "^vtk")
      string(APPEND failures "\n  ${header} includes the VTK header ${included}")
    elseif (name IN_LIST bridges)
      string(APPEND failures "\n  ${header} includes the VTK bridge ${included}")
    endif ()
  endforeach ()
endforeach ()

if (checked EQUAL 0)
  message(FATAL_ERROR "no algorithm header found in ${FILTERS_DIR}")
endif ()
if (failures)
  string(REPLACE ";" ", " bridge_names "${bridges}")
  message(FATAL_ERROR "algorithm headers that depend on VTK:${failures}\n"
    "Move the VTK part into a bridge (${bridge_names}), or list the header as a bridge here.")
endif ()
message(STATUS "${checked} algorithm headers include no VTK header")
