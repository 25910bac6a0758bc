// SPDX-License-Identifier: BSD-3-Clause
// GeodesicBFS: d_g equals a brute-force BFS written here (std::set of coordinates, std::queue,
// no VoxelIndex) on random voxel sets, thin shells and voxelized meshes for 6-, 18- and
// 26-connectivity, with progress reports and abort; the BFS invariants of DESIGN.md section 4
// hold; Lemma 3 of the paper (d_g = d_inf of the projections on an axis-aligned square, and how
// far tilted planar patches are from it); and the filter's seeds, domain, cut-off, field data
// and errors.
#include "digGeodesicBFS.h"
#include "digGracefulRepair.h"
#include "digNaiveVoxelize.h"
#include "digNames.h"
#include "digProgressHooks.h"
#include "digTriangleSoup.h"
#include "digVoxelDataIO.h"
#include "digVoxelSet.h"
#include "digTestErrors.h"
#include "digTestMeshes.h"
#include "vtkGeodesicBFS.h"
#include "vtkGracefulRepair.h"
#include "vtkNaiveVoxelize.h"

#include <vtkAppendPolyData.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <queue>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace
{
using Coord = std::array<int, 3>;
using DistanceMap = std::map<Coord, int>;

// ---------------------------------------------------------------------------------------------
// The reference: a textbook BFS over a std::set of lattice coordinates. Its neighbourhood is
// written out here (not dig::NeighbourhoodOffsets) so that it shares nothing with the code under
// test.
bool IsNeighbourStep(int dx, int dy, int dz, int connectivity)
{
  const int nonZero = (dx != 0) + (dy != 0) + (dz != 0);
  if (nonZero == 0)
  {
    return false;
  }
  switch (connectivity)
  {
    case 6:
      return nonZero == 1;
    case 18:
      return nonZero <= 2;
    default:
      return true; // 26
  }
}

std::vector<Coord> Neighbours(const Coord& c, int connectivity)
{
  std::vector<Coord> result;
  for (int dz = -1; dz <= 1; ++dz)
  {
    for (int dy = -1; dy <= 1; ++dy)
    {
      for (int dx = -1; dx <= 1; ++dx)
      {
        if (IsNeighbourStep(dx, dy, dz, connectivity))
        {
          result.push_back({ c[0] + dx, c[1] + dy, c[2] + dz });
        }
      }
    }
  }
  return result;
}

DistanceMap ReferenceBFS(
  const std::set<Coord>& domain, const std::vector<Coord>& seeds, int connectivity, int cutOff = -1)
{
  DistanceMap distance;
  std::queue<Coord> queue;
  for (const Coord& s : seeds)
  {
    if (domain.count(s) && !distance.count(s))
    {
      distance[s] = 0;
      queue.push(s);
    }
  }
  while (!queue.empty())
  {
    const Coord c = queue.front();
    queue.pop();
    const int d = distance[c];
    if (cutOff >= 0 && d >= cutOff)
    {
      continue;
    }
    for (const Coord& n : Neighbours(c, connectivity))
    {
      if (domain.count(n) && !distance.count(n))
      {
        distance[n] = d + 1;
        queue.push(n);
      }
    }
  }
  return distance;
}

int Chebyshev(int du, int dv)
{
  return std::max(std::abs(du), std::abs(dv));
}

// ---------------------------------------------------------------------------------------------
// The voxels of an image, read straight from its VoxelLabel array and extent (not through
// dig::ReadVoxelSet): lattice voxel (i, j, k) is cell (i, j, k) of the structured extent.
struct ImageVoxels
{
  std::vector<Coord> Coords;          ///< in cell order
  std::vector<vtkIdType> Cells;       ///< cell id of each
  std::vector<std::uint8_t> Labels;   ///< VoxelLabel of each
  std::map<Coord, vtkIdType> CellOf;

  std::set<Coord> Domain(bool naiveOnly) const
  {
    std::set<Coord> result;
    for (std::size_t i = 0; i < this->Coords.size(); ++i)
    {
      if (!naiveOnly || this->Labels[i] == dig::NaiveLabel)
      {
        result.insert(this->Coords[i]);
      }
    }
    return result;
  }
};

ImageVoxels ReadImageVoxels(vtkImageData* image)
{
  ImageVoxels result;
  auto* labels =
    vtkUnsignedCharArray::SafeDownCast(image->GetCellData()->GetArray(dig::names::VoxelLabel));
  EXPECT_NE(labels, nullptr);
  if (!labels)
  {
    return result;
  }
  int e[6];
  image->GetExtent(e);
  const int nx = e[1] - e[0], ny = e[3] - e[2], nz = e[5] - e[4];
  EXPECT_EQ(vtkIdType(nx) * ny * nz, labels->GetNumberOfTuples());
  for (int k = 0; k < nz; ++k)
  {
    for (int j = 0; j < ny; ++j)
    {
      for (int i = 0; i < nx; ++i)
      {
        const vtkIdType cell = i + vtkIdType(nx) * (j + vtkIdType(ny) * k);
        const std::uint8_t label = labels->GetValue(cell);
        if (label != dig::EmptyLabel)
        {
          const Coord c{ e[0] + i, e[2] + j, e[4] + k };
          result.Coords.push_back(c);
          result.Cells.push_back(cell);
          result.Labels.push_back(label);
          result.CellOf[c] = cell;
        }
      }
    }
  }
  return result;
}

vtkIntArray* DistanceArray(vtkImageData* image)
{
  return vtkIntArray::SafeDownCast(image->GetCellData()->GetArray(dig::names::GeodesicDistance));
}

/// NaiveVoxelize (Resolution) -> GracefulRepair, or NaiveVoxelize alone.
vtkSmartPointer<vtkImageData> Voxelize(vtkPolyData* mesh, int resolution, bool repair = true)
{
  vtkNew<vtkNaiveVoxelize> voxelize;
  voxelize->SetInputData(mesh);
  voxelize->SetResolution(resolution);
  if (!repair)
  {
    voxelize->Update();
    return voxelize->GetImageDataOutput();
  }
  vtkNew<vtkGracefulRepair> graceful;
  graceful->SetInputConnection(voxelize->GetOutputPort());
  graceful->SetSourceData(mesh);
  graceful->Update();
  return graceful->GetImageDataOutput();
}

/// Runs vtkGeodesicBFS on `image` after `configure`; errors and warnings go to `capture`.
vtkSmartPointer<vtkImageData> RunBFS(vtkImageData* image,
  const std::function<void(vtkGeodesicBFS*)>& configure = {},
  digtest::MessageCapture* capture = nullptr)
{
  vtkNew<vtkGeodesicBFS> bfs;
  if (capture)
  {
    capture->Watch(bfs);
  }
  bfs->SetInputData(image);
  if (configure)
  {
    configure(bfs);
  }
  bfs->Update();
  return bfs->GetImageDataOutput();
}

/// Checks GeodesicDistance of `output` against the reference distances on `voxels` (-1 where
/// the reference did not reach or the voxel is outside `domain`), and the field data.
void ExpectMatchesReference(vtkImageData* output, const ImageVoxels& voxels,
  const std::set<Coord>& domain, const DistanceMap& reference, const std::string& what)
{
  SCOPED_TRACE(what);
  vtkIntArray* distance = DistanceArray(output);
  ASSERT_NE(distance, nullptr);
  ASSERT_EQ(distance->GetNumberOfTuples(), output->GetNumberOfCells());
  // Empty cells are -1.
  vtkIdType nonEmptyReached = 0;
  for (vtkIdType cell = 0; cell < distance->GetNumberOfTuples(); ++cell)
  {
    nonEmptyReached += distance->GetValue(cell) >= 0;
  }
  std::size_t mismatches = 0;
  int maximum = -1;
  for (std::size_t i = 0; i < voxels.Coords.size(); ++i)
  {
    const Coord& c = voxels.Coords[i];
    const auto found = reference.find(c);
    const int expected = domain.count(c) && found != reference.end() ? found->second : -1;
    const int got = distance->GetValue(voxels.Cells[i]);
    if (got != expected && mismatches++ < 5)
    {
      ADD_FAILURE() << "voxel (" << c[0] << ", " << c[1] << ", " << c[2] << "): distance " << got
                    << ", reference " << expected;
    }
    maximum = std::max(maximum, expected);
  }
  EXPECT_EQ(mismatches, 0u);
  EXPECT_EQ(nonEmptyReached, vtkIdType(reference.size())) << "reached cells outside the voxels";
  EXPECT_EQ(dig::GetFieldValue(output, "LargestGeodesicDistance", -2), maximum);
  EXPECT_EQ(dig::GetFieldValue(output, "NumberOfReachedVoxels", -2), double(reference.size()));
  EXPECT_EQ(dig::GetFieldValue(output, "NumberOfUnreachedVoxels", -2),
    double(domain.size() - reference.size()));
}

/// The BFS invariants (DESIGN.md section 4) on an output, checked on the voxels alone.
void ExpectBFSInvariants(vtkImageData* output, const ImageVoxels& voxels,
  const std::set<Coord>& domain, int connectivity, bool complete, const std::string& what)
{
  SCOPED_TRACE(what);
  vtkIntArray* distance = DistanceArray(output);
  ASSERT_NE(distance, nullptr);
  auto at = [&](const Coord& c) {
    const auto cell = voxels.CellOf.find(c);
    return cell == voxels.CellOf.end() ? -1 : distance->GetValue(cell->second);
  };
  std::size_t failures = 0, zeros = 0;
  for (const Coord& c : voxels.Coords)
  {
    const int d = at(c);
    if (!domain.count(c))
    {
      EXPECT_EQ(d, -1);
      continue;
    }
    if (d < 0)
    {
      continue;
    }
    zeros += d == 0;
    bool hasParent = d == 0;
    for (const Coord& n : Neighbours(c, connectivity))
    {
      if (!domain.count(n))
      {
        continue;
      }
      const int e = at(n);
      if (e < 0)
      {
        // Only a cut-off search leaves a domain neighbour of a reached voxel unreached.
        if (complete && failures++ < 5)
        {
          ADD_FAILURE() << "reached voxel with an unreached domain neighbour";
        }
        continue;
      }
      if (std::abs(e - d) > 1 && failures++ < 5)
      {
        ADD_FAILURE() << "neighbours at distances " << d << " and " << e;
      }
      hasParent = hasParent || e == d - 1;
    }
    if (!hasParent && failures++ < 5)
    {
      ADD_FAILURE() << "voxel (" << c[0] << ", " << c[1] << ", " << c[2] << ") at distance " << d
                    << " has no neighbour at " << d - 1;
    }
  }
  EXPECT_EQ(failures, 0u);
  EXPECT_GE(zeros, 1u);
}

std::vector<Coord> SeedVoxelsOf(vtkImageData* output)
{
  std::vector<Coord> result;
  auto* seeds = vtkIntArray::SafeDownCast(output->GetFieldData()->GetArray("SeedVoxels"));
  EXPECT_NE(seeds, nullptr);
  if (seeds)
  {
    EXPECT_EQ(seeds->GetNumberOfComponents(), 3);
    for (vtkIdType i = 0; i < seeds->GetNumberOfTuples(); ++i)
    {
      result.push_back(
        { seeds->GetTypedComponent(i, 0), seeds->GetTypedComponent(i, 1), seeds->GetTypedComponent(i, 2) });
    }
  }
  return result;
}

/// The voxel the filter must pick for a world seed: nearest centre (scaled space), ties to the
/// first in cell order; brute force over every domain voxel.
Coord NearestVoxelBruteForce(const ImageVoxels& voxels, const std::set<Coord>& domain,
  const double world[3], double xi, double* distanceOut = nullptr)
{
  double best = 1e300;
  Coord result{ 0, 0, 0 };
  for (const Coord& c : voxels.Coords) // cell order = key order
  {
    if (!domain.count(c))
    {
      continue;
    }
    double d2 = 0;
    for (int a = 0; a < 3; ++a)
    {
      d2 += (c[a] - world[a] * xi) * (c[a] - world[a] * xi);
    }
    if (d2 < best)
    {
      best = d2;
      result = c;
    }
  }
  if (distanceOut)
  {
    *distanceOut = std::sqrt(best);
  }
  return result;
}

vtkSmartPointer<vtkPolyData> Translated(vtkPolyData* mesh, double dx, double dy, double dz)
{
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(mesh);
  vtkPoints* points = copy->GetPoints();
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    points->SetPoint(i, p[0] + dx, p[1] + dy, p[2] + dz);
  }
  return copy;
}

vtkSmartPointer<vtkPolyData> PointCloud(const std::vector<std::array<double, 3>>& points)
{
  vtkNew<vtkPoints> p;
  vtkNew<vtkCellArray> vertices;
  for (const auto& q : points)
  {
    const vtkIdType id = p->InsertNextPoint(q.data());
    vertices->InsertNextCell(1, &id);
  }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(p);
  cloud->SetVerts(vertices);
  return cloud;
}

// ---------------------------------------------------------------------------------------------
// Random voxel sets through dig::GeodesicBFS directly.
struct RandomSet
{
  std::set<Coord> Domain;
  std::vector<dig::VoxelKey> Keys; ///< sorted
  std::map<Coord, std::int64_t> PositionOf;
};

// Keys and positions of set.Domain.
void IndexDomain(RandomSet& set)
{
  set.Keys.clear();
  set.PositionOf.clear();
  for (const Coord& c : set.Domain)
  {
    set.Keys.push_back(dig::PackVoxel(c[0], c[1], c[2]));
  }
  std::sort(set.Keys.begin(), set.Keys.end());
  for (std::size_t i = 0; i < set.Keys.size(); ++i)
  {
    const auto c = dig::UnpackVoxel(set.Keys[i]);
    set.PositionOf[{ c[0], c[1], c[2] }] = std::int64_t(i);
  }
}

RandomSet MakeRandomSet(const Coord& origin, int side, double density, unsigned seed)
{
  std::mt19937 engine(seed);
  std::bernoulli_distribution keep(density);
  RandomSet set;
  for (int z = 0; z < side; ++z)
  {
    for (int y = 0; y < side; ++y)
    {
      for (int x = 0; x < side; ++x)
      {
        if (keep(engine))
        {
          set.Domain.insert({ origin[0] + x, origin[1] + y, origin[2] + z });
        }
      }
    }
  }
  IndexDomain(set);
  return set;
}

// The lattice points between two spheres about `centre` (radii in lattice units), with holes
// punched at random: a thin shell like a voxelized surface, hundreds of levels of small
// frontiers, rows crossing 64-bit words at every offset.
RandomSet MakeShell(const Coord& centre, double inner, double outer, double holes, unsigned seed)
{
  std::mt19937 engine(seed);
  std::bernoulli_distribution punch(holes);
  RandomSet set;
  const int r = int(std::ceil(outer));
  for (int z = -r; z <= r; ++z)
  {
    for (int y = -r; y <= r; ++y)
    {
      for (int x = -r; x <= r; ++x)
      {
        const double d = std::sqrt(double(x * x + y * y + z * z));
        if (d >= inner && d <= outer && !punch(engine))
        {
          set.Domain.insert({ centre[0] + x, centre[1] + y, centre[2] + z });
        }
      }
    }
  }
  IndexDomain(set);
  return set;
}

void ExpectResultMatches(const RandomSet& set, const dig::GeodesicBFSResult& result,
  const DistanceMap& reference, const std::string& what)
{
  SCOPED_TRACE(what);
  ASSERT_EQ(result.Distances.size(), set.Keys.size());
  std::size_t mismatches = 0;
  int maximum = -1;
  for (std::size_t i = 0; i < set.Keys.size(); ++i)
  {
    const auto u = dig::UnpackVoxel(set.Keys[i]);
    const Coord c{ u[0], u[1], u[2] };
    const auto found = reference.find(c);
    const int expected = found == reference.end() ? -1 : found->second;
    maximum = std::max(maximum, expected);
    if (result.Distances[i] != expected && mismatches++ < 5)
    {
      ADD_FAILURE() << "voxel (" << c[0] << ", " << c[1] << ", " << c[2] << "): "
                    << result.Distances[i] << " vs reference " << expected;
    }
  }
  EXPECT_EQ(mismatches, 0u);
  EXPECT_EQ(result.Reached, reference.size());
  EXPECT_EQ(result.LargestDistanceReached, maximum);
}
} // namespace

// =============================================================================================
// Brute-force agreement
// =============================================================================================

TEST(GeodesicBFS, EqualsBruteForceOnRandomVoxelSets)
{
  const std::vector<Coord> origins = { { 0, 0, 0 }, { -6, -6, -6 }, { -20, 3, -9 } };
  std::size_t runs = 0;
  for (std::size_t o = 0; o < origins.size(); ++o)
  {
    for (double density : { 0.1, 0.25, 0.4, 0.7, 1.0 })
    {
      for (unsigned seed : { 1u, 2u })
      {
        const RandomSet set = MakeRandomSet(origins[o], 12, density, seed + 17 * unsigned(o));
        if (set.Keys.empty())
        {
          continue;
        }
        dig::VoxelIndex index;
        index.Build(set.Keys);
        std::mt19937 engine(seed * 31 + unsigned(o));
        std::uniform_int_distribution<std::int64_t> pick(0, std::int64_t(set.Keys.size()) - 1);
        for (int numberOfSeeds : { 1, 3 })
        {
          std::vector<std::int64_t> seeds;
          std::vector<Coord> seedCoords;
          for (int s = 0; s < numberOfSeeds; ++s)
          {
            seeds.push_back(pick(engine));
            const auto c = dig::UnpackVoxel(set.Keys[std::size_t(seeds.back())]);
            seedCoords.push_back({ c[0], c[1], c[2] });
          }
          for (int connectivity : { 6, 18, 26 })
          {
            for (int cutOff : { -1, 0, 2 })
            {
              dig::GeodesicBFS bfs;
              bfs.Connectivity = connectivity;
              bfs.MaximumDistance = cutOff;
              dig::GeodesicBFSResult result;
              ASSERT_TRUE(bfs.Execute(index, set.Keys.size(), seeds, result));
              const DistanceMap reference = ReferenceBFS(set.Domain, seedCoords, connectivity, cutOff);
              ExpectResultMatches(set, result, reference,
                "origin " + std::to_string(o) + " density " + std::to_string(density) +
                  " seed " + std::to_string(seed) + " seeds " + std::to_string(numberOfSeeds) +
                  " connectivity " + std::to_string(connectivity) + " cut-off " +
                  std::to_string(cutOff));
              ++runs;
            }
          }
        }
      }
    }
  }
  std::printf("random voxel sets: %zu BFS runs equal to the reference\n", runs);
}

TEST(GeodesicBFS, EqualsBruteForceOnShellsAndLargeSetsWithAReusedResult)
{
  // Large enough for progress reports (every 65536 voxels) and growing frontier buffers; one
  // result object for all runs, so that a stale, larger or smaller Distances is overwritten.
  std::vector<RandomSet> sets;
  sets.push_back(MakeShell({ 3, -70, 11 }, 30.0, 31.2, 0.0, 1));
  sets.push_back(MakeShell({ -40, 5, 0 }, 45.0, 46.0, 0.15, 2));
  sets.push_back(MakeRandomSet({ -9, 4, 1 }, 45, 0.8, 3));
  dig::GeodesicBFSResult result;
  for (std::size_t k = 0; k < sets.size(); ++k)
  {
    const RandomSet& set = sets[k];
    dig::VoxelIndex index;
    index.Build(set.Keys);
    // One seed on the holed shell, two elsewhere.
    std::vector<std::int64_t> seeds = { 0 };
    if (k != 1)
    {
      seeds.push_back(std::int64_t(set.Keys.size() / 3));
    }
    std::vector<Coord> seedCoords;
    for (std::int64_t seed : seeds)
    {
      const auto c = dig::UnpackVoxel(set.Keys[std::size_t(seed)]);
      seedCoords.push_back({ c[0], c[1], c[2] });
    }
    for (int connectivity : { 6, 18, 26 })
    {
      for (int cutOff : { -1, 7 })
      {
        dig::GeodesicBFS bfs;
        bfs.Connectivity = connectivity;
        bfs.MaximumDistance = cutOff;
        ASSERT_TRUE(bfs.Execute(index, set.Keys.size(), seeds, result));
        const DistanceMap reference = ReferenceBFS(set.Domain, seedCoords, connectivity, cutOff);
        ExpectResultMatches(set, result, reference,
          "set " + std::to_string(k) + " (" + std::to_string(set.Keys.size()) +
            " voxels) connectivity " + std::to_string(connectivity) + " cut-off " +
            std::to_string(cutOff));
      }
    }
  }
}

TEST(GeodesicBFS, ProgressRisesAndAbortStops)
{
  const RandomSet set = MakeRandomSet({ 0, 0, 0 }, 53, 0.95, 4); // about 141k voxels: two reports
  dig::VoxelIndex index;
  index.Build(set.Keys);
  dig::GeodesicBFS bfs;
  dig::GeodesicBFSResult plain, watched;
  ASSERT_TRUE(bfs.Execute(index, set.Keys.size(), { 0 }, plain));
  std::vector<double> reports;
  dig::ProgressHooks hooks;
  hooks.Report = [&](double p) { reports.push_back(p); };
  ASSERT_TRUE(bfs.Execute(index, set.Keys.size(), { 0 }, watched, hooks));
  EXPECT_EQ(watched.Distances, plain.Distances);
  ASSERT_FALSE(reports.empty());
  for (std::size_t i = 0; i < reports.size(); ++i)
  {
    EXPECT_GT(reports[i], 0.0);
    EXPECT_LE(reports[i], 1.0);
    if (i > 0)
    {
      EXPECT_GT(reports[i], reports[i - 1]);
    }
  }
  hooks.Abort = [] { return true; };
  EXPECT_FALSE(bfs.Execute(index, set.Keys.size(), { 0 }, watched, hooks));
}

TEST(GeodesicBFS, MultiSeedIsTheMinimumOfSingleSeeds)
{
  const RandomSet set = MakeRandomSet({ -5, -7, -3 }, 12, 0.45, 9);
  dig::VoxelIndex index;
  index.Build(set.Keys);
  const std::vector<std::int64_t> seeds = { 3, std::int64_t(set.Keys.size() / 2),
    std::int64_t(set.Keys.size()) - 4 };
  for (int connectivity : { 6, 18, 26 })
  {
    dig::GeodesicBFS bfs;
    bfs.Connectivity = connectivity;
    dig::GeodesicBFSResult all;
    ASSERT_TRUE(bfs.Execute(index, set.Keys.size(), seeds, all));
    std::vector<dig::GeodesicBFSResult> single(seeds.size());
    for (std::size_t s = 0; s < seeds.size(); ++s)
    {
      ASSERT_TRUE(bfs.Execute(index, set.Keys.size(), { seeds[s] }, single[s]));
    }
    for (std::size_t i = 0; i < set.Keys.size(); ++i)
    {
      int expected = -1;
      for (const auto& r : single)
      {
        if (r.Distances[i] >= 0 && (expected < 0 || r.Distances[i] < expected))
        {
          expected = r.Distances[i];
        }
      }
      ASSERT_EQ(all.Distances[i], expected) << "voxel " << i << " connectivity " << connectivity;
    }
  }
  // Duplicate and out-of-range seeds are ignored, not counted twice.
  dig::GeodesicBFS bfs;
  dig::GeodesicBFSResult once, twice;
  ASSERT_TRUE(bfs.Execute(index, set.Keys.size(), { 5 }, once));
  ASSERT_TRUE(bfs.Execute(index, set.Keys.size(), { 5, 5, -1, std::int64_t(set.Keys.size()) }, twice));
  EXPECT_EQ(once.Distances, twice.Distances);
  EXPECT_EQ(once.Reached, twice.Reached);
}

TEST(GeodesicBFS, RefusesOtherConnectivities)
{
  const RandomSet set = MakeRandomSet({ 0, 0, 0 }, 4, 0.5, 3);
  dig::VoxelIndex index;
  index.Build(set.Keys);
  for (int connectivity : { 0, 4, 7, 8, 27 })
  {
    dig::GeodesicBFS bfs;
    bfs.Connectivity = connectivity;
    dig::GeodesicBFSResult result;
    EXPECT_FALSE(bfs.Execute(index, set.Keys.size(), { 0 }, result)) << connectivity;
  }
}

TEST(GeodesicBFS, NearestVoxelEqualsBruteForce)
{
  // Nearest voxel within the tolerance, ties to the lower key, -1 when none: against a scan of
  // the whole list, for points inside, near and far from the set and tolerances up to
  // "infinite". (A large tolerance must cost at most a sweep of the set's box: this test would
  // not finish otherwise.)
  const RandomSet set = MakeRandomSet({ -8, 2, -5 }, 12, 0.05, 4);
  ASSERT_FALSE(set.Keys.empty());
  dig::VoxelIndex index;
  index.Build(set.Keys);
  auto bruteForce = [&](const dig::Point3& p, double tolerance) {
    std::int64_t nearest = -1;
    double best = tolerance * tolerance;
    for (std::size_t i = 0; i < set.Keys.size(); ++i) // key order: the first wins ties
    {
      const auto c = dig::UnpackVoxel(set.Keys[i]);
      const double d2 = (c[0] - p[0]) * (c[0] - p[0]) + (c[1] - p[1]) * (c[1] - p[1]) +
        (c[2] - p[2]) * (c[2] - p[2]);
      if (d2 < best || (d2 == best && nearest < 0))
      {
        best = d2;
        nearest = std::int64_t(i);
      }
    }
    return nearest;
  };
  std::mt19937 engine(12);
  std::uniform_real_distribution<double> coordinate(-30.0, 30.0);
  std::vector<dig::Point3> points;
  for (int trial = 0; trial < 400; ++trial)
  {
    points.push_back({ { coordinate(engine), coordinate(engine), coordinate(engine) } });
  }
  // Lattice points (ties between equidistant voxels), far and huge points.
  points.push_back({ { -3.0, 7.0, 0.0 } });
  points.push_back({ { -2.5, 7.5, 0.5 } });
  points.push_back({ { 1.0e7, 0.0, 0.0 } });
  points.push_back({ { 0.0, -1.0e12, 3.0 } });
  points.push_back({ { 1.0e300, 0.0, 0.0 } });
  std::size_t found = 0, none = 0;
  for (const dig::Point3& p : points)
  {
    for (double tolerance : { 0.0, 0.7, 2.0, 5.5, 40.0, 1.0e6, 1.0e300 })
    {
      const std::int64_t expected = bruteForce(p, tolerance);
      ASSERT_EQ(dig::GeodesicBFS::NearestVoxel(index, set.Keys, p, tolerance), expected)
        << "point (" << p[0] << ", " << p[1] << ", " << p[2] << ") tolerance " << tolerance;
      (expected < 0 ? none : found)++;
    }
  }
  EXPECT_GT(found, 100u);
  EXPECT_GT(none, 100u);
  EXPECT_EQ(dig::GeodesicBFS::NearestVoxel(index, set.Keys, { { NAN, 0.0, 0.0 } }, 1e6), -1);
  EXPECT_EQ(dig::GeodesicBFS::NearestVoxel(index, set.Keys, { { 0.0, 0.0, 0.0 } }, -1.0), -1);
}

TEST(GeodesicBFS, FilterEqualsBruteForceOnVoxelizedMeshes)
{
  struct Case
  {
    std::string Name;
    vtkSmartPointer<vtkPolyData> Mesh;
    int Resolution;
  };
  const std::vector<Case> cases = {
    { "sphere", digtest::MakeSphere(2000), 40 },
    { "torus-rot", digtest::Rotate(digtest::MakeTorus(), 11), 56 },
    { "mug", digtest::MakeMug(), 48 },
  };
  std::printf("%-10s %4s %7s | %5s %8s %8s %6s\n", "mesh", "res", "voxels", "conn", "reached",
    "unreach", "max");
  for (const Case& c : cases)
  {
    for (bool repair : { false, true })
    {
      vtkSmartPointer<vtkImageData> image = Voxelize(c.Mesh, c.Resolution, repair);
      const ImageVoxels voxels = ReadImageVoxels(image);
      ASSERT_GT(voxels.Coords.size(), 100u);
      const std::set<Coord> domain = voxels.Domain(false);
      for (int connectivity : { 6, 18, 26 })
      {
        const std::string what = c.Name + (repair ? " repaired" : " naive") + " connectivity " +
          std::to_string(connectivity);
        // Automatic seed: the first voxel in cell order.
        vtkSmartPointer<vtkImageData> output =
          RunBFS(image, [&](vtkGeodesicBFS* f) { f->SetConnectivity(connectivity); });
        const DistanceMap reference = ReferenceBFS(domain, { voxels.Coords.front() }, connectivity);
        ExpectMatchesReference(output, voxels, domain, reference, what + " automatic seed");
        ExpectBFSInvariants(output, voxels, domain, connectivity, true, what + " automatic seed");
        EXPECT_EQ(SeedVoxelsOf(output), std::vector<Coord>{ voxels.Coords.front() });
        std::printf("%-10s %4d %7zu | %5d %8zu %8zu %6d%s\n", c.Name.c_str(), c.Resolution,
          voxels.Coords.size(), connectivity, reference.size(), domain.size() - reference.size(),
          int(dig::GetFieldValue(output, "LargestGeodesicDistance", -2)),
          repair ? " (repaired)" : " (naive)");

        // A seed voxel from the middle of the list (Voxel mode).
        const Coord middle = voxels.Coords[voxels.Coords.size() / 2];
        output = RunBFS(image, [&](vtkGeodesicBFS* f) {
          f->SetConnectivity(connectivity);
          f->SetSeedMode(vtkGeodesicBFS::VOXEL);
          f->SetSeedVoxel(middle[0], middle[1], middle[2]);
        });
        ExpectMatchesReference(output, voxels, domain, ReferenceBFS(domain, { middle }, connectivity),
          what + " voxel seed");
      }
    }
  }
}

// =============================================================================================
// Invariants, components, multiple seeds
// =============================================================================================

TEST(GeodesicBFS, InvariantsHoldOnRepairedMeshes)
{
  for (const auto& known : digtest::KnownGenusMeshes())
  {
    vtkSmartPointer<vtkImageData> image = Voxelize(digtest::Rotate(known.Mesh, 4), 48);
    const ImageVoxels voxels = ReadImageVoxels(image);
    const std::set<Coord> domain = voxels.Domain(false);
    for (int connectivity : { 6, 18, 26 })
    {
      vtkSmartPointer<vtkImageData> output =
        RunBFS(image, [&](vtkGeodesicBFS* f) { f->SetConnectivity(connectivity); });
      vtkIntArray* distance = DistanceArray(output);
      ASSERT_NE(distance, nullptr);
      // The seed is the only voxel at distance 0.
      const Coord seed = voxels.Coords.front();
      std::size_t zeros = 0;
      for (std::size_t i = 0; i < voxels.Coords.size(); ++i)
      {
        zeros += distance->GetValue(voxels.Cells[i]) == 0;
      }
      EXPECT_EQ(distance->GetValue(voxels.Cells.front()), 0);
      EXPECT_EQ(zeros, 1u);
      EXPECT_EQ(SeedVoxelsOf(output), std::vector<Coord>{ seed });
      ExpectBFSInvariants(output, voxels, domain, connectivity, true,
        known.Name + " connectivity " + std::to_string(connectivity));
      if (connectivity == 26)
      {
        // A repaired closed connected surface is one 26-component: everything is reached.
        EXPECT_EQ(dig::GetFieldValue(output, "NumberOfUnreachedVoxels", -1), 0) << known.Name;
      }
    }
  }
}

/// Two unit spheres 3 apart, voxelized at 64: the first voxel in cell order lies on the one at
/// x = 0.
vtkSmartPointer<vtkImageData> TwoSpheres()
{
  auto first = digtest::MakeSphere(1500);
  auto second = Translated(first, 3.0, 0.0, 0.0);
  vtkNew<vtkAppendPolyData> append;
  append->AddInputData(first);
  append->AddInputData(second);
  append->Update();
  return Voxelize(append->GetOutput(), 64);
}

TEST(GeodesicBFS, OtherComponentIsUnreached)
{
  // With SeedEveryComponent off the seed's sphere alone is reached.
  vtkSmartPointer<vtkImageData> image = TwoSpheres();
  const ImageVoxels voxels = ReadImageVoxels(image);
  const std::set<Coord> domain = voxels.Domain(false);
  const double xi = dig::GetFieldValue(image, dig::names::ScaleFactor, 0);
  ASSERT_GT(xi, 0);
  for (int connectivity : { 18, 26 })
  {
    vtkSmartPointer<vtkImageData> output = RunBFS(image, [&](vtkGeodesicBFS* f) {
      f->SetConnectivity(connectivity);
      f->SeedEveryComponentOff();
    });
    vtkIntArray* distance = DistanceArray(output);
    ASSERT_NE(distance, nullptr);
    std::size_t onFirst = 0, onSecond = 0, reachedOnSecond = 0, reachedOnFirst = 0;
    for (std::size_t i = 0; i < voxels.Coords.size(); ++i)
    {
      const bool second = voxels.Coords[i][0] > 1.5 * xi;
      const int d = distance->GetValue(voxels.Cells[i]);
      (second ? onSecond : onFirst)++;
      (second ? reachedOnSecond : reachedOnFirst) += d >= 0;
    }
    EXPECT_LT(voxels.Coords.front()[0], 1.5 * xi);
    EXPECT_GT(onSecond, 100u);
    EXPECT_EQ(reachedOnSecond, 0u) << "the other sphere must be -1";
    if (connectivity == 26)
    {
      EXPECT_EQ(reachedOnFirst, onFirst);
      EXPECT_EQ(dig::GetFieldValue(output, "NumberOfUnreachedVoxels", -1), double(onSecond));
    }
    ExpectMatchesReference(output, voxels, domain,
      ReferenceBFS(domain, { voxels.Coords.front() }, connectivity), "two spheres");
    ExpectBFSInvariants(output, voxels, domain, connectivity, true, "two spheres");
  }
}

TEST(GeodesicBFS, SeedEveryComponentGivesTheOtherComponentItsFirstVoxel)
{
  vtkSmartPointer<vtkImageData> image = TwoSpheres();
  const ImageVoxels voxels = ReadImageVoxels(image);
  const std::set<Coord> domain = voxels.Domain(false);
  const double xi = dig::GetFieldValue(image, dig::names::ScaleFactor, 0);
  ASSERT_GT(xi, 0);
  // The first voxel in cell order on each sphere: the given seed, then the added one.
  Coord firstOnSecond{};
  bool found = false;
  for (const Coord& c : voxels.Coords)
  {
    if (!found && c[0] > 1.5 * xi)
    {
      firstOnSecond = c;
      found = true;
    }
  }
  ASSERT_TRUE(found);
  vtkSmartPointer<vtkImageData> output = RunBFS(image, [](vtkGeodesicBFS*) {});
  EXPECT_EQ(SeedVoxelsOf(output), (std::vector<Coord>{ voxels.Coords.front(), firstOnSecond }));
  EXPECT_EQ(dig::GetFieldValue(output, "NumberOfGivenSeeds", -1), 1);
  EXPECT_EQ(dig::GetFieldValue(output, "GeodesicConnectivity", -1), 26);
  EXPECT_EQ(dig::GetFieldValue(output, "NumberOfUnreachedVoxels", -1), 0);
  ExpectMatchesReference(output, voxels, domain,
    ReferenceBFS(domain, { voxels.Coords.front(), firstOnSecond }, 26), "two spheres, two seeds");
}

TEST(GeodesicBFS, SeedsInputGivesTheMinimumOfSingleSeeds)
{
  auto torus = digtest::Rotate(digtest::MakeTorus(), 21);
  vtkSmartPointer<vtkImageData> image = Voxelize(torus, 64);
  const ImageVoxels voxels = ReadImageVoxels(image);
  const std::set<Coord> domain = voxels.Domain(false);
  const double xi = dig::GetFieldValue(image, dig::names::ScaleFactor, 0);
  const vtkIdType n = torus->GetNumberOfPoints();
  std::vector<std::array<double, 3>> points;
  for (vtkIdType id : { vtkIdType(0), n / 3, (2 * n) / 3 })
  {
    std::array<double, 3> p;
    torus->GetPoint(id, p.data());
    points.push_back(p);
  }
  std::vector<vtkSmartPointer<vtkImageData>> singles;
  std::vector<Coord> seedVoxels;
  for (const auto& p : points)
  {
    singles.push_back(RunBFS(image, [&](vtkGeodesicBFS* f) {
      f->SetSeedMode(vtkGeodesicBFS::POINT);
      f->SetSeedPoint(p[0], p[1], p[2]);
    }));
    seedVoxels.push_back(NearestVoxelBruteForce(voxels, domain, p.data(), xi));
    EXPECT_EQ(SeedVoxelsOf(singles.back()), std::vector<Coord>{ seedVoxels.back() });
  }
  // The Seeds input overrides SeedMode (here Voxel with a voxel that is not in the set).
  vtkSmartPointer<vtkPolyData> cloud = PointCloud(points);
  vtkSmartPointer<vtkImageData> all = RunBFS(image, [&](vtkGeodesicBFS* f) {
    f->SetSeedMode(vtkGeodesicBFS::VOXEL);
    f->SetSeedVoxel(100000, 100000, 100000);
    f->SetSeedsData(cloud);
  });
  EXPECT_EQ(SeedVoxelsOf(all), seedVoxels);
  vtkIntArray* distance = DistanceArray(all);
  ASSERT_NE(distance, nullptr);
  for (std::size_t i = 0; i < voxels.Coords.size(); ++i)
  {
    int expected = -1;
    for (const auto& single : singles)
    {
      const int d = DistanceArray(single)->GetValue(voxels.Cells[i]);
      if (d >= 0 && (expected < 0 || d < expected))
      {
        expected = d;
      }
    }
    ASSERT_EQ(distance->GetValue(voxels.Cells[i]), expected) << "voxel " << i;
  }
  ExpectMatchesReference(all, voxels, domain, ReferenceBFS(domain, seedVoxels, 26), "three seeds");
  ExpectBFSInvariants(all, voxels, domain, 26, true, "three seeds");
}

// =============================================================================================
// Lemma 3: on a naive planar patch, d_g = d_inf of the projections on the functional plane
// =============================================================================================

TEST(GeodesicBFSLemma3, HandBuiltAxisAlignedSquaresAreChebyshev)
{
  // A 17 x 17 square of voxels in each coordinate plane, at negative and positive offsets.
  for (int normalAxis = 0; normalAxis < 3; ++normalAxis)
  {
    const int u = (normalAxis + 1) % 3, v = (normalAxis + 2) % 3;
    std::set<Coord> square;
    std::vector<dig::VoxelKey> keys;
    for (int a = -9; a <= 7; ++a)
    {
      for (int b = -3; b <= 13; ++b)
      {
        Coord c{ 0, 0, 0 };
        c[normalAxis] = -4;
        c[u] = a;
        c[v] = b;
        square.insert(c);
        keys.push_back(dig::PackVoxel(c[0], c[1], c[2]));
      }
    }
    std::sort(keys.begin(), keys.end());
    dig::VoxelIndex index;
    index.Build(keys);
    for (std::int64_t seed : { std::int64_t(0), std::int64_t(keys.size() / 2), std::int64_t(100) })
    {
      const auto s = dig::UnpackVoxel(keys[std::size_t(seed)]);
      for (int connectivity : { 6, 18, 26 })
      {
        dig::GeodesicBFS bfs;
        bfs.Connectivity = connectivity;
        dig::GeodesicBFSResult result;
        ASSERT_TRUE(bfs.Execute(index, keys.size(), { seed }, result));
        EXPECT_EQ(result.Reached, keys.size());
        for (std::size_t i = 0; i < keys.size(); ++i)
        {
          const auto c = dig::UnpackVoxel(keys[i]);
          const int du = c[u] - s[u], dv = c[v] - s[v];
          // 18 and 26 contain the in-plane diagonals: Chebyshev; 6 only the axes: Manhattan.
          const int expected = connectivity == 6 ? std::abs(du) + std::abs(dv) : Chebyshev(du, dv);
          ASSERT_EQ(result.Distances[i], expected)
            << "normal axis " << normalAxis << " connectivity " << connectivity;
        }
      }
    }
  }
}

TEST(GeodesicBFSLemma3, FlatSquareMeshThroughTheChainIsChebyshev)
{
  // The square [-10.2, 10.2]^2 at z = 0.3 with xi = 1: naive voxels (i, j, 0), |i|, |j| <= 10.
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(-10.2, -10.2, 0.3);
  points->InsertNextPoint(10.2, -10.2, 0.3);
  points->InsertNextPoint(10.2, 10.2, 0.3);
  points->InsertNextPoint(-10.2, 10.2, 0.3);
  vtkNew<vtkCellArray> triangles;
  const vtkIdType t0[3] = { 0, 1, 2 }, t1[3] = { 0, 2, 3 };
  triangles->InsertNextCell(3, t0);
  triangles->InsertNextCell(3, t1);
  vtkNew<vtkPolyData> square;
  square->SetPoints(points);
  square->SetPolys(triangles);

  vtkNew<vtkNaiveVoxelize> voxelize;
  voxelize->SetInputData(square);
  voxelize->SetSizingModeToScaleFactor();
  voxelize->SetScaleFactor(1.0);
  vtkNew<vtkGracefulRepair> repair;
  repair->SetInputConnection(voxelize->GetOutputPort());
  repair->SetSourceData(square);
  repair->Update();
  vtkImageData* image = repair->GetImageDataOutput();
  const ImageVoxels voxels = ReadImageVoxels(image);
  std::size_t naive = 0;
  for (std::size_t i = 0; i < voxels.Coords.size(); ++i)
  {
    naive += voxels.Labels[i] == dig::NaiveLabel;
    if (voxels.Labels[i] == dig::NaiveLabel)
    {
      EXPECT_EQ(voxels.Coords[i][2], 0);
    }
  }
  ASSERT_EQ(naive, 21u * 21u);
  for (bool automatic : { true, false })
  {
    const Coord seed = automatic ? Coord{ -10, -10, 0 } : Coord{ 3, -2, 0 };
    vtkSmartPointer<vtkImageData> output = RunBFS(image, [&](vtkGeodesicBFS* f) {
      if (!automatic)
      {
        f->SetSeedMode(vtkGeodesicBFS::VOXEL);
        f->SetSeedVoxel(seed[0], seed[1], seed[2]);
      }
    });
    EXPECT_EQ(SeedVoxelsOf(output), std::vector<Coord>{ seed });
    vtkIntArray* distance = DistanceArray(output);
    ASSERT_NE(distance, nullptr);
    for (std::size_t i = 0; i < voxels.Coords.size(); ++i)
    {
      const Coord& c = voxels.Coords[i];
      const int d = distance->GetValue(voxels.Cells[i]);
      if (voxels.Labels[i] == dig::NaiveLabel)
      {
        ASSERT_EQ(d, Chebyshev(c[0] - seed[0], c[1] - seed[1]))
          << "voxel (" << c[0] << ", " << c[1] << ")";
      }
      else
      {
        EXPECT_GE(d, Chebyshev(c[0] - seed[0], c[1] - seed[1]));
      }
    }
    EXPECT_EQ(dig::GetFieldValue(output, "LargestGeodesicDistance", -1),
      automatic ? 20 : 13); // from (-10, -10) to (10, 10); from (3, -2) to (-10, *)
  }
}

TEST(GeodesicBFSLemma3, TiltedPlanarPatchesMeasured)
{
  // A planar quad (two triangles) of half side 14 voxels with unit normal
  // n = (sin t cos p, sin t sin p, cos t), centred off the lattice. Distances from four seeds
  // are compared with d_inf of the projections on the functional plane F (orthogonal to the
  // largest |n| component, here z). What must hold, and is asserted: d_g >= d_inf (each 26-step
  // moves each projected coordinate by at most 1); d_g = d_inf exactly when the quad is
  // axis-aligned; and the repaired set, a superset of the naive one, never makes a naive voxel
  // farther. How much larger d_g is than d_inf is measured and printed, over the naive voxels
  // (the same voxels in both rows) and over all voxels of the set.
  const double degree = std::acos(-1.0) / 180.0;
  std::printf("\nLemma 3 on tilted planar quads (half side 14 voxels, 26-connectivity, 4 seeds; "
              "dev = d_g - d_inf of the projections on F):\n");
  std::printf("%4s %4s %-16s | %-5s %6s %6s %5s | %7s %5s %8s %7s | %5s %8s\n", "tilt", "phi",
    "normal", "set", "voxels", "Stein.", "jumps", "unreach", "max", "mean", "%exact", "max*",
    "mean*");
  std::printf("%4s %4s %-16s | %-5s %6s %6s %5s | %30s | %14s\n", "", "", "", "", "", "", "",
    "over the naive voxels", "* all voxels");
  for (double tilt : { 0.0, 15.0, 30.0, 38.0, 44.0 })
  {
    for (double phi : { 0.0, 30.0, 45.0 })
    {
      if (tilt == 0.0 && phi > 0.0)
      {
        continue;
      }
      const double n[3] = { std::sin(tilt * degree) * std::cos(phi * degree),
        std::sin(tilt * degree) * std::sin(phi * degree), std::cos(tilt * degree) };
      // In-plane orthonormal basis e1, e2.
      double e1[3] = { n[2], 0.0, -n[0] };
      const double l1 = std::sqrt(e1[0] * e1[0] + e1[2] * e1[2]);
      e1[0] /= l1;
      e1[2] /= l1;
      const double e2[3] = { n[1] * e1[2] - n[2] * e1[1], n[2] * e1[0] - n[0] * e1[2],
        n[0] * e1[1] - n[1] * e1[0] };
      const double centre[3] = { 0.31, -0.17, 0.23 };
      const double half = 14.0;
      dig::TriangleSoup soup;
      for (int corner = 0; corner < 4; ++corner)
      {
        const double a = (corner == 1 || corner == 2) ? half : -half;
        const double b = corner >= 2 ? half : -half;
        soup.Points.push_back({ { centre[0] + a * e1[0] + b * e2[0],
          centre[1] + a * e1[1] + b * e2[1], centre[2] + a * e1[2] + b * e2[2] } });
      }
      soup.Triangles = { { { 0, 1, 2 } }, { { 0, 2, 3 } } };
      const int w = 2; // functional axis: |n_z| is the largest for every tilt here
      ASSERT_GT(std::abs(n[2]), std::max(std::abs(n[0]), std::abs(n[1])));

      dig::VoxelSet sets[2];
      dig::GracefulRepairStatistics statistics;
      ASSERT_TRUE(dig::NaiveVoxelizer().Execute(soup, sets[0]));
      ASSERT_TRUE(dig::GracefulRepairer().Execute(soup, sets[1], statistics));
      ASSERT_FALSE(sets[0].Empty());
      ASSERT_EQ(sets[1].Select(true).Keys, sets[0].Keys);
      // Seeds: the naive voxels over the columns nearest four points of the quad.
      std::vector<dig::VoxelKey> seedKeys;
      {
        dig::VoxelIndex index;
        index.Build(sets[0].Keys);
        for (const auto& target : std::vector<std::array<double, 2>>{
               { 0.31, -0.17 }, { 6.4, 3.2 }, { -7.6, 5.1 }, { 2.2, -9.3 } })
        {
          const int x = int(std::floor(target[0] + 0.5)), y = int(std::floor(target[1] + 0.5));
          std::int64_t found = -1;
          for (int z = -30; z <= 30 && found < 0; ++z)
          {
            found = index.Find(x, y, z);
          }
          ASSERT_GE(found, 0);
          seedKeys.push_back(sets[0].Keys[std::size_t(found)]);
        }
      }
      // naiveDistance[seed][naive voxel] from the naive run, to compare the repaired one with.
      std::vector<std::vector<std::int32_t>> naiveDistance(seedKeys.size());
      for (int repaired = 0; repaired < 2; ++repaired)
      {
        const dig::VoxelSet& voxels = sets[repaired];
        for (std::uint8_t axis : voxels.Axes)
        {
          ASSERT_EQ(axis, w);
        }
        dig::VoxelIndex index;
        index.Build(voxels.Keys);
        std::size_t samples = 0, exact = 0, unreached = 0, allSamples = 0;
        long long sum = 0, allSum = 0;
        int worst = 0, allWorst = 0;
        for (std::size_t k = 0; k < seedKeys.size(); ++k)
        {
          const auto s = dig::UnpackVoxel(seedKeys[k]);
          const std::int64_t seed = index.Find(s[0], s[1], s[2]);
          ASSERT_GE(seed, 0);
          dig::GeodesicBFS bfs;
          dig::GeodesicBFSResult result;
          ASSERT_TRUE(bfs.Execute(index, voxels.Size(), { seed }, result));
          std::size_t naiveAt = 0;
          for (std::size_t i = 0; i < voxels.Size(); ++i)
          {
            const int d = result.Distances[i];
            const bool naive = voxels.Labels[i] == dig::NaiveLabel;
            if (naive)
            {
              if (!repaired)
              {
                naiveDistance[k].push_back(d);
              }
              else
              {
                // A superset domain can only shorten paths.
                const int before = naiveDistance[k][naiveAt];
                ASSERT_TRUE(before < 0 || (d >= 0 && d <= before))
                  << "tilt " << tilt << " phi " << phi << ": " << d << " > " << before;
              }
              ++naiveAt;
            }
            if (d < 0)
            {
              unreached += naive;
              continue;
            }
            const auto c = dig::UnpackVoxel(voxels.Keys[i]);
            const int deviation = d - Chebyshev(c[0] - s[0], c[1] - s[1]);
            ASSERT_GE(deviation, 0) << "tilt " << tilt << " phi " << phi;
            allWorst = std::max(allWorst, deviation);
            allSum += deviation;
            ++allSamples;
            if (naive)
            {
              worst = std::max(worst, deviation);
              sum += deviation;
              exact += deviation == 0;
              ++samples;
            }
          }
          if (tilt == 0.0)
          {
            // Lemma 3 holds exactly on the axis-aligned square.
            EXPECT_EQ(allWorst, 0);
            EXPECT_EQ(result.Reached, voxels.Size());
          }
        }
        char normal[32];
        std::snprintf(normal, sizeof(normal), "(%.2f,%.2f,%.2f)", n[0], n[1], n[2]);
        char jumps[16] = "-";
        if (repaired)
        {
          std::snprintf(jumps, sizeof(jumps), "%zu", statistics.Jumps);
        }
        std::printf("%4.0f %4.0f %-16s | %-5s %6zu %6zu %5s | %7zu %5d %8.4f %6.1f%% | %5d %8.4f\n",
          tilt, phi, normal, repaired ? "rep" : "naive", voxels.Size(),
          voxels.CountLabel(dig::SteinerLabel), jumps, unreached, worst,
          samples ? double(sum) / double(samples) : 0.0,
          samples ? 100.0 * double(exact) / double(samples) : 0.0, allWorst,
          allSamples ? double(allSum) / double(allSamples) : 0.0);
      }
    }
  }
}

// =============================================================================================
// Filter behaviour
// =============================================================================================

namespace
{
struct TorusFixture
{
  vtkSmartPointer<vtkPolyData> Mesh = digtest::Rotate(digtest::MakeTorus(), 5);
  vtkSmartPointer<vtkImageData> Image = Voxelize(Mesh, 64);
  ImageVoxels Voxels = ReadImageVoxels(Image);
  std::set<Coord> Domain = Voxels.Domain(false);
  double Xi = dig::GetFieldValue(Image, dig::names::ScaleFactor, 0);
};

const TorusFixture& Torus()
{
  static const TorusFixture fixture;
  return fixture;
}
} // namespace

TEST(GeodesicBFSFilter, AutomaticSeedIsTheFirstVoxelInCellOrder)
{
  const TorusFixture& t = Torus();
  vtkSmartPointer<vtkImageData> output = RunBFS(t.Image);
  vtkIntArray* distance = DistanceArray(output);
  ASSERT_NE(distance, nullptr);
  // The first non-empty cell of the image.
  auto* labels = vtkUnsignedCharArray::SafeDownCast(t.Image->GetCellData()->GetArray("VoxelLabel"));
  vtkIdType first = 0;
  while (labels->GetValue(first) == 0)
  {
    ++first;
  }
  EXPECT_EQ(distance->GetValue(first), 0);
  EXPECT_EQ(first, t.Voxels.Cells.front());
  EXPECT_EQ(SeedVoxelsOf(output), std::vector<Coord>{ t.Voxels.Coords.front() });
  // The cell's centre is the seed voxel's lattice point over xi.
  double bounds[6];
  t.Image->GetCellBounds(first, bounds);
  for (int a = 0; a < 3; ++a)
  {
    EXPECT_NEAR((bounds[2 * a] + bounds[2 * a + 1]) / 2 * t.Xi, t.Voxels.Coords.front()[a], 1e-9);
  }
  // The input arrays pass through; empty cells are -1.
  EXPECT_NE(output->GetCellData()->GetArray("VoxelLabel"), nullptr);
  EXPECT_NE(output->GetCellData()->GetArray("TriangleId"), nullptr);
  EXPECT_EQ(dig::GetFieldValue(output, dig::names::ScaleFactor, 0), t.Xi);
  for (vtkIdType cell = 0; cell < output->GetNumberOfCells(); ++cell)
  {
    if (labels->GetValue(cell) == 0)
    {
      ASSERT_EQ(distance->GetValue(cell), -1);
    }
  }
  ExpectMatchesReference(output, t.Voxels, t.Domain,
    ReferenceBFS(t.Domain, { t.Voxels.Coords.front() }, 26), "automatic");
}

TEST(GeodesicBFSFilter, SeedPointOnTheSurface)
{
  const TorusFixture& t = Torus();
  for (vtkIdType id : { vtkIdType(7), vtkIdType(901), t.Mesh->GetNumberOfPoints() - 1 })
  {
    double p[3];
    t.Mesh->GetPoint(id, p);
    double offset = 0;
    const Coord expected = NearestVoxelBruteForce(t.Voxels, t.Domain, p, t.Xi, &offset);
    EXPECT_LE(offset, 1.0) << "a mesh vertex is within a voxel of the voxel set";
    vtkNew<digtest::MessageCapture> capture;
    vtkSmartPointer<vtkImageData> output = RunBFS(t.Image,
      [&](vtkGeodesicBFS* f) {
        f->SetSeedMode(vtkGeodesicBFS::POINT);
        f->SetSeedPoint(p);
      },
      capture);
    EXPECT_TRUE(capture->Errors.empty()) << capture->Errors;
    EXPECT_EQ(SeedVoxelsOf(output), std::vector<Coord>{ expected });
    const vtkIdType cell = t.Voxels.CellOf.at(expected);
    EXPECT_EQ(DistanceArray(output)->GetValue(cell), 0);
    ExpectMatchesReference(
      output, t.Voxels, t.Domain, ReferenceBFS(t.Domain, { expected }, 26), "seed point");
  }
}

TEST(GeodesicBFSFilter, SeedPointFarFromTheSurfaceIsAnError)
{
  const TorusFixture& t = Torus();
  // The torus' centre is a hole (0.6 world units, about 14 voxels, from the surface), and a
  // point far outside.
  for (const auto& p : std::vector<std::array<double, 3>>{ { 0, 0, 0 }, { 50, -20, 7 } })
  {
    vtkNew<digtest::MessageCapture> capture;
    vtkSmartPointer<vtkImageData> output = RunBFS(t.Image,
      [&](vtkGeodesicBFS* f) {
        f->SetSeedMode(vtkGeodesicBFS::POINT);
        f->SetSeedPoint(p[0], p[1], p[2]);
      },
      capture);
    EXPECT_NE(capture->Errors.find("SeedTolerance"), std::string::npos) << capture->Errors;
    EXPECT_NE(capture->Errors.find("place it on the surface"), std::string::npos) << capture->Errors;
    EXPECT_EQ(output->GetNumberOfCells(), 0);
    EXPECT_EQ(DistanceArray(output), nullptr);
  }
  // The same through the Seeds input: one bad point spoils the run.
  vtkNew<digtest::MessageCapture> capture;
  double good[3];
  t.Mesh->GetPoint(0, good);
  vtkSmartPointer<vtkPolyData> cloud = PointCloud({ { good[0], good[1], good[2] }, { 50, 50, 50 } });
  vtkSmartPointer<vtkImageData> output =
    RunBFS(t.Image, [&](vtkGeodesicBFS* f) { f->SetSeedsData(cloud); }, capture);
  EXPECT_NE(capture->Errors.find("SeedTolerance"), std::string::npos) << capture->Errors;
  EXPECT_EQ(output->GetNumberOfCells(), 0);
  // A larger tolerance accepts a point a few voxels off the surface.
  double near[3];
  t.Mesh->GetPoint(0, near);
  double off = 0;
  const Coord at = NearestVoxelBruteForce(t.Voxels, t.Domain, near, t.Xi);
  const double shifted[3] = { (at[0] + 2.6) / t.Xi, (at[1] + 2.6) / t.Xi, at[2] / t.Xi };
  NearestVoxelBruteForce(t.Voxels, t.Domain, shifted, t.Xi, &off);
  for (double tolerance : { off - 0.01, off + 0.01 })
  {
    capture->Clear();
    output = RunBFS(t.Image,
      [&](vtkGeodesicBFS* f) {
        f->SetSeedMode(vtkGeodesicBFS::POINT);
        f->SetSeedPoint(shifted[0], shifted[1], shifted[2]);
        f->SetSeedTolerance(tolerance);
      },
      capture);
    if (tolerance < off)
    {
      EXPECT_NE(capture->Errors.find("SeedTolerance"), std::string::npos) << tolerance;
      EXPECT_EQ(output->GetNumberOfCells(), 0);
    }
    else
    {
      EXPECT_TRUE(capture->Errors.empty()) << capture->Errors;
      EXPECT_EQ(SeedVoxelsOf(output),
        std::vector<Coord>{ NearestVoxelBruteForce(t.Voxels, t.Domain, shifted, t.Xi) });
    }
  }
  // The largest tolerance the filter accepts takes any point to its nearest voxel, promptly.
  const double far[3] = { 50, -20, 7 };
  capture->Clear();
  output = RunBFS(t.Image,
    [&](vtkGeodesicBFS* f) {
      f->SetSeedMode(vtkGeodesicBFS::POINT);
      f->SetSeedPoint(far[0], far[1], far[2]);
      f->SetSeedTolerance(1.0e6);
    },
    capture);
  EXPECT_TRUE(capture->Errors.empty()) << capture->Errors;
  EXPECT_EQ(SeedVoxelsOf(output),
    std::vector<Coord>{ NearestVoxelBruteForce(t.Voxels, t.Domain, far, t.Xi) });
}

TEST(GeodesicBFSFilter, SeedVoxelOutsideTheDomainIsAnError)
{
  const TorusFixture& t = Torus();
  // An empty cell inside the image, and a voxel outside the image.
  Coord empty = t.Voxels.Coords.front();
  empty[0] -= 1;
  ASSERT_FALSE(t.Domain.count(empty));
  for (const Coord& c : { empty, Coord{ -5000, 2, 3 } })
  {
    vtkNew<digtest::MessageCapture> capture;
    vtkSmartPointer<vtkImageData> output = RunBFS(t.Image,
      [&](vtkGeodesicBFS* f) {
        f->SetSeedMode(vtkGeodesicBFS::VOXEL);
        f->SetSeedVoxel(c[0], c[1], c[2]);
      },
      capture);
    EXPECT_NE(capture->Errors.find("is not a domain voxel"), std::string::npos) << capture->Errors;
    EXPECT_EQ(output->GetNumberOfCells(), 0);
  }
}

TEST(GeodesicBFSFilter, BadConnectivityIsAnError)
{
  const TorusFixture& t = Torus();
  for (int connectivity : { 7, 0, -26 })
  {
    vtkNew<digtest::MessageCapture> capture;
    vtkSmartPointer<vtkImageData> output = RunBFS(
      t.Image, [&](vtkGeodesicBFS* f) { f->SetConnectivity(connectivity); }, capture);
    EXPECT_NE(capture->Errors.find("Connectivity must be 6, 18 or 26"), std::string::npos)
      << capture->Errors;
    EXPECT_EQ(output->GetNumberOfCells(), 0);
  }
}

TEST(GeodesicBFSFilter, InputWithoutScaleFactorIsAnError)
{
  vtkNew<vtkImageData> plain;
  plain->SetDimensions(5, 5, 5);
  vtkNew<vtkUnsignedCharArray> labels;
  labels->SetName("VoxelLabel");
  labels->SetNumberOfValues(plain->GetNumberOfCells());
  labels->Fill(1);
  plain->GetCellData()->AddArray(labels);
  vtkNew<digtest::MessageCapture> capture;
  vtkSmartPointer<vtkImageData> output = RunBFS(plain, {}, capture);
  EXPECT_NE(capture->Errors.find("ScaleFactor"), std::string::npos) << capture->Errors;
  EXPECT_EQ(output->GetNumberOfCells(), 0);
  // An image with no voxels at all.
  capture->Clear();
  vtkNew<vtkImageData> blank;
  blank->SetDimensions(3, 3, 3);
  dig::SetFieldValue(blank, dig::names::ScaleFactor, 2.0);
  vtkNew<vtkUnsignedCharArray> zeros;
  zeros->SetName("VoxelLabel");
  zeros->SetNumberOfValues(blank->GetNumberOfCells());
  zeros->Fill(0);
  blank->GetCellData()->AddArray(zeros);
  output = RunBFS(blank, {}, capture);
  EXPECT_NE(capture->Errors.find("no voxels in the domain"), std::string::npos) << capture->Errors;
  EXPECT_EQ(output->GetNumberOfCells(), 0);
}

TEST(GeodesicBFSFilter, MaximumDistanceCutsOffAndKeepsTheRest)
{
  const TorusFixture& t = Torus();
  for (int connectivity : { 6, 26 })
  {
    vtkSmartPointer<vtkImageData> uncut =
      RunBFS(t.Image, [&](vtkGeodesicBFS* f) { f->SetConnectivity(connectivity); });
    const int maximum = int(dig::GetFieldValue(uncut, "LargestGeodesicDistance", -1));
    ASSERT_GT(maximum, 10);
    for (int cut : { 0, 1, maximum / 3, maximum - 1, maximum, maximum + 5 })
    {
      SCOPED_TRACE("connectivity " + std::to_string(connectivity) + " cut-off " + std::to_string(cut));
      vtkSmartPointer<vtkImageData> output = RunBFS(t.Image, [&](vtkGeodesicBFS* f) {
        f->SetConnectivity(connectivity);
        f->SetMaximumDistance(cut);
      });
      vtkIntArray* a = DistanceArray(uncut);
      vtkIntArray* b = DistanceArray(output);
      ASSERT_NE(b, nullptr);
      std::size_t reached = 0;
      int largest = -1;
      for (vtkIdType cell = 0; cell < a->GetNumberOfTuples(); ++cell)
      {
        const int full = a->GetValue(cell);
        const int got = b->GetValue(cell);
        ASSERT_EQ(got, full <= cut ? full : -1) << "cell " << cell;
        reached += got >= 0;
        largest = std::max(largest, got);
      }
      EXPECT_EQ(largest, std::min(cut, maximum));
      EXPECT_EQ(dig::GetFieldValue(output, "LargestGeodesicDistance", -2), largest);
      EXPECT_EQ(dig::GetFieldValue(output, "NumberOfReachedVoxels", -2), double(reached));
      EXPECT_EQ(dig::GetFieldValue(output, "NumberOfUnreachedVoxels", -2),
        double(t.Domain.size() - reached));
      ExpectBFSInvariants(output, t.Voxels, t.Domain, connectivity, false, "cut-off");
    }
  }
}

TEST(GeodesicBFSFilter, NaiveOnlyDomainIgnoresSteinerVoxels)
{
  const TorusFixture& t = Torus();
  const std::set<Coord> naive = t.Voxels.Domain(true);
  ASSERT_LT(naive.size(), t.Domain.size()) << "the repaired torus has Steiner voxels";
  // First naive voxel in cell order: the automatic seed of the naive domain.
  Coord firstNaive{};
  Coord aSteiner{};
  bool haveSteiner = false;
  for (std::size_t i = 0; i < t.Voxels.Coords.size(); ++i)
  {
    if (t.Voxels.Labels[i] == dig::SteinerLabel && !haveSteiner)
    {
      aSteiner = t.Voxels.Coords[i];
      haveSteiner = true;
    }
  }
  firstNaive = *std::find_if(t.Voxels.Coords.begin(), t.Voxels.Coords.end(),
    [&](const Coord& c) { return naive.count(c) > 0; });
  for (int connectivity : { 18, 26 })
  {
    vtkSmartPointer<vtkImageData> output = RunBFS(t.Image, [&](vtkGeodesicBFS* f) {
      f->SetDomain(vtkVoxelTopology::NAIVE_ONLY);
      f->SetConnectivity(connectivity);
    });
    vtkIntArray* distance = DistanceArray(output);
    ASSERT_NE(distance, nullptr);
    for (std::size_t i = 0; i < t.Voxels.Coords.size(); ++i)
    {
      if (t.Voxels.Labels[i] == dig::SteinerLabel)
      {
        ASSERT_EQ(distance->GetValue(t.Voxels.Cells[i]), -1);
      }
    }
    EXPECT_EQ(SeedVoxelsOf(output), std::vector<Coord>{ firstNaive });
    ExpectMatchesReference(output, t.Voxels, naive,
      ReferenceBFS(naive, { firstNaive }, connectivity), "naive only");
    ExpectBFSInvariants(output, t.Voxels, naive, connectivity, true, "naive only");
  }
  // A Steiner voxel is not a seed of the naive domain, but is one of the full domain.
  ASSERT_TRUE(haveSteiner);
  vtkNew<digtest::MessageCapture> capture;
  vtkSmartPointer<vtkImageData> output = RunBFS(t.Image,
    [&](vtkGeodesicBFS* f) {
      f->SetDomain(vtkVoxelTopology::NAIVE_ONLY);
      f->SetSeedMode(vtkGeodesicBFS::VOXEL);
      f->SetSeedVoxel(aSteiner[0], aSteiner[1], aSteiner[2]);
    },
    capture);
  EXPECT_NE(capture->Errors.find("is not a domain voxel"), std::string::npos) << capture->Errors;
  capture->Clear();
  output = RunBFS(t.Image,
    [&](vtkGeodesicBFS* f) {
      f->SetSeedMode(vtkGeodesicBFS::VOXEL);
      f->SetSeedVoxel(aSteiner[0], aSteiner[1], aSteiner[2]);
    },
    capture);
  EXPECT_TRUE(capture->Errors.empty()) << capture->Errors;
  EXPECT_EQ(DistanceArray(output)->GetValue(t.Voxels.CellOf.at(aSteiner)), 0);
}

TEST(GeodesicBFSFilter, EmptySeedsInputFallsBackToSeedMode)
{
  const TorusFixture& t = Torus();
  vtkNew<vtkPolyData> none;
  vtkSmartPointer<vtkImageData> output =
    RunBFS(t.Image, [&](vtkGeodesicBFS* f) { f->SetSeedsData(none); });
  EXPECT_EQ(SeedVoxelsOf(output), std::vector<Coord>{ t.Voxels.Coords.front() });
}
