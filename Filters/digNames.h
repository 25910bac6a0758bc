// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digNames.h
 * @brief The names of the arrays, field values and table columns the suite reads and writes.
 */
#ifndef digNames_h
#define digNames_h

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

/// Field value (string) of an output left empty because its filter failed (an error, an
/// abort, no memory): the failing stage. The suite's filters pass it on without a message of
/// their own, so a chain stops at the first error and that error is reported once.
constexpr const char* FailedStage = "DIGFailedStage";

/// Columns of a topology table (dig::AppendTopologyRow), from dig::VoxelTopologyResult.
constexpr const char* NumberOfVoxels = "NumberOfVoxels";
constexpr const char* EulerCharacteristic = "EulerCharacteristic";
constexpr const char* B0 = "B0";
constexpr const char* B1 = "B1";
constexpr const char* B2 = "B2";
constexpr const char* Genus = "Genus";
constexpr const char* IsSeparating = "IsSeparating";
constexpr const char* ComplementComponents = "ComplementComponents";
/// The column that says why a value is what it is is named after it: Genus, GenusNote.
constexpr const char* NoteSuffix = "Note";
}

} // namespace dig

#endif
