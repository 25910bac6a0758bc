// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digTriangleRaster.h
 * @brief Lattice columns of a triangle in scaled space: the one raster both NaiveVoxelizer and
 * GracefulRepairer use.
 *
 * Rules (Documentation/Design.md section 3), fixed here once:
 * - The triangle's vertices are put in lexicographic (x, y, z) order before anything is
 *   computed, so the voxels of a triangle do not depend on its vertex order or orientation, and
 *   two triangles sharing an edge evaluate that edge with bit-identical arithmetic.
 * - Functional axis: the axis of the largest |component| of the normal; ties go to the lowest
 *   axis index.
 * - Column test: a lattice point (u, v) of the coordinate plane orthogonal to an axis is in the
 *   triangle's projection when all three edge functions are >= 0 (closed test: points on an
 *   edge or a vertex belong to every triangle that has that edge or vertex).
 * - Height rounding: the voxel of a column is floor(w + 1/2), w the height of the triangle's
 *   plane over the column; a height exactly half-way between two lattice points goes to the
 *   upper one.
 */
#ifndef digTriangleRaster_h
#define digTriangleRaster_h

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>

namespace dig
{

using Point3 = std::array<double, 3>;

/// floor(x) as an integer, exactly, without a call into libm (baseline x86-64 has no rounding
/// instruction, so std::floor is a function call): truncation, moved down for negative
/// non-integers. Values beyond 2^52 in magnitude (integers already) go through std::floor.
inline std::int64_t FloorToInteger(double x)
{
  if (!(std::fabs(x) < 4503599627370496.0))
  {
    return std::int64_t(std::floor(x));
  }
  const std::int64_t t = std::int64_t(x);
  return t - (double(t) > x ? 1 : 0);
}
/// ceil(x) as an integer, exactly (see FloorToInteger).
inline std::int64_t CeilToInteger(double x)
{
  return -FloorToInteger(-x);
}

/// The rounding rule of the naive model: nearest lattice coordinate, half-way goes up.
inline std::int32_t RoundToLattice(double w)
{
  return std::int32_t(FloorToInteger(w + 0.5));
}

/// The two coordinate axes of the plane orthogonal to `axis`, lower index first.
inline std::array<int, 2> PlaneAxes(int axis)
{
  return axis == 0 ? std::array<int, 2>{ { 1, 2 } }
                   : (axis == 1 ? std::array<int, 2>{ { 0, 2 } } : std::array<int, 2>{ { 0, 1 } });
}

/// A triangle of scaled space in canonical vertex order.
struct CanonicalTriangle
{
  std::array<Point3, 3> P;
  Point3 Normal{ { 0, 0, 0 } }; ///< (P1 - P0) x (P2 - P0), in canonical order.
  int FunctionalAxis = 0;
  bool Degenerate = true; ///< zero area (or not finite)

  CanonicalTriangle() = default;
  CanonicalTriangle(const Point3& a, const Point3& b, const Point3& c)
  {
    this->P = { a, b, c };
    // Lexicographic order by a three-element sorting network (std::sort costs more here).
    if (P[1] < P[0])
    {
      std::swap(P[0], P[1]);
    }
    if (P[2] < P[1])
    {
      std::swap(P[1], P[2]);
    }
    if (P[1] < P[0])
    {
      std::swap(P[0], P[1]);
    }
    const Point3 e1{ { P[1][0] - P[0][0], P[1][1] - P[0][1], P[1][2] - P[0][2] } };
    const Point3 e2{ { P[2][0] - P[0][0], P[2][1] - P[0][1], P[2][2] - P[0][2] } };
    this->Normal = { { e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
      e1[0] * e2[1] - e1[1] * e2[0] } };
    const double ax = std::fabs(Normal[0]), ay = std::fabs(Normal[1]), az = std::fabs(Normal[2]);
    this->FunctionalAxis = (ax >= ay && ax >= az) ? 0 : (ay >= az ? 1 : 2);
    const double largest = std::max(ax, std::max(ay, az));
    this->Degenerate = !(largest > 0.0) || !std::isfinite(largest);
  }

  /// Edge function of the canonical edge (Pa, Pb), a < b, at (u, v) in the plane of `axes`.
  double Edge(int a, int b, const std::array<int, 2>& axes, double u, double v) const
  {
    const int i = axes[0], j = axes[1];
    return (P[b][i] - P[a][i]) * (v - P[a][j]) - (P[b][j] - P[a][j]) * (u - P[a][i]);
  }

  /**
   * Calls visit(u, v, height) for every lattice point (u, v) of the plane orthogonal to `axis`
   * (u along PlaneAxes(axis)[0], v along [1]) inside the closed projection of the triangle,
   * with the height of the triangle's plane over it along `axis`. Nothing is visited when the
   * projection on that plane has zero area.
   */
  template <typename Visitor>
  void ForEachColumn(int axis, Visitor&& visit) const
  {
    const double s = this->ProjectionSign(axis);
    if (s == 0.0)
    {
      return;
    }
    const std::array<int, 2> axes = PlaneAxes(axis);
    const int iu = axes[0], iv = axes[1];
    const auto [minW, maxW] = this->Range(axis);
    const auto [minU, maxU] = this->Range(iu);
    const auto [minV, maxV] = this->Range(iv);
    const std::int64_t firstU = CeilToInteger(minU);
    const std::int64_t lastU = FloorToInteger(maxU);
    const std::int64_t firstV = CeilToInteger(minV);
    const std::int64_t lastV = FloorToInteger(maxV);
    if (lastU - firstU <= 1 && lastV - firstV <= 1)
    {
      // A small triangle (most of a fine mesh's): its at most 2 x 2 candidate columns go
      // straight to the exact closed test, without the row spans below.
      for (std::int64_t u = firstU; u <= lastU; ++u)
      {
        for (std::int64_t v = firstV; v <= lastV; ++v)
        {
          const double du = double(u), dv = double(v);
          if (this->InsideProjection(axes, s, du, dv))
          {
            visit(u, v, this->HeightInRange(axis, du, dv, minW, maxW));
          }
        }
      }
      return;
    }
    static const int edges[3][2] = { { 0, 1 }, { 1, 2 }, { 0, 2 } };
    for (std::int64_t u = firstU; u <= lastU; ++u)
    {
      // Span of the row from the edges it crosses; widened by one on each side and then decided
      // by the exact closed test, so rounding in the span never drops or adds a column.
      double lo = maxV, hi = minV;
      for (const auto& e : edges)
      {
        const Point3& a = P[e[0]];
        const Point3& b = P[e[1]];
        const double ua = a[iu], ub = b[iu];
        if (double(u) < std::min(ua, ub) || double(u) > std::max(ua, ub))
        {
          continue;
        }
        if (ua == ub)
        {
          lo = std::min(lo, std::min(a[iv], b[iv]));
          hi = std::max(hi, std::max(a[iv], b[iv]));
        }
        else
        {
          const double t = (double(u) - ua) / (ub - ua);
          const double v = a[iv] + t * (b[iv] - a[iv]);
          lo = std::min(lo, v);
          hi = std::max(hi, v);
        }
      }
      if (lo > hi)
      {
        continue;
      }
      // The inside columns of the row are one run: for a fixed u each computed edge function is
      // monotone in v (a difference, a product and a difference, each rounded monotonically),
      // so each test holds on a half-line of v. The exact test finds the run's two ends; the
      // columns between them pass it too.
      const double du = double(u);
      std::int64_t vFirst = std::max(firstV, CeilToInteger(lo) - 1);
      std::int64_t vLast = std::min(lastV, FloorToInteger(hi) + 1);
      while (vFirst <= vLast && !this->InsideProjection(axes, s, du, double(vFirst)))
      {
        ++vFirst;
      }
      while (vLast > vFirst && !this->InsideProjection(axes, s, du, double(vLast)))
      {
        --vLast;
      }
      for (std::int64_t v = vFirst; v <= vLast; ++v)
      {
        visit(u, v, this->HeightInRange(axis, du, double(v), minW, maxW));
      }
    }
  }

  /**
   * Orientation of the triangle's projection on the plane orthogonal to `axis` (+1 or -1), or 0
   * when that projection has zero area (or the triangle is degenerate): the `s` of
   * InsideProjection.
   */
  double ProjectionSign(int axis) const
  {
    if (this->Degenerate || this->Normal[axis] == 0.0)
    {
      return 0.0;
    }
    const std::array<int, 2> axes = PlaneAxes(axis);
    const double orientation = this->Edge(0, 1, axes, P[2][axes[0]], P[2][axes[1]]);
    return orientation > 0.0 ? 1.0 : (orientation < 0.0 ? -1.0 : 0.0);
  }

  /// The closed column test: (u, v) inside or on the boundary of the projection whose
  /// orientation is `s`. The edge (P0, P2) runs against the cycle.
  bool InsideProjection(const std::array<int, 2>& axes, double s, double u, double v) const
  {
    return s * this->Edge(0, 1, axes, u, v) >= 0.0 && s * this->Edge(1, 2, axes, u, v) >= 0.0 &&
      -s * this->Edge(0, 2, axes, u, v) >= 0.0;
  }

  /// Smallest and largest vertex coordinate along `axis`.
  std::array<double, 2> Range(int axis) const
  {
    return { { std::min(P[0][axis], std::min(P[1][axis], P[2][axis])),
      std::max(P[0][axis], std::max(P[1][axis], P[2][axis])) } };
  }

  /// PlaneHeight clamped to [minW, maxW], the triangle's range along `axis`: inside the
  /// projection the true height lies in that range, and clamping keeps nearly parallel
  /// projections (tiny Normal[axis]) in it too.
  double HeightInRange(int axis, double u, double v, double minW, double maxW) const
  {
    return std::min(maxW, std::max(minW, this->PlaneHeight(axis, u, v)));
  }

  /// Whether voxel c belongs to N(t), decided with the arithmetic of ForEachNaiveVoxel.
  /// `functionalSign` is ProjectionSign(FunctionalAxis).
  bool IsNaiveVoxel(const std::array<std::int64_t, 3>& c, double functionalSign) const
  {
    const int w = this->FunctionalAxis;
    const std::array<int, 2> axes = PlaneAxes(w);
    const double u = double(c[axes[0]]), v = double(c[axes[1]]);
    if (functionalSign == 0.0 || !this->InsideProjection(axes, functionalSign, u, v))
    {
      return false;
    }
    const std::array<double, 2> range = this->Range(w);
    return RoundToLattice(this->HeightInRange(w, u, v, range[0], range[1])) == c[w];
  }

  /// Calls visit(x, y, z) for every voxel of the naive triangle N(t).
  template <typename Visitor>
  void ForEachNaiveVoxel(Visitor&& visit) const
  {
    const int w = this->FunctionalAxis;
    const std::array<int, 2> axes = PlaneAxes(w);
    this->ForEachColumn(w, [&](std::int64_t u, std::int64_t v, double height) {
      std::array<std::int64_t, 3> c;
      c[axes[0]] = u;
      c[axes[1]] = v;
      c[w] = RoundToLattice(height);
      visit(c);
    });
  }

  /// Height along `axis` of the triangle's plane over (u, v) of the plane orthogonal to it.
  /// Requires Normal[axis] != 0.
  double PlaneHeight(int axis, double u, double v) const
  {
    const std::array<int, 2> axes = PlaneAxes(axis);
    return P[0][axis] -
      (Normal[axes[0]] * (u - P[0][axes[0]]) + Normal[axes[1]] * (v - P[0][axes[1]])) /
      Normal[axis];
  }
};

/**
 * False only when the triangle (a, b, c), in any vertex order, is not degenerate and its
 * projection on its functional plane holds no lattice point, so that N(t) is empty: the cheap
 * test CollectVoxels runs before it builds the canonical triangle. Axes whose normal component
 * ties the largest within rounding are all tried, so the canonical triangle's choice is among
 * them.
 */
struct MayHaveNaiveColumn
{
  bool operator()(const Point3& a, const Point3& b, const Point3& c) const;
};

inline bool MayHaveNaiveColumn::operator()(const Point3& a, const Point3& b, const Point3& c) const
{
  const double e1[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double e2[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const double n[3] = { std::fabs(e1[1] * e2[2] - e1[2] * e2[1]),
    std::fabs(e1[2] * e2[0] - e1[0] * e2[2]), std::fabs(e1[0] * e2[1] - e1[1] * e2[0]) };
  const double largest = std::max(n[0], std::max(n[1], n[2]));
  if (!(largest > 0.0) || !std::isfinite(largest))
  {
    return true; // degenerate: CollectVoxels counts it
  }
  // Some integer lies in [lo, hi] exactly when floor(hi) >= lo.
  auto holdsLatticePoint = [&](int axis) {
    for (const int k : { (axis + 1) % 3, (axis + 2) % 3 })
    {
      const double lo = std::min(a[k], std::min(b[k], c[k]));
      const double hi = std::max(a[k], std::max(b[k], c[k]));
      if (double(FloorToInteger(hi)) < lo)
      {
        return false;
      }
    }
    return true;
  };
  for (int axis = 0; axis < 3; ++axis)
  {
    if (n[axis] >= (1.0 - 1e-9) * largest && holdsLatticePoint(axis))
    {
      return true;
    }
  }
  return false;
}

/**
 * Does the closed cube of half size `half` centred at `centre` meet the closed triangle P? The
 * separating axis test (the cube's 3 axes, the triangle's normal, the 9 edge cross products);
 * touching counts as meeting.
 */
inline bool TriangleMeetsCube(const std::array<Point3, 3>& P, const Point3& centre, double half)
{
  Point3 v[3];
  for (int i = 0; i < 3; ++i)
  {
    for (int a = 0; a < 3; ++a)
    {
      v[i][a] = P[i][a] - centre[a];
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    const double lo = std::min(v[0][a], std::min(v[1][a], v[2][a]));
    const double hi = std::max(v[0][a], std::max(v[1][a], v[2][a]));
    if (lo > half || hi < -half)
    {
      return false;
    }
  }
  const Point3 e[3] = { { { v[1][0] - v[0][0], v[1][1] - v[0][1], v[1][2] - v[0][2] } },
    { { v[2][0] - v[1][0], v[2][1] - v[1][1], v[2][2] - v[1][2] } },
    { { v[0][0] - v[2][0], v[0][1] - v[2][1], v[0][2] - v[2][2] } } };
  auto separates = [&](const Point3& axis) {
    const double p0 = axis[0] * v[0][0] + axis[1] * v[0][1] + axis[2] * v[0][2];
    const double p1 = axis[0] * v[1][0] + axis[1] * v[1][1] + axis[2] * v[1][2];
    const double p2 = axis[0] * v[2][0] + axis[1] * v[2][1] + axis[2] * v[2][2];
    const double r = half * (std::fabs(axis[0]) + std::fabs(axis[1]) + std::fabs(axis[2]));
    return std::min(p0, std::min(p1, p2)) > r || std::max(p0, std::max(p1, p2)) < -r;
  };
  const Point3 normal{ { e[0][1] * e[1][2] - e[0][2] * e[1][1],
    e[0][2] * e[1][0] - e[0][0] * e[1][2], e[0][0] * e[1][1] - e[0][1] * e[1][0] } };
  if (separates(normal))
  {
    return false;
  }
  for (int i = 0; i < 3; ++i)
  {
    // Cross products of the cube's axes with the edge: (1,0,0) x e, (0,1,0) x e, (0,0,1) x e.
    if (separates({ { 0.0, -e[i][2], e[i][1] } }) || separates({ { e[i][2], 0.0, -e[i][0] } }) ||
      separates({ { -e[i][1], e[i][0], 0.0 } }))
    {
      return false;
    }
  }
  return true;
}

/// Euclidean distance from point q to the closed triangle P (closest point by Voronoi regions).
inline double DistanceToTriangle(const std::array<Point3, 3>& P, const Point3& q)
{
  auto sub = [](const Point3& a, const Point3& b) {
    return Point3{ { a[0] - b[0], a[1] - b[1], a[2] - b[2] } };
  };
  auto dot = [](const Point3& a, const Point3& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  };
  const Point3 ab = sub(P[1], P[0]), ac = sub(P[2], P[0]), ap = sub(q, P[0]);
  auto distanceTo = [&](const Point3& c) {
    const Point3 d = sub(q, c);
    return std::sqrt(dot(d, d));
  };
  auto along = [](const Point3& a, const Point3& d, double t) {
    return Point3{ { a[0] + t * d[0], a[1] + t * d[1], a[2] + t * d[2] } };
  };
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0)
  {
    return distanceTo(P[0]);
  }
  const Point3 bp = sub(q, P[1]);
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3)
  {
    return distanceTo(P[1]);
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
  {
    return distanceTo(along(P[0], ab, d1 / (d1 - d3)));
  }
  const Point3 cp = sub(q, P[2]);
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6)
  {
    return distanceTo(P[2]);
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
  {
    return distanceTo(along(P[0], ac, d2 / (d2 - d6)));
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
  {
    return distanceTo(along(P[1], sub(P[2], P[1]), (d4 - d3) / ((d4 - d3) + (d5 - d6))));
  }
  const double denominator = 1.0 / (va + vb + vc);
  const double v = vb * denominator, w = vc * denominator;
  return distanceTo(Point3{ { P[0][0] + ab[0] * v + ac[0] * w, P[0][1] + ab[1] * v + ac[1] * w,
    P[0][2] + ab[2] * v + ac[2] * w } });
}

} // namespace dig

#endif
