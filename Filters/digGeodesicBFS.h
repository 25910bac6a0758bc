// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digGeodesicBFS.h
 * @brief Geodesic distance d_g(s, v) on a voxel set: the length of the shortest k-path (k = 26,
 * 18 or 6 neighbors; the paper uses 26) from the nearest seed to v inside the set.
 *
 * Breadth-first search over the list of a VoxelSet, level by level, with neighbors found through
 * VoxelIndex (bit mask and rank, no hashing): the 26-neighborhood as 9 rows of 3 cells, one mask
 * look-up per row, and a visited bit per list position, so that a neighbor's rank and distance
 * are touched only when it is new. Linear time; memory: the distances (4 bytes per voxel), n / 8
 * bytes of visited bits and two levels of the frontier, no allocation per voxel. One thread: a
 * level-synchronous version with atomic visited bits measured slower on two cores (a solid
 * 160^3 cube: 0.12 s against 0.095 s), the search being bound by memory, not arithmetic.
 *
 * @sa vtkGeodesicBFS
 */
#ifndef digGeodesicBFS_h
#define digGeodesicBFS_h

#include "DIGFiltersModule.h"
#include "digProgressHooks.h"
#include "digTriangleRaster.h"
#include "digVoxelSet.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace dig
{

struct GeodesicBFSResult
{
  std::vector<std::int32_t> Distances;      ///< per voxel of the list; -1 where unreached
  std::int32_t LargestDistanceReached = -1; ///< -1 when nothing was reached
  std::size_t Reached = 0;
};

class DIGFILTERS_EXPORT GeodesicBFS
{
public:
  int Connectivity = 26;             ///< 6, 18 or 26
  std::int32_t MaximumDistance = -1; ///< the cut-off: stop after this distance; negative: none

  /// Distances from `seeds` (positions in the voxel list; all at distance 0). `index` must have
  /// been built from exactly these keys. Returns false when aborted or the connectivity is not
  /// 6, 18 or 26.
  bool Execute(const VoxelIndex& index, std::size_t numberOfVoxels,
    const std::vector<std::int64_t>& seeds, GeodesicBFSResult& result,
    const ProgressHooks& hooks = {}) const;

  /// The list position of the voxel nearest (Euclidean, lattice units) to `point` (scaled
  /// coordinates) among those within `tolerance`, ties to the lower key; -1 when none is.
  static std::int64_t NearestVoxel(const VoxelIndex& index, const std::vector<VoxelKey>& keys,
    const Point3& point, double tolerance);
};

} // namespace dig

#endif
