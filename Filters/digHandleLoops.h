// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digHandleLoops.h
 * @brief Handle loops: one closed 26-path of voxels per unit of genus, each going around a
 * handle or through a tunnel, built from the cycles of level graphs (digLevelGraph.h).
 *
 * Candidates. A spanning tree of a level graph (breadth first from the lowest node of each
 * graph component, over edges up and down) leaves one edge per independent cycle; edge e, from
 * node L up to node U, closes the cycle of e and the tree path from U back to L. The cycle is
 * drawn as the shortest 26-path from e's upper voxel to its lower voxel through the nodes of the
 * tree path, stepping from node to node only across the contacts of the tree path (not across e,
 * nor across any other contact of those nodes); e's touching voxel pair closes it. Each node is
 * entered once, so no voxel repeats. Collapsing nodes to points and contacts to edges maps the
 * loop onto the cycle, which is not zero in the graph's H1: the loop is not zero in H1(X; Z2),
 * and a simple loop that is not zero there does not separate the surface.
 *
 * Acceptance. A candidate is kept when the voxel set without the tubes of the loops kept so far
 * and of the candidate (a tube: a loop's voxels and their 26-neighbors) has no more
 * 26-components than the voxel set: the loops are jointly non-separating, so no two go around
 * the same handle. Candidates are drawn in parallel, as many at a time as loops are missing (one
 * per thread at most), and accepted in edge order: the loops do not depend on the thread count.
 *
 * Sources, until there are as many loops as the genus: the level graph of the DIGs; for Tau > 1
 * the level graph of the same distances with every distance its own layer (Tau 1); then the
 * Tau 1 graphs of further seeds, each the voxel farthest from the seeds so far. A handle that
 * lies inside one node (NodeGenus) from one seed shows as a cycle from another; where it does
 * from every seed tried, fewer loops than the genus are found, and the result says so.
 */
#ifndef digHandleLoops_h
#define digHandleLoops_h

#include "DIGFiltersModule.h"
#include "digLevelGraph.h"
#include "digProgressHooks.h"
#include "digVoxelSet.h"

#include <cstdint>
#include <vector>

namespace dig
{

struct HandleLoop
{
  /// List positions in walking order; consecutive voxels, and the last and the first, are
  /// 26-adjacent, and no voxel repeats.
  std::vector<std::int64_t> Voxels;
  /// Where the cycle came from: 0 the DIGs' level graph, 1 the same seeds at Tau 1, k >= 2 the
  /// (k - 1)-th further seed at Tau 1.
  int Source = 0;
};

class DIGFILTERS_EXPORT HandleLoopFinder
{
public:
  /// Further seeds tried after the DIGs' own seeds.
  int MaximumExtraSeeds = 6;

  /// Loops for `genus` handles of the voxels indexed by `index` (keys `keys`), whose distances
  /// from their seeds (distance 0) are `distances` and whose DIG level graph is `graph`;
  /// `everyDistanceALayer` when that graph has every distance as a layer already (Tau 1: no
  /// second pass on the same seeds). Returns false when aborted; `loops` may then hold fewer.
  /// `firstCycle`, when given, is what DrawFirstCycle gives for `graph`: Find does not draw it
  /// again.
  bool Find(const VoxelIndex& index, const std::vector<VoxelKey>& keys, const LevelGraph& graph,
    const std::vector<std::int32_t>& distances, long long genus, bool everyDistanceALayer,
    std::vector<HandleLoop>& loops, const ProgressHooks& hooks = {},
    const std::vector<std::int64_t>* firstCycle = nullptr) const;

  /// The first candidate Find draws from `graph` (the cycle of its first closing edge; empty
  /// when the graph has no cycle). It reads only its arguments and calls no vtkSMPTools, so a
  /// caller may draw it on a thread of its own while it does other work: the search is serial.
  static std::vector<std::int64_t> DrawFirstCycle(
    const VoxelIndex& index, const std::vector<VoxelKey>& keys, const LevelGraph& graph);

  /// The number of 26-components of the voxels `keys` (indexed by `index`) without those
  /// flagged in `removed` (per list position).
  static long long CountComponentsLeft(const VoxelIndex& index, const std::vector<VoxelKey>& keys,
    const std::vector<std::uint8_t>& removed);

  /// Flags the loop's voxels and their 26-neighbors in `removed`.
  static void MarkTube(const VoxelIndex& index, const std::vector<std::int64_t>& loop,
    std::vector<std::uint8_t>& removed);
};

} // namespace dig

#endif
