// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digGracefulRepair.h
 * @brief N(S) plus the Steiner voxels that make it a well-formed surface with the mesh's
 * topology.
 *
 * Two kinds of Steiner voxel, both inside the supercover of the triangle that causes them:
 * - Jump voxels (paper, section 3; label SteinerLabel): inside one naive triangle N(t), two
 *   voxels p, q whose columns on F(t) are diagonal neighbors but whose functional coordinates
 *   differ by 2 form a jump. One Steiner voxel at the middle height is added on the column of p
 *   (a tandem with p, 0-adjacent to q) or on the column of q; the one whose centre is nearer the
 *   triangle's plane along the functional axis wins, ties going to the column of p, p being the
 *   voxel with the lower first plane coordinate. Both candidates always meet the triangle: the
 *   triangle's point over the shared column corner lies in both cubes.
 * - Topology voxels (label TopologySteinerLabel): where triangles of different orientation
 *   meet, the voxels a homotopic thinning of a supercover band keeps so that the set has the
 *   surface's topology: no 6-tunnel, no false cavity, no false handle (digTopologyRepair.h,
 *   which states the guarantee and its condition).
 *
 * @sa vtkGracefulRepair
 */
#ifndef digGracefulRepair_h
#define digGracefulRepair_h

#include "DIGFiltersModule.h"
#include "digProgressHooks.h"
#include "digTopologyRepair.h"
#include "digTriangleRaster.h"
#include "digTriangleSoup.h"
#include "digVoxelSet.h"

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace dig
{

struct GracefulRepairStatistics
{
  std::size_t NaiveVoxels = 0;
  std::size_t Jumps = 0;             ///< jumps found, summed over triangles
  std::size_t JumpSteinerVoxels = 0; ///< jump voxels that are no naive voxel
  TopologyRepairStatistics Topology; ///< the topology voxels and how they came about
  std::size_t TopologySteinerVoxels() const { return this->Topology.TopologyVoxels; }
  std::size_t SteinerVoxels() const
  {
    return this->JumpSteinerVoxels + this->TopologySteinerVoxels();
  }
};

class DIGFILTERS_EXPORT GracefulRepairer
{
public:
  bool RepairJumps = true;
  /// Add the topology voxels (digTopologyRepair.h); the property keeps its first name, from
  /// when it closed the 6-tunnels only.
  bool CloseTunnels = true;

  /// Fills `output` with N(S), the jump voxels (label SteinerLabel; TriangleId the lowest id of
  /// the triangles whose jump made them) and the topology voxels (TopologySteinerLabel). False
  /// when aborted.
  bool Execute(const TriangleSoup& soup, VoxelSet& output, GracefulRepairStatistics& statistics,
    const ProgressHooks& hooks = {}) const;

  /**
   * The same result as Execute, from `naive` = N(S) of the same soup (NaiveVoxelizer's output,
   * e.g. read from NaiveVoxelize's output; only its naive voxels are used): only the Steiner
   * candidates are produced and sorted, and merged into the naive list. The caller is
   * responsible for `naive` and `soup` belonging together.
   */
  bool Repair(const TriangleSoup& soup, const VoxelSet& naive, VoxelSet& output,
    GracefulRepairStatistics& statistics, const ProgressHooks& hooks = {}) const;

  /**
   * Calls visit(steinerVoxel, p, q) for every jump (p, q) of the naive triangle, with the
   * Steiner voxel the rule above picks. `scratch` is reused between calls.
   */
  template <typename Visitor>
  static void ForEachJump(
    const CanonicalTriangle& triangle, std::vector<std::int32_t>& scratch, Visitor&& visit);
};

template <typename Visitor>
void GracefulRepairer::ForEachJump(
  const CanonicalTriangle& triangle, std::vector<std::int32_t>& scratch, Visitor&& visit)
{
  const int w = triangle.FunctionalAxis;
  const std::array<int, 2> axes = PlaneAxes(w);
  // Diagonal columns differ in plane height by at most (|n_u| + |n_v|) / |n_w|: at most 1, no
  // rounded height differs by 2 (the margin covers rounding in the heights).
  const Point3& n = triangle.Normal;
  if (std::fabs(n[axes[0]]) + std::fabs(n[axes[1]]) < (1.0 - 1e-9) * std::fabs(n[w]))
  {
    return;
  }
  const std::array<double, 2> rangeU = triangle.Range(axes[0]), rangeV = triangle.Range(axes[1]);
  const std::int64_t u0 = CeilToInteger(rangeU[0]), v0 = CeilToInteger(rangeV[0]);
  const std::int64_t nu = FloorToInteger(rangeU[1]) - u0 + 1;
  const std::int64_t nv = FloorToInteger(rangeV[1]) - v0 + 1;
  if (nu <= 0 || nv <= 0)
  {
    return;
  }
  // Heights of the naive voxels per column of the triangle's bounding box.
  constexpr std::int32_t none = std::numeric_limits<std::int32_t>::min();
  scratch.assign(std::size_t(nu * nv), none);
  triangle.ForEachColumn(w, [&](std::int64_t u, std::int64_t v, double height) {
    scratch[std::size_t((u - u0) * nv + (v - v0))] = RoundToLattice(height);
  });
  for (std::int64_t iu = 0; iu + 1 < nu; ++iu)
  {
    for (std::int64_t iv = 0; iv < nv; ++iv)
    {
      const std::int32_t hp = scratch[std::size_t(iu * nv + iv)];
      if (hp == none)
      {
        continue;
      }
      for (int dv = -1; dv <= 1; dv += 2)
      {
        if (iv + dv < 0 || iv + dv >= nv)
        {
          continue;
        }
        const std::int32_t hq = scratch[std::size_t((iu + 1) * nv + iv + dv)];
        if (hq == none || (hq - hp != 2 && hp - hq != 2))
        {
          continue;
        }
        const std::int32_t middle = (hp + hq) / 2;
        std::array<std::int64_t, 3> p, q;
        p[axes[0]] = u0 + iu;
        p[axes[1]] = v0 + iv;
        p[w] = hp;
        q[axes[0]] = u0 + iu + 1;
        q[axes[1]] = v0 + iv + dv;
        q[w] = hq;
        const double offP =
          std::fabs(triangle.PlaneHeight(w, double(p[axes[0]]), double(p[axes[1]])) - middle);
        const double offQ =
          std::fabs(triangle.PlaneHeight(w, double(q[axes[0]]), double(q[axes[1]])) - middle);
        std::array<std::int64_t, 3> steiner = offP <= offQ ? p : q;
        steiner[w] = middle;
        visit(steiner, p, q);
      }
    }
  }
}

} // namespace dig

#endif
