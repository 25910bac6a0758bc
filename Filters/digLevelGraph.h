// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digLevelGraph.h
 * @brief The level graph of a distance field on a voxel set, and the genus it reads exactly.
 *
 * Input: a voxel set X (the reached voxels, read as the union of their closed unit cubes), a
 * geodesic distance d per voxel (26-path lengths, so 26-adjacent voxels differ by at most one)
 * and a layer per voxel: a non-decreasing function of d (see digDIGExtract.h for the layers
 * DIGExtract uses: the DIG levels and the bands between them).
 *
 * Nodes: the 26-components of each layer, i.e. the connected pieces N_i of the union of the
 * layer's cubes. Two pieces of one layer never touch.
 *
 * Edges (a multigraph): one per connected contact. The contact of two nodes is the intersection
 * N_i n N_j of their cube unions, a complex of shared cube faces, edges and corners; each of its
 * connected components is one edge. Only nodes of consecutive non-empty layers touch, and no
 * point of X lies in three nodes: the cubes around a lattice point are pairwise 26-adjacent, so
 * their distances take at most two consecutive values. (With 6- or 18-path distances that fails;
 * the builder reports it and the genus is unknown.)
 *
 * Genus (exact): with no triple intersections, inclusion-exclusion and Mayer-Vietoris give
 *   chi(X) = sum_i chi(N_i) - sum_c chi(c)                    (c over the contacts)
 *   B0(X)  = C, the number of components of the graph.
 * On a union of closed separating shells (B0 = B2) the genus is B0 - chi / 2, and it splits as
 *   Genus = CycleRank + sum_i NodeGenus_i,   CycleRank = E - V + C,
 *   NodeGenus_i = (2 - chi(N_i) - sum_{c at i} (1 - chi(c) / 2)) / 2,
 * which for a surface piece with b circle contacts (chi(c) = 0) is its genus (2 - chi - b) / 2:
 * a closed surface cut along circles has the genus of its pieces' graph plus its pieces' genera.
 * The cycle rank is the discrete Reeb graph's reading (a handle whose ends fall in the same pair
 * of layers gives a double edge, a cycle); NodeGenus holds what lies inside one node (a handle
 * shorter than the band it sits in, or voxel-scale contacts that are not circles). The split
 * does not depend on Tau or the seed; the sum equals the voxel set's genus whenever that is
 * defined, which the tests check against VoxelTopology.
 */
#ifndef digLevelGraph_h
#define digLevelGraph_h

#include "DIGFiltersModule.h"
#include "digVoxelSet.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace dig
{

/// A 26-component of one layer.
struct LevelGraphNode
{
  int Layer = 0;           ///< the layer number (DIGExtract: odd layers are DIG levels)
  int Distance = 0;        ///< smallest distance of its voxels
  int LargestDistance = 0; ///< largest distance of its voxels
  std::size_t Size = 0;    ///< voxels
  std::array<double, 3> Centroid{ { 0, 0, 0 } }; ///< lattice coordinates
  std::int64_t FirstVoxel = -1;                  ///< its first voxel (list position, key order)
  long long EulerCharacteristic = 0;             ///< of the union of its cubes
  double Genus = 0;                              ///< NodeGenus (see the header); a multiple of 1/4
  int Component = -1;                            ///< connected component of the graph
};

/// A connected contact between a node and a node of the next layer.
struct LevelGraphEdge
{
  int Lower = -1;
  int Upper = -1;
  long long EulerCharacteristic = 0; ///< of the contact complex (0 for an annulus)
  std::size_t Vertices = 0;          ///< lattice points in the contact
  std::int64_t LowerVoxel = -1;      ///< a voxel of Lower touching UpperVoxel at the contact
  std::int64_t UpperVoxel = -1;
};

struct LevelGraph
{
  /// Per list position. (The voxel-sized arrays here are huge-page buffers, digMemory.h.)
  std::vector<int, BufferAllocator<int>> NodeOfVoxel;
  std::vector<LevelGraphNode> Nodes; ///< in order of their first voxels
  std::vector<LevelGraphEdge> Edges; ///< sorted by (Lower, Upper), then by first lattice point
  /// The lattice points of the contacts (linear positions in the index box of the build, the
  /// point at the lower corner of voxel p having the voxel's own position) with their edge,
  /// sorted by point.
  std::vector<std::pair<std::int64_t, std::int32_t>,
    BufferAllocator<std::pair<std::int64_t, std::int32_t>>>
    ContactPoints;
  long long Components = 0; ///< C
  long long CycleRank = 0;  ///< E - V + C
  /// sum chi(N_i) - sum chi(c): the Euler characteristic of the whole set.
  long long EulerCharacteristic = 0;
  /// False when some lattice point lies in three nodes (distances that are not 26-path
  /// lengths): chi above is then not the set's and the genus rule does not apply.
  bool Exact = true;
  /// C - chi / 2 = CycleRank + sum NodeGenus (valid on closed shells, see the header).
  long long Genus() const { return this->Components - this->EulerCharacteristic / 2; }
  double NodeGenus() const { return double(this->Genus() - this->CycleRank); }

  /// The edge (contact) through which the 26-adjacent voxels a and b (list positions, of
  /// different nodes) touch; -1 when they do not.
  int EdgeBetween(const VoxelIndex& index, const std::vector<VoxelKey>& keys, std::int64_t a,
    std::int64_t b) const;
  /// Per graph component (LevelGraphNode::Component), its genus 1 - chi_c / 2, chi_c its
  /// nodes' chi minus its contacts' chi.
  std::vector<long long> ComponentGenera() const;
  /// Per node, its edges up (to the next layer) and down, in edge order.
  void Adjacency(std::vector<std::vector<int>>& up, std::vector<std::vector<int>>& down) const;
};

/**
 * Split and merge events, simplified by persistence as for merge trees: a leaf branch (a chain
 * of nodes from a split up to a maximum, with no split or merge on the way) lives from the
 * split's largest distance to the leaf's; by the elder rule the branch reaching farthest
 * continues the split's own branch, and every other branch that lives less than `Persistence`
 * distance units is removed, shortest first, until none is left (a removal can lengthen the
 * surviving branch below it). Branches that meet another branch again (a cycle: a handle) are
 * never removed: the cycle rank, and so the genus, is the same before and after. A node with
 * two or more edges up is then a split (branches - 1 events), with two or more edges down a
 * merge; with one seed per graph component the merge events are exactly the cycle rank.
 */
struct LevelGraphEvents
{
  int Persistence = 0;
  std::vector<std::uint8_t> Pruned; ///< per node: on a branch removed by persistence
  std::vector<int> UpBranches;      ///< per node: edges up to nodes left
  std::vector<int> DownBranches;    ///< per node: edges down
  long long SplitEvents = 0;
  long long MergeEvents = 0;
};

class DIGFILTERS_EXPORT LevelGraphBuilder
{
public:
  /// `layer` and `distances` per list position of the voxels indexed by `index` (built from the
  /// voxel set's keys, margin >= 1). Linear in the voxels, on the threads of vtkSMPTools; the
  /// graph is the same on any number of them.
  static void Build(const VoxelIndex& index, const std::vector<VoxelKey>& keys,
    const std::vector<int>& layer, const std::vector<std::int32_t>& distances, LevelGraph& graph);

  /// The events of `graph` after removing leaf branches shorter than `persistence` (>= 0).
  static LevelGraphEvents SimplifyEvents(const LevelGraph& graph, int persistence);
};

} // namespace dig

#endif
