// SPDX-License-Identifier: BSD-3-Clause
// dig's mesh readers (Applications/digMeshReader.h): every format reads back the shipped meshes
// with their triangles and topology, hand-made files give exactly their cells, and broken
// files give an error that says where and what, never a crash or a different mesh.
#include "digMeshInput.h"
#include "digMeshReader.h"
#include "digMeshTopology.h"
#include "digTestMeshes.h"
#include "digTriangleSoup.h"

#include <vtkCellArray.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataWriter.h>
#include <vtkStructuredPointsWriter.h>
#include <vtkTriangleFilter.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
std::string WorkDir()
{
  const std::string dir = std::string(::testing::TempDir()) + "dig-mesh-readers";
  std::system(("mkdir -p '" + dir + "'").c_str());
  return dir;
}

std::string Write(const std::string& name, const std::string& bytes)
{
  const std::string path = WorkDir() + "/" + name;
  digtest::WriteFileBytes(path, bytes);
  return path;
}

/// The cells of a cell array as id lists.
std::vector<std::vector<vtkIdType>> Cells(vtkCellArray* cells)
{
  std::vector<std::vector<vtkIdType>> result;
  digtest::ForEachCell(
    cells, [&](vtkIdType n, const vtkIdType* ids) { result.emplace_back(ids, ids + n); });
  return result;
}

dig::MeshTopologyResult Topology(vtkPolyData* mesh)
{
  dig::TriangleSoup soup;
  dig::SoupReport report;
  dig::BuildTriangleSoup(mesh, 1.0, soup, report);
  EXPECT_TRUE(report.BadCell.empty()) << report.BadCell;
  return dig::MeshTopology::Compute(soup);
}

vtkSmartPointer<vtkPolyData> MustRead(const std::string& path)
{
  std::string error;
  vtkSmartPointer<vtkPolyData> mesh = dig::ReadMesh(path, error);
  EXPECT_TRUE(mesh) << path << ": " << error;
  EXPECT_TRUE(error.empty()) << error;
  return mesh ? mesh : vtkSmartPointer<vtkPolyData>::New();
}

std::string MustFail(const std::string& path)
{
  std::string error;
  vtkSmartPointer<vtkPolyData> mesh = dig::ReadMesh(path, error);
  EXPECT_FALSE(mesh) << path << " was read (" << (mesh ? mesh->GetNumberOfPolys() : 0)
                     << " polygons)";
  EXPECT_FALSE(error.empty()) << path;
  return error;
}

#define EXPECT_HAS(text, piece)                                                                    \
  EXPECT_NE((text).find(piece), std::string::npos) << "no '" << (piece) << "' in: " << (text)

std::string Bytes(const void* data, std::size_t size)
{
  return std::string(static_cast<const char*>(data), size);
}

/// A binary STL of the given triangles (9 floats each), with `declared` in the header.
std::string BinarySTL(const std::vector<std::array<float, 9>>& triangles, std::uint32_t declared)
{
  std::string bytes(80, ' ');
  bytes += Bytes(&declared, 4);
  for (const auto& t : triangles)
  {
    const float normal[3] = { 0, 0, 0 };
    bytes += Bytes(normal, 12) + Bytes(t.data(), 36) + std::string(2, '\0');
  }
  return bytes;
}
} // namespace

TEST(MeshReaders, ShippedMeshesReadBackInEveryFormat)
{
  for (const char* name : { "mug.vtp", "icosahedron.vtp", "torus.stl" })
  {
    vtkSmartPointer<vtkPolyData> original = MustRead(digtest::DataPath(name));
    // vtkOBJWriter and vtkPLYWriter write triangles as they are; make sure they are triangles.
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputData(original);
    triangles->Update();
    vtkPolyData* mesh = triangles->GetOutput();
    const dig::MeshTopologyResult expected = Topology(mesh);
    ASSERT_TRUE(expected.HasGenus()) << name;
    double bounds[6];
    mesh->GetBounds(bounds);
    for (const std::string& path : digtest::WriteMeshFiles(mesh, WorkDir() + "/" + name + "-copy"))
    {
      SCOPED_TRACE(path);
      vtkSmartPointer<vtkPolyData> read = MustRead(path);
      EXPECT_EQ(read->GetNumberOfPolys(), mesh->GetNumberOfPolys());
      const dig::MeshTopologyResult got = Topology(read);
      EXPECT_EQ(got.Faces, expected.Faces);
      EXPECT_EQ(got.EulerCharacteristic, expected.EulerCharacteristic);
      EXPECT_EQ(got.Components, expected.Components);
      EXPECT_EQ(got.Genus, expected.Genus);
      double readBounds[6];
      read->GetBounds(readBounds);
      for (int i = 0; i < 6; ++i)
      {
        EXPECT_NEAR(readBounds[i], bounds[i], 1e-5 * (1 + std::fabs(bounds[i])));
      }
    }
  }
}

TEST(MeshReaders, HandMadeFilesGiveExactlyTheirCells)
{
  const std::vector<std::vector<vtkIdType>> tetrahedron = { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 },
    { 1, 2, 3 } };
  struct Case
  {
    const char* Name;
    std::string Text;
  };
  const Case cases[] = {
    { "tetra.off", "OFF\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n" },
    // Counts on the keyword's line, comments, CRLF, colours after the faces.
    { "tetra-crlf.off",
      "OFF 4 4 6\r\n# comment\r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n0 0 1\r\n"
      "3 0 2 1 255 0 0\r\n3 0 1 3\r\n3 0 3 2 0.5 0.5 0.5 1\r\n3 1 2 3\r\n" },
    // COFF: a colour after every vertex.
    { "tetra.coff.off",
      "COFF\n4 4 0\n0 0 0 1 0 0 1\n1 0 0 0 1 0 1\n0 1 0 0 0 1 1\n0 0 1 1 1 1 1\n"
      "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n" },
    // i, i/t, i//n, i/t/n, a relative index, a forward reference, other statements skipped.
    { "tetra.obj",
      "# tetrahedron\nmtllib x.mtl\no tetra\nv 0 0 0\nv 1 0 0\nvt 0 0\nvn 0 0 1\n"
      "f 1 3/1 2//1\nv 0 1 0\nv 0 0 1 1.0\ng side\nusemtl m\ns off\n"
      "f 1/1/1 2 -1\nf 1 4 3\nf 2 3 4\n" },
    { "tetra.ply",
      "ply\nformat ascii 1.0\ncomment made by hand\nelement vertex 4\n"
      "property float x\nproperty float y\nproperty float z\nproperty uchar red\n"
      "element face 4\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0 1\n1 0 0 2\n0 1 0 3\n0 0 1 4\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n" },
    { "tetra-ascii.stl",
      "solid t\n"
      "facet normal 0 0 -1\n outer loop\n  vertex 0 0 0\n  vertex 0 1 0\n  vertex 1 0 0\n "
      "endloop\nendfacet\n"
      "facet normal 0 -1 0\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n  vertex 0 0 1\n "
      "endloop\nendfacet\n"
      "endsolid t\nSOLID second\n"
      "FACET NORMAL -1 0 0\n OUTER LOOP\n  VERTEX 0 0 0\n  VERTEX 0 0 1\n  VERTEX 0 1 0\n "
      "ENDLOOP\nENDFACET\n"
      "facet normal 1 1 1\n outer loop\n  vertex 1 0 0\n  vertex 0 1 0\n  vertex 0 0 1\n "
      "endloop\nendfacet\n"
      "endsolid second\n" },
  };
  const std::vector<std::vector<vtkIdType>> welded = { { 0, 1, 2 }, { 0, 2, 3 }, { 0, 3, 1 },
    { 2, 1, 3 } }; // STL: points numbered as they first appear
  // Each also after a UTF-8 byte-order mark, which some Windows editors write.
  for (const std::string mark : { "", "\xEF\xBB\xBF" })
  {
    for (const Case& c : cases)
    {
      SCOPED_TRACE(c.Name + std::string(mark.empty() ? "" : " after a byte-order mark"));
      vtkSmartPointer<vtkPolyData> mesh = MustRead(Write(c.Name, mark + c.Text));
      const bool stl = std::string(c.Name).find(".stl") != std::string::npos;
      EXPECT_EQ(mesh->GetNumberOfPoints(), 4);
      EXPECT_EQ(Cells(mesh->GetPolys()), stl ? welded : tetrahedron);
      double p[3];
      mesh->GetPoint(stl ? 2 : 1, p);
      EXPECT_EQ(p[0], 1.0);
      EXPECT_EQ(p[1], 0.0);
      EXPECT_EQ(p[2], 0.0);
    }
  }
  // Binary PLY in both byte orders, with a double coordinate and an int count list.
  for (const bool big : { false, true })
  {
    std::string bytes = std::string("ply\nformat ") +
      (big ? "binary_big_endian" : "binary_little_endian") +
      " 1.0\nelement vertex 4\nproperty double x\nproperty float y\nproperty float z\n"
      "element face 4\nproperty list int uint vertex_indices\nend_header\n";
    auto put = [&](const void* value, std::size_t size) {
      std::string raw = Bytes(value, size);
      if (big)
      {
        std::reverse(raw.begin(), raw.end());
      }
      bytes += raw;
    };
    const double xs[4] = { 0, 1, 0, 0 };
    const float ys[4] = { 0, 0, 1, 0 }, zs[4] = { 0, 0, 0, 1 };
    for (int i = 0; i < 4; ++i)
    {
      put(&xs[i], 8);
      put(&ys[i], 4);
      put(&zs[i], 4);
    }
    for (const auto& face : tetrahedron)
    {
      const std::int32_t n = 3;
      put(&n, 4);
      for (vtkIdType id : face)
      {
        const std::uint32_t u = std::uint32_t(id);
        put(&u, 4);
      }
    }
    SCOPED_TRACE(big ? "big endian" : "little endian");
    vtkSmartPointer<vtkPolyData> mesh = MustRead(Write("tetra-binary.ply", bytes));
    EXPECT_EQ(mesh->GetNumberOfPoints(), 4);
    EXPECT_EQ(Cells(mesh->GetPolys()), tetrahedron);
  }
  // Binary STL: 12 corners welded to 4 points.
  const std::vector<std::array<float, 9>> stl = { { 0, 0, 0, 0, 1, 0, 1, 0, 0 },
    { 0, 0, 0, 1, 0, 0, 0, 0, 1 }, { 0, 0, 0, 0, 0, 1, 0, 1, 0 }, { 1, 0, 0, 0, 1, 0, 0, 0, 1 } };
  vtkSmartPointer<vtkPolyData> binary = MustRead(Write("tetra.STL", BinarySTL(stl, 4)));
  EXPECT_EQ(binary->GetNumberOfPoints(), 4);
  EXPECT_EQ(binary->GetNumberOfPolys(), 4);
  EXPECT_TRUE(Topology(binary).IsClosed);
  // An OFF quad stays one polygon of four points (the filters triangulate it).
  vtkSmartPointer<vtkPolyData> quad =
    MustRead(Write("quad.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n"));
  EXPECT_EQ(Cells(quad->GetPolys()), (std::vector<std::vector<vtkIdType>>{ { 0, 1, 2, 3 } }));
  // An unstructured grid of one tetrahedron gives its four faces.
  {
    vtkNew<vtkUnstructuredGrid> grid;
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(0, 0, 0);
    points->InsertNextPoint(1, 0, 0);
    points->InsertNextPoint(0, 1, 0);
    points->InsertNextPoint(0, 0, 1);
    grid->SetPoints(points);
    const vtkIdType ids[4] = { 0, 1, 2, 3 };
    grid->InsertNextCell(VTK_TETRA, 4, ids);
    vtkNew<vtkXMLUnstructuredGridWriter> writer;
    writer->SetInputData(grid);
    const std::string path = WorkDir() + "/tetra.vtu";
    writer->SetFileName(path.c_str());
    writer->Write();
    vtkSmartPointer<vtkPolyData> surface = MustRead(path);
    EXPECT_EQ(surface->GetNumberOfPolys(), 4);
    EXPECT_EQ(Topology(surface).Genus, 0);
  }
}

TEST(MeshReaders, BrokenTextFilesSayWhereAndWhat)
{
  const std::string tetra =
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  const std::string plyHeader = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\n"
                                "property float y\nproperty float z\nelement face 1\n"
                                "property list uchar int vertex_indices\nend_header\n"
                                "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
  struct Case
  {
    const char* Name;
    std::string Text;
    const char* Message;
  };
  const Case cases[] = {
    { "empty.obj", "", "" }, // an OBJ without faces is read; the filters say it has none
    { "next.obj", tetra + "f 1 2 5\n",
      "line 9: a face names vertex 5, but the file has 4 vertices (1 .. 4)" },
    { "zero.obj", tetra + "f 0 1 2\n",
      "line 9: face 5 names vertex 0; OBJ numbers vertices from 1" },
    { "relative.obj", tetra + "f -1 -2 -5\n",
      "line 9: face 5 names vertex -5 (relative), but only 4 vertices precede it" },
    { "two.obj", tetra + "f 1 2\n", "line 9: face 5 has 2 vertices (at least 3 needed)" },
    { "word.obj", tetra + "f 1 2 x\n", "line 9: face 5: 'x' is not a vertex reference" },
    { "nan.obj", "v 0 nan 0\n", "line 1: a coordinate is 'nan' (NaN or infinite)" },
    { "short.obj", "v 0 0\n", "line 1: a vertex needs x y z" },
    { "garbage.obj", "v 0 0 0 0 0 0 0 0 0\n", "line 1: a vertex needs x y z" },
    { "empty.off", "", "the file is empty" },
    { "keyword.off", "PLY\n", "line 1: an OFF file starts with the keyword OFF, got 'PLY'" },
    { "homogeneous.off", "4OFF\n1 0 0\n", "'4OFF' is not supported" },
    { "binary.off", "OFF BINARY\n", "binary OFF is not supported" },
    { "counts.off", "OFF\n4 4\n",
      "line 2: expected 'vertices faces edges' (three integers), got 2 values" },
    { "negative.off", "OFF\n-4 4 0\n", "negative count" },
    { "huge.off", "OFF\n353535235358 6 0\n0 0 0\n",
      "line 3: the file ends after 1 of 353535235358 vertices (the header declares 353535235358 "
      "vertices and 6 faces, more than the 6 bytes after it can hold)" },
    { "vertex.off", "OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n",
      "line 4: vertex 1 has 2 values; OFF expects 3" },
    { "face.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n",
      "line 6: face 0 names vertex 3, but the file has 3 vertices (0 .. 2)" },
    { "fewer.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n",
      "line 6: face 0 has 0 vertices (a face needs at least 3); it looks like a vertex: the "
      "header counts 3 vertices" },
    { "twogon.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n",
      "line 6: face 0 has 2 vertices (a face needs at least 3)" },
    { "missing.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
      "the file ends after 1 of 2 faces" },
    { "extra.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n",
      "line 7: unexpected '3' after the last of 1 faces" },
    { "indices.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n",
      "face 0 declares 4 vertices but the line has 3 values" },
    { "magic.ply", "plx\n", "line 1: a PLY file starts with the line 'ply'" },
    { "format.ply", "ply\nformat ascii 2.0\n", "PLY version '2.0' is not supported" },
    { "noheaderend.ply", "ply\nformat ascii 1.0\nelement vertex 1\n",
      "the file ends inside the header" },
    { "type.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n",
      "unknown property type 'quad'" },
    { "novertex.ply",
      "ply\nformat ascii 1.0\nelement face 0\nproperty list uchar int vertex_indices\nend_header\n",
      "no 'vertex' element" },
    { "noxyz.ply",
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n0 "
      "0\n",
      "lacks an x, y or z property" },
    { "counts.ply",
      "ply\nformat ascii 1.0\nelement vertex 999999999\nproperty float x\nproperty float "
      "y\nproperty float z\nend_header\n0 0 0\n",
      "need at least 5999999993 bytes, but 6 follow the header" },
    { "faceid.ply", plyHeader + "3 0 1 4\n",
      "line 14: face 0, property 'vertex_indices': it names vertex 4, but the file has 4 vertices "
      "(0 .. 3)" },
    { "negative.ply", plyHeader + "3 0 1 -1\n", "it names vertex -1" },
    { "list.ply", plyHeader + "200 0 1 2\n",
      "a list of 200 values, more than the rest of the file holds" },
    { "trailing.ply", plyHeader + "3 0 1 2\n7\n",
      "data after the last element the header declares" },
    { "float.ply", plyHeader + "3 0 1 2.5\n", "must be an integer, got '2.5'" },
    { "nan.ply",
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float "
      "z\nend_header\n0 inf 0\n",
      "a NaN or infinite coordinate" },
    { "nosolid.stl", "facet normal 0 0 1\n",
      "too short for a binary STL (19 bytes; the header alone is 84) and not ASCII STL" },
    { "four.stl",
      "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nvertex 1 "
      "1 0\nendloop\nendfacet\nendsolid\n",
      "line 7: facet 0 has more than 3 vertices" },
    { "two.stl",
      "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 "
      "0\nendloop\nendfacet\nendsolid\n",
      "line 6: facet 0 has 2 vertices" },
    { "open.stl",
      "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 "
      "0\nendloop\nendfacet\n",
      "the file ends inside a solid (no 'endsolid')" },
    { "word.stl", "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 zero 0\n",
      "line 4: a coordinate must be a number, got 'zero'" },
    { "unknown.xyz", "0 0 0\n",
      "unknown extension '.xyz' (accepted, in any case: .vtp, .vtk, .vtu, .stl, .obj, .ply, "
      ".off)" },
    { "noextension", "0 0 0\n", "unknown extension ''" },
  };
  for (const Case& c : cases)
  {
    SCOPED_TRACE(c.Name);
    const std::string path = Write(c.Name, c.Text);
    if (std::strlen(c.Message) == 0)
    {
      EXPECT_EQ(MustRead(path)->GetNumberOfPolys(), 0);
      continue;
    }
    EXPECT_HAS(MustFail(path), c.Message);
  }
}

TEST(MeshReaders, BrokenBinaryFilesSayWhereAndWhat)
{
  const std::vector<std::array<float, 9>> one = { { 0, 0, 0, 1, 0, 0, 0, 1, 0 } };
  EXPECT_HAS(MustFail(Write("truncated.stl", BinarySTL(one, 1).substr(0, 120))),
    "truncated binary STL: the header declares 1 triangles, 84 + 50 x 1 = 134 bytes, but the file "
    "has 120");
  EXPECT_HAS(MustFail(Write("count.stl", BinarySTL(one, 3))),
    "truncated binary STL: the header declares 3 triangles");
  EXPECT_HAS(MustFail(Write("long.stl", BinarySTL(one, 1) + "xx")),
    "binary STL of the wrong size: the header declares 1 triangles");
  const float nan = std::nanf("");
  EXPECT_HAS(MustFail(Write("nan.stl", BinarySTL({ { 0, 0, 0, nan, 0, 0, 0, 1, 0 } }, 1))),
    "byte 108: vertex 1 of triangle 0 has a NaN or infinite coordinate");
  // A binary STL whose header starts with "solid" but whose size is wrong says both.
  std::string solid = BinarySTL(one, 2);
  solid.replace(0, 5, "solid");
  EXPECT_HAS(MustFail(Write("solid.stl", solid)), "neither ASCII STL (line 1");
  // Binary PLY cut inside the faces.
  std::string ply = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
                    "property float y\nproperty float z\nelement face 1\n"
                    "property list uchar int vertex_indices\nend_header\n";
  const float xyz[9] = { 0, 0, 0, 1, 0, 0, 0, 1, 0 };
  ply += Bytes(xyz, sizeof(xyz));
  const unsigned char three = 3;
  const std::int32_t ids[3] = { 0, 1, 2 };
  const std::string whole = ply + Bytes(&three, 1) + Bytes(ids, sizeof(ids));
  EXPECT_EQ(MustRead(Write("whole.ply", whole))->GetNumberOfPolys(), 1);
  EXPECT_HAS(MustFail(Write("cut.ply", whole.substr(0, whole.size() - 3))),
    "more than the rest of the file holds");
  std::string bad = whole;
  const std::int32_t far = 1 << 30;
  std::memcpy(&bad[bad.size() - 4], &far, 4);
  EXPECT_HAS(MustFail(Write("far.ply", bad)),
    "face 0, property 'vertex_indices': it names vertex 1073741824, but the file has 3 vertices");
}

TEST(MeshReaders, VTKFilesWithBadCellsAreRefusedBeforeAnyFilterWalksThem)
{
  // Polydata whose polygon names a point past the end, in XML and legacy form.
  vtkNew<vtkPolyData> mesh;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(0, 1, 0);
  mesh->SetPoints(points);
  vtkNew<vtkCellArray> polys;
  const vtkIdType ids[3] = { 0, 1, 7 };
  polys->InsertNextCell(3, ids);
  mesh->SetPolys(polys);
  {
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(mesh);
    const std::string path = WorkDir() + "/bad-id.vtp";
    writer->SetFileName(path.c_str());
    writer->Write();
    EXPECT_HAS(
      MustFail(path), "cell 0 (polygon 0) names point 7, but the mesh has 3 points (ids 0 .. 2)");
  }
  {
    vtkNew<vtkPolyDataWriter> writer;
    writer->SetInputData(mesh);
    const std::string path = WorkDir() + "/bad-id.vtk";
    writer->SetFileName(path.c_str());
    writer->Write();
    EXPECT_HAS(MustFail(path), "cell 0 (polygon 0) names point 7");
  }
  // Unstructured grids: an id past the end, a tetrahedron with three points, a quadratic cell.
  auto grid = [&](int type, std::vector<vtkIdType> cell, const std::string& name) {
    vtkNew<vtkUnstructuredGrid> g;
    vtkNew<vtkPoints> p;
    for (int i = 0; i < 10; ++i)
    {
      p->InsertNextPoint(i, i * i, i % 3);
    }
    g->SetPoints(p);
    g->InsertNextCell(type, vtkIdType(cell.size()), cell.data());
    vtkNew<vtkXMLUnstructuredGridWriter> writer;
    writer->SetInputData(g);
    const std::string path = WorkDir() + "/" + name;
    writer->SetFileName(path.c_str());
    writer->Write();
    return path;
  };
  EXPECT_HAS(MustFail(grid(VTK_TETRA, { 0, 1, 2, 99 }, "far.vtu")),
    "cell 0 names point 99, but the mesh has 10 points");
  EXPECT_HAS(MustFail(grid(VTK_TETRA, { 0, 1, 2 }, "short.vtu")),
    "cell 0 of type 10 has 3 points (4 expected)");
  EXPECT_HAS(MustFail(grid(VTK_QUADRATIC_TRIANGLE, { 0, 1, 2, 3, 4, 5 }, "quadratic.vtu")),
    "cell 0 has type 22, which is not supported");
  // A legacy file that holds an image.
  vtkNew<vtkImageData> image;
  image->SetDimensions(2, 2, 2);
  vtkNew<vtkStructuredPointsWriter> writer;
  writer->SetInputData(image);
  const std::string path = WorkDir() + "/image.vtk";
  writer->SetFileName(path.c_str());
  writer->Write();
  EXPECT_HAS(MustFail(path),
    "the legacy VTK file holds vtkStructuredPoints, not polydata or an unstructured grid");
  // VTK's own messages about a broken file become the error.
  EXPECT_FALSE(MustFail(Write("garbage.vtp", "<VTKFile type=\"PolyData\"><<<")).empty());
  EXPECT_FALSE(
    MustFail(Write("garbage.vtk",
               "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n0 0\n"))
      .empty());
}

TEST(MeshReaders, FilesThatAreNotThereOrNotFiles)
{
  EXPECT_HAS(MustFail(WorkDir() + "/no-such.off"), "cannot open it (No such file or directory)");
  EXPECT_HAS(MustFail(WorkDir() + "/no-such.vtp"), "cannot open it (No such file or directory)");
  const std::string folder = WorkDir() + "/folder.stl";
  std::system(("mkdir -p '" + folder + "'").c_str());
  EXPECT_HAS(MustFail(folder), "it is not a regular file");
}
