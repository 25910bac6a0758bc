// SPDX-License-Identifier: BSD-3-Clause
// GracefulRepair: the repaired voxel set of a closed mesh is separating and has the mesh's
// topology (checked by VoxelTopology), Steiner voxels meet their triangles, jumps are joined.
#include "digGracefulRepair.h"
#include "digMeshInput.h"
#include "digMeshTopology.h"
#include "digNames.h"
#include "digPipelineHelpers.h"
#include "digTestChain.h"
#include "digTestErrors.h"
#include "digTestMeshes.h"
#include "digTriangleSoup.h"
#include "digVoxelDataIO.h"
#include "digVoxelSet.h"
#include "digVoxelTopology.h"
#include "vtkGracefulRepair.h"
#include "vtkNaiveVoxelize.h"
#include "vtkVoxelTopology.h"

#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkTable.h>
#include <vtkVariant.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>

namespace
{
struct Chain
{
  vtkSmartPointer<vtkDataSet> Naive;
  vtkSmartPointer<vtkDataSet> Repaired;
  dig::VoxelSet NaiveVoxels, RepairedVoxels;
  double ScaleFactor = 0;
};

/// NaiveVoxelize -> GracefulRepair, both outputs and their voxels.
Chain Voxelize(vtkPolyData* mesh, int resolution, bool repairJumps = true, bool closeTunnels = true)
{
  digtest::ChainSettings settings;
  settings.Last = digtest::ChainStage::GracefulRepair;
  settings.Resolution = resolution;
  settings.ConfigureRepair = [&](vtkGracefulRepair* repair) {
    repair->SetRepairJumps(repairJumps);
    repair->SetCloseTunnels(closeTunnels);
  };
  const digtest::ChainRun run = digtest::RunChain(mesh, settings);
  Chain chain;
  chain.Naive = run.Naive;
  chain.Repaired = run.Voxels;
  std::string error;
  EXPECT_TRUE(dig::ReadVoxelSet(chain.Naive, chain.NaiveVoxels, chain.ScaleFactor, error)) << error;
  EXPECT_TRUE(dig::ReadVoxelSet(chain.Repaired, chain.RepairedVoxels, chain.ScaleFactor, error))
    << error;
  return chain;
}

bool Adjacent26(const std::array<std::int64_t, 3>& a, const std::array<std::int64_t, 3>& b)
{
  return std::abs(a[0] - b[0]) <= 1 && std::abs(a[1] - b[1]) <= 1 && std::abs(a[2] - b[2]) <= 1;
}

dig::VoxelKey Key(const std::array<std::int64_t, 3>& c)
{
  return dig::PackVoxel(std::int32_t(c[0]), std::int32_t(c[1]), std::int32_t(c[2]));
}
} // namespace

TEST(GracefulRepair, RepairedClosedMeshesHaveTheirGenusAndSeparate)
{
  std::printf("%-18s %4s | %8s %6s %6s %6s | %8s %7s %7s %6s %4s %4s %4s\n", "mesh", "res", "naive",
    "chi", "B1", "leaks", "steiner", "%jump", "%topo", "chi", "B0", "B1", "B2");
  double worstTopologyShare = 0.0;
  for (const auto& known : digtest::KnownGenusMeshes())
  {
    const digtest::MeshTopology meshTopology = digtest::ComputeMeshTopology(known.Mesh);
    ASSERT_EQ(meshTopology.Genus, known.Genus) << known.Name;
    for (unsigned rotation = 0; rotation <= 3; ++rotation)
    {
      vtkSmartPointer<vtkPolyData> mesh =
        rotation == 0 ? known.Mesh : digtest::Rotate(known.Mesh, 100 + rotation);
      for (int resolution : { 64, 128 })
      {
        const std::string name = known.Name + (rotation ? "-rot" + std::to_string(rotation) : "");
        SCOPED_TRACE(name + " at resolution " + std::to_string(resolution));
        const Chain chain = Voxelize(mesh, resolution);
        const dig::VoxelTopologyResult naive = dig::VoxelTopology().Compute(chain.NaiveVoxels);
        const dig::VoxelTopologyResult repaired =
          dig::VoxelTopology().Compute(chain.RepairedVoxels);
        const double naiveCount = double(chain.NaiveVoxels.Size());
        const double jumpShare =
          dig::GetFieldValue(chain.Repaired, "NumberOfJumpSteinerVoxels", -1) / naiveCount;
        const double topologyShare =
          dig::GetFieldValue(chain.Repaired, "NumberOfTopologySteinerVoxels", -1) / naiveCount;
        worstTopologyShare = std::max(worstTopologyShare, topologyShare);
        std::printf(
          "%-18s %4d | %8zu %6lld %6lld %6s | %8zu %6.2f%% %6.2f%% %6lld %4lld %4lld %4lld\n",
          name.c_str(), resolution, chain.NaiveVoxels.Size(), naive.EulerCharacteristic, naive.B1,
          naive.IsSeparating ? "no" : "yes", chain.RepairedVoxels.Size() - chain.NaiveVoxels.Size(),
          100 * jumpShare, 100 * topologyShare, repaired.EulerCharacteristic, repaired.B0,
          repaired.B1, repaired.B2);

        // Separating: one closed surface leaves exactly two 6-components of the complement.
        EXPECT_EQ(repaired.ComplementComponents, meshTopology.Components + 1);
        EXPECT_EQ(repaired.B0, meshTopology.Components);
        EXPECT_EQ(repaired.EulerCharacteristic, 2 - 2 * known.Genus);
        EXPECT_EQ(repaired.B1, 2 * known.Genus);
        EXPECT_EQ(repaired.Genus, known.Genus);
        // The repair keeps every naive voxel and adds Steiner voxels only.
        EXPECT_EQ(chain.RepairedVoxels.NaiveVoxels().Keys, chain.NaiveVoxels.Keys);
        EXPECT_EQ(dig::GetFieldValue(chain.Repaired, "NumberOfJumpSteinerVoxels", -1),
          double(chain.RepairedVoxels.CountLabel(dig::SteinerLabel)));
        EXPECT_EQ(dig::GetFieldValue(chain.Repaired, "NumberOfTopologySteinerVoxels", -1),
          double(chain.RepairedVoxels.CountLabel(dig::TopologySteinerLabel)));
        EXPECT_EQ(dig::GetFieldValue(chain.Repaired, "NumberOfSteinerVoxels", -1),
          double(chain.RepairedVoxels.Size() - chain.NaiveVoxels.Size()));
        // The filter's own check agrees.
        EXPECT_EQ(dig::GetFieldValue(chain.Repaired, dig::names::TopologyPreserved, -2), 1);
        // The topology voxels are few (the jump voxels are fixed by the planes' normals).
        EXPECT_LE(topologyShare, 0.05);
      }
    }
  }
  std::printf(
    "largest topology-voxel share: %.2f%% of the naive voxels\n", 100 * worstTopologyShare);
}

TEST(GracefulRepair, EveryPathGivesTheSameSetAndTheJumpRuleHolds)
{
  // Reference for the naive and jump voxels: every triangle's naive voxels and jump voxels,
  // naive before jump and then the lowest triangle id winning per voxel, in a std::map.
  // GracefulRepairer::Execute, the filter on NaiveVoxelize's output (naive voxels taken from
  // its input by MeshFingerprint) and the filter on an input without the fingerprint (naive
  // voxels recomputed and compared) must all give this surface, and the same topology voxels.
  using Winner = std::array<std::int64_t, 3>; // label, triangle id, axis
  for (const auto& known : digtest::KnownGenusMeshes())
  {
    for (unsigned rotation : { 0u, 2u })
    {
      vtkSmartPointer<vtkPolyData> mesh =
        rotation == 0 ? known.Mesh : digtest::Rotate(known.Mesh, 100 + rotation);
      SCOPED_TRACE(known.Name + " rotation " + std::to_string(rotation));
      const Chain chain = Voxelize(mesh, 64);
      dig::TriangleSoup soup;
      dig::SoupReport report;
      dig::BuildTriangleSoup(mesh, chain.ScaleFactor, soup, report);
      std::map<dig::VoxelKey, Winner> reference;
      auto offer = [&reference](const std::array<std::int64_t, 3>& c, Winner w) {
        auto it = reference.emplace(Key(c), w).first;
        it->second = std::min(it->second, w);
      };
      std::vector<std::int32_t> scratch;
      std::size_t jumps = 0;
      for (std::size_t t = 0; t < soup.Size(); ++t)
      {
        const dig::CanonicalTriangle triangle = soup.Triangle(t);
        const std::int64_t id = std::int64_t(t), axis = triangle.FunctionalAxis;
        triangle.ForEachNaiveVoxel([&](const std::array<std::int64_t, 3>& c) {
          offer(c, { dig::NaiveLabel, id, axis });
        });
        dig::GracefulRepairer::ForEachJump(triangle, scratch,
          [&](const std::array<std::int64_t, 3>& steiner, const std::array<std::int64_t, 3>&,
            const std::array<std::int64_t, 3>&) {
            offer(steiner, { dig::SteinerLabel, id, axis });
            ++jumps;
          });
      }
      dig::VoxelSet expected;
      std::size_t naive = 0;
      for (const auto& entry : reference)
      {
        const Winner& w = entry.second;
        naive += w[0] == dig::NaiveLabel ? 1 : 0;
        expected.PushBack(entry.first, std::uint8_t(w[0]), std::int32_t(w[1]), std::uint8_t(w[2]));
      }

      dig::VoxelSet direct;
      dig::GracefulRepairStatistics statistics;
      ASSERT_TRUE(dig::GracefulRepairer().Execute(soup, direct, statistics));
      EXPECT_EQ(statistics.NaiveVoxels, naive);
      EXPECT_EQ(statistics.JumpSteinerVoxels, expected.Size() - naive);
      EXPECT_EQ(statistics.Jumps, jumps);
      EXPECT_EQ(statistics.TopologySteinerVoxels(), direct.CountLabel(dig::TopologySteinerLabel));
      dig::VoxelSet surface;
      for (std::size_t i = 0; i < direct.Size(); ++i)
      {
        if (direct.Labels[i] != dig::TopologySteinerLabel)
        {
          surface.PushBack(direct.Keys[i], direct.Labels[i], direct.TriangleIds[i], direct.Axes[i]);
        }
      }
      EXPECT_EQ(surface.Keys, expected.Keys);
      EXPECT_EQ(surface.Labels, expected.Labels);
      EXPECT_EQ(surface.TriangleIds, expected.TriangleIds);
      EXPECT_EQ(surface.Axes, expected.Axes);

      vtkNew<vtkImageData> unnamed;
      unnamed->DeepCopy(chain.Naive);
      unnamed->GetFieldData()->RemoveArray(dig::names::MeshFingerprint);
      vtkNew<vtkGracefulRepair> repair;
      repair->SetInputData(unnamed);
      repair->SetSourceData(mesh);
      repair->Update();
      dig::VoxelSet recomputed;
      double xi = 0;
      std::string error;
      ASSERT_TRUE(dig::ReadVoxelSet(repair->GetImageDataOutput(), recomputed, xi, error)) << error;
      for (const dig::VoxelSet* actual :
        std::vector<const dig::VoxelSet*>{ &chain.RepairedVoxels, &recomputed })
      {
        EXPECT_EQ(actual->Keys, direct.Keys);
        EXPECT_EQ(actual->Labels, direct.Labels);
        EXPECT_EQ(actual->TriangleIds, direct.TriangleIds);
        EXPECT_EQ(actual->Axes, direct.Axes);
      }

      // The repaired set given as the naive one: its Steiner voxels are dropped (also where a
      // jump falls on one) and made again, so the repair gives the same set.
      dig::VoxelSet again;
      dig::GracefulRepairStatistics againStatistics;
      ASSERT_TRUE(dig::GracefulRepairer().Repair(soup, direct, again, againStatistics));
      EXPECT_EQ(againStatistics.NaiveVoxels, naive);
      EXPECT_EQ(againStatistics.JumpSteinerVoxels, statistics.JumpSteinerVoxels);
      EXPECT_EQ(again.Keys, direct.Keys);
      EXPECT_EQ(again.Labels, direct.Labels);
      EXPECT_EQ(again.TriangleIds, direct.TriangleIds);
      EXPECT_EQ(again.Axes, direct.Axes);
    }
  }
}

TEST(GracefulRepair, SteinerVoxelsStayInTheirBands)
{
  // A jump voxel's cube meets the triangle that caused it; a topology voxel lies within the
  // band the repair documents: its cube grown to half size TopologyBand meets the mesh.
  // Checked with the test's own triangle/box overlap, not the filter's.
  const double TopologyBand = 1.5;
  for (const auto& known : digtest::KnownGenusMeshes())
  {
    std::size_t steinerOverSeeds = 0;
    for (unsigned seed : { 7u, 8u, 9u })
    {
      auto mesh = digtest::Rotate(known.Mesh, seed);
      const Chain chain = Voxelize(mesh, 96);
      dig::TriangleSoup soup;
      dig::SoupReport report;
      dig::BuildTriangleSoup(mesh, chain.ScaleFactor, soup, report);
      std::size_t steiner = 0;
      double farthest = 0.0; // the smallest half size that reaches the mesh, worst voxel
      for (std::size_t i = 0; i < chain.RepairedVoxels.Size(); ++i)
      {
        const std::uint8_t label = chain.RepairedVoxels.Labels[i];
        if (label == dig::NaiveLabel)
        {
          continue;
        }
        ++steiner;
        const auto c = dig::UnpackVoxel(chain.RepairedVoxels.Keys[i]);
        const double centre[3] = { double(c[0]), double(c[1]), double(c[2]) };
        auto meets = [&](std::size_t t, double half) {
          const auto& ids = soup.Triangles[t];
          return digtest::TriangleBoxOverlap(soup.Points[ids[0]].data(), soup.Points[ids[1]].data(),
            soup.Points[ids[2]].data(), centre, half, 1e-9);
        };
        if (label == dig::SteinerLabel)
        {
          ASSERT_TRUE(meets(std::size_t(chain.RepairedVoxels.TriangleIds[i]), 0.5))
            << known.Name << ": jump voxel (" << c[0] << ", " << c[1] << ", " << c[2]
            << ") does not meet triangle " << chain.RepairedVoxels.TriangleIds[i];
          continue;
        }
        ASSERT_EQ(label, dig::TopologySteinerLabel);
        double lo = 0.0, hi = 8.0;
        for (int step = 0; step < 20; ++step)
        {
          const double mid = 0.5 * (lo + hi);
          bool any = false;
          for (std::size_t t = 0; t < soup.Size() && !any; ++t)
          {
            any = meets(t, mid);
          }
          (any ? hi : lo) = mid;
        }
        farthest = std::max(farthest, hi);
        ASSERT_LE(hi, TopologyBand) << known.Name << ": topology voxel (" << c[0] << ", " << c[1]
                                    << ", " << c[2] << ") is outside the band";
      }
      std::printf("%-12s seed %u: %zu Steiner voxels, topology voxels reach the mesh within %.3f\n",
        known.Name.c_str(), seed, steiner, farthest);
      steinerOverSeeds += steiner;
    }
    EXPECT_GT(steinerOverSeeds, 0u) << known.Name;
  }
}

TEST(GracefulRepair, DiagonalNeighborsInsideATriangleAreJoined)
{
  for (const auto& known : digtest::KnownGenusMeshes())
  {
    for (unsigned seed : { 3u, 5u })
    {
      auto mesh = digtest::Rotate(known.Mesh, seed);
      const Chain chain = Voxelize(mesh, 128);
      dig::VoxelIndex index;
      index.Build(chain.RepairedVoxels.Keys);
      dig::TriangleSoup soup;
      dig::SoupReport report;
      dig::BuildTriangleSoup(mesh, chain.ScaleFactor, soup, report);
      std::size_t pairs = 0, joinedBySteiner = 0, joinedByNaive = 0;
      std::vector<std::int32_t> scratch;
      for (std::size_t t = 0; t < soup.Size(); ++t)
      {
        const dig::CanonicalTriangle triangle = soup.Triangle(t);
        const int w = triangle.FunctionalAxis;
        const auto axes = dig::PlaneAxes(w);
        std::map<std::pair<std::int64_t, std::int64_t>, std::array<std::int64_t, 3>> columns;
        triangle.ForEachNaiveVoxel([&](const std::array<std::int64_t, 3>& c) {
          columns[{ c[axes[0]], c[axes[1]] }] = c;
        });
        for (const auto& entry : columns)
        {
          for (int dv : { -1, 1 })
          {
            auto other = columns.find({ entry.first.first + 1, entry.first.second + dv });
            if (other == columns.end())
            {
              continue;
            }
            ++pairs;
            const auto& p = entry.second;
            const auto& q = other->second;
            if (Adjacent26(p, q))
            {
              continue;
            }
            // A jump: the voxel the rule picks joins p and q in the output. It is a Steiner
            // voxel unless a neighboring triangle has a naive voxel at that very place.
            bool found = false;
            std::array<std::int64_t, 3> picked{};
            dig::GracefulRepairer::ForEachJump(triangle, scratch,
              [&](const std::array<std::int64_t, 3>& s, const std::array<std::int64_t, 3>& a,
                const std::array<std::int64_t, 3>& b) {
                if (a == p && b == q)
                {
                  found = true;
                  picked = s;
                }
              });
            ASSERT_TRUE(found) << known.Name << " triangle " << t
                               << ": jump not found by the repair";
            ASSERT_TRUE(Adjacent26(picked, p) && Adjacent26(picked, q));
            const std::int64_t at =
              index.Find(std::int32_t(picked[0]), std::int32_t(picked[1]), std::int32_t(picked[2]));
            ASSERT_GE(at, 0) << known.Name << " triangle " << t << ": jump not joined";
            if (chain.RepairedVoxels.Labels[std::size_t(at)] == dig::SteinerLabel)
            {
              ++joinedBySteiner;
            }
            else
            {
              ++joinedByNaive;
              ASSERT_NE(chain.RepairedVoxels.TriangleIds[std::size_t(at)], std::int32_t(t));
            }
          }
        }
      }
      EXPECT_GT(pairs, 0u);
      std::printf("%-12s seed %u: %zu diagonal pairs; jumps joined by a Steiner voxel %zu, by a "
                  "naive voxel of another triangle %zu\n",
        known.Name.c_str(), seed, pairs, joinedBySteiner, joinedByNaive);
    }
  }
}

TEST(GracefulRepair, OptionsSelectTheCauses)
{
  auto mesh = digtest::Rotate(digtest::MakeIcosahedron(), 2);
  const Chain none = Voxelize(mesh, 64, false, false);
  EXPECT_EQ(none.RepairedVoxels.Keys, none.NaiveVoxels.Keys);
  EXPECT_EQ(dig::GetFieldValue(none.Repaired, "NumberOfSteinerVoxels", -1), 0);
  const Chain jumps = Voxelize(mesh, 64, true, false);
  EXPECT_GT(dig::GetFieldValue(jumps.Repaired, "NumberOfJumps", -1), 0);
  EXPECT_EQ(dig::GetFieldValue(jumps.Repaired, "NumberOfTopologySteinerVoxels", -1), 0);
  EXPECT_GT(dig::GetFieldValue(jumps.Repaired, "NumberOfJumpSteinerVoxels", -1), 0);
  const Chain topology = Voxelize(mesh, 64, false, true);
  EXPECT_EQ(dig::GetFieldValue(topology.Repaired, "NumberOfJumpSteinerVoxels", -1), 0);
  EXPECT_GT(dig::GetFieldValue(topology.Repaired, "NumberOfTopologySteinerVoxels", -1), 0);
}

TEST(GracefulRepair, JumpOfAHandWorkedTriangleGetsTheSteinerVoxelNearerThePlane)
{
  // Plane x + y + z = 6 (functional axis x by the tie rule). Columns (y, z) and (y+1, z+1)
  // have x = 6 - y - z and 4 - y - z: every such diagonal pair is a jump whose Steiner voxel
  // sits at the middle height on one of the two columns; both are exactly 1 from the plane,
  // so the tie rule picks the column of p (lower y).
  dig::TriangleSoup soup;
  soup.Points = { { { 6, 0, 0 } }, { { 0, 6, 0 } }, { { 0, 0, 6 } } };
  soup.Triangles = { { { 0, 1, 2 } } };
  dig::GracefulRepairer repairer;
  repairer.CloseTunnels = false;
  dig::VoxelSet voxels;
  dig::GracefulRepairStatistics statistics;
  ASSERT_TRUE(repairer.Execute(soup, voxels, statistics));
  // 28 columns; diagonal (+1, +1) pairs inside y + z <= 6: y + z <= 4 -> 15 jumps.
  EXPECT_EQ(statistics.NaiveVoxels, 28u);
  EXPECT_EQ(statistics.Jumps, 15u);
  EXPECT_EQ(statistics.JumpSteinerVoxels, 15u);
  dig::VoxelIndex index;
  index.Build(voxels.Keys);
  for (int y = 0; y <= 6; ++y)
  {
    for (int z = 0; y + z <= 4; ++z)
    {
      const std::int64_t at = index.Find(6 - y - z - 1, y, z);
      ASSERT_GE(at, 0) << "Steiner voxel on column (" << y << ", " << z << ")";
      EXPECT_EQ(voxels.Labels[std::size_t(at)], dig::SteinerLabel);
    }
  }
}

TEST(GracefulRepairBadInput, MeshThatDoesNotBelongToTheImage)
{
  vtkNew<vtkNaiveVoxelize> voxelize;
  voxelize->SetInputData(digtest::MakeSphere(2000));
  vtkNew<vtkGracefulRepair> repair;
  vtkNew<digtest::MessageCapture> capture;
  capture->Watch(repair);
  repair->SetInputConnection(voxelize->GetOutputPort());
  repair->SetSourceData(digtest::MakeTorus());
  repair->Update();
  EXPECT_NE(capture->Errors.find("do not belong together"), std::string::npos) << capture->Errors;
  EXPECT_EQ(repair->GetImageDataOutput()->GetNumberOfCells(), 0);
}

TEST(GracefulRepairBadInput, MeshThatDoesNotBelongToAnImageWithoutFingerprint)
{
  // Without NaiveVoxelize's MeshFingerprint, the mesh is voxelized again and compared.
  vtkNew<vtkNaiveVoxelize> voxelize;
  voxelize->SetInputData(digtest::MakeSphere(2000));
  voxelize->Update();
  vtkNew<vtkImageData> unnamed;
  unnamed->DeepCopy(voxelize->GetImageDataOutput());
  unnamed->GetFieldData()->RemoveArray(dig::names::MeshFingerprint);
  vtkNew<vtkGracefulRepair> repair;
  vtkNew<digtest::MessageCapture> capture;
  capture->Watch(repair);
  repair->SetInputData(unnamed);
  repair->SetSourceData(digtest::MakeTorus());
  repair->Update();
  EXPECT_NE(capture->Errors.find("(different voxels)"), std::string::npos) << capture->Errors;
  EXPECT_EQ(repair->GetImageDataOutput()->GetNumberOfCells(), 0);
}

TEST(GracefulRepairBadInput, ImageThatIsNotAVoxelImage)
{
  vtkNew<vtkImageData> plain;
  plain->SetDimensions(4, 4, 4);
  vtkNew<vtkGracefulRepair> repair;
  vtkNew<digtest::MessageCapture> capture;
  capture->Watch(repair);
  repair->SetInputData(plain);
  repair->SetSourceData(digtest::MakeSphere(500));
  repair->Update();
  EXPECT_NE(capture->Errors.find("ScaleFactor"), std::string::npos) << capture->Errors;
  EXPECT_EQ(repair->GetImageDataOutput()->GetNumberOfCells(), 0);
}

TEST(VoxelTopologyFilter, TableOfARepairedTorus)
{
  const vtkSmartPointer<vtkImageData> repaired = digtest::Repaired(digtest::MakeTorus(), 64);
  vtkNew<vtkVoxelTopology> topology;
  topology->SetInputData(repaired);
  topology->Update();
  vtkTable* table = topology->GetOutput();
  ASSERT_EQ(table->GetNumberOfRows(), 1);
  EXPECT_EQ(table->GetValueByName(0, "EulerCharacteristic").ToInt(), 0);
  EXPECT_EQ(table->GetValueByName(0, "B0").ToInt(), 1);
  EXPECT_EQ(table->GetValueByName(0, "B1").ToInt(), 2);
  EXPECT_EQ(table->GetValueByName(0, "B2").ToInt(), 1);
  EXPECT_EQ(table->GetValueByName(0, "Genus").ToInt(), 1);
  EXPECT_EQ(table->GetValueByName(0, "IsSeparating").ToInt(), 1);
  // The mesh's own topology beside it, and the comparison.
  EXPECT_EQ(table->GetValueByName(0, "MeshGenus").ToInt(), 1);
  EXPECT_EQ(table->GetValueByName(0, "MeshEulerCharacteristic").ToInt(), 0);
  EXPECT_EQ(table->GetValueByName(0, "TopologyPreserved").ToInt(), 1);
  // Naive only: the same image read with Labels = naive leaks.
  topology->SetDomain(vtkVoxelTopology::NAIVE_ONLY);
  topology->Update();
  EXPECT_LT(table->GetValueByName(0, "NumberOfVoxels").ToInt(),
    int(dig::GetFieldValue(repaired, "NumberOfVoxels", 0)));
  // The naive set leaks: not the mesh's topology, and the note says what differs.
  EXPECT_EQ(table->GetValueByName(0, "TopologyPreserved").ToInt(), 0);
  EXPECT_NE(
    table->GetValueByName(0, "TopologyPreservedNote").ToString().find("where the mesh gives"),
    std::string::npos);
}

TEST(GracefulRepair, ReportsWhetherTheMeshTopologyIsPreserved)
{
  auto run = [](vtkPolyData* mesh, int resolution, digtest::MessageCapture* capture) {
    digtest::ChainSettings settings;
    settings.Last = digtest::ChainStage::GracefulRepair;
    settings.Resolution = resolution;
    settings.Capture = capture;
    return digtest::RunChain(mesh, settings).Voxels;
  };
  // Resolved: preserved, no warning.
  {
    vtkNew<digtest::MessageCapture> capture;
    auto out = run(digtest::Rotate(digtest::MakeMultiTorus(2), 3), 96, capture);
    EXPECT_EQ(dig::GetFieldValue(out, dig::names::TopologyPreserved, -2), 1);
    EXPECT_EQ(dig::GetFieldValue(out, dig::names::MeshGenus, -2), 2);
    EXPECT_EQ(capture->Warnings, "");
  }
  // A genus-2 row at Resolution 12: its 0.6-wide tubes span 1.9 voxels, the holes close. Not
  // preserved, and the warning gives the numbers.
  {
    vtkNew<digtest::MessageCapture> capture;
    auto out = run(digtest::MakeMultiTorus(2), 12, capture);
    EXPECT_EQ(dig::GetFieldValue(out, dig::names::TopologyPreserved, -2), 0);
    const std::string note = dig::GetFieldString(out, dig::names::TopologyPreservedNote);
    EXPECT_NE(note.find("where the mesh gives"), std::string::npos) << note;
    EXPECT_NE(capture->Warnings.find("does not have the mesh's topology"), std::string::npos)
      << capture->Warnings;
    EXPECT_NE(capture->Warnings.find(note), std::string::npos) << capture->Warnings;
  }
  // An open mesh: unknown, and the note says why.
  {
    vtkNew<digtest::MessageCapture> capture;
    // A cube without the two triangles of one face square.
    vtkNew<vtkPolyData> cut;
    cut->DeepCopy(digtest::MakeCube(2));
    cut->BuildLinks();
    cut->DeleteCell(0);
    cut->DeleteCell(1);
    cut->RemoveDeletedCells();
    auto out = run(cut, 32, capture);
    EXPECT_EQ(dig::GetFieldValue(out, dig::names::TopologyPreserved, -2), -1);
    EXPECT_NE(
      dig::GetFieldString(out, dig::names::TopologyPreservedNote).find("open"), std::string::npos);
  }
}

TEST(MeshFingerprint, SameOnOneAndTwoThreadsAndChangedByAnyWord)
{
  // Large enough for several of Fingerprint's fixed chunks (65536 words): 150k triangles.
  dig::TriangleSoup soup;
  for (int i = 0; i < 80000; ++i)
  {
    soup.Points.push_back({ { 0.5 * i, 0.25 * (i % 97), -0.125 * (i % 13) } });
  }
  for (int t = 0; t < 150000; ++t)
  {
    soup.Triangles.push_back({ { t % 80000, (7 * t + 1) % 80000, (13 * t + 2) % 80000 } });
  }
  const int threadsBefore = vtkSMPTools::GetEstimatedNumberOfThreads();
  vtkSMPTools::Initialize(1);
  const std::uint64_t one = dig::Fingerprint(soup);
  vtkSMPTools::Initialize(2);
  const std::uint64_t two = dig::Fingerprint(soup);
  vtkSMPTools::Initialize(threadsBefore);
  EXPECT_EQ(one, two);
  // One bit of one coordinate, one id, in the first, a middle and the last chunk.
  int changed = 0;
  for (std::size_t p : { std::size_t(0), std::size_t(40000), std::size_t(79999) })
  {
    dig::TriangleSoup other = soup;
    other.Points[p][1] = std::nextafter(other.Points[p][1], 1e9);
    changed += dig::Fingerprint(other) != one ? 1 : 0;
  }
  for (std::size_t t : { std::size_t(0), std::size_t(70000), std::size_t(149999) })
  {
    dig::TriangleSoup other = soup;
    other.Triangles[t][2] = (other.Triangles[t][2] + 1) % 80000;
    changed += dig::Fingerprint(other) != one ? 1 : 0;
  }
  // Swapping two points moves words between lanes and chunks.
  dig::TriangleSoup swapped = soup;
  std::swap(swapped.Points[3], swapped.Points[70001]);
  changed += dig::Fingerprint(swapped) != one ? 1 : 0;
  EXPECT_EQ(changed, 7);
}
