// SPDX-License-Identifier: BSD-3-Clause
// dig::MeshTopology: welded V - E + F, components, closed / manifold / orientable, genus, on
// meshes built by hand (known answers) and against the test support's own oracle.
#include "digImageBridge.h"
#include "digMeshTopology.h"
#include "digTestMeshes.h"
#include "digTriangleSoup.h"
#include "digVoxelTopology.h"
#include "vtkNaiveVoxelize.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <array>
#include <vector>

namespace
{
using Triangle = std::array<std::int64_t, 3>;

dig::TriangleSoup Soup(const std::vector<dig::Point3>& points, const std::vector<Triangle>& triangles)
{
  dig::TriangleSoup soup;
  soup.Points.assign(points.begin(), points.end());
  soup.Triangles.assign(triangles.begin(), triangles.end());
  return soup;
}

const std::vector<dig::Point3> TetrahedronPoints = { { { 0, 0, 0 } }, { { 1, 0, 0 } },
  { { 0, 1, 0 } }, { { 0, 0, 1 } } };
// Outward-facing.
const std::vector<Triangle> TetrahedronFaces = { { { 0, 2, 1 } }, { { 0, 1, 3 } }, { { 0, 3, 2 } },
  { { 1, 2, 3 } } };

/// The soup of the tetrahedron with every triangle owning its three points (as in an STL file).
dig::TriangleSoup Unshared(const std::vector<dig::Point3>& points, const std::vector<Triangle>& faces)
{
  std::vector<dig::Point3> copies;
  std::vector<Triangle> triangles;
  for (const Triangle& f : faces)
  {
    const std::int64_t base = std::int64_t(copies.size());
    for (std::int64_t id : f)
    {
      copies.push_back(points[std::size_t(id)]);
    }
    triangles.push_back({ { base, base + 1, base + 2 } });
  }
  return Soup(copies, triangles);
}
} // namespace

TEST(MeshTopology, Tetrahedron)
{
  const auto t = dig::MeshTopology::Compute(Soup(TetrahedronPoints, TetrahedronFaces));
  EXPECT_EQ(t.Vertices, 4);
  EXPECT_EQ(t.Edges, 6);
  EXPECT_EQ(t.Faces, 4);
  EXPECT_EQ(t.EulerCharacteristic, 2);
  EXPECT_EQ(t.Components, 1);
  EXPECT_TRUE(t.IsClosed);
  EXPECT_TRUE(t.IsManifold);
  EXPECT_TRUE(t.IsOrientable);
  EXPECT_TRUE(t.IsOriented);
  EXPECT_EQ(t.Genus, 0);
}

TEST(MeshTopology, WeldsRepeatedPointsAndNegativeZero)
{
  dig::TriangleSoup soup = Unshared(TetrahedronPoints, TetrahedronFaces);
  soup.Points[0][0] = -0.0; // the same point as 0.0
  soup.Points.push_back({ { 5, 5, 5 } }); // unused: not a vertex
  const auto t = dig::MeshTopology::Compute(soup);
  EXPECT_EQ(t.Vertices, 4);
  EXPECT_EQ(t.Edges, 6);
  EXPECT_EQ(t.Genus, 0);
  EXPECT_TRUE(t.IsOriented);
}

TEST(MeshTopology, OpenMeshHasBoundaryAndNoGenus)
{
  std::vector<Triangle> faces(TetrahedronFaces.begin(), TetrahedronFaces.end() - 1);
  const auto t = dig::MeshTopology::Compute(Soup(TetrahedronPoints, faces));
  EXPECT_EQ(t.BoundaryEdges, 3);
  EXPECT_FALSE(t.IsClosed);
  EXPECT_TRUE(t.IsManifold);
  EXPECT_EQ(t.EulerCharacteristic, 1);
  EXPECT_EQ(t.Genus, -1);
  EXPECT_NE(t.Note.find("open"), std::string::npos) << t.Note;
}

TEST(MeshTopology, NonManifoldEdgeAndVertex)
{
  // Three triangles on one edge (0, 1).
  const auto fin = dig::MeshTopology::Compute(Soup(
    { { { 0, 0, 0 } }, { { 1, 0, 0 } }, { { 0, 1, 0 } }, { { 0, -1, 0 } }, { { 0, 0, 1 } } },
    { { { 0, 1, 2 } }, { { 0, 1, 3 } }, { { 0, 1, 4 } } }));
  EXPECT_EQ(fin.NonManifoldEdges, 1);
  EXPECT_FALSE(fin.IsManifold);
  EXPECT_EQ(fin.Genus, -1);

  // Two closed tetrahedra that share one vertex: closed, every edge has two faces, but the
  // shared vertex has two fans.
  std::vector<dig::Point3> points = TetrahedronPoints;
  for (int k = 1; k < 4; ++k)
  {
    dig::Point3 p = TetrahedronPoints[std::size_t(k)];
    points.push_back({ { -p[0], -p[1], -p[2] } });
  }
  std::vector<Triangle> faces = TetrahedronFaces;
  for (const Triangle& f : TetrahedronFaces)
  {
    Triangle g;
    for (int k = 0; k < 3; ++k)
    {
      g[std::size_t(k)] = f[std::size_t(k)] == 0 ? 0 : f[std::size_t(k)] + 3;
    }
    faces.push_back(g);
  }
  const auto bowtie = dig::MeshTopology::Compute(Soup(points, faces));
  EXPECT_TRUE(bowtie.IsClosed);
  EXPECT_EQ(bowtie.NonManifoldEdges, 0);
  EXPECT_EQ(bowtie.NonManifoldVertices, 1);
  EXPECT_EQ(bowtie.Components, 1);
  EXPECT_EQ(bowtie.Genus, -1);
}

TEST(MeshTopology, FlippedFaceIsOrientableButNotOriented)
{
  std::vector<Triangle> faces = TetrahedronFaces;
  std::swap(faces[2][0], faces[2][1]);
  const auto t = dig::MeshTopology::Compute(Soup(TetrahedronPoints, faces));
  EXPECT_TRUE(t.IsOrientable);
  EXPECT_FALSE(t.IsOriented);
  EXPECT_EQ(t.Genus, 0);
}

TEST(MeshTopology, MoebiusStripIsNotOrientable)
{
  // A strip of n quads whose ends are glued with a half twist.
  const int n = 8;
  std::vector<dig::Point3> points;
  for (int i = 0; i < n; ++i)
  {
    const double a = 2 * 3.141592653589793 * i / n;
    for (int side : { -1, 1 })
    {
      const double w = 0.3 * side;
      const double r = 1 + w * std::cos(a / 2);
      points.push_back({ { r * std::cos(a), r * std::sin(a), w * std::sin(a / 2) } });
    }
  }
  std::vector<Triangle> faces;
  for (int i = 0; i < n; ++i)
  {
    const std::int64_t a0 = 2 * i, a1 = 2 * i + 1;
    // The last quad joins the first pair with its sides swapped: the half twist.
    const bool last = i == n - 1;
    const std::int64_t b0 = last ? 1 : 2 * (i + 1), b1 = last ? 0 : 2 * (i + 1) + 1;
    faces.push_back({ { a0, b0, a1 } });
    faces.push_back({ { a1, b0, b1 } });
  }
  const auto t = dig::MeshTopology::Compute(Soup(points, faces));
  EXPECT_FALSE(t.IsOrientable);
  EXPECT_FALSE(t.IsClosed);
  EXPECT_EQ(t.BoundaryEdges, 2 * n);
  EXPECT_EQ(t.EulerCharacteristic, 0);
}

TEST(MeshTopology, DegenerateFacesAreCountedApart)
{
  std::vector<dig::Point3> points = TetrahedronPoints;
  points.push_back(TetrahedronPoints[0]); // welds with point 0
  std::vector<Triangle> faces = TetrahedronFaces;
  faces.push_back({ { 0, 4, 1 } }); // points 0 and 4 are one vertex
  const auto t = dig::MeshTopology::Compute(Soup(points, faces));
  EXPECT_EQ(t.DegenerateFaces, 1);
  EXPECT_EQ(t.Faces, 4);
  EXPECT_EQ(t.Genus, 0);
}

TEST(MeshTopology, AgreesWithTheTestOracleOnKnownMeshes)
{
  for (const auto& known : digtest::KnownGenusMeshes())
  {
    SCOPED_TRACE(known.Name);
    dig::TriangleSoup soup;
    dig::SoupReport report;
    dig::BuildTriangleSoup(known.Mesh, 1.0, soup, report);
    const auto t = dig::MeshTopology::Compute(soup);
    const auto oracle = digtest::ComputeMeshTopology(known.Mesh);
    EXPECT_EQ(t.EulerCharacteristic, oracle.EulerCharacteristic);
    EXPECT_EQ(t.Components, oracle.Components);
    EXPECT_EQ(t.Genus, known.Genus);
    EXPECT_TRUE(t.IsClosed && t.IsManifold && t.IsOriented) << t.Note;
  }
  // Two disjoint shells: components add, genera add.
  vtkSmartPointer<vtkPolyData> torus = digtest::MakeTorus();
  dig::TriangleSoup soup;
  dig::SoupReport report;
  dig::BuildTriangleSoup(torus, 1.0, soup, report);
  const std::size_t points = soup.Points.size();
  const std::size_t triangles = soup.Triangles.size();
  for (std::size_t i = 0; i < points; ++i)
  {
    dig::Point3 p = soup.Points[i];
    p[0] += 10;
    soup.Points.push_back(p);
  }
  for (std::size_t t = 0; t < triangles; ++t)
  {
    Triangle f = soup.Triangles[t];
    for (auto& id : f)
    {
      id += std::int64_t(points);
    }
    soup.Triangles.push_back(f);
  }
  const auto two = dig::MeshTopology::Compute(soup);
  EXPECT_EQ(two.Components, 2);
  EXPECT_EQ(two.Genus, 2);
  EXPECT_EQ(two.ExpectedB0(), 2);
  EXPECT_EQ(two.ExpectedB1(), 4);
}

TEST(MeshTopology, CompareNamesWhatDiffers)
{
  const auto mesh = dig::MeshTopology::Compute(Soup(TetrahedronPoints, TetrahedronFaces));
  dig::VoxelTopologyResult voxels;
  voxels.B0 = 1;
  voxels.B1 = 0;
  voxels.B2 = 1;
  voxels.EulerCharacteristic = 2;
  EXPECT_EQ(dig::MeshTopology::Compare(mesh, voxels).Preserved, 1);
  voxels.B2 = 3;
  voxels.EulerCharacteristic = 4;
  const auto wrong = dig::MeshTopology::Compare(mesh, voxels);
  EXPECT_EQ(wrong.Preserved, 0);
  EXPECT_NE(wrong.Note.find("B2 3 where the mesh gives 1"), std::string::npos) << wrong.Note;
  std::vector<Triangle> open(TetrahedronFaces.begin(), TetrahedronFaces.end() - 1);
  EXPECT_EQ(dig::MeshTopology::Compare(dig::MeshTopology::Compute(Soup(TetrahedronPoints, open)), voxels)
              .Preserved,
    -1);
}

TEST(MeshTopology, NaiveVoxelizeOutputCarriesTheMeshTopology)
{
  vtkNew<vtkNaiveVoxelize> voxelize;
  voxelize->SetInputData(digtest::MakeTorus());
  voxelize->SetResolution(32);
  voxelize->Update();
  dig::MeshTopologyResult mesh;
  ASSERT_TRUE(dig::GetMeshTopologyFields(voxelize->GetOutput(), mesh));
  EXPECT_EQ(mesh.EulerCharacteristic, 0);
  EXPECT_EQ(mesh.Components, 1);
  EXPECT_TRUE(mesh.IsClosed);
  EXPECT_TRUE(mesh.IsManifold);
  EXPECT_EQ(mesh.Genus, 1);

  // An open mesh: no genus, and the note says why.
  vtkNew<vtkPoints> points;
  for (const auto& p : TetrahedronPoints)
  {
    points->InsertNextPoint(p.data());
  }
  vtkNew<vtkCellArray> polys;
  for (std::size_t f = 0; f + 1 < TetrahedronFaces.size(); ++f)
  {
    const vtkIdType ids[3] = { TetrahedronFaces[f][0], TetrahedronFaces[f][1], TetrahedronFaces[f][2] };
    polys->InsertNextCell(3, ids);
  }
  vtkNew<vtkPolyData> open;
  open->SetPoints(points);
  open->SetPolys(polys);
  voxelize->SetInputData(open);
  voxelize->Update();
  ASSERT_TRUE(dig::GetMeshTopologyFields(voxelize->GetOutput(), mesh));
  EXPECT_FALSE(mesh.IsClosed);
  EXPECT_EQ(mesh.Genus, -1);
  EXPECT_NE(mesh.Note.find("open"), std::string::npos) << mesh.Note;
}
