// SPDX-License-Identifier: BSD-3-Clause
// NaiveVoxelize: hand-worked cases, per-triangle properties on generated closed meshes,
// invariance (orientation, order, threads), and bad input.
#include "digCollectVoxels.h"
#include "digMeshInput.h"
#include "digTestErrors.h"
#include "digTestMeshes.h"
#include "digTriangleSoup.h"
#include "digVoxelDataIO.h"
#include "digVoxelSet.h"
#include "vtkNaiveVoxelize.h"

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <tuple>

namespace
{
using Voxel = std::tuple<int, int, int>;

using digtest::MakeTriangleMesh;

struct Voxelized
{
  vtkSmartPointer<vtkImageData> Image;
  dig::VoxelSet Voxels;
  double ScaleFactor = 0;
};

Voxelized Voxelize(vtkPolyData* mesh, double scaleFactor, int resolution = 0, int padding = 2)
{
  vtkNew<vtkNaiveVoxelize> filter;
  filter->SetInputData(mesh);
  if (resolution > 0)
  {
    filter->SetSizingModeToResolution();
    filter->SetResolution(resolution);
  }
  else
  {
    filter->SetSizingModeToScaleFactor();
    filter->SetScaleFactor(scaleFactor);
  }
  filter->SetPadding(padding);
  filter->Update();
  Voxelized result;
  result.Image = filter->GetImageDataOutput();
  std::string error;
  EXPECT_TRUE(dig::ReadVoxelSet(result.Image, result.Voxels, result.ScaleFactor, error)) << error;
  return result;
}

std::set<Voxel> VoxelsOf(const dig::VoxelSet& set)
{
  std::set<Voxel> result;
  for (auto key : set.Keys)
  {
    const auto c = dig::UnpackVoxel(key);
    result.insert({ c[0], c[1], c[2] });
  }
  return result;
}

// Independent of the raster: barycentric inside test with a tolerance, on lattice points.
// `slack` > 0 also accepts points that far outside (in barycentric units), < 0 requires them
// that far inside.
bool InsideProjection(const dig::Point3& a, const dig::Point3& b, const dig::Point3& c, int axis,
  double u, double v, long double slack)
{
  // Edge functions in long double: exact for small dyadic coordinates (the exact cases).
  const auto ax = dig::PlaneAxes(axis);
  auto cross = [&](const dig::Point3& p, const dig::Point3& q, long double x, long double y) {
    return ((long double)q[ax[0]] - p[ax[0]]) * (y - p[ax[1]]) -
      ((long double)q[ax[1]] - p[ax[1]]) * (x - p[ax[0]]);
  };
  const long double area = cross(a, b, c[ax[0]], c[ax[1]]);
  const long double sign = area > 0 ? 1 : -1;
  const long double margin = -slack * std::fabs(area);
  return sign * cross(a, b, u, v) >= margin && sign * cross(b, c, u, v) >= margin &&
    sign * cross(c, a, u, v) >= margin;
}
} // namespace

TEST(NaiveVoxelize, DiagonalTriangleGivesTheTwentyOneVoxelsOfItsPlane)
{
  auto mesh = MakeTriangleMesh({ { 5, 0, 0 }, { 0, 5, 0 }, { 0, 0, 5 } }, { { 0, 1, 2 } });
  const Voxelized v = Voxelize(mesh, 1.0);
  std::set<Voxel> expected;
  for (int y = 0; y <= 5; ++y)
  {
    for (int z = 0; y + z <= 5; ++z)
    {
      expected.insert({ 5 - y - z, y, z });
    }
  }
  EXPECT_EQ(expected.size(), 21u);
  EXPECT_EQ(VoxelsOf(v.Voxels), expected);
  for (std::size_t i = 0; i < v.Voxels.Size(); ++i)
  {
    EXPECT_EQ(v.Voxels.Axes[i], 0) << "normal (1,1,1): the tie goes to the lowest axis, x";
    EXPECT_EQ(v.Voxels.TriangleIds[i], 0);
    EXPECT_EQ(v.Voxels.Labels[i], dig::NaiveLabel);
  }
  EXPECT_EQ(dig::GetFieldValue(v.Image, "NumberOfVoxels", -1), 21);
  EXPECT_EQ(dig::GetFieldValue(v.Image, "NumberOfTriangles", -1), 1);
  EXPECT_EQ(dig::GetFieldValue(v.Image, "ScaleFactor", -1), 1.0);
}

TEST(NaiveVoxelize, AxisAlignedSquareGivesItsLatticePoints)
{
  // [0.3, 4.7] x [-1.2, 2.5] at z = 1.4: lattice x 1..4, y -1..2, voxels at z = 1.
  auto mesh = MakeTriangleMesh(
    { { 0.3, -1.2, 1.4 }, { 4.7, -1.2, 1.4 }, { 4.7, 2.5, 1.4 }, { 0.3, 2.5, 1.4 } },
    { { 0, 1, 2 }, { 0, 2, 3 } });
  const Voxelized v = Voxelize(mesh, 1.0);
  std::set<Voxel> expected;
  for (int x = 1; x <= 4; ++x)
  {
    for (int y = -1; y <= 2; ++y)
    {
      expected.insert({ x, y, 1 });
    }
  }
  EXPECT_EQ(VoxelsOf(v.Voxels), expected);
  // The image cell of lattice voxel (i, j, k) is centred at (i, j, k) / xi.
  int extent[6];
  v.Image->GetExtent(extent);
  double bounds[6];
  v.Image->GetBounds(bounds);
  EXPECT_DOUBLE_EQ(bounds[0], extent[0] - 0.5);
  EXPECT_EQ(extent[0], 0 - 2); // padding 2 below the lowest rounded x, round(0.3) = 0
}

TEST(NaiveVoxelize, ClosedProjectionIncludesLatticePointsOnEdges)
{
  auto mesh = MakeTriangleMesh({ { 0, 0, 0 }, { 2, 0, 0 }, { 0, 2, 0 } }, { { 0, 1, 2 } });
  const Voxelized v = Voxelize(mesh, 1.0);
  const std::set<Voxel> expected = { { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 }, { 0, 1, 0 },
    { 1, 1, 0 }, { 0, 2, 0 } };
  EXPECT_EQ(VoxelsOf(v.Voxels), expected);
}

TEST(NaiveVoxelize, HalfIntegerHeightsRoundUp)
{
  // Plane z = x / 2 (functional axis z): at x = 1 and x = 3 the height is 0.5 and 1.5.
  auto tilted = MakeTriangleMesh({ { 0, 0, 0 }, { 4, 0, 2 }, { 0, 4, 0 } }, { { 0, 1, 2 } });
  const Voxelized v = Voxelize(tilted, 1.0);
  std::set<Voxel> expected;
  for (int x = 0; x <= 4; ++x)
  {
    for (int y = 0; x + y <= 4; ++y)
    {
      expected.insert({ x, y, int(std::floor(x / 2.0 + 0.5)) });
    }
  }
  EXPECT_EQ(VoxelsOf(v.Voxels), expected);
  EXPECT_TRUE(expected.count({ 1, 0, 1 }) && expected.count({ 3, 0, 2 }));

  // A horizontal plane at height 0.5 goes to the voxels at z = 1; at -0.5 to z = 0.
  auto flat = MakeTriangleMesh({ { 0, 0, 0.5 }, { 1, 0, 0.5 }, { 0, 1, 0.5 } }, { { 0, 1, 2 } });
  EXPECT_EQ(VoxelsOf(Voxelize(flat, 1.0).Voxels),
    (std::set<Voxel>{ { 0, 0, 1 }, { 1, 0, 1 }, { 0, 1, 1 } }));
  auto below =
    MakeTriangleMesh({ { 0, 0, -0.5 }, { 1, 0, -0.5 }, { 0, 1, -0.5 } }, { { 0, 1, 2 } });
  EXPECT_EQ(VoxelsOf(Voxelize(below, 1.0).Voxels),
    (std::set<Voxel>{ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }));
}

TEST(NaiveVoxelize, VertexOrderDoesNotChangeTheVoxels)
{
  const std::vector<std::array<double, 3>> p = { { 0.13, 0.71, 0.2 }, { 7.9, 1.3, 3.3 },
    { 2.2, 6.4, -1.7 } };
  const int orders[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 }, { 2, 0, 1 },
    { 2, 1, 0 } };
  std::set<Voxel> first;
  for (const auto& o : orders)
  {
    auto mesh = MakeTriangleMesh(p, { { o[0], o[1], o[2] } });
    const auto voxels = VoxelsOf(Voxelize(mesh, 1.7).Voxels);
    if (first.empty())
    {
      first = voxels;
    }
    EXPECT_EQ(voxels, first);
  }
  EXPECT_GT(first.size(), 10u);
}

namespace
{
struct PropertyCase
{
  std::string Name;
  vtkSmartPointer<vtkPolyData> Mesh;
  bool Exact = false;     ///< coordinates (scaled) are exact: lattice points on edges are exact too
  double ScaleFactor = 0; ///< 0: the resolutions of the test
};

std::vector<PropertyCase> PropertyCases()
{
  std::vector<PropertyCase> cases;
  const std::vector<std::pair<std::string, vtkSmartPointer<vtkPolyData>>> base = {
    { "sphere", digtest::MakeSphere(3000) }, { "torus", digtest::MakeTorus(1.0, 0.4, 40, 20) },
    { "cube", digtest::MakeCube(3) }, { "icosahedron", digtest::MakeIcosahedron() }
  };
  for (const auto& b : base)
  {
    cases.push_back({ b.first, b.second });
    for (unsigned seed = 1; seed <= 3; ++seed)
    {
      cases.push_back({ b.first + "-rot" + std::to_string(seed), digtest::Rotate(b.second, seed) });
    }
  }
  // Cube [-1, 1]^3 in 2 x 2 squares at xi = 1.5 (and 4.5 for the finer pass): exact vertex
  // coordinates, and the diagonal edges pass exactly through lattice points.
  cases.push_back({ "cube-exact", digtest::MakeCube(2), true, 1.5 });
  return cases;
}
} // namespace

TEST(NaiveVoxelize, EachTriangleHasOneVoxelPerProjectedLatticePointWithinHalfAVoxel)
{
  for (const auto& c : PropertyCases())
  {
    for (int resolution : { 32, 96 })
    {
      SCOPED_TRACE(c.Name + " at resolution " + std::to_string(resolution));
      const Voxelized v = c.ScaleFactor > 0 ? Voxelize(c.Mesh, c.ScaleFactor * resolution / 32.0)
                                            : Voxelize(c.Mesh, 0, resolution);
      dig::TriangleSoup soup;
      dig::SoupReport report;
      dig::BuildTriangleSoup(c.Mesh, v.ScaleFactor, soup, report);
      std::map<dig::VoxelKey, std::int32_t> lowestTriangle;
      std::size_t failures = 0;
      for (std::size_t t = 0; t < soup.Size(); ++t)
      {
        const dig::CanonicalTriangle tri = soup.Triangle(t);
        const auto& ids = soup.Triangles[t];
        const dig::Point3 &a = soup.Points[ids[0]], &b = soup.Points[ids[1]],
                          &d = soup.Points[ids[2]];
        const int w = tri.FunctionalAxis;
        const auto ax = dig::PlaneAxes(w);
        // Brute-force count of lattice points in the closed projection: where a lattice point
        // lies on an edge up to rounding, either count is right, so the raster must lie between
        // the strict and the lenient count (equal on exactly representable meshes).
        std::size_t strict = 0, lenient = 0;
        const double lo0 = std::min({ a[ax[0]], b[ax[0]], d[ax[0]] }),
                     hi0 = std::max({ a[ax[0]], b[ax[0]], d[ax[0]] });
        const double lo1 = std::min({ a[ax[1]], b[ax[1]], d[ax[1]] }),
                     hi1 = std::max({ a[ax[1]], b[ax[1]], d[ax[1]] });
        for (double uu = std::ceil(lo0); uu <= hi0; ++uu)
        {
          for (double vv = std::ceil(lo1); vv <= hi1; ++vv)
          {
            strict += InsideProjection(a, b, d, w, uu, vv, c.Exact ? 0.0L : -1e-9L) ? 1 : 0;
            lenient += InsideProjection(a, b, d, w, uu, vv, c.Exact ? 0.0L : 1e-9L) ? 1 : 0;
          }
        }
        std::set<std::pair<std::int64_t, std::int64_t>> columns;
        std::size_t count = 0;
        tri.ForEachNaiveVoxel([&](const std::array<std::int64_t, 3>& voxel) {
          ++count;
          columns.insert({ voxel[ax[0]], voxel[ax[1]] });
          // Isothetic distance to the plane along the functional axis.
          const double nw = tri.Normal[w];
          const double height = a[w] -
            (tri.Normal[ax[0]] * (voxel[ax[0]] - a[ax[0]]) +
              tri.Normal[ax[1]] * (voxel[ax[1]] - a[ax[1]])) /
              nw;
          if (std::fabs(height - double(voxel[w])) > 0.5 + 1e-9)
          {
            ++failures;
            ADD_FAILURE() << "triangle " << t << ": voxel farther than 1/2 from its plane";
          }
          const dig::VoxelKey key =
            dig::PackVoxel(std::int32_t(voxel[0]), std::int32_t(voxel[1]), std::int32_t(voxel[2]));
          auto it = lowestTriangle.find(key);
          if (it == lowestTriangle.end() || it->second > std::int32_t(t))
          {
            lowestTriangle[key] = std::int32_t(t);
          }
        });
        if (count < strict || count > lenient || columns.size() != count)
        {
          ++failures;
          ADD_FAILURE() << "triangle " << t << ": " << count << " voxels on " << columns.size()
                        << " columns, " << strict << " to " << lenient
                        << " lattice points in its projection";
        }
      }
      // The filter's output is exactly the union, labelled with the lowest triangle id.
      ASSERT_EQ(v.Voxels.Size(), lowestTriangle.size());
      std::size_t i = 0;
      for (const auto& entry : lowestTriangle)
      {
        ASSERT_EQ(v.Voxels.Keys[i], entry.first);
        ASSERT_EQ(v.Voxels.TriangleIds[i], entry.second);
        ASSERT_EQ(v.Voxels.Axes[i], soup.Triangle(std::size_t(entry.second)).FunctionalAxis);
        ++i;
      }
    }
  }
}

TEST(NaiveVoxelize, OrientationTriangleOrderAndThreadsDoNotChangeTheResult)
{
  for (const auto& c : PropertyCases())
  {
    for (int resolution : { 32, 96 })
    {
      SCOPED_TRACE(c.Name + " at resolution " + std::to_string(resolution));
      const Voxelized reference = Voxelize(c.Mesh, 0, resolution);
      const Voxelized reversed = Voxelize(digtest::ReverseOrientation(c.Mesh), 0, resolution);
      EXPECT_EQ(reversed.Voxels.Keys, reference.Voxels.Keys);
      EXPECT_EQ(reversed.Voxels.TriangleIds, reference.Voxels.TriangleIds);

      std::vector<vtkIdType> permutation;
      auto shuffledMesh = digtest::ShuffleTriangles(c.Mesh, 7, &permutation);
      const Voxelized shuffled = Voxelize(shuffledMesh, 0, resolution);
      EXPECT_EQ(shuffled.Voxels.Keys, reference.Voxels.Keys);
      // The lowest shuffled id maps to a triangle that holds the voxel.
      dig::TriangleSoup soup;
      dig::SoupReport report;
      dig::BuildTriangleSoup(c.Mesh, reference.ScaleFactor, soup, report);
      for (std::size_t i = 0; i < shuffled.Voxels.Size(); i += 97)
      {
        const auto original = std::size_t(permutation[std::size_t(shuffled.Voxels.TriangleIds[i])]);
        bool holds = false;
        soup.Triangle(original).ForEachNaiveVoxel([&](const std::array<std::int64_t, 3>& voxel) {
          holds = holds ||
            dig::PackVoxel(std::int32_t(voxel[0]), std::int32_t(voxel[1]),
              std::int32_t(voxel[2])) == shuffled.Voxels.Keys[i];
        });
        EXPECT_TRUE(holds) << "voxel " << i;
      }
    }
  }
}

TEST(NaiveVoxelize, OneAndTwoThreadsGiveIdenticalImages)
{
  vtkSMPTools::SetBackend("STDThread");
  auto mesh = digtest::Rotate(digtest::MakeSphere(20000), 11);
  vtkSMPTools::Initialize(1);
  const Voxelized one = Voxelize(mesh, 0, 128);
  vtkSMPTools::Initialize(2);
  const Voxelized two = Voxelize(mesh, 0, 128);
  EXPECT_EQ(vtkSMPTools::GetEstimatedNumberOfThreads(), 2);
  EXPECT_GT(one.Voxels.Size(), 10000u);
  EXPECT_EQ(one.Voxels.Keys, two.Voxels.Keys);
  EXPECT_EQ(one.Voxels.TriangleIds, two.Voxels.TriangleIds);
  EXPECT_EQ(one.Voxels.Axes, two.Voxels.Axes);
}

TEST(NaiveVoxelize, ResolutionModeSpansTheLongestSide)
{
  auto mesh = digtest::MakeTorus(1.0, 0.4, 40, 20); // longest side 2.8
  const Voxelized v = Voxelize(mesh, 0, 56);
  EXPECT_DOUBLE_EQ(v.ScaleFactor, 56 / 2.8);
  std::array<std::int32_t, 6> b;
  ASSERT_TRUE(v.Voxels.GetBounds(b));
  EXPECT_NEAR(b[1] - b[0], 56, 1);
  int extent[6];
  v.Image->GetExtent(extent);
  EXPECT_EQ(extent[0], b[0] - 2);
}

// ---- bad input: a clear error, an empty output, no crash --------------------------------
namespace
{
struct BadRun
{
  std::string Errors, Warnings;
  vtkIdType Cells = -1;
  double Degenerate = -1;
};
BadRun RunBad(vtkPolyData* mesh, const std::function<void(vtkNaiveVoxelize*)>& configure = {})
{
  vtkNew<vtkNaiveVoxelize> filter;
  vtkNew<digtest::MessageCapture> capture;
  capture->Watch(filter);
  filter->SetInputData(mesh);
  if (configure)
  {
    configure(filter);
  }
  filter->Update();
  BadRun run;
  run.Errors = capture->Errors;
  run.Warnings = capture->Warnings;
  run.Cells = filter->GetOutput()->GetNumberOfCells();
  run.Degenerate = dig::GetFieldValue(filter->GetOutput(), "NumberOfDegenerateTriangles", -1);
  return run;
}
} // namespace

TEST(NaiveVoxelizeBadInput, EmptyMesh)
{
  vtkNew<vtkPolyData> empty;
  const BadRun run = RunBad(empty);
  EXPECT_NE(run.Errors.find("empty"), std::string::npos) << run.Errors;
  EXPECT_EQ(run.Cells, 0);
}

TEST(NaiveVoxelizeBadInput, NoPolygons)
{
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  vtkNew<vtkCellArray> lines;
  const vtkIdType ids[2] = { 0, 1 };
  lines->InsertNextCell(2, ids);
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->SetLines(lines);
  const BadRun run = RunBad(mesh);
  EXPECT_NE(run.Errors.find("no polygons"), std::string::npos) << run.Errors;
  EXPECT_EQ(run.Cells, 0);
}

TEST(NaiveVoxelizeBadInput, LinesBesidePolygonsAreIgnoredWithAWarning)
{
  auto mesh = MakeTriangleMesh({ { 0, 0, 0 }, { 4, 0, 0 }, { 0, 4, 0 } }, { { 0, 1, 2 } });
  vtkNew<vtkCellArray> lines;
  const vtkIdType ids[2] = { 0, 1 };
  lines->InsertNextCell(2, ids);
  mesh->SetLines(lines);
  const BadRun run = RunBad(mesh, [](vtkNaiveVoxelize* f) {
    f->SetSizingModeToScaleFactor();
    f->SetScaleFactor(1.0);
  });
  EXPECT_TRUE(run.Errors.empty()) << run.Errors;
  EXPECT_NE(run.Warnings.find("ignored 1 lines"), std::string::npos) << run.Warnings;
  EXPECT_GT(run.Cells, 0);
}

TEST(NaiveVoxelizeBadInput, NaNAndInfiniteCoordinates)
{
  for (double bad :
    { std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity() })
  {
    auto mesh = MakeTriangleMesh({ { 0, 0, 0 }, { bad, 0, 0 }, { 0, 4, 0 } }, { { 0, 1, 2 } });
    const BadRun run = RunBad(mesh);
    EXPECT_NE(run.Errors.find("NaN or infinite"), std::string::npos) << run.Errors;
    EXPECT_EQ(run.Cells, 0);
  }
}

TEST(NaiveVoxelizeBadInput, ZeroAreaTrianglesAreSkippedAndCounted)
{
  // One good triangle, one with a repeated vertex, one with collinear vertices.
  auto mesh = MakeTriangleMesh({ { 0, 0, 0 }, { 4, 0, 0 }, { 0, 4, 0 }, { 1, 1, 1 }, { 2, 2, 2 } },
    { { 0, 1, 2 }, { 0, 0, 1 }, { 0, 3, 4 } });
  const BadRun run = RunBad(mesh, [](vtkNaiveVoxelize* f) {
    f->SetSizingModeToScaleFactor();
    f->SetScaleFactor(1.0);
  });
  EXPECT_EQ(run.Degenerate, 2);
  EXPECT_NE(run.Warnings.find("skipped 2 zero-area"), std::string::npos) << run.Warnings;
  const Voxelized v = Voxelize(mesh, 1.0);
  EXPECT_EQ(v.Voxels.Size(), 15u); // only the good triangle: x + y <= 4
}

TEST(NaiveVoxelizeBadInput, ScaleFactorOutOfRange)
{
  auto mesh = MakeTriangleMesh({ { 0, 0, 0 }, { 4, 0, 0 }, { 0, 4, 0 } }, { { 0, 1, 2 } });
  for (double xi : { 0.0, -2.0, std::numeric_limits<double>::quiet_NaN() })
  {
    const BadRun run = RunBad(mesh, [xi](vtkNaiveVoxelize* f) {
      f->SetSizingModeToScaleFactor();
      f->SetScaleFactor(xi);
    });
    EXPECT_NE(run.Errors.find("positive and finite"), std::string::npos) << run.Errors;
    EXPECT_EQ(run.Cells, 0);
  }
}

TEST(NaiveVoxelizeBadInput, ResolutionIsClampedToItsRange)
{
  vtkNew<vtkNaiveVoxelize> filter;
  filter->SetResolution(0);
  EXPECT_EQ(filter->GetResolution(), 1);
  filter->SetResolution(1 << 30);
  EXPECT_EQ(filter->GetResolution(), 65536);
  filter->SetPadding(-3);
  EXPECT_EQ(filter->GetPadding(), 0);
}

TEST(NaiveVoxelizeBadInput, FlatMeshInResolutionModeNeedsAScaleFactor)
{
  auto mesh = MakeTriangleMesh({ { 1, 1, 1 }, { 1, 1, 1 }, { 1, 1, 1 } }, { { 0, 1, 2 } });
  const BadRun run = RunBad(mesh);
  EXPECT_NE(run.Errors.find("zero size"), std::string::npos) << run.Errors;
  EXPECT_EQ(run.Cells, 0);
}

TEST(NaiveVoxelizeBadInput, HugeCoordinatesAreRefused)
{
  auto mesh =
    MakeTriangleMesh({ { 1e12, 0, 0 }, { 1e12 + 1, 0, 0 }, { 1e12, 1, 0 } }, { { 0, 1, 2 } });
  const BadRun run = RunBad(mesh, [](vtkNaiveVoxelize* f) {
    f->SetSizingModeToScaleFactor();
    f->SetScaleFactor(4.0);
  });
  EXPECT_NE(run.Errors.find("beyond the supported range"), std::string::npos) << run.Errors;
  EXPECT_NE(run.Errors.find("[4e+12, 4e+12] x [-2, 6] x [-2, 2]"), std::string::npos) << run.Errors;
  EXPECT_EQ(run.Cells, 0);
  // Beyond int64 (1e17 x 128 = 1.28e19): the span is still said as it is, not wrapped around.
  auto far = MakeTriangleMesh({ { 1e17, 0, 0 }, { 1e17, 1, 0 }, { 1e17, 0, 1 } }, { { 0, 1, 2 } });
  const BadRun farRun = RunBad(far, [](vtkNaiveVoxelize* f) {
    f->SetSizingModeToScaleFactor();
    f->SetScaleFactor(128.0);
  });
  EXPECT_NE(
    farRun.Errors.find("lattice coordinates [1.28e+19, 1.28e+19] x [-2, 130]"), std::string::npos)
    << farRun.Errors;
  EXPECT_EQ(farRun.Cells, 0);
}

TEST(NaiveVoxelizeBadInput, GridTooBigForTheMemoryLimitIsRefusedWithItsSize)
{
  auto mesh = digtest::MakeCube(1);
  const BadRun run = RunBad(mesh, [](vtkNaiveVoxelize* f) {
    f->SetResolution(2000); // 2005^3 cells * 7 bytes = 52.5 GiB
    f->SetMemoryLimit(4096);
  });
  EXPECT_NE(run.Errors.find("would need 52.5 GiB"), std::string::npos) << run.Errors;
  EXPECT_EQ(run.Cells, 0);
}

TEST(NaiveVoxelize, VoxelListHoldsTheSameVoxelsAsTheImage)
{
  auto mesh = digtest::Rotate(digtest::MakeTorus(1.0, 0.4, 40, 20), 4);
  const Voxelized image = Voxelize(mesh, 0, 64);
  vtkNew<vtkNaiveVoxelize> filter;
  filter->SetInputData(mesh);
  filter->SetResolution(64);
  filter->SetOutputType(vtkNaiveVoxelize::VOXEL_LIST);
  filter->Update();
  vtkPolyData* list = filter->GetPolyDataOutput();
  ASSERT_NE(list, nullptr);
  EXPECT_EQ(list->GetNumberOfPoints(), vtkIdType(image.Voxels.Size()));
  EXPECT_EQ(list->GetNumberOfVerts(), vtkIdType(image.Voxels.Size()));
  dig::VoxelSet fromList;
  double xi = 0;
  std::string error;
  ASSERT_TRUE(dig::ReadVoxelSet(list, fromList, xi, error)) << error;
  EXPECT_EQ(xi, image.ScaleFactor);
  EXPECT_EQ(fromList.Keys, image.Voxels.Keys);
  EXPECT_EQ(fromList.Labels, image.Voxels.Labels);
  EXPECT_EQ(fromList.TriangleIds, image.Voxels.TriangleIds);
  EXPECT_EQ(fromList.Axes, image.Voxels.Axes);
  EXPECT_EQ(dig::GetFieldValue(list, "NumberOfVoxels", -1), double(image.Voxels.Size()));
  // Each point is its voxel's centre.
  double p[3];
  list->GetPoint(0, p);
  const auto c = dig::UnpackVoxel(fromList.Keys[0]);
  EXPECT_NEAR(p[0], c[0] / xi, 1e-6);
  EXPECT_NEAR(p[2], c[2] / xi, 1e-6);
}

TEST(NaiveVoxelizeBadInput, VoxelListOverTheMemoryLimitIsRefusedWithItsSize)
{
  auto mesh = digtest::MakeSphere(2000);
  const BadRun run = RunBad(mesh, [](vtkNaiveVoxelize* f) {
    f->SetOutputType(vtkNaiveVoxelize::VOXEL_LIST);
    f->SetResolution(1000); // a dense 1005^3 image would need 5.7 GiB; the list ~3M voxels
    f->SetMemoryLimit(10);
  });
  EXPECT_NE(run.Errors.find("the voxel list of"), std::string::npos) << run.Errors;
  EXPECT_NE(run.Errors.find("would need"), std::string::npos) << run.Errors;
}

using digtest::ProgressWatch;

TEST(NaiveVoxelize, ReportsProgressAndHonoursAbort)
{
  auto mesh = digtest::MakeSphere(60000); // enough triangles for chunked progress
  std::size_t fullRunEvents = 0;
  for (double abortAt : { 2.0, 0.3 })
  {
    vtkNew<vtkNaiveVoxelize> filter;
    filter->SetInputData(mesh);
    filter->SetResolution(128);
    ProgressWatch watch;
    watch.AbortAt = abortAt;
    vtkNew<vtkCallbackCommand> observer;
    observer->SetCallback(ProgressWatch::Callback);
    observer->SetClientData(&watch);
    filter->AddObserver(vtkCommand::ProgressEvent, observer);
    vtkNew<digtest::MessageCapture> capture;
    capture->Watch(filter);
    filter->Update();
    ASSERT_GE(watch.Values.size(), 10u);
    EXPECT_TRUE(std::is_sorted(watch.Values.begin(), watch.Values.end()));
    if (abortAt > 1.0)
    {
      EXPECT_EQ(watch.Values.back(), 1.0);
      EXPECT_GT(filter->GetOutput()->GetNumberOfCells(), 0);
      fullRunEvents = watch.Values.size();
    }
    else
    {
      EXPECT_NE(capture->Warnings.find("aborted"), std::string::npos) << capture->Warnings;
      EXPECT_EQ(filter->GetOutput()->GetNumberOfCells(), 0);
      // The voxelization stopped at the next chunk: far fewer progress steps than a full run
      // (the executive still reports 1.0 when the request ends).
      EXPECT_LT(watch.Values.size(), fullRunEvents / 2);
    }
  }
}

namespace
{
/// The unit cube's six faces as quads (outward), over points of the given data type.
vtkSmartPointer<vtkPolyData> QuadCube(int pointType, bool storage64)
{
  vtkNew<vtkPoints> points;
  points->SetDataType(pointType);
  for (int k = 0; k < 8; ++k)
  {
    points->InsertNextPoint(4.0 * (k & 1), 4.0 * ((k >> 1) & 1), 4.0 * ((k >> 2) & 1));
  }
  vtkNew<vtkCellArray> polys;
  if (storage64)
  {
    polys->Use64BitStorage();
  }
  else
  {
    polys->Use32BitStorage();
  }
  const vtkIdType quads[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 },
    { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
  for (const auto& quad : quads)
  {
    polys->InsertNextCell(4, quad);
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  return mesh;
}
} // namespace

// The soup reads the cell arrays' own storage (32- or 64-bit ids) and the points' own array
// (float, double, or any other type through a copy): every combination gives the same
// triangles and points, and bounds equal to VTK's own.
TEST(NaiveVoxelize, TriangleSoupIsTheSameForEveryStorage)
{
  dig::TriangleSoup reference;
  bool first = true;
  for (int type : { VTK_FLOAT, VTK_DOUBLE, VTK_INT })
  {
    for (bool storage64 : { false, true })
    {
      SCOPED_TRACE(std::to_string(type) + (storage64 ? " 64-bit" : " 32-bit"));
      vtkSmartPointer<vtkPolyData> mesh = QuadCube(type, storage64);
      dig::TriangleSoup soup;
      dig::SoupReport report;
      dig::BuildTriangleSoup(mesh, 0.5, soup, report);
      EXPECT_TRUE(report.BadCell.empty()) << report.BadCell;
      ASSERT_EQ(soup.Size(), 12u); // two triangles per quad
      double bounds[6], vtkBounds[6];
      EXPECT_EQ(dig::ComputeMeshBounds(mesh, bounds), 0);
      mesh->GetPoints()->GetBounds(vtkBounds);
      for (int b = 0; b < 6; ++b)
      {
        EXPECT_EQ(bounds[b], vtkBounds[b]);
      }
      if (first)
      {
        reference = soup;
        first = false;
        continue;
      }
      EXPECT_EQ(soup.Points, reference.Points);
      EXPECT_EQ(soup.Triangles, reference.Triangles);
    }
  }
  EXPECT_EQ(reference.Points[7], (dig::Point3{ { 2.0, 2.0, 2.0 } }));
  // A bad id in 32-bit storage names its cell; a NaN point is counted and left out of the bounds.
  vtkSmartPointer<vtkPolyData> bad = QuadCube(VTK_FLOAT, false);
  const vtkIdType badQuad[4] = { 0, 1, 2, 9 };
  bad->GetPolys()->InsertNextCell(4, badQuad);
  bad->GetPoints()->SetPoint(7, std::nan(""), 0.0, 0.0);
  dig::TriangleSoup soup;
  dig::SoupReport report;
  dig::BuildTriangleSoup(bad, 1.0, soup, report);
  EXPECT_EQ(
    report.BadCell, "cell 6 (polygon 6) names point 9, but the mesh has 8 points (ids 0 .. 7)");
  EXPECT_EQ(report.NonFinitePoints, 1);
  double bounds[6];
  EXPECT_EQ(dig::ComputeMeshBounds(bad, bounds), 1);
  EXPECT_EQ(bounds[1], 4.0);
  EXPECT_EQ(bounds[5], 4.0); // points 4, 5 and 6 still have z = 4
}

// Points no polygon uses (OBJ files and clipped meshes leave them) do not size the lattice: a
// cube with a stray point a million units away gives the cube's voxels at every Resolution,
// as the cube alone. (They made the box a million units wide: at Resolution 64 the cube was a
// fraction of a voxel, and the tool blamed a feature too narrow for the lattice.)
TEST(NaiveVoxelize, PointsNoPolygonUsesDoNotSizeTheLattice)
{
  for (int type : { VTK_FLOAT, VTK_DOUBLE })
  {
    vtkSmartPointer<vtkPolyData> cube = QuadCube(type, false);
    vtkNew<vtkPolyData> stray;
    stray->DeepCopy(cube);
    stray->GetPoints()->InsertNextPoint(1e6, -1e6, 1e6);
    stray->GetPoints()->InsertNextPoint(std::nan(""), 0.0, 0.0);
    double cubeBounds[6], strayBounds[6];
    EXPECT_EQ(dig::ComputeMeshBounds(cube, cubeBounds), 0);
    EXPECT_EQ(dig::ComputeMeshBounds(stray, strayBounds), 1); // the NaN point still counts
    for (int b = 0; b < 6; ++b)
    {
      EXPECT_EQ(strayBounds[b], cubeBounds[b]);
    }
    stray->GetPoints()->SetPoint(9, 0.0, 0.0, 0.0); // no NaN left: the filter runs
    for (int resolution : { 8, 64 })
    {
      auto voxelize = [resolution](vtkPolyData* mesh) {
        vtkNew<vtkNaiveVoxelize> filter;
        filter->SetInputData(mesh);
        filter->SetResolution(resolution);
        filter->SetOutputType(vtkNaiveVoxelize::VOXEL_LIST);
        filter->Update();
        return std::make_pair(filter->GetUsedScaleFactor(),
          vtkSmartPointer<vtkDataSet>(filter->GetOutput())->GetNumberOfPoints());
      };
      const auto alone = voxelize(cube), withStray = voxelize(stray);
      EXPECT_EQ(withStray.first, alone.first) << resolution;
      EXPECT_EQ(withStray.second, alone.second) << resolution;
      EXPECT_GT(alone.second, 0);
    }
  }
}

// MergeSinkEntries against std::sort and a first-of-each-key scan, on random entries spread
// so that every bucketing is taken: rows of a small box, z slabs of a sparse set (one slab per
// z, and several z per slab), a single row; duplicate keys with other labels and triangles.
TEST(NaiveVoxelize, MergeSinkEntriesAgreesWithASortOnEveryBucketing)
{
  std::mt19937 random(181215u);
  struct Spread
  {
    const char* Name;
    std::int32_t Range[3]; // x, y, z extents of the random coordinates
    std::size_t Entries;
  };
  const Spread spreads[] = {
    { "dense box", { 40, 30, 20 }, 20000 },
    { "sparse, a slab per z", { 200000, 200000, 500 }, 3000 },
    { "sparse, slabs of several z", { 1000, 1000, 900000 }, 3000 },
    { "one row", { 5000, 1, 1 }, 4000 },
    { "one voxel", { 1, 1, 1 }, 100 },
  };
  for (const Spread& spread : spreads)
  {
    for (int sinkCount : { 1, 3 })
    {
      SCOPED_TRACE(std::string(spread.Name) + ", " + std::to_string(sinkCount) + " sinks");
      std::vector<dig::VoxelSink> sinks(static_cast<std::size_t>(sinkCount));
      std::vector<dig::VoxelEntry> all;
      for (std::size_t i = 0; i < spread.Entries; ++i)
      {
        std::array<std::int64_t, 3> c;
        for (int a = 0; a < 3; ++a)
        {
          c[std::size_t(a)] =
            std::int64_t(random() % std::uint32_t(spread.Range[a])) - spread.Range[a] / 2;
        }
        // Some entries repeat a voxel with another label or triangle.
        const int copies = random() % 4 == 0 ? 3 : 1;
        for (int k = 0; k < copies; ++k)
        {
          const std::int32_t triangle = std::int32_t(random() % 1000);
          const std::uint8_t label = std::uint8_t(1 + random() % 3),
                             axis = std::uint8_t(random() % 3);
          sinks[random() % sinks.size()].Emit(c, triangle, label, axis);
          all.emplace_back(
            dig::PackVoxel(std::int32_t(c[0]), std::int32_t(c[1]), std::int32_t(c[2])), triangle,
            label, axis);
        }
      }
      std::vector<dig::VoxelSink*> pointers;
      for (auto& sink : sinks)
      {
        pointers.push_back(&sink);
      }
      dig::VoxelSet merged;
      dig::MergeSinkEntries(pointers, merged);
      std::sort(all.begin(), all.end());
      dig::VoxelSet expected;
      for (std::size_t i = 0; i < all.size(); ++i)
      {
        if (i == 0 || all[i - 1].Key() != all[i].Key())
        {
          expected.PushBack(all[i].Key(), all[i].Label(), all[i].TriangleId(), all[i].Axis());
        }
      }
      EXPECT_EQ(merged.Keys, expected.Keys);
      EXPECT_EQ(merged.Labels, expected.Labels);
      EXPECT_EQ(merged.TriangleIds, expected.TriangleIds);
      EXPECT_EQ(merged.Axes, expected.Axes);
      for (const auto& sink : sinks)
      {
        EXPECT_TRUE(sink.Entries.empty());
      }
    }
  }
}

// The raster visits exactly the columns that pass its own closed test, no more, no fewer, with
// the height of HeightInRange: every lattice point of the bounding box of the projection is
// tested by brute force, on 20000 random triangles (tiny, medium, long slivers, vertices on
// lattice and half-integer points, nearly axis-aligned, far from the origin), on all three
// axes. The row run (only its ends tested) relies on the tests being monotone along a row.
TEST(NaiveVoxelize, RasterVisitsExactlyTheColumnsThatPassItsTest)
{
  std::mt19937_64 random(1812u);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::size_t visitedColumns = 0, rowsWithGaps = 0;
  for (int trial = 0; trial < 20000; ++trial)
  {
    const int kind = trial % 5;
    const double size = kind == 0 ? 1.5 : (kind == 1 ? 20.0 : 60.0);
    const double offset = kind == 4 ? 1e5 : 0.0;
    std::array<dig::Point3, 3> p;
    for (auto& point : p)
    {
      for (double& x : point)
      {
        x = offset + size * unit(random);
        if (kind == 3)
        {
          x = std::round(2.0 * x) / 2.0; // lattice and half-integer points
        }
      }
    }
    if (kind == 2)
    {
      // A sliver: the third vertex near the segment of the first two.
      const double t = unit(random);
      for (int a = 0; a < 3; ++a)
      {
        p[2][a] = p[0][a] + t * (p[1][a] - p[0][a]) + 0.01 * (unit(random) - 0.5);
      }
    }
    if (trial % 7 == 0)
    {
      p[1][trial % 3] = p[0][trial % 3]; // an edge orthogonal to an axis
    }
    const dig::CanonicalTriangle triangle(p[0], p[1], p[2]);
    for (int axis = 0; axis < 3; ++axis)
    {
      const double s = triangle.ProjectionSign(axis);
      const auto axes = dig::PlaneAxes(axis);
      std::map<std::pair<std::int64_t, std::int64_t>, double> visited;
      triangle.ForEachColumn(axis, [&](std::int64_t u, std::int64_t v, double height) {
        EXPECT_TRUE(visited.emplace(std::make_pair(u, v), height).second) << "column visited twice";
      });
      visitedColumns += visited.size();
      if (s == 0.0)
      {
        EXPECT_TRUE(visited.empty());
        continue;
      }
      const auto rangeU = triangle.Range(axes[0]), rangeV = triangle.Range(axes[1]);
      const auto rangeW = triangle.Range(axis);
      std::size_t inside = 0;
      for (std::int64_t u = std::int64_t(std::floor(rangeU[0])) - 1;
           u <= std::int64_t(std::ceil(rangeU[1])) + 1; ++u)
      {
        bool seen = false, ended = false;
        for (std::int64_t v = std::int64_t(std::floor(rangeV[0])) - 1;
             v <= std::int64_t(std::ceil(rangeV[1])) + 1; ++v)
        {
          const bool in = triangle.InsideProjection(axes, s, double(u), double(v));
          rowsWithGaps += in && ended ? 1 : 0;
          ended = ended || (seen && !in);
          seen = seen || in;
          if (!in)
          {
            EXPECT_EQ(visited.count({ u, v }), 0u)
              << "axis " << axis << ": column (" << u << ", " << v << ") fails the test";
            continue;
          }
          ++inside;
          const auto it = visited.find({ u, v });
          if (it == visited.end())
          {
            ADD_FAILURE() << "trial " << trial << ", axis " << axis << ": column (" << u << ", "
                          << v << ") passes the test but is not visited";
            continue;
          }
          EXPECT_EQ(
            it->second, triangle.HeightInRange(axis, double(u), double(v), rangeW[0], rangeW[1]));
        }
      }
      EXPECT_EQ(inside, visited.size());
    }
  }
  EXPECT_EQ(rowsWithGaps, 0u); // the monotonicity the row run relies on
  EXPECT_GT(visitedColumns, 1000000u);
}
