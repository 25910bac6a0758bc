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

# Plain C++ headers: installed, not wrapped for ParaView's client-server layer.
set(headers
  digCollectVoxels.h
  digDIGCurves.h
  digDIGExtract.h
  digDisjointSets.h
  digGeodesicBFS.h
  digGracefulRepair.h
  digHandleLoops.h
  digLevelGraph.h
  digMemory.h
  digMeshInput.h
  digMeshTopology.h
  digNaiveVoxelize.h
  digNames.h
  digObjectSurface.h
  digParallel.h
  digPipelineHelpers.h
  digPointCoordinates.h
  digProgressHooks.h
  digRegionLocator.h
  digResolutionSearch.h
  digSimplePoint.h
  digTileMask.h
  digTopologyRepair.h
  digTriangleRaster.h
  digTriangleSoup.h
  digVoxelDataIO.h
  digVoxelSet.h
  digVoxelTopology.h)

vtk_module_add_module(DIG::Filters
  CLASSES ${classes}
  SOURCES ${sources}
  NOWRAP_HEADERS ${headers})
