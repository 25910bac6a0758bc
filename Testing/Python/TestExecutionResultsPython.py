"""pvpython: DIGExtract's read-only results (Genus, PaperHandles, NumberOfLevels, NumberOfDIGs, the
information-only properties the Properties panel shows) are the current execution's, or -1
(unknown); never a previous execution's numbers.

ParaView 5.11 itself pulls information-only properties only in UpdatePipelineInformation (the
panel calls it after Apply, before the view has run the pipeline); the plugin's DIGSourceProxy
pulls them after every execution and forgets them on every change (Plugin/ServerManager). The
values are compared with the Topology table of the same execution, in both representations:
- before the first execution: -1;
- after UpdatePipeline (no UpdatePipelineInformation): the table's;
- after a change of Tau: -1, also after UpdatePipelineInformation (the old numbers must not come
  back), then the new table's after the next execution, different from the old;
- after a change upstream (NaiveVoxelize's Resolution): -1 until DIGExtract runs again;
- after an execution that fails (GeodesicBFS seeded far off the surface: no distances): -1.
"""
import dig_scene
import dig_test_support as support
from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403

support.load()
mesh = OpenDataFile(support.data("mug.vtp"))
RESULTS = ("Genus", "PaperHandles", "NumberOfLevels", "NumberOfDIGs")


def results(digs):
    return {name: digs.GetPropertyValue(name) for name in RESULTS}


def table(digs):
    topology = servermanager.Fetch(digs, idx=2)
    return {name: support.table_value(topology, name) for name in RESULTS}


def check_unknown(digs, when):
    values = results(digs)
    support.check(all(v == -1 for v in values.values()), "%s: all unknown (%s)" % (when, values))


def check_current(digs, when):
    """The properties, read before any fetch, equal the table of the execution that made them."""
    values = results(digs)
    expected = table(digs)  # the pipeline is up to date: Fetch does not run it again
    support.check(values == expected and values["Genus"] >= 0,
                  "%s: the table's values %s" % (when, values))
    return values


for output_type, representation in ((0, "image"), (1, "voxel list")):
    print("--", representation)
    chain = dig_scene.Chain(mesh, resolution=64, output_type=output_type)
    digs = DIGExtract(Input=chain.bfs, Tau=5)  # noqa: F405
    check_unknown(digs, "before DIGExtract has run")
    digs.UpdatePipelineInformation()
    check_unknown(digs, "after UpdatePipelineInformation, before it has run")

    digs.UpdatePipeline()
    tau5 = check_current(digs, "after UpdatePipeline at Tau 5")

    digs.Tau = 6
    check_unknown(digs, "after Tau 5 -> 6, before it runs")
    digs.UpdatePipelineInformation()  # what the Properties panel calls after Apply
    check_unknown(digs, "after Tau 6 and UpdatePipelineInformation")
    digs.UpdatePipeline()
    tau6 = check_current(digs, "after UpdatePipeline at Tau 6")
    support.check(tau6["NumberOfLevels"] != tau5["NumberOfLevels"],
                  "Tau 6 gives other levels than Tau 5 (%d, %d): the values are new"
                  % (tau6["NumberOfLevels"], tau5["NumberOfLevels"]))

    chain.naive.Resolution = 56
    check_unknown(digs, "after NaiveVoxelize's Resolution 64 -> 56 upstream")
    servermanager.Fetch(digs, idx=0)  # any update of the pipeline counts, a Fetch as well
    check_current(digs, "after a Fetch at Resolution 56")

    chain.bfs.SeedMode = "Point"
    chain.bfs.SeedPoint = [100.0, 100.0, 100.0]  # far from the mug: GeodesicBFS refuses it
    check_unknown(digs, "after GeodesicBFS's seed changed")
    digs.UpdatePipeline()
    check_unknown(digs, "after an execution without distances (the seed is off the surface)")
    ResetSession()
    support.load()
    mesh = OpenDataFile(support.data("mug.vtp"))
