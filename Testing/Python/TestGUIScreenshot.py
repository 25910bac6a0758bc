"""GUI test (pvpython): the real `paraview` executable, under a private Xvfb, loads the DIG
plugin at start-up (--plugin-search-paths + --plugins, as a user's PV_PLUGIN_PATH would),
runs gui_mug_chain.py (--script) which applies the whole chain to Data/mug.vtp and saves a
screenshot, and exits (--exit). --dr keeps the user's settings (and their dialogs) out.

    pvpython TestGUIScreenshot.py PLUGIN DATA PARAVIEW RUN_WITH_XVFB OUTPUT_DIR

Checks: paraview finished within the time limit, the script's status file says it ran to the
end with the plugin loaded by the GUI, no Python traceback in paraview's output, the default
displays (voxels coloured by VoxelLabel, DIGs and level graph by Level) and preferred views the
XML hints ask for, DIGExtract's information-only properties (Genus, PaperHandles, NumberOfLevels:
what the Properties panel shows) equal to its table, and the screenshot itself: the requested
size, a background and a measurable share of foreground, green (DIG) and red (seed) pixels.
"""
import json
import os
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import dig_image_check  # noqa: E402
import dig_scene  # noqa: E402
from dig_test_support import check  # noqa: E402

plugin, data, paraview, wrapper, output = sys.argv[1:6]
os.makedirs(output, exist_ok=True)
screenshot = os.path.join(output, "gui-mug.png")
status_path = os.path.join(output, "gui-status.json")
log_path = os.path.join(output, "gui-paraview.log")
for stale in (screenshot, status_path):
    if os.path.exists(stale):
        os.remove(stale)
WIDTH, HEIGHT = 800, 600
# Below the ctest TIMEOUT (180), so that this script reports and cleans up itself.
TIME_LIMIT = float(os.environ.get("DIG_GUI_TIME_LIMIT", "150"))

env = dict(os.environ)
env.update({
    "DIG_PLUGIN": plugin,
    "DIG_DATA": data,
    "DIG_SCRIPTS": os.path.dirname(os.path.abspath(__file__)),
    "DIG_SCREENSHOT": screenshot,
    "DIG_GUI_STATUS": status_path,
    "DIG_GUI_SIZE": "%dx%d" % (WIDTH, HEIGHT),
    "QT_QPA_PLATFORM": "xcb",
})
command = ["sh", wrapper, "-s", "1280x1024x24", paraview, "--dr",
           "--plugin-search-paths=%s" % os.path.dirname(plugin), "--plugins=DIG",
           "--script=%s" % os.path.join(env["DIG_SCRIPTS"], "gui_mug_chain.py"), "--exit"]
print("running:", " ".join(command), flush=True)
start = time.time()
with open(log_path, "w") as log:
    # A session of its own: on a hang, the whole group (wrapper, Xvfb, paraview) is ended.
    process = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT, env=env,
                               start_new_session=True)
    try:
        code = process.wait(timeout=TIME_LIMIT)
        timed_out = False
    except subprocess.TimeoutExpired:
        timed_out = True
        process.send_signal(signal.SIGTERM)  # the wrapper stops paraview and its Xvfb
        try:
            process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            os.killpg(process.pid, signal.SIGKILL)
            process.wait()
        code = None
    try:  # whatever of the session is left (a child paraview started, say)
        os.killpg(process.pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        pass
elapsed = time.time() - start
with open(log_path) as log:
    output_text = log.read()
print("---- paraview output (%s) ----" % log_path)
print("\n".join(line for line in output_text.splitlines() if "0x" not in line)[-4000:])
print("---- end of paraview output ----")
print("paraview ran %.1f s, exit code %s" % (elapsed, code))

check(not timed_out, "paraview exited by itself within %g s" % TIME_LIMIT)
check(code == 0, "paraview exit code 0")
check(os.path.isfile(status_path), "the GUI script wrote its status file")
with open(status_path) as f:
    status = json.load(f)
if status.get("error"):
    print(status["error"])
check(status.get("ok"), "the GUI script ran to its end: %s" % "; ".join(status.get("steps", [])))
check(status.get("plugin_loaded_by_gui"), "the GUI loaded the plugin at start-up (--plugins)")
check("Traceback" not in output_text, "no Python traceback in paraview's output")

print("default displays in the GUI's render view:")
for name, display in sorted(status["representations"].items()):
    print("  %-22s %-10s coloured by %s" % (name, display["Representation"],
                                              display["ColorArrayName"][1] or "(solid)"))
for name, array in (("NaiveVoxelize", "VoxelLabel"), ("GracefulRepair", "VoxelLabel"),
                    ("DIGExtract:DIGs", "Level"), ("DIGExtract:LevelGraph", "Level")):
    check(status["representations"][name]["ColorArrayName"][1] == array,
          "the GUI shows %s coloured by %s" % (name, array))
print("preferred views:", status["preferred_views"])
check(status["preferred_views"].get("DIGExtract:2") == "SpreadSheetView",
      "the Topology port opens in a spreadsheet (View hint, port 2)")
print(dig_scene.format_topology("Topology table from the GUI (mug, seed at the handle):",
                                status["topology"]))
topology = dict(status["topology"])
print("DIGExtract panel information:", status["panel_information"])
for name in ("Genus", "PaperHandles", "NumberOfLevels"):
    value, visibility = status["panel_information"][name]
    check(str(value) == topology.get(name) and visibility == "default",
          "the Properties panel's %s (%s) is the table's" % (name, value))
check(topology.get("Genus") == "1", "the GUI's DIGExtract finds the mug's genus 1")

ok = dig_image_check.check(screenshot, size=(WIDTH, HEIGHT), min_red=0.0003, min_green=0.01,
                           min_foreground=0.15)
check(ok, "the GUI's screenshot shows the voxels, the green DIGs and the red seed")
