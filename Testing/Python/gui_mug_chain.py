"""Runs inside the ParaView GUI (`paraview --dr --plugin-search-paths=... --plugins=DIG
--script=gui_mug_chain.py --exit`), started by TestGUIScreenshot.py; not a test by itself.

With the plugin the GUI loaded at start-up (as a user's PV_PLUGIN_PATH would), it opens
Data/mug.vtp, applies NaiveVoxelize -> GracefulRepair -> GeodesicBFS (seed at the handle) ->
DIGExtract, shows every stage in the GUI's render view the way Apply would (recording the
default representations the XML hints give), then the figure scene (voxels, green DIGs, red
seed), and saves a screenshot. paraview's exit code does not report a Python error, so the
outcome goes to a JSON status file that the driver reads. Environment: DIG_DATA, DIG_PLUGIN,
DIG_SCRIPTS (this folder), DIG_SCREENSHOT, DIG_GUI_STATUS, DIG_GUI_SIZE (WxH).
"""
import json
import os
import sys
import time
import traceback

status = {"ok": False, "steps": []}


def step(text):
    status["steps"].append(text)
    print("gui_mug_chain:", text, flush=True)


def main():
    start = time.time()
    sys.path.insert(0, os.environ["DIG_SCRIPTS"])
    import paraview.simple as simple
    from paraview import servermanager

    simple._DisableFirstRenderCameraReset()
    simple._add_functions(simple.__dict__)
    status["plugin_loaded_by_gui"] = hasattr(simple, "DIGExtract")
    if not status["plugin_loaded_by_gui"]:
        step("the GUI did not load the plugin from --plugins; loading it from the script")
        simple.LoadPlugin(os.environ["DIG_PLUGIN"], remote=False)
    import dig_scene

    width, height = (int(v) for v in os.environ.get("DIG_GUI_SIZE", "800x600").split("x"))
    view = simple.GetActiveViewOrCreate("RenderView")
    mesh = simple.OpenDataFile(os.path.join(os.environ["DIG_DATA"], "mug.vtp"))
    simple.Show(mesh, view)
    simple.Render(view)
    step("opened mug.vtp")

    mesh.UpdatePipeline()
    points = servermanager.Fetch(mesh).GetPoints()
    handle = max((points.GetPoint(i) for i in range(points.GetNumberOfPoints())),
                 key=lambda p: p[0])
    chain = dig_scene.Chain(mesh, resolution=96, tau=5, seed_point=handle)
    step("applied the chain, seed at the handle %s" % (tuple(round(c, 3) for c in handle),))

    # Show each stage as the GUI's Apply does (the representation type comes from the
    # proxies' XML hints and ParaView's defaults), then hide it again.
    representations = {}
    stages = [("NaiveVoxelize", chain.naive, 0), ("GracefulRepair", chain.repaired, 0),
              ("GeodesicBFS", chain.bfs, 0), ("DIGExtract:DIGs", chain.digs, 0),
              ("DIGExtract:LevelGraph", chain.digs, 1)]
    for name, proxy, port in stages:
        simple.SetActiveSource(proxy)  # the Properties panel builds the proxy's widgets
        display = simple.Show(simple.OutputPort(proxy, port), view)
        colour = display.GetProperty("ColorArrayName")
        representations[name] = {
            "Representation": str(display.GetProperty("Representation").GetData()),
            "ColorArrayName": [str(colour.GetAssociation()), str(colour.GetArrayName())]}
        simple.Hide(simple.OutputPort(proxy, port), view)
    status["representations"] = representations
    controller = servermanager.vtkSMParaViewPipelineControllerWithRendering()
    status["preferred_views"] = {
        "DIGExtract:%d" % port: controller.GetPreferredViewType(chain.digs.SMProxy, port)
        for port in range(3)}
    simple.Hide(mesh, view)
    step("default displays: %s" % json.dumps(representations))

    shown = dig_scene.show(chain, view)
    view.OrientationAxesVisibility = 0  # its red X and green Z axes would pass for seed and DIGs
    simple.SetActiveSource(shown["cubes"])
    seed = chain.seed_world()
    bounds = servermanager.Fetch(mesh).GetBounds()
    centre = [(bounds[2 * c] + bounds[2 * c + 1]) / 2 for c in range(3)]
    dig_scene.look_at(view, centre, [seed[0] - centre[0] + 0.35, seed[1] - centre[1] - 0.7,
                                     0.5 * (bounds[1] - bounds[0])], zoom=1.3)
    simple.Render(view)
    simple.SaveScreenshot(os.environ["DIG_SCREENSHOT"], view, ImageResolution=[width, height])
    step("saved %s" % os.environ["DIG_SCREENSHOT"])
    status["topology"] = chain.topology()
    # The information-only properties the Properties panel shows, refreshed the way its Apply
    # does (pqPropertiesPanel::apply -> UpdatePipelineInformation).
    chain.digs.UpdatePipelineInformation()
    status["panel_information"] = {
        name: [chain.digs.GetPropertyValue(name),
               chain.digs.SMProxy.GetProperty(name).GetPanelVisibility()]
        for name in ("Genus", "PaperHandles", "NumberOfLevels")}
    status["seconds"] = round(time.time() - start, 2)
    status["ok"] = True


try:
    main()
except Exception:  # reported through the status file: paraview --exit returns 0 regardless
    status["error"] = traceback.format_exc()
    print(status["error"], flush=True)
finally:
    with open(os.environ["DIG_GUI_STATUS"] + ".part", "w") as out:
        json.dump(status, out, indent=1, default=str)
    os.replace(os.environ["DIG_GUI_STATUS"] + ".part", os.environ["DIG_GUI_STATUS"])
