# The VTK module of the suite: plain C++ algorithms (dig*) and the VTK filters (vtk*) that call them.
set(classes
  vtkNaiveVoxelize)

set(sources
  digImageBridge.cxx
  digTriangleSoup.cxx
  digVoxelSet.cxx)

set(headers
  digImageBridge.h
  digTriangleRaster.h
  digTriangleSoup.h
  digVoxelSet.h)

vtk_module_add_module(DIG::Filters
  CLASSES ${classes}
  SOURCES ${sources}
  HEADERS ${headers})
