"""The DIG filters for VTK's Python: vtkNaiveVoxelize, vtkGracefulRepair, vtkVoxelTopology,
vtkGeodesicBFS, vtkDIGExtract and vtkObjectSurface, used like any vtkmodules class.

    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    from dig import vtkNaiveVoxelize
"""
from .DIGFilters import *  # noqa: F401,F403
