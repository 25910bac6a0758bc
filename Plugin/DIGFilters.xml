<ServerManagerConfiguration>
  <ProxyGroup name="filters">

    <SourceProxy name="NaiveVoxelize" class="vtkNaiveVoxelize" label="NaiveVoxelize">
      <Documentation
        long_help="Naive voxelization N(S, xi) of a triangle mesh: one voxel per lattice column of each triangle's functional plane."
        short_help="Naive voxelization of a triangle mesh.">
        Digitizes every triangle in the naive model on its functional plane (the coordinate
        plane orthogonal to the largest normal component, ties to the lowest axis): for each
        lattice column inside the closed projection of the triangle, the voxel at
        floor(w + 1/2), w the height of the triangle's plane (half-way heights round up). The
        output is an image whose cells are the voxels, centred on the lattice points (i, j, k)/xi
        of the world, with cell arrays VoxelLabel (1 on the naive set, 0 elsewhere), TriangleId
        (lowest triangle id of the voxel, -1 elsewhere) and FunctionalAxis (0, 1, 2; -1
        elsewhere). Polygons are triangulated, strips split, lines and vertices ignored,
        zero-area triangles skipped and counted (field data NumberOfDegenerateTriangles).
        Shown as cubes coloured by VoxelLabel, as categories (naive, Steiner).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <DIGInputDomain name="mesh" kind="mesh" />
        <Documentation>The surface mesh to voxelize (polygons or triangle strips).</Documentation>
      </InputProperty>
      <IntVectorProperty name="OutputType" command="SetOutputType" number_of_elements="1"
        default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Image" />
          <Entry value="1" text="Voxel list" />
        </EnumerationDomain>
        <Documentation>
          Image: a vtkImageData whose cells are the voxels. Voxel list: a vtkPolyData with one
          point per voxel at its centre, whose size follows the voxels, not the grid (for large
          resolutions; every DIG filter reads both, and keeps the representation).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SizingMode" command="SetSizingMode" number_of_elements="1"
        default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Resolution" />
          <Entry value="1" text="ScaleFactor" />
          <Entry value="2" text="Automatic" />
        </EnumerationDomain>
        <Documentation>
          Resolution: the scale factor xi is chosen so that the longest side of the bounding box
          spans Resolution voxels. ScaleFactor: xi is given (voxels per world unit). Automatic:
          the smallest Resolution, from 16 up to MaximumResolution, at which the repaired voxel
          set keeps the mesh's topology (doubling, then bisection, then a check of the
          resolutions above the answer up to twice it; voxel lists only). It needs a closed,
          manifold mesh. Field data: ChosenResolution, ResolutionTrail (per trial: Resolution,
          TopologyPreserved, B0, B1, B2, EulerCharacteristic, NumberOfVoxels),
          NarrowestFeature and SufficientResolution (a bound computed from the mesh alone).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumResolution" command="SetMaximumResolution"
        number_of_elements="1" default_values="1024">
        <IntRangeDomain name="range" min="16" max="65536" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="SizingMode" value="2" />
        </Hints>
        <Documentation>The largest Resolution the Automatic search tries.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Resolution" command="SetResolution" number_of_elements="1"
        default_values="128">
        <IntRangeDomain name="range" min="1" max="65536" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="SizingMode" value="0" />
        </Hints>
        <Documentation>Voxels along the longest bounding-box side (Resolution mode).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ScaleFactor" command="SetScaleFactor" number_of_elements="1"
        default_values="1.0">
        <DoubleRangeDomain name="range" min="1e-12" max="1e12" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="SizingMode" value="1" />
        </Hints>
        <Documentation>The scale factor xi: voxels per world unit (ScaleFactor mode), 1e-12 .. 1e12; a value outside is refused.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Padding" command="SetPadding" number_of_elements="1"
        default_values="2">
        <IntRangeDomain name="range" min="0" max="64" />
        <Documentation>Empty voxels around the surface on every side of the grid.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MemoryLimit" command="SetMemoryLimit" number_of_elements="1"
        default_values="4096" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="1e9" />
        <Documentation>
          Largest memory, in MiB, the chain from this voxel set may need: a mesh whose voxels (estimated
          from its triangles' areas before any is made) would need more in NaiveVoxelize, GracefulRepair,
          GeodesicBFS and DIGExtract together, or whose image grid would need more for its cell arrays
          (7 bytes per cell), is refused with the size it would need.
        </Documentation>
      </DoubleVectorProperty>
      <Hints>
        <!-- Empty cells are blanked: Surface shows the voxels as cubes. -->
        <RepresentationType view="RenderView" type="Surface" />
        <!-- Coloured by the active scalars on Show/Apply, which 5.11 drops for 3D images
             (Plugin/vtkDIGPipelineController.h). -->
        <DIGColoring />
        <ShowInMenu category="DIG" show_in_toolbar="1" icon=":/DIG/Icons/NaiveVoxelize.svg" />
      </Hints>
    </SourceProxy>

    <!-- ObjectSurface: the voxel set of the suite from a volume (issue 16). -->
    <SourceProxy name="ObjectSurface" class="vtkObjectSurface" label="ObjectSurface">
      <Documentation
        long_help="The surface voxels of an object in a volume (segmentation, thresholded scan, mask) as a voxel set of the suite, and the topology of the solid beside the surface's."
        short_help="Surface voxels and topology of an object in a volume.">
        The object is the voxels of the input image whose selected point or cell value lies in
        [LowerThreshold, UpperThreshold] (SelectionMode Threshold) or equals LabelValue (Label).
        The output is its surface, the object voxels 6-adjacent to the background, as a voxel set
        that GeodesicBFS, DIGExtract and VoxelTopology read (VoxelLabel 1, TriangleId -1,
        FunctionalAxis from the mask's gradient), on the suite's lattice: voxel (i, j, k) at
        (i, j, k) h, h the spacing, the input translated by less than half a voxel onto it
        (field data LatticeTranslation). Anisotropic volumes are resampled to TargetSpacing (0:
        the smallest spacing), nearest neighbor for labels, trilinear then the threshold for a
        range (the selection itself interpolated when values lie both below and above the
        range, so that blending them never lands inside it); what was done is printed and kept
        (Resampling). The Topology table (port 1)
        gives the surface voxel set's NumberOfVoxels, EulerCharacteristic, B0, B1, B2, Genus,
        GenusNote, IsSeparating and ComplementComponents beside the solid's own SolidVoxels,
        SolidEulerCharacteristic, SolidB0 (components), SolidB1 (tunnels) and SolidB2
        (cavities), both read with 26-adjacency for voxels and 6 for the background, and
        ThinVoxels. IsSeparating is 1, and Genus given (then equal to SolidB1), only when the
        surface voxels are closed shells, one per component and cavity of the solid, with
        chi(surface) = 2 chi(solid); where thin parts or touching parts break that, Genus is -1
        and GenusNote says why.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="any" number_of_components="1" />
        <Documentation>The volume: an image with a one-component point or cell array.</Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputScalars" label="Scalars"
        command="SetInputArrayToProcess" number_of_elements="5" element_types="0 0 0 0 2">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The point or cell array the object is selected from; none (pvpython
          before the input has run): the active point scalars, else the active cell scalars.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="OutputType" command="SetOutputType" number_of_elements="1"
        default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Image" />
          <Entry value="1" text="Voxel list" />
        </EnumerationDomain>
        <Documentation>
          Image: a vtkImageData on the input's (resampled) grid whose cells are the voxels.
          Voxel list: a vtkPolyData with one point per surface voxel, whose size follows the
          surface, not the grid (for large volumes).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SelectionMode" command="SetSelectionMode" number_of_elements="1"
        default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Threshold" />
          <Entry value="1" text="Label" />
        </EnumerationDomain>
        <Documentation>
          Threshold: the voxels with LowerThreshold &lt;= value &lt;= UpperThreshold (NaN is
          background). Label: the voxels whose value equals LabelValue.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="LowerThreshold" command="SetLowerThreshold"
        number_of_elements="1" default_values="0.5">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="SelectionMode" value="0" />
        </Hints>
        <Documentation>The lowest value of the object (Threshold mode).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="UpperThreshold" command="SetUpperThreshold"
        number_of_elements="1" default_values="1.7976931348623157e+308">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="SelectionMode" value="0" />
        </Hints>
        <Documentation>The highest value of the object (Threshold mode).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LabelValue" command="SetLabelValue" number_of_elements="1"
        default_values="1">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="SelectionMode" value="1" />
        </Hints>
        <Documentation>The label of the object (Label mode).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TargetSpacing" command="SetTargetSpacing"
        number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          The voxel size of the output, in world units; 0 for the smallest spacing of the input.
          Axes of another spacing are resampled.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MemoryLimit" command="SetMemoryLimit" number_of_elements="1"
        default_values="4096" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="1e9" />
        <Documentation>
          Largest output the filter will allocate, in MiB (7 bytes per grid cell for an image).
          A larger image is refused with the size it would need.
        </Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Surface" index="0" />
      <OutputPort name="Topology" index="1" />
      <Hints>
        <!-- Empty cells are blanked: Surface shows the voxels as cubes. -->
        <RepresentationType view="RenderView" type="Surface" />
        <DIGColoring />
        <ShowInMenu category="DIG" />
        <View type="SpreadSheetView" port="1" />
        <PipelineIcon name="SpreadSheetView" port="1" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="GracefulRepair" class="vtkGracefulRepair" label="GracefulRepair">
      <Documentation
        long_help="Adds Steiner voxels to a naive voxelization so that it has the mesh's topology."
        short_help="Steiner voxels for a naive voxel set.">
        Works on the lattice of a NaiveVoxelize image and the mesh it came from (Source), and
        keeps every naive voxel. RepairJumps adds, for every jump of a naive triangle (diagonal
        columns whose voxels are two apart), the middle voxel on the column nearer the plane
        (VoxelLabel 2, inside the triangle's supercover). CloseTunnels adds the topology voxels
        (VoxelLabel 3) where triangles of different orientation meet: a band of voxels within
        half a voxel of the mesh there, its false cavities and false handles removed, thinned
        again by simple voxels, so that the set has no 6-tunnel, no false cavity and no false
        handle. The result has the mesh's topology when every wall, gap, tube and hole of the
        object and of the space around it spans at least 4 voxels; the filter checks itself
        against the mesh's own topology: TopologyPreserved is 1 (same B0, B1, B2, Euler
        characteristic), 0 (with a warning and the numbers: raise the Resolution), or -1 when
        the mesh is open or not manifold (TopologyPreservedNote says why). Field data:
        NumberOfJumps, NumberOfSteinerVoxels, NumberOfJumpSteinerVoxels,
        NumberOfTopologySteinerVoxels, TopologyPreserved, TopologyPreservedNote and the mesh's
        topology (MeshEulerCharacteristic, MeshComponents, MeshIsClosed, MeshIsManifold,
        MeshGenus). An image and a mesh that do not belong together are refused.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <!-- Either representation: image (cell arrays) or voxel list (point arrays). -->
        <DIGInputDomain name="voxel_set" kind="voxels" />
        <Documentation>The NaiveVoxelize output.</Documentation>
      </InputProperty>
      <InputProperty name="Source" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <DIGInputDomain name="mesh" kind="mesh" />
        <Documentation>The surface mesh the image was voxelized from.</Documentation>
      </InputProperty>
      <IntVectorProperty name="RepairJumps" command="SetRepairJumps" number_of_elements="1"
        default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Add one Steiner voxel per jump inside each naive triangle.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CloseTunnels" command="SetCloseTunnels" number_of_elements="1"
        default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Add the topology voxels, so that the set has no 6-tunnel, false cavity or false
          handle where triangles of different orientation meet (the name is the property's
          first, from when it closed the 6-tunnels only).
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <!-- Empty cells are blanked: Surface shows the voxels as cubes. -->
        <RepresentationType view="RenderView" type="Surface" />
        <!-- Coloured by the active scalars on Show/Apply, which 5.11 drops for 3D images
             (Plugin/vtkDIGPipelineController.h). -->
        <DIGColoring />
        <ShowInMenu category="DIG" show_in_toolbar="1" icon=":/DIG/Icons/GracefulRepair.svg" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="VoxelTopology" class="vtkVoxelTopology" label="VoxelTopology">
      <Documentation
        long_help="Euler characteristic and Betti numbers of a voxel set (union of closed unit cubes)."
        short_help="Euler characteristic and Betti numbers of a voxel image.">
        Reads the voxels of a suite image (VoxelLabel != 0, or only the naive ones) as a union of
        closed unit cubes and reports, in a one-row table: NumberOfVoxels, EulerCharacteristic
        (V - E + F - C), B0 (26-connected components), B1 (B0 + B2 - chi), B2 (bounded
        6-components of the complement), Genus (B1/2 for closed shells, -1 otherwise, with
        GenusNote), IsSeparating (the complement is not 6-connected) and ComplementComponents.
        Beside them, when the voxels came from NaiveVoxelize, the mesh's own topology
        (MeshEulerCharacteristic, MeshComponents, MeshIsClosed, MeshIsManifold, MeshGenus,
        MeshTopologyNote) and TopologyPreserved: 1 when the voxels have the mesh's B0, B1, B2 and
        Euler characteristic, 0 when not, -1 when the mesh is open or not manifold, with
        TopologyPreservedNote saying why. Linear in the number of voxels.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <DIGInputDomain name="voxel_set" kind="voxels" />
        <Documentation>A voxel image of the suite.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Domain" command="SetDomain" number_of_elements="1"
        default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="All voxels" />
          <Entry value="1" text="Naive only" />
        </EnumerationDomain>
        <Documentation>Which voxels make the set: naive and Steiner, or naive only.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="DIG" show_in_toolbar="1" icon=":/DIG/Icons/VoxelTopology.svg" />
        <View type="SpreadSheetView" />
        <PipelineIcon name="SpreadSheetView" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="GeodesicBFS" class="vtkGeodesicBFS" label="GeodesicBFS">
      <Documentation
        long_help="Geodesic distance on the voxel surface: shortest 26-path length from a seed voxel."
        short_help="Geodesic distance on a voxel set by breadth-first search.">
        Breadth-first search inside the voxel set from the seed voxel(s): GeodesicDistance (cell
        array, int32) is the length of the shortest 26-path (or 18-, 6-path) from the nearest
        seed, -1 where empty, outside the Domain or unreached. Seeds: Automatic (the first
        domain voxel in cell order, lowest z then y then x), Point (SeedPoint in world
        coordinates, the nearest domain voxel within SeedTolerance voxels), Voxel (SeedVoxel,
        lattice coordinates), or the points of the optional Seeds input (all of them: the
        distance to the nearest). Field data: SeedVoxels, LargestGeodesicDistance,
        NumberOfReachedVoxels, NumberOfUnreachedVoxels.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <DIGInputDomain name="voxel_set" kind="voxels" />
        <Documentation>A NaiveVoxelize or GracefulRepair output.</Documentation>
      </InputProperty>
      <InputProperty name="Seeds" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet" />
        </DataTypeDomain>
        <Hints>
          <Optional />
        </Hints>
        <Documentation>Optional seed points (world coordinates); overrides SeedMode.</Documentation>
      </InputProperty>
      <IntVectorProperty name="SeedMode" command="SetSeedMode" number_of_elements="1"
        default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Automatic" />
          <Entry value="1" text="Point" />
          <Entry value="2" text="Voxel" />
        </EnumerationDomain>
        <Documentation>
          Automatic: the first domain voxel in cell order. Point: the domain voxel nearest to
          SeedPoint. Voxel: the voxel SeedVoxel.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SeedPoint" command="SetSeedPoint" number_of_elements="3"
        default_values="0 0 0">
        <BoundsDomain name="range" mode="normal" default_mode="mid">
          <RequiredProperties>
            <Property function="Input" name="Input" />
          </RequiredProperties>
        </BoundsDomain>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="SeedMode" value="1" />
        </Hints>
        <Documentation>The seed in world coordinates (Point mode).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SeedVoxel" command="SetSeedVoxel" number_of_elements="3"
        default_values="0 0 0">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="SeedMode" value="2" />
        </Hints>
        <Documentation>The seed voxel, lattice coordinates (i, j, k) (Voxel mode).</Documentation>
      </IntVectorProperty>
      <!-- As for DIGExtract's Tau: the slider's range is practical, narrower than
           vtkGeodesicBFS's clamp (0 .. 1e6), and a larger typed value is used as it is. -->
      <DoubleVectorProperty name="SeedTolerance" command="SetSeedTolerance"
        number_of_elements="1" default_values="2" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>
          Largest distance, in voxels, from a world seed to its voxel; a seed farther from the
          surface is an error. The slider goes to 100; a larger value (up to 1e6) can be typed.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Domain" command="SetDomain" number_of_elements="1"
        default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="All voxels" />
          <Entry value="1" text="Naive only" />
        </EnumerationDomain>
        <Documentation>The voxels paths may use.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Connectivity" command="SetConnectivity" number_of_elements="1"
        default_values="26" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="26" text="26" />
          <Entry value="18" text="18" />
          <Entry value="6" text="6" />
        </EnumerationDomain>
        <Documentation>Neighborhood of one path step (26: the paper's 0-paths).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumDistance" command="SetMaximumDistance"
        number_of_elements="1" default_values="-1" panel_visibility="advanced">
        <IntRangeDomain name="range" min="-1" />
        <Documentation>Stop after this distance; -1 for no cut-off.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SeedEveryComponent" command="SetSeedEveryComponent"
        number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Give every connected piece of the voxel set without a seed its first voxel as a
          seed, so that DIGExtract analyses the whole object (one seed per piece). Off, such
          pieces stay unreached and DIGExtract reports the genus as unknown.
        </Documentation>
      </IntVectorProperty>
      <!-- GUI: SeedPoint as a point widget in the render view (drag it onto the surface),
           shown in Point mode only; placed from the Input's bounds. -->
      <PropertyGroup label="Seed Point" panel_widget="InteractiveHandle">
        <Property function="WorldPosition" name="SeedPoint" />
        <Property function="Input" name="Input" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="SeedMode" value="1" />
        </Hints>
      </PropertyGroup>
      <Hints>
        <!-- Empty cells are blanked: Surface shows the voxels as cubes. -->
        <RepresentationType view="RenderView" type="Surface" />
        <!-- Coloured by the active scalars on Show/Apply, which 5.11 drops for 3D images
             (Plugin/vtkDIGPipelineController.h). -->
        <DIGColoring />
        <ShowInMenu category="DIG" show_in_toolbar="1" icon=":/DIG/Icons/GeodesicBFS.svg" />
      </Hints>
    </SourceProxy>

    <!-- DIGSourceProxy (Plugin/ServerManager/vtkSMDIGSourceProxy.h): the ExecutionResult
         properties below are the current execution's values, or -1 (unknown). -->
    <DIGSourceProxy name="DIGExtract" class="vtkDIGExtract" label="DIGExtract">
      <Documentation
        long_help="Discrete iso-contour geodesics of a geodesic distance field, their level graph and the topology they reveal."
        short_help="Iso-contour geodesics (DIGs), level graph and genus.">
        The voxels at geodesic distance k * Tau (k = FirstLevel .. LastLevel, -1: all), or at
        the ExplicitDistances, split into 26-connected pieces; each piece gives one DIG, a
        subset of it: the shortest closed 26-path that goes around the piece (simple, no chord),
        repaired by the paper's Lemma 2 (a voxel pair replaced by a Steiner voxel), or a path
        across a piece that does not go around. IsClosed: it goes around a loop; IsZeroMinimal:
        its projection on the functional planes has no simple pixel (Lemma 1); SimplePixels
        and SteinerReplacements count per DIG. The level
        graph (port 1) has a node per piece of every level and of every band between levels and
        an edge per connected contact between two pieces. The Topology table (port 2) gives the
        Genus (the level graph's cycle rank plus the pieces' own genus, exact on a closed voxel
        shell from any seed and Tau; -1 with the reason in TopologyNote where it is unknown),
        the paper's handle rule (PaperHandles, and HandlePair on the DIGs it pairs), split and
        merge events after removing branches shorter than EventPersistence (at the
        ArticulationDistances), the voxel set's own Betti numbers, the mesh's topology, and Agrees (1 verified, 0 disagrees, -1 unknown). Port 3
        holds one closed loop of voxels per unit of genus (HandleLoops), port 4 the level-graph
        nodes of the split and merge events (ArticulationPoints). Genus, PaperHandles and
        NumberOfLevels (NumberOfDIGs under advanced) are also shown, read only, in the
        Properties panel, as unknown until the filter has run on its current settings and
        input. The DIGs and the level graph are coloured by Level.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <DIGInputDomain name="voxel_set" kind="voxels" array="GeodesicDistance" />
        <Documentation>A GeodesicBFS output.</Documentation>
      </InputProperty>
      <!-- The slider's range is narrower than vtkDIGExtract's clamp (1 .. 1000000) on purpose:
           a ParaView slider needs a practical range, and a larger Tau typed in the box is used
           as it is (Testing/Cxx/TestPropertyRanges.cxx checks the slider stays within the
           clamp). -->
      <IntVectorProperty name="Tau" command="SetTau" number_of_elements="1" default_values="5">
        <IntRangeDomain name="range" min="1" max="50" />
        <Documentation>
          Spacing of the levels, in voxels of geodesic distance. The slider goes to 50; a larger
          value (up to 1000000) can be typed.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FirstLevel" command="SetFirstLevel" number_of_elements="1"
        default_values="1" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" />
        <Documentation>First k of the levels k * Tau.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LastLevel" command="SetLastLevel" number_of_elements="1"
        default_values="-1" panel_visibility="advanced">
        <IntRangeDomain name="range" min="-1" />
        <Documentation>Last k of the levels; -1 for all levels up to the largest distance.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ExplicitDistances" command="AddExplicitDistance"
        clean_command="RemoveAllExplicitDistances"
        repeat_command="1" number_of_elements_per_command="1" use_index="0"
        number_of_elements="0" panel_visibility="advanced">
        <Documentation>
          Explicit level distances; when any are given they replace the Tau levels.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="EventPersistence" command="SetEventPersistence"
        number_of_elements="1" default_values="-1" panel_visibility="advanced">
        <IntRangeDomain name="range" min="-1" />
        <Documentation>
          A split event counts only when the branch it opens lives at least this many distance
          units (branches that meet again, the handles, always count); -1 for 2 * Tau.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeHandleLoops" command="SetComputeHandleLoops"
        number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Build the HandleLoops output (port 3): one closed loop per unit of genus.</Documentation>
      </IntVectorProperty>
      <!-- The table's key numbers in the Properties panel. Information-only properties are
           hidden unless panel_visibility is given (5.11 vtkSMProperty::ReadXMLAttributes
           defaults them to "never"). ExecutionResult: the DIGSourceProxy pulls them after each
           execution and sets them to -1 (unknown) when DIGExtract or its input changes; the
           "dig_results" group widget (Plugin/pqDIGResultsWidget.h) shows -1 as "unknown"
           with the reason. -->
      <IntVectorProperty name="Genus" command="GetGenus" information_only="1"
        number_of_elements="1" default_values="-1" panel_visibility="default">
        <SimpleIntInformationHelper />
        <Hints>
          <ExecutionResult />
        </Hints>
        <Documentation>
          Read only: the Genus of the Topology table (cycle rank of the level graph) of the
          current execution; -1 (unknown) until DIGExtract has run on the current settings and
          input.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PaperHandles" command="GetPaperHandles" information_only="1"
        number_of_elements="1" default_values="-1" panel_visibility="default">
        <SimpleIntInformationHelper />
        <Hints>
          <ExecutionResult />
        </Hints>
        <Documentation>
          Read only: the PaperHandles of the Topology table (the paper's handle rule); -1
          (unknown) until DIGExtract has run on the current settings and input.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfLevels" command="GetNumberOfLevels"
        information_only="1" number_of_elements="1" default_values="-1"
        panel_visibility="default">
        <SimpleIntInformationHelper />
        <Hints>
          <ExecutionResult />
        </Hints>
        <Documentation>
          Read only: how many level distances were extracted; -1 (unknown) until DIGExtract has
          run on the current settings and input.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfDIGs" command="GetNumberOfDIGs" information_only="1"
        number_of_elements="1" default_values="-1" panel_visibility="advanced">
        <SimpleIntInformationHelper />
        <Hints>
          <ExecutionResult />
        </Hints>
        <Documentation>
          Read only: how many DIG components were found; -1 (unknown) until DIGExtract has run
          on the current settings and input.
        </Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Topology (read only)" panel_widget="dig_results">
        <Property name="Genus" />
        <Property name="PaperHandles" />
        <Property name="NumberOfLevels" />
        <Property name="NumberOfDIGs" />
      </PropertyGroup>
      <OutputPort name="DIGs" index="0" />
      <OutputPort name="LevelGraph" index="1" />
      <OutputPort name="Topology" index="2" />
      <OutputPort name="HandleLoops" index="3" />
      <OutputPort name="ArticulationPoints" index="4" />
      <Hints>
        <ShowInMenu category="DIG" show_in_toolbar="1" icon=":/DIG/Icons/DIGExtract.svg" />
        <!-- The handle loops as thick lines in a colour of their own, the articulation points
             as large points (Plugin/vtkDIGPipelineController.h applies these on Show). -->
        <DIGRepresentation port="3" ColorArrayName="" LineWidth="5" RenderLinesAsTubes="1"
          AmbientColor="0.85 0.1 0.65" DiffuseColor="0.85 0.1 0.65" />
        <DIGRepresentation port="4" ColorArrayName="" PointSize="12" RenderPointsAsSpheres="1"
          AmbientColor="1.0 0.6 0.0" DiffuseColor="1.0 0.6 0.0" />
        <!-- GUI: the Topology table opens in a spreadsheet; DIGs and level graph stay in the
             render view. -->
        <View type="SpreadSheetView" port="2" />
        <PipelineIcon name="SpreadSheetView" port="2" />
      </Hints>
    </DIGSourceProxy>

  </ProxyGroup>
</ServerManagerConfiguration>
