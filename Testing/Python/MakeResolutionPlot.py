"""pvbatch: B1 and the Euler characteristic of the repaired voxel set against Resolution, for a
torus with a thin tube (major radius 1, tube radius 0.08), and NaiveVoxelize's Automatic answer.

    pvbatch MakeResolutionPlot.py PLUGIN OUTPUT_DIR [--no-check]

(Debian's ParaView needs an X display even for pvbatch: run it under
Testing/Python/run_with_xvfb.sh.) Writes OUTPUT_DIR/resolution-thin-torus.png and prints the
table it plots. The mesh is built here: a 96 x 16 grid on the torus, wrapped in both
directions, so it is closed (genus 1: B1 2, chi 0). For every Resolution from 16 to 96 the
chain NaiveVoxelize (voxel list) -> GracefulRepair -> VoxelTopology runs; Automatic sizing runs
once. Unless --no-check, the script checks that the plot was written with the curves' colours,
that the topology is right at the Automatic answer and at every Resolution above it that was
plotted, and that it is wrong at the Resolution just below; the exit code is 1 otherwise.

The README's image is Documentation/resolution-thin-torus.png, copied from an output folder of
this script.
"""
import argparse
import math
import os
import sys

from paraview import servermanager
from paraview.simple import LoadPlugin, TrivialProducer

from vtkmodules.vtkChartsCore import vtkAxis, vtkChart, vtkChartXY, vtkPlotPoints
from vtkmodules.vtkCommonCore import vtkFloatArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData, vtkTable
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter
from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter
from vtkmodules.vtkViewsContext2D import vtkContextView
import vtkmodules.vtkRenderingContextOpenGL2  # noqa: F401 (the charts' OpenGL back end)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401

parser = argparse.ArgumentParser()
parser.add_argument("plugin")
parser.add_argument("output")
parser.add_argument("--no-check", action="store_true")
args = parser.parse_args()
os.makedirs(args.output, exist_ok=True)
LoadPlugin(args.plugin, remote=False, ns=globals())  # NaiveVoxelize, GracefulRepair, ...


def thin_torus(R=1.0, r=0.08, nu=96, nv=16):
    points = vtkPoints()
    points.SetDataTypeToDouble()
    for i in range(nu):
        u = 2.0 * math.pi * i / nu
        for j in range(nv):
            v = 2.0 * math.pi * j / nv
            points.InsertNextPoint((R + r * math.cos(v)) * math.cos(u),
                                   (R + r * math.cos(v)) * math.sin(u), r * math.sin(v))
    cells = vtkCellArray()
    for i in range(nu):
        for j in range(nv):
            a, b = i * nv + j, ((i + 1) % nu) * nv + j
            c, d = ((i + 1) % nu) * nv + (j + 1) % nv, i * nv + (j + 1) % nv
            cells.InsertNextCell(3, [a, b, c])
            cells.InsertNextCell(3, [a, c, d])
    mesh = vtkPolyData()
    mesh.SetPoints(points)
    mesh.SetPolys(cells)
    return mesh


mesh = TrivialProducer()
mesh.GetClientSideObject().SetOutput(thin_torus())

rows = []
for resolution in range(16, 97, 2):
    naive = NaiveVoxelize(Input=mesh, SizingMode="Resolution", Resolution=resolution,
                          OutputType="Voxel list")
    repaired = GracefulRepair(Input=naive, Source=mesh)
    table = servermanager.Fetch(VoxelTopology(Input=repaired))
    b1 = table.GetColumnByName("B1").GetValue(0)
    chi = table.GetColumnByName("EulerCharacteristic").GetValue(0)
    rows.append((resolution, b1, chi))
automatic = NaiveVoxelize(Input=mesh, SizingMode="Automatic", OutputType="Voxel list")
automatic.UpdatePipeline()
answer = int(servermanager.Fetch(automatic).GetFieldData().GetArray("ChosenResolution").GetValue(0))
bound = int(servermanager.Fetch(automatic).GetFieldData().GetArray("SufficientResolution").GetValue(0))

print("Resolution  B1  chi   (the mesh: B1 2, chi 0; Automatic chose %d, the bound says %d)"
      % (answer, bound))
for resolution, b1, chi in rows:
    print("%10d %3d %4d%s" % (resolution, b1, chi, "   <- Automatic" if resolution == answer else ""))

# The plot: B1 (blue) and chi (orange) against Resolution, the mesh's values as thin lines.
data = vtkTable()
for name in ("Resolution", "B1", "chi", "B1 of the mesh", "chi of the mesh"):
    column = vtkFloatArray()
    column.SetName(name)
    data.AddColumn(column)
data.SetNumberOfRows(len(rows))
for k, (resolution, b1, chi) in enumerate(rows):
    for c, value in enumerate((resolution, b1, chi, 2, 0)):
        data.SetValue(k, c, value)
view = vtkContextView()
view.GetRenderWindow().SetSize(800, 450)
view.GetRenderWindow().SetOffScreenRendering(1)
view.GetRenderer().SetBackground(1, 1, 1)
chart = vtkChartXY()
view.GetScene().AddItem(chart)
chart.SetShowLegend(True)
chart.SetTitle("Thin torus (tube 0.16 across): the repaired voxel set's topology")
chart.GetAxis(vtkAxis.BOTTOM).SetTitle("Resolution (voxels along the longest side)")
chart.GetAxis(vtkAxis.LEFT).SetTitle("B1, Euler characteristic")
for column, colour, kind in ((1, (31, 119, 180), vtkChart.LINE), (2, (255, 127, 14), vtkChart.LINE),
                             (3, (31, 119, 180), vtkChart.LINE), (4, (255, 127, 14), vtkChart.LINE)):
    plot = chart.AddPlot(kind)
    plot.SetInputData(data, 0, column)
    plot.SetColor(colour[0], colour[1], colour[2], 255)
    plot.SetWidth(3.0 if column <= 2 else 1.0)
# The Automatic answer, as a green point on the mesh's B1.
marker = vtkTable()
for name in ("Resolution", "Automatic"):
    column = vtkFloatArray()
    column.SetName(name)
    marker.AddColumn(column)
marker.SetNumberOfRows(1)
marker.SetValue(0, 0, answer)
marker.SetValue(0, 1, 2)
point = chart.AddPlot(vtkChart.POINTS)
point.SetInputData(marker, 0, 1)
point.SetColor(44, 160, 44, 255)
point.SetMarkerStyle(vtkPlotPoints.CIRCLE)
point.SetMarkerSize(14)
view.GetRenderWindow().Render()
grab = vtkWindowToImageFilter()
grab.SetInput(view.GetRenderWindow())
grab.Update()
png = os.path.join(args.output, "resolution-thin-torus.png")
writer = vtkPNGWriter()
writer.SetFileName(png)
writer.SetInputConnection(grab.GetOutputPort())
writer.Write()
print("wrote", png)

if not args.no_check:
    failures = []
    by_resolution = {r: (b1, chi) for r, b1, chi in rows}
    for r, (b1, chi) in by_resolution.items():
        if r >= answer and (b1, chi) != (2, 0):
            failures.append("Resolution %d at or above the answer %d: B1 %d chi %d" % (r, answer, b1, chi))
    if answer - 1 in by_resolution and by_resolution[answer - 1] == (2, 0):
        failures.append("Resolution %d just below the answer keeps the topology" % (answer - 1))
    reader = vtkPNGReader()
    reader.SetFileName(png)
    reader.Update()
    image = reader.GetOutput()
    dims = image.GetDimensions()
    scalars = image.GetPointData().GetScalars()
    blue = orange = 0
    for i in range(0, scalars.GetNumberOfTuples(), 7):
        red, green, b = scalars.GetTuple(i)[:3]
        blue += 1 if (abs(red - 31) < 40 and abs(green - 119) < 40 and b > 140) else 0
        orange += 1 if (red > 200 and 90 < green < 170 and b < 60) else 0
    if dims[0] != 800 or dims[1] != 450 or blue < 50 or orange < 50:
        failures.append("plot %dx%d with %d blue and %d orange samples" % (dims[0], dims[1], blue, orange))
    for failure in failures:
        print("FAIL:", failure)
    sys.exit(1 if failures else 0)
