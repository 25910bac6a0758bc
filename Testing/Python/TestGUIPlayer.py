"""GUI test (pvpython driver): ParaView's own test player drives the real paraview window.

    pvpython TestGUIPlayer.py PLUGIN DATA PARAVIEW RUN_WITH_XVFB OUTPUT_DIR SCENARIO [STATE]

The scenario's script (GUI/*.xml, the XML that Tools > Start Recording Test writes) clicks the
menus, the Apply button and the Properties panel, and checks widgets (pqcheck); paraview runs it
with --test-script under a private Xvfb and exits with 1 at the first check that fails. Before,
this driver computes in pvpython the numbers the same chain gives and writes them into the
script (its upper-case words between at signs); while paraview runs, it takes the picture of
the whole window that a script asks for (the folder capture-request in the test folder: Xvfb's
screen, cropped to the window, saved as gui-window.png) and measures it.

Scenarios:
  ImageChain, VoxelListChain: GUI/GUIChain.xml with NaiveVoxelize's output an image or a voxel
      list (every filter from the DIG menu, results after Apply and after Tau 5 -> 6, a
      picture, File > Save State to chain.pvsm).
  MenuStates: GUI/GUIMenuStates.xml, which DIG entries are enabled (toolbar buttons, the menu's
      own actions) for the mesh, each voxel set in both representations and a distance field.
  PythonShell: GUI/GUIPythonShell.xml runs the README's pvpython snippet in the GUI's Python
      shell; the panel of the DIGExtract it made shows its results, unknown after a change
      from the shell until the pipeline runs again.
  StateFile: GUI/GUIStateFile.xml loads STATE (an ImageChain's chain.pvsm) with File > Load
      State; the panel shows the results; then pvpython loads the same state and its outputs
      are compared, array by array, with the chain built again from the same settings.
"""
import os
import re
import shutil
import signal
import struct
import subprocess
import sys
import time
import xml.dom.minidom

import numpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import dig_image_check  # noqa: E402
import dig_scene  # noqa: E402
import dig_test_support as support  # noqa: E402
from dig_test_support import check  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
plugin, data, paraview, wrapper, output, scenario = sys.argv[1:7]
state_argument = sys.argv[7] if len(sys.argv) > 7 else None
MESH = os.path.join(data, "mug.vtp")
# Below the ctest TIMEOUT, so that this script reports and cleans up itself.
TIME_LIMIT = float(os.environ.get("DIG_GUI_TIME_LIMIT", "120"))
SCREEN = (1280, 1024)
RENDER_VIEW_BACKGROUND = (82, 87, 110)  # ParaView 5.11's default palette


# --- The numbers the GUI must show, from paraview.simple -----------------------------------------

def load_plugin():
    from paraview.simple import LoadPlugin
    LoadPlugin(plugin, remote=False, ns=globals())


def topology(digs):
    """DIGExtract's Topology table as {column: value string}."""
    return dict(dig_scene.topology(digs))


def gui_chain(output_type, tau):
    """The chain the GUI scripts build: the filters' defaults, but OutputType and Tau."""
    from paraview import simple
    return dig_scene.Chain(simple.OpenDataFile(MESH), resolution=None, tau=tau,
                           output_type=output_type)


def chain_tables(output_type):
    """The Topology table of the GUI's chain in pvpython, at Tau 5 and at Tau 6."""
    from paraview import simple
    chain = gui_chain(output_type, 5)
    tables = {5: topology(chain.digs)}
    chain.digs.Tau = 6
    tables[6] = topology(chain.digs)
    simple.ResetSession()
    load_plugin()
    return tables


def readme_snippet():
    """The README's pvpython snippet, with the paths of this build and source tree."""
    readme = os.path.join(os.path.dirname(os.path.dirname(HERE)), "README.md")
    with open(readme) as f:
        text = f.read()
    match = re.search(r"### pvpython\s*```python\n(.*?)```", text, re.S)
    check(match is not None, "README.md has a pvpython snippet")
    snippet = match.group(1)
    for relative, absolute in (("build/lib/paraview-5.11/plugins/DIG/DIG.so", plugin),
                               ("Data/mug.vtp", MESH)):
        check(relative in snippet, "the snippet names %s" % relative)
        snippet = snippet.replace('"%s"' % relative, repr(absolute))
    return snippet


def expected_chain(output_type_name):
    tables = chain_tables({"Image": 0, "Voxel list": 1}[output_type_name])
    for tau, table in sorted(tables.items()):
        print("pvpython, %s, Tau %d: Genus %s, PaperHandles %s, NumberOfLevels %s"
              % (output_type_name, tau, table["Genus"], table["PaperHandles"],
                 table["NumberOfLevels"]))
        check(table["Genus"] == "1" and table["PaperHandles"] == "1",
              "pvpython's chain finds the mug's genus 1 and one handle at Tau %d" % tau)
    return {"OUTPUT_TYPE": output_type_name, "LEVELS_TAU5": tables[5]["NumberOfLevels"],
            "LEVELS_TAU6": tables[6]["NumberOfLevels"]}


# --- The picture of the whole window ---------------------------------------------------------------

def read_xwd(path):
    """Xvfb's screen file (XWD, 24-bit TrueColor ZPixmap) as (height x width x 3) uint8."""
    with open(path, "rb") as f:
        raw = f.read()
    (header_size, _version, pixmap_format, depth, width, height, _xoffset, byte_order,
     _unit, _bit_order, _pad, bits_per_pixel, bytes_per_line, _visual, red_mask, green_mask,
     blue_mask, _bits_per_rgb, _entries, ncolors) = struct.unpack(">20I", raw[:80])
    if pixmap_format != 2 or depth != 24 or bits_per_pixel != 32 or \
            (red_mask, green_mask, blue_mask) != (0xff0000, 0xff00, 0xff):
        raise IOError("unexpected XWD layout in %s" % path)
    pixels = numpy.frombuffer(raw, dtype="<u4" if byte_order == 0 else ">u4",
                              count=height * bytes_per_line // 4,
                              offset=header_size + 12 * ncolors)
    pixels = pixels.reshape(height, bytes_per_line // 4)[:, :width]
    return numpy.stack([(pixels >> 16) & 255, (pixels >> 8) & 255, pixels & 255],
                       axis=2).astype(numpy.uint8)


def window_region(rgb):
    """The bounding box (y0, y1, x0, x1) of what is not the black root window."""
    rows = numpy.flatnonzero(rgb.max(axis=(1, 2)) > 0)
    columns = numpy.flatnonzero(rgb.max(axis=(0, 2)) > 0)
    if rows.size == 0:
        raise IOError("the screen is black: no window")
    return rows[0], rows[-1] + 1, columns[0], columns[-1] + 1


def check_window_picture(path):
    """The picture is the whole window (not the view alone) with the render view's background
    and the DIGs coloured by Level (blue low, red high levels) in it."""
    measured = dig_image_check.measure(path)
    print(dig_image_check.describe(measured))
    rgb = dig_image_check.read_rgb(path)
    view_background = dig_image_check.fraction_near(rgb, RENDER_VIEW_BACKGROUND, tolerance=3)
    print("render view background %s: %.1f%% of the window"
          % (RENDER_VIEW_BACKGROUND, 100 * view_background))
    check(measured["width"] >= 1000 and measured["height"] >= 700,
          "the picture is the whole window (%dx%d)" % (measured["width"], measured["height"]))
    check(0.10 <= view_background <= 0.6,
          "the render view is in the window (%.1f%%)" % (100 * view_background))
    check(measured["blue"] >= 0.003 and measured["red"] >= 0.0002,
          "the view shows the DIGs coloured by Level (blue %.2f%%, red %.3f%%)"
          % (100 * measured["blue"], 100 * measured["red"]))
    check(measured["distinct_colours"] >= 100,
          "a rendering and a GUI, not a flat image (%d colours)" % measured["distinct_colours"])


def capture_window(framebuffer, png):
    rgb = read_xwd(os.path.join(framebuffer, "Xvfb_screen0"))
    y0, y1, x0, x1 = window_region(rgb)
    dig_image_check.write_rgb(rgb[y0:y1, x0:x1], png + ".part")
    os.replace(png + ".part", png)
    print("captured the window: %dx%d at (%d, %d)" % (x1 - x0, y1 - y0, x0, y0), flush=True)


# --- Running paraview --------------------------------------------------------------------------------

def play(script_text, name):
    """Plays a test script in paraview; returns (exit code or None on time-out, log text)."""
    script = os.path.join(output, name)
    with open(script, "w") as f:
        f.write(script_text)
    framebuffer = os.path.join(output, "framebuffer")
    log_path = os.path.join(output, "paraview.log")
    command = ["sh", wrapper, "-s", "%dx%dx24" % SCREEN, "-f", framebuffer, paraview, "--dr",
               "--plugin-search-paths=%s" % os.path.dirname(plugin), "--plugins=DIG",
               "--data-directory=%s" % data, "--test-directory=%s" % output,
               "--test-script=%s" % script, "--exit"]
    print("running:", " ".join(command), flush=True)
    env = dict(os.environ, QT_QPA_PLATFORM="xcb")
    start = time.time()
    request = os.path.join(output, "capture-request")
    with open(log_path, "w") as log:
        # A session of its own: on a hang, the whole group (wrapper, Xvfb, paraview) is ended.
        process = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT, env=env,
                                   start_new_session=True)
        code = None
        while time.time() - start < TIME_LIMIT:
            code = process.poll()
            if code is not None:
                break
            if os.path.isdir(request):
                os.rmdir(request)
                capture_window(framebuffer, os.path.join(output, "gui-window.png"))
            time.sleep(0.05)
        if code is None:
            print("FAIL: paraview did not finish within %g s" % TIME_LIMIT)
            process.send_signal(signal.SIGTERM)  # the wrapper stops paraview and its Xvfb
            try:
                process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                pass
        try:  # whatever of the session is left
            os.killpg(process.pid, signal.SIGKILL)
        except (ProcessLookupError, PermissionError):
            pass
        process.wait()
    with open(log_path) as log:
        text = log.read()
    print("---- paraview output (%s) ----" % log_path)
    print("\n".join(line for line in text.splitlines() if "0x" not in line)[-6000:])
    print("---- end of paraview output; %.1f s, exit code %s ----" % (time.time() - start, code))
    return code, text


def configure(template, values):
    with open(os.path.join(HERE, "GUI", template)) as f:
        text = f.read()
    for key, value in values.items():
        text = text.replace("@%s@" % key, value)
    left = re.findall(r"@[A-Z0-9_]+@", text)
    check(not left, "every placeholder of %s has a value (%s left)" % (template, left))
    try:  # paraview's player says "Failed to parse" and crashes
        xml.dom.minidom.parseString(text)
    except Exception as error:  # noqa: BLE001 (any parser error)
        check(False, "%s is well-formed XML (%s)" % (template, error))
    return text


def check_played(code, text, name):
    check(code == 0, "paraview played %s to its end: every check passed (exit code %s)"
          % (name, code))
    check(re.search(r"Test +\"%s\" is finished\. Success = +true" % re.escape(name), text),
          "the test player reports success")
    for marker in ("ERR|", "Traceback"):
        check(marker not in text, "no %r in paraview's output" % marker)


# --- State files in pvpython -----------------------------------------------------------------------

def chain_outputs(sources):
    """The fingerprints of every output port of the DIG filters among `sources`."""
    outputs = {}
    for (name, _), proxy in sorted(sources.items()):
        if proxy.GetXMLName() in ("NaiveVoxelize", "GracefulRepair", "GeodesicBFS",
                                  "DIGExtract", "VoxelTopology"):
            for port in range(proxy.GetNumberOfOutputPorts()):
                outputs["%s:%d" % (proxy.GetXMLName(), port)] = support.fingerprint(proxy, port)
    return outputs


def compare_loaded_state(state):
    """pvpython loads the GUI's state; its outputs must be those of the chain built again with
    the GUI's settings (defaults, Tau 6)."""
    from paraview import simple
    simple.LoadState(state)
    loaded = chain_outputs(simple.GetSources())
    digs = [p for p in simple.GetSources().values() if p.GetXMLName() == "DIGExtract"]
    check(len(digs) == 1 and digs[0].Tau == 6, "the state holds one DIGExtract, at Tau 6")
    check(digs[0].Genus == 1, "the loaded DIGExtract's Genus property reads 1 once it has run")
    simple.ResetSession()
    load_plugin()
    chain = gui_chain(0, 6)
    VoxelTopology(Input=chain.repaired)  # noqa: F821 (LoadPlugin)
    rebuilt = chain_outputs(simple.GetSources())
    check(sorted(loaded) == sorted(rebuilt),
          "the loaded state has the chain's outputs %s" % sorted(rebuilt))
    for key in sorted(rebuilt):
        differences = support.fingerprint_differences(loaded[key], rebuilt[key])
        check(not differences, "output %s is the same after loading the state (%s)%s"
              % (key, support.describe_fingerprint(rebuilt[key]),
                 "; differs: %s" % differences if differences else ""))


# --- Scenarios -------------------------------------------------------------------------------------

def main():
    if os.path.isdir(output):
        shutil.rmtree(output)
    os.makedirs(output)
    load_plugin()
    picture = None
    if scenario in ("ImageChain", "VoxelListChain"):
        values = expected_chain("Image" if scenario == "ImageChain" else "Voxel list")
        name, text = "GUIChain.xml", configure("GUIChain.xml", values)
        picture = os.path.join(output, "gui-window.png")
    elif scenario == "MenuStates":
        name, text = "GUIMenuStates.xml", configure("GUIMenuStates.xml", {})
    elif scenario == "PythonShell":
        snippet = readme_snippet()
        with open(os.path.join(output, "readme_snippet.py"), "w") as f:
            f.write(snippet)
        namespace = {}
        exec(compile(snippet, "readme_snippet.py", "exec"), namespace)
        table5 = topology(namespace["digs"])
        namespace["digs"].Tau = 6
        table6 = topology(namespace["digs"])
        from paraview import simple
        simple.ResetSession()
        load_plugin()
        check(table5["Genus"] == "1", "the README snippet finds genus 1 in pvpython")
        name, text = "GUIPythonShell.xml", configure("GUIPythonShell.xml", {
            "SNIPPET_GENUS": table5["Genus"], "SNIPPET_HANDLES": table5["PaperHandles"],
            "SNIPPET_LEVELS": table5["NumberOfLevels"],
            "SNIPPET_LEVELS_TAU6": table6["NumberOfLevels"]})
    elif scenario == "StateFile":
        check(state_argument and os.path.isfile(state_argument),
              "the ImageChain test saved a state file (%s)" % state_argument)
        shutil.copy(state_argument, os.path.join(output, "chain.pvsm"))
        values = expected_chain("Image")
        name, text = "GUIStateFile.xml", configure("GUIStateFile.xml", values)
    else:
        check(False, "known scenario (%s)" % scenario)

    code, log = play(text, name)
    check_played(code, log, name)
    if picture:
        check_window_picture(picture)
    if scenario == "StateFile":
        compare_loaded_state(os.path.join(output, "chain.pvsm"))


main()
