"""pvpython: a ParaView state file (.pvsm) of the whole chain saves and loads back with the same
outputs, in both representations.

The chain (NaiveVoxelize -> GracefulRepair -> GeodesicBFS -> DIGExtract, and VoxelTopology on
the repaired set) is built with settings other than the defaults (the seed on the handle), every output port is fetched
and fingerprinted (structure, coordinates, connectivity, every array, the tables' rows);
SaveState, ResetSession, LoadState; the settings must be back, DIGExtract's read-only results
unknown until the loaded chain runs (a state file does not carry them) and then the table's,
and every output equal to its fingerprint from before. The fingerprints are not blind: the
same DIGExtract at another Tau differs.
"""
import os
import tempfile

import dig_scene
import dig_test_support as support
from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403

SETTINGS = {"NaiveVoxelize": {"Resolution": 72, "Padding": 3},
            "GracefulRepair": {"RepairJumps": 1},
            "GeodesicBFS": {"SeedMode": "Point", "SeedTolerance": 3.0},
            "DIGExtract": {"Tau": 4}}
LABELS = ["NaiveVoxelize", "GracefulRepair", "GeodesicBFS", "DIGExtract", "VoxelTopology"]


def build(output_type):
    mesh = OpenDataFile(support.data("mug.vtp"))
    mesh.UpdatePipeline()
    points = servermanager.Fetch(mesh).GetPoints()
    handle = max((points.GetPoint(i) for i in range(points.GetNumberOfPoints())),
                 key=lambda p: p[0])
    chain = dig_scene.Chain(mesh, resolution=None, output_type=output_type)
    for proxy in (chain.naive, chain.repaired, chain.bfs, chain.digs):
        for name, value in SETTINGS[proxy.GetXMLName()].items():
            proxy.SetPropertyWithName(name, value)
    chain.bfs.SeedPoint = list(handle)
    topology = VoxelTopology(Input=chain.repaired)  # noqa: F405
    for proxy in (chain.naive, chain.repaired, chain.bfs, chain.digs, topology):
        RenameSource(proxy.GetXMLName(), proxy)


def sources():
    return {key[0]: proxy for key, proxy in GetSources().items()}


def outputs():
    found = sources()
    return {"%s:%d" % (label, port): support.fingerprint(found[label], port)
            for label in LABELS for port in range(found[label].GetNumberOfOutputPorts())}


def settings():
    found = sources()
    return {label: {name: str(found[label].GetPropertyValue(name)) for name in values}
            for label, values in SETTINGS.items()}


folder = tempfile.mkdtemp(prefix="dig-state-")
for output_type, representation in ((0, "image"), (1, "voxel list")):
    print("--", representation)
    support.load()
    build(output_type)
    before_names, before_settings, before = sorted(sources()), settings(), outputs()
    seed_before = list(sources()["GeodesicBFS"].SeedPoint)
    state = os.path.join(folder, "chain-%d.pvsm" % output_type)
    SaveState(state)
    support.check(os.path.getsize(state) > 0, "SaveState wrote %s" % state)

    ResetSession()
    support.check(not GetSources(), "ResetSession removed the chain")
    support.load()
    LoadState(state)
    found = sources()
    support.check(sorted(found) == before_names, "the state brought back %s" % before_names)
    support.check(settings() == before_settings, "the settings are back: %s" % before_settings)
    support.check(list(found["GeodesicBFS"].SeedPoint) == seed_before,
                  "GeodesicBFS's seed point is back (%s)" % seed_before)
    support.check(found["DIGExtract"].Genus == -1,
                  "DIGExtract's Genus is unknown until the loaded chain runs")

    after = outputs()
    support.check(sorted(after) == sorted(before), "the same output ports: %s" % sorted(before))
    for key in sorted(before):
        differences = support.fingerprint_differences(before[key], after[key])
        support.check(not differences, "%s is the same after SaveState and LoadState (%s)%s"
                      % (key, support.describe_fingerprint(before[key]),
                         "; differs: %s" % differences if differences else ""))
    digs = found["DIGExtract"]
    topology = servermanager.Fetch(digs, idx=2)
    genus = support.table_value(topology, "Genus")
    support.check(digs.Genus == genus == 1 and digs.NumberOfLevels ==
                  support.table_value(topology, "NumberOfLevels"),
                  "the loaded DIGExtract's results are its table's once it has run (the mug's "
                  "Genus %d, %d levels)" % (genus, digs.NumberOfLevels))

    digs.Tau = 5
    changed = support.fingerprint_differences(before["DIGExtract:0"],
                                              support.fingerprint(digs, 0))
    support.check(changed, "the fingerprint tells Tau 4 from Tau 5 (%s)" % changed)
    ResetSession()
