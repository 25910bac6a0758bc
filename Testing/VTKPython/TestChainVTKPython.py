"""Plain VTK Python (vtkmodules, no ParaView): the package `dig` built by vtk_module_wrap_python
runs NaiveVoxelize -> GracefulRepair -> GeodesicBFS -> DIGExtract, and VoxelTopology, on the
shipped meshes of known genus, with both voxel representations.

    python3 TestChainVTKPython.py <Data folder>    (PYTHONPATH holds the dig package)
"""
import os
import sys

from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPolyData
from vtkmodules.vtkCommonExecutionModel import vtkAlgorithm
from vtkmodules.vtkIOGeometry import vtkSTLReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

import dig
from dig import vtkDIGExtract, vtkGeodesicBFS, vtkGracefulRepair, vtkNaiveVoxelize, vtkVoxelTopology

DATA = sys.argv[1]


def check(condition, message):
    if not condition:
        print("FAIL:", message)
        sys.exit(1)
    print("ok:", message)


def reader_for(name):
    reader = vtkSTLReader() if name.endswith(".stl") else vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(DATA, name))
    return reader


print("dig package:", dig.__file__)
check(issubclass(vtkNaiveVoxelize, vtkAlgorithm), "vtkNaiveVoxelize is a vtkAlgorithm in Python")
voxelize = vtkNaiveVoxelize()
voxelize.SetResolution(0)
check(voxelize.GetResolution() == 1, "SetResolution clamps to the C++ range (0 -> 1)")

for name, genus in (("mug.vtp", 1), ("icosahedron.vtp", 0), ("torus.stl", 1)):
    for output_type, data_type in ((vtkNaiveVoxelize.IMAGE, vtkImageData),
                                   (vtkNaiveVoxelize.VOXEL_LIST, vtkPolyData)):
        case = "%s, %s" % (name, data_type.__name__)
        reader = reader_for(name)
        voxelize = vtkNaiveVoxelize()
        voxelize.SetInputConnection(reader.GetOutputPort())
        voxelize.SetResolution(96)
        voxelize.SetOutputType(output_type)
        repair = vtkGracefulRepair()
        repair.SetInputConnection(voxelize.GetOutputPort())
        repair.SetSourceConnection(reader.GetOutputPort())
        bfs = vtkGeodesicBFS()
        bfs.SetInputConnection(repair.GetOutputPort())
        extract = vtkDIGExtract()
        extract.SetInputConnection(bfs.GetOutputPort())
        extract.SetTau(2)
        extract.Update()
        voxels = bfs.GetOutput()
        check(isinstance(voxels, data_type) and voxels.GetNumberOfPoints() > 0,
              "%s: GeodesicBFS gives a %s" % (case, data_type.__name__))
        distances = (voxels.GetCellData() if data_type is vtkImageData
                     else voxels.GetPointData()).GetArray("GeodesicDistance")
        check(distances is not None and distances.GetRange()[1] > 0,
              "%s: GeodesicDistance reaches %s" % (case, distances and distances.GetRange()[1]))

        table = extract.GetTopology()

        def value(column):
            return table.GetColumnByName(column).GetValue(0)
        print("%s: Genus %d PaperHandles %d DIGs %d levels %d | voxel B0 %d B1 %d B2 %d chi %d"
              % (case, value("Genus"), value("PaperHandles"), value("NumberOfDIGs"),
                 value("NumberOfLevels"), value("B0"), value("B1"), value("B2"),
                 value("EulerCharacteristic")))
        check(value("Genus") == genus and extract.GetGenus() == genus,
              "%s: genus %d read from the DIGs (table and GetGenus)" % (case, genus))
        check(value("Agrees") == 1, "%s: agrees with the voxel set's Betti numbers" % case)
        check(extract.GetDIGs().GetNumberOfLines() > 0, "%s: DIG polylines on port 0" % case)

        topology = vtkVoxelTopology()
        topology.SetInputConnection(repair.GetOutputPort())
        topology.Update()
        betti = topology.GetOutput()
        b = [betti.GetColumnByName(c).GetValue(0) for c in ("B0", "B1", "B2")]
        check(b == [1, 2 * genus, 1] and
              betti.GetColumnByName("EulerCharacteristic").GetValue(0) == 2 - 2 * genus,
              "%s: VoxelTopology B0 B1 B2 = %s, chi = 2 - 2g" % (case, b))
