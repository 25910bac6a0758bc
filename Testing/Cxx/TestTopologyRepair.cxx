// SPDX-License-Identifier: BSD-3-Clause
// The topology repair (GracefulRepair's topology voxels): the repaired set of a closed mesh has
// the mesh's B0, B1, B2 and complement components, checked with dig::VoxelTopology and with an
// independent brute-force count, on the meshes where the suite was once found wrong
// (Testing/Data/GracefulRepair) and on seeded random families.
#include "digGracefulRepair.h"
#include "digImageBridge.h"
#include "digMeshTopology.h"
#include "digTestMeshes.h"
#include "digTestTopology.h"
#include "digVoxelTopology.h"

#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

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
  for (const char* name : { "tet_small.off", "tet_pocket.off", "tet_pocket_x4.off",
         "tet_pocket_x16.off", "tet_ring.off", "tet_ring_x4.off", "cube_pocket.off",
         "oct_pocket.off", "vgroove_ring.off" })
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
    EXPECT_EQ(r.Voxels.Select(true).Keys, r.Naive.Keys);
  }
}
