"""pvbatch: the paper's Fig. 4 and Fig. 5 as PNG images, with each figure's topology table.

    pvbatch MakeFigures.py PLUGIN DATA_DIR [OUTPUT_DIR] [--width 800] [--height 600] [--no-check]

(Debian's ParaView needs an X display even for pvbatch: run it under
Testing/Python/run_with_xvfb.sh or xvfb-run.) Writes to OUTPUT_DIR (default: a new temporary
folder):

- fig4-icosahedron.png: the DIGs at tau = 5, 10, 15, ... (one DIGExtract, Tau = 5) on the
  regular icosahedron Data/icosahedron.vtp, the seed at the centre of the face turned to the
  camera (red);
- fig5-mug-1.png .. fig5-mug-4.png: the DIGs (green) on the mug Data/mug.vtp from four seeds
  (red) spread over it: the mesh vertices of least x (the body's back), greatest x (the
  handle), least y (the body's side) and greatest z (the rim), each seen from its seed's side;
  the handle loop (DIGExtract port 3) as a magenta tube, and the DIGs the paper's handle rule
  pairs (HandlePair >= 0) in blue;
- fig5-mug.png: the four panels in one 2 x 2 image of the same size.

The surface is the voxel set (GracefulRepair output, Threshold VoxelLabel >= 1) as light-grey
cubes, the DIGs (DIGExtract port 0) as green voxels, the seed voxel (field data SeedVoxels of
the GeodesicBFS output, divided by ScaleFactor) as a red sphere. Each figure's Topology table
(DIGExtract port 2) is printed. Unless --no-check, every PNG is read back with vtkPNGReader and
must have the requested size, a background, red (seed) and green (DIG) pixels; the exit code is
1 otherwise.

The README's images are Documentation/fig4-icosahedron.png and Documentation/fig5-mug.png,
copied from an output folder of this script. Each Fig. 5 panel must also show the handle loop
(magenta) and the handle pair (blue).
"""
import argparse
import os
import sys
import tempfile
import time

import paraview.simple
from paraview import servermanager
from paraview.simple import (CreateView, Delete, GetSources, LoadPlugin, OpenDataFile, Render,
                             SaveScreenshot)

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import dig_image_check  # noqa: E402
import dig_scene  # noqa: E402


def arguments():
    parser = argparse.ArgumentParser(description="The paper's Fig. 4 and Fig. 5 as PNG images.")
    parser.add_argument("plugin", help="the DIG plugin library (DIG.so)")
    parser.add_argument("data", help="the Data folder (icosahedron.vtp, mug.vtp)")
    parser.add_argument("output", nargs="?", help="output folder (default: a temporary folder)")
    parser.add_argument("--width", type=int, default=800)
    parser.add_argument("--height", type=int, default=600)
    parser.add_argument("--icosahedron-resolution", type=int, default=64)
    parser.add_argument("--mug-resolution", type=int, default=96)
    parser.add_argument("--tau", type=int, default=5)
    parser.add_argument("--no-check", action="store_true", help="do not measure the images")
    return parser.parse_args()


def points_of(source):
    source.UpdatePipeline()
    mesh = servermanager.Fetch(source)
    return mesh, [mesh.GetPoint(i) for i in range(mesh.GetNumberOfPoints())]


def new_view(args):
    view = CreateView("RenderView")
    view.ViewSize = [args.width, args.height]
    dig_scene.white_background(view)
    return view


def clear(view):
    for proxy in list(GetSources().values()):
        Delete(proxy)
    Delete(view)


def save(view, path, args):
    Render(view)
    SaveScreenshot(path, view, ImageResolution=[args.width, args.height],
                   TransparentBackground=0)
    print("wrote", path)
    return path


def icosahedron_figure(args, out):
    """Fig. 4: the seed at the centre of the face nearest to a three-quarter view direction."""
    mesh_source = OpenDataFile(os.path.join(args.data, "icosahedron.vtp"))
    mesh, points = points_of(mesh_source)
    centre = [sum(p[c] for p in points) / len(points) for c in range(3)]
    # A face whose normal is near a coordinate axis: its DIGs lie on one functional plane first
    # (the paper's "almost squarish" DIG at tau = 5).
    wanted = dig_scene._normalized([0.3, -1.0, 0.25])
    best = None
    for f in range(mesh.GetNumberOfCells()):
        ids = mesh.GetCell(f).GetPointIds()
        corners = [points[ids.GetId(k)] for k in range(ids.GetNumberOfIds())]
        centroid = [sum(p[c] for p in corners) / len(corners) for c in range(3)]
        outward = dig_scene._normalized([centroid[c] - centre[c] for c in range(3)])
        score = sum(a * b for a, b in zip(outward, wanted))
        if best is None or score > best[0]:
            best = (score, centroid, outward)
    _, seed, normal = best
    chain = dig_scene.Chain(mesh_source, resolution=args.icosahedron_resolution, tau=args.tau,
                            seed_point=seed)
    view = new_view(args)
    dig_scene.show(chain, view)
    # Seen along the seed face's normal, tilted a little so the solid reads as 3-D.
    direction = [n + w for n, w in zip(normal, [0.35, 0.0, 0.3])]
    dig_scene.look_at(view, centre, direction, zoom=1.3)
    path = save(view, os.path.join(out, "fig4-icosahedron.png"), args)
    print(dig_scene.format_topology(
        "Fig. 4 topology table (icosahedron, Resolution %d, Tau %d, seed voxel %s):"
        % (args.icosahedron_resolution, args.tau, seed_voxel(chain)), chain.topology()))
    clear(view)
    return [path]


def seed_voxel(chain):
    return "(%d, %d, %d)" % tuple(int(round(chain.field("SeedVoxels", c))) for c in range(3))


def mug_seeds(points, bounds):
    """Four mesh vertices far apart: least x (the body's back), greatest x (the handle), least
    y (the body's side), greatest z (the rim). Ties (the body is a cylinder, the rim a circle)
    go to the vertex nearest mid-height, resp. to the least y."""
    middle = (bounds[4] + bounds[5]) / 2

    def extreme(axis, sign, tie):
        best = max(sign * p[axis] for p in points)
        close = [p for p in points if sign * p[axis] >= best - 1e-3 * (bounds[1] - bounds[0])]
        return min(close, key=tie)

    def height(p):
        return abs(p[2] - middle)
    return [
        ("least x (body)", extreme(0, -1, height)),
        ("greatest x (handle)", extreme(0, +1, height)),
        ("least y (body side)", extreme(1, -1, height)),
        ("greatest z (rim)", extreme(2, +1, lambda p: p[1])),
    ]


def mug_figure(args, out):
    mesh_source = OpenDataFile(os.path.join(args.data, "mug.vtp"))
    mesh, points = points_of(mesh_source)
    bounds = mesh.GetBounds()
    centre = [(bounds[2 * c] + bounds[2 * c + 1]) / 2 for c in range(3)]
    paths = []
    for n, (where, seed) in enumerate(mug_seeds(points, bounds), start=1):
        chain = dig_scene.Chain(mesh_source, resolution=args.mug_resolution, tau=args.tau,
                                seed_point=seed)
        view = new_view(args)
        dig_scene.show(chain, view, handles=True)
        seed_world = chain.seed_world()
        # From the seed's side of the mug, turned a little towards -y so the handle (at +x)
        # shows in three-quarter view, and raised (more for the seed on the rim).
        towards = dig_scene._normalized([seed_world[0] - centre[0], seed_world[1] - centre[1],
                                         0.0])
        raised = 0.9 if seed_world[2] > bounds[5] - 0.1 * (bounds[5] - bounds[4]) else 0.5
        direction = [towards[0] + 0.35, towards[1] - 0.7, raised]
        dig_scene.look_at(view, centre, direction, zoom=1.3)
        paths.append(save(view, os.path.join(out, "fig5-mug-%d.png" % n), args))
        print(dig_scene.format_topology(
            "Fig. 5 (%d) topology table (mug, seed %s at (%.3f, %.3f, %.3f), voxel %s, "
            "Resolution %d, Tau %d):" % (n, where, seed[0], seed[1], seed[2], seed_voxel(chain),
                                         args.mug_resolution, args.tau), chain.topology()))
        clear(view)
    paths.append(compose(paths, os.path.join(out, "fig5-mug.png"), args))
    return paths


def compose(panels, path, args):
    """The four panels, each halved, as one 2 x 2 image of the requested size."""
    from vtkmodules.vtkFiltersCore import vtkImageAppend
    from vtkmodules.vtkImagingCore import vtkImageResize
    from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter

    keep = []  # vtkAlgorithmOutput does not own its producer: hold every stage

    def halved(panel):
        reader = vtkPNGReader()
        reader.SetFileName(panel)
        resize = vtkImageResize()
        resize.SetInputConnection(reader.GetOutputPort())
        resize.SetResizeMethodToOutputDimensions()
        resize.SetOutputDimensions(args.width // 2, args.height // 2, 1)
        resize.InterpolateOn()
        keep.extend((reader, resize))
        return resize

    grid = vtkImageAppend()
    grid.SetAppendAxis(1)
    for pair in ((panels[2], panels[3]), (panels[0], panels[1])):  # VTK images: bottom row first
        row = vtkImageAppend()
        row.SetAppendAxis(0)
        for panel in pair:
            row.AddInputConnection(halved(panel).GetOutputPort())
        keep.append(row)
        grid.AddInputConnection(row.GetOutputPort())
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputConnection(grid.GetOutputPort())
    writer.SetCompressionLevel(9)
    writer.Write()
    print("wrote", path)
    return path


def main():
    args = arguments()
    out = args.output or tempfile.mkdtemp(prefix="dig-figures-")
    os.makedirs(out, exist_ok=True)
    LoadPlugin(args.plugin, remote=False)  # into paraview.simple, for dig_scene
    # paraview.simple resets the camera at a session's first Render: keep the figure's camera.
    paraview.simple._DisableFirstRenderCameraReset()
    start = time.time()
    images = icosahedron_figure(args, out)
    images += mug_figure(args, out)
    print("figures in %s (%.1f s)" % (out, time.time() - start))
    if args.no_check:
        return 0
    ok = True
    for image in images:
        mug_panel = os.path.basename(image).startswith("fig5-mug-")
        ok &= dig_image_check.check(image, size=(args.width, args.height), min_red=0.0005,
                                    min_green=0.01, min_foreground=0.15,
                                    min_magenta=0.0003 if mug_panel else 0.0,
                                    min_blue=0.0003 if mug_panel else 0.0)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
