<?xml version="1.0" ?>
<!-- ParaView test-player script, played by TestGUIPlayer.py (scenario StateFile): File > Load
     State of chain.pvsm, the state the ImageChain test saved (the chain on the mug, DIGExtract
     at Tau 6). Once the views have drawn the loaded chain, DIGExtract's panel shows the
     results of that execution (numbers from pvpython in place of the upper-case words between
     at signs). TestGUIPlayer.py then loads the same state in pvpython and compares its outputs
     with the chain built again. -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar/menu_File" command="activate" arguments="actionFileLoadServerState" />
  <pqevent object="pqClientMainWindow/FileLoadServerStateDialog" command="filesSelected" arguments="$PARAVIEW_TEST_ROOT/chain.pvsm" />
  <!-- The data files where the state says (the mug in the source tree). -->
  <pqcheck object="LoadStateOptionsDialog/scrollArea/qt_scrollarea_viewport/Container/ProxyWidget/LoadStateDataFileOptions/ComboBox" property="currentText" arguments="Use File Names From State" />
  <pqevent object="LoadStateOptionsDialog/widget/OKButton" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow" command="process_events" arguments="1500" />
  <pqevent object="pqClientMainWindow/pipelineBrowserDock/pipelineBrowser" command="mousePress" arguments="1,1,0,40,6,/0:0/1:0/0:0/0:0" />
  <pqevent object="pqClientMainWindow/pipelineBrowserDock/pipelineBrowser" command="mouseRelease" arguments="1,0,0,40,6,/0:0/1:0/0:0/0:0" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/Tau/IntRangeWidget/LineEdit" property="text" arguments="6" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/dig_results/Genus" property="text" arguments="1" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/dig_results/PaperHandles" property="text" arguments="1" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/dig_results/NumberOfLevels" property="text" arguments="@LEVELS_TAU6@" />
</pqevents>
