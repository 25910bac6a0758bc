"""Shared set-up of the pvpython tests: load the plugin named on the command line."""
import os
import sys

from paraview import servermanager
from paraview.simple import LoadPlugin, OpenDataFile

PLUGIN = sys.argv[1]
DATA = sys.argv[2]


def load():
    """Loads the DIG plugin into paraview.simple (as the GUI's Plugin Manager would)."""
    LoadPlugin(PLUGIN, remote=False, ns=sys.modules["__main__"].__dict__)


def data(name):
    return os.path.join(DATA, name)


def repaired_chain(name, resolution=96):
    """The head of the chain tests on the shipped mesh `name`: its reader, NaiveVoxelize of it at
    `resolution` and GracefulRepair of that (the mesh its source), as (mesh, naive, repaired)."""
    filters = sys.modules["__main__"]  # where load() put the plugin's filters
    mesh = OpenDataFile(data(name))
    naive = filters.NaiveVoxelize(Input=mesh, Resolution=resolution)
    return mesh, naive, filters.GracefulRepair(Input=naive, Source=mesh)


def table_value(table, column):
    """The value in `column` of a fetched vtkTable's first row."""
    array = table.GetColumnByName(column)
    if array is None:
        raise LookupError("missing table column %s" % column)
    return array.GetValue(0)


def fetch(proxy):
    proxy.UpdatePipeline()
    return servermanager.Fetch(proxy)


def field(dataset, name):
    array = dataset.GetFieldData().GetArray(name)
    if array is None:  # an explicit check: `python -O` removes assert statements
        raise LookupError("missing field array %s" % name)
    return array.GetValue(0)


def check(condition, message):
    if not condition:
        print("FAIL:", message)
        sys.exit(1)
    print("ok:", message)


def fingerprint(proxy, port=0):
    """What one output holds, for an exact comparison (same_fingerprints): its class, its
    structure (image extent, origin and spacing; point coordinates and cell connectivity) and
    every array (point, cell, field), or a table's columns and rows. Values are numpy arrays or
    lists."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    data_object = servermanager.Fetch(proxy, idx=port)
    result = {"class": data_object.GetClassName()}
    if data_object.IsA("vtkTable"):
        result["columns"] = [data_object.GetColumnName(c)
                             for c in range(data_object.GetNumberOfColumns())]
        result["rows"] = [[data_object.GetValue(r, c).ToString()
                           for c in range(data_object.GetNumberOfColumns())]
                          for r in range(data_object.GetNumberOfRows())]
        return result
    result["points"] = data_object.GetNumberOfPoints()
    result["cells"] = data_object.GetNumberOfCells()
    if data_object.IsA("vtkImageData"):
        result["extent"] = list(data_object.GetExtent())
        result["origin"] = list(data_object.GetOrigin())
        result["spacing"] = list(data_object.GetSpacing())
    if data_object.IsA("vtkPointSet") and data_object.GetPoints() is not None:
        result["coordinates"] = vtk_to_numpy(data_object.GetPoints().GetData())
    if data_object.IsA("vtkPolyData"):
        for kind in ("Verts", "Lines", "Polys", "Strips"):
            cells = getattr(data_object, "Get" + kind)()
            result[kind.lower()] = (vtk_to_numpy(cells.GetOffsetsArray()),
                                    vtk_to_numpy(cells.GetConnectivityArray()))
    for attributes, where in ((data_object.GetPointData(), "point"),
                              (data_object.GetCellData(), "cell"),
                              (data_object.GetFieldData(), "field")):
        for a in range(attributes.GetNumberOfArrays()):
            array = attributes.GetAbstractArray(a)
            if array.IsA("vtkDataArray"):
                values = vtk_to_numpy(array)
            else:
                values = [array.GetVariantValue(i).ToString()
                          for i in range(array.GetNumberOfValues())]
            result["%s array %s" % (where, array.GetName())] = values
    return result


def _same(a, b):
    import numpy
    if isinstance(a, tuple) or isinstance(b, tuple):
        return (isinstance(a, tuple) and isinstance(b, tuple) and len(a) == len(b)
                and all(_same(x, y) for x, y in zip(a, b)))
    if hasattr(a, "dtype") or hasattr(b, "dtype"):
        return numpy.array_equal(numpy.asarray(a), numpy.asarray(b))
    return a == b


def fingerprint_differences(first, second):
    """The entries of two fingerprints that differ (missing on one side included)."""
    return sorted(key for key in set(first) | set(second)
                  if key not in first or key not in second or not _same(first[key],
                                                                        second[key]))


def describe_fingerprint(fp):
    """A short summary of a fingerprint for test output."""
    if "rows" in fp:
        return "%s, %d columns, %d rows" % (fp["class"], len(fp["columns"]), len(fp["rows"]))
    arrays = [key.split(" array ")[1] for key in sorted(fp) if " array " in key]
    return "%s, %d points, %d cells, arrays %s" % (fp["class"], fp["points"], fp["cells"],
                                                   ", ".join(arrays) or "-")
