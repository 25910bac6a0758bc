# The VTK module of the suite: plain C++ algorithms (dig*) and the VTK filters (vtk*) that call them.
set(classes
  vtkDIGExtract
  vtkGeodesicBFS
  vtkGracefulRepair
  vtkNaiveVoxelize
  vtkObjectSurface
  vtkVoxelTopology)

set(sources
  digCollectVoxels.cxx
  digDIGCurves.cxx
  digDIGExtract.cxx
  digGeodesicBFS.cxx
  digGracefulRepair.cxx
  digHandleLoops.cxx
  digLevelGraph.cxx
  digMemory.cxx
  digMeshInput.cxx
  digMeshTopology.cxx
  digNaiveVoxelize.cxx
  digObjectSurface.cxx
  digParallel.cxx
  digPipelineHelpers.cxx
  digRegionLocator.cxx
  digResolutionSearch.cxx
  digTopologyRepair.cxx
  digTriangleSoup.cxx
  digVoxelDataIO.cxx
  digVoxelSet.cxx
  digVoxelTopology.cxx)

# Plain C++ headers, not wrapped for ParaView's client-server layer. Installed: what a C++ user
# of the algorithms calls, the dig::X class behind each vtkX filter and the types of their
# signatures, and nothing an installed header does not include (TestInstall checks that every
# installed header's includes are installed too). The array names (digNames.h) and the OutputType
# values (digVoxelOutput.h) come along, for reading the filters' outputs.
set(headers
  digDIGExtract.h
  digGeodesicBFS.h
  digGracefulRepair.h
  digHandleLoops.h
  digLevelGraph.h
  digMemory.h
  digMeshTopology.h
  digNaiveVoxelize.h
  digNames.h
  digObjectSurface.h
  digProgressHooks.h
  digResolutionSearch.h
  digSetMacros.h
  digTopologyRepair.h
  digTriangleRaster.h
  digTriangleSoup.h
  digVoxelOutput.h
  digVoxelSet.h
  digVoxelTopology.h)

# Not installed: the algorithms' own building blocks, and the bridges between the algorithms and
# VTK's data objects and pipeline that the vtkX filters use.
set(private_headers
  digCollectVoxels.h
  digDIGCurves.h
  digDisjointSets.h
  digFixedChunks.h
  digMeshInput.h
  digNeighborCells.h
  digParallel.h
  digPipelineHelpers.h
  digPointCoordinates.h
  digRegionLocator.h
  digSimplePoint.h
  digTileMask.h
  digVoxelDataIO.h)

vtk_module_add_module(DIG::Filters
  CLASSES ${classes}
  SOURCES ${sources}
  NOWRAP_HEADERS ${headers}
  PRIVATE_HEADERS ${private_headers})
