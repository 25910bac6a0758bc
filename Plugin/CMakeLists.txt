paraview_add_plugin(DIG
  VERSION "${PROJECT_VERSION}"
  MODULES DIG::Filters DIG::ServerManager
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/../Filters/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/ServerManager/vtk.module"
  SERVER_MANAGER_XML DIGFilters.xml
  # The default colouring of voxel images (see vtkDIGPipelineController.h).
  SOURCES vtkDIGPipelineController.cxx vtkDIGPipelineController.h)
target_link_libraries(DIG PRIVATE ParaView::RemotingViews DIG::ServerManager)
