// SPDX-License-Identifier: BSD-3-Clause
#include "digHandleShapes.h"

#include "digTestMeshes.h"

#include <vtkNew.h>
#include <vtkPoints.h>

#include <algorithm>
#include <cmath>

namespace digtest
{
namespace
{
using Vec = std::array<double, 3>;

double Length(const Vec& v)
{
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

/// Polynomial smooth minimum (blend width k): the union of two solids without a crease.
double SmoothMin(double a, double b, double k)
{
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * k * 0.25;
}

double SmoothMax(double a, double b, double k)
{
  return -SmoothMin(-a, -b, k);
}

/// Signed distance to a torus of centre c, unit axis `axis`, radii R (core) and r (tube).
double Torus(double x, double y, double z, const Vec& c, const Vec& axis, double R, double r)
{
  const Vec p{ { x - c[0], y - c[1], z - c[2] } };
  const double h = p[0] * axis[0] + p[1] * axis[1] + p[2] * axis[2];
  const Vec q{ { p[0] - h * axis[0], p[1] - h * axis[1], p[2] - h * axis[2] } };
  return std::hypot(Length(q) - R, h) - r;
}

/// An ellipsoid's implicit function, scaled to be about a distance near the surface.
double Ellipsoid(double x, double y, double z, const Vec& radii)
{
  const double k0 = Length({ { x / radii[0], y / radii[1], z / radii[2] } });
  const double k1 =
    Length({ { x / (radii[0] * radii[0]), y / (radii[1] * radii[1]), z / (radii[2] * radii[2]) } });
  return k1 > 0 ? k0 * (k0 - 1.0) / k1 : -std::min({ radii[0], radii[1], radii[2] });
}

/// Signed distance to the capsule of radius r around the segment a-b.
double Capsule(double x, double y, double z, const Vec& a, const Vec& b, double r)
{
  const Vec ab{ { b[0] - a[0], b[1] - a[1], b[2] - a[2] } };
  const Vec ap{ { x - a[0], y - a[1], z - a[2] } };
  const double t = std::clamp((ap[0] * ab[0] + ap[1] * ab[1] + ap[2] * ab[2]) /
      (ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2]),
    0.0, 1.0);
  return Length({ { ap[0] - t * ab[0], ap[1] - t * ab[1], ap[2] - t * ab[2] } }) - r;
}

/// The shape `name` of known `genus`: the zero set of `f` meshed with spacing 0.025 in the box
/// [-half, half], with its seed points.
HandleShape ImplicitShape(const std::string& name, const SignedFunction& f, const Vec& half,
  int genus, const std::vector<Vec>& seedPoints)
{
  const double bounds[6] = { -half[0], half[0], -half[1], half[1], -half[2], half[2] };
  HandleShape shape;
  shape.Name = name;
  shape.Mesh = ExtractClosedIsosurface(f, bounds, 0.025);
  shape.Genus = genus;
  shape.SeedPoints = seedPoints;
  return shape;
}
} // namespace

HandleShape MakeTwoHandlesSideBySide()
{
  // Thick handles in the xz-plane (axis y) on the body's +x flank, their tubes 0.12 apart: the
  // shape on which one edge per pair of touching nodes missed a handle from most seeds.
  const Vec body{ { 0.9, 0.75, 1.1 } };
  const double R = 0.45, r = 0.2, offset = 0.26;
  auto f = [=](double x, double y, double z) {
    double d = Ellipsoid(x, y, z, body);
    for (double side : { -1.0, 1.0 })
    {
      d =
        SmoothMin(d, Torus(x, y, z, { { 0.85, side * offset, 0.0 } }, { { 0, 1, 0 } }, R, r), 0.08);
    }
    return d;
  };
  return ImplicitShape("side-by-side", f, { { 1.65, 1.0, 1.35 } }, 2,
    { { { 0.85 + R, offset, 0.0 } }, { { 0.85 + R, -offset, 0.0 } }, { { -body[0], 0.0, 0.0 } },
      { { 0.0, 0.0, body[2] } } });
}

HandleShape MakeDoubleTorus()
{
  HandleShape shape;
  shape.Name = "double-torus";
  shape.Mesh = MakeMultiTorus(2, 128);
  shape.Genus = 2;
  // MakeMultiTorus(2): tori of R 0.7, r 0.3 centred at x = -0.9 and 0.9, axis z; their tubes
  // fuse across x = 0 for |y| < 0.436. Points of the plane x = 0: equidistant from both holes.
  shape.SeedPoints = { { { 0.0, -0.436, 0.0 } }, { { 0.0, 0.436, 0.0 } }, { { 0.0, 0.0, 0.3 } },
    { { 0.0, 0.0, -0.3 } }, { { 0.9 + 1.0, 0.0, 0.0 } } };
  return shape;
}

HandleShape MakePretzel()
{
  // A disk of radius 1.2 thickened by 0.3, three holes of radius 0.3 at radius 0.75.
  const double pi = std::acos(-1.0);
  auto f = [=](double x, double y, double z) {
    const double disk = std::hypot(std::max(std::hypot(x, y) - 1.2, 0.0), z) - 0.3;
    double holes = 1e9;
    for (int i = 0; i < 3; ++i)
    {
      const double a = pi / 2 + 2 * pi * i / 3;
      holes = std::min(holes, std::hypot(x - 0.75 * std::cos(a), y - 0.75 * std::sin(a)) - 0.3);
    }
    return SmoothMax(disk, -holes, 0.12);
  };
  // Seeds between two holes (on the bar they share) and on the outer rim beside one.
  return ImplicitShape("pretzel", f, { { 1.6, 1.6, 0.45 } }, 3,
    { { { 0.0, -0.375, 0.3 } }, { { 0.0, 1.5, 0.0 } }, { { 0.0, 0.0, -0.3 } } });
}

HandleShape MakeGenusFourBody()
{
  // Four handles, each a torus centred on the body's surface, its ring through the normal.
  const Vec body{ { 1.2, 0.8, 0.8 } };
  struct Handle
  {
    Vec Centre, Axis;
    double R, r;
  };
  const std::vector<Handle> handles = {
    { { { 0.0, 0.0, 0.8 } }, { { 0, 1, 0 } }, 0.55, 0.14 },  // large, on top
    { { { 1.2, 0.0, 0.0 } }, { { 0, 0, 1 } }, 0.3, 0.1 },    // small, at +x
    { { { -1.2, 0.0, 0.0 } }, { { 0, 1, 0 } }, 0.42, 0.13 }, // medium, at -x
    { { { 0.0, -0.8, 0.0 } }, { { 1, 0, 0 } }, 0.36, 0.17 }, // thick, at -y
  };
  auto f = [=](double x, double y, double z) {
    double d = Ellipsoid(x, y, z, body);
    for (const Handle& h : handles)
    {
      d = SmoothMin(d, Torus(x, y, z, h.Centre, h.Axis, h.R, h.r), 0.06);
    }
    return d;
  };
  return ImplicitShape("genus-four", f, { { 1.75, 1.45, 1.6 } }, 4,
    { { { 0.0, 0.0, 0.8 + 0.55 } }, { { 1.2 + 0.3, 0.0, 0.0 } }, { { 0.0, -0.8 - 0.36, 0.0 } },
      { { 0.0, 0.8, 0.0 } } });
}

HandleShape MakeShortHandleMug()
{
  // A solid rounded cylinder (radius 0.8, height 2) and a short thick handle at +x whose hole
  // (radius 0.25) stands 0.1 off the body.
  auto f = [](double x, double y, double z) {
    const double rho = std::hypot(x, y);
    const double a = rho - 0.7, b = std::abs(z) - 0.9;
    const double cup =
      std::hypot(std::max(a, 0.0), std::max(b, 0.0)) + std::min(std::max(a, b), 0.0) - 0.1;
    return SmoothMin(cup, Torus(x, y, z, { { 1.15, 0.0, 0.0 } }, { { 0, 1, 0 } }, 0.45, 0.2), 0.05);
  };
  return ImplicitShape("short-mug", f, { { 1.95, 1.0, 1.15 } }, 1,
    { { { 1.15 + 0.65, 0.0, 0.0 } }, { { 1.15, 0.0, 0.65 } }, { { -0.8, 0.0, 0.0 } },
      { { 0.0, 0.0, 1.0 } } });
}

HandleShape MakeImplicitTorus()
{
  auto f = [](double x, double y, double z) {
    return Torus(x, y, z, { { 0, 0, 0 } }, { { 0, 0, 1 } }, 1.0, 0.4);
  };
  HandleShape shape = ImplicitShape("torus", f, { { 1.5, 1.5, 0.55 } }, 1,
    { { { 1.4, 0.0, 0.0 } }, { { 0.6, 0.0, 0.0 } }, { { 0.0, 1.0, 0.4 } } });
  shape.HoleAxis = { { 0, 0, 1 } };
  shape.CoreRadius = 1.0;
  return shape;
}

HandleShape MakeTwoArmedBody()
{
  const Vec body{ { 0.6, 0.6, 0.9 } };
  auto f = [=](double x, double y, double z) {
    double d = Ellipsoid(x, y, z, body);
    d = SmoothMin(d, Capsule(x, y, z, { { 0.3, 0, 0.2 } }, { { 1.5, 0, 0.6 } }, 0.18), 0.1);
    d = SmoothMin(d, Capsule(x, y, z, { { -0.3, 0, 0.2 } }, { { -1.5, 0, 0.6 } }, 0.18), 0.1);
    return d;
  };
  return ImplicitShape("two-armed", f, { { 1.8, 0.75, 1.05 } }, 0,
    { { { 0.0, 0.0, -0.9 } }, { { 0.0, 0.0, 0.9 } }, { { 1.68, 0.0, 0.6 } },
      { { 0.0, 0.6, 0.0 } } });
}

std::vector<HandleShape> HandleTestShapes()
{
  return { MakeTwoHandlesSideBySide(), MakeDoubleTorus(), MakePretzel(), MakeGenusFourBody(),
    MakeShortHandleMug() };
}

HandleShape Rotated(const HandleShape& shape, unsigned seed)
{
  HandleShape turned = shape;
  if (seed == 0)
  {
    return turned; // turn 0: the shape as made
  }
  turned.Mesh = Rotate(shape.Mesh, seed);
  // The seed points and the hole frame as points of a second mesh under the same rotation.
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const auto& p : shape.SeedPoints)
  {
    points->InsertNextPoint(p.data());
  }
  points->InsertNextPoint(shape.HoleCentre.data());
  points->InsertNextPoint(shape.HoleCentre[0] + shape.HoleAxis[0],
    shape.HoleCentre[1] + shape.HoleAxis[1], shape.HoleCentre[2] + shape.HoleAxis[2]);
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  auto moved = Rotate(cloud, seed);
  for (std::size_t i = 0; i < shape.SeedPoints.size(); ++i)
  {
    moved->GetPoint(vtkIdType(i), turned.SeedPoints[i].data());
  }
  const vtkIdType c = vtkIdType(shape.SeedPoints.size());
  moved->GetPoint(c, turned.HoleCentre.data());
  Vec tip;
  moved->GetPoint(c + 1, tip.data());
  for (int a = 0; a < 3; ++a)
  {
    turned.HoleAxis[a] = tip[a] - turned.HoleCentre[a];
  }
  return turned;
}

} // namespace digtest
