"""pvbatch under MPI: NaiveVoxelize -> GracefulRepair -> GeodesicBFS -> DIGExtract on a mesh
distributed over the ranks gives the same topology table as the chain on one process.

Two runs of this script, chained by ctest fixtures:
  pvbatch TestMPIChain.py <plugin> <data> --write-reference <file.json>
      one process: the plain chain on Data/mug.vtp; writes the table and the filters' counts.
  mpiexec -n 2 pvbatch TestMPIChain.py <plugin> <data> --compare <file.json>
      the mug distributed over the ranks by D3 (each rank a different, disjoint part; checked),
      then the same chain; the filters gather the mesh. Rank 0's table and counts must equal
      the reference; the other ranks' outputs must be empty (the results live on rank 0).
Both output types of NaiveVoxelize (Image, Voxel list) are run. Nothing is hard-coded: the
reference is whatever the one-process chain computes.
"""
import json
import os
import sys

import dig_test_support as support
from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403

# The table columns the issue names; every column of the table is compared, these must exist.
TOPOLOGY = ("Genus", "PaperHandles", "SplitEvents", "MergeEvents", "B0", "B1", "B2",
            "EulerCharacteristic")
# Field data of the voxel outputs that shows the whole mesh was used exactly once.
FIELDS = {
    "naive": ("NumberOfVoxels", "NumberOfTriangles", "NumberOfDegenerateTriangles"),
    "repaired": ("NumberOfVoxels", "NumberOfSteinerVoxels", "NumberOfJumpSteinerVoxels",
                 "NumberOfTunnelSteinerVoxels"),
    "distance": ("LargestGeodesicDistance", "NumberOfReachedVoxels", "NumberOfUnreachedVoxels"),
}
OUTPUT_TYPES = ("Image", "Voxel list")
RESOLUTION = 96
TAU = 2

if len(sys.argv) != 5 or sys.argv[3] not in ("--write-reference", "--compare"):
    print("usage: TestMPIChain.py <plugin> <data> --write-reference|--compare <file.json>")
    sys.exit(2)
MODE, REFERENCE = sys.argv[3], sys.argv[4]
if MODE == "--write-reference" and os.path.exists(REFERENCE):
    os.remove(REFERENCE)  # a failed run must not leave an old reference behind

support.load()
ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()
print("data server processes:", ranks)
FAILURES = []


def expect(condition, message):
    """Like support.check, but goes on, so that one run shows every difference."""
    print("ok:" if condition else "FAIL:", message)
    if not condition:
        FAILURES.append(message)


def fetch_rank(proxy, rank, port=0):
    """That rank's own output (Fetch with a process id: no append across ranks)."""
    return servermanager.Fetch(proxy, rank, idx=port)


def table_row(table):
    row = {}
    for c in range(table.GetNumberOfColumns()):
        column = table.GetColumn(c)
        if column.IsA("vtkDataArray"):
            row[table.GetColumnName(c)] = column.GetTuple1(0)
        else:
            row[table.GetColumnName(c)] = column.GetValue(0)
    return row


def voxel_output(data, names):
    """The field values `names` and the size of an image or a voxel list."""
    values = {}
    for name in names:
        array = data.GetFieldData().GetArray(name)
        values[name] = array.GetTuple1(0) if array is not None else None
    if data.IsA("vtkImageData"):
        values["Extent"] = list(data.GetExtent())
    values["Points"] = data.GetNumberOfPoints()
    values["Cells"] = data.GetNumberOfCells()
    return values


def is_empty(data):
    return data is None or (data.GetNumberOfPoints() == 0 and data.GetNumberOfCells() == 0)


def owned_polygons(piece):
    """Polygons of a rank's piece without the ghost copies of other ranks' cells."""
    ghosts = piece.GetCellData().GetArray("vtkGhostType")
    if ghosts is None:
        return piece.GetNumberOfPolys()
    duplicates = sum(1 for c in range(piece.GetNumberOfCells()) if ghosts.GetValue(c) & 1)
    return piece.GetNumberOfPolys() - duplicates


reader = XMLPolyDataReader(FileName=[support.data("mug.vtp")])
if MODE == "--write-reference":
    support.check(ranks == 1, "the reference runs on one process")
    mesh = reader
else:
    support.check(ranks > 1, "the comparison runs on %d processes" % ranks)
    # Distribute the mug: D3 splits it spatially, each cell on exactly one rank; its output is
    # an unstructured grid, ExtractSurface makes it polydata again. (RedistributeDataSet would
    # be the newer filter, but on Debian 12 it loses the cells it sends: its XML exchange fails
    # to parse, "not well-formed (invalid token)".)
    d3 = D3(Input=reader)
    d3.BoundaryMode = "Assign cells uniquely"
    mesh = ExtractSurface(Input=d3)

result = {"ranks": ranks}
chains = {}
for output_type in OUTPUT_TYPES:
    naive = NaiveVoxelize(Input=mesh, Resolution=RESOLUTION, OutputType=output_type)
    repaired = GracefulRepair(Input=naive, Source=mesh)
    distance = GeodesicBFS(Input=repaired)
    digs = DIGExtract(Input=distance, Tau=TAU)
    digs.UpdatePipeline()
    chains[output_type] = {"naive": naive, "repaired": repaired, "distance": distance,
                           "digs": digs}

    run = {}
    table = fetch_rank(digs, 0, 2)
    support.check(table.GetNumberOfRows() == 1,
                  "%s: rank 0 holds the one-row topology table" % output_type)
    run["table"] = table_row(table)
    for column in TOPOLOGY:
        support.check(column in run["table"], "%s: table column %s" % (output_type, column))
    for name in FIELDS:
        run[name] = voxel_output(fetch_rank(chains[output_type][name], 0), FIELDS[name])
    print("%s table:" % output_type, json.dumps(run["table"], sort_keys=True))
    result[output_type] = run

if MODE == "--write-reference":
    whole = fetch_rank(reader, 0)
    result["mesh"] = {"Polys": whole.GetNumberOfPolys(), "Points": whole.GetNumberOfPoints()}
    with open(REFERENCE, "w") as stream:
        json.dump(result, stream, indent=1, sort_keys=True)
    print("wrote", REFERENCE)
    sys.exit(0)

with open(REFERENCE) as stream:
    reference = json.load(stream)
support.check(reference["ranks"] == 1, "the reference was computed on one process")

# Same topology table, same voxels, every triangle voxelized once (no rank read the whole file).
for output_type in OUTPUT_TYPES:
    mine, theirs = result[output_type], reference[output_type]
    for column in sorted(set(theirs["table"]) | set(mine["table"])):
        expect(mine["table"].get(column) == theirs["table"].get(column),
               "%s: table %s: %s (one process: %s)"
               % (output_type, column, mine["table"].get(column), theirs["table"].get(column)))
    for name in FIELDS:
        for key in sorted(theirs[name]):
            expect(mine[name].get(key) == theirs[name][key],
                   "%s: %s %s: %s (one process: %s)"
                   % (output_type, name, key, mine[name].get(key), theirs[name][key]))

# The mesh really is distributed: every rank holds a non-empty part, the parts are disjoint
# (their owned cells add up to the whole mug's; Fetch asks for a ghost level, which the
# filters do not) and lie in different places.
pieces = [fetch_rank(mesh, r) for r in range(ranks)]
counts = [owned_polygons(p) for p in pieces]
print("polygons per rank:", counts, "whole mesh:", reference["mesh"]["Polys"])
for r, piece in enumerate(pieces):
    print("rank %d bounds:" % r, ["%.4g" % b for b in piece.GetBounds()])
expect(all(c > 0 for c in counts), "every rank holds a part of the mesh")
expect(sum(counts) == reference["mesh"]["Polys"], "the parts add up to the whole mesh")
expect(len(set(tuple(p.GetBounds()) for p in pieces)) == ranks, "the ranks hold different parts")

# The results live on rank 0: the other ranks' outputs are empty.
for output_type in OUTPUT_TYPES:
    chain = chains[output_type]
    for r in range(1, ranks):
        for name, label in (("naive", "NaiveVoxelize"), ("repaired", "GracefulRepair"),
                            ("distance", "GeodesicBFS")):
            expect(is_empty(fetch_rank(chain[name], r)),
                   "%s: rank %d: %s output empty" % (output_type, r, label))
        for port in (0, 1):
            expect(is_empty(fetch_rank(chain["digs"], r, port)),
                   "%s: rank %d: DIGExtract port %d empty" % (output_type, r, port))
        expect(fetch_rank(chain["digs"], r, 2).GetNumberOfRows() == 0,
               "%s: rank %d: DIGExtract table empty" % (output_type, r))

if FAILURES:
    print("%d checks failed" % len(FAILURES))
    sys.exit(1)
