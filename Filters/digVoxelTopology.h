// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digVoxelTopology.h
 * @brief Euler characteristic and Betti numbers of a voxel set: the independent ground truth the
 * DIG topology is checked against (Documentation/Design.md section 6).
 *
 * The voxel set is read as the union of the closed unit cubes centred on its lattice points, so
 * the set is 26-connected and its complement 6-connected. Everything is linear in the number of
 * voxels (plus the number of x-rows of the bounding box for b2) and touches no dense grid beyond
 * the bit mask of VoxelIndex:
 *
 * - chi = V - E + F - C. Every vertex, edge and face of the union is counted once, by the first
 *   voxel (in key order) that has it. Whether a voxel owns an element depends only on which of its
 *   13 earlier 26-neighbors are present, so an 8192-entry table gives each voxel's contribution.
 * - b0 = 26-components: union-find, each voxel joined to its earlier neighbors. The same table
 *   lists one representative per group of mutually adjacent earlier neighbors (those are already
 *   joined), so a voxel of a shell usually costs a single union.
 * - b2 = 6-components of the complement inside the index box (the bounding box padded by the
 *   index margin) minus one. The empty cells of each x-row form intervals between the set's voxels;
 *   union-find over those runs joins runs of rows (y-1, z) and (y, z-1) that share an x.
 * Both union-finds keep only two z-layers and count components as elements minus successful
 * unions, so their memory follows the largest layer, not the set or the box.
 * - b1 = b0 + b2 - chi (Alexander duality in R^3).
 *
 * @sa vtkVoxelTopology
 */
#ifndef digVoxelTopology_h
#define digVoxelTopology_h

#include "DIGFiltersModule.h"
#include "digVoxelSet.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace dig
{

struct VoxelTopologyResult
{
  std::size_t NumberOfVoxels = 0;
  long long EulerCharacteristic = 0;
  long long B0 = 0; ///< 26-connected components of the set
  long long B1 = 0; ///< independent tunnels / handles: B0 + B2 - chi
  long long B2 = 0; ///< cavities: bounded 6-components of the complement
  /// Sum of the genera of the shells when the set is a union of closed orientable shells
  /// (B0 == B2 and B1 even), -1 otherwise; GenusNote says which case applied.
  long long Genus = -1;
  std::string GenusNote;
  /// The complement is not 6-connected (B2 >= 1): the set separates an inside from the outside.
  bool IsSeparating = false;
  /// 6-components of the complement in the padded box, the unbounded one included (B2 + 1).
  long long ComplementComponents = 1;
};

class DIGFILTERS_EXPORT VoxelTopology
{
public:
  /// Every key of the set counts, whatever its label (use VoxelSet::Select to choose labels).
  VoxelTopologyResult Compute(const VoxelSet& voxels) const;
  /// `keys` should be sorted and unique (as in a VoxelSet); otherwise a sorted copy is used.
  VoxelTopologyResult Compute(const std::vector<VoxelKey>& keys) const;
  /// Reuses an index built from exactly these sorted, unique keys (any margin >= 1).
  VoxelTopologyResult Compute(const std::vector<VoxelKey>& keys, const VoxelIndex& index) const;

  /// The three passes alone, for callers that need only part of the answer. Same preconditions
  /// as the Compute overload above.
  static long long EulerCharacteristic(const std::vector<VoxelKey>& keys, const VoxelIndex& index);
  /// When `componentIds` is given it receives, per voxel in list order, the component number
  /// (0 .. B0 - 1, numbered in order of each component's first voxel); that needs one 32-bit
  /// union-find entry per voxel.
  static long long CountComponents(const std::vector<VoxelKey>& keys, const VoxelIndex& index,
    std::vector<std::int32_t>* componentIds = nullptr);
  static long long CountComplementComponents(
    const std::vector<VoxelKey>& keys, const VoxelIndex& index);

  /// chi of a subset of an indexed set: the voxels at list positions `subset` whose `member`
  /// flag (one per list position) is set. Costs 13 look-ups per subset voxel, whatever the size
  /// of the index box.
  static long long EulerCharacteristicOfSubset(const VoxelIndex& index,
    const std::vector<std::uint8_t>& member, const std::vector<std::int64_t>& subset);

  /// Fills Genus and GenusNote of `result` from its B0, B1, B2.
  static void ClassifyGenus(VoxelTopologyResult& result);

  /// Keeps `result`, the topology of the sorted, unique `keys`, in a small process-wide memo
  /// (the last RememberedResults ones), under a 64-bit fingerprint of the keys and their
  /// count: a filter downstream that reads the same voxels can Recall it instead of computing
  /// it again (DIGExtract reads GracefulRepair's repaired set whenever every voxel is reached).
  static void Remember(const std::vector<VoxelKey>& keys, const VoxelTopologyResult& result);
  /// The remembered topology of exactly these keys (same count, same fingerprint); false when
  /// none is remembered.
  static bool Recall(const std::vector<VoxelKey>& keys, VoxelTopologyResult& result);
  static constexpr std::size_t RememberedResults = 4;
};

} // namespace dig

#endif
