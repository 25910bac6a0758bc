<?xml version="1.0" ?>
<!-- ParaView test-player script, played by TestGUIPlayer.py (scenario MenuStates): which
     entries of the Filters > DIG menu are enabled for each selection (ObjectSurface: for any
     image, the voxel images included). The DIG toolbar's buttons
     are the menu entries' own actions (pqcheck reads widgets, not actions): checked by name,
     then enabled or not, for the mug, NaiveVoxelize's image and voxel list, and GeodesicBFS on
     each. The filters are created from the menu and from the toolbar's buttons. -->
<pqevents>
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton0" property="text" arguments="DIGExtract" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton1" property="text" arguments="GeodesicBFS" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton2" property="text" arguments="GracefulRepair" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton3" property="text" arguments="NaiveVoxelize" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton4" property="text" arguments="ObjectSurface" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton5" property="text" arguments="VoxelTopology" />
  <!-- Nothing selected: enabled none. -->
  <pqevent object="pqClientMainWindow" command="process_events" arguments="300" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton0" property="enabled" arguments="false" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton1" property="enabled" arguments="false" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton2" property="enabled" arguments="false" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton3" property="enabled" arguments="false" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton4" property="enabled" arguments="false" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton5" property="enabled" arguments="false" />
  <pqevent object="pqClientMainWindow/MainControlsToolbar/actionOpenData" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/FileOpenDialog" command="filesSelected" arguments="$PARAVIEW_DATA_ROOT/mug.vtp" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <!-- The mug (a triangle mesh): enabled NaiveVoxelize. -->
  <pqevent object="pqClientMainWindow" command="process_events" arguments="300" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton0" property="enabled" arguments="false" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton1" property="enabled" arguments="false" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton2" property="enabled" arguments="false" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton3" property="enabled" arguments="true" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton4" property="enabled" arguments="false" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton5" property="enabled" arguments="false" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/DIG" command="activate" arguments="NaiveVoxelize" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <!-- NaiveVoxelize, an image: enabled GeodesicBFS, GracefulRepair, VoxelTopology. -->
  <pqevent object="pqClientMainWindow" command="process_events" arguments="300" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton0" property="enabled" arguments="false" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton1" property="enabled" arguments="true" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton2" property="enabled" arguments="true" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton3" property="enabled" arguments="false" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton4" property="enabled" arguments="true" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton5" property="enabled" arguments="true" />
  <pqevent object="pqClientMainWindow/DIG/1QToolButton1" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <!-- GeodesicBFS on the image: enabled DIGExtract, GeodesicBFS, GracefulRepair, VoxelTopology. -->
  <pqevent object="pqClientMainWindow" command="process_events" arguments="300" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton0" property="enabled" arguments="true" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton1" property="enabled" arguments="true" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton2" property="enabled" arguments="true" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton3" property="enabled" arguments="false" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton4" property="enabled" arguments="true" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton5" property="enabled" arguments="true" />
  <pqevent object="pqClientMainWindow/pipelineBrowserDock/pipelineBrowser" command="mousePress" arguments="1,1,0,30,6,/0:0/0:0" />
  <pqevent object="pqClientMainWindow/pipelineBrowserDock/pipelineBrowser" command="mouseRelease" arguments="1,0,0,30,6,/0:0/0:0" />
  <!-- The mug again: enabled NaiveVoxelize. -->
  <pqevent object="pqClientMainWindow" command="process_events" arguments="300" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton0" property="enabled" arguments="false" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton1" property="enabled" arguments="false" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton2" property="enabled" arguments="false" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton3" property="enabled" arguments="true" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton4" property="enabled" arguments="false" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton5" property="enabled" arguments="false" />
  <pqevent object="pqClientMainWindow/DIG/1QToolButton3" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/OutputType/ComboBox" command="set_string" arguments="Voxel list" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <!-- NaiveVoxelize, a voxel list: enabled GeodesicBFS, GracefulRepair, VoxelTopology. -->
  <pqevent object="pqClientMainWindow" command="process_events" arguments="300" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton0" property="enabled" arguments="false" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton1" property="enabled" arguments="true" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton2" property="enabled" arguments="true" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton3" property="enabled" arguments="false" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton4" property="enabled" arguments="false" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton5" property="enabled" arguments="true" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/DIG" command="activate" arguments="GeodesicBFS" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <!-- GeodesicBFS on the voxel list: enabled DIGExtract, GeodesicBFS, GracefulRepair, VoxelTopology. -->
  <pqevent object="pqClientMainWindow" command="process_events" arguments="300" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton0" property="enabled" arguments="true" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton1" property="enabled" arguments="true" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton2" property="enabled" arguments="true" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton3" property="enabled" arguments="false" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton4" property="enabled" arguments="false" />
  <pqcheck object="pqClientMainWindow/DIG/1QToolButton5" property="enabled" arguments="true" />
</pqevents>
