// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digTestMeshes.h
 * @brief Test support: closed meshes of known topology, random rotations, and oracles that are
 * independent of the filters under test (mesh Euler characteristic, triangle/box overlap).
 */
#ifndef digTestMeshes_h
#define digTestMeshes_h

#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace digtest
{

/// Closed triangulated sphere of radius 1 at the origin with about `triangles` triangles.
vtkSmartPointer<vtkPolyData> MakeSphere(int triangles = 5000);
/// Closed parametric torus (major radius R, minor r) with nu x nv quads split into triangles.
vtkSmartPointer<vtkPolyData> MakeTorus(double R = 1.0, double r = 0.4, int nu = 64, int nv = 32);
/// Closed surface of genus `genus` (1..4): a row of fused tori, extracted from an implicit
/// function on a `samples`^3 grid (isosurface), cleaned, triangles only.
vtkSmartPointer<vtkPolyData> MakeMultiTorus(int genus, int samples = 96);
/// Closed axis-aligned cube [-1, 1]^3, each face split into n x n squares, two triangles each.
vtkSmartPointer<vtkPolyData> MakeCube(int n = 4);
/// The square [-half, half]^2 at height `z` (normal +z), two triangles; an open mesh.
vtkSmartPointer<vtkPolyData> MakeSquare(double half, double z);
/// Regular icosahedron (20 equilateral triangles) with circumradius 1.
vtkSmartPointer<vtkPolyData> MakeIcosahedron();
/// The shipped mug (Data/mug.vtp): a closed cup with one handle, genus 1.
vtkSmartPointer<vtkPolyData> MakeMug();

/// Closed, outward-facing triangle mesh of the convex hull of `points` (at least 4 points, not
/// all in one plane); points inside the hull are left out.
vtkSmartPointer<vtkPolyData> MakeConvexHull(const std::vector<std::array<double, 3>>& points);
/// Radius of the largest ball inside a closed convex polyhedron (outward faces), to within a
/// thousandth of its size.
double ConvexInradius(vtkPolyData* mesh);
/// A box [0, width] x [0, length] x [0, height] with a V-groove along y in its top face, of
/// opening angle `angleDegrees` and depth `depth`, centred in x: a closed prism.
vtkSmartPointer<vtkPolyData> MakeGroovedBox(
  double angleDegrees, double width, double length, double height, double depth);
/// A CAD-like solid: a union of unit cubes on an n^3 grid, grown at random from the centre by
/// `blocks` face-neighbors (seed), whose boundary is a 2-manifold (configurations where two
/// cubes meet only at an edge or a corner are rejected and regrown). Its genus follows from
/// the growth; every wall, gap and hole is at least one unit wide.
vtkSmartPointer<vtkPolyData> MakeBlockShape(unsigned seed, int n, int blocks);
/// A copy of `mesh` moved by (dx, dy, dz).
vtkSmartPointer<vtkPolyData> Translate(vtkPolyData* mesh, double dx, double dy, double dz);

/// A copy of `mesh` under a random rotation about the origin drawn from `seed` (deterministic).
vtkSmartPointer<vtkPolyData> Rotate(vtkPolyData* mesh, unsigned seed);
/// A copy with every triangle's vertex order reversed.
vtkSmartPointer<vtkPolyData> ReverseOrientation(vtkPolyData* mesh);
/// A copy with the triangles in a random order drawn from `seed`; `permutation[new] = old`.
vtkSmartPointer<vtkPolyData> ShuffleTriangles(
  vtkPolyData* mesh, unsigned seed, std::vector<vtkIdType>* permutation = nullptr);

/// A mesh of `points` and `polygons`, and nothing else.
vtkSmartPointer<vtkPolyData> MakePolyData(vtkPoints* points, vtkCellArray* polygons);
/// The mesh of `corners` and the triangles `faces` (ids of corners), its points in VTK's default
/// (float) precision, as most mesh files hold them.
vtkSmartPointer<vtkPolyData> MakeTriangleMesh(const std::vector<std::array<double, 3>>& corners,
  const std::vector<std::array<vtkIdType, 3>>& faces);
/// Visits the cells of a cell array, in order: `visit(size, ids)`.
using CellVisitor = std::function<void(vtkIdType size, const vtkIdType* ids)>;
void ForEachCell(vtkCellArray* cells, const CellVisitor& visit);
/// (b - a) x (c - a) for the triangle (a, b, c) = the points `ids` of `mesh`: along its normal,
/// twice its area long.
std::array<double, 3> TriangleNormal(vtkPolyData* mesh, const vtkIdType ids[3]);
/// Whether the polygon (size, ids) of `mesh` is no proper triangle: not three vertices, a vertex
/// repeated, or zero area.
bool IsDegenerateTriangle(vtkPolyData* mesh, vtkIdType size, const vtkIdType* ids);

/// A solid as a function: negative inside, positive outside, zero on the surface.
using SignedFunction = std::function<double(double x, double y, double z)>;
/// Closed, outward-facing triangle mesh of the zero set of `inside`, sampled with spacing
/// `spacing` over `bounds`, which must leave the surface strictly inside (or it throws).
vtkSmartPointer<vtkPolyData> ExtractClosedIsosurface(
  const SignedFunction& inside, const double bounds[6], double spacing);
/// Signed volume enclosed by a polygon mesh; positive when its polygons face outward.
double SignedVolume(vtkPolyData* mesh);

/// Reads any format dig reads (dig::ReadMesh); throws with the reader's message on failure.
vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& path);
std::string DataPath(const std::string& file);

/// The bytes of a file (empty when it cannot be read), and a file made of `bytes`.
std::string ReadFileBytes(const std::string& path);
void WriteFileBytes(const std::string& path, const std::string& bytes);

/// Writes `mesh` as an OFF file (the polygons as they are).
void WriteOFF(vtkPolyData* mesh, const std::string& path);
/// Writes `mesh` in every format dig reads, with VTK's writers (ASCII and binary STL, PLY,
/// legacy VTK polydata and unstructured grid, .vtu, .vtp; OBJ; OFF) to `base` + a suffix each;
/// returns the paths.
std::vector<std::string> WriteMeshFiles(vtkPolyData* mesh, const std::string& base);

/// Topology of a triangle mesh after welding coincident points.
struct MeshTopology
{
  long long Vertices = 0, Edges = 0, Faces = 0;
  long long EulerCharacteristic = 0;
  int Components = 0;
  int BoundaryEdges = 0;
  int NonManifoldEdges = 0;
  /// (2 * Components - EulerCharacteristic) / 2 for a closed orientable mesh, -1 otherwise.
  int Genus = -1;
};
MeshTopology ComputeMeshTopology(vtkPolyData* mesh);

/// Exact-enough triangle / axis-aligned box overlap (separating axis test), independent of the
/// filters' own geometry code: does the closed cube of half size `half` centred at `centre`
/// meet the closed triangle (a, b, c)? `tolerance` widens the box slightly.
bool TriangleBoxOverlap(const double a[3], const double b[3], const double c[3],
  const double centre[3], double half = 0.5, double tolerance = 1e-9);

/// The meshes of known genus the topology tests run on.
struct KnownMesh
{
  std::string Name;
  vtkSmartPointer<vtkPolyData> Mesh;
  int Genus;
};
std::vector<KnownMesh> KnownGenusMeshes();

} // namespace digtest

#endif
