"""The figures' scene in paraview.simple, shared by MakeFigures.py (pvbatch) and the GUI test:
the DIG chain on a mesh, then the voxels as light-grey cubes (Threshold VoxelLabel >= 1), the
DIGs (DIGExtract port 0) as green voxels, the seed voxel as a red sphere.

The DIG filters must be loaded (LoadPlugin) into paraview.simple before build_chain is called.
"""
import math

from paraview import simple

GREY = [0.82, 0.82, 0.82]
GREEN = [0.0, 0.72, 0.0]
RED = [0.95, 0.0, 0.0]
WHITE = [1.0, 1.0, 1.0]
MAGENTA = [0.85, 0.1, 0.65]  # handle loops (the DIGRepresentation hint's colour)
BLUE = [0.1, 0.3, 0.95]      # the DIGs of the paper's handle pairs


def _filter(name):
    """A DIG filter by its ParaView label; LoadPlugin put it in paraview.simple."""
    function = getattr(simple, name, None)
    if function is None:
        # Loaded after paraview.simple was imported, into another namespace (LoadPlugin's ns)
        # or by the GUI's plugin manager: refresh paraview.simple's filter constructors.
        simple._add_functions(simple.__dict__)
        function = getattr(simple, name, None)
    if function is None:
        raise RuntimeError("%s is not in paraview.simple: is the DIG plugin loaded?" % name)
    return function


class Chain(object):
    """NaiveVoxelize -> GracefulRepair -> GeodesicBFS -> DIGExtract on one mesh source."""

    def __init__(self, mesh, resolution=96, tau=5, seed_point=None, output_type=0):
        """resolution None: NaiveVoxelize's default; output_type 1: voxel lists."""
        self.mesh = mesh
        settings = {"OutputType": output_type}
        if resolution is not None:
            settings["Resolution"] = resolution
        self.naive = _filter("NaiveVoxelize")(Input=mesh, **settings)
        self.repaired = _filter("GracefulRepair")(Input=self.naive, Source=mesh)
        self.bfs = _filter("GeodesicBFS")(Input=self.repaired)
        if seed_point is not None:
            self.bfs.SeedMode = "Point"
            self.bfs.SeedPoint = list(seed_point)
        self.digs = _filter("DIGExtract")(Input=self.bfs, Tau=tau)
        self.digs.UpdatePipeline()

    def field(self, name, component=0):
        """One value of a one-tuple field array of the GeodesicBFS output, from the data
        information (no fetch: works in the GUI and client-server alike)."""
        info = self.bfs.GetFieldDataInformation().GetArray(name)
        if info is None:
            raise RuntimeError("GeodesicBFS output has no field array %s" % name)
        return info.GetRange(component)[0]

    def scale_factor(self):
        return self.field("ScaleFactor")

    def seed_world(self):
        """The seed voxel's centre in world coordinates: lattice / ScaleFactor."""
        xi = self.scale_factor()
        return [self.field("SeedVoxels", c) / xi for c in range(3)]

    def topology(self):
        """The DIGExtract Topology table (port 2) as a list of (column, value) strings."""
        return topology(self.digs)


def topology(digs):
    """A DIGExtract's Topology table (port 2) as a list of (column, value) strings."""
    from paraview import servermanager
    table = servermanager.Fetch(digs, idx=2)
    return [(table.GetColumnName(c), table.GetValue(0, c).ToString())
            for c in range(table.GetNumberOfColumns())]


def format_topology(title, rows):
    width = max(len(name) for name, _ in rows)
    lines = [title]
    lines += ["  %-*s  %s" % (width, name, value if value != "" else "-") for name, value in rows]
    return "\n".join(lines)


def _solid(display, colour, specular=0.0, ambient=0.0):
    display.ColorArrayName = ["POINTS", ""]
    display.AmbientColor = colour
    display.DiffuseColor = colour
    display.Specular = specular
    display.Ambient = ambient
    display.Diffuse = 1.0 - ambient


def show(chain, view, dig_scale=1.12, seed_radius=2.6, handles=False):
    """Shows voxels, DIGs and seed of the chain in the render view; with handles, also the
    handle loops (DIGExtract port 3) as magenta tubes and the DIGs of the paper's handle pairs
    (HandlePair >= 0) in blue. Returns the new proxies."""
    xi = chain.scale_factor()
    voxels = simple.Threshold(Input=chain.bfs, Scalars=["CELLS", "VoxelLabel"])
    voxels.LowerThreshold = 0.5
    voxels.UpperThreshold = 255
    voxels.ThresholdMethod = "Between"
    voxel_display = simple.Show(voxels, view)
    voxel_display.SetRepresentationType("Surface")
    _solid(voxel_display, GREY, ambient=0.3)

    # The DIG voxels as cubes a little larger than the grey ones (so they win the depth test),
    # as the paper draws them; the polylines of port 0 join the same voxel centres.
    cubes = simple.Glyph(Input=simple.OutputPort(chain.digs, 0), GlyphType="Box")
    cubes.OrientationArray = ["POINTS", "No orientation array"]
    cubes.ScaleArray = ["POINTS", "No scale array"]
    cubes.ScaleFactor = dig_scale / xi
    cubes.GlyphMode = "All Points"
    dig_display = simple.Show(cubes, view)
    _solid(dig_display, GREEN, ambient=0.15)

    seed = simple.Sphere(Center=chain.seed_world(), Radius=seed_radius / xi,
                         ThetaResolution=32, PhiResolution=32)
    seed_display = simple.Show(seed, view)
    _solid(seed_display, RED, specular=0.3)
    proxies = {"voxels": voxels, "cubes": cubes, "seed": seed}
    if handles:
        # The paired DIGs' voxels: a little larger again, so they cover the green cubes.
        paired = simple.Threshold(Input=simple.OutputPort(chain.digs, 0),
                                  Scalars=["CELLS", "HandlePair"])
        paired.LowerThreshold = 0
        paired.UpperThreshold = 1.0e9
        paired.ThresholdMethod = "Between"
        pair_cubes = simple.Glyph(Input=paired, GlyphType="Box")
        pair_cubes.OrientationArray = ["POINTS", "No orientation array"]
        pair_cubes.ScaleArray = ["POINTS", "No scale array"]
        pair_cubes.ScaleFactor = (dig_scale + 0.06) / xi
        pair_cubes.GlyphMode = "All Points"
        _solid(simple.Show(pair_cubes, view), BLUE, ambient=0.15)
        loops = simple.Tube(Input=simple.OutputPort(chain.digs, 3), Radius=0.9 / xi,
                            NumberofSides=12)
        _solid(simple.Show(loops, view), MAGENTA, specular=0.2, ambient=0.2)
        proxies.update({"pairs": pair_cubes, "loops": loops})
    return proxies


def white_background(view):
    """A white background and no orientation axes, like a paper figure."""
    if "UseColorPaletteForBackground" in view.ListProperties():  # ParaView >= 5.10
        view.UseColorPaletteForBackground = 0
    view.Background = WHITE
    view.OrientationAxesVisibility = 0


def _normalized(v):
    n = math.sqrt(sum(c * c for c in v))
    return [c / n for c in v]


def look_at(view, focus, direction, up=(0.0, 0.0, 1.0), zoom=1.0):
    """Camera on the ray focus + t*direction, the whole scene in the picture, then zoomed."""
    direction = _normalized(direction)
    view.CameraFocalPoint = list(focus)
    view.CameraPosition = [f + 10.0 * d for f, d in zip(focus, direction)]
    view.CameraViewUp = list(up)
    view.CameraParallelProjection = 0
    view.ResetCamera(False)
    # ResetCamera put the camera at the distance that frames the scene's bounding sphere; come
    # closer by the zoom factor (set through the properties, which the view pushes on Render).
    distance = view.GetActiveCamera().GetDistance() / zoom
    view.CameraFocalPoint = list(focus)
    view.CameraPosition = [f + distance * d for f, d in zip(focus, direction)]
    view.CameraViewUp = list(up)
