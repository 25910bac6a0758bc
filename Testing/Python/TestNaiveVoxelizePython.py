"""pvpython: NaiveVoxelize from paraview.simple in both sizing modes, arrays via Fetch."""
import dig_test_support as support
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.util.numpy_support import vtk_to_numpy

support.load()
mesh = OpenDataFile(support.data("torus.stl"))

by_resolution = NaiveVoxelize(Input=mesh, SizingMode="Resolution", Resolution=48, Padding=2)
image = support.fetch(by_resolution)
labels = vtk_to_numpy(image.GetCellData().GetArray("VoxelLabel"))
triangles = vtk_to_numpy(image.GetCellData().GetArray("TriangleId"))
axes = vtk_to_numpy(image.GetCellData().GetArray("FunctionalAxis"))
count = int(support.field(image, "NumberOfVoxels"))
xi = support.field(image, "ScaleFactor")

support.check(count > 1000 and count == int((labels == 1).sum()),
              "NumberOfVoxels (%d) counts the VoxelLabel = 1 cells" % count)
support.check(set(labels.tolist()) == {0, 1}, "labels are 0 and 1 only")
support.check(((triangles >= 0) == (labels == 1)).all(), "TriangleId is set exactly on voxels")
support.check(set(axes[labels == 1].tolist()) <= {0, 1, 2} and (axes[labels == 0] == -1).all(),
              "FunctionalAxis is 0, 1, 2 on voxels and -1 elsewhere")
triangle_count = int(support.field(image, "NumberOfTriangles"))
support.check(triangles.max() < triangle_count, "TriangleId is a triangle index")
bounds = mesh.GetDataInformation().GetBounds()
longest = max(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4])
support.check(abs(xi - 48 / longest) < 1e-12, "Resolution mode: xi = 48 / longest side (%g)" % xi)
dims = image.GetDimensions()
support.check(max(d - 1 for d in dims) in (48 + 5, 48 + 4, 48 + 6),
              "Resolution mode: 48 voxels along the longest side plus padding (%s)" % (dims,))

# ScaleFactor mode on the same lattice gives the same voxels.
by_scale = NaiveVoxelize(Input=mesh, SizingMode="ScaleFactor", ScaleFactor=xi, Padding=0)
image2 = support.fetch(by_scale)
labels2 = vtk_to_numpy(image2.GetCellData().GetArray("VoxelLabel"))
support.check(int(support.field(image2, "NumberOfVoxels")) == count,
              "ScaleFactor mode with the same xi gives the same %d voxels" % count)
support.check(image2.GetDimensions()[0] == image.GetDimensions()[0] - 4,
              "Padding 0 removes two layers on each side")
print("voxels %d, scale factor %g" % (count, xi))
