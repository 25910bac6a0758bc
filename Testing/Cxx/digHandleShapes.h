// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digHandleShapes.h
 * @brief Test support for the genus and handle tests: closed implicit surfaces whose handles are
 * close together or aligned with the level sets of a geodesic distance, each with the points
 * where seeds should go (on a handle, on a symmetry plane between handles).
 *
 * Every shape is a smooth signed function (smooth unions and differences, no sharp creases),
 * meshed by digtest::ExtractClosedIsosurface; its genus is known by construction.
 */
#ifndef digHandleShapes_h
#define digHandleShapes_h

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <array>
#include <string>
#include <vector>

namespace digtest
{

struct HandleShape
{
  std::string Name;
  vtkSmartPointer<vtkPolyData> Mesh;
  int Genus = 0;
  /// World points near the surface where a seed belongs: on a handle, and where two handles
  /// are equidistant. Tests add extreme points and random surface voxels.
  std::vector<std::array<double, 3>> SeedPoints;
  /// For a torus-like shape: the axis and centre of its hole, and its core circle's radius
  /// (zero when the shape has none), for winding-number checks.
  std::array<double, 3> HoleAxis{ { 0, 0, 0 } };
  std::array<double, 3> HoleCentre{ { 0, 0, 0 } };
  double CoreRadius = 0.0;
};

/// A body with two parallel handles side by side on one flank (genus 2).
HandleShape MakeTwoHandlesSideBySide();
/// Two fused tori in a row (genus 2); the seed points lie on the symmetry plane between the two
/// holes, so that both holes are equidistant from them.
HandleShape MakeDoubleTorus();
/// A thick disk with three holes at the corners of a triangle (genus 3).
HandleShape MakePretzel();
/// A body with four handles of different sizes on different sides (genus 4).
HandleShape MakeGenusFourBody();
/// A mug: a solid rounded cylinder with one short, thick handle (genus 1).
HandleShape MakeShortHandleMug();
/// A torus (axis z, through the origin) from an implicit function (genus 1).
HandleShape MakeImplicitTorus();
/// A body with two arms (capsules) sticking out to the sides, genus 0: the split test.
HandleShape MakeTwoArmedBody();

/// The shapes issue 12 lists, in this order: side by side, double torus, pretzel, genus four,
/// short-handle mug.
std::vector<HandleShape> HandleTestShapes();

/// The shape turned by digtest::Rotate(mesh, seed), seed points and hole frame turned alike;
/// seed 0 leaves it as it is.
HandleShape Rotated(const HandleShape& shape, unsigned seed);

} // namespace digtest

#endif
