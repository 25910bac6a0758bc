// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digVoxelDataIO.h
 * @brief The suite's voxel sets as VTK data: lattice images and voxel lists, their per-voxel
 * arrays, and the field values they carry.
 *
 * Image layout (Documentation/Design.md sections 2 and 5): the cells of a vtkImageData are the
 * voxels. Cell (i, j, k) of the structured extent is lattice voxel (i, j, k): origin = -1/(2 xi) on
 * every axis, spacing 1/xi, so the cell's centre is the world point (i, j, k) / xi and the lattice
 * is anchored at the world origin whatever the mesh.
 */
#ifndef digVoxelDataIO_h
#define digVoxelDataIO_h

#include "DIGFiltersModule.h"
#include "digMemory.h"
#include "digMeshTopology.h"
#include "digVoxelSet.h"

#include <vtkType.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

class vtkDataObject;
class vtkDataSet;
class vtkDataSetAttributes;
class vtkImageData;
class vtkIntArray;

namespace dig
{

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
DIGFILTERS_EXPORT std::array<int, 6> PointExtentOfCells(
  const std::array<std::int64_t, 6>& cellBounds);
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

/// The tuple (image cell or list point) that each voxel of a set was read from, in the set's
/// order (ReadVoxelSet): where the stage after writes or reads its per-voxel values.
using VoxelTuples = std::vector<std::int64_t, BufferAllocator<std::int64_t>>;

/// Writes `values` (one per voxel, at `tuples`) into `array`, sized for `output` (`fill` on the
/// tuples that are no voxel: the empty cells of an image, the empty or repeated points of a
/// list).
DIGFILTERS_EXPORT void ScatterVoxelValues(const VoxelTuples& tuples,
  const std::vector<std::int32_t>& values, std::int32_t fill, vtkDataSet* output,
  vtkIntArray* array);
/// The same for voxels known by their keys, located in `output` first.
DIGFILTERS_EXPORT void ScatterVoxelValues(const std::vector<VoxelKey>& keys,
  const std::vector<std::int32_t>& values, std::int32_t fill, vtkDataSet* output,
  vtkIntArray* array);

/// The values of the int32 voxel array `name` at `tuples`; false when there is no such array.
DIGFILTERS_EXPORT bool GatherVoxelValues(
  vtkDataSet* data, const char* name, const VoxelTuples& tuples, std::vector<std::int32_t>& values);
/// The same at the voxels of `keys` (-1 where `data` has no such voxel).
DIGFILTERS_EXPORT bool GatherVoxelValues(vtkDataSet* data, const char* name,
  const std::vector<VoxelKey>& keys, std::vector<std::int32_t>& values);

/// Reads the voxels (non-zero VoxelLabel) of an image or a voxel list of the suite. On failure
/// returns false with the reason in `error`. `xi` receives the ScaleFactor field value;
/// `tuples`, when given, the tuple each voxel was read from.
DIGFILTERS_EXPORT bool ReadVoxelSet(vtkDataSet* data, VoxelSet& voxels, double& xi,
  std::string& error, VoxelTuples* tuples = nullptr);

/// Writes the mesh's topology as the field values of names::MeshEulerCharacteristic ..
/// MeshTopologyNote.
DIGFILTERS_EXPORT void SetMeshTopologyFields(vtkDataObject* data, const MeshTopologyResult& mesh);
/// Reads them back (Vertices, Edges, Faces are not stored); false when `data` has none.
DIGFILTERS_EXPORT bool GetMeshTopologyFields(vtkDataObject* data, MeshTopologyResult& mesh);

/// One-tuple field-data values.
DIGFILTERS_EXPORT void SetFieldValue(vtkDataObject* data, const char* name, double value);
DIGFILTERS_EXPORT void SetFieldCount(vtkDataObject* data, const char* name, vtkIdType value);
/// A one-value string field array.
DIGFILTERS_EXPORT void SetFieldString(
  vtkDataObject* data, const char* name, const std::string& value);
/// The value of a one-value string field array, or `fallback` when absent.
DIGFILTERS_EXPORT std::string GetFieldString(
  vtkDataObject* data, const char* name, const std::string& fallback = std::string());
/// The value of a one-tuple numeric field array, or `fallback` when absent.
DIGFILTERS_EXPORT double GetFieldValue(vtkDataObject* data, const char* name, double fallback);
/// The value of a one-tuple integer field array written by SetFieldCount; false when absent.
DIGFILTERS_EXPORT bool GetFieldCount(vtkDataObject* data, const char* name, vtkIdType& value);

} // namespace dig

#endif
