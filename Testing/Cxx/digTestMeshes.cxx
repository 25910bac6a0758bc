// SPDX-License-Identifier: BSD-3-Clause
#include "digTestMeshes.h"

#include "digMeshReader.h"

#include <vtkAppendFilter.h>
#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
#include <vtkCleanPolyData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkOBJWriter.h>
#include <vtkPLYReader.h>
#include <vtkPLYWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyDataWriter.h>
#include <vtkReverseSense.h>
#include <vtkSTLReader.h>
#include <vtkSTLWriter.h>
#include <vtkSphereSource.h>
#include <vtkTriangleFilter.h>
#include <vtkUnstructuredGrid.h>
#include <vtkUnstructuredGridWriter.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>
#include <vtkXMLWriter.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <unordered_map>

namespace digtest
{
namespace
{
using Vec3 = std::array<double, 3>;

Vec3 Sub(const double a[3], const double b[3])
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
Vec3 Sub(const Vec3& a, const Vec3& b)
{
  return Sub(a.data(), b.data());
}
Vec3 Cross(const Vec3& a, const Vec3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
double Dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/// A uniform double in [0, 1) from the raw 32-bit engine output. std::uniform_real_distribution
/// is implementation-defined, and the meshes must be the same with every standard library.
double UnitUniform(std::mt19937& engine)
{
  return static_cast<double>(engine()) / 4294967296.0;
}

/// Moves a point: `out` is where `in` goes.
using PointMove = std::function<void(const double in[3], double out[3])>;

/// The points of `mesh` in double precision, each moved by `move` (none: where they are).
vtkSmartPointer<vtkPoints> DoublePoints(vtkPolyData* mesh, const PointMove& move = {})
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    if (move)
    {
      double moved[3];
      move(p, moved);
      std::copy(moved, moved + 3, p);
    }
    points->SetPoint(i, p);
  }
  return points;
}

/// A copy of `mesh` (its arrays too) whose points are moved by `move`, in double precision.
vtkSmartPointer<vtkPolyData> MovedCopy(vtkPolyData* mesh, const PointMove& move)
{
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->DeepCopy(mesh);
  result->SetPoints(DoublePoints(mesh, move));
  return result;
}

/// The mesh with only its points (double precision) and polygons: no normals or other arrays,
/// so every generator returns the same kind of data.
vtkSmartPointer<vtkPolyData> PointsAndPolygons(vtkPolyData* mesh)
{
  vtkNew<vtkCellArray> polygons;
  polygons->DeepCopy(mesh->GetPolys());
  return MakePolyData(DoublePoints(mesh), polygons);
}

/// Reverses the mesh in place if its polygons face inward, so every generated mesh faces out.
void OrientOutward(vtkSmartPointer<vtkPolyData>& mesh)
{
  if (SignedVolume(mesh) < 0.0)
  {
    mesh = PointsAndPolygons(ReverseOrientation(mesh));
  }
}

/// Drops triangles that repeat a vertex or have zero area; returns how many were dropped.
vtkIdType RemoveDegenerateTriangles(vtkPolyData* mesh)
{
  vtkNew<vtkCellArray> kept;
  vtkIdType dropped = 0;
  ForEachCell(mesh->GetPolys(), [&](vtkIdType size, const vtkIdType* ids) {
    if (IsDegenerateTriangle(mesh, size, ids))
    {
      ++dropped;
    }
    else
    {
      kept->InsertNextCell(size, ids);
    }
  });
  if (dropped > 0)
  {
    mesh->SetPolys(kept);
  }
  return dropped;
}

/// Signed distance to the torus of major radius R, minor r, centred at (cx, 0, 0), axis z.
double TorusDistance(double x, double y, double z, double cx, double R, double r)
{
  const double ring = std::hypot(x - cx, y) - R;
  return std::hypot(ring, z) - r;
}

/// Union-find with path compression; `parity` (relative to the parent) supports the orientability
/// check, where each face carries a flip bit.
struct DisjointSets
{
  std::vector<vtkIdType> Parent;
  std::vector<unsigned char> Parity;

  explicit DisjointSets(vtkIdType n)
    : Parent(n)
    , Parity(n, 0)
  {
    std::iota(Parent.begin(), Parent.end(), vtkIdType(0));
  }
  /// Root of x; `parityToRoot` receives x's flip bit relative to the root.
  vtkIdType Find(vtkIdType x, unsigned char& parityToRoot)
  {
    unsigned char parity = 0;
    vtkIdType root = x;
    while (Parent[root] != root)
    {
      parity ^= Parity[root];
      root = Parent[root];
    }
    // Compress: point every node on the path straight at the root with its accumulated parity.
    unsigned char remaining = parity;
    while (Parent[x] != x)
    {
      const vtkIdType next = Parent[x];
      const unsigned char own = Parity[x];
      Parent[x] = root;
      Parity[x] = remaining;
      remaining ^= own;
      x = next;
    }
    parityToRoot = parity;
    return root;
  }
  vtkIdType Find(vtkIdType x)
  {
    unsigned char ignored;
    return Find(x, ignored);
  }
  /// Joins the sets of a and b requiring parity(a) ^ parity(b) == relation; false on conflict.
  bool Union(vtkIdType a, vtkIdType b, unsigned char relation = 0)
  {
    unsigned char pa, pb;
    const vtkIdType ra = Find(a, pa), rb = Find(b, pb);
    if (ra == rb)
    {
      return (pa ^ pb) == relation;
    }
    Parent[ra] = rb;
    Parity[ra] = pa ^ pb ^ relation;
    return true;
  }
};
} // namespace

vtkSmartPointer<vtkPolyData> MakePolyData(vtkPoints* points, vtkCellArray* polygons)
{
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(polygons);
  return mesh;
}

vtkSmartPointer<vtkPolyData> MakeTriangleMesh(const std::vector<std::array<double, 3>>& corners,
  const std::vector<std::array<vtkIdType, 3>>& faces)
{
  vtkNew<vtkPoints> points;
  for (const auto& c : corners)
  {
    points->InsertNextPoint(c.data());
  }
  vtkNew<vtkCellArray> cells;
  for (const auto& f : faces)
  {
    cells->InsertNextCell(3, f.data());
  }
  return MakePolyData(points, cells);
}

void ForEachCell(vtkCellArray* cells, const CellVisitor& visit)
{
  auto cell = vtk::TakeSmartPointer(cells->NewIterator());
  for (cell->GoToFirstCell(); !cell->IsDoneWithTraversal(); cell->GoToNextCell())
  {
    vtkIdType size;
    const vtkIdType* ids;
    cell->GetCurrentCell(size, ids);
    visit(size, ids);
  }
}

std::array<double, 3> TriangleNormal(vtkPolyData* mesh, const vtkIdType ids[3])
{
  double a[3], b[3], c[3];
  mesh->GetPoint(ids[0], a);
  mesh->GetPoint(ids[1], b);
  mesh->GetPoint(ids[2], c);
  return Cross(Sub(b, a), Sub(c, a));
}

bool IsDegenerateTriangle(vtkPolyData* mesh, vtkIdType size, const vtkIdType* ids)
{
  if (size != 3 || ids[0] == ids[1] || ids[1] == ids[2] || ids[2] == ids[0])
  {
    return true;
  }
  const Vec3 normal = TriangleNormal(mesh, ids);
  return Dot(normal, normal) == 0.0;
}

vtkSmartPointer<vtkPolyData> ExtractClosedIsosurface(
  const SignedFunction& inside, const double bounds[6], double spacing)
{
  int dims[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    dims[axis] =
      static_cast<int>(std::ceil((bounds[2 * axis + 1] - bounds[2 * axis]) / spacing)) + 1;
  }
  vtkNew<vtkImageData> grid;
  grid->SetOrigin(bounds[0], bounds[2], bounds[4]);
  grid->SetSpacing(spacing, spacing, spacing);
  grid->SetDimensions(dims);
  vtkNew<vtkDoubleArray> values;
  values->SetName("SignedFunction");
  values->SetNumberOfValues(static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2]);

  // Samples are kept at least `nudge` away from the iso value: a sample on (or within rounding of)
  // the surface makes marching cubes put several vertices at one grid point, which gives
  // zero-area triangles and pinched, non-manifold vertices.
  const double nudge = 1e-3 * spacing;
  vtkIdType index = 0;
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i, ++index)
      {
        double value =
          inside(bounds[0] + i * spacing, bounds[2] + j * spacing, bounds[4] + k * spacing);
        if (std::abs(value) < nudge)
        {
          value = value < 0.0 ? -nudge : nudge;
        }
        const bool onGridBoundary =
          i == 0 || j == 0 || k == 0 || i == dims[0] - 1 || j == dims[1] - 1 || k == dims[2] - 1;
        if (onGridBoundary && value < 0.0)
        {
          throw std::logic_error("isosurface: the sample box cuts the surface open");
        }
        values->SetValue(index, value);
      }
    }
  }
  grid->GetPointData()->SetScalars(values);

  vtkNew<vtkFlyingEdges3D> isosurface;
  isosurface->SetInputData(grid);
  isosurface->SetValue(0, 0.0);
  isosurface->ComputeNormalsOff();
  isosurface->ComputeGradientsOff();
  isosurface->ComputeScalarsOff();

  // Exact merging only (tolerance 0); collapsed polygons are deleted, not turned into lines.
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection(isosurface->GetOutputPort());
  clean->SetTolerance(0.0);
  clean->PointMergingOn();
  clean->ConvertPolysToLinesOff();
  clean->ConvertLinesToPointsOff();
  clean->ConvertStripsToPolysOff();
  clean->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);

  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(clean->GetOutputPort());
  triangles->PassVertsOff();
  triangles->PassLinesOff();
  triangles->Update();

  auto mesh = PointsAndPolygons(triangles->GetOutput());
  RemoveDegenerateTriangles(mesh);
  OrientOutward(mesh);
  return mesh;
}

double SignedVolume(vtkPolyData* mesh)
{
  double volume = 0.0;
  ForEachCell(mesh->GetPolys(), [&](vtkIdType size, const vtkIdType* ids) {
    double a[3], b[3], d[3];
    mesh->GetPoint(ids[0], a);
    for (vtkIdType i = 1; i + 1 < size; ++i)
    {
      mesh->GetPoint(ids[i], b);
      mesh->GetPoint(ids[i + 1], d);
      volume += a[0] * (b[1] * d[2] - b[2] * d[1]) + a[1] * (b[2] * d[0] - b[0] * d[2]) +
        a[2] * (b[0] * d[1] - b[1] * d[0]);
    }
  });
  return volume / 6.0;
}

vtkSmartPointer<vtkPolyData> MakeSphere(int triangles)
{
  // vtkSphereSource gives 2 * theta * (phi - 2) triangles; phi ~ theta / 2 keeps them squat.
  const int theta = std::max(3, static_cast<int>(std::lround(std::sqrt(triangles))));
  const int phi = std::max(3, static_cast<int>(std::lround(triangles / (2.0 * theta))) + 2);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(theta);
  sphere->SetPhiResolution(phi);
  sphere->LatLongTessellationOff();
  sphere->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);

  // Welds any seam or pole duplicates, so the sphere is closed without relying on the source.
  vtkNew<vtkCleanPolyData> weld;
  weld->SetInputConnection(sphere->GetOutputPort());
  weld->SetTolerance(0.0);
  weld->ConvertPolysToLinesOff();
  weld->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  weld->Update();
  auto mesh = PointsAndPolygons(weld->GetOutput());
  OrientOutward(mesh);
  return mesh;
}

vtkSmartPointer<vtkPolyData> MakeTorus(double R, double r, int nu, int nv)
{
  if (nu < 3 || nv < 3 || !(r > 0.0) || !(R > r))
  {
    throw std::invalid_argument("MakeTorus: need nu, nv >= 3 and R > r > 0");
  }
  const double twoPi = 2.0 * std::acos(-1.0);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int i = 0; i < nu; ++i)
  {
    const double u = twoPi * i / nu;
    for (int j = 0; j < nv; ++j)
    {
      const double v = twoPi * j / nv;
      const double ring = R + r * std::cos(v);
      points->InsertNextPoint(ring * std::cos(u), ring * std::sin(u), r * std::sin(v));
    }
  }
  auto id = [nu, nv](int i, int j) { return static_cast<vtkIdType>((i % nu) * nv + (j % nv)); };
  vtkNew<vtkCellArray> triangles;
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nv; ++j)
    {
      // d/du x d/dv points outward, so (u, u+1, then v+1) is counter-clockwise seen from outside.
      const vtkIdType lower[3] = { id(i, j), id(i + 1, j), id(i + 1, j + 1) };
      const vtkIdType upper[3] = { id(i, j), id(i + 1, j + 1), id(i, j + 1) };
      triangles->InsertNextCell(3, lower);
      triangles->InsertNextCell(3, upper);
    }
  }
  return MakePolyData(points, triangles);
}

vtkSmartPointer<vtkPolyData> MakeMultiTorus(int genus, int samples)
{
  if (genus < 1 || samples < 16)
  {
    throw std::invalid_argument("MakeMultiTorus: need genus >= 1 and samples >= 16");
  }
  // Each torus spans [-1, 1] in x and y and [-0.3, 0.3] in z; a pitch of 1.8 overlaps
  // neighbors' tubes in one lens-shaped region, so the union is a row of g handles.
  const double R = 0.7, r = 0.3, pitch = 1.8;
  const double halfRow = 0.5 * (genus - 1) * pitch;
  const double halfX = halfRow + R + r, halfY = R + r, halfZ = r;
  const int marginCells = 2;
  const double spacing = 2.0 * std::max(halfX, halfY) / (samples - 1 - 2 * marginCells);
  const double margin = marginCells * spacing;
  const double bounds[6] = { -halfX - margin, halfX + margin, -halfY - margin, halfY + margin,
    -halfZ - margin, halfZ + margin };

  auto rowOfTori = [=](double x, double y, double z) {
    double distance = std::numeric_limits<double>::infinity();
    for (int t = 0; t < genus; ++t)
    {
      distance = std::min(distance, TorusDistance(x, y, z, -halfRow + t * pitch, R, r));
    }
    return distance;
  };
  return ExtractClosedIsosurface(rowOfTori, bounds, spacing);
}

vtkSmartPointer<vtkPolyData> MakeCube(int n)
{
  if (n < 1)
  {
    throw std::invalid_argument("MakeCube: need n >= 1");
  }
  // Vertices are keyed by integer lattice coordinates, so faces share their edge vertices.
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  std::map<std::array<int, 3>, vtkIdType> lattice;
  auto vertex = [&](const std::array<int, 3>& ijk) {
    const auto found = lattice.find(ijk);
    if (found != lattice.end())
    {
      return found->second;
    }
    const vtkIdType id = points->InsertNextPoint(
      -1.0 + 2.0 * ijk[0] / n, -1.0 + 2.0 * ijk[1] / n, -1.0 + 2.0 * ijk[2] / n);
    lattice.emplace(ijk, id);
    return id;
  };

  vtkNew<vtkCellArray> triangles;
  for (int axis = 0; axis < 3; ++axis)
  {
    // (axis, b, c) is cyclic, so e_b x e_c = e_axis: b-then-c order faces +axis.
    const int b = (axis + 1) % 3, c = (axis + 2) % 3;
    for (int side = 0; side <= n; side += n)
    {
      for (int s = 0; s < n; ++s)
      {
        for (int t = 0; t < n; ++t)
        {
          auto corner = [&](int ds, int dt) {
            std::array<int, 3> ijk;
            ijk[axis] = side;
            ijk[b] = s + ds;
            ijk[c] = t + dt;
            return vertex(ijk);
          };
          vtkIdType quad[4] = { corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1) };
          if (side == 0)
          {
            std::reverse(quad, quad + 4);
          }
          const vtkIdType first[3] = { quad[0], quad[1], quad[2] };
          const vtkIdType second[3] = { quad[0], quad[2], quad[3] };
          triangles->InsertNextCell(3, first);
          triangles->InsertNextCell(3, second);
        }
      }
    }
  }
  return MakePolyData(points, triangles);
}

vtkSmartPointer<vtkPolyData> MakeIcosahedron()
{
  // Built here rather than with vtkPlatonicSolidSource, whose table has 7 digits: the vertices
  // are the cyclic permutations of (0, +-1, +-phi), scaled onto the unit sphere.
  const double phi = 0.5 * (1.0 + std::sqrt(5.0));
  const double scale = 1.0 / std::sqrt(1.0 + phi * phi);
  std::vector<Vec3> corners;
  for (int axis = 0; axis < 3; ++axis)
  {
    for (double one : { -1.0, 1.0 })
    {
      for (double golden : { -phi, phi })
      {
        Vec3 p = { 0.0, 0.0, 0.0 };
        p[(axis + 1) % 3] = one * scale;
        p[(axis + 2) % 3] = golden * scale;
        corners.push_back(p);
      }
    }
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const Vec3& p : corners)
  {
    points->InsertNextPoint(p.data());
  }

  // The faces are the triples of mutually nearest neighbors (edge 2 before scaling; the next
  // distance is 2 phi). Convex and centred: a face faces outward when its normal meets its centre.
  auto adjacent = [&](int i, int j) {
    const Vec3 d = Sub(corners[i].data(), corners[j].data());
    return Dot(d, d) < 6.0 * scale * scale; // 4 for neighbors, 4 phi^2 ~ 10.5 otherwise
  };
  vtkNew<vtkCellArray> faces;
  for (int i = 0; i < 12; ++i)
  {
    for (int j = i + 1; j < 12; ++j)
    {
      for (int k = j + 1; k < 12; ++k)
      {
        if (!adjacent(i, j) || !adjacent(j, k) || !adjacent(i, k))
        {
          continue;
        }
        const Vec3 normal = Cross(
          Sub(corners[j].data(), corners[i].data()), Sub(corners[k].data(), corners[i].data()));
        const Vec3 centre = { corners[i][0] + corners[j][0] + corners[k][0],
          corners[i][1] + corners[j][1] + corners[k][1],
          corners[i][2] + corners[j][2] + corners[k][2] };
        const vtkIdType outward[3] = { i, j, k }, inward[3] = { i, k, j };
        faces->InsertNextCell(3, Dot(normal, centre) > 0.0 ? outward : inward);
      }
    }
  }
  return MakePolyData(points, faces);
}

vtkSmartPointer<vtkPolyData> MakeMug()
{
  return ReadMesh(DataPath("mug.vtp"));
}

vtkSmartPointer<vtkPolyData> MakeConvexHull(const std::vector<std::array<double, 3>>& points)
{
  // Signed volume of (a, b, c, p): positive when p is in front of the face (a, b, c).
  auto orient = [&](int a, int b, int c, int p) {
    return Dot(
      Cross(Sub(points[b], points[a]), Sub(points[c], points[a])), Sub(points[p], points[a]));
  };
  const int n = static_cast<int>(points.size());
  if (n < 4)
  {
    throw std::invalid_argument("MakeConvexHull: need 4 points");
  }
  // A first tetrahedron: points 0 and 1, the point farthest from their line, the point
  // farthest from that plane.
  int i2 = -1, i3 = -1;
  double best = 0;
  for (int p = 2; p < n; ++p)
  {
    const Vec3 c = Cross(Sub(points[1], points[0]), Sub(points[p], points[0]));
    if (Dot(c, c) > best)
    {
      best = Dot(c, c);
      i2 = p;
    }
  }
  best = 0;
  for (int p = 2; p < n; ++p)
  {
    if (p != i2 && i2 >= 0 && std::fabs(orient(0, 1, i2, p)) > best)
    {
      best = std::fabs(orient(0, 1, i2, p));
      i3 = p;
    }
  }
  if (i2 < 0 || i3 < 0)
  {
    throw std::invalid_argument("MakeConvexHull: the points lie in one plane");
  }
  std::vector<std::array<int, 3>> faces;
  if (orient(0, 1, i2, i3) > 0)
  {
    faces = { { 0, i2, 1 }, { 0, 1, i3 }, { 1, i2, i3 }, { 0, i3, i2 } };
  }
  else
  {
    faces = { { 0, 1, i2 }, { 0, i3, 1 }, { 1, i3, i2 }, { 0, i2, i3 } };
  }
  const double tolerance = 1e-12;
  for (int p = 0; p < n; ++p)
  {
    if (p == 0 || p == 1 || p == i2 || p == i3)
    {
      continue;
    }
    std::vector<bool> visible(faces.size());
    bool any = false;
    for (std::size_t f = 0; f < faces.size(); ++f)
    {
      visible[f] = orient(faces[f][0], faces[f][1], faces[f][2], p) > tolerance;
      any = any || visible[f];
    }
    if (!any)
    {
      continue; // inside
    }
    // Horizon: directed edges of visible faces whose reverse belongs to a hidden face.
    std::map<std::pair<int, int>, bool> hiddenEdges;
    for (std::size_t f = 0; f < faces.size(); ++f)
    {
      if (!visible[f])
      {
        for (int k = 0; k < 3; ++k)
        {
          hiddenEdges[{ faces[f][k], faces[f][(k + 1) % 3] }] = true;
        }
      }
    }
    std::vector<std::array<int, 3>> next;
    for (std::size_t f = 0; f < faces.size(); ++f)
    {
      if (!visible[f])
      {
        next.push_back(faces[f]);
        continue;
      }
      for (int k = 0; k < 3; ++k)
      {
        const int a = faces[f][k], b = faces[f][(k + 1) % 3];
        if (hiddenEdges.count({ b, a }))
        {
          next.push_back({ a, b, p });
        }
      }
    }
    faces.swap(next);
  }
  // Keep only the points the hull uses.
  std::map<int, vtkIdType> used;
  vtkNew<vtkPoints> hullPoints;
  hullPoints->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  for (const auto& f : faces)
  {
    vtkIdType ids[3];
    for (int k = 0; k < 3; ++k)
    {
      auto it = used.find(f[k]);
      if (it == used.end())
      {
        it = used.emplace(f[k], hullPoints->InsertNextPoint(points[f[k]].data())).first;
      }
      ids[k] = it->second;
    }
    polys->InsertNextCell(3, ids);
  }
  return MakePolyData(hullPoints, polys);
}

double ConvexInradius(vtkPolyData* mesh)
{
  // Face planes n.x <= d with unit n; the inradius is max over x of min_i (d_i - n_i.x), a
  // concave function: a grid search that shrinks round its best point converges.
  std::vector<std::array<double, 4>> planes;
  ForEachCell(mesh->GetPolys(), [&](vtkIdType, const vtkIdType* ids) {
    Vec3 nrm = TriangleNormal(mesh, ids);
    const double length = std::sqrt(Dot(nrm, nrm));
    if (length == 0)
    {
      return;
    }
    for (double& v : nrm)
    {
      v /= length;
    }
    double a[3];
    mesh->GetPoint(ids[0], a);
    planes.push_back({ nrm[0], nrm[1], nrm[2], nrm[0] * a[0] + nrm[1] * a[1] + nrm[2] * a[2] });
  });
  auto depth = [&](const double x[3]) {
    double d = std::numeric_limits<double>::infinity();
    for (const auto& p : planes)
    {
      d = std::min(d, p[3] - p[0] * x[0] - p[1] * x[1] - p[2] * x[2]);
    }
    return d;
  };
  double bounds[6];
  mesh->GetBounds(bounds);
  double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  double half =
    0.5 * std::max(bounds[1] - bounds[0], std::max(bounds[3] - bounds[2], bounds[5] - bounds[4]));
  double bestDepth = depth(centre);
  for (int round = 0; round < 40; ++round)
  {
    double bestPoint[3] = { centre[0], centre[1], centre[2] };
    const int steps = 8;
    for (int i = -steps; i <= steps; ++i)
      for (int j = -steps; j <= steps; ++j)
        for (int k = -steps; k <= steps; ++k)
        {
          const double x[3] = { centre[0] + half * i / steps, centre[1] + half * j / steps,
            centre[2] + half * k / steps };
          const double d = depth(x);
          if (d > bestDepth)
          {
            bestDepth = d;
            bestPoint[0] = x[0];
            bestPoint[1] = x[1];
            bestPoint[2] = x[2];
          }
        }
    std::copy(bestPoint, bestPoint + 3, centre);
    half *= 0.6;
  }
  return std::max(0.0, bestDepth);
}

vtkSmartPointer<vtkPolyData> MakeGroovedBox(
  double angleDegrees, double width, double length, double height, double depth)
{
  const double halfOpening = depth * std::tan(0.5 * angleDegrees * std::acos(-1.0) / 180.0);
  if (!(depth < height) || !(2 * halfOpening < width))
  {
    throw std::invalid_argument("MakeGroovedBox: the groove must fit in the box");
  }
  // Cross-section in (x, z), counter-clockwise seen from -y, extruded along y.
  const std::vector<std::array<double, 2>> section = { { 0, 0 }, { width, 0 }, { width, height },
    { 0.5 * width + halfOpening, height }, { 0.5 * width, height - depth },
    { 0.5 * width - halfOpening, height }, { 0, height } };
  const vtkIdType m = static_cast<vtkIdType>(section.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (double y : { 0.0, length })
  {
    for (const auto& p : section)
    {
      points->InsertNextPoint(p[0], y, p[1]);
    }
  }
  vtkNew<vtkCellArray> polys;
  // The caps, as polygons (triangulated by the suite like any polygon).
  std::vector<vtkIdType> front, back;
  for (vtkIdType i = 0; i < m; ++i)
  {
    front.push_back(i);
    back.push_back(2 * m - 1 - i);
  }
  // Seen from -y the section runs counter-clockwise in (x, z): outward at y = 0 is -y.
  polys->InsertNextCell(m, front.data());
  polys->InsertNextCell(m, back.data());
  for (vtkIdType i = 0; i < m; ++i)
  {
    const vtkIdType j = (i + 1) % m;
    const vtkIdType quad[4] = { i, i + m, j + m, j };
    polys->InsertNextCell(4, quad);
  }
  auto mesh = MakePolyData(points, polys);
  if (SignedVolume(mesh) < 0)
  {
    return ReverseOrientation(mesh);
  }
  return mesh;
}

vtkSmartPointer<vtkPolyData> MakeBlockShape(unsigned seed, int n, int blocks)
{
  std::mt19937 random(seed);
  auto index = [n](int x, int y, int z) { return (static_cast<std::size_t>(z) * n + y) * n + x; };
  auto inside = [n](int x, int y, int z) {
    return x >= 0 && y >= 0 && z >= 0 && x < n && y < n && z < n;
  };
  for (int attempt = 0;; ++attempt)
  {
    std::vector<char> solid(static_cast<std::size_t>(n) * n * n, 0);
    std::vector<std::array<int, 3>> members{ { n / 2, n / 2, n / 2 } };
    solid[index(n / 2, n / 2, n / 2)] = 1;
    const int steps[6][3] = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 },
      { 0, 0, -1 } };
    while (static_cast<int>(members.size()) < blocks)
    {
      const auto& from = members[random() % members.size()];
      const auto& s = steps[random() % 6];
      const int x = from[0] + s[0], y = from[1] + s[1], z = from[2] + s[2];
      if (inside(x, y, z) && !solid[index(x, y, z)])
      {
        solid[index(x, y, z)] = 1;
        members.push_back({ x, y, z });
      }
    }
    // A 2-manifold boundary: no 2 x 2 (x 1) square and no 2 x 2 x 2 block in which the solid
    // cells, or the empty ones, are exactly a diagonal pair.
    auto at = [&](int x, int y, int z) { return inside(x, y, z) && solid[index(x, y, z)]; };
    bool manifold = true;
    for (int z = -1; z < n && manifold; ++z)
      for (int y = -1; y < n && manifold; ++y)
        for (int x = -1; x < n && manifold; ++x)
        {
          const bool c[8] = { at(x, y, z), at(x + 1, y, z), at(x, y + 1, z), at(x + 1, y + 1, z),
            at(x, y, z + 1), at(x + 1, y, z + 1), at(x, y + 1, z + 1), at(x + 1, y + 1, z + 1) };
          // Squares in the three planes through the block.
          const int squares[6][4] = { { 0, 1, 2, 3 }, { 4, 5, 6, 7 }, { 0, 1, 4, 5 },
            { 2, 3, 6, 7 }, { 0, 2, 4, 6 }, { 1, 3, 5, 7 } };
          for (const auto& q : squares)
          {
            if (c[q[0]] == c[q[3]] && c[q[1]] == c[q[2]] && c[q[0]] != c[q[1]])
            {
              manifold = false;
            }
          }
          const int count = c[0] + c[1] + c[2] + c[3] + c[4] + c[5] + c[6] + c[7];
          for (int d = 0; d < 4 && (count == 2 || count == 6); ++d)
          {
            if (c[d] == c[7 - d] && (count == 2) == c[d])
            {
              manifold = false;
            }
          }
        }
    if (!manifold)
    {
      continue;
    }
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    std::map<std::array<int, 3>, vtkIdType> vertex;
    auto id = [&](int x, int y, int z) {
      auto it = vertex.find({ x, y, z });
      if (it == vertex.end())
      {
        it = vertex.emplace(std::array<int, 3>{ x, y, z }, points->InsertNextPoint(x, y, z)).first;
      }
      return it->second;
    };
    vtkNew<vtkCellArray> polys;
    for (const auto& b : members)
    {
      for (int axis = 0; axis < 3; ++axis)
      {
        for (int side = 0; side < 2; ++side)
        {
          std::array<int, 3> neighbor = b;
          neighbor[axis] += side ? 1 : -1;
          if (at(neighbor[0], neighbor[1], neighbor[2]))
          {
            continue;
          }
          // The face's four corners, counter-clockwise seen from outside.
          const int u = (axis + 1) % 3, v = (axis + 2) % 3;
          std::array<std::array<int, 3>, 4> corners;
          const int du[4] = { 0, 1, 1, 0 }, dv[4] = { 0, 0, 1, 1 };
          for (int k = 0; k < 4; ++k)
          {
            corners[k] = b;
            corners[k][axis] += side;
            corners[k][u] += du[k];
            corners[k][v] += dv[k];
          }
          vtkIdType quad[4];
          for (int k = 0; k < 4; ++k)
          {
            const auto& c = corners[side ? k : 3 - k];
            quad[k] = id(c[0], c[1], c[2]);
          }
          polys->InsertNextCell(4, quad);
        }
      }
    }
    return MakePolyData(points, polys);
  }
}

vtkSmartPointer<vtkPolyData> MakeSquare(double half, double z)
{
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(-half, -half, z);
  points->InsertNextPoint(half, -half, z);
  points->InsertNextPoint(half, half, z);
  points->InsertNextPoint(-half, half, z);
  vtkNew<vtkCellArray> triangles;
  const vtkIdType t0[3] = { 0, 1, 2 }, t1[3] = { 0, 2, 3 };
  triangles->InsertNextCell(3, t0);
  triangles->InsertNextCell(3, t1);
  return MakePolyData(points, triangles);
}

vtkSmartPointer<vtkPolyData> Translate(vtkPolyData* mesh, double dx, double dy, double dz)
{
  return MovedCopy(mesh, [=](const double p[3], double out[3]) {
    out[0] = p[0] + dx;
    out[1] = p[1] + dy;
    out[2] = p[2] + dz;
  });
}

vtkSmartPointer<vtkPolyData> Rotate(vtkPolyData* mesh, unsigned seed)
{
  // Shoemake's uniform random unit quaternion (w, x, y, z).
  std::mt19937 engine(seed);
  const double u1 = UnitUniform(engine), u2 = UnitUniform(engine), u3 = UnitUniform(engine);
  const double twoPi = 2.0 * std::acos(-1.0);
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  const double x = a * std::sin(twoPi * u2), y = a * std::cos(twoPi * u2);
  const double z = b * std::sin(twoPi * u3), w = b * std::cos(twoPi * u3);
  const double m[3][3] = {
    { 1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y) },
    { 2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x) },
    { 2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y) },
  };
  auto rotate = [&m](const double p[3], double out[3]) {
    for (int row = 0; row < 3; ++row)
    {
      out[row] = m[row][0] * p[0] + m[row][1] * p[1] + m[row][2] * p[2];
    }
  };

  auto result = MovedCopy(mesh, rotate);

  // Normals are directions: they turn with the mesh.
  for (vtkDataArray* normals :
    { result->GetPointData()->GetNormals(), result->GetCellData()->GetNormals() })
  {
    if (normals == nullptr)
    {
      continue;
    }
    for (vtkIdType i = 0; i < normals->GetNumberOfTuples(); ++i)
    {
      double rotated[3];
      rotate(normals->GetTuple3(i), rotated);
      normals->SetTuple(i, rotated);
    }
  }
  return result;
}

vtkSmartPointer<vtkPolyData> ReverseOrientation(vtkPolyData* mesh)
{
  vtkNew<vtkReverseSense> reverse;
  reverse->SetInputData(mesh);
  reverse->ReverseCellsOn();
  reverse->ReverseNormalsOn();
  reverse->Update();
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->DeepCopy(reverse->GetOutput());
  return result;
}

vtkSmartPointer<vtkPolyData> ShuffleTriangles(
  vtkPolyData* mesh, unsigned seed, std::vector<vtkIdType>* permutation)
{
  const vtkIdType polygonCount = mesh->GetNumberOfPolys();
  std::vector<vtkIdType> order(polygonCount);
  std::iota(order.begin(), order.end(), vtkIdType(0));
  // Fisher-Yates by hand: std::shuffle's sequence differs between standard libraries.
  std::mt19937 engine(seed);
  for (vtkIdType i = polygonCount - 1; i > 0; --i)
  {
    const vtkIdType j = static_cast<vtkIdType>(engine() % static_cast<std::uint32_t>(i + 1));
    std::swap(order[i], order[j]);
  }

  vtkCellArray* polygons = mesh->GetPolys();
  vtkNew<vtkIdList> ids;
  vtkNew<vtkCellArray> shuffled;
  shuffled->AllocateExact(polygonCount, polygons->GetNumberOfConnectivityIds());
  for (vtkIdType newId = 0; newId < polygonCount; ++newId)
  {
    polygons->GetCellAtId(order[newId], ids);
    shuffled->InsertNextCell(ids);
  }

  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->DeepCopy(mesh);
  result->SetPolys(shuffled);

  // Cell ids run verts, lines, polys, strips: only the polygon block moves.
  vtkCellData* oldData = mesh->GetCellData();
  if (oldData->GetNumberOfArrays() > 0)
  {
    const vtkIdType firstPolygon = mesh->GetNumberOfVerts() + mesh->GetNumberOfLines();
    const vtkIdType cellCount = mesh->GetNumberOfCells();
    vtkNew<vtkCellData> newData;
    newData->CopyAllocate(oldData, cellCount);
    for (vtkIdType cell = 0; cell < cellCount; ++cell)
    {
      const bool isPolygon = cell >= firstPolygon && cell < firstPolygon + polygonCount;
      newData->CopyData(
        oldData, isPolygon ? firstPolygon + order[cell - firstPolygon] : cell, cell);
    }
    result->GetCellData()->ShallowCopy(newData);
  }

  if (permutation != nullptr)
  {
    *permutation = std::move(order);
  }
  return result;
}

vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& path)
{
  // The readers dig uses (Applications/digMeshReader.h): strict, any of its formats.
  std::string error;
  vtkSmartPointer<vtkPolyData> mesh = dig::ReadMesh(path, error);
  if (!mesh || mesh->GetNumberOfPoints() == 0 || mesh->GetNumberOfCells() == 0)
  {
    throw std::runtime_error("ReadMesh: no mesh could be read from " + path + ": " + error);
  }
  return mesh;
}

std::string ReadFileBytes(const std::string& path)
{
  std::ifstream file(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << file.rdbuf();
  return bytes.str();
}

void WriteFileBytes(const std::string& path, const std::string& bytes)
{
  std::ofstream(path, std::ios::binary) << bytes;
}

void WriteOFF(vtkPolyData* mesh, const std::string& path)
{
  std::ofstream out(path);
  out.precision(17);
  out << "OFF\n" << mesh->GetNumberOfPoints() << " " << mesh->GetNumberOfPolys() << " 0\n";
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    out << p[0] << " " << p[1] << " " << p[2] << "\n";
  }
  ForEachCell(mesh->GetPolys(), [&](vtkIdType n, const vtkIdType* ids) {
    out << n;
    for (vtkIdType k = 0; k < n; ++k)
    {
      out << " " << ids[k];
    }
    out << "\n";
  });
}

std::vector<std::string> WriteMeshFiles(vtkPolyData* mesh, const std::string& base)
{
  std::vector<std::string> paths;
  for (bool binary : { false, true })
  {
    const std::string suffix = binary ? "-binary" : "-ascii";
    // Each writer writes `data` to base + suffix + `extension`, ASCII or binary.
    auto write = [&](auto* writer, vtkDataObject* data, const char* extension) {
      using Writer = std::remove_pointer_t<decltype(writer)>;
      writer->SetInputData(data);
      writer->SetFileName((base + suffix + extension).c_str());
      if constexpr (std::is_base_of<vtkXMLWriter, Writer>::value)
      {
        binary ? writer->SetDataModeToBinary() : writer->SetDataModeToAscii();
      }
      else
      {
        binary ? writer->SetFileTypeToBinary() : writer->SetFileTypeToASCII();
      }
      writer->Write();
      paths.push_back(base + suffix + extension);
    };
    vtkNew<vtkAppendFilter> grid;
    grid->AddInputData(mesh);
    grid->Update();
    write(vtkNew<vtkSTLWriter>().Get(), mesh, ".stl");
    write(vtkNew<vtkPLYWriter>().Get(), mesh, ".ply");
    write(vtkNew<vtkPolyDataWriter>().Get(), mesh, ".vtk");
    write(vtkNew<vtkUnstructuredGridWriter>().Get(), grid->GetOutput(), "-grid.vtk");
    write(vtkNew<vtkXMLUnstructuredGridWriter>().Get(), grid->GetOutput(), ".vtu");
    write(vtkNew<vtkXMLPolyDataWriter>().Get(), mesh, ".vtp");
  }
  vtkNew<vtkOBJWriter> obj;
  obj->SetInputData(mesh);
  obj->SetFileName((base + ".obj").c_str());
  obj->Write();
  paths.push_back(base + ".obj");
  WriteOFF(mesh, base + ".off");
  paths.push_back(base + ".off");
  return paths;
}

std::string DataPath(const std::string& file)
{
  return std::string(DIG_DATA_DIR) + "/" + file;
}

MeshTopology ComputeMeshTopology(vtkPolyData* mesh)
{
  MeshTopology topology;
  // Weld on exact coordinates, independently of any VTK locator. (-0.0 and 0.0 compare equal.)
  std::map<Vec3, vtkIdType> welded;
  std::vector<vtkIdType> weldedId(mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    weldedId[i] =
      welded.emplace(Vec3{ p[0], p[1], p[2] }, static_cast<vtkIdType>(welded.size())).first->second;
  }
  const vtkIdType weldedCount = static_cast<vtkIdType>(welded.size());

  // Faces are the polygons and the triangles of the strips, each as a loop of welded ids.
  std::vector<std::vector<vtkIdType>> faces;
  ForEachCell(mesh->GetPolys(), [&](vtkIdType size, const vtkIdType* ids) {
    std::vector<vtkIdType> face(size);
    std::transform(ids, ids + size, face.begin(), [&](vtkIdType id) { return weldedId[id]; });
    faces.push_back(std::move(face));
  });
  ForEachCell(mesh->GetStrips(), [&](vtkIdType size, const vtkIdType* ids) {
    for (vtkIdType i = 0; i + 2 < size; ++i)
    {
      // Odd strip triangles swap two vertices to keep one orientation.
      const bool odd = i % 2 == 1;
      faces.push_back({ weldedId[ids[i + (odd ? 1 : 0)]], weldedId[ids[i + (odd ? 0 : 1)]],
        weldedId[ids[i + 2]] });
    }
  });

  struct EdgeUse
  {
    int Count = 0;
    vtkIdType Face[2] = { -1, -1 };
    bool Forward[2] = { false, false }; // traversed from the lower to the higher id
  };
  std::unordered_map<std::uint64_t, EdgeUse> edges;
  std::vector<bool> used(weldedCount, false);
  DisjointSets vertexSets(weldedCount);
  for (vtkIdType f = 0; f < static_cast<vtkIdType>(faces.size()); ++f)
  {
    const auto& face = faces[f];
    for (std::size_t i = 0; i < face.size(); ++i)
    {
      const vtkIdType from = face[i], to = face[(i + 1) % face.size()];
      used[from] = true;
      vertexSets.Union(from, to);
      if (from == to)
      {
        continue; // a collapsed side of a degenerate face is no edge
      }
      const vtkIdType low = std::min(from, to), high = std::max(from, to);
      EdgeUse& edge = edges[static_cast<std::uint64_t>(low) * weldedCount + high];
      if (edge.Count < 2)
      {
        edge.Face[edge.Count] = f;
        edge.Forward[edge.Count] = from == low;
      }
      ++edge.Count;
    }
  }

  topology.Faces = static_cast<long long>(faces.size());
  topology.Edges = static_cast<long long>(edges.size());
  for (vtkIdType v = 0; v < weldedCount; ++v)
  {
    if (used[v])
    {
      ++topology.Vertices;
      if (vertexSets.Find(v) == v)
      {
        ++topology.Components;
      }
    }
  }
  topology.EulerCharacteristic = topology.Vertices - topology.Edges + topology.Faces;

  // Orientable when the faces can be flipped so that every edge's two faces run it oppositely.
  DisjointSets faceFlips(static_cast<vtkIdType>(faces.size()));
  bool orientable = true;
  for (const auto& entry : edges)
  {
    const EdgeUse& edge = entry.second;
    if (edge.Count == 1)
    {
      ++topology.BoundaryEdges;
    }
    else if (edge.Count > 2)
    {
      ++topology.NonManifoldEdges;
    }
    else
    {
      const unsigned char mustFlip = edge.Forward[0] == edge.Forward[1] ? 1 : 0;
      orientable = faceFlips.Union(edge.Face[0], edge.Face[1], mustFlip) && orientable;
    }
  }

  const long long twiceGenus = 2LL * topology.Components - topology.EulerCharacteristic;
  if (topology.BoundaryEdges == 0 && topology.NonManifoldEdges == 0 && orientable &&
    twiceGenus >= 0 && twiceGenus % 2 == 0)
  {
    topology.Genus = static_cast<int>(twiceGenus / 2);
  }
  return topology;
}

bool TriangleBoxOverlap(const double a[3], const double b[3], const double c[3],
  const double centre[3], double half, double tolerance)
{
  const double h = half + tolerance;
  if (h < 0.0)
  {
    return false;
  }
  // Work in box coordinates. Any axis on which the projections of box and triangle are disjoint
  // separates them; for a box and a triangle the 13 candidates below are enough. Projections that
  // only touch do not separate (closed sets).
  const Vec3 v[3] = { Sub(a, centre), Sub(b, centre), Sub(c, centre) };
  auto separates = [&](const Vec3& axis) {
    const double p0 = Dot(axis, v[0]), p1 = Dot(axis, v[1]), p2 = Dot(axis, v[2]);
    const double boxRadius = h * (std::abs(axis[0]) + std::abs(axis[1]) + std::abs(axis[2]));
    return std::min({ p0, p1, p2 }) > boxRadius || std::max({ p0, p1, p2 }) < -boxRadius;
  };

  static const Vec3 boxAxes[3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  for (const Vec3& axis : boxAxes)
  {
    if (separates(axis))
    {
      return false;
    }
  }
  const Vec3 sides[3] = { { v[1][0] - v[0][0], v[1][1] - v[0][1], v[1][2] - v[0][2] },
    { v[2][0] - v[1][0], v[2][1] - v[1][1], v[2][2] - v[1][2] },
    { v[0][0] - v[2][0], v[0][1] - v[2][1], v[0][2] - v[2][2] } };
  if (separates(Cross(sides[0], sides[1])))
  {
    return false;
  }
  for (const Vec3& side : sides)
  {
    for (const Vec3& axis : boxAxes)
    {
      // A zero cross product (side parallel to the axis) projects everything to 0: no separation.
      if (separates(Cross(axis, side)))
      {
        return false;
      }
    }
  }
  return true;
}

std::vector<KnownMesh> KnownGenusMeshes()
{
  return {
    { "sphere", MakeSphere(), 0 },
    { "torus", MakeTorus(), 1 },
    { "genus2", MakeMultiTorus(2), 2 },
    { "genus3", MakeMultiTorus(3), 3 },
    { "cube", MakeCube(4), 0 },
    { "icosahedron", MakeIcosahedron(), 0 },
  };
}

} // namespace digtest
