// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digTopologyRepair.h
 * @brief The voxels that give N(S) plus its jump voxels the topology of the surface S where
 * triangles of different orientation meet: the topology part of GracefulRepair.
 *
 * Why: inside one naive triangle, and across triangles whose normals point into the same octant
 * of the same functional axis, the naive voxels form a rounded height field over one coordinate
 * plane: 26-connected, 6-separating, locally a disk. Where triangles of different functional
 * axes or opposite orientation along it meet (creases, corners, the seams between the
 * functional-axis regions of a curved surface, two sheets close together), their naive voxels
 * can leave 6-tunnels, enclose an empty voxel (a false cavity) or touch at one cube corner across
 * empty voxels (a false handle).
 *
 * How (every step is deterministic, whatever the number of threads):
 * 1. Zone. Every triangle has an orientation class: its functional axis and the sign of its
 *    outward normal along it (6 classes). A seam point is a voxel position with surface voxels
 *    of two classes within L-infinity distance 2; the zone is every voxel within distance 3 of
 *    a seam point. Outside the zone every surface voxel has only its own class within 2: the
 *    height field case, left as it is, and the zone's border crosses only such places.
 * 2. Band. In the zone, every voxel whose centre lies within 1/2 of a triangle is added (its
 *    cube meets the triangle). A 6-step between two voxels farther than 1/2 from the surface
 *    cannot cross it, so the band with the surface voxels is 6-separating.
 * 3. Complement. The empty voxels of the zone fall into parts (6-components, cut at the zone's
 *    border; a part is open when it touches an empty voxel outside the zone). Inside a region
 *    of space that the lattice resolves, every empty voxel lies in some empty 2 x 2 x 2 block.
 *    So:
 *    - the slivers (empty voxels in no empty 2 x 2 x 2 block) of open parts and of parts that
 *      hold such a block are filled: slivers of the inside of a sharp wedge, channels along a
 *      crease;
 *    - a part without such a block is a pocket and is filled, unless it is the largest part
 *      of a region of space (told by dig::RegionLocator) that has no open part: a small
 *      closed mesh keeps its inside however thin;
 *    - every 2 x 2 x 2 block whose only voxels are two opposite corners (two sheets touching at
 *      one cube corner, the complement passing round it) gets one of its six empty voxels (the
 *      lowest key): that hexagon of empty voxels bounds a disk a voxel wide, never a tunnel of
 *      a resolved surface.
 *    The three rules are applied together to one state, and repeated until none applies.
 * 4. Thinning. The band and the filled voxels are removed again one at a time, farthest from S
 *    first (filled voxels, then band voxels by distance to their nearest triangle, ties by
 *    key), whenever the voxel is simple (digSimplePoint.h): a homotopic thinning, so the
 *    result has exactly the topology of the set after step 3. The naive and jump voxels are
 *    never removed. What stays are the topology voxels, all within the band or next to it.
 *
 * Guarantee, and its condition: the result's B0, B1, B2 and complement components are those of
 * the set after step 3, exactly, and that set has the surface's when the lattice resolves the
 * mesh: every wall, gap, tube and hole of the solid and of the space around it is at least 4
 * voxels across. Sharp creases and corners are not a condition: the band fills a thin wedge,
 * and step 3 opens or fills what the lattice makes of its tip. Measured (TestTopologyRepair):
 * 645 of 645 resolved cases right (convex polyhedra, poses of genus 1-3 handlebodies, grooved
 * boxes of 20-90 degrees, block shapes); below 4 voxels 177 of 245 still right, most of the rest
 * solids thinner than 2 voxels whose inside holds no voxel the surface does not take.
 * GracefulRepair checks every result against the mesh's own topology (dig::MeshTopology) and
 * reports TopologyPreserved.
 *
 * @sa vtkGracefulRepair
 */
#ifndef digTopologyRepair_h
#define digTopologyRepair_h

#include "DIGFiltersModule.h"
#include "digProgressHooks.h"
#include "digTriangleSoup.h"
#include "digVoxelSet.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace dig
{

struct TopologyRepairStatistics
{
  std::size_t ZoneTiles = 0;      ///< 8^3 tiles that hold zone voxels
  std::size_t ZoneVoxels = 0;     ///< voxels of the zone, empty or not
  std::size_t BandVoxels = 0;     ///< supercover voxels of the zone beyond the surface voxels
  std::size_t FilledVoxels = 0;   ///< empty zone voxels in no empty 2 x 2 x 2 block, filled
  std::size_t PinchVoxels = 0;    ///< added where two voxels met at one corner only
  std::size_t TopologyVoxels = 0; ///< kept after the thinning
};

class DIGFILTERS_EXPORT TopologyRepairer
{
public:
  /// The band holds the zone voxels whose centre lies within this distance of a triangle. At
  /// 1/2 (the least that keeps the band 6-separating: a 6-step between two voxels farther than
  /// 1/2 from the surface cannot cross it) every band voxel's cube meets the surface.
  double BandRadius = 0.5;

  /**
   * `surface` is N(S) with the jump voxels (sorted, as GracefulRepairer makes it); `added`
   * receives the topology voxels (sorted, label TopologySteinerLabel, TriangleId the nearest
   * triangle whose cube test put them in the band, or a neighbor's for filled voxels). Returns
   * false when aborted.
   */
  bool Execute(const TriangleSoup& soup, const VoxelSet& surface, VoxelSet& added,
    TopologyRepairStatistics& statistics, const ProgressHooks& hooks = {}) const;

  /// The orientation class (2 * functional axis + 1 when the outward normal points along +axis)
  /// of every triangle; 255 for degenerate ones.
  static std::vector<std::uint8_t> OrientationClasses(const TriangleSoup& soup);
};

} // namespace dig

#endif
