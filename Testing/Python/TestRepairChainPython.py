"""pvpython: NaiveVoxelize -> GracefulRepair -> VoxelTopology on the shipped torus and mug."""
import dig_test_support as support
from paraview.simple import *  # noqa: F401,F403

support.load()
value = support.table_value
for name, genus in (("torus.stl", 1), ("mug.vtp", 1)):
    mesh, naive, repaired = support.repaired_chain(name)
    topology = VoxelTopology(Input=repaired)
    naive_topology = VoxelTopology(Input=repaired, Domain="Naive only")
    table = support.fetch(topology)
    naive_table = support.fetch(naive_topology)

    image = support.fetch(repaired)
    steiner = int(support.field(image, "NumberOfSteinerVoxels"))
    print("%s: naive chi %d B2 %d | repaired chi %d B0 %d B1 %d B2 %d genus %d, Steiner %d" % (
        name, value(naive_table, "EulerCharacteristic"), value(naive_table, "B2"),
        value(table, "EulerCharacteristic"), value(table, "B0"), value(table, "B1"),
        value(table, "B2"), value(table, "Genus"), steiner))
    support.check(value(table, "Genus") == genus, "%s: repaired genus %d" % (name, genus))
    support.check(value(table, "B0") == 1 and value(table, "B2") == 1,
                  "%s: one shell enclosing one cavity" % name)
    support.check(value(table, "IsSeparating") == 1, "%s: separating" % name)
    support.check(steiner > 0 and value(table, "NumberOfVoxels") ==
                  value(naive_table, "NumberOfVoxels") + steiner,
                  "%s: Steiner voxels are the difference of the two sets" % name)
