// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digDIGExtract.h
 * @brief Discrete iso-contour geodesics Pi(S, xi, s, k tau), the level graph they span, and the
 * topology read from it (DIG paper, sections 3 and 4; DESIGN.md section 3).
 *
 * Levels: the distances k * Tau for k = FirstLevel .. LastLevel (LastLevel < 0: up to the
 * largest distance), or an explicit list. The voxels of a level, B_k = {v : d_g(s, v) = L_k},
 * split into 26-connected components; each component is one DIG.
 *
 * Layers: every reached voxel falls in one layer of the sequence
 *   {d < L_1}, {d = L_1}, {L_1 < d < L_2}, {d = L_2}, ..., {d = L_K}, {d > L_K},
 * i.e. the DIG levels and the bands between them. The 26-components of each layer are the
 * nodes of the level graph; two nodes are joined when a voxel of one is 26-adjacent to a voxel
 * of the other (only consecutive layers can touch, since d changes by at most one per step).
 * The graph is a discrete Reeb graph of d_g: its cycle rank E - V + C is the genus read from the
 * DIGs. A node with two or more edges up is a split, with two or more edges down a merge.
 *
 * Thinning (documented rule): a voxel of B_k is needed for separation when it has a neighbour
 * at distance L_k + 1 (it has one at L_k - 1 by construction, so removing it would open a
 * 26-path across the level). The other voxels are removed one at a time in key order, in passes
 * until none changes, when they have at least two DIG neighbours and those neighbours stay
 * 26-connected inside the 3x3x3 block without it: connectivity and end points are never lost.
 *
 * Steiner repair (Lemma 2), after thinning, as far as it keeps the DIG connected: a naive DIG
 * voxel that is simple in its functional-plane projection and is 26-adjacent to a Steiner voxel
 * of the DIG forming a tandem with another DIG neighbour (face neighbours along that one's
 * functional axis) is dropped: the tandem takes its place. End points and voxels that hold the
 * DIG together (3x3x3 test) stay.
 *
 * Walk: from the voxel with the fewest DIG neighbours (lowest key on ties), repeatedly to the
 * unvisited neighbour that shares a face, else an edge, else a corner, fewest unvisited
 * neighbours first, lowest key last; voxels a walk leaves (thick spots, branches) start further
 * walks. A DIG is closed when it goes around a loop: its voxels, as a union of closed cubes,
 * have B1 >= 1, i.e. chi <= 0 (B0 = 1, and B2 = 0 for a level set of a surface distance). The first walk is drawn closed when it ends next to its start.
 *
 * 0-minimality (Theorem 2), measured per DIG voxel q on the functional plane F of q's
 * triangle: the DIG voxels of q's 26-neighbourhood are projected on F; q is simple when the
 * uncovered pixels of the 3x3 window around q (centre excluded) form at most one 8-connected
 * set, i.e. removing q would not let a 0-path cross the projected curve. A DIG is 0-minimal
 * when none of its voxels is simple.
 *
 * The paper's handle rule (section 4), as the authors describe it: DIGs of one level are paired
 * (equidistant from s); a pair whose members are connected within the voxels of geodesic
 * distance L to L + 2 tau is a handle pair; counted once, at the farthest level where the pair
 * is still two DIGs.
 */
#ifndef digDIGExtract_h
#define digDIGExtract_h

#include "digTriangleSoup.h"
#include "digVoxelSet.h"

#include <array>
#include <cstdint>
#include <vector>

namespace dig
{

struct DIGCurve
{
  int Level = 0;     ///< k of k * Tau, or the 1-based position in an explicit list
  int Distance = 0;  ///< the geodesic distance of its voxels
  std::size_t LevelSetVoxels = 0;              ///< |component of B_k| before thinning
  std::vector<std::int64_t> Voxels;            ///< list positions after thinning, key order
  std::vector<std::vector<std::int64_t>> Walks; ///< polylines; the first is the longest walk
  std::size_t SteinerReplacements = 0;         ///< naive voxels Lemma 2 replaced by a tandem
  bool Closed = false;     ///< the DIG goes around: its voxels hold a loop (B1 >= 1)
  bool WalkClosed = false; ///< the first walk ends next to its start (drawn as a closed line)
  bool ZeroMinimal = false;
};

struct LevelGraphNode
{
  int Layer = 0;      ///< position in the layer sequence (odd: a DIG level)
  int Level = 0;      ///< DIG nodes: their level; band nodes: the level below (0 before L_1)
  int Distance = 0;   ///< DIG nodes: L_k; band nodes: the smallest distance of their voxels
  int DIG = -1;       ///< index into DIGs for DIG nodes
  std::size_t Size = 0;
  std::array<double, 3> Centroid{ { 0, 0, 0 } }; ///< lattice coordinates
};

struct DIGExtractResult
{
  std::vector<int> Distances;   ///< L_1 < L_2 < ... actually used
  std::vector<int> LevelNumbers; ///< k of each used distance
  std::vector<DIGCurve> DIGs;
  std::vector<LevelGraphNode> Nodes;
  std::vector<std::pair<int, int>> Edges; ///< node pairs, lower layer first
  long long GraphComponents = 0;
  long long Genus = 0; ///< cycle rank E - V + C of the level graph
  long long SplitEvents = 0;
  long long MergeEvents = 0;
  std::vector<int> ArticulationDistances; ///< levels where the number of DIGs changes by events
  long long PaperHandles = 0;
};

class DIGFILTERS_EXPORT DIGExtractor
{
public:
  int Tau = 5;
  int FirstLevel = 1;
  int LastLevel = -1;
  std::vector<int> ExplicitDistances; ///< used instead of the Tau levels when not empty

  /// `voxels` are the reached voxels (sorted keys) with their distances (>= 0). Returns false
  /// when aborted.
  bool Execute(const VoxelSet& voxels, const std::vector<std::int32_t>& distances,
    DIGExtractResult& result, const ProgressHooks& hooks = {}) const;

  /// The levels this extractor uses for a largest distance `maximum`: (k, L_k) pairs.
  std::vector<std::pair<int, int>> Levels(int maximum) const;

  /// Is voxel q (list position) of the DIG marked in `inDIG` simple in its functional-plane
  /// projection? `axes` are the voxels' functional axes.
  static bool IsSimpleInProjection(const VoxelIndex& index, const std::vector<VoxelKey>& keys,
    const std::vector<std::uint8_t>& axes, const std::vector<std::uint8_t>& inDIG, std::int64_t q);

  /// The measurement of the header: true when no voxel of `dig` (list positions) is simple in
  /// its functional-plane projection.
  static bool IsZeroMinimal(const VoxelIndex& index, const std::vector<VoxelKey>& keys,
    const std::vector<std::uint8_t>& axes, const std::vector<std::uint8_t>& inDIG,
    const std::vector<std::int64_t>& dig);
};

} // namespace dig

#endif
