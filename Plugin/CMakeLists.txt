paraview_add_plugin(DIG
  VERSION "${PROJECT_VERSION}"
  MODULES DIG::Filters
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/../Filters/vtk.module"
  SERVER_MANAGER_XML DIGFilters.xml
  # The default colouring of voxel images (see vtkDIGPipelineController.h).
  SOURCES vtkDIGPipelineController.cxx vtkDIGPipelineController.h)
target_link_libraries(DIG PRIVATE ParaView::RemotingViews)
