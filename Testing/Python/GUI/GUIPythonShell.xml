<?xml version="1.0" ?>
<!-- ParaView test-player script, played by TestGUIPlayer.py (scenario PythonShell): the
     README's pvpython snippet (readme_snippet.py in the test folder, with this build's paths)
     run from View > Python Shell > Run Script. It builds the chain and fetches the Topology
     table but shows nothing; DIGExtract, the active source it leaves, has its panel: the
     results must be the snippet's (numbers from pvpython in place of the upper-case words
     between at signs). Then, from the shell: Tau = 6 makes them unknown (nothing has run
     since), UpdatePipeline gives the new ones. -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar/menu_View" command="activate" arguments="Python Shell" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/runScriptButton" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/PythonShellRunScriptDialog" command="filesSelected" arguments="$PARAVIEW_TEST_ROOT/readme_snippet.py" />
  <pqevent object="pqClientMainWindow" command="process_events" arguments="1000" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/Tau/IntRangeWidget/LineEdit" property="text" arguments="5" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/dig_results/Genus" property="text" arguments="@SNIPPET_GENUS@" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/dig_results/PaperHandles" property="text" arguments="@SNIPPET_HANDLES@" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/dig_results/NumberOfLevels" property="text" arguments="@SNIPPET_LEVELS@" />

  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/consoleWidget" command="executeCommand" arguments="digs.Tau = 6" />
  <pqevent object="pqClientMainWindow" command="process_events" arguments="500" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/Tau/IntRangeWidget/LineEdit" property="text" arguments="6" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/dig_results/Genus" property="text" arguments="unknown" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/dig_results/NumberOfLevels" property="text" arguments="unknown" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/dig_results/Note" property="text" arguments="Unknown until the filter runs on its current settings and input: Apply, or show one of its outputs." />

  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/consoleWidget" command="executeCommand" arguments="digs.UpdatePipeline()" />
  <pqevent object="pqClientMainWindow" command="process_events" arguments="500" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/dig_results/Genus" property="text" arguments="@SNIPPET_GENUS@" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/dig_results/NumberOfLevels" property="text" arguments="@SNIPPET_LEVELS_TAU6@" />
</pqevents>
