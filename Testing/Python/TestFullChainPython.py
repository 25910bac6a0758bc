"""pvpython: mesh -> NaiveVoxelize -> GracefulRepair -> GeodesicBFS -> DIGExtract, Genus from
the table, on the shipped mug (genus 1) and icosahedron (genus 0)."""
import dig_test_support as support
from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403

support.load()
for name, genus in (("mug.vtp", 1), ("icosahedron.vtp", 0)):
    mesh, naive, repaired = support.repaired_chain(name)
    distance = GeodesicBFS(Input=repaired)
    digs = DIGExtract(Input=distance, Tau=2)
    digs.UpdatePipeline()
    table = servermanager.Fetch(digs, idx=2)
    curves = servermanager.Fetch(digs, idx=0)
    graph = servermanager.Fetch(digs, idx=1)

    def value(column):
        return support.table_value(table, column)

    print("%s: Genus %d PaperHandles %d Splits %d Merges %d DIGs %d levels %d | voxel B0 %d B1 %d B2 %d chi %d"
          % (name, value("Genus"), value("PaperHandles"), value("SplitEvents"), value("MergeEvents"),
             value("NumberOfDIGs"), value("NumberOfLevels"), value("B0"), value("B1"), value("B2"),
             value("EulerCharacteristic")))
    support.check(value("Genus") == genus, "%s: genus %d read from the DIGs" % (name, genus))
    support.check(value("Agrees") == 1, "%s: agrees with the voxel set's Betti numbers" % name)
    support.check(curves.GetNumberOfPoints() > 0 and curves.GetNumberOfLines() > 0,
                  "%s: DIG voxels and polylines" % name)
    for array in ("Level", "Distance", "ComponentId", "VoxelLabel"):
        support.check(curves.GetPointData().GetArray(array) is not None,
                      "%s: DIG point array %s" % (name, array))
    for array in ("Level", "ComponentId", "IsClosed", "IsZeroMinimal", "NumberOfVoxels"):
        support.check(curves.GetCellData().GetArray(array) is not None,
                      "%s: DIG cell array %s" % (name, array))
    support.check(graph.GetNumberOfPoints() > 0 and graph.GetPointData().GetArray("NodeKind") is not None,
                  "%s: level graph nodes" % name)
    # cycle rank of the fetched graph = genus
    parent = list(range(graph.GetNumberOfPoints()))

    def find(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x
    components = graph.GetNumberOfPoints()
    for c in range(graph.GetNumberOfCells()):
        ids = graph.GetCell(c).GetPointIds()
        a, b = find(ids.GetId(0)), find(ids.GetId(1))
        if a != b:
            parent[a] = b
            components -= 1
    rank = graph.GetNumberOfCells() - graph.GetNumberOfPoints() + components
    support.check(rank == genus, "%s: the level graph's cycle rank is %d" % (name, rank))
