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
/// ObjectSurface's output: the voxels its selection holds (the solid, not only the surface).
constexpr const char* NumberOfObjectVoxels = "NumberOfObjectVoxels";
constexpr const char* EulerCharacteristic = "EulerCharacteristic";
constexpr const char* B0 = "B0";
constexpr const char* B1 = "B1";
constexpr const char* B2 = "B2";
constexpr const char* Genus = "Genus";
constexpr const char* IsSeparating = "IsSeparating";
constexpr const char* ComplementComponents = "ComplementComponents";
/// The column that says why a value is what it is is named after it: Genus, GenusNote.
constexpr const char* NoteSuffix = "Note";

/// GeodesicBFS's outputs.
/// Field values of a GeodesicBFS output: the seeds (lattice coordinates, one tuple per seed, the
/// given ones first), how many were given, the path connectivity, the largest distance reached,
/// and how many domain voxels were reached and not.
constexpr const char* SeedVoxels = "SeedVoxels";
constexpr const char* NumberOfGivenSeeds = "NumberOfGivenSeeds";
constexpr const char* GeodesicConnectivity = "GeodesicConnectivity";
constexpr const char* LargestGeodesicDistance = "LargestGeodesicDistance";
constexpr const char* NumberOfReachedVoxels = "NumberOfReachedVoxels";
constexpr const char* NumberOfUnreachedVoxels = "NumberOfUnreachedVoxels";
/// DIGExtract's outputs.
// DIGs and articulation points (point and cell arrays); level-graph nodes and edges.
constexpr const char* Level = "Level";
constexpr const char* Distance = "Distance";
constexpr const char* ComponentId = "ComponentId";
constexpr const char* IsSimplePixel = "IsSimplePixel";
constexpr const char* IsSteinerReplacement = "IsSteinerReplacement";
constexpr const char* IsClosed = "IsClosed";
constexpr const char* IsZeroMinimal = "IsZeroMinimal";
constexpr const char* SteinerReplacements = "SteinerReplacements";
constexpr const char* SimplePixels = "SimplePixels";
constexpr const char* HandlePair = "HandlePair";
constexpr const char* Size = "Size";
constexpr const char* NodeKind = "NodeKind";
constexpr const char* NodeGenus = "NodeGenus";
constexpr const char* GraphComponent = "GraphComponent";
constexpr const char* Pruned = "Pruned";
constexpr const char* Splits = "Splits";
constexpr const char* Merges = "Merges";
constexpr const char* NodeId = "NodeId";
constexpr const char* ContactEulerCharacteristic = "ContactEulerCharacteristic";
constexpr const char* ContactPoints = "ContactPoints";
// Handle loops.
constexpr const char* HandleId = "HandleId";
constexpr const char* Length = "Length";
constexpr const char* Source = "Source";
// The Topology table.
constexpr const char* LevelGraphCycleRank = "LevelGraphCycleRank";
constexpr const char* PaperHandles = "PaperHandles";
constexpr const char* HandlePairDistances = "HandlePairDistances";
constexpr const char* HandleLoops = "HandleLoops";
constexpr const char* SplitEvents = "SplitEvents";
constexpr const char* MergeEvents = "MergeEvents";
constexpr const char* ArticulationDistances = "ArticulationDistances";
constexpr const char* EventPersistence = "EventPersistence";
constexpr const char* NumberOfLevels = "NumberOfLevels";
constexpr const char* NumberOfDIGs = "NumberOfDIGs";
constexpr const char* GenusBySeed = "GenusBySeed";
constexpr const char* Components = "Components";
constexpr const char* AnalysedComponents = "AnalysedComponents";
constexpr const char* GenusByComponent = "GenusByComponent";
constexpr const char* VoxelGenus = "VoxelGenus";
constexpr const char* WholeSetVoxels = "WholeSetVoxels";
constexpr const char* WholeSetEulerCharacteristic = "WholeSetEulerCharacteristic";
constexpr const char* WholeSetB0 = "WholeSetB0";
constexpr const char* WholeSetB1 = "WholeSetB1";
constexpr const char* WholeSetB2 = "WholeSetB2";
constexpr const char* WholeSetGenus = "WholeSetGenus";
constexpr const char* Agrees = "Agrees";
constexpr const char* TopologyNote = "TopologyNote";
}

} // namespace dig

#endif
