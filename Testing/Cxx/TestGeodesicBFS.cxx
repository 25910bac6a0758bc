// SPDX-License-Identifier: BSD-3-Clause
// GeodesicBFS: d_g equals a brute-force BFS written here (std::set of coordinates, std::queue,
// no VoxelIndex) on random voxel sets, thin shells and voxelized meshes for 6-, 18- and
// 26-connectivity, with progress reports and abort; the BFS invariants of Documentation/Design.md
// section 6 hold; Lemma 3 of the paper (d_g = d_inf of the projections on an axis-aligned square,
// and how far tilted planar patches are from it); and the filter's seeds, domain, cut-off, field
// data and errors. (The Lemma 3 tests are in TestGeodesicBFSLemma3.cxx, the filter's in
// TestGeodesicBFSFilter.cxx.)
#include "digGeodesicBFS.h"
#include "digMeshInput.h"
#include "digNames.h"
#include "digPipelineHelpers.h"
#include "digTestGeodesicBFS.h"
#include "digTestMeshes.h"
#include "digVoxelDataIO.h"
#include "vtkGeodesicBFS.h"

#include <vtkAppendPolyData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

namespace
{
// The GeodesicBFS test support (digTestGeodesicBFS.h) by its own names.
using namespace digtest;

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
      ADD_FAILURE() << "voxel (" << c[0] << ", " << c[1] << ", " << c[2]
                    << "): " << result.Distances[i] << " vs reference " << expected;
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
              const DistanceMap reference =
                ReferenceBFS(set.Domain, seedCoords, connectivity, cutOff);
              ExpectResultMatches(set, result, reference,
                "origin " + std::to_string(o) + " density " + std::to_string(density) + " seed " +
                  std::to_string(seed) + " seeds " + std::to_string(numberOfSeeds) +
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

TEST(GeodesicBFS, LargeLevelsEqualBruteForceOnOneAndTwoThreads)
{
  // Levels of thousands of voxels (frontier buffers that grow many times): a dense random block
  // and a thick shell seeded at many points, and a set in a large box, each indexed and searched
  // on 1 and on 2 threads.
  // The distances must be the reference's on both.
  std::vector<RandomSet> sets;
  sets.push_back(MakeRandomSet({ -30, 2, 5 }, 64, 0.9, 11));
  sets.push_back(MakeShell({ 4, -3, 8 }, 52.0, 56.0, 0.05, 12));
  // A block and a shell far apart: a box of 20 M cells, whose ranks span several of
  // VoxelIndex::Build's fixed chunks of 65536 words.
  RandomSet apart = MakeRandomSet({ -30, 2, 5 }, 24, 0.9, 13);
  const RandomSet shell = MakeShell({ 300, 250, 200 }, 20.0, 23.0, 0.05, 14);
  apart.Domain.insert(shell.Domain.begin(), shell.Domain.end());
  IndexDomain(apart);
  sets.push_back(apart);
  const int threadsBefore = vtkSMPTools::GetEstimatedNumberOfThreads();
  std::size_t largestLevel = 0;
  for (std::size_t k = 0; k < sets.size(); ++k)
  {
    const RandomSet& set = sets[k];
    std::vector<std::int64_t> seeds;
    std::vector<Coord> seedCoords;
    for (std::size_t s = 0; s < 12; ++s)
    {
      seeds.push_back(std::int64_t((s * 7919 * set.Keys.size()) / 83 % set.Keys.size()));
      const auto c = dig::UnpackVoxel(set.Keys[std::size_t(seeds.back())]);
      seedCoords.push_back({ c[0], c[1], c[2] });
    }
    for (int connectivity : { 6, 18, 26 })
    {
      const DistanceMap reference = ReferenceBFS(set.Domain, seedCoords, connectivity, -1);
      std::vector<std::size_t> levelSizes;
      for (const auto& entry : reference)
      {
        levelSizes.resize(std::max(levelSizes.size(), std::size_t(entry.second) + 1), 0);
        ++levelSizes[std::size_t(entry.second)];
      }
      largestLevel =
        std::max(largestLevel, *std::max_element(levelSizes.begin(), levelSizes.end()));
      std::vector<std::int32_t> oneThread;
      for (int threads : { 1, 2 })
      {
        vtkSMPTools::Initialize(threads);
        // The index is built on as many threads (VoxelIndex::Build runs in fixed chunks).
        dig::VoxelIndex index;
        index.Build(set.Keys);
        dig::GeodesicBFS bfs;
        bfs.Connectivity = connectivity;
        dig::GeodesicBFSResult result;
        ASSERT_TRUE(bfs.Execute(index, set.Keys.size(), seeds, result));
        ExpectResultMatches(set, result, reference,
          "set " + std::to_string(k) + " connectivity " + std::to_string(connectivity) + ", " +
            std::to_string(threads) + " threads");
        if (threads == 1)
        {
          oneThread = result.Distances;
        }
        else
        {
          EXPECT_EQ(result.Distances, oneThread);
        }
      }
    }
  }
  vtkSMPTools::Initialize(threadsBefore);
  EXPECT_GE(largestLevel, 16384u);
  std::printf("largest level %zu voxels: equal on 1 and 2 threads\n", largestLevel);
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
  ASSERT_TRUE(
    bfs.Execute(index, set.Keys.size(), { 5, 5, -1, std::int64_t(set.Keys.size()) }, twice));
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
        ExpectMatchesReference(output, voxels, domain,
          ReferenceBFS(domain, { middle }, connectivity), what + " voxel seed");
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
  auto second = digtest::Translate(first, 3.0, 0.0, 0.0);
  vtkNew<vtkAppendPolyData> append;
  append->AddInputData(first);
  append->AddInputData(second);
  append->Update();
  return Voxelize(append->GetOutput(), 64);
}

TEST(GeodesicBFS, OtherComponentIsUnreached)
{
  // With SeedEveryComponent off the seed's sphere alone is reached.
  const VoxelImage t(TwoSpheres());
  ASSERT_GT(t.Xi, 0);
  for (int connectivity : { 18, 26 })
  {
    vtkSmartPointer<vtkImageData> output = RunBFS(t.Image, [&](vtkGeodesicBFS* f) {
      f->SetConnectivity(connectivity);
      f->SeedEveryComponentOff();
    });
    vtkIntArray* distance = DistanceArray(output);
    ASSERT_NE(distance, nullptr);
    std::size_t onFirst = 0, onSecond = 0, reachedOnSecond = 0, reachedOnFirst = 0;
    for (std::size_t i = 0; i < t.Voxels.Coords.size(); ++i)
    {
      const bool second = t.Voxels.Coords[i][0] > 1.5 * t.Xi;
      const int d = distance->GetValue(t.Voxels.Cells[i]);
      (second ? onSecond : onFirst)++;
      (second ? reachedOnSecond : reachedOnFirst) += d >= 0;
    }
    EXPECT_LT(t.Voxels.Coords.front()[0], 1.5 * t.Xi);
    EXPECT_GT(onSecond, 100u);
    EXPECT_EQ(reachedOnSecond, 0u) << "the other sphere must be -1";
    if (connectivity == 26)
    {
      EXPECT_EQ(reachedOnFirst, onFirst);
      EXPECT_EQ(dig::GetFieldValue(output, "NumberOfUnreachedVoxels", -1), double(onSecond));
    }
    ExpectMatchesReference(output, t.Voxels, t.Domain,
      ReferenceBFS(t.Domain, { t.Voxels.Coords.front() }, connectivity), "two spheres");
    ExpectBFSInvariants(output, t.Voxels, t.Domain, connectivity, true, "two spheres");
  }
}

TEST(GeodesicBFS, SeedEveryComponentGivesTheOtherComponentItsFirstVoxel)
{
  const VoxelImage t(TwoSpheres());
  ASSERT_GT(t.Xi, 0);
  // The first voxel in cell order on each sphere: the given seed, then the added one.
  Coord firstOnSecond{};
  bool found = false;
  for (const Coord& c : t.Voxels.Coords)
  {
    if (!found && c[0] > 1.5 * t.Xi)
    {
      firstOnSecond = c;
      found = true;
    }
  }
  ASSERT_TRUE(found);
  vtkSmartPointer<vtkImageData> output = RunBFS(t.Image, [](vtkGeodesicBFS*) {});
  EXPECT_EQ(SeedVoxelsOf(output), (std::vector<Coord>{ t.Voxels.Coords.front(), firstOnSecond }));
  EXPECT_EQ(dig::GetFieldValue(output, "NumberOfGivenSeeds", -1), 1);
  EXPECT_EQ(dig::GetFieldValue(output, "GeodesicConnectivity", -1), 26);
  EXPECT_EQ(dig::GetFieldValue(output, "NumberOfUnreachedVoxels", -1), 0);
  ExpectMatchesReference(output, t.Voxels, t.Domain,
    ReferenceBFS(t.Domain, { t.Voxels.Coords.front(), firstOnSecond }, 26),
    "two spheres, two seeds");
}

TEST(GeodesicBFS, SeedsInputGivesTheMinimumOfSingleSeeds)
{
  auto torus = digtest::Rotate(digtest::MakeTorus(), 21);
  const VoxelImage t(Voxelize(torus, 64));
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
    singles.push_back(RunBFS(t.Image, [&](vtkGeodesicBFS* f) {
      f->SetSeedMode(vtkGeodesicBFS::POINT);
      f->SetSeedPoint(p[0], p[1], p[2]);
    }));
    seedVoxels.push_back(NearestVoxelBruteForce(t.Voxels, t.Domain, p.data(), t.Xi));
    EXPECT_EQ(SeedVoxelsOf(singles.back()), std::vector<Coord>{ seedVoxels.back() });
  }
  // The Seeds input overrides SeedMode (here Voxel with a voxel that is not in the set).
  vtkSmartPointer<vtkPolyData> cloud = PointCloud(points);
  vtkSmartPointer<vtkImageData> all = RunBFS(t.Image, [&](vtkGeodesicBFS* f) {
    f->SetSeedMode(vtkGeodesicBFS::VOXEL);
    f->SetSeedVoxel(100000, 100000, 100000);
    f->SetSeedsData(cloud);
  });
  EXPECT_EQ(SeedVoxelsOf(all), seedVoxels);
  vtkIntArray* distance = DistanceArray(all);
  ASSERT_NE(distance, nullptr);
  for (std::size_t i = 0; i < t.Voxels.Coords.size(); ++i)
  {
    int expected = -1;
    for (const auto& single : singles)
    {
      const int d = DistanceArray(single)->GetValue(t.Voxels.Cells[i]);
      if (d >= 0 && (expected < 0 || d < expected))
      {
        expected = d;
      }
    }
    ASSERT_EQ(distance->GetValue(t.Voxels.Cells[i]), expected) << "voxel " << i;
  }
  ExpectMatchesReference(
    all, t.Voxels, t.Domain, ReferenceBFS(t.Domain, seedVoxels, 26), "three seeds");
  ExpectBFSInvariants(all, t.Voxels, t.Domain, 26, true, "three seeds");
}
