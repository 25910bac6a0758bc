# Where ParaView has its Qt GUI: the Properties-panel widget of DIGExtract's read-only results
# (without it the panel shows the same properties as plain numbers, -1 for unknown) and the
# icons of the DIG menu and toolbar.
set(dig_ui_interfaces)
set(dig_ui_sources)
set(dig_ui_resources)
if (PARAVIEW_USE_QT)
  set(dig_ui_resources DIGIcons.qrc)
  set(CMAKE_AUTOMOC ON)
  paraview_plugin_add_property_widget(
    KIND GROUP_WIDGET
    TYPE "dig_results"
    CLASS_NAME pqDIGResultsWidget
    INTERFACES dig_results_interfaces
    SOURCES dig_results_sources)
  list(APPEND dig_ui_interfaces ${dig_results_interfaces})
  list(APPEND dig_ui_sources ${dig_results_sources} pqDIGResultsWidget.cxx pqDIGResultsWidget.h)
endif ()

paraview_add_plugin(DIG
  VERSION "${PROJECT_VERSION}"
  MODULES DIG::Filters DIG::ServerManager
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/../Filters/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/ServerManager/vtk.module"
  SERVER_MANAGER_XML DIGFilters.xml
  UI_INTERFACES ${dig_ui_interfaces}
  UI_RESOURCES ${dig_ui_resources}
  # The default colouring of voxel images (see vtkDIGPipelineController.h).
  SOURCES vtkDIGPipelineController.cxx vtkDIGPipelineController.h ${dig_ui_sources})
target_link_libraries(DIG PRIVATE ParaView::RemotingViews DIG::Filters DIG::ServerManager)
if (PARAVIEW_USE_QT)
  target_link_libraries(DIG PRIVATE ParaView::pqComponents)
endif ()
