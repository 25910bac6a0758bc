"""pvpython: DIGExtract's outputs and properties as ParaView users get them.

- five output ports (DIGs, LevelGraph, Topology, HandleLoops, ArticulationPoints);
- EventPersistence (-1: 2 Tau) and ComputeHandleLoops, with XML domains equal to the class's
  clamps; GeodesicBFS's SeedEveryComponent (on);
- on Show, the handle loops are thick lines (LineWidth 5, rendered as tubes) of a solid colour
  of their own, the articulation points large spheres (the DIGRepresentation hints);
- the mug's table: genus 1, one handle loop, Agrees 1, the mesh's own topology beside it.
"""
import dig_test_support as support
from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403

support.load()
mesh, naive, repaired = support.repaired_chain("mug.vtp", 64)
bfs = GeodesicBFS(Input=repaired)
digs = DIGExtract(Input=bfs, Tau=5)
digs.UpdatePipeline()

names = [digs.SMProxy.GetOutputPortName(p) for p in range(digs.SMProxy.GetNumberOfOutputPorts())]
support.check(names == ["DIGs", "LevelGraph", "Topology", "HandleLoops", "ArticulationPoints"],
              "DIGExtract's output ports %s" % names)
support.check(bfs.SeedEveryComponent == 1, "GeodesicBFS seeds every component by default")
support.check(digs.EventPersistence == -1 and digs.ComputeHandleLoops == 1,
              "EventPersistence -1 (2 Tau) and ComputeHandleLoops on by default")


def range_domain(proxy, name):
    prop = proxy.SMProxy.GetProperty(name)
    it = prop.NewDomainIterator()
    it.Begin()
    while not it.IsAtEnd():
        domain = it.GetDomain()
        if domain.GetClassName() == "vtkSMIntRangeDomain":
            return domain
        it.Next()
    return None


domain = range_domain(digs, "EventPersistence")
support.check(domain is not None and domain.GetMinimumExists(0) and domain.GetMinimum(0) == -1
              and not domain.GetMaximumExists(0),
              "EventPersistence's XML range is the class's clamp (-1 .. no maximum)")
digs.EventPersistence = -7  # below the range: the class clamps to -1, as the domain says
digs.UpdatePipeline()
table = servermanager.Fetch(digs, idx=2)
support.check(support.table_value(table, "EventPersistence") == 10,
              "EventPersistence -1 means 2 * Tau (10)")
digs.EventPersistence = -1

table = servermanager.Fetch(digs, idx=2)


def cell(name):
    column = table.GetColumnByName(name)
    support.check(column is not None, "the table has %s" % name)
    return column.GetValue(0)


support.check(cell("Genus") == 1 and cell("HandleLoops") == 1 and cell("Agrees") == 1,
              "the mug: genus 1, one handle loop, verified (%s)" % cell("TopologyNote"))
support.check(cell("MeshGenus") == 1 and cell("MeshIsClosed") == 1,
              "the mesh's own topology is in the table")
loops = servermanager.Fetch(digs, idx=3)
support.check(loops.GetNumberOfCells() == 1 and loops.GetCellData().GetArray("HandleId")
              and loops.GetCellData().GetArray("Length").GetValue(0) >= 8,
              "port 3: one closed loop with HandleId and Length")

view = CreateRenderView()
loop_display = Show(OutputPort(digs, 3), view)
support.check(loop_display.LineWidth == 5 and loop_display.RenderLinesAsTubes == 1,
              "handle loops show as thick lines (width %s, tubes %s)"
              % (loop_display.LineWidth, loop_display.RenderLinesAsTubes))
support.check(loop_display.ColorArrayName[1] == ""
              and [round(c, 2) for c in loop_display.DiffuseColor] == [0.85, 0.1, 0.65],
              "handle loops have a solid colour of their own (%s, %s)"
              % (loop_display.ColorArrayName, list(loop_display.DiffuseColor)))
points_display = Show(OutputPort(digs, 4), view)
support.check(points_display.PointSize == 12 and points_display.RenderPointsAsSpheres == 1,
              "articulation points show as large spheres")
dig_display = Show(OutputPort(digs, 0), view)
support.check(dig_display.ColorArrayName[1] == "Level" and dig_display.LineWidth == 1,
              "the DIGs keep their own display (coloured by Level, thin lines)")
