// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digImageBridge.h
 * @brief The one place where the DIG algorithms' plain data meets VTK data objects.
 *
 * Image layout (DESIGN.md section 5): the cells of a vtkImageData are the voxels. Cell (i, j, k)
 * of the structured extent is lattice voxel (i, j, k): origin = -1/(2 xi) on every axis, spacing
 * 1/xi, so the cell's centre is the world point (i, j, k) / xi and the lattice is anchored at the
 * world origin whatever the mesh.
 */
#ifndef digImageBridge_h
#define digImageBridge_h

#include "digMeshTopology.h"
#include "digTriangleSoup.h"
#include "digVoxelTopology.h"
#include "digVoxelSet.h"

#include <vtkType.h>

#include <array>
#include <functional>
#include <string>

class vtkAlgorithm;
class vtkCellArray;
class vtkDataObject;
class vtkDataSet;
class vtkDataSetAttributes;
class vtkImageData;
class vtkInformation;
class vtkInformationVector;
class vtkIntArray;
class vtkPoints;
class vtkPolyData;
class vtkTable;

namespace dig
{

/// Names of the arrays the suite reads and writes.
namespace names
{
constexpr const char* VoxelLabel = "VoxelLabel";
constexpr const char* TriangleId = "TriangleId";
constexpr const char* FunctionalAxis = "FunctionalAxis";
constexpr const char* GeodesicDistance = "GeodesicDistance";
constexpr const char* ScaleFactor = "ScaleFactor";
/// Field value of a voxel set: the Fingerprint of the triangle soup it was voxelized from.
constexpr const char* MeshFingerprint = "MeshFingerprint";
/// Field values of a voxel set: the topology of the mesh it was voxelized from
/// (dig::MeshTopology); MeshGenus is -1 where the mesh has none, MeshTopologyNote says why.
constexpr const char* MeshEulerCharacteristic = "MeshEulerCharacteristic";
constexpr const char* MeshComponents = "MeshComponents";
constexpr const char* MeshIsClosed = "MeshIsClosed";
constexpr const char* MeshIsManifold = "MeshIsManifold";
constexpr const char* MeshGenus = "MeshGenus";
constexpr const char* MeshTopologyNote = "MeshTopologyNote";
/// Field values of a repaired voxel set: 1 when it has the mesh's topology, 0 when not, -1
/// when the mesh has none to compare with (dig::TopologyComparison), and why.
constexpr const char* TopologyPreserved = "TopologyPreserved";
constexpr const char* TopologyPreservedNote = "TopologyPreservedNote";
}

/// Bytes of cell arrays per cell of a voxel image (VoxelLabel, TriangleId, FunctionalAxis and
/// the vtkGhostType array that blanks the empty cells).
constexpr double VoxelImageBytesPerCell = 1.0 + 4.0 + 1.0 + 1.0;

/// Bytes per voxel of a voxel list: float point, vertex cell (32-bit offset and id), the three
/// arrays.
constexpr double VoxelListBytesPerVoxel = 12.0 + 8.0 + 6.0;

/// Peak memory of the whole chain (NaiveVoxelize, GracefulRepair, GeodesicBFS, DIGExtract)
/// per voxel, and per grid cell of a voxel image on top, for NaiveVoxelize's MemoryLimit.
/// Measured (peak resident set of dig on Data/mug.vtp at Resolution 256, 512, 1024, less the
/// fixed part): 181-185 bytes per voxel with a voxel list, 16.8 bytes more per image cell (the
/// cell arrays of NaiveVoxelize, GracefulRepair and GeodesicBFS's outputs); rounded up.
constexpr double ChainBytesPerVoxel = 200.0;
constexpr double ChainBytesPerImageCell = 18.0;

/// A voxel list holds fewer voxels than this (its vertex cells use 32-bit ids).
constexpr double MaximumVoxelListSize = 2147483647.0;

/// What BuildTriangleSoup found besides triangles.
struct SoupReport
{
  vtkIdType Polygons = 0;
  vtkIdType Strips = 0;
  vtkIdType Lines = 0;
  vtkIdType Vertices = 0;
  vtkIdType NonFinitePoints = 0;
  /// Not empty when a polygon or strip names a point the mesh does not have (or its cell array
  /// is inconsistent): the cell and the id. The soup is then left without triangles.
  std::string BadCell;
};

/// Bounds {xmin, xmax, ymin, ymax, zmin, zmax} of the finite points (as vtkPoints::GetBounds,
/// every point, used by a cell or not, in one pass without a virtual call per coordinate);
/// returns the number of points with a NaN or infinite coordinate, left out. Without finite
/// points the bounds are empty (min +inf, max -inf).
DIGFILTERS_EXPORT vtkIdType ComputePointBounds(vtkPoints* points, double bounds[6]);

/// Empty when `cells` (null counts as none) is consistent and names points 0 .. numberOfPoints
/// - 1 only; otherwise the reason, naming the first bad cell as VTK numbers it (`firstCellId`
/// plus its place) and, when `kind` is given, its place among its kind ("cell 7 (polygon 3)
/// names point 12, but the mesh has 8 points (ids 0 .. 7)").
DIGFILTERS_EXPORT std::string CheckCellPointIds(
  vtkCellArray* cells, vtkIdType numberOfPoints, vtkIdType firstCellId, const char* kind);

/// Triangulates the polygons (ear clipping beyond triangles) and strips of `mesh` and scales
/// its points by `xi`. Triangle ids follow the order polygons then strips. Every point id is
/// checked first (report.BadCell).
DIGFILTERS_EXPORT void BuildTriangleSoup(
  vtkPolyData* mesh, double xi, TriangleSoup& soup, SoupReport& report);

/// Lattice cell bounds {xmin, xmax, ymin, ymax, zmin, zmax} of any voxel a triangle of the
/// mesh can produce, naive or Steiner, plus `padding`: every such voxel rounds a point of a
/// triangle to the lattice, so the rounded scaled bounds hold them all.
DIGFILTERS_EXPORT std::array<std::int64_t, 6> LatticeBoundsOfMesh(
  const double worldBounds[6], double xi, int padding);

/// Sets extent, origin and spacing of `image` so that its cells are exactly the lattice voxels
/// `cellBounds` (inclusive).
DIGFILTERS_EXPORT void SetUpLatticeImage(
  vtkImageData* image, const std::array<std::int64_t, 6>& cellBounds, double xi);
/// The point extent of SetUpLatticeImage, for pipeline information.
DIGFILTERS_EXPORT std::array<int, 6> PointExtentOfCells(const std::array<std::int64_t, 6>& cellBounds);
DIGFILTERS_EXPORT double NumberOfCells(const std::array<std::int64_t, 6>& cellBounds);

/**
 * Voxel sets travel in one of two representations, and every filter of the suite reads both:
 * - a dense vtkImageData whose cells are the voxels (SetUpLatticeImage), arrays on the cells;
 * - a sparse voxel list, a vtkPolyData with one point (and one vertex cell) per voxel at its
 *   centre, in key order, arrays on the points: memory and time proportional to the voxels,
 *   for grids a dense image cannot hold (a 1024^3 image needs 6 GiB of cell arrays).
 * Both carry the ScaleFactor field value.
 */
/// The attributes that hold the per-voxel arrays of `data` (cell data of an image, point data
/// of a voxel list); null for any other data set.
DIGFILTERS_EXPORT vtkDataSetAttributes* VoxelAttributes(vtkDataSet* data);
DIGFILTERS_EXPORT bool IsVoxelList(vtkDataObject* data);

/// Writes VoxelLabel, TriangleId and FunctionalAxis of `voxels` into `output`: the cells of an
/// image already set up (every voxel in its extent; the empty cells are blanked with VTK's
/// vtkGhostType HIDDENCELL flag, so that renderers draw only the voxels), or the points of a
/// voxel list, which is built here (with `xi`).
DIGFILTERS_EXPORT void WriteVoxelArrays(const VoxelSet& voxels, vtkDataSet* output, double xi);

/// Writes `values` (one per key) of the voxels into `array`, sized for `output` (`fill` on the
/// empty cells of an image).
DIGFILTERS_EXPORT void ScatterVoxelValues(const std::vector<VoxelKey>& keys,
  const std::vector<std::int32_t>& values, std::int32_t fill, vtkDataSet* output, vtkIntArray* array);

/// The values of the int32 voxel array `name` at `keys`; false when there is no such array.
DIGFILTERS_EXPORT bool GatherVoxelValues(vtkDataSet* data, const char* name,
  const std::vector<VoxelKey>& keys, std::vector<std::int32_t>& values);

/// Reads the voxels (non-zero VoxelLabel) of an image or a voxel list of the suite. On failure
/// returns false with the reason in `error`. `xi` receives the ScaleFactor field value.
DIGFILTERS_EXPORT bool ReadVoxelSet(
  vtkDataSet* data, VoxelSet& voxels, double& xi, std::string& error);

/// Makes the output data object of `outputInformation` a vtkPolyData (voxel list) or a
/// vtkImageData, for RequestDataObject.
DIGFILTERS_EXPORT void EnsureVoxelOutput(vtkInformation* outputInformation, bool voxelList);

/// Asks the upstream for all of its data on this input (whole extent, piece 0 of 1): the
/// algorithms of the suite need the whole surface.
DIGFILTERS_EXPORT void RequestWholeInput(vtkInformation* inputInformation);

/// Sets the topology columns (NumberOfVoxels, EulerCharacteristic, B0, B1, B2, Genus,
/// GenusNote, IsSeparating, ComplementComponents) of the first row of `table`, adding the row
/// and the columns when missing. `genusName` renames Genus (and GenusNote) where the table has
/// a Genus of its own.
DIGFILTERS_EXPORT void AppendTopologyRow(
  vtkTable* table, const VoxelTopologyResult& result, const std::string& genusName = "Genus");

/// Adds the mesh's topology (MeshEulerCharacteristic, MeshComponents, MeshIsClosed,
/// MeshIsManifold, MeshGenus, MeshTopologyNote) and the comparison with `voxels`
/// (TopologyPreserved 1 / 0 / -1 and TopologyPreservedNote, the reason) to the first row of
/// `table`.
DIGFILTERS_EXPORT void AppendMeshTopologyColumns(
  vtkTable* table, const MeshTopologyResult& mesh, const VoxelTopologyResult& voxels);

/// Progress and abort of a VTK filter for the algorithms: the algorithm's progress p becomes
/// the filter's begin + (end - begin) p; abort is vtkAlgorithm::CheckAbort, which also tells the
/// executive that the output is incomplete, so that the next Update executes again.
DIGFILTERS_EXPORT ProgressHooks FilterProgress(vtkAlgorithm* filter, double begin, double end);

/// Field value (string) of an output left empty because its filter failed (an error, an
/// abort, no memory): the failing stage. The suite's filters pass it on without a message of
/// their own, so a chain stops at the first error and that error is reported once.
namespace names
{
constexpr const char* FailedStage = "DIGFailedStage";
}
/// The stage that failed upstream of `data` (empty when `data` is not marked).
DIGFILTERS_EXPORT std::string FailedStageOf(vtkDataObject* data);

/**
 * Every filter of the suite runs its pipeline requests through this (from ProcessRequest;
 * `process` is the superclass's ProcessRequest), so that bad input never ends the process:
 * - REQUEST_DATA with an input marked names::FailedStage: the outputs stay empty and marked,
 *   without any message (the failing stage has said why);
 * - a std::bad_alloc (or another std::exception) thrown by any request: an error that names
 *   `stage`, the outputs emptied, and the process lives;
 * - REQUEST_DATA that leaves every output empty (an error, an abort) marks them failed.
 */
DIGFILTERS_EXPORT vtkTypeBool GuardedProcessRequest(vtkAlgorithm* filter, const char* stage,
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector,
  const std::function<vtkTypeBool()>& process);

/// Writes the mesh's topology as the field values of names::MeshEulerCharacteristic .. 
/// MeshTopologyNote.
DIGFILTERS_EXPORT void SetMeshTopologyFields(vtkDataObject* data, const MeshTopologyResult& mesh);
/// Reads them back (Vertices, Edges, Faces are not stored); false when `data` has none.
DIGFILTERS_EXPORT bool GetMeshTopologyFields(vtkDataObject* data, MeshTopologyResult& mesh);

/// One-tuple field-data values.
DIGFILTERS_EXPORT void SetFieldValue(vtkDataObject* data, const char* name, double value);
DIGFILTERS_EXPORT void SetFieldCount(vtkDataObject* data, const char* name, vtkIdType value);
/// A one-value string field array.
DIGFILTERS_EXPORT void SetFieldString(vtkDataObject* data, const char* name, const std::string& value);
/// The value of a one-value string field array, or `fallback` when absent.
DIGFILTERS_EXPORT std::string GetFieldString(
  vtkDataObject* data, const char* name, const std::string& fallback = std::string());
/// The value of a one-tuple numeric field array, or `fallback` when absent.
DIGFILTERS_EXPORT double GetFieldValue(vtkDataObject* data, const char* name, double fallback);
/// The value of a one-tuple integer field array written by SetFieldCount; false when absent.
DIGFILTERS_EXPORT bool GetFieldCount(vtkDataObject* data, const char* name, vtkIdType& value);

} // namespace dig

#endif
