# The VTK module of the suite: plain C++ algorithms (dig*) and the VTK filters (vtk*) that call them.
set(classes
  vtkDIGExtract
  vtkGeodesicBFS
  vtkGracefulRepair
  vtkNaiveVoxelize
  vtkObjectSurface
  vtkVoxelTopology)

set(sources
  digDIGCurves.cxx
  digDIGExtract.cxx
  digGeodesicBFS.cxx
  digGracefulRepair.cxx
  digHandleLoops.cxx
  digImageBridge.cxx
  digLevelGraph.cxx
  digMemory.cxx
  digMeshTopology.cxx
  digObjectSurface.cxx
  digParallel.cxx
  digRegionLocator.cxx
  digResolutionSearch.cxx
  digTopologyRepair.cxx
  digTriangleSoup.cxx
  digVoxelSet.cxx
  digVoxelTopology.cxx)

# Plain C++ headers: installed, not wrapped for ParaView's client-server layer.
set(headers
  digDIGCurves.h
  digDIGExtract.h
  digDisjointSets.h
  digGeodesicBFS.h
  digGracefulRepair.h
  digHandleLoops.h
  digImageBridge.h
  digLevelGraph.h
  digMemory.h
  digMeshTopology.h
  digObjectSurface.h
  digParallel.h
  digRegionLocator.h
  digResolutionSearch.h
  digTileMask.h
  digTopologyRepair.h
  digSimplePoint.h
  digTriangleRaster.h
  digTriangleSoup.h
  digVoxelSet.h
  digVoxelTopology.h)

vtk_module_add_module(DIG::Filters
  CLASSES ${classes}
  SOURCES ${sources}
  NOWRAP_HEADERS ${headers})
