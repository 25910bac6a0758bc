// SPDX-License-Identifier: BSD-3-Clause
// dig::MeshTopology: welded V - E + F, components, closed / manifold / orientable, genus, on
// meshes built by hand (known answers) and against the test support's own oracle.
#include "digMeshInput.h"
#include "digMeshTopology.h"
#include "digTestMeshes.h"
#include "digTriangleSoup.h"
#include "digVoxelDataIO.h"
#include "digVoxelTopology.h"
#include "vtkNaiveVoxelize.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace
{
using Triangle = std::array<std::int64_t, 3>;

dig::TriangleSoup Soup(
  const std::vector<dig::Point3>& points, const std::vector<Triangle>& triangles)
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
dig::TriangleSoup Unshared(
  const std::vector<dig::Point3>& points, const std::vector<Triangle>& faces)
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
  soup.Points[0][0] = -0.0;               // the same point as 0.0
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
  const auto fin = dig::MeshTopology::Compute(
    Soup({ { { 0, 0, 0 } }, { { 1, 0, 0 } }, { { 0, 1, 0 } }, { { 0, -1, 0 } }, { { 0, 0, 1 } } },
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
  EXPECT_EQ(
    dig::MeshTopology::Compare(dig::MeshTopology::Compute(Soup(TetrahedronPoints, open)), voxels)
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
    const vtkIdType ids[3] = { TetrahedronFaces[f][0], TetrahedronFaces[f][1],
      TetrahedronFaces[f][2] };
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

namespace
{
/// Expects `got` to have every count and flag of `want`.
void ExpectSameTopology(const dig::MeshTopologyResult& got, const dig::MeshTopologyResult& want)
{
  using Result = dig::MeshTopologyResult;
  const std::pair<const char*, long long Result::*> counts[] = { { "Vertices", &Result::Vertices },
    { "Edges", &Result::Edges }, { "Faces", &Result::Faces },
    { "DegenerateFaces", &Result::DegenerateFaces },
    { "EulerCharacteristic", &Result::EulerCharacteristic }, { "Components", &Result::Components },
    { "BoundaryEdges", &Result::BoundaryEdges }, { "NonManifoldEdges", &Result::NonManifoldEdges },
    { "NonManifoldVertices", &Result::NonManifoldVertices }, { "Genus", &Result::Genus } };
  for (const auto& count : counts)
  {
    EXPECT_EQ(got.*count.second, want.*count.second) << count.first << "; " << got.Note;
  }
  const std::pair<const char*, bool Result::*> flags[] = { { "IsClosed", &Result::IsClosed },
    { "IsManifold", &Result::IsManifold }, { "IsOrientable", &Result::IsOrientable },
    { "IsOriented", &Result::IsOriented } };
  for (const auto& flag : flags)
  {
    EXPECT_EQ(got.*flag.second, want.*flag.second) << flag.first << "; " << got.Note;
  }
}

/// The same definitions, computed the slow and obvious way (maps, breadth-first searches), as
/// the oracle of the randomized test below.
struct BruteForceTopology
{
  dig::MeshTopologyResult Result;
  std::vector<std::int32_t> ComponentOfTriangle;
};

BruteForceTopology BruteForce(const dig::TriangleSoup& soup)
{
  BruteForceTopology out;
  dig::MeshTopologyResult& r = out.Result;
  std::map<std::array<double, 3>, int> weld; // -0.0 compares equal to 0.0, so it welds
  std::vector<Triangle> faces;
  std::vector<std::size_t> triangleOfFace;
  for (std::size_t t = 0; t < soup.Triangles.size(); ++t)
  {
    Triangle f;
    for (int k = 0; k < 3; ++k)
    {
      const dig::Point3& p = soup.Points[std::size_t(soup.Triangles[t][std::size_t(k)])];
      f[std::size_t(k)] =
        weld.emplace(std::array<double, 3>{ { p[0], p[1], p[2] } }, int(weld.size())).first->second;
    }
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2])
    {
      ++r.DegenerateFaces;
      continue;
    }
    faces.push_back(f);
    triangleOfFace.push_back(t);
  }
  const int F = int(faces.size());
  r.Faces = F;
  std::set<std::int64_t> vertices;
  std::map<std::pair<std::int64_t, std::int64_t>, std::vector<std::pair<int, bool>>> edges;
  std::map<std::int64_t, std::vector<int>> facesAt;
  for (int f = 0; f < F; ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::int64_t a = faces[std::size_t(f)][std::size_t(k)];
      const std::int64_t b = faces[std::size_t(f)][std::size_t((k + 1) % 3)];
      vertices.insert(a);
      facesAt[a].push_back(f);
      edges[{ std::min(a, b), std::max(a, b) }].push_back({ f, a < b });
    }
  }
  r.Vertices = (long long)vertices.size();
  r.Edges = (long long)edges.size();
  r.EulerCharacteristic = r.Vertices - r.Edges + r.Faces;
  bool oriented = true;
  for (const auto& e : edges)
  {
    r.BoundaryEdges += e.second.size() == 1 ? 1 : 0;
    r.NonManifoldEdges += e.second.size() > 2 ? 1 : 0;
    if (e.second.size() == 2)
    {
      oriented = oriented && e.second[0].second != e.second[1].second;
    }
  }
  auto twoFaceEdge = [&edges](
                       std::int64_t a, std::int64_t b) -> const std::vector<std::pair<int, bool>>* {
    const auto& uses = edges.at({ std::min(a, b), std::max(a, b) });
    return uses.size() == 2 ? &uses : nullptr;
  };
  // Fans: breadth-first search over the faces at v through the two-face edges at v.
  for (const auto& at : facesAt)
  {
    const std::int64_t v = at.first;
    std::set<int> unseen(at.second.begin(), at.second.end());
    int fans = 0;
    while (!unseen.empty())
    {
      ++fans;
      std::vector<int> stack{ *unseen.begin() };
      unseen.erase(unseen.begin());
      while (!stack.empty())
      {
        const int f = stack.back();
        stack.pop_back();
        for (std::int64_t w : faces[std::size_t(f)])
        {
          const auto* uses = w == v ? nullptr : twoFaceEdge(v, w);
          for (int k = 0; uses && k < 2; ++k)
          {
            if (unseen.erase((*uses)[std::size_t(k)].first))
            {
              stack.push_back((*uses)[std::size_t(k)].first);
            }
          }
        }
      }
    }
    r.NonManifoldVertices += fans > 1 ? 1 : 0;
  }
  // Components through shared vertices, numbered in order of their first face; a two-colouring
  // of the face orientations through the two-face edges.
  std::vector<int> component(std::size_t(F), -1);
  bool orientable = true;
  std::vector<long long> chi;
  for (int start = 0; start < F; ++start)
  {
    if (component[std::size_t(start)] >= 0)
    {
      continue;
    }
    const int c = int(r.Components++);
    component[std::size_t(start)] = c;
    std::vector<int> stack{ start };
    std::set<std::int64_t> cv;
    std::set<std::pair<std::int64_t, std::int64_t>> ce;
    long long cf = 0;
    while (!stack.empty())
    {
      const int f = stack.back();
      stack.pop_back();
      ++cf;
      for (int k = 0; k < 3; ++k)
      {
        const std::int64_t a = faces[std::size_t(f)][std::size_t(k)];
        const std::int64_t b = faces[std::size_t(f)][std::size_t((k + 1) % 3)];
        cv.insert(a);
        ce.insert({ std::min(a, b), std::max(a, b) });
        for (int g : facesAt[a])
        {
          if (component[std::size_t(g)] < 0)
          {
            component[std::size_t(g)] = c;
            stack.push_back(g);
          }
        }
      }
    }
    chi.push_back((long long)cv.size() - (long long)ce.size() + cf);
    // Orientations: a breadth-first search inside the component through two-face edges.
    std::vector<int> colour(std::size_t(F), -1);
    colour[std::size_t(start)] = 0;
    std::vector<int> queue{ start };
    while (!queue.empty())
    {
      const int f = queue.back();
      queue.pop_back();
      for (int k = 0; k < 3; ++k)
      {
        const auto* uses = twoFaceEdge(
          faces[std::size_t(f)][std::size_t(k)], faces[std::size_t(f)][std::size_t((k + 1) % 3)]);
        if (!uses)
        {
          continue;
        }
        const auto& a = (*uses)[0];
        const auto& b = (*uses)[1];
        const int other = a.first == f ? b.first : a.first;
        const int need = colour[std::size_t(f)] ^ (a.second == b.second ? 1 : 0);
        if (colour[std::size_t(other)] < 0)
        {
          colour[std::size_t(other)] = need;
          queue.push_back(other);
        }
        else if (colour[std::size_t(other)] != need)
        {
          orientable = false;
        }
      }
    }
  }
  r.IsClosed = F > 0 && r.BoundaryEdges == 0;
  r.IsManifold = r.NonManifoldEdges == 0 && r.NonManifoldVertices == 0;
  r.IsOrientable = r.IsManifold && orientable;
  r.IsOriented = r.IsOrientable && oriented;
  if (r.IsClosed && r.IsManifold && r.IsOrientable)
  {
    long long genus = 0;
    bool even = true;
    for (long long c : chi)
    {
      even = even && c <= 2 && (2 - c) % 2 == 0;
      genus += (2 - c) / 2;
    }
    r.Genus = even ? genus : -1;
  }
  out.ComponentOfTriangle.assign(soup.Triangles.size(), -1);
  for (int f = 0; f < F; ++f)
  {
    out.ComponentOfTriangle[triangleOfFace[std::size_t(f)]] = component[std::size_t(f)];
  }
  return out;
}

/// A closed surface: the n x m torus grid (n, m >= 3; with `twist`, the Klein bottle: the last
/// row glued to the first one reversed) or, for m = 0, the bipyramid over an n-gon (a sphere);
/// vertex ids from `base`.
std::vector<Triangle> ClosedSurface(
  int n, int m, bool twist, std::int64_t base, std::int64_t& vertexCount)
{
  std::vector<Triangle> faces;
  if (m == 0)
  {
    const std::int64_t top = base + n, bottom = base + n + 1;
    for (int i = 0; i < n; ++i)
    {
      const std::int64_t a = base + i, b = base + (i + 1) % n;
      faces.push_back({ { a, b, top } });
      faces.push_back({ { b, a, bottom } });
    }
    vertexCount = n + 2;
    return faces;
  }
  auto id = [&](int i, int j) {
    j = twist && i == n ? m - j % m : j;
    return base + std::int64_t((i % n) * m + (j % m));
  };
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      faces.push_back({ { id(i, j), id(i + 1, j), id(i + 1, j + 1) } });
      faces.push_back({ { id(i, j), id(i + 1, j + 1), id(i, j + 1) } });
    }
  }
  vertexCount = std::int64_t(n) * m;
  return faces;
}
/// A soup of 1-3 closed shells (spheres, tori, Klein bottles) whose grids have `minimumSize` to
/// `minimumSize + sizeRange - 1` rows and columns, after 1-4 random changes when `damaged`
/// (flipped, removed, repeated and random faces, vertices welded together); points one per vertex
/// or, half of the time, three per triangle as in an STL file; shuffled faces and ids.
struct DamagedSurface
{
  dig::TriangleSoup Soup;
  long long ExpectedGenus = 0; ///< of the undamaged shells (-1 with a Klein bottle)
  int Shells = 0;
  int Damage = 0; ///< the number of changes
};

DamagedSurface MakeDamagedSurface(
  std::mt19937& random, int minimumSize, int sizeRange, bool damaged)
{
  DamagedSurface surface;
  std::vector<Triangle> faces;
  std::int64_t vertexCount = 0;
  long long& expectedGenus = surface.ExpectedGenus;
  const int shells = surface.Shells = 1 + int(random() % 3);
  for (int s = 0; s < shells; ++s)
  {
    const int kind = int(random() % 5); // 0, 1: sphere; 2, 3: torus; 4: Klein bottle
    std::int64_t count = 0;
    const auto shell = ClosedSurface(minimumSize + int(random() % unsigned(sizeRange)),
      kind < 2 ? 0 : minimumSize + int(random() % unsigned(sizeRange)), kind == 4, vertexCount,
      count);
    faces.insert(faces.end(), shell.begin(), shell.end());
    vertexCount += count;
    expectedGenus = kind == 4 || expectedGenus < 0 ? -1 : expectedGenus + (kind < 2 ? 0 : 1);
  }
  const int damage = surface.Damage = damaged ? 1 + int(random() % 4) : 0;
  std::vector<std::int64_t> weldTo{ std::vector<std::int64_t>(std::size_t(vertexCount)) };
  std::iota(weldTo.begin(), weldTo.end(), 0);
  for (int d = 0; d < damage; ++d)
  {
    const std::size_t f = random() % faces.size();
    switch (random() % 6)
    {
      case 0:
        std::swap(faces[f][0], faces[f][1]);
        break;
      case 1:
        faces.erase(faces.begin() + std::ptrdiff_t(f));
        break;
      case 2:
        faces.push_back(faces[f]);
        break;
      case 3:
        faces.push_back({ { std::int64_t(random() % std::uint64_t(vertexCount)),
          std::int64_t(random() % std::uint64_t(vertexCount)),
          std::int64_t(random() % std::uint64_t(vertexCount)) } });
        break;
      default: // two vertices at one point
        weldTo[random() % weldTo.size()] = std::int64_t(random() % weldTo.size());
        break;
    }
  }
  // Points: one per vertex at distinct coordinates (0.0 and -0.0 for vertex 0), or, half of
  // the time, three per triangle as in an STL file; triangles in random order.
  std::shuffle(faces.begin(), faces.end(), random);
  std::vector<std::int64_t> label{ std::vector<std::int64_t>(std::size_t(vertexCount)) };
  std::iota(label.begin(), label.end(), 0);
  std::shuffle(label.begin(), label.end(), random);
  auto coordinates = [&](std::int64_t v, bool negativeZero) -> dig::Point3 {
    const double x = double(label[std::size_t(weldTo[std::size_t(v)])]);
    return { { x == 0 && negativeZero ? -0.0 : x, 0.5 * x, -x } };
  };
  dig::TriangleSoup& soup = surface.Soup;
  const bool unshared = random() % 2 == 0;
  if (unshared)
  {
    for (const Triangle& f : faces)
    {
      Triangle t;
      for (int k = 0; k < 3; ++k)
      {
        t[std::size_t(k)] = std::int64_t(soup.Points.size());
        soup.Points.push_back(coordinates(f[std::size_t(k)], random() % 2 == 0));
      }
      soup.Triangles.push_back(t);
    }
  }
  else
  {
    for (std::int64_t v = 0; v < vertexCount; ++v)
    {
      soup.Points.push_back(coordinates(v, v % 2 == 1));
    }
    soup.Points.push_back({ { 1e9, 1e9, 1e9 } }); // a point no triangle uses
    soup.Triangles.assign(faces.begin(), faces.end());
  }
  return surface;
}
} // namespace

// Hundreds of soups, closed surfaces of known genus and the same after random damage (flipped,
// removed, repeated and random faces, vertices welded together, points repeated per triangle,
// shuffled ids): every count, flag, genus and component label against the brute-force oracle.
TEST(MeshTopology, AgreesWithBruteForceOnDamagedSurfaces)
{
  std::mt19937 random(20261215u);
  int withGenus = 0, damaged = 0, open = 0, nonManifold = 0, nonOrientable = 0, unoriented = 0;
  for (int trial = 0; trial < 600; ++trial)
  {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const DamagedSurface surface = MakeDamagedSurface(random, 3, 4, trial >= 100);
    const int damage = surface.Damage;
    const dig::TriangleSoup& soup = surface.Soup;
    const long long expectedGenus = surface.ExpectedGenus;
    const int shells = surface.Shells;
    damaged += damage > 0 ? 1 : 0;
    std::vector<std::int32_t> components;
    const auto got = dig::MeshTopology::Compute(soup, &components);
    const auto want = BruteForce(soup);
    const auto& w = want.Result;
    ExpectSameTopology(got, w);
    EXPECT_EQ(components, want.ComponentOfTriangle);
    // Without the labels, components are numbered by vertex instead: the same counts.
    ExpectSameTopology(dig::MeshTopology::Compute(soup), w);
    if (damage == 0)
    {
      // Undamaged: the generator's own answer, so the oracle is checked too.
      EXPECT_EQ(w.Genus, expectedGenus);
      EXPECT_EQ(w.Components, shells);
      EXPECT_EQ(w.IsOriented, expectedGenus >= 0);
      EXPECT_TRUE(w.IsClosed && w.IsManifold);
    }
    withGenus += got.HasGenus() ? 1 : 0;
    open += got.IsClosed ? 0 : 1;
    nonManifold += got.IsManifold ? 0 : 1;
    nonOrientable += got.IsManifold && !got.IsOrientable ? 1 : 0;
    unoriented += got.IsOrientable && !got.IsOriented ? 1 : 0;
  }
  std::printf("%d with a genus, %d open, %d non-manifold, %d non-orientable, %d not oriented\n",
    withGenus, open, nonManifold, nonOrientable, unoriented);
  // The trials must give every kind of answer, or the test proves little.
  EXPECT_EQ(damaged, 500);
  for (int count : { withGenus, open, nonManifold, nonOrientable, unoriented })
  {
    EXPECT_GE(count, 30);
  }
}

// Surfaces of tens of thousands of faces, so that the parallel passes (the weld's claims, the
// stars, the concurrent unions) span many chunks: on 1 and 2 threads, every count, flag, genus
// and component label against the brute-force oracle.
TEST(MeshTopology, LargeSurfacesAgreeWithBruteForceOnOneAndTwoThreads)
{
  const int threadsBefore = vtkSMPTools::GetEstimatedNumberOfThreads();
  std::mt19937 random(20261225u);
  int withGenus = 0, withoutGenus = 0;
  long long largestSoup = 0;
  for (int trial = 0; trial < 12; ++trial)
  {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const DamagedSurface surface = MakeDamagedSurface(random, 80, 180, trial % 3 != 0);
    const auto want = BruteForce(surface.Soup);
    for (int threads : { 1, 2 })
    {
      SCOPED_TRACE(std::to_string(threads) + " threads");
      vtkSMPTools::Initialize(threads);
      std::vector<std::int32_t> components;
      const auto got = dig::MeshTopology::Compute(surface.Soup, &components);
      ExpectSameTopology(got, want.Result);
      EXPECT_EQ(components, want.ComponentOfTriangle);
      ExpectSameTopology(dig::MeshTopology::Compute(surface.Soup), want.Result);
    }
    (want.Result.Genus >= 0 ? withGenus : withoutGenus) += 1;
    largestSoup = std::max(largestSoup, (long long)surface.Soup.Points.size());
  }
  vtkSMPTools::Initialize(threadsBefore);
  std::printf("%d with a genus, %d without; largest soup %lld points\n", withGenus, withoutGenus,
    largestSoup);
  EXPECT_GE(withGenus, 3);
  EXPECT_GE(withoutGenus, 3);
  EXPECT_GE(largestSoup, 200000); // many 16384-point chunks
}
