"""pvpython: the GUI hints of Plugin/DIGFilters.xml are in the loaded proxy definitions.

- GeodesicBFS: SeedPoint is in a property group drawn by the "InteractiveHandle" panel widget
  (a point widget in the render view), with the Input for its placement;
- DIGExtract: Tau is a single int with an IntRangeDomain that has both a minimum and a maximum,
  which is what makes ParaView 5.11's pqIntVectorPropertyWidget draw a slider (no hint exists
  or is needed for that); the same holds for NaiveVoxelize's Resolution and Padding;
- DIGExtract: the Topology port (2) prefers a spreadsheet view (View hint with port="2"),
  the DIGs and the level graph stay in the view at hand.
"""
import dig_test_support as support
from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403

support.load()
mesh = OpenDataFile(support.data("icosahedron.vtp"))
naive = NaiveVoxelize(Input=mesh, Resolution=32)
bfs = GeodesicBFS(Input=naive)
digs = DIGExtract(Input=bfs)


def group_widgets(proxy):
    smproxy = proxy.SMProxy
    groups = {}
    for g in range(smproxy.GetNumberOfPropertyGroups()):
        group = smproxy.GetPropertyGroup(g)
        functions = {}
        for p in range(group.GetNumberOfProperties()):
            prop = group.GetProperty(p)
            functions[group.GetFunction(prop)] = smproxy.GetPropertyName(prop)
        groups[group.GetXMLLabel()] = (group.GetPanelWidget(), functions)
    return groups


groups = group_widgets(bfs)
print("GeodesicBFS property groups:", groups)
seed_group = [g for g in groups.values() if g[1].get("WorldPosition") == "SeedPoint"]
support.check(len(seed_group) == 1 and seed_group[0][0] == "InteractiveHandle",
              "GeodesicBFS SeedPoint has the InteractiveHandle point widget")
support.check(seed_group[0][1].get("Input") == "Input", "the point widget is placed from Input")
hints = bfs.SMProxy.GetPropertyGroup(0).GetHints()
support.check(hints is not None and hints.FindNestedElementByName("PropertyWidgetDecorator")
              is not None, "the point widget shows in Point mode only (visibility decorator)")


def slider(proxy, name):
    prop = proxy.SMProxy.GetProperty(name)
    it = prop.NewDomainIterator()
    it.Begin()
    domain = None
    while not it.IsAtEnd():
        domain = it.GetDomain()  # pqIntVectorPropertyWidget uses the last domain
        it.Next()
    return (prop.GetNumberOfElements() == 1 and not prop.GetRepeatable()
            and domain is not None and domain.GetClassName() == "vtkSMIntRangeDomain"
            and domain.GetMinimumExists(0) and domain.GetMaximumExists(0))


for proxy, name in ((digs, "Tau"), (naive, "Resolution"), (naive, "Padding")):
    support.check(slider(proxy, name), "%s gets a slider (int, range with min and max)" % name)

controller = servermanager.vtkSMParaViewPipelineControllerWithRendering()
views = [controller.GetPreferredViewType(digs.SMProxy, port) for port in range(3)]
print("DIGExtract preferred views by port:", views)
support.check(views[2] == "SpreadSheetView", "the Topology port opens in a spreadsheet")
support.check(views[0] is None and views[1] is None, "DIGs and level graph: the current view")

# Voxel outputs open as Surface: with their empty cells blanked (vtkGhostType HIDDENCELL), the
# render view draws the voxels as cubes at once, no Threshold needed.
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
view = GetActiveViewOrCreate("RenderView")
for proxy in (naive, bfs):
    display = Show(proxy, view)
    support.check(display.Representation == "Surface",
                  "%s opens as Surface (%s)" % (proxy.GetXMLLabel(), display.Representation))
image = support.fetch(naive)
labels = vtk_to_numpy(image.GetCellData().GetArray("VoxelLabel"))
ghosts = vtk_to_numpy(image.GetCellData().GetArray("vtkGhostType"))
support.check(((ghosts == 32) == (labels == 0)).all() and ((ghosts == 0) == (labels != 0)).all(),
              "empty cells, and only they, are blanked (HIDDENCELL)")
