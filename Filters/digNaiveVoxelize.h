// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digNaiveVoxelize.h
 * @brief N(S), the naive voxelization of a triangle soup: the algorithm of vtkNaiveVoxelize.
 *
 * @sa vtkNaiveVoxelize
 */
#ifndef digNaiveVoxelize_h
#define digNaiveVoxelize_h

#include "DIGFiltersModule.h"
#include "digProgressHooks.h"
#include "digTriangleSoup.h"
#include "digVoxelSet.h"

#include <cstddef>

namespace dig
{

/// An upper estimate of |N(S)| summed over the triangles (area plus half the perimeter plus one
/// of each triangle's projection on its functional plane). With `stride` > 1 only every
/// stride-th triangle is measured and the sum scaled: a cheap estimate (not a bound) for
/// CollectVoxels' expectedEntries.
DIGFILTERS_EXPORT std::size_t EstimateNaiveVoxels(const TriangleSoup& soup, std::size_t stride = 1);

/// N(S): the naive voxelization of every triangle of the soup (Documentation/Design.md section 3).
class DIGFILTERS_EXPORT NaiveVoxelizer
{
public:
  /// Fills `output` with N(S), labels NaiveLabel; `degenerate` receives the number of zero-area
  /// triangles skipped. `estimate` is EstimateNaiveVoxels(soup) when the caller has it (0:
  /// computed here). Returns false when aborted.
  bool Execute(const TriangleSoup& soup, VoxelSet& output, const ProgressHooks& hooks = {},
    std::size_t* degenerate = nullptr, std::size_t estimate = 0) const;
};

} // namespace dig

#endif
