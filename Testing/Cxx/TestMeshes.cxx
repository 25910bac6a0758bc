// SPDX-License-Identifier: BSD-3-Clause
// Tests of the test-support meshes and oracles (digTestMeshes.h): the other tests trust them.
#include "digTestMeshes.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkOBJWriter.h>
#include <vtkPLYWriter.h>
#include <vtkPoints.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <random>
#include <stdexcept>
#include <vector>

namespace
{
using digtest::ComputeMeshTopology;
using digtest::MeshTopology;
using digtest::TriangleBoxOverlap;

const std::vector<digtest::KnownMesh>& KnownMeshes()
{
  static const std::vector<digtest::KnownMesh> meshes = digtest::KnownGenusMeshes();
  return meshes;
}

std::vector<vtkIdType> CellPoints(vtkCellArray* cells, vtkIdType cell)
{
  vtkNew<vtkIdList> ids;
  cells->GetCellAtId(cell, ids);
  return std::vector<vtkIdType>(ids->begin(), ids->end());
}

/// Every directed edge is used exactly once and its reverse exactly once: one consistent side.
bool ConsistentlyOriented(vtkPolyData* mesh)
{
  std::map<std::pair<vtkIdType, vtkIdType>, int> directed;
  for (vtkIdType cell = 0; cell < mesh->GetNumberOfPolys(); ++cell)
  {
    const auto ids = CellPoints(mesh->GetPolys(), cell);
    for (std::size_t i = 0; i < ids.size(); ++i)
    {
      ++directed[{ ids[i], ids[(i + 1) % ids.size()] }];
    }
  }
  for (const auto& entry : directed)
  {
    const auto reverse = directed.find({ entry.first.second, entry.first.first });
    if (entry.second != 1 || reverse == directed.end() || reverse->second != 1)
    {
      return false;
    }
  }
  return true;
}

double SmallestTriangleArea(vtkPolyData* mesh)
{
  double smallest = std::numeric_limits<double>::infinity();
  for (vtkIdType cell = 0; cell < mesh->GetNumberOfPolys(); ++cell)
  {
    const auto n = digtest::TriangleNormal(mesh, CellPoints(mesh->GetPolys(), cell).data());
    smallest = std::min(smallest, 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]));
  }
  return smallest;
}

void ExpectClosedSurface(vtkPolyData* mesh, int genus, const std::string& name)
{
  SCOPED_TRACE(name);
  const MeshTopology topology = ComputeMeshTopology(mesh);
  EXPECT_EQ(topology.BoundaryEdges, 0);
  EXPECT_EQ(topology.NonManifoldEdges, 0);
  EXPECT_EQ(topology.Components, 1);
  EXPECT_EQ(topology.EulerCharacteristic, 2 - 2 * genus);
  EXPECT_EQ(topology.Genus, genus);
  // Closed triangle mesh: 3F = 2E.
  EXPECT_EQ(3 * topology.Faces, 2 * topology.Edges);
}

vtkSmartPointer<vtkPolyData> MeshFrom(const std::vector<std::array<double, 3>>& points,
  const std::vector<std::vector<vtkIdType>>& faces)
{
  vtkNew<vtkPoints> vtkpoints;
  vtkpoints->SetDataTypeToDouble();
  for (const auto& p : points)
  {
    vtkpoints->InsertNextPoint(p.data());
  }
  vtkNew<vtkCellArray> cells;
  for (const auto& face : faces)
  {
    cells->InsertNextCell(static_cast<vtkIdType>(face.size()), face.data());
  }
  return digtest::MakePolyData(vtkpoints, cells);
}
} // namespace

TEST(KnownMeshes, ClosedManifoldWithExpectedGenus)
{
  for (const auto& known : KnownMeshes())
  {
    ExpectClosedSurface(known.Mesh, known.Genus, known.Name);
    EXPECT_TRUE(ConsistentlyOriented(known.Mesh)) << known.Name;
    EXPECT_GT(digtest::SignedVolume(known.Mesh), 0.0) << known.Name << " should face outward";
    EXPECT_GT(SmallestTriangleArea(known.Mesh), 0.0) << known.Name;
    EXPECT_LE(known.Mesh->GetNumberOfPolys(), 30000) << known.Name << " is too big for quick tests";
  }
}

TEST(KnownMeshes, RotatedCopiesKeepTheirTopology)
{
  for (const auto& known : KnownMeshes())
  {
    for (unsigned seed : { 1u, 2u, 3u })
    {
      ExpectClosedSurface(digtest::Rotate(known.Mesh, seed), known.Genus,
        known.Name + " rotated by seed " + std::to_string(seed));
    }
  }
}

TEST(KnownMeshes, Geometry)
{
  double bounds[6];
  digtest::MakeCube(3)->GetBounds(bounds);
  EXPECT_EQ(std::vector<double>(bounds, bounds + 6), std::vector<double>({ -1, 1, -1, 1, -1, 1 }));
  EXPECT_EQ(digtest::MakeCube(3)->GetNumberOfPolys(), 6 * 9 * 2);
  EXPECT_EQ(digtest::MakeCube(3)->GetNumberOfPoints(), 6 * 9 + 2);

  auto icosahedron = digtest::MakeIcosahedron();
  ASSERT_EQ(icosahedron->GetNumberOfPolys(), 20);
  ASSERT_EQ(icosahedron->GetNumberOfPoints(), 12);
  for (vtkIdType i = 0; i < 12; ++i)
  {
    const double* p = icosahedron->GetPoint(i);
    EXPECT_NEAR(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]), 1.0, 1e-12);
  }
  // Edge length of the regular icosahedron with circumradius 1.
  const double edge = 4.0 / std::sqrt(10.0 + 2.0 * std::sqrt(5.0));
  for (vtkIdType cell = 0; cell < 20; ++cell)
  {
    const auto ids = CellPoints(icosahedron->GetPolys(), cell);
    for (int i = 0; i < 3; ++i)
    {
      const double* a = icosahedron->GetPoint(ids[i]);
      double p[3] = { a[0], a[1], a[2] };
      const double* b = icosahedron->GetPoint(ids[(i + 1) % 3]);
      EXPECT_NEAR(std::hypot(p[0] - b[0], p[1] - b[1], p[2] - b[2]), edge, 1e-12);
    }
  }

  auto sphere = digtest::MakeSphere(5000);
  EXPECT_NEAR(static_cast<double>(sphere->GetNumberOfPolys()), 5000.0, 100.0);
  EXPECT_EQ(digtest::MakeTorus(1.0, 0.4, 10, 6)->GetNumberOfPolys(), 120);

  for (int genus = 1; genus <= 4; ++genus)
  {
    digtest::MakeMultiTorus(genus, 48)->GetBounds(bounds);
    EXPECT_GE(bounds[0], -genus - 1e-9);
    EXPECT_LE(bounds[1], genus + 1e-9);
    EXPECT_GE(bounds[2], -1 - 1e-9);
    EXPECT_LE(bounds[3], 1 + 1e-9);
    EXPECT_GE(bounds[4], -0.5);
    EXPECT_LE(bounds[5], 0.5);
  }
}

TEST(MultiTorus, GenusAtDefaultAndCoarseSampling)
{
  for (int samples : { 96, 64 })
  {
    for (int genus = 1; genus <= 4; ++genus)
    {
      auto mesh = digtest::MakeMultiTorus(genus, samples);
      const std::string name =
        "genus " + std::to_string(genus) + " at " + std::to_string(samples) + " samples";
      ExpectClosedSurface(mesh, genus, name);
      EXPECT_TRUE(ConsistentlyOriented(mesh)) << name;
      EXPECT_GT(digtest::SignedVolume(mesh), 0.0) << name;
      EXPECT_GT(SmallestTriangleArea(mesh), 0.0) << name;
    }
  }
  EXPECT_THROW(digtest::MakeMultiTorus(0), std::invalid_argument);
}

TEST(Mug, ClosedGenusOne)
{
  auto mug = digtest::MakeMug();
  ExpectClosedSurface(mug, 1, "mug");
  ExpectClosedSurface(digtest::Rotate(mug, 11), 1, "rotated mug");
  EXPECT_TRUE(ConsistentlyOriented(mug));
  EXPECT_GT(digtest::SignedVolume(mug), 0.0);
  EXPECT_GT(SmallestTriangleArea(mug), 0.0);
  EXPECT_GE(mug->GetNumberOfPolys(), 20000);
  EXPECT_LE(mug->GetNumberOfPolys(), 60000);
}

TEST(Topology, OpenDisconnectedNonManifoldAndUnwelded)
{
  // A tetrahedron, then variations of it.
  const std::vector<std::array<double, 3>> corners = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 },
    { 0, 0, 1 } };
  const std::vector<std::vector<vtkIdType>> tetra = { { 0, 2, 1 }, { 0, 1, 3 }, { 1, 2, 3 },
    { 0, 3, 2 } };
  MeshTopology t = ComputeMeshTopology(MeshFrom(corners, tetra));
  EXPECT_EQ(t.Vertices, 4);
  EXPECT_EQ(t.Edges, 6);
  EXPECT_EQ(t.Faces, 4);
  EXPECT_EQ(t.Genus, 0);

  // Open: one face missing.
  t = ComputeMeshTopology(MeshFrom(corners, { tetra[0], tetra[1], tetra[2] }));
  EXPECT_EQ(t.BoundaryEdges, 3);
  EXPECT_EQ(t.EulerCharacteristic, 1);
  EXPECT_EQ(t.Genus, -1);

  // Unwelded triangle soup: every face has its own copies of the corners.
  std::vector<std::array<double, 3>> soupPoints;
  std::vector<std::vector<vtkIdType>> soupFaces;
  for (const auto& face : tetra)
  {
    std::vector<vtkIdType> ids;
    for (vtkIdType corner : face)
    {
      ids.push_back(static_cast<vtkIdType>(soupPoints.size()));
      soupPoints.push_back(corners[corner]);
    }
    soupFaces.push_back(ids);
  }
  t = ComputeMeshTopology(MeshFrom(soupPoints, soupFaces));
  EXPECT_EQ(t.Vertices, 4);
  EXPECT_EQ(t.Genus, 0);

  // Two disjoint tetrahedra: two components, chi 4, genus 0.
  std::vector<std::array<double, 3>> two = corners;
  for (const auto& p : corners)
  {
    two.push_back({ p[0] + 5, p[1], p[2] });
  }
  std::vector<std::vector<vtkIdType>> twoFaces = tetra;
  for (const auto& face : tetra)
  {
    twoFaces.push_back({ face[0] + 4, face[1] + 4, face[2] + 4 });
  }
  t = ComputeMeshTopology(MeshFrom(two, twoFaces));
  EXPECT_EQ(t.Components, 2);
  EXPECT_EQ(t.EulerCharacteristic, 4);
  EXPECT_EQ(t.Genus, 0);

  // A third triangle on edge (0,1): non-manifold.
  std::vector<std::array<double, 3>> fin = corners;
  fin.push_back({ 0.5, -1, -1 });
  std::vector<std::vector<vtkIdType>> finFaces = tetra;
  finFaces.push_back({ 0, 1, 4 });
  t = ComputeMeshTopology(MeshFrom(fin, finFaces));
  EXPECT_EQ(t.NonManifoldEdges, 1);
  EXPECT_EQ(t.BoundaryEdges, 2);
  EXPECT_EQ(t.Genus, -1);

  // One face flipped: closed and manifold but not consistently oriented; the oracle still sees
  // an orientable surface (it may be reoriented), so genus stays 0.
  t = ComputeMeshTopology(MeshFrom(corners, { { 0, 1, 2 }, tetra[1], tetra[2], tetra[3] }));
  EXPECT_EQ(t.Genus, 0);
}

TEST(Topology, KleinBottleIsNotOrientable)
{
  // A Klein bottle from an n x m grid: wrap v plainly, wrap u with v reflected.
  const int n = 8, m = 6;
  std::vector<std::array<double, 3>> points;
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      points.push_back({ double(i), double(j), 0.0 }); // positions only need to be distinct
    }
  }
  auto id = [&](int i, int j) {
    if (i == n)
    {
      i = 0;
      j = (m - j) % m;
    }
    return static_cast<vtkIdType>(i * m + (j % m));
  };
  std::vector<std::vector<vtkIdType>> faces;
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      faces.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      faces.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  const MeshTopology t = ComputeMeshTopology(MeshFrom(points, faces));
  EXPECT_EQ(t.BoundaryEdges, 0);
  EXPECT_EQ(t.NonManifoldEdges, 0);
  EXPECT_EQ(t.EulerCharacteristic, 0);
  EXPECT_EQ(t.Genus, -1);
}

TEST(Rotate, PreservesDistancesAndIsDeterministic)
{
  auto mesh = digtest::MakeMultiTorus(2, 48);
  auto rotated = digtest::Rotate(mesh, 42);
  ASSERT_EQ(rotated->GetNumberOfPoints(), mesh->GetNumberOfPoints());
  ASSERT_EQ(rotated->GetNumberOfPolys(), mesh->GetNumberOfPolys());
  for (vtkIdType cell = 0; cell < mesh->GetNumberOfPolys(); ++cell)
  {
    ASSERT_EQ(CellPoints(rotated->GetPolys(), cell), CellPoints(mesh->GetPolys(), cell));
  }

  std::mt19937 engine(5);
  const auto n = static_cast<std::uint32_t>(mesh->GetNumberOfPoints());
  auto distance = [](vtkPolyData* m, vtkIdType i, vtkIdType j) {
    double a[3], b[3];
    m->GetPoint(i, a);
    m->GetPoint(j, b);
    return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
  };
  bool moved = false;
  for (int pair = 0; pair < 2000; ++pair)
  {
    const vtkIdType i = engine() % n, j = engine() % n;
    EXPECT_NEAR(distance(rotated, i, j), distance(mesh, i, j), 1e-12);
    double p[3], q[3];
    mesh->GetPoint(i, p);
    rotated->GetPoint(i, q);
    EXPECT_NEAR(std::hypot(q[0], q[1], q[2]), std::hypot(p[0], p[1], p[2]), 1e-12);
    moved = moved || std::hypot(q[0] - p[0], q[1] - p[1], q[2] - p[2]) > 1e-3;
  }
  EXPECT_TRUE(moved);
  // A proper rotation (no reflection): the enclosed volume keeps its sign.
  EXPECT_NEAR(digtest::SignedVolume(rotated), digtest::SignedVolume(mesh), 1e-9);

  auto again = digtest::Rotate(mesh, 42);
  auto other = digtest::Rotate(mesh, 43);
  double a[3], b[3], c[3];
  rotated->GetPoint(0, a);
  again->GetPoint(0, b);
  other->GetPoint(0, c);
  EXPECT_EQ(std::vector<double>(a, a + 3), std::vector<double>(b, b + 3));
  EXPECT_NE(std::vector<double>(a, a + 3), std::vector<double>(c, c + 3));
}

TEST(ReverseOrientation, ReversesEveryTriangle)
{
  auto mesh = digtest::MakeTorus(1.0, 0.4, 12, 8);
  auto reversed = digtest::ReverseOrientation(mesh);
  ASSERT_EQ(reversed->GetNumberOfPolys(), mesh->GetNumberOfPolys());
  for (vtkIdType cell = 0; cell < mesh->GetNumberOfPolys(); ++cell)
  {
    auto ids = CellPoints(mesh->GetPolys(), cell);
    std::reverse(ids.begin(), ids.end());
    EXPECT_EQ(CellPoints(reversed->GetPolys(), cell), ids);
  }
  EXPECT_TRUE(ConsistentlyOriented(reversed));
  EXPECT_NEAR(digtest::SignedVolume(reversed), -digtest::SignedVolume(mesh), 1e-12);
  ExpectClosedSurface(reversed, 1, "reversed torus");
}

TEST(ShuffleTriangles, PermutationIsConsistent)
{
  auto mesh = digtest::MakeSphere(800);
  const vtkIdType n = mesh->GetNumberOfPolys();
  vtkNew<vtkIdTypeArray> originalIds;
  originalIds->SetName("OriginalId");
  for (vtkIdType cell = 0; cell < n; ++cell)
  {
    originalIds->InsertNextValue(cell);
  }
  mesh->GetCellData()->AddArray(originalIds);

  std::vector<vtkIdType> permutation;
  auto shuffled = digtest::ShuffleTriangles(mesh, 9, &permutation);
  ASSERT_EQ(static_cast<vtkIdType>(permutation.size()), n);
  ASSERT_EQ(shuffled->GetNumberOfPolys(), n);
  std::vector<vtkIdType> sorted = permutation;
  std::sort(sorted.begin(), sorted.end());
  for (vtkIdType i = 0; i < n; ++i)
  {
    ASSERT_EQ(sorted[i], i) << "not a permutation";
  }
  auto* shuffledIds = vtkIdTypeArray::SafeDownCast(shuffled->GetCellData()->GetArray("OriginalId"));
  ASSERT_NE(shuffledIds, nullptr);
  vtkIdType unmoved = 0;
  for (vtkIdType cell = 0; cell < n; ++cell)
  {
    EXPECT_EQ(
      CellPoints(shuffled->GetPolys(), cell), CellPoints(mesh->GetPolys(), permutation[cell]));
    EXPECT_EQ(shuffledIds->GetValue(cell), permutation[cell]) << "cell data must follow the cells";
    unmoved += permutation[cell] == cell ? 1 : 0;
  }
  EXPECT_LT(unmoved, n / 10);
  ExpectClosedSurface(shuffled, 0, "shuffled sphere");

  std::vector<vtkIdType> again;
  digtest::ShuffleTriangles(mesh, 9, &again);
  EXPECT_EQ(again, permutation);
  digtest::ShuffleTriangles(mesh, 10, &again);
  EXPECT_NE(again, permutation);
}

TEST(ReadMesh, ShippedFilesAndFormats)
{
  auto icosahedron = digtest::ReadMesh(digtest::DataPath("icosahedron.vtp"));
  EXPECT_EQ(icosahedron->GetNumberOfPolys(), 20);
  ExpectClosedSurface(icosahedron, 0, "icosahedron.vtp");

  auto torus = digtest::ReadMesh(digtest::DataPath("torus.stl"));
  EXPECT_EQ(torus->GetNumberOfPolys(), 48 * 24 * 2);
  ExpectClosedSurface(torus, 1, "torus.stl");

  // PLY and OBJ: written here, read back.
  const std::string folder = ::testing::TempDir();
  auto mesh = digtest::MakeTorus(1.0, 0.4, 16, 8);
  vtkNew<vtkPLYWriter> ply;
  ply->SetInputData(mesh);
  ply->SetFileName((folder + "/dig_torus.ply").c_str());
  ASSERT_EQ(ply->Write(), 1);
  vtkNew<vtkOBJWriter> obj;
  obj->SetInputData(mesh);
  obj->SetFileName((folder + "/dig_torus.OBJ").c_str());
  ASSERT_EQ(obj->Write(), 1);
  for (const char* file : { "/dig_torus.ply", "/dig_torus.OBJ" })
  {
    auto read = digtest::ReadMesh(folder + file);
    EXPECT_EQ(read->GetNumberOfPolys(), mesh->GetNumberOfPolys()) << file;
    ExpectClosedSurface(read, 1, file);
  }

  EXPECT_THROW(digtest::ReadMesh(digtest::DataPath("no-such-file.vtp")), std::runtime_error);
  EXPECT_THROW(digtest::ReadMesh(digtest::DataPath("mug.vtp") + ".unknown"), std::runtime_error);
}

TEST(TriangleBoxOverlap, HandCases)
{
  const double origin[3] = { 0, 0, 0 };
  {
    SCOPED_TRACE("a vertex inside the box");
    const double a[3] = { 0.1, 0.2, 0.3 }, b[3] = { 3, 0, 0 }, c[3] = { 0, 3, 1 };
    EXPECT_TRUE(TriangleBoxOverlap(a, b, c, origin));
  }
  {
    SCOPED_TRACE("far away");
    const double a[3] = { 10, 10, 10 }, b[3] = { 11, 10, 10 }, c[3] = { 10, 11, 10 };
    EXPECT_FALSE(TriangleBoxOverlap(a, b, c, origin));
  }
  {
    SCOPED_TRACE("the box contains the whole triangle");
    const double centre[3] = { 10.2, 10.2, 10 };
    const double a[3] = { 10, 10, 10 }, b[3] = { 10.5, 10, 10 }, c[3] = { 10, 10.5, 10 };
    EXPECT_TRUE(TriangleBoxOverlap(a, b, c, centre, 1.0));
  }
  {
    SCOPED_TRACE("an edge lying exactly on a box face, and just off it");
    const double a[3] = { 0.5, -2, 0 }, b[3] = { 0.5, 2, 0 }, c[3] = { 3, 0, 0 };
    EXPECT_TRUE(TriangleBoxOverlap(a, b, c, origin, 0.5, 0.0));
    const double a2[3] = { 0.5 + 1e-6, -2, 0 }, b2[3] = { 0.5 + 1e-6, 2, 0 };
    EXPECT_FALSE(TriangleBoxOverlap(a2, b2, c, origin, 0.5, 0.0));
    EXPECT_TRUE(TriangleBoxOverlap(a2, b2, c, origin, 0.5, 2e-6)) << "tolerance widens the box";
  }
  {
    SCOPED_TRACE("a triangle edge touching a box edge at one point");
    const double a[3] = { 2, -1, 0 }, b[3] = { -1, 2, 0 }, c[3] = { 1, 1, 5 };
    EXPECT_TRUE(TriangleBoxOverlap(a, b, c, origin, 0.5, 0.0));
  }
  {
    SCOPED_TRACE("crossing the box with no vertex inside");
    const double a[3] = { -5, -5, 0.1 }, b[3] = { 5, -5, -0.1 }, c[3] = { 0, 6, 0 };
    EXPECT_TRUE(TriangleBoxOverlap(a, b, c, origin));
    // A long sliver through the centre, along a body diagonal.
    const double d[3] = { -3, -3, -3 }, e[3] = { 3, 3, 3 }, f[3] = { 3, 3, 3.01 };
    EXPECT_TRUE(TriangleBoxOverlap(d, e, f, origin));
  }
  {
    // Each box axis sees overlap and so does the triangle normal; only the cross product of the
    // edge (a, b) with z, the direction (1, 1, 0), separates: the triangle lies in x + y >= 1 + gap
    // while the box reaches x + y = 1.
    SCOPED_TRACE("near miss along an edge cross product axis");
    const double gap = 1e-6;
    const double a[3] = { 2 + gap, -1, 0 }, b[3] = { -1, 2 + gap, 0 }, c[3] = { 1, 1, 5 };
    EXPECT_FALSE(TriangleBoxOverlap(a, b, c, origin, 0.5, 0.0));
    EXPECT_FALSE(TriangleBoxOverlap(a, b, c, origin)); // default tolerance 1e-9 is not enough
    EXPECT_TRUE(TriangleBoxOverlap(a, b, c, origin, 0.5, gap));
  }
  {
    SCOPED_TRACE("near miss along the triangle normal");
    // Plane x + y + z = 1.5 + gap, the box corner (0.5, 0.5, 0.5) at 1.5.
    const double gap = 1e-6, s = 1.5 + gap;
    const double a[3] = { s, 0, 0 }, b[3] = { 0, s, 0 }, c[3] = { 0, 0, s };
    EXPECT_FALSE(TriangleBoxOverlap(a, b, c, origin, 0.5, 0.0));
    const double a2[3] = { 1.5, 0, 0 }, b2[3] = { 0, 1.5, 0 }, c2[3] = { 0, 0, 1.5 };
    EXPECT_TRUE(TriangleBoxOverlap(a2, b2, c2, origin, 0.5, 0.0)) << "touches the corner";
  }
  {
    SCOPED_TRACE("degenerate triangles: a point and a segment");
    const double p[3] = { 0.5, 0.5, 0.5 }, q[3] = { 0.5, 0.5, 0.5 + 1e-6 };
    EXPECT_TRUE(TriangleBoxOverlap(p, p, p, origin, 0.5, 0.0));
    EXPECT_FALSE(TriangleBoxOverlap(q, q, q, origin, 0.5, 0.0));
    const double s0[3] = { 1, 0, 0.2 }, s1[3] = { 0, 1, 0.2 };
    EXPECT_TRUE(TriangleBoxOverlap(s0, s1, s1, origin, 0.5, 0.0));
    const double t0[3] = { 1.01, 0, 0.2 }, t1[3] = { 0, 1.01, 0.2 };
    EXPECT_FALSE(TriangleBoxOverlap(t0, t1, t1, origin, 0.5, 0.0));
  }
}

namespace
{
/// Independent oracle: clip the triangle against the six slabs of the box (Sutherland-Hodgman);
/// something left means they meet. Returns whether the clipped polygon is non-empty.
bool ClippedTriangleIsNonEmpty(const double a[3], const double b[3], const double c[3], double half)
{
  std::vector<std::array<double, 3>> polygon = { { a[0], a[1], a[2] }, { b[0], b[1], b[2] },
    { c[0], c[1], c[2] } };
  for (int axis = 0; axis < 3 && !polygon.empty(); ++axis)
  {
    for (double sign : { 1.0, -1.0 })
    {
      // Keep sign * p[axis] <= half.
      std::vector<std::array<double, 3>> kept;
      for (std::size_t i = 0; i < polygon.size(); ++i)
      {
        const auto& p = polygon[i];
        const auto& q = polygon[(i + 1) % polygon.size()];
        const double dp = sign * p[axis] - half, dq = sign * q[axis] - half;
        if (dp <= 0)
        {
          kept.push_back(p);
        }
        if ((dp < 0 && dq > 0) || (dp > 0 && dq < 0))
        {
          const double t = dp / (dp - dq);
          kept.push_back(
            { p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]), p[2] + t * (q[2] - p[2]) });
        }
      }
      polygon = std::move(kept);
      if (polygon.empty())
      {
        break;
      }
    }
  }
  return !polygon.empty();
}
} // namespace

TEST(TriangleBoxOverlap, AgreesWithClipping)
{
  // Random triangles of all sizes near the unit box at the origin. Cases within 1e-7 of touching
  // are left undecided: clipping with a slightly smaller box must imply overlap, clipping with a
  // slightly larger box must be empty for a reported miss.
  std::mt19937 engine(2024);
  auto uniform = [&engine](double low, double high) {
    return low + (high - low) * (static_cast<double>(engine()) / 4294967296.0);
  };
  const double origin[3] = { 0, 0, 0 }, margin = 1e-7;
  int overlaps = 0, misses = 0;
  for (int trial = 0; trial < 20000; ++trial)
  {
    const double size = trial % 2 == 0 ? 0.2 : 2.0;
    const double anchor[3] = { uniform(-1.2, 1.2), uniform(-1.2, 1.2), uniform(-1.2, 1.2) };
    double v[3][3];
    for (auto& vertex : v)
    {
      for (int axis = 0; axis < 3; ++axis)
      {
        vertex[axis] = anchor[axis] + uniform(-size, size);
      }
    }
    const bool overlap = TriangleBoxOverlap(v[0], v[1], v[2], origin, 0.5, 0.0);
    if (ClippedTriangleIsNonEmpty(v[0], v[1], v[2], 0.5 - margin))
    {
      ASSERT_TRUE(overlap) << "trial " << trial;
    }
    if (!ClippedTriangleIsNonEmpty(v[0], v[1], v[2], 0.5 + margin))
    {
      ASSERT_FALSE(overlap) << "trial " << trial;
    }
    (overlap ? overlaps : misses) += 1;
  }
  // Both outcomes must be well represented for the comparison to mean anything.
  EXPECT_GT(overlaps, 3000);
  EXPECT_GT(misses, 3000);
}
