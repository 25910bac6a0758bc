<?xml version="1.0" ?>
<!-- ParaView test-player script (paraview option test-script), the format Tools > Start Recording
     Test writes, played by TestGUIPlayer.py with the scenario ImageChain or VoxelListChain: the
     whole chain on the mug through the Filters > DIG menu, the Apply button and the Properties
     panel, in the representation @OUTPUT_TYPE@. TestGUIPlayer.py replaces such words (the
     numbers the same chain gives in pvpython) before playing it.
     Checks: DIGExtract's read-only results read "unknown" before Apply, the Topology table's
     numbers after it, and the new ones after Tau changes from 5 to 6 and Apply; VoxelTopology
     applies to the repaired set. Then DIGExtract selected, a picture of the window (taken by
     the driver from Xvfb's screen) and File > Save State. -->
<pqevents>
  <pqevent object="pqClientMainWindow/MainControlsToolbar/actionOpenData" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/FileOpenDialog" command="filesSelected" arguments="$PARAVIEW_DATA_ROOT/mug.vtp" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />

  <pqevent object="pqClientMainWindow/menubar/menuFilters/DIG" command="activate" arguments="NaiveVoxelize" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/OutputType/ComboBox" command="set_string" arguments="@OUTPUT_TYPE@" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/OutputType/ComboBox" property="currentText" arguments="@OUTPUT_TYPE@" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />

  <!-- GracefulRepair asks for its two inputs: Input is the selected voxel set, Source the mug. -->
  <pqevent object="pqClientMainWindow/menubar/menuFilters/DIG" command="activate" arguments="GracefulRepair" />
  <pqevent object="pqClientMainWindow/SelectInputDialog/buttonFrame/Source" command="set_boolean" arguments="true" />
  <pqevent object="pqClientMainWindow/SelectInputDialog/pipelineView" command="mousePress" arguments="1,1,0,20,6,/0:0/0:0" />
  <pqevent object="pqClientMainWindow/SelectInputDialog/pipelineView" command="mouseRelease" arguments="1,0,0,20,6,/0:0/0:0" />
  <pqevent object="pqClientMainWindow/SelectInputDialog/buttonBox/1QPushButton0" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/RepairJumps" property="enabled" arguments="true" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />

  <pqevent object="pqClientMainWindow/menubar/menuFilters/DIG" command="activate" arguments="GeodesicBFS" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/SeedMode/ComboBox" property="currentText" arguments="Automatic" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />

  <pqevent object="pqClientMainWindow/menubar/menuFilters/DIG" command="activate" arguments="DIGExtract" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/dig_results/Genus" property="text" arguments="unknown" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/dig_results/NumberOfLevels" property="text" arguments="unknown" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/dig_results/Note" property="text" arguments="Unknown until the filter runs on its current settings and input: Apply, or show one of its outputs." />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/Tau/IntRangeWidget/LineEdit" property="text" arguments="5" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <!-- The view updates the pipeline after Apply, and the results follow. -->
  <pqevent object="pqClientMainWindow" command="process_events" arguments="1000" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/dig_results/Genus" property="text" arguments="1" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/dig_results/PaperHandles" property="text" arguments="1" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/dig_results/NumberOfLevels" property="text" arguments="@LEVELS_TAU5@" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/dig_results/Note" property="text" arguments="" />

  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/Tau/IntRangeWidget/LineEdit" command="set_string" arguments="6" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow" command="process_events" arguments="1000" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/dig_results/Genus" property="text" arguments="1" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/dig_results/PaperHandles" property="text" arguments="1" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/dig_results/NumberOfLevels" property="text" arguments="@LEVELS_TAU6@" />

  <!-- VoxelTopology on the repaired set (GracefulRepair1, under the voxel set in the browser). -->
  <pqevent object="pqClientMainWindow/pipelineBrowserDock/pipelineBrowser" command="mousePress" arguments="1,1,0,40,6,/0:0/0:0/0:0/0:0" />
  <pqevent object="pqClientMainWindow/pipelineBrowserDock/pipelineBrowser" command="mouseRelease" arguments="1,0,0,40,6,/0:0/0:0/0:0/0:0" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/RepairJumps" property="enabled" arguments="true" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/DIG" command="activate" arguments="VoxelTopology" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/Domain/ComboBox" property="currentText" arguments="All voxels" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />

  <!-- DIGExtract selected again (under GracefulRepair1, GeodesicBFS1), its panel at Tau 6. -->
  <pqevent object="pqClientMainWindow/pipelineBrowserDock/pipelineBrowser" command="mousePress" arguments="1,1,0,40,6,/0:0/1:0/0:0/0:0" />
  <pqevent object="pqClientMainWindow/pipelineBrowserDock/pipelineBrowser" command="mouseRelease" arguments="1,0,0,40,6,/0:0/1:0/0:0/0:0" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/dig_results/NumberOfLevels" property="text" arguments="@LEVELS_TAU6@" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/Tau/IntRangeWidget/LineEdit" property="text" arguments="6" />

  <!-- The picture: ask the driver (a folder it waits for), give it time, check it was taken. -->
  <pqevent object="pqClientMainWindow" command="process_events" arguments="1500" />
  <pqevent object="pqClientMainWindow" command="make_directory" arguments="$PARAVIEW_TEST_ROOT/capture-request" />
  <pqevent object="pqClientMainWindow" command="process_events" arguments="5000" />
  <pqevent object="pqClientMainWindow" command="file_exists" arguments="$PARAVIEW_TEST_ROOT/gui-window.png" />

  <pqevent object="pqClientMainWindow/menubar/menu_File" command="activate" arguments="actionFileSaveServerState" />
  <pqevent object="pqClientMainWindow/FileSaveServerStateDialog" command="filesSelected" arguments="$PARAVIEW_TEST_ROOT/chain.pvsm" />
  <pqevent object="pqClientMainWindow" command="file_exists" arguments="$PARAVIEW_TEST_ROOT/chain.pvsm" />
</pqevents>
