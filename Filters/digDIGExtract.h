// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digDIGExtract.h
 * @brief Discrete iso-contour geodesics Pi(S, xi, s, k tau), the level graph they span, and the
 * topology read from it (DIG paper, sections 3 and 4).
 *
 * DIGExtractor::Execute runs these passes, in this order:
 *
 * 1. Layers. Levels: the distances k * Tau for k = FirstLevel .. LastLevel (LastLevel < 0: up to
 *    the largest distance), or an explicit list. Every reached voxel falls in one layer of
 *      {d < L_1}, {d = L_1}, {L_1 < d < L_2}, {d = L_2}, ..., {d = L_K}, {d > L_K},
 *    numbered 0, 1, 2, ...: the odd layers are the DIG levels B_k = {v : d_g(s, v) = L_k}, the
 *    even ones the bands between them.
 *
 * 2. Level graph (digLevelGraph.h). Nodes: the 26-components of each layer; the components of
 *    an odd layer are the DIGs. Edges: one per connected contact between two nodes (a
 *    multigraph). Genus = CycleRank + the nodes' own genus, exact on closed separating voxel sets
 *    by Mayer-Vietoris, whatever the seed and Tau: the level graph is a discrete Reeb graph of
 *    d_g, and a handle whose two ends fall in the same pair of layers is a double edge, a cycle;
 *    a handle inside one node (a band wider than the handle is long) is that node's own genus.
 *    The genus is computed from the layers, never from the DIG curves drawn in them.
 *
 * 3. Events. Split and merge events of the level graph after removing leaf branches that live
 *    less than EventPersistence distance units (default 2 Tau, two levels: the paper's own
 *    window "within 2 tau"), as LevelGraphBuilder::SimplifyEvents documents. Their nodes are the
 *    articulation points; ArticulationDistances lists their smallest distances.
 *
 * 4. DIG curves (per DIG, digDIGCurves.h): the DIG Pi(S, xi, s, L) of a component of B_L is a
 *    subset of it: where the component goes around, the shortest closed 26-path that goes
 *    around once (simple, no chord: every DIG voxel has exactly two DIG neighbors), built on
 *    the naive voxels first and then repaired by Lemma 2 (a voxel pair replaced by the Steiner
 *    voxel of a tandem, at the same distance, wherever the projection has a simple pixel);
 *    elsewhere a shortest path between two far voxels; at branch levels one such loop per cut.
 *    Each walk's projection on the functional planes is 0-minimal in Lemma 1's sense wherever
 *    a subset of B can be; SimplePixels counts the voxels where it is not. A DIG is closed
 *    when it goes around a loop: its voxels, as a union of closed cubes, have B1 >= 1, i.e.
 *    chi <= 0. The level graph and the genus are computed before, from the layers: the curves
 *    change neither. The DIGs are independent and drawn in parallel.
 *
 * 5. The paper's handle rule (section 4), as the authors describe it: DIGs of one level are
 *    paired (equidistant from s); DIGs of level L whose voxels are connected within the voxels
 *    of geodesic distance L to L + 2 tau form a handle group, counted (number of DIGs - 1 minus
 *    what the next level still holds apart) at the farthest level where they are still apart.
 *    Each counted group gets a HandlePair id (in level order); PaperHandles sums them. When the
 *    level graph is exact and a slab's distances are whole layers (every Tau level, unless
 *    LastLevel stops them before the largest distance), the slab's components are those of its
 *    layers' nodes in the graph, read there; other slabs are united on the voxels, in parallel. It
 * is a heuristic: it reads one handle where two handles' ends share a slab, and none where a handle
 * is shorter than 2 tau; the level graph reading (Genus) does not depend on either.
 *
 * 6. Handle loops (digHandleLoops.h): one closed 26-path per unit of genus, from the level
 *    graph's cycles (and, where a handle hides inside a node, from further seeds' graphs).
 *
 * @sa vtkDIGExtract
 */
#ifndef digDIGExtract_h
#define digDIGExtract_h

#include "DIGFiltersModule.h"
#include "digHandleLoops.h"
#include "digLevelGraph.h"
#include "digMeshTopology.h"
#include "digProgressHooks.h"
#include "digVoxelSet.h"
#include "digVoxelTopology.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace dig
{

class DisjointSets;

/// The arrays and table columns of DIGExtract's outputs (vtkDIGExtract.h says what each holds).
/// NumberOfVoxels, EulerCharacteristic and Genus are VoxelTopology's columns (dig::names).
struct DIGCurve
{
  int Level = 0;                    ///< k of k * Tau, or the 1-based position in an explicit list
  int Distance = 0;                 ///< the geodesic distance of its voxels
  int Node = -1;                    ///< its level-graph node
  std::size_t LevelSetVoxels = 0;   ///< |component of B_k|
  std::vector<std::int64_t> Voxels; ///< list positions of the walks' voxels
  std::vector<std::vector<std::int64_t>> Walks; ///< simple 26-paths (digDIGCurves.h)
  std::vector<std::uint8_t> WalksClosed;        ///< per walk: its last voxel joins its first
  std::size_t SteinerReplacements = 0;          ///< Lemma 2: pairs replaced by a Steiner voxel
  std::vector<std::int64_t> Replacements;       ///< those Steiner voxels
  std::size_t SimplePixels = 0;                 ///< voxels simple by Lemma 1 after Lemma 2
  std::vector<std::int64_t> Simple;             ///< those voxels, sorted
  bool Closed = false;      ///< the DIG goes around: its voxels hold a loop (B1 >= 1)
  bool ZeroMinimal = false; ///< no simple voxel (Lemma 1)
  int HandlePair = -1;      ///< the paper's handle group it belongs to, -1 for none
};

/// A split or merge event of the simplified level graph.
struct ArticulationEvent
{
  int Node = -1;
  int Distance = 0; ///< the node's smallest distance
  int Splits = 0;   ///< branches up - 1
  int Merges = 0;   ///< branches down - 1
};

struct DIGExtractResult
{
  std::vector<int> LevelDistances; ///< L_1 < L_2 < ... actually used
  std::vector<int> LevelNumbers;   ///< k of each used distance
  std::vector<DIGCurve> DIGs;
  LevelGraph Graph;
  std::vector<int> DIGOfNode; ///< per node: index into DIGs, -1 for band nodes
  std::vector<int> NodeLevel; ///< per node: its level (band nodes: the level below, 0 first)
  /// Graph.Genus() when the graph is exact (26-path distances), -1 otherwise. Whether it is the
  /// genus of the voxel set depends on the set being closed shells: the caller checks that.
  long long Genus = -1;
  long long CycleRank = 0;
  int EventPersistence = 0;
  LevelGraphEvents Events;
  std::vector<ArticulationEvent> Articulation;
  long long SplitEvents = 0;
  long long MergeEvents = 0;
  std::vector<int> ArticulationDistances; ///< distinct distances of the events, ascending
  long long PaperHandles = 0;
  std::vector<int> HandlePairDistances; ///< per HandlePair id: the distance of its DIGs
  std::vector<HandleLoop> HandleLoops;
};

/// What the genus read from the DIGs is checked against, and what the check gives.
struct TopologyEvidence
{
  const DIGExtractResult* DIGs = nullptr;
  int LargestDistance = 0; ///< the largest geodesic distance of the reached voxels
  int Tau = 1;
  VoxelTopologyResult Reached;      ///< the voxels with a distance (the DIGs' domain)
  VoxelTopologyResult WholeSet;     ///< every voxel of the input
  long long AnalysedComponents = 0; ///< components of the whole set reached in full
  bool HasMesh = false;             ///< the Mesh* field values were present
  MeshTopologyResult Mesh;
  int TopologyPreserved = -2; ///< GracefulRepair's verdict (1, 0, -1), -2 when absent
  std::string TopologyPreservedNote;
};

struct TopologyVerdict
{
  long long Genus = -1; ///< -1: unknown
  int Agrees = -1;      ///< 1 verified, 0 disagrees, -1 unknown
  std::string Note;     ///< why unknown, what disagrees, or what was verified
};

/**
 * The genus the table reports and whether it is verified, in this order of reasons:
 * - the distances are not 26-path lengths (the level graph is not exact): unknown;
 * - there is no DIG level within the distances: unknown;
 * - the mesh has no genus (open, non-manifold, non-orientable): unknown;
 * - part of the voxel set was not reached (a component without a seed, or a cut-off): unknown,
 *   the reached part's numbers beside the whole set's;
 * - the reached voxels are not closed shells (B0 != B2 or B1 odd): unknown;
 * - otherwise Genus = CycleRank + NodeGenus, and Agrees is 0 when it differs from the voxel
 *   set's genus, or when the voxel set's topology is not the mesh's (GracefulRepair's
 *   TopologyPreserved 0, or Betti numbers that differ from the mesh's), else 1.
 */
DIGFILTERS_EXPORT TopologyVerdict JudgeTopology(const TopologyEvidence& evidence);

class DIGFILTERS_EXPORT DIGExtractor
{
public:
  int Tau = 5;
  int FirstLevel = 1;
  int LastLevel = -1;
  std::vector<int> ExplicitDistances; ///< used instead of the Tau levels when not empty
  int EventPersistence = -1;          ///< distance units; negative: 2 * Tau
  bool ComputeHandleLoops = true;
  /// Reads the paper's handle rule on the voxels of every slab, even where the exact level
  /// graph gives it (the reference the tests compare the graph reading with).
  bool PaperRuleOnVoxels = false;

  /// `voxels` are the reached voxels (sorted keys) with their distances (>= 0). Returns false
  /// when aborted.
  bool Execute(const VoxelSet& voxels, const std::vector<std::int32_t>& distances,
    DIGExtractResult& result, const ProgressHooks& hooks = {}) const;
  /// The same with the caller's VoxelIndex of `voxels` (margin 1, the default), which the
  /// caller may use again (a box-sized index costs as much as a pass at high resolutions).
  bool Execute(const VoxelSet& voxels, const VoxelIndex& index,
    const std::vector<std::int32_t>& distances, DIGExtractResult& result,
    const ProgressHooks& hooks = {}) const;

  /// The level graph's genus only (passes 1 and 2): -1 when the graph is not exact. For the
  /// genus from further seeds.
  long long ReadGenus(const VoxelSet& voxels, const std::vector<std::int32_t>& distances) const;

  /// The levels this extractor uses for a largest distance `largestDistance`: (k, L_k) pairs.
  std::vector<std::pair<int, int>> Levels(int largestDistance) const;

  /// The event persistence in use (EventPersistence, or 2 * Tau when negative).
  int EffectiveEventPersistence() const;

private:
  struct Context;
  bool Execute(const VoxelSet& voxels, const VoxelIndex* index,
    const std::vector<std::int32_t>& distances, DIGExtractResult& result,
    const ProgressHooks& hooks) const;
  void AssignLayers(Context& context) const;
  void BuildLevelGraph(Context& context) const;
  void FindEvents(Context& context) const;
  bool ExtractDIGs(Context& context) const;
  void ApplyPaperHandleRule(Context& context) const;
  /// Joins, in `slab`, each voxel of [first, last) to its earlier 26-neighbors whose distances
  /// lie in [low, high].
  static void UniteSlab(const Context& context, const std::uint32_t* first,
    const std::uint32_t* last, int low, int high, DisjointSets& slab);
};

} // namespace dig

#endif
