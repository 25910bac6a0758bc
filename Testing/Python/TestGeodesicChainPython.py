"""pvpython: NaiveVoxelize -> GracefulRepair -> GeodesicBFS on the shipped torus and mug, the
seed given as a world point (a mesh vertex)."""
import numpy
import dig_test_support as support
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.util.numpy_support import vtk_to_numpy

support.load()
for name, vertex in (("torus.stl", 37), ("mug.vtp", 123)):
    mesh, naive, repaired = support.repaired_chain(name)
    seed = support.fetch(mesh).GetPoint(vertex)
    bfs = GeodesicBFS(Input=repaired, SeedMode="Point", SeedPoint=list(seed))
    image = support.fetch(bfs)

    xi = support.field(image, "ScaleFactor")
    labels = vtk_to_numpy(image.GetCellData().GetArray("VoxelLabel"))
    distance_array = image.GetCellData().GetArray("GeodesicDistance")
    support.check(distance_array is not None, "%s: GeodesicDistance cell array" % name)
    distance = vtk_to_numpy(distance_array)
    support.check(len(distance) == image.GetNumberOfCells() == len(labels),
                  "%s: one distance per cell" % name)

    # Lattice coordinates of every cell: cell (i, j, k) of the extent is voxel (i, j, k).
    e = image.GetExtent()
    nx, ny, nz = e[1] - e[0], e[3] - e[2], e[5] - e[4]
    cells = numpy.arange(nx * ny * nz)
    lattice = numpy.stack([e[0] + cells % nx, e[2] + (cells // nx) % ny, e[4] + cells // (nx * ny)],
                          axis=1)
    voxels = labels != 0

    # The seed voxel: the voxel nearest to the seed point (scaled space), first in cell order.
    scaled = numpy.array(seed) * xi
    d2 = numpy.where(voxels, ((lattice - scaled) ** 2).sum(axis=1), numpy.inf)
    nearest = int(numpy.argmin(d2))
    zeros = numpy.flatnonzero(distance == 0)
    print("%s: %d voxels, seed point %s -> voxel %s (%.2f voxels away)" % (
        name, voxels.sum(), tuple(round(c, 4) for c in seed), tuple(lattice[nearest]),
        numpy.sqrt(d2[nearest])))
    support.check(len(zeros) == 1 and zeros[0] == nearest,
                  "%s: distance 0 exactly at the voxel nearest the seed point" % name)
    seeds = image.GetFieldData().GetArray("SeedVoxels")
    support.check(seeds.GetNumberOfTuples() == 1 and
                  tuple(int(c) for c in seeds.GetTuple3(0)) == tuple(int(c) for c in lattice[nearest]),
                  "%s: SeedVoxels names that voxel" % name)

    maximum = int(distance.max())
    support.check(maximum > 0 and maximum == support.field(image, "LargestGeodesicDistance"),
                  "%s: maximum distance %d > 0 equals LargestGeodesicDistance" % (name, maximum))
    support.check(support.field(image, "NumberOfUnreachedVoxels") == 0 and
                  bool((distance[voxels] >= 0).all()),
                  "%s: every voxel of the connected surface is reached" % name)
    support.check(support.field(image, "NumberOfReachedVoxels") == voxels.sum(),
                  "%s: NumberOfReachedVoxels is the number of voxels" % name)
    support.check(bool((distance[~voxels] == -1).all()), "%s: empty cells are -1" % name)
    # 26-neighbors differ by at most 1: compare each voxel with its neighbors along the grid.
    grid = distance.reshape(nz, ny, nx)
    worst = 0
    for dz in (-1, 0, 1):
        for dy in (-1, 0, 1):
            for dx in (0, 1):
                if dx == 0 and (dy, dz) <= (0, 0):
                    continue
                a = grid[max(0, -dz):nz - max(0, dz), max(0, -dy):ny - max(0, dy), 0:nx - dx]
                b = grid[max(0, dz):nz - max(0, -dz), max(0, dy):ny - max(0, -dy), dx:nx]
                both = (a >= 0) & (b >= 0)
                if both.any():
                    worst = max(worst, int(numpy.abs(a[both] - b[both]).max()))
    support.check(worst == 1, "%s: 26-neighbors differ by at most 1" % name)
