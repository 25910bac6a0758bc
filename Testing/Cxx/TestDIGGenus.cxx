// SPDX-License-Identifier: BSD-3-Clause
// The genus read from the DIGs against the voxel set's own (B1 / 2 from VoxelTopology), from
// every seed: shapes whose handles are close together or aligned with the level sets, under
// random rotations, at Resolution 64, 128 and 192, from 16 seeds each (the six extreme voxels,
// voxels on a handle or between handles, random voxels). At Tau 1 and 2 the two must be equal
// on every closed separating voxel set; at Tau 5 and 10 the DIG genus must not be above.
#include "digHandleShapes.h"
#include "digTestChain.h"
#include "digTestMeshes.h"
#include "vtkDIGExtract.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <map>

namespace
{
constexpr int Taus[] = { 1, 2, 5, 10 };

struct Tally
{
  int Cases = 0; ///< (voxel set, seed, tau) with a known voxel genus
  int Equal = 0;
  int Above = 0;
  int Below = 0;
  int UnknownVoxelGenus = 0; ///< voxel sets that are not closed shells: not acceptance cases
  int MeshDisagrees = 0;     ///< voxel genus differs from the mesh's (Agrees 0)
  int NodeGenusCases = 0;    ///< Tau <= 2 cases where the cycle rank alone is short
};

void SweepShape(const digtest::HandleShape& base, const std::vector<unsigned>& rotations)
{
  std::map<int, Tally> tally;
  std::printf("%-13s %5s %4s %-16s | %6s %4s | %s\n", "shape", "turn", "res", "seed", "voxelG",
    "mesh", "genus at tau 1 2 5 10 (cycle rank + node genus at tau 1)");
  for (unsigned rotation : rotations)
  {
    const digtest::HandleShape shape = digtest::Rotated(base, rotation);
    for (int resolution : { 64, 128, 192 })
    {
      const auto voxels = digtest::Repaired(shape.Mesh, resolution);
      const auto seeds =
        digtest::SeedVoxels(voxels, shape.SeedPoints, 16, rotation * 1000u + unsigned(resolution));
      ASSERT_GE(seeds.size(), 16u);
      for (const auto& seed : seeds)
      {
        std::string genera;
        long long voxelGenus = -2, cycleRank = 0, nodeGenus = 0;
        int agrees = 1;
        for (int tau : Taus)
        {
          const digtest::ChainRun run = digtest::Extract(voxels, seed, tau, {},
            [](vtkDIGExtract* extract) { extract->ComputeHandleLoopsOff(); });
          const long long genus = run.Value("Genus");
          voxelGenus = run.Value("VoxelGenus");
          agrees = std::min(agrees, int(run.Value("Agrees")));
          if (tau == 1)
          {
            cycleRank = run.Value("LevelGraphCycleRank");
            nodeGenus = run.Value("NodeGenus");
          }
          genera += " " + std::to_string(genus);
          Tally& t = tally[tau];
          if (voxelGenus < 0)
          {
            ++t.UnknownVoxelGenus;
            EXPECT_EQ(genus, -1) << "a genus printed where the voxel set has none";
            continue;
          }
          ++t.Cases;
          t.Equal += genus == voxelGenus;
          t.Above += genus > voxelGenus;
          t.Below += genus < voxelGenus;
          t.MeshDisagrees += run.Value("Agrees") == 0;
          t.NodeGenusCases += tau <= 2 && run.Value("NodeGenus") > 0;
          const std::string where = shape.Name + " turn " + std::to_string(rotation) + " res " +
            std::to_string(resolution) + " seed " + digtest::Format(seed) + " tau " +
            std::to_string(tau);
          if (tau <= 2)
          {
            EXPECT_EQ(genus, voxelGenus) << where;
          }
          else
          {
            EXPECT_LE(genus, voxelGenus) << where;
          }
        }
        std::printf("%-13s %5u %4d %-16s | %6lld %4s |%s (%lld + %lld)\n", shape.Name.c_str(),
          rotation, resolution, digtest::Format(seed).c_str(), voxelGenus,
          agrees == 1     ? "="
            : agrees == 0 ? "DIFF"
                          : "?",
          genera.c_str(), cycleRank, nodeGenus);
      }
    }
  }
  for (const auto& entry : tally)
  {
    const Tally& t = entry.second;
    std::printf("SUMMARY %-13s tau %2d: %d cases, DIG genus = voxel genus in %d, above %d, below "
                "%d; voxel genus unknown %d; voxel genus != mesh genus %d; cycle rank short "
                "(node genus) %d\n",
      base.Name.c_str(), entry.first, t.Cases, t.Equal, t.Above, t.Below, t.UnknownVoxelGenus,
      t.MeshDisagrees, t.NodeGenusCases);
  }
}

const std::vector<unsigned> Rotations = { 11, 23, 37 };
} // namespace

TEST(DIGGenus, TwoHandlesSideBySide)
{
  SweepShape(digtest::MakeTwoHandlesSideBySide(), Rotations);
}

TEST(DIGGenus, DoubleTorusWithBothHolesEquidistant)
{
  // Unturned as well: the seed points on the plane x = 0 are then equidistant from both holes.
  std::vector<unsigned> rotations = Rotations;
  rotations.insert(rotations.begin(), 0u);
  SweepShape(digtest::MakeDoubleTorus(), rotations);
}

TEST(DIGGenus, GenusThreePretzel)
{
  SweepShape(digtest::MakePretzel(), Rotations);
}

TEST(DIGGenus, GenusFourWithHandlesOfDifferentSizes)
{
  SweepShape(digtest::MakeGenusFourBody(), Rotations);
}

TEST(DIGGenus, MugWithAShortThickHandle)
{
  SweepShape(digtest::MakeShortHandleMug(), Rotations);
}
