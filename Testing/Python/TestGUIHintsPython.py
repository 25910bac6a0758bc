"""pvpython: the GUI hints of Plugin/DIGFilters.xml are in the loaded proxy definitions.

- GeodesicBFS: SeedPoint is in a property group drawn by the "InteractiveHandle" panel widget
  (a point widget in the render view), with the Input for its placement;
- DIGExtract: Tau is a single int with an IntRangeDomain that has both a minimum and a maximum,
  which is what makes ParaView 5.11's pqIntVectorPropertyWidget draw a slider (no hint exists
  or is needed for that); the same holds for NaiveVoxelize's Resolution and Padding;
- DIGExtract: the Topology port (2) prefers a spreadsheet view (View hint with port="2"),
  the DIGs and the level graph stay in the view at hand;
- DIGExtract: Genus, PaperHandles, NumberOfLevels are information-only properties that the
  Properties panel shows (panel_visibility given: 5.11 hides information-only properties by
  default) and that follow the Topology table once the pipeline has run;
- default colouring on Show (the controller paraview.simple and the GUI's Apply share): voxel
  images by VoxelLabel with a categorical naive / jump Steiner / topology Steiner colour map,
  DIGs and level graph by
  Level.
"""
import dig_test_support as support
from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403

support.load()
mesh = OpenDataFile(support.data("icosahedron.vtp"))
naive = NaiveVoxelize(Input=mesh, Resolution=32)
# Repaired: DIGExtract reads a genus only where the voxels are a closed shell (naive voxels
# alone leak, and their genus is unknown, -1).
bfs = GeodesicBFS(Input=GracefulRepair(Input=naive, Source=mesh))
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

# Key numbers in the Properties panel: information-only, visible, equal to the table's row.
for name in ("Genus", "PaperHandles", "NumberOfLevels"):
    prop = digs.SMProxy.GetProperty(name)
    support.check(prop is not None and prop.GetInformationOnly()
                  and prop.GetPanelVisibility() == "default",
                  "DIGExtract %s is an information-only property the panel shows" % name)
support.check(digs.SMProxy.GetProperty("NumberOfDIGs").GetPanelVisibility() == "advanced",
              "NumberOfDIGs is shown under advanced")
support.check(digs.Genus == -1, "Genus reads -1 before the filter has run (%s)" % digs.Genus)
digs.UpdatePipeline()
digs.UpdatePipelineInformation()  # what the panel's Apply does after showing the outputs
table = servermanager.Fetch(digs, idx=2)
for name in ("Genus", "PaperHandles", "NumberOfLevels", "NumberOfDIGs"):
    expected = support.table_value(table, name)
    value = digs.GetPropertyValue(name)
    support.check(value == expected, "%s information %s == the Topology table's %s"
                  % (name, value, expected))
support.check(digs.Genus >= 0, "Genus is set once the filter has run (%s)" % digs.Genus)
digs.Tau = 3
digs.UpdatePipeline()
digs.UpdatePipelineInformation()
levels = support.table_value(servermanager.Fetch(digs, idx=2), "NumberOfLevels")
support.check(digs.NumberOfLevels == levels,
              "NumberOfLevels follows a new Tau (%s levels)" % digs.NumberOfLevels)

# Default colouring, on a view of its own so that no upstream display is inherited from.
colour_view = CreateRenderView()
repaired = GracefulRepair(Input=naive, Source=mesh)
expected_colours = [(naive, 0, "VoxelLabel"), (repaired, 0, "VoxelLabel"), (digs, 0, "Level"),
                    (digs, 1, "Level")]
for proxy, port, array in expected_colours:
    for other in GetSources().values():  # no inherited colouring: one display at a time
        for p in range(other.GetNumberOfOutputPorts()):
            Hide(OutputPort(other, p), colour_view)
    display = Show(OutputPort(proxy, port), colour_view)
    support.check(display.ColorArrayName[1] == array,
                  "%s port %d is coloured by %s on Show (%s)"
                  % (proxy.GetXMLLabel(), port, array, display.ColorArrayName))
lut = GetColorTransferFunction("VoxelLabel")
support.check(lut.InterpretValuesAsCategories == 1
              and list(lut.Annotations) == ["1", "naive", "2", "Steiner (jump)", "3", "Steiner (topology)"]
              and len(lut.IndexedColors) == 9,
              "VoxelLabel's colour map is categorical: naive, jump and topology Steiner (%s)"
              % list(lut.Annotations))
