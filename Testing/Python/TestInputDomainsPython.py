"""pvpython: which DIG filters ParaView's Filters menu offers for a selected output.

pqFiltersMenuReaction enables a filter when its Input property, given the selected output as
an unchecked input, is in all its domains (vtkSMInputProperty::IsInDomains); paraview.simple
checks no domain, so a filter the menu greys out still runs from Python. This test asks every
filter's prototype, as the menu does, for every output of the chain in both representations
(image and voxel list), the mesh, the DIGs and the tables, against the table worked out from
what each filter reads:
- NaiveVoxelize: a vtkPolyData with cells that is neither a voxel list nor DIGs (ParaView's data
  information does not count polygons: the level graph, lines only, is offered too, and
  NaiveVoxelize then says it has no polygons to voxelize);
- GracefulRepair, VoxelTopology, GeodesicBFS: a voxel set (ScaleFactor field; VoxelLabel on the
  cells of an image, on the points of a voxel list);
- DIGExtract: a voxel set with GeodesicDistance (a GeodesicBFS output).
"""
import dig_scene
import dig_test_support as support
from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403

support.load()
mesh = OpenDataFile(support.data("mug.vtp"))
FILTERS = ["NaiveVoxelize", "GracefulRepair", "VoxelTopology", "GeodesicBFS", "DIGExtract"]
VOXEL_FILTERS = {"GracefulRepair", "VoxelTopology", "GeodesicBFS"}

selections = [("the mesh", mesh, 0, {"NaiveVoxelize"})]
for output_type, representation in ((0, "image"), (1, "voxel list")):
    chain = dig_scene.Chain(mesh, resolution=40, output_type=output_type)
    voxel_topology = VoxelTopology(Input=chain.repaired)  # noqa: F405
    selections += [
        ("NaiveVoxelize (%s)" % representation, chain.naive, 0, VOXEL_FILTERS),
        ("GracefulRepair (%s)" % representation, chain.repaired, 0, VOXEL_FILTERS),
        ("GeodesicBFS (%s)" % representation, chain.bfs, 0, VOXEL_FILTERS | {"DIGExtract"}),
        ("DIGExtract DIGs (%s)" % representation, chain.digs, 0, set()),
        ("DIGExtract level graph (%s)" % representation, chain.digs, 1, {"NaiveVoxelize"}),
        ("DIGExtract Topology table (%s)" % representation, chain.digs, 2, set()),
        ("VoxelTopology table (%s)" % representation, voxel_topology, 0, set()),
    ]
    voxel_topology.UpdatePipeline()
    support.check(chain.naive.GetDataInformation().GetDataSetTypeAsString()
                  == ("vtkImageData" if output_type == 0 else "vtkPolyData"),
                  "NaiveVoxelize's %s is a %s" % (representation,
                                                  chain.naive.GetDataInformation()
                                                  .GetDataSetTypeAsString()))

proxy_manager = servermanager.ProxyManager().SMProxyManager


def offered(name, source, port):
    """Whether the Filters menu enables `name` with (source, port) selected."""
    prototype = proxy_manager.GetPrototypeProxy("filters", name)
    prototype_input = prototype.GetProperty("Input")
    prototype_input.RemoveAllUncheckedProxies()
    prototype_input.AddUncheckedInputConnection(source.SMProxy, port)
    accepted = bool(prototype_input.IsInDomains())
    prototype_input.RemoveAllUncheckedProxies()
    return accepted


print("%-38s %s" % ("selected output", "  ".join("%-14s" % f for f in FILTERS)))
rows = []
for label, source, port, expected in selections:
    source.UpdatePipeline()
    row = {name: offered(name, source, port) for name in FILTERS}
    rows.append((label, row, expected))
    print("%-38s %s" % (label, "  ".join("%-14s" % ("enabled" if row[f] else "-")
                                         for f in FILTERS)))
wrong = []
for label, row, expected in rows:  # every row reported, then the verdict
    enabled = {name for name, accepted in row.items() if accepted}
    if enabled == expected:
        print("ok: %s: the menu offers %s" % (label, sorted(expected)))
    else:
        print("wrong: %s: the menu offers %s, not %s" % (label, sorted(enabled), sorted(expected)))
        wrong.append(label)
support.check(not wrong, "the menu offers what each filter reads, for every output (wrong: %s)"
              % wrong)
