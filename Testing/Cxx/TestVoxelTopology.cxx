// SPDX-License-Identifier: BSD-3-Clause
// dig::VoxelTopology against hand-computed values and against brute-force references (distinct
// cube elements in doubled coordinates, BFS over std::set, dense BFS of the padded complement).
#include "digTestTopology.h"
#include "digVoxelTopology.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <random>
#include <set>
#include <vector>

namespace
{

using Point = digtest::LatticePoint;

dig::VoxelSet MakeSet(const std::vector<Point>& points)
{
  std::vector<dig::VoxelKey> keys;
  for (const Point& p : points)
  {
    keys.push_back(dig::PackVoxel(p[0], p[1], p[2]));
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  dig::VoxelSet set;
  set.Reserve(keys.size());
  for (dig::VoxelKey key : keys)
  {
    set.PushBack(key, dig::NaiveLabel, 0, 0);
  }
  return set;
}

dig::VoxelTopologyResult Topology(const std::vector<Point>& points)
{
  return dig::VoxelTopology().Compute(MakeSet(points));
}

std::vector<Point> Block(Point lo, Point hi)
{
  std::vector<Point> points;
  for (int z = lo[2]; z <= hi[2]; ++z)
  {
    for (int y = lo[1]; y <= hi[1]; ++y)
    {
      for (int x = lo[0]; x <= hi[0]; ++x)
      {
        points.push_back({ x, y, z });
      }
    }
  }
  return points;
}

/// The voxels of `solid` that have a 26-neighbor outside it: hollowing a solid leaves a shell
/// around a cavity of the solid's shape.
std::vector<Point> Hollow(const std::vector<Point>& solid)
{
  const std::set<Point> inside(solid.begin(), solid.end());
  std::vector<Point> shell;
  for (const Point& p : solid)
  {
    bool boundary = false;
    for (int dz = -1; dz <= 1 && !boundary; ++dz)
    {
      for (int dy = -1; dy <= 1 && !boundary; ++dy)
      {
        for (int dx = -1; dx <= 1 && !boundary; ++dx)
        {
          boundary = !inside.count({ p[0] + dx, p[1] + dy, p[2] + dz });
        }
      }
    }
    if (boundary)
    {
      shell.push_back(p);
    }
  }
  return shell;
}

/// Block lo..hi with the columns (x, y) of each hole box removed through every z.
std::vector<Point> BlockWithHoles(Point lo, Point hi, const std::vector<std::array<int, 4>>& holes)
{
  std::vector<Point> points;
  for (const Point& p : Block(lo, hi))
  {
    bool inHole = false;
    for (const auto& h : holes)
    {
      inHole = inHole || (p[0] >= h[0] && p[0] <= h[1] && p[1] >= h[2] && p[1] <= h[3]);
    }
    if (!inHole)
    {
      points.push_back(p);
    }
  }
  return points;
}

using digtest::BruteForceComplementComponents;
using digtest::BruteForceComponents;
using digtest::BruteForceElements;
using digtest::ElementCounts;

/// Whether `r` has the Euler characteristic and Betti numbers (chi; B0, B1, B2).
::testing::AssertionResult HasBetti(
  const dig::VoxelTopologyResult& r, long long chi, long long b0, long long b1, long long b2)
{
  if (r.EulerCharacteristic == chi && r.B0 == b0 && r.B1 == b1 && r.B2 == b2)
  {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
    << "chi; B0, B1, B2 are " << r.EulerCharacteristic << "; " << r.B0 << ", " << r.B1 << ", "
    << r.B2 << ", not " << chi << "; " << b0 << ", " << b1 << ", " << b2;
}

void ExpectConsistent(const dig::VoxelTopologyResult& r)
{
  EXPECT_EQ(r.B1, r.B0 + r.B2 - r.EulerCharacteristic);
  EXPECT_EQ(r.B2, r.ComplementComponents - 1);
  EXPECT_EQ(r.IsSeparating, r.B2 >= 1);
  EXPECT_FALSE(r.GenusNote.empty());
}

} // namespace

TEST(VoxelTopology, Empty)
{
  const auto r = dig::VoxelTopology().Compute(dig::VoxelSet());
  EXPECT_EQ(r.NumberOfVoxels, 0u);
  EXPECT_TRUE(HasBetti(r, 0, 0, 0, 0));
  EXPECT_EQ(r.Genus, -1);
  EXPECT_FALSE(r.IsSeparating);
  ExpectConsistent(r);
}

TEST(VoxelTopology, OneVoxel)
{
  const auto r = Topology({ { 3, -4, 5 } });
  EXPECT_EQ(r.NumberOfVoxels, 1u);
  EXPECT_TRUE(HasBetti(r, 1, 1, 0, 0));
  EXPECT_EQ(r.Genus, -1); // a ball is not a closed shell
  EXPECT_FALSE(r.IsSeparating);
  ExpectConsistent(r);
}

TEST(VoxelTopology, TwoFarVoxels)
{
  const auto r = Topology({ { 0, 0, 0 }, { 5, 0, 0 } });
  EXPECT_TRUE(HasBetti(r, 2, 2, 0, 0));
}

TEST(VoxelTopology, TwoVoxelsSharingACorner)
{
  const std::vector<Point> points = { { 0, 0, 0 }, { 1, 1, 1 } };
  const ElementCounts counts = BruteForceElements(points);
  EXPECT_EQ(counts.Vertices, 15);
  EXPECT_EQ(counts.Edges, 24);
  EXPECT_EQ(counts.Faces, 12);
  EXPECT_EQ(counts.Cubes, 2);
  const auto r = Topology(points);
  EXPECT_EQ(r.EulerCharacteristic, 15 - 24 + 12 - 2);
  EXPECT_TRUE(HasBetti(r, 1, 1, 0, 0));
  ExpectConsistent(r);
}

TEST(VoxelTopology, CubeShell)
{
  std::vector<Point> points = Block({ 0, 0, 0 }, { 2, 2, 2 });
  points.erase(std::find(points.begin(), points.end(), Point{ 1, 1, 1 }));
  ASSERT_EQ(points.size(), 26u);
  const auto r = Topology(points);
  EXPECT_TRUE(HasBetti(r, 2, 1, 0, 1));
  EXPECT_EQ(r.Genus, 0);
  EXPECT_TRUE(r.IsSeparating);
  EXPECT_EQ(r.ComplementComponents, 2);
  ExpectConsistent(r);
}

TEST(VoxelTopology, SolidBlock)
{
  const auto r = Topology(Block({ 0, 0, 0 }, { 2, 2, 2 }));
  EXPECT_TRUE(HasBetti(r, 1, 1, 0, 0));
  EXPECT_FALSE(r.IsSeparating);
  EXPECT_EQ(r.Genus, -1);
  ExpectConsistent(r);
}

TEST(VoxelTopology, PlanarRing)
{
  std::vector<Point> points = Block({ 0, 0, 0 }, { 2, 2, 0 });
  points.erase(std::find(points.begin(), points.end(), Point{ 1, 1, 0 }));
  ASSERT_EQ(points.size(), 8u);
  const auto r = Topology(points);
  EXPECT_TRUE(HasBetti(r, 0, 1, 1, 0));
  EXPECT_EQ(r.Genus, -1);
  EXPECT_NE(r.GenusNote.find("B2 != B0"), std::string::npos);
  ExpectConsistent(r);
}

TEST(VoxelTopology, DiagonalRingIsStillARing)
{
  // A ring closed only through corner contacts: 26-adjacency makes it one loop.
  const auto r = Topology({ { 1, 0, 0 }, { 2, 1, 0 }, { 1, 2, 0 }, { 0, 1, 0 } });
  EXPECT_TRUE(HasBetti(r, 0, 1, 1, 0));
}

TEST(VoxelTopology, HollowTorus)
{
  // Solid square annulus 9 x 9 x 5 with a 3 x 3 hole; hollowing leaves a one-voxel-thick solid
  // ring as the cavity, so the shell is a torus surface: b = (1, 2, 1), chi = 1 - 2 + 1 = 0.
  const auto solid = BlockWithHoles({ 0, 0, 0 }, { 8, 8, 4 }, { { 3, 5, 3, 5 } });
  const auto shell = Hollow(solid);
  ASSERT_EQ(solid.size() - shell.size(), 72u); // cavity: (7 x 7 - 5 x 5) x 3
  const auto r = Topology(shell);
  EXPECT_TRUE(HasBetti(r, 0, 1, 2, 1));
  EXPECT_EQ(r.Genus, 1);
  EXPECT_TRUE(r.IsSeparating);
  ExpectConsistent(r);
  EXPECT_EQ(r.EulerCharacteristic, BruteForceElements(shell).Euler());

  // The solid annulus itself: a solid torus, b = (1, 1, 0), chi 0.
  EXPECT_TRUE(HasBetti(Topology(solid), 0, 1, 1, 0));
}

TEST(VoxelTopology, HollowDoubleTorus)
{
  // Two holes: genus 2 shell, chi = 2 - 2 * 2 = -2. The bar between the holes is three voxels
  // wide so that the cavity runs through it too (a one-voxel bar would be all wall).
  const auto shell =
    Hollow(BlockWithHoles({ 0, 0, 0 }, { 14, 8, 4 }, { { 3, 5, 3, 5 }, { 9, 11, 3, 5 } }));
  const auto r = Topology(shell);
  EXPECT_TRUE(HasBetti(r, -2, 1, 4, 1));
  EXPECT_EQ(r.Genus, 2);
  EXPECT_EQ(r.EulerCharacteristic, BruteForceElements(shell).Euler());
}

TEST(VoxelTopology, NestedShellsSumGenus)
{
  // A torus shell inside a big box shell, not touching: two closed shells, genera 1 + 0.
  auto points = Hollow(Block({ -4, -4, -4 }, { 12, 12, 8 }));
  const auto torus = Hollow(BlockWithHoles({ 0, 0, 0 }, { 8, 8, 4 }, { { 3, 5, 3, 5 } }));
  points.insert(points.end(), torus.begin(), torus.end());
  const auto r = Topology(points);
  EXPECT_TRUE(HasBetti(r, 2, 2, 2, 2));
  EXPECT_EQ(r.Genus, 1);
  EXPECT_EQ(r.ComplementComponents, 3);
}

TEST(VoxelTopology, LargeBoxShell)
{
  const auto shell = Hollow(Block({ -7, 3, -20 }, { 12, 32, 19 })); // 20 x 30 x 40
  EXPECT_EQ(shell.size(), std::size_t(20 * 30 * 40 - 18 * 28 * 38));
  const auto r = Topology(shell);
  EXPECT_TRUE(HasBetti(r, 2, 1, 0, 1));
  EXPECT_EQ(r.Genus, 0);
  EXPECT_TRUE(r.IsSeparating);
}

TEST(VoxelTopology, UnsortedKeysAndPartialQueries)
{
  std::vector<Point> points = Block({ 0, 0, 0 }, { 2, 2, 2 });
  points.erase(std::find(points.begin(), points.end(), Point{ 1, 1, 1 }));
  points.push_back({ 10, 10, 10 });
  std::vector<dig::VoxelKey> keys;
  for (const Point& p : points)
  {
    keys.push_back(dig::PackVoxel(p[0], p[1], p[2]));
  }
  std::reverse(keys.begin(), keys.end());
  keys.push_back(keys.front()); // a duplicate
  const auto r = dig::VoxelTopology().Compute(keys);
  EXPECT_EQ(r.NumberOfVoxels, 27u);
  EXPECT_TRUE(HasBetti(r, 3, 2, 0, 1));
  EXPECT_EQ(r.Genus, -1);

  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  dig::VoxelIndex index;
  index.Build(keys, 3); // a wider margin changes nothing
  EXPECT_EQ(dig::VoxelTopology::EulerCharacteristic(keys, index), 3);
  EXPECT_EQ(dig::VoxelTopology::CountComplementComponents(keys, index), 2);
  std::vector<std::int32_t> ids;
  EXPECT_EQ(dig::VoxelTopology::CountComponents(keys, index, &ids), 2);
  ASSERT_EQ(ids.size(), keys.size());
  EXPECT_EQ(ids.front(), 0);
  EXPECT_EQ(ids.back(), 1); // (10, 10, 10) is last in key order
  EXPECT_EQ(std::count(ids.begin(), ids.end(), 0), 26);
}

TEST(VoxelTopology, RandomSetsMatchBruteForce)
{
  long long cavities = 0, tunnels = 0, multiComponent = 0;
  for (double density : { 0.3, 0.6, 0.8 })
  {
    for (unsigned seed = 0; seed < 50; ++seed)
    {
      std::mt19937 random(seed * 7919u + unsigned(density * 100));
      std::bernoulli_distribution draw(density);
      std::vector<Point> points;
      for (const Point& p : Block({ -3, -2, -1 }, { 2, 3, 4 })) // 6 x 6 x 6, negative too
      {
        if (draw(random))
        {
          points.push_back(p);
        }
      }
      const auto r = Topology(points);
      SCOPED_TRACE("density " + std::to_string(density) + " seed " + std::to_string(seed));
      EXPECT_EQ(r.EulerCharacteristic, BruteForceElements(points).Euler());
      EXPECT_EQ(r.B0, BruteForceComponents(points));
      EXPECT_EQ(r.ComplementComponents, BruteForceComplementComponents(points));
      EXPECT_GE(r.B1, 0);
      ExpectConsistent(r);
      cavities += r.B2 > 0;
      tunnels += r.B1 > 0;
      multiComponent += r.B0 > 1;
    }
  }
  // The sample must exercise every part of the computation.
  EXPECT_GT(cavities, 0);
  EXPECT_GT(tunnels, 0);
  EXPECT_GT(multiComponent, 0);
}

TEST(VoxelTopology, RandomSparseSetsMatchBruteForce)
{
  // Sparse sets in a flat wide box (many empty rows, long complement runs) and in a tall thin
  // one (empty layers between the voxels, components that merge many layers up).
  struct Shape
  {
    Point Lo, Hi;
    int Voxels;
  };
  const Shape shapes[] = { { { 0, -3, 0 }, { 40, 3, 2 }, 60 }, { { 0, 0, -5 }, { 4, 4, 30 }, 80 } };
  for (const Shape& shape : shapes)
  {
    for (unsigned seed = 0; seed < 20; ++seed)
    {
      std::mt19937 random(seed + 1000u);
      std::uniform_int_distribution<int> x(shape.Lo[0], shape.Hi[0]), y(shape.Lo[1], shape.Hi[1]),
        z(shape.Lo[2], shape.Hi[2]);
      std::vector<Point> points;
      for (int i = 0; i < shape.Voxels; ++i)
      {
        points.push_back({ x(random), y(random), z(random) });
      }
      const dig::VoxelSet set = MakeSet(points);
      const auto r = dig::VoxelTopology().Compute(set);
      SCOPED_TRACE("seed " + std::to_string(seed));
      EXPECT_EQ(r.EulerCharacteristic, BruteForceElements(points).Euler());
      EXPECT_EQ(r.B0, BruteForceComponents(points));
      EXPECT_EQ(r.ComplementComponents, BruteForceComplementComponents(points));

      // The per-voxel labelling (one union-find over the list) agrees with the layered count.
      dig::VoxelIndex index;
      index.Build(set.Keys);
      std::vector<std::int32_t> ids;
      EXPECT_EQ(dig::VoxelTopology::CountComponents(set.Keys, index, &ids), r.B0);
      ASSERT_EQ(ids.size(), set.Size());
      EXPECT_EQ(*std::max_element(ids.begin(), ids.end()) + 1, r.B0);
    }
  }
}

TEST(VoxelTopology, ComponentsMergingLate)
{
  // Pillars standing apart, joined only by a bar on the top layer: each pillar is its own
  // component until the last layer. Then the same pillars with the bar on the bottom layer.
  std::vector<Point> top, bottom;
  for (int x = 0; x <= 12; x += 3)
  {
    for (int z = 0; z < 10; ++z)
    {
      top.push_back({ x, 0, z });
      bottom.push_back({ x, 0, z });
    }
  }
  for (int x = 0; x <= 12; ++x)
  {
    top.push_back({ x, 0, 10 });
    bottom.push_back({ x, 0, -1 });
  }
  for (const auto* points : { &top, &bottom })
  {
    EXPECT_TRUE(HasBetti(Topology(*points), 1, 1, 0, 0));
  }
  // Two voxels far apart in z only: the layers between them are empty.
  EXPECT_EQ(Topology({ { 0, 0, 0 }, { 0, 0, 7 } }).B0, 2);
}

TEST(VoxelTopology, SphereShellPartsAgreeWithCompute)
{
  // A closed separating shell of genus 0 (BenchmarkVoxelTopology times the same at radius 300,
  // about a million voxels, and checks the same).
  const dig::VoxelSet shell = digtest::BallShell(100);
  ASSERT_GT(shell.Size(), 90000u);
  dig::VoxelIndex index;
  index.Build(shell.Keys, 1);
  const long long chi = dig::VoxelTopology::EulerCharacteristic(shell.Keys, index);
  const long long b0 = dig::VoxelTopology::CountComponents(shell.Keys, index);
  const long long complement = dig::VoxelTopology::CountComplementComponents(shell.Keys, index);
  const auto r = dig::VoxelTopology().Compute(shell.Keys, index);
  EXPECT_EQ(chi, r.EulerCharacteristic);
  EXPECT_EQ(b0, r.B0);
  EXPECT_EQ(complement, r.ComplementComponents);
  EXPECT_TRUE(HasBetti(r, 2, 1, 0, 1));
  EXPECT_EQ(r.Genus, 0);
}

TEST(VoxelTopology, RecallGivesBackOnlyTheSameVoxelsTopology)
{
  // Random sets remembered with their topology; each is recalled with the same result, and
  // every set one voxel away from it (one removed, one added, one moved) is not recalled. A
  // later run of RememberedResults other sets pushes the first out.
  std::mt19937 random(20261225u);
  auto equal = [](const dig::VoxelTopologyResult& a, const dig::VoxelTopologyResult& b) {
    return a.NumberOfVoxels == b.NumberOfVoxels && a.EulerCharacteristic == b.EulerCharacteristic &&
      a.B0 == b.B0 && a.B1 == b.B1 && a.B2 == b.B2 && a.Genus == b.Genus &&
      a.GenusNote == b.GenusNote && a.IsSeparating == b.IsSeparating &&
      a.ComplementComponents == b.ComplementComponents;
  };
  std::vector<dig::VoxelSet> sets;
  for (int trial = 0; trial < 60; ++trial)
  {
    std::bernoulli_distribution draw(0.2 + 0.6 * (trial % 5) / 4.0);
    std::vector<Point> points;
    for (const Point& p : Block({ -4, -3, -2 }, { 3, 4, 5 }))
    {
      if (draw(random))
      {
        points.push_back(p);
      }
    }
    const dig::VoxelSet set = MakeSet(points);
    if (set.Size() < 2)
    {
      continue;
    }
    const dig::VoxelTopologyResult computed = dig::VoxelTopology().Compute(set);
    dig::VoxelTopology::Remember(set.Keys, computed);
    dig::VoxelTopologyResult recalled;
    ASSERT_TRUE(dig::VoxelTopology::Recall(set.Keys, recalled)) << "trial " << trial;
    EXPECT_TRUE(equal(recalled, computed)) << "trial " << trial;
    std::vector<dig::VoxelKey> removed = set.Keys;
    removed.erase(removed.begin() + std::ptrdiff_t(random() % removed.size()));
    std::vector<dig::VoxelKey> added = set.Keys;
    added.push_back(dig::PackVoxel(10, 10, 10));
    std::vector<dig::VoxelKey> moved = set.Keys;
    moved.back() = dig::PackVoxel(11, 10, 10);
    for (const auto* other : { &removed, &added, &moved })
    {
      EXPECT_FALSE(dig::VoxelTopology::Recall(*other, recalled)) << "trial " << trial;
    }
    sets.push_back(set);
  }
  ASSERT_GT(sets.size(), dig::VoxelTopology::RememberedResults);
  // The last RememberedResults sets are remembered, the ones before are not.
  for (std::size_t i = 0; i < sets.size(); ++i)
  {
    dig::VoxelTopologyResult recalled;
    const bool kept = i + dig::VoxelTopology::RememberedResults >= sets.size();
    EXPECT_EQ(dig::VoxelTopology::Recall(sets[i].Keys, recalled), kept) << "set " << i;
  }
}
