// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digResolutionSearch.h
 * @brief Choosing xi: the smallest Resolution at which the repaired voxel set keeps the mesh's
 * topology, and a sufficient one computed from the mesh alone.
 *
 * The search (the paper leaves the choice of xi open). A trial at Resolution R voxelizes the
 * mesh at xi = R / (longest bounding-box side), repairs it (GracefulRepairer) and compares the
 * set's B0, B1, B2 and Euler characteristic with the mesh's (MeshTopology::Compare): voxel
 * lists only, no image. From LowerBound the Resolution doubles until a trial keeps the
 * topology, then bisects between the last one that did not and the first one that did.
 * Topology is not monotonic in R near a feature's threshold: a lattice can be right by luck (a
 * box wall 1.5 voxels thick kept at 38 voxels across, lost at 39 and 47, kept from 48 on). So
 * the answer R is checked above: R + 1, R + 2, R + 3, and about 1.1 R, 1.25 R, 1.5 R and 2 R
 * must keep the topology too; a failure there becomes the new lower end, and the search goes
 * on above it. The answer keeps the topology, R - 1 does not (or R is LowerBound), and so does
 * every resolution checked up to 2 R; resolutions below R may still be right by luck. The
 * trail lists every trial.
 * Trials above MaximumResolution, or whose voxels would need more than MemoryLimit, are not
 * made. The mesh must be closed and manifold (otherwise there is no topology to keep).
 *
 * The bound. GracefulRepair keeps the mesh's topology when every wall, gap, tube and hole of
 * the object and of the space around it spans at least 4 voxels (digTopologyRepair.h). The
 * width of such a feature is the length of a double normal: a segment between two points of
 * the surface that is orthogonal to the surface at both ends (across a wall, a gap, a tube or
 * a hole; at a sharp crease the two faces are not orthogonal to one segment, so a crease is no
 * feature). NarrowestFeature estimates the shortest double normal: from sample points of every
 * triangle, rays along both normal directions; a hit counts when it is on a triangle that
 * shares no vertex with the start and whose normal is within 15 degrees of the ray. Then
 * SufficientResolution = ceil(4 * longest side / narrowest feature). This is an estimate, not
 * a proof: the samples may miss the shortest double normal of large, nearly parallel faces (the
 * estimate is then larger than the feature, the bound too small), and a wedge sharper than
 * 15 degrees counts as a feature (the bound is then larger than needed). The tests measure it
 * against the search.
 *
 * @sa vtkNaiveVoxelize (SizingMode Automatic)
 */
#ifndef digResolutionSearch_h
#define digResolutionSearch_h

#include "DIGFiltersModule.h"
#include "digMeshTopology.h"
#include "digProgressHooks.h"
#include "digTriangleSoup.h"
#include "digVoxelTopology.h"

#include <string>
#include <vector>

namespace dig
{

struct ResolutionTrial
{
  int Resolution = 0;
  double ScaleFactor = 0.0;
  VoxelTopologyResult Topology;
  TopologyComparison Comparison; ///< Preserved 1 when the set keeps the mesh's topology
};

struct ResolutionSearchResult
{
  bool Found = false;
  int Resolution = 0;       ///< the answer when Found
  double ScaleFactor = 0.0; ///< xi of the answer
  std::vector<ResolutionTrial> Trail;
  /// Why nothing was found, with what the largest trial gave.
  std::string Note;
};

class DIGFILTERS_EXPORT ResolutionSearch
{
public:
  /// The first trial; below 16 voxels across, no mesh with a hole keeps it.
  int LowerBound = 16;
  int MaximumResolution = 2048;
  /// Bytes a trial may use, estimated from the mesh's area at that scale.
  double MemoryLimit = 8.0 * 1024.0 * 1024.0 * 1024.0;

  /**
   * `world` holds the mesh at scale factor 1 (world coordinates), `longest` its longest
   * bounding-box side, `mesh` its topology. Returns false when aborted; `result.Found` says
   * whether a Resolution was found.
   */
  bool Execute(const TriangleSoup& world, double longest, const MeshTopologyResult& mesh,
    ResolutionSearchResult& result, const ProgressHooks& hooks = {}) const;

  /// One trial at Resolution `resolution`; false when aborted.
  static bool Trial(const TriangleSoup& world, double longest, const MeshTopologyResult& mesh,
    int resolution, ResolutionTrial& trial, const ProgressHooks& hooks = {});

  /// Bytes a trial at scale factor xi is estimated to need.
  static double EstimatedTrialBytes(const TriangleSoup& world, double xi);

  /// The estimate of the header: the shortest double normal found, in world units (infinity
  /// when none is found).
  static double NarrowestFeature(const TriangleSoup& world);

  /// ceil(4 * longest / narrowest), at least 1 (0 when no feature was found).
  static int SufficientResolution(double longest, double narrowest);
};

/// `world` scaled by xi (the soup of scale factor xi).
DIGFILTERS_EXPORT TriangleSoup ScaledSoup(const TriangleSoup& world, double xi);

} // namespace dig

#endif
