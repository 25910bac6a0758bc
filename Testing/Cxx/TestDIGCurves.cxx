// SPDX-License-Identifier: BSD-3-Clause
// The DIGs as the paper defines them (Lemmas 1 and 2, Theorem 2): subsets of the level sets B,
// simple 26-paths without chords, whose piecewise projections on the functional planes are
// 0-minimal; checked here with a Lemma 1 test of the test's own on the DIGExtract output.
#include "digMeshInput.h"
#include "digNames.h"
#include "digPipelineHelpers.h"
#include "digTestChain.h"
#include "digTestMeshes.h"
#include "digVoxelDataIO.h"
#include "digVoxelSet.h"
#include "vtkDIGExtract.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <set>

namespace
{
using Voxel = std::array<int, 3>;

/// What the image says of every voxel: its distance, label and functional axis.
struct VoxelFacts
{
  std::map<Voxel, int> Distance, Label, Axis;
  double ScaleFactor = 0;
};

VoxelFacts ReadFacts(vtkDataSet* image)
{
  VoxelFacts facts;
  const digtest::ImageVoxelSet read = digtest::ReadVoxels(image);
  facts.ScaleFactor = read.ScaleFactor;
  std::vector<std::int32_t> distances;
  EXPECT_TRUE(
    dig::GatherVoxelValues(image, dig::names::GeodesicDistance, read.Set.Keys, distances));
  for (std::size_t i = 0; i < read.Set.Size(); ++i)
  {
    const auto c = dig::UnpackVoxel(read.Set.Keys[i]);
    const Voxel v{ { c[0], c[1], c[2] } };
    facts.Distance[v] = distances[i];
    facts.Label[v] = read.Set.Labels[i];
    facts.Axis[v] = read.Set.Axes[i] % 3;
  }
  return facts;
}

bool Adjacent(const Voxel& a, const Voxel& b)
{
  return a != b &&
    std::max({ std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2]) }) <= 1;
}

struct Walk
{
  int DIG = -1;
  bool Closed = false;
  std::vector<Voxel> Voxels;
};

/// The walks (polylines) of DIGExtract's port 0, closed ones without the repeated point.
std::vector<Walk> WalksOf(vtkPolyData* digs, double xi)
{
  std::vector<Walk> walks;
  vtkDataArray* component = digs->GetCellData()->GetArray("ComponentId");
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < digs->GetNumberOfCells(); ++c)
  {
    if (digs->GetCellType(c) == VTK_VERTEX)
    {
      continue;
    }
    digs->GetCellPoints(c, ids);
    Walk walk;
    walk.DIG = int(component->GetTuple1(c));
    walk.Closed =
      ids->GetNumberOfIds() > 2 && ids->GetId(0) == ids->GetId(ids->GetNumberOfIds() - 1);
    for (vtkIdType i = 0; i < ids->GetNumberOfIds() - (walk.Closed ? 1 : 0); ++i)
    {
      double x[3];
      digs->GetPoint(ids->GetId(i), x);
      walk.Voxels.push_back({ { int(std::lround(x[0] * xi)), int(std::lround(x[1] * xi)),
        int(std::lround(x[2] * xi)) } });
    }
    walks.push_back(walk);
  }
  return walks;
}

/// Lemma 1 on the piecewise projection: the walk is cut into runs on one functional plane;
/// voxel i is simple when its run's nearest voxels before and after it with another pixel
/// (a tandem is one pixel) project 0-adjacent on that plane.
bool Simple(const Walk& walk, std::size_t i, const VoxelFacts& facts)
{
  const std::size_t n = walk.Voxels.size();
  const int axis = facts.Axis.at(walk.Voxels[i]);
  auto pixel = [axis](const Voxel& v) {
    return std::array<int, 2>{ { v[(axis + 1) % 3], v[(axis + 2) % 3] } };
  };
  const auto own = pixel(walk.Voxels[i]);
  auto next = [&](int direction, std::array<int, 2>& found) {
    for (std::size_t step = 1; step < n; ++step)
    {
      const long long j = (long long)i + direction * (long long)step;
      if (!walk.Closed && (j < 0 || j >= (long long)n))
      {
        return false;
      }
      const Voxel& v = walk.Voxels[std::size_t((j % (long long)n + (long long)n) % (long long)n)];
      if (facts.Axis.at(v) != axis)
      {
        return false;
      }
      found = pixel(v);
      if (found != own)
      {
        return true;
      }
    }
    return false;
  };
  std::array<int, 2> before{}, after{};
  return n >= 3 && next(-1, before) && next(+1, after) &&
    std::max(std::abs(before[0] - after[0]), std::abs(before[1] - after[1])) <= 1;
}

/// Checks that hold for every DIG walk; returns its simple voxels.
std::vector<Voxel> CheckWalk(
  const Walk& walk, int distance, const VoxelFacts& facts, const std::string& where)
{
  const std::size_t n = walk.Voxels.size();
  std::vector<Voxel> simple;
  std::set<Voxel> distinct(walk.Voxels.begin(), walk.Voxels.end());
  EXPECT_EQ(distinct.size(), n) << where << ": a voxel twice";
  for (std::size_t i = 0; i < n; ++i)
  {
    const Voxel& v = walk.Voxels[i];
    // Pi is a subset of B: every voxel is a voxel of the set at the DIG's distance.
    EXPECT_EQ(facts.Distance.count(v), 1u) << where;
    EXPECT_EQ(facts.Distance.count(v) ? facts.Distance.at(v) : -1, distance) << where;
    // A simple 26-path: consecutive voxels adjacent, no chord.
    if (walk.Closed || i + 1 < n)
    {
      EXPECT_TRUE(Adjacent(v, walk.Voxels[(i + 1) % n])) << where << " step " << i;
    }
    for (std::size_t j = i + 2; j < n; ++j)
    {
      const bool consecutive = walk.Closed && i == 0 && j == n - 1;
      EXPECT_FALSE(!consecutive && Adjacent(v, walk.Voxels[j]))
        << where << ": chord between walk voxels " << i << " and " << j << " of " << n;
    }
    if (Simple(walk, i, facts))
    {
      simple.push_back(v);
    }
  }
  return simple;
}

/// The brute-force oracle for a simple voxel left at position i of a closed walk: is there any
/// other way through B (the voxels at the walk's distance) within `radius` of it, between the
/// walk voxels `reach` steps before and after it, that leaves the whole walk a simple chordless
/// closed 26-path with no simple voxel near the change? False means the simple voxel is forced
/// there: no subset of B that goes the same way around is 0-minimal at that place.
bool CanBeAvoided(const Walk& walk, std::size_t i, int distance, const VoxelFacts& facts,
  int reach = 4, int radius = 5)
{
  const std::size_t n = walk.Voxels.size();
  if (!walk.Closed || n < std::size_t(2 * reach + 6))
  {
    return false;
  }
  auto at = [&](long long j) {
    return walk.Voxels[std::size_t((j % (long long)n + (long long)n) % (long long)n)];
  };
  const Voxel centre = walk.Voxels[i];
  const Voxel from = at((long long)i - reach - 1), to = at((long long)i + reach + 1);
  std::vector<Voxel> kept; // the walk outside the window, from `to` round to `from`
  for (long long j = (long long)i + reach + 1; j <= (long long)i + (long long)n - reach - 1; ++j)
  {
    kept.push_back(at(j));
  }
  std::set<Voxel> keptSet(kept.begin(), kept.end());
  std::vector<Voxel> window;
  for (const auto& entry : facts.Distance)
  {
    const Voxel& v = entry.first;
    if (entry.second == distance && !keptSet.count(v) &&
      std::max({ std::abs(v[0] - centre[0]), std::abs(v[1] - centre[1]),
        std::abs(v[2] - centre[2]) }) <= radius)
    {
      window.push_back(v);
    }
  }
  long long budget = 3000000;
  std::vector<Voxel> path;
  std::function<bool(const Voxel&)> extend = [&](const Voxel& last) -> bool {
    if (--budget < 0 || path.size() > std::size_t(2 * reach + 4))
    {
      return false;
    }
    if (Adjacent(last, to) && !path.empty())
    {
      // Close: the walk from `to` round to `from`, then the new path.
      Walk trial;
      trial.Closed = true;
      trial.Voxels = kept;
      trial.Voxels.insert(trial.Voxels.end(), path.begin(), path.end());
      const std::size_t m = trial.Voxels.size();
      bool ok = true;
      // Chordless around the new voxels; no simple voxel from `reach` + 2 before to after.
      for (std::size_t a = kept.size(); a < m && ok; ++a)
      {
        for (std::size_t b = 0; b < m && ok; ++b)
        {
          const bool consecutive = (a + 1) % m == b || (b + 1) % m == a;
          ok = a == b || consecutive || !Adjacent(trial.Voxels[a], trial.Voxels[b]);
        }
      }
      for (long long k = (long long)kept.size() - 3; k < (long long)m + 3 && ok; ++k)
      {
        ok = !Simple(trial, std::size_t((k % (long long)m + (long long)m) % (long long)m), facts);
      }
      if (ok)
      {
        return true;
      }
    }
    for (const Voxel& v : window)
    {
      if (!Adjacent(v, last) || std::find(path.begin(), path.end(), v) != path.end())
      {
        continue;
      }
      bool chord = false;
      for (std::size_t k = 0; k + 1 < path.size() && !chord; ++k)
      {
        chord = Adjacent(v, path[k]);
      }
      chord = chord || (!path.empty() && Adjacent(v, from));
      if (chord)
      {
        continue;
      }
      path.push_back(v);
      if (extend(v))
      {
        return true;
      }
      path.pop_back();
    }
    return false;
  };
  const bool found = extend(from);
  EXPECT_GE(budget, 0) << "the oracle's search was cut short";
  return found;
}

/// Unit vectors u, v spanning the plane through the origin with normal `normal`.
void PlaneFrame(const std::array<double, 3>& normal, double u[3], double v[3])
{
  const double length =
    std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
  const double n[3] = { normal[0] / length, normal[1] / length, normal[2] / length };
  // The x axis (the y axis when n is near x) without its normal part.
  const double e[3] = { std::abs(n[0]) > 0.9 ? 0.0 : 1.0, std::abs(n[0]) > 0.9 ? 1.0 : 0.0, 0.0 };
  const double en = e[0] * n[0] + e[1] * n[1] + e[2] * n[2];
  for (int a = 0; a < 3; ++a)
  {
    u[a] = e[a] - en * n[a];
  }
  const double ul = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  for (int a = 0; a < 3; ++a)
  {
    u[a] /= ul;
  }
  v[0] = n[1] * u[2] - n[2] * u[1];
  v[1] = n[2] * u[0] - n[0] * u[2];
  v[2] = n[0] * u[1] - n[1] * u[0];
}

/// The square [-h, h]^2 of the plane through the origin with normal n, as two triangles that
/// share its diagonal through the origin.
vtkSmartPointer<vtkPolyData> PlaneSquare(const std::array<double, 3>& normal, double h)
{
  double u[3], v[3];
  PlaneFrame(normal, u, v);
  std::vector<std::array<double, 3>> corners;
  for (int s : { -1, 1 })
  {
    for (int t : { -1, 1 })
    {
      corners.push_back(
        { { h * (s * u[0] + t * v[0]), h * (s * u[1] + t * v[1]), h * (s * u[2] + t * v[2]) } });
    }
  }
  return digtest::MakeTriangleMesh(corners, { { { 0, 1, 3 } }, { { 0, 3, 2 } } });
}

/// A triangle of the plane through the origin with normal n: circumradius r, centred at the
/// origin.
vtkSmartPointer<vtkPolyData> PlaneTriangle(const std::array<double, 3>& normal, double r)
{
  double u[3], v[3];
  PlaneFrame(normal, u, v);
  std::vector<std::array<double, 3>> corners;
  const double pi = std::acos(-1.0);
  for (int k = 0; k < 3; ++k)
  {
    const double a = 2 * pi * k / 3 + 0.1;
    corners.push_back({ { r * (std::cos(a) * u[0] + std::sin(a) * v[0]),
      r * (std::cos(a) * u[1] + std::sin(a) * v[1]),
      r * (std::cos(a) * u[2] + std::sin(a) * v[2]) } });
  }
  return digtest::MakeTriangleMesh(corners, { { { 0, 1, 2 } } });
}

/// Per DIG: its distance, closedness and number of walks, from the vertices' and lines' arrays.
struct DIGFacts
{
  int Distance = -1;
  int Level = -1;
  bool Closed = false;
  long long SimplePixels = -1, Replacements = -1, Voxels = -1;
};

std::map<int, DIGFacts> DIGsOf(vtkPolyData* digs)
{
  std::map<int, DIGFacts> result;
  vtkCellData* cd = digs->GetCellData();
  vtkPointData* pd = digs->GetPointData();
  for (vtkIdType c = 0; c < digs->GetNumberOfCells(); ++c)
  {
    DIGFacts& f = result[int(cd->GetArray("ComponentId")->GetTuple1(c))];
    f.Level = int(cd->GetArray("Level")->GetTuple1(c));
    f.Closed = cd->GetArray("IsClosed")->GetTuple1(c) != 0;
    f.SimplePixels = (long long)cd->GetArray("SimplePixels")->GetTuple1(c);
    f.Replacements = (long long)cd->GetArray("SteinerReplacements")->GetTuple1(c);
    f.Voxels = (long long)cd->GetArray("NumberOfVoxels")->GetTuple1(c);
  }
  for (vtkIdType p = 0; p < digs->GetNumberOfPoints(); ++p)
  {
    result[int(pd->GetArray("ComponentId")->GetTuple1(p))].Distance =
      int(pd->GetArray("Distance")->GetTuple1(p));
  }
  return result;
}
} // namespace

TEST(DIGCurves, TiltedPlanesAreZeroMinimalWithLemma2Replacements)
{
  std::printf("%-12s %5s | %6s %8s %7s %13s\n", "normal", "level", "voxels", "closed", "simple",
    "replacements");
  long long jumpReplacements = 0, otherReplacements = 0;
  for (const auto& normal : std::vector<std::array<double, 3>>{
         { { 1, 1, 1 } }, { { 1, 2, 3 } }, { { 2, 3, 7 } }, { { 2, 2, 3 } }, { { 1, 3, 3 } } })
  {
    const auto voxels = digtest::Repaired(PlaneTriangle(normal, 150), 0, 1.0);
    const auto seed = digtest::NearestVoxel(voxels, { { 0, 0, 0 } }); // the triangle's centre
    const digtest::ChainRun run = digtest::Extract(voxels, seed, 1, { 2, 3, 4, 5, 10, 15, 20 });
    const VoxelFacts facts = ReadFacts(run.Distances);
    const auto digs = DIGsOf(run.DIGs);
    char name[32];
    std::snprintf(name, sizeof(name), "(%g,%g,%g)", normal[0], normal[1], normal[2]);
    long long replacements = 0;
    EXPECT_EQ(digs.size(), 7u) << name << ": one DIG per level";
    for (const Walk& walk : WalksOf(run.DIGs, facts.ScaleFactor))
    {
      const DIGFacts& dig = digs.at(walk.DIG);
      const std::string where = std::string(name) + " level " + std::to_string(dig.Distance);
      EXPECT_TRUE(walk.Closed && dig.Closed) << where;
      const auto simple = CheckWalk(walk, dig.Distance, facts, where);
      EXPECT_EQ((long long)simple.size(), dig.SimplePixels) << where;
      EXPECT_EQ(simple.size(), 0u) << where << ": not 0-minimal";
      replacements += dig.Replacements;
      std::printf("%-12s %5d | %6lld %8d %7zu %13lld\n", name, dig.Distance, dig.Voxels,
        int(walk.Closed), simple.size(), dig.Replacements);
    }
    // Each Steiner voxel Lemma 2 put in is a Steiner voxel at the DIG's distance (in B).
    vtkPointData* pd = run.DIGs->GetPointData();
    long long marked = 0;
    for (vtkIdType p = 0; p < run.DIGs->GetNumberOfPoints(); ++p)
    {
      if (pd->GetArray("IsSteinerReplacement")->GetTuple1(p) != 0)
      {
        ++marked;
        EXPECT_EQ(pd->GetArray("VoxelLabel")->GetTuple1(p), 2) << name;
        double x[3];
        run.DIGs->GetPoint(p, x);
        const Voxel v{ { int(std::lround(x[0] * facts.ScaleFactor)),
          int(std::lround(x[1] * facts.ScaleFactor)),
          int(std::lround(x[2] * facts.ScaleFactor)) } };
        EXPECT_EQ(facts.Distance.at(v), int(pd->GetArray("Distance")->GetTuple1(p))) << name;
      }
    }
    EXPECT_EQ(marked, replacements) << name;
    // Planes with jumps (sorted normal a <= b <= c with a + b > c) have Steiner voxels; where
    // the naive path the construction starts from crosses a jump, Lemma 2 repairs it.
    std::array<double, 3> sorted = normal;
    std::sort(sorted.begin(), sorted.end());
    (sorted[0] + sorted[1] > sorted[2] ? jumpReplacements : otherReplacements) += replacements;
  }
  EXPECT_GT(jumpReplacements, 0) << "no Lemma 2 replacement on the planes with jumps";
  EXPECT_EQ(otherReplacements, 0) << "a Lemma 2 replacement on a plane without jumps";
}

TEST(DIGCurves, IcosahedronFigure4DIGsAreSimpleClosedAndZeroMinimal)
{
  const auto voxels = digtest::Repaired(digtest::MakeIcosahedron(), 128);
  const auto seed = digtest::SpreadSeeds(voxels).front();
  for (int tau : { 5, 10, 15 })
  {
    const digtest::ChainRun run = digtest::Extract(voxels, seed, tau);
    const VoxelFacts facts = ReadFacts(run.Distances);
    const int maximum = int(dig::GetFieldValue(run.Distances, "LargestGeodesicDistance", -1));
    const auto digs = DIGsOf(run.DIGs);
    std::map<int, int> walksOfDIG;
    std::size_t voxelCount = 0, forced = 0;
    for (const Walk& walk : WalksOf(run.DIGs, facts.ScaleFactor))
    {
      const DIGFacts& dig = digs.at(walk.DIG);
      ++walksOfDIG[walk.DIG];
      voxelCount += walk.Voxels.size();
      const std::string where =
        "tau " + std::to_string(tau) + " level " + std::to_string(dig.Distance);
      const auto simple = CheckWalk(walk, dig.Distance, facts, where);
      if (dig.Distance + tau > maximum)
      {
        continue; // the far side: caps, not circles
      }
      EXPECT_TRUE(walk.Closed) << where << ": not a closed curve";
      // Each voxel has exactly two DIG neighbors, its walk neighbors (CheckWalk: no chord).
      for (const Voxel& v : simple)
      {
        const auto it = std::find(walk.Voxels.begin(), walk.Voxels.end(), v);
        const std::size_t i = std::size_t(it - walk.Voxels.begin());
        const bool avoidable = CanBeAvoided(walk, i, dig.Distance, facts);
        EXPECT_FALSE(avoidable) << where << ": simple voxel (" << v[0] << "," << v[1] << "," << v[2]
                                << ") that B lets the DIG avoid";
        forced += avoidable ? 0 : 1;
        std::printf("icosahedron tau %2d level %3d: voxel (%d,%d,%d) stays simple: %s\n", tau,
          dig.Distance, v[0], v[1], v[2], avoidable ? "AVOIDABLE" : "forced within B");
      }
    }
    for (const auto& entry : walksOfDIG)
    {
      if (digs.at(entry.first).Distance + tau <= maximum)
      {
        EXPECT_EQ(entry.second, 1) << "tau " << tau << ": one walk per DIG";
      }
    }
    std::printf("icosahedron tau %2d: %zu DIGs, %zu DIG voxels, %zu simple (forced)\n", tau,
      digs.size(), voxelCount, forced);
  }
}

TEST(DIGCurves, MugAndTestMeshesAreNonSimpleAlmostEverywhere)
{
  std::vector<digtest::KnownMesh> meshes = digtest::KnownGenusMeshes();
  meshes.push_back({ "mug", digtest::MakeMug(), 1 });
  std::printf("%-12s %-16s | %7s %6s %6s %6s %7s | %s\n", "mesh", "seed", "voxels", "simple",
    "forced", "open", "closed%", "non-simple");
  for (const auto& mesh : meshes)
  {
    const auto voxels = digtest::Repaired(mesh.Mesh, 128);
    std::size_t total = 0, simpleTotal = 0;
    for (const auto& seed : digtest::SpreadSeeds(voxels))
    {
      const digtest::ChainRun run = digtest::Extract(
        voxels, seed, 5, {}, [](vtkDIGExtract* extract) { extract->ComputeHandleLoopsOff(); });
      const VoxelFacts facts = ReadFacts(run.Distances);
      const auto digs = DIGsOf(run.DIGs);
      std::size_t count = 0, simpleCount = 0, forced = 0, onOpen = 0, closedVoxels = 0;
      std::set<Voxel> seen;
      for (const Walk& walk : WalksOf(run.DIGs, facts.ScaleFactor))
      {
        const DIGFacts& dig = digs.at(walk.DIG);
        const std::string where =
          mesh.Name + " seed " + digtest::Format(seed) + " level " + std::to_string(dig.Distance);
        const auto simple = CheckWalk(walk, dig.Distance, facts, where);
        for (const Voxel& v : walk.Voxels)
        {
          if (seen.insert(v).second)
          {
            ++count;
            closedVoxels += walk.Closed ? 1 : 0;
          }
        }
        for (const Voxel& v : simple)
        {
          ++simpleCount;
          if (!walk.Closed)
          {
            ++onOpen;
            continue;
          }
          const auto it = std::find(walk.Voxels.begin(), walk.Voxels.end(), v);
          const bool avoidable =
            CanBeAvoided(walk, std::size_t(it - walk.Voxels.begin()), dig.Distance, facts);
          forced += avoidable ? 0 : 1;
          EXPECT_FALSE(avoidable) << where << ": simple voxel (" << v[0] << "," << v[1] << ","
                                  << v[2] << ") that B lets the DIG avoid";
        }
      }
      total += count;
      simpleTotal += simpleCount;
      std::printf("%-12s %-16s | %7zu %6zu %6zu %6zu %6.1f%% | %.2f%%\n", mesh.Name.c_str(),
        digtest::Format(seed).c_str(), count, simpleCount, forced, onOpen,
        100.0 * double(closedVoxels) / double(std::max<std::size_t>(count, 1)),
        100.0 * (1.0 - double(simpleCount) / double(std::max<std::size_t>(count, 1))));
      EXPECT_GE(double(count - simpleCount), 0.95 * double(count)) << mesh.Name;
    }
    std::printf("%-12s all seeds: %zu DIG voxels, %.2f%% non-simple by Lemma 1\n",
      mesh.Name.c_str(), total,
      100.0 * (1.0 - double(simpleTotal) / double(std::max<std::size_t>(total, 1))));
  }
}

TEST(DIGCurves, TheoremTwoFailsAcrossTheSeamOfTwoTrianglesOfOnePlane)
{
  // The smallest case found where Theorem 2 cannot hold: the plane x + y + z = 0 (functional
  // axis x) as a square of two triangles whose common edge passes through the seed. The
  // voxels at distance 1 are 6 naive voxels around the seed and 2 Steiner voxels. A closed
  // path around the seed is 0-minimal only if its projection on the yz-plane is the 4-pixel
  // diamond around the seed's pixel, whose 26-path needs two jumps bridged by Steiner voxels
  // in tandem; both jumps straddle the common edge, so neither triangle's graceful set holds
  // those voxels, and no subset of B is both a closed path around the seed and 0-minimal.
  // (Inside one triangle the same level has 6 Steiner voxels, and 0-minimal paths exist.)
  const auto voxels = digtest::Repaired(PlaneSquare({ { 1, 1, 1 } }, 40), 0, 1.0);
  const Voxel seed = digtest::NearestVoxel(voxels, { { 0, 0, 0 } });
  const digtest::ChainRun run = digtest::Extract(voxels, seed, 1, { 1 });
  const VoxelFacts facts = ReadFacts(run.Distances);
  std::vector<Voxel> level;
  int steiner = 0;
  for (const auto& entry : facts.Distance)
  {
    if (entry.second == 1)
    {
      level.push_back(entry.first);
      steiner += facts.Label.at(entry.first) == 2 ? 1 : 0;
    }
  }
  ASSERT_EQ(level.size(), 8u);
  EXPECT_EQ(steiner, 2);
  // Every chordless closed 26-path in B that goes around the seed (winding number 1 in the
  // yz-projection), by exhaustive search: none is 0-minimal.
  int around = 0, minimal = 0;
  std::vector<Voxel> path;
  std::function<void()> extend = [&]() {
    for (const Voxel& v : level)
    {
      if (v == path.front() && path.size() >= 4 && Adjacent(path.back(), v))
      {
        double turn = 0;
        for (std::size_t i = 0; i < path.size(); ++i)
        {
          const Voxel& p = path[i];
          const Voxel& q = path[(i + 1) % path.size()];
          double step =
            std::atan2(q[2] - seed[2], q[1] - seed[1]) - std::atan2(p[2] - seed[2], p[1] - seed[1]);
          step -= 2 * std::acos(-1.0) * std::round(step / (2 * std::acos(-1.0)));
          turn += step;
        }
        if (std::abs(turn) > 3.0)
        {
          ++around;
          Walk walk;
          walk.Closed = true;
          walk.Voxels = path;
          bool zeroMinimal = true;
          for (std::size_t i = 0; i < path.size(); ++i)
          {
            zeroMinimal = zeroMinimal && !Simple(walk, i, facts);
          }
          minimal += zeroMinimal ? 1 : 0;
        }
        continue;
      }
      if (v <= path.front() || !Adjacent(path.back(), v) ||
        std::find(path.begin(), path.end(), v) != path.end())
      {
        continue;
      }
      bool chord = false;
      for (std::size_t k = 1; k + 1 < path.size(); ++k)
      {
        chord = chord || Adjacent(v, path[k]);
      }
      if (!chord)
      {
        path.push_back(v);
        extend();
        path.pop_back();
      }
    }
  };
  for (const Voxel& start : level)
  {
    path.assign(1, start);
    extend();
  }
  std::printf("seam of x + y + z = 0, level 1: %zu voxels of B (%d Steiner), %d chordless closed "
              "paths around the seed (each counted in both directions), %d of them 0-minimal\n",
    level.size(), steiner, around, minimal);
  EXPECT_GT(around, 0);
  EXPECT_EQ(minimal, 0);
  // DIGExtract draws the shortest of them and says what it cannot do: simple pixels left.
  const auto digs = DIGsOf(run.DIGs);
  ASSERT_EQ(digs.size(), 1u);
  EXPECT_TRUE(digs.begin()->second.Closed);
  EXPECT_EQ(digs.begin()->second.SimplePixels, 2);
  EXPECT_EQ(run.DIGs->GetCellData()->GetArray("IsZeroMinimal")->GetTuple1(0), 0);
}

TEST(DIGCurves, LevelGraphAndGenusComeFromTheLevelSetsNotTheDIGs)
{
  // The level graph's DIG nodes hold every voxel of their level (B), not only the DIG's; the
  // genus is the voxel set's, at every Tau, though the DIGs are thinner than B.
  const auto voxels = digtest::Repaired(digtest::MakeMug(), 96);
  for (int tau : { 2, 5, 9 })
  {
    const digtest::ChainRun run = digtest::Extract(voxels, digtest::SpreadSeeds(voxels)[1], tau);
    const VoxelFacts facts = ReadFacts(run.Distances);
    std::map<int, long long> levelSet, nodes, drawn;
    for (const auto& entry : facts.Distance)
    {
      if (entry.second > 0 && entry.second % tau == 0)
      {
        ++levelSet[entry.second];
      }
    }
    vtkPointData* graph = run.Graph->GetPointData();
    for (vtkIdType p = 0; p < run.Graph->GetNumberOfPoints(); ++p)
    {
      if (graph->GetArray("NodeKind")->GetTuple1(p) == 0)
      {
        nodes[int(graph->GetArray("Distance")->GetTuple1(p))] +=
          (long long)graph->GetArray("Size")->GetTuple1(p);
      }
    }
    vtkPointData* digs = run.DIGs->GetPointData();
    for (vtkIdType p = 0; p < run.DIGs->GetNumberOfPoints(); ++p)
    {
      ++drawn[int(digs->GetArray("Distance")->GetTuple1(p))];
    }
    EXPECT_EQ(nodes, levelSet) << "tau " << tau;
    long long thinner = 0;
    for (const auto& entry : drawn)
    {
      EXPECT_LE(entry.second, levelSet[entry.first]);
      thinner += levelSet[entry.first] - entry.second;
    }
    EXPECT_GT(thinner, 0) << "tau " << tau << ": the DIGs are B itself";
    EXPECT_EQ(run.Value("Genus"), 1);
    EXPECT_EQ(run.Value("Genus"), run.Value("VoxelGenus"));
  }
}
