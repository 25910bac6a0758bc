// SPDX-License-Identifier: BSD-3-Clause
// The topology repair (GracefulRepair's topology voxels): the repaired set of a closed mesh has
// the mesh's B0, B1, B2 and complement components, checked with dig::VoxelTopology and with an
// independent brute-force count, on the meshes where the suite was once found wrong
// (Testing/Data/GracefulRepair) and on seeded random families.
#include "digGracefulRepair.h"
#include "digMeshInput.h"
#include "digMeshTopology.h"
#include "digNaiveVoxelize.h"
#include "digTestMeshes.h"
#include "digTestTopology.h"
#include "digTileMask.h"
#include "digTriangleSoup.h"
#include "digVoxelSet.h"
#include "digVoxelTopology.h"

#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace
{
struct Repaired
{
  dig::VoxelSet Naive, Voxels;
  dig::GracefulRepairStatistics Statistics;
  dig::MeshTopologyResult Mesh;
  dig::VoxelTopologyResult Topology;
};

Repaired RepairAt(vtkPolyData* mesh, double xi)
{
  Repaired r;
  dig::TriangleSoup soup;
  dig::SoupReport report;
  dig::BuildTriangleSoup(mesh, xi, soup, report);
  dig::NaiveVoxelizer().Execute(soup, r.Naive);
  dig::GracefulRepairer().Repair(soup, r.Naive, r.Voxels, r.Statistics);
  r.Mesh = dig::MeshTopology::Compute(soup);
  r.Topology = dig::VoxelTopology().Compute(r.Voxels);
  return r;
}

std::string CasePath(const std::string& name)
{
  return std::string(DIG_TESTING_DATA_DIR) + "/GracefulRepair/" + name;
}
} // namespace

TEST(TopologyRepair, SharedCasesHaveTheirMeshTopology)
{
  // Closed genus-0 meshes at ScaleFactor 1 on which the crosshair repair left false cavities
  // or false handles (Testing/Data/GracefulRepair/README.md).
  std::printf("%-20s %6s %6s | %5s %5s %4s %4s %4s | %5s %5s %5s\n", "case", "naive", "voxels",
    "zone", "band", "fill", "pin", "topo", "chi", "B1", "B2");
  for (const char* name :
    { "tet_small.off", "tet_pocket.off", "tet_pocket_x4.off", "tet_pocket_x16.off", "tet_ring.off",
      "tet_ring_x4.off", "cube_pocket.off", "oct_pocket.off", "vgroove_ring.off" })
  {
    SCOPED_TRACE(name);
    const Repaired r = RepairAt(digtest::ReadMesh(CasePath(name)), 1.0);
    const auto& s = r.Statistics.Topology;
    std::printf("%-20s %6zu %6zu | %5zu %5zu %4zu %4zu %4zu | %5lld %5lld %5lld\n", name,
      r.Naive.Size(), r.Voxels.Size(), s.ZoneTiles, s.BandVoxels, s.FilledVoxels, s.PinchVoxels,
      s.TopologyVoxels, r.Topology.EulerCharacteristic, r.Topology.B1, r.Topology.B2);
    ASSERT_EQ(r.Mesh.Genus, 0) << r.Mesh.Note;
    EXPECT_EQ(r.Topology.B0, 1);
    EXPECT_EQ(r.Topology.B1, 0);
    EXPECT_EQ(r.Topology.B2, 1);
    EXPECT_EQ(r.Topology.EulerCharacteristic, 2);
    EXPECT_EQ(r.Topology.ComplementComponents, 2);
    const auto brute = digtest::BruteForceTopology(digtest::PointsOf(r.Voxels));
    EXPECT_EQ(brute.EulerCharacteristic, 2);
    EXPECT_EQ(brute.B0, 1);
    EXPECT_EQ(brute.ComplementComponents, 2);
    // Every naive voxel stays.
    EXPECT_EQ(r.Voxels.NaiveVoxels().Keys, r.Naive.Keys);
  }
}

namespace
{
/// One randomized case: a closed mesh, the scale factor, and the mesh's narrowest feature (the
/// thinnest wall, gap, tube or hole of the solid or the space around it) in world units.
struct RandomCase
{
  std::string Name;
  vtkSmartPointer<vtkPolyData> Mesh;
  double ScaleFactor;
  double Feature;
};

/// What a family of cases gave.
struct FamilyTally
{
  int Cases = 0, Resolved = 0, ResolvedRight = 0, Unresolved = 0, UnresolvedRight = 0;
  int BruteForceChecked = 0;
  double SmallestResolvedFeature = 1e300, LargestWrongFeature = 0;
};

/// The smallest feature, in voxels, from which on the topology is asserted (the documented
/// condition of digTopologyRepair.h).
const double ResolvedFeatureVoxels = 4.0;

FamilyTally CheckFamily(const std::string& family, const std::vector<RandomCase>& cases)
{
  FamilyTally tally;
  for (const RandomCase& c : cases)
  {
    SCOPED_TRACE(family + " " + c.Name);
    const digtest::MeshTopology expected = digtest::ComputeMeshTopology(c.Mesh);
    if (expected.Genus < 0 || expected.NonManifoldEdges > 0)
    {
      ADD_FAILURE() << "test mesh is not closed and orientable";
      continue;
    }
    const Repaired r = RepairAt(c.Mesh, c.ScaleFactor);
    const auto& t = r.Topology;
    const bool right = t.B0 == expected.Components && t.B2 == expected.Components &&
      t.B1 == 2 * expected.Genus && t.EulerCharacteristic == expected.EulerCharacteristic &&
      t.ComplementComponents == expected.Components + 1;
    const double feature = c.Feature * c.ScaleFactor;
    ++tally.Cases;
    if (!right)
    {
      tally.LargestWrongFeature = std::max(tally.LargestWrongFeature, feature);
    }
    if (feature >= ResolvedFeatureVoxels)
    {
      ++tally.Resolved;
      tally.ResolvedRight += right ? 1 : 0;
      tally.SmallestResolvedFeature = std::min(tally.SmallestResolvedFeature, feature);
      EXPECT_TRUE(right) << "feature " << feature << " voxels: chi " << t.EulerCharacteristic
                         << " B0 " << t.B0 << " B1 " << t.B1 << " B2 " << t.B2 << ", mesh genus "
                         << expected.Genus << " components " << expected.Components;
      // The filter's own check says the same.
      EXPECT_EQ(dig::MeshTopology::Compare(r.Mesh, t).Preserved, right ? 1 : 0);
      if (r.Voxels.Size() <= 30000)
      {
        const auto brute = digtest::BruteForceTopology(digtest::PointsOf(r.Voxels));
        EXPECT_EQ(brute.EulerCharacteristic, t.EulerCharacteristic);
        EXPECT_EQ(brute.B0, t.B0);
        EXPECT_EQ(brute.ComplementComponents, t.ComplementComponents);
        ++tally.BruteForceChecked;
      }
    }
    else
    {
      ++tally.Unresolved;
      tally.UnresolvedRight += right ? 1 : 0;
      if (!right && std::getenv("DIG_PRINT_UNRESOLVED"))
      {
        std::printf(
          "  unresolved %s: feature %.2f voxels, %zu voxels: chi %lld B0 %lld B1 %lld B2 %lld\n",
          c.Name.c_str(), feature, r.Voxels.Size(), t.EulerCharacteristic, t.B0, t.B1, t.B2);
      }
    }
  }
  std::printf("%-16s %5d cases: %5d resolved (%d right, %d brute-force checked), %4d unresolved "
              "(%d right anyway); smallest resolved feature %.2f voxels, largest wrong %.2f\n",
    family.c_str(), tally.Cases, tally.Resolved, tally.ResolvedRight, tally.BruteForceChecked,
    tally.Unresolved, tally.UnresolvedRight, tally.SmallestResolvedFeature,
    tally.LargestWrongFeature);
  return tally;
}

double Uniform(std::mt19937& random, double lo, double hi)
{
  return std::uniform_real_distribution<double>(lo, hi)(random);
}
} // namespace

TEST(TopologyRepair, RandomConvexPolyhedra)
{
  // Hulls of 6-12 random points in the unit ball, rotated, at ScaleFactor 2-40 (log-uniform),
  // moved by a random sub-voxel offset. A convex solid's narrowest feature is twice its
  // inradius.
  std::mt19937 random(20261215);
  std::vector<RandomCase> cases;
  for (int i = 0; i < 500; ++i)
  {
    const int n = 6 + int(random() % 7);
    std::vector<std::array<double, 3>> points;
    while (int(points.size()) < n)
    {
      const std::array<double, 3> p{ { Uniform(random, -1, 1), Uniform(random, -1, 1),
        Uniform(random, -1, 1) } };
      if (p[0] * p[0] + p[1] * p[1] + p[2] * p[2] <= 1)
      {
        points.push_back(p);
      }
    }
    auto hull = digtest::Rotate(digtest::MakeConvexHull(points), unsigned(random()));
    const double xi = std::exp(Uniform(random, std::log(2.0), std::log(40.0)));
    hull = digtest::Translate(
      hull, Uniform(random, 0, 1) / xi, Uniform(random, 0, 1) / xi, Uniform(random, 0, 1) / xi);
    cases.push_back({ "hull " + std::to_string(i), hull, xi, 2 * digtest::ConvexInradius(hull) });
  }
  const FamilyTally tally = CheckFamily("convex hulls", cases);
  EXPECT_GE(tally.Resolved, 250);
}

TEST(TopologyRepair, RandomPosesOfHandlebodies)
{
  // The torus (tube 0.8, hole 1.2 across) and the genus-2 and genus-3 rows (tube 0.6, hole
  // 0.8), 70 random rotations each, Resolution 24-160, random sub-voxel offsets.
  struct Base
  {
    vtkSmartPointer<vtkPolyData> Mesh;
    double Feature;
    double Longest;
  };
  std::vector<Base> bases = { { digtest::MakeTorus(), 0.8, 2.8 },
    { digtest::MakeMultiTorus(2), 0.6, 3.8 }, { digtest::MakeMultiTorus(3), 0.6, 5.6 } };
  std::mt19937 random(7);
  std::vector<RandomCase> cases;
  for (int i = 0; i < 210; ++i)
  {
    const Base& base = bases[std::size_t(i % 3)];
    auto mesh = digtest::Rotate(base.Mesh, unsigned(random()));
    const double resolution = Uniform(random, 24, 160);
    const double xi = resolution / base.Longest;
    mesh = digtest::Translate(
      mesh, Uniform(random, 0, 1) / xi, Uniform(random, 0, 1) / xi, Uniform(random, 0, 1) / xi);
    cases.push_back({ "genus " + std::to_string(i % 3 + 1) + " case " + std::to_string(i), mesh, xi,
      base.Feature });
  }
  const FamilyTally tally = CheckFamily("handlebodies", cases);
  EXPECT_GE(tally.Resolved, 150);
}

TEST(TopologyRepair, BoxesWithGrooves)
{
  // A 16 x 12 x 10 box with a V-groove of 20-90 degrees, 4 random rotations per angle and
  // ScaleFactor 1-4; its narrowest feature is the wall under the groove (height - depth).
  std::mt19937 random(11);
  std::vector<RandomCase> cases;
  for (int angle = 20; angle <= 90; angle += 5)
  {
    for (int k = 0; k < 4; ++k)
    {
      const double depth = 5.0;
      auto box = digtest::MakeGroovedBox(angle, 16, 12, 10, depth);
      box = digtest::Rotate(box, unsigned(random()));
      const double xi = Uniform(random, 1, 4);
      box = digtest::Translate(
        box, Uniform(random, 0, 1) / xi, Uniform(random, 0, 1) / xi, Uniform(random, 0, 1) / xi);
      cases.push_back({ std::to_string(angle) + " degrees", box, xi, 10 - depth });
    }
  }
  const FamilyTally tally = CheckFamily("grooved boxes", cases);
  EXPECT_EQ(tally.Resolved, tally.Cases);
}

TEST(TopologyRepair, CADLikeBlockShapes)
{
  // Unions of 6-40 unit blocks with a 2-manifold boundary (right angles, sharp edges, some
  // with handles), rotated, with blocks 2-10 voxels wide.
  std::mt19937 random(13);
  std::vector<RandomCase> cases;
  for (int i = 0; i < 120; ++i)
  {
    auto shape = digtest::MakeBlockShape(unsigned(random()), 5, 6 + int(random() % 35));
    shape = digtest::Rotate(shape, unsigned(random()));
    const double xi = Uniform(random, 2, 10);
    shape = digtest::Translate(
      shape, Uniform(random, 0, 1) / xi, Uniform(random, 0, 1) / xi, Uniform(random, 0, 1) / xi);
    cases.push_back({ "blocks " + std::to_string(i), shape, xi, 1.0 });
  }
  const FamilyTally tally = CheckFamily("block shapes", cases);
  EXPECT_GE(tally.Resolved, 80);
}

TEST(TileMask, AgreesWithASetOfVoxelsWhateverItReserves)
{
  // The repair's sparse mask against a std::set: sheets of voxels (what a surface gives) and
  // scattered ones over a wide range, negative coordinates included, with no reservation, one
  // too small, one generous, and one made after half the voxels are in (the table rehashed).
  std::mt19937 random(17);
  using Voxel = std::array<std::int32_t, 3>;
  for (int trial = 0; trial < 24; ++trial)
  {
    std::set<Voxel> oracle;
    const int sheets = 1 + int(random() % 3);
    for (int s = 0; s < sheets; ++s)
    {
      // A tilted plane patch: z = a x + b y + c, one voxel thick.
      const double a = std::uniform_real_distribution<double>(-1, 1)(random);
      const double b = std::uniform_real_distribution<double>(-1, 1)(random);
      const int c = int(random() % 200) - 100, x0 = int(random() % 400) - 200,
                y0 = int(random() % 400) - 200, size = 10 + int(random() % 60);
      for (int x = x0; x < x0 + size; ++x)
      {
        for (int y = y0; y < y0 + size; ++y)
        {
          oracle.insert({ { x, y, int(std::floor(a * x + b * y)) + c } });
        }
      }
    }
    for (int k = 0; k < 300; ++k)
    {
      oracle.insert({ { int(random() % 4000) - 2000, int(random() % 4000) - 2000,
        int(random() % 4000) - 2000 } });
    }
    const std::vector<Voxel> voxels(oracle.begin(), oracle.end());
    const int mode = trial % 4;
    dig::TileMask mask;
    if (mode == 1)
    {
      mask.Reserve(3);
    }
    else if (mode == 2)
    {
      mask.Reserve(voxels.size());
    }
    for (std::size_t i = 0; i < voxels.size(); ++i)
    {
      if (mode == 3 && i == voxels.size() / 2)
      {
        mask.Reserve(voxels.size() / 4);
      }
      mask.Set(voxels[i][0], voxels[i][1], voxels[i][2]);
    }
    std::set<Voxel> tiles;
    for (const Voxel& v : voxels)
    {
      tiles.insert(dig::TileMask::TileOf(v[0], v[1], v[2]));
    }
    ASSERT_EQ(mask.NumberOfTiles(), tiles.size()) << "trial " << trial;
    for (const Voxel& t : tiles)
    {
      const std::int32_t index = mask.Find(t);
      ASSERT_NE(index, dig::TileMask::Absent) << "trial " << trial;
      EXPECT_EQ(mask.TileCoordinates(index), t);
    }
    mask.CacheNeighbors();
    for (int probe = 0; probe < 2000; ++probe)
    {
      // Around a member (its neighborhood against the set) and anywhere.
      const Voxel& near = voxels[random() % voxels.size()];
      const Voxel p = probe % 2 == 0
        ? near
        : Voxel{ { int(random() % 4200) - 2100, int(random() % 4200) - 2100,
            int(random() % 4200) - 2100 } };
      EXPECT_EQ(mask.Contains(p[0], p[1], p[2]), oracle.count(p) == 1);
      if (probe % 2 == 0)
      {
        std::uint32_t expected = 0;
        for (int k = 0; k < 27; ++k)
        {
          const Voxel q{ { p[0] + k % 3 - 1, p[1] + (k / 3) % 3 - 1, p[2] + k / 9 - 1 } };
          expected |= oracle.count(q) ? (1u << k) : 0u;
        }
        const std::int32_t tile = mask.Find(dig::TileMask::TileOf(p[0], p[1], p[2]));
        EXPECT_EQ(mask.Neighborhood(tile, p[0], p[1], p[2]), expected) << "trial " << trial;
      }
    }
    for (std::size_t i = 0; i < voxels.size(); i += 3)
    {
      mask.Clear(voxels[i][0], voxels[i][1], voxels[i][2]);
      EXPECT_FALSE(mask.Contains(voxels[i][0], voxels[i][1], voxels[i][2]));
    }
  }
}
