// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digRegionLocator.h
 * @brief Which region of space, among those a closed mesh bounds, holds a point.
 *
 * The closed shells of an embedded mesh cut space into regions; a point's region is named by
 * the shells that enclose it, i.e. those that a ray from the point crosses an odd number of
 * times. The ray goes along +x from the point moved by (0, e, e^2) for an infinitesimal e
 * (simulation of simplicity): on a shared edge or vertex of the yz-projection exactly one of
 * the triangles there contains the moved point, because both triangles evaluate an edge from
 * its lexicographically lower endpoint with the same arithmetic. Triangles whose projection on
 * the yz-plane has no area are never crossed. Points on the mesh itself are not meaningful
 * queries.
 */
#ifndef digRegionLocator_h
#define digRegionLocator_h

#include "DIGFiltersModule.h"
#include "digTriangleRaster.h"

#include <cstdint>
#include <vector>

namespace dig
{

struct TriangleSoup;

class DIGFILTERS_EXPORT RegionLocator
{
public:
  /// `shellOfTriangle`: per soup triangle its shell (e.g. MeshTopology's component), -1 to
  /// leave the triangle out.
  RegionLocator(const TriangleSoup& soup, const std::vector<std::int32_t>& shellOfTriangle);

  /// The shells enclosing p, in increasing order (empty: the unbounded region).
  std::vector<std::int32_t> EnclosingShells(const Point3& p) const;

private:
  const TriangleSoup& Soup;
  const std::vector<std::int32_t>& ShellOfTriangle;
  double Origin[2] = { 0, 0 };
  double BinSize = 1;
  std::int64_t Bins[2] = { 0, 0 };
  std::vector<std::uint32_t> BinStart; ///< triangles of bin b: BinTriangles[BinStart[b] ..]
  std::vector<std::uint32_t> BinTriangles;
};

} // namespace dig

#endif
