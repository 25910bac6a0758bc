// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MakeDataMeshes.cxx
 * @brief Regenerates the shipped meshes in Data/: mug.vtp (a closed genus-1 cup with a handle),
 * icosahedron.vtp and torus.stl. Usage: MakeDataMeshes [output folder, default Data/].
 * Not run by ctest: the files are committed, and the tests read them.
 */
#include "digTestMeshes.h"

#include <vtkCellArray.h>
#include <vtkCleanPolyData.h>
#include <vtkDoubleArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkSTLWriter.h>
#include <vtkTriangleFilter.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

namespace
{
// Mug geometry (world units). The cup is the solid swept by revolving a U-shaped profile of
// half-thickness `Wall` about z; the handle is the outer part of a torus standing in the xz plane.
constexpr double Wall = 0.09;         // half the wall thickness: the wall is 0.18 thick
constexpr double OuterRadius = 1.0;   // outside of the wall
constexpr double Height = 2.0;        // bottom at z = 0, rounded rim at z = Height
constexpr double HandleCentreX = 1.0; // handle torus centre (x, 0, z), axis along y
constexpr double HandleCentreZ = 1.05;
constexpr double HandleRadius = 0.55;            // centre line of the handle
constexpr double HandleTube = 0.13;              // handle thickness / 2
constexpr double HandleCut = OuterRadius - Wall; // the handle ends mid-wall

double SegmentDistance(double px, double py, double ax, double ay, double bx, double by)
{
  const double dx = bx - ax, dy = by - ay;
  const double t = std::clamp(((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  return std::hypot(px - ax - t * dx, py - ay - t * dy);
}

/// Negative inside the mug. The U profile (bottom segment, then the wall up to the rim) gives a
/// closed bottom, an open cavity and rounded outer edges for free.
double MugFunction(double x, double y, double z)
{
  const double rho = std::hypot(x, y);
  const double wallCentre = OuterRadius - Wall;
  const double bottomCentre = Wall, rimCentre = Height - Wall;
  const double cup = std::min(SegmentDistance(rho, z, 0.0, bottomCentre, wallCentre, bottomCentre),
                       SegmentDistance(rho, z, wallCentre, bottomCentre, wallCentre, rimCentre)) -
    Wall;

  // Only the handle's outer arc is kept (x beyond the middle of the wall): both ends are buried in
  // the wall, so cup and handle together bound one tunnel, genus 1.
  const double ring = std::hypot(x - HandleCentreX, z - HandleCentreZ) - HandleRadius;
  const double handle = std::max(std::hypot(ring, y) - HandleTube, HandleCut - x);
  return std::min(cup, handle);
}

/// Isosurface of MugFunction with grid spacing `spacing`.
vtkSmartPointer<vtkPolyData> SampleMug(double spacing)
{
  const double margin = 3 * spacing;
  const double bounds[6] = { -OuterRadius - margin,
    HandleCentreX + HandleRadius + HandleTube + margin, -OuterRadius - margin, OuterRadius + margin,
    -margin, Height + margin };
  return digtest::ExtractClosedIsosurface(MugFunction, bounds, spacing);
}

/// Triangles that repeat a vertex or have zero area.
vtkIdType CountDegenerateTriangles(vtkPolyData* mesh)
{
  vtkIdType degenerate = 0;
  digtest::ForEachCell(mesh->GetPolys(), [&](vtkIdType size, const vtkIdType* ids) {
    degenerate += digtest::IsDegenerateTriangle(mesh, size, ids) ? 1 : 0;
  });
  return degenerate;
}

/// Prints the mesh's topology; false unless it is closed, manifold, degenerate-free with this chi.
bool Report(const std::string& name, vtkPolyData* mesh, long long expectedChi)
{
  const digtest::MeshTopology topology = digtest::ComputeMeshTopology(mesh);
  const vtkIdType degenerate = CountDegenerateTriangles(mesh);
  double bounds[6];
  mesh->GetBounds(bounds);
  std::printf(
    "%-16s %7lld triangles %7lld vertices chi %3lld genus %2d boundary %d non-manifold %d "
    "degenerate %lld volume %.4f bounds [%.3f %.3f] [%.3f %.3f] [%.3f %.3f]\n",
    name.c_str(), topology.Faces, topology.Vertices, topology.EulerCharacteristic, topology.Genus,
    topology.BoundaryEdges, topology.NonManifoldEdges, static_cast<long long>(degenerate),
    digtest::SignedVolume(mesh), bounds[0], bounds[1], bounds[2], bounds[3], bounds[4], bounds[5]);
  return topology.EulerCharacteristic == expectedChi && topology.BoundaryEdges == 0 &&
    topology.NonManifoldEdges == 0 && topology.Components == 1 && degenerate == 0;
}

bool WriteVTP(vtkPolyData* mesh, const std::string& path)
{
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(mesh);
  writer->SetFileName(path.c_str());
  writer->SetDataModeToBinary();
  writer->SetCompressorTypeToZLib();
  return writer->Write() == 1;
}
} // namespace

int main(int argc, char* argv[])
{
  const std::string folder = argc > 1 ? argv[1] : DIG_DATA_DIR;
  bool ok = true;

  auto mug = SampleMug(0.04);
  if (digtest::SignedVolume(mug) < 0.0)
  {
    mug = digtest::ReverseOrientation(mug);
  }
  ok = Report("mug", mug, 0) && ok;
  ok = WriteVTP(mug, folder + "/mug.vtp") && ok;

  auto icosahedron = digtest::MakeIcosahedron();
  ok = Report("icosahedron", icosahedron, 2) && ok;
  ok = WriteVTP(icosahedron, folder + "/icosahedron.vtp") && ok;

  auto torus = digtest::MakeTorus(1.0, 0.4, 48, 24);
  ok = Report("torus", torus, 0) && ok;
  vtkNew<vtkSTLWriter> stl;
  stl->SetInputData(torus);
  stl->SetFileName((folder + "/torus.stl").c_str());
  stl->SetFileTypeToBinary();
  ok = stl->Write() == 1 && ok;

  if (!ok)
  {
    std::cerr << "MakeDataMeshes: a mesh is not what it should be, or could not be written\n";
    return 1;
  }
  return 0;
}
