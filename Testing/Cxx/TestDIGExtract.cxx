// SPDX-License-Identifier: BSD-3-Clause
// DIGExtract: iso-contour geodesics on hand-worked sets, the genus they reveal on closed meshes
// of known genus, and the paper's figures.
#include "digImageBridge.h"
#include "digTestErrors.h"
#include "digTestMeshes.h"
#include "vtkDIGExtract.h"
#include "vtkGeodesicBFS.h"
#include "vtkGracefulRepair.h"
#include "vtkNaiveVoxelize.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTable.h>
#include <vtkVariant.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <set>

namespace
{
struct ChainRun
{
  vtkSmartPointer<vtkImageData> Distances;
  vtkSmartPointer<vtkPolyData> DIGs;
  vtkSmartPointer<vtkPolyData> Graph;
  vtkSmartPointer<vtkTable> Table;
  long long Value(const char* column) const
  {
    return this->Table->GetValueByName(0, column).ToLongLong();
  }
};

/// The repaired voxel image of a mesh.
vtkSmartPointer<vtkImageData> Repaired(vtkPolyData* mesh, int resolution, double scaleFactor = 0)
{
  vtkNew<vtkNaiveVoxelize> voxelize;
  voxelize->SetInputData(mesh);
  if (scaleFactor > 0)
  {
    voxelize->SetSizingModeToScaleFactor();
    voxelize->SetScaleFactor(scaleFactor);
  }
  else
  {
    voxelize->SetResolution(resolution);
  }
  vtkNew<vtkGracefulRepair> repair;
  repair->SetInputConnection(voxelize->GetOutputPort());
  repair->SetSourceData(mesh);
  repair->Update();
  return repair->GetImageDataOutput();
}

ChainRun Extract(vtkImageData* voxels, const std::array<int, 3>& seed, int tau,
  const std::vector<int>& distances = {})
{
  vtkNew<vtkGeodesicBFS> bfs;
  bfs->SetInputData(voxels);
  bfs->SetSeedMode(vtkGeodesicBFS::VOXEL);
  bfs->SetSeedVoxel(seed[0], seed[1], seed[2]);
  vtkNew<vtkDIGExtract> extract;
  extract->SetInputConnection(bfs->GetOutputPort());
  extract->SetTau(tau);
  for (int d : distances)
  {
    extract->AddDistance(d);
  }
  extract->Update();
  ChainRun run;
  run.Distances = bfs->GetImageDataOutput();
  run.DIGs = extract->GetDIGs();
  run.Graph = extract->GetLevelGraph();
  run.Table = extract->GetTopology();
  return run;
}

/// Four seeds spread over the object by farthest-point sampling: the voxel of least x, then
/// each time the voxel farthest (Euclidean) from the seeds so far.
std::vector<std::array<int, 3>> SpreadSeeds(vtkImageData* voxels)
{
  dig::VoxelSet set;
  double xi;
  std::string error;
  EXPECT_TRUE(dig::ReadVoxelSet(voxels, set, xi, error));
  std::vector<std::array<int, 3>> seeds;
  std::array<int, 3> first{ { std::numeric_limits<int>::max(), 0, 0 } };
  for (auto key : set.Keys)
  {
    const auto c = dig::UnpackVoxel(key);
    if (c[0] < first[0])
    {
      first = { c[0], c[1], c[2] };
    }
  }
  seeds.push_back(first);
  while (seeds.size() < 4)
  {
    double farthest = -1;
    std::array<int, 3> next{};
    for (auto key : set.Keys)
    {
      const auto c = dig::UnpackVoxel(key);
      double nearest = std::numeric_limits<double>::max();
      for (const auto& s : seeds)
      {
        const double dx = c[0] - s[0], dy = c[1] - s[1], dz = c[2] - s[2];
        nearest = std::min(nearest, dx * dx + dy * dy + dz * dz);
      }
      if (nearest > farthest)
      {
        farthest = nearest;
        next = { c[0], c[1], c[2] };
      }
    }
    seeds.push_back(next);
  }
  return seeds;
}

/// Per DIG (ComponentId): its voxel centres in lattice coordinates.
std::map<int, std::vector<std::array<int, 3>>> DIGVoxels(vtkPolyData* digs, double xi)
{
  std::map<int, std::vector<std::array<int, 3>>> result;
  vtkDataArray* component = digs->GetPointData()->GetArray("ComponentId");
  for (vtkIdType p = 0; p < digs->GetNumberOfPoints(); ++p)
  {
    double x[3];
    digs->GetPoint(p, x);
    result[int(component->GetTuple1(p))].push_back(
      { int(std::lround(x[0] * xi)), int(std::lround(x[1] * xi)), int(std::lround(x[2] * xi)) });
  }
  return result;
}

bool Connected26(const std::vector<std::array<int, 3>>& voxels)
{
  std::set<std::array<int, 3>> left(voxels.begin(), voxels.end());
  std::vector<std::array<int, 3>> stack{ *left.begin() };
  left.erase(left.begin());
  while (!stack.empty())
  {
    const auto c = stack.back();
    stack.pop_back();
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
        {
          auto it = left.find({ c[0] + dx, c[1] + dy, c[2] + dz });
          if (it != left.end())
          {
            stack.push_back(*it);
            left.erase(it);
          }
        }
  }
  return left.empty();
}
} // namespace

TEST(DIGExtract, PlanarSquareGivesChebyshevRings)
{
  // The lattice square [-10, 10]^2 at z = 0, seed at its centre.
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(-10, -10, 0);
  points->InsertNextPoint(10, -10, 0);
  points->InsertNextPoint(10, 10, 0);
  points->InsertNextPoint(-10, 10, 0);
  vtkNew<vtkCellArray> cells;
  const vtkIdType a[3] = { 0, 1, 2 }, b[3] = { 0, 2, 3 };
  cells->InsertNextCell(3, a);
  cells->InsertNextCell(3, b);
  vtkNew<vtkPolyData> square;
  square->SetPoints(points);
  square->SetPolys(cells);
  const auto voxels = Repaired(square, 0, 1.0);
  const ChainRun run = Extract(voxels, { 0, 0, 0 }, 1, { 1, 2, 3, 4, 5, 6, 7, 8, 9 });
  vtkCellData* cd = run.DIGs->GetCellData();
  std::map<int, int> linesPerLevel;
  for (vtkIdType c = 0; c < run.DIGs->GetNumberOfCells(); ++c)
  {
    if (run.DIGs->GetCellType(c) == VTK_VERTEX)
    {
      continue;
    }
    const int level = int(cd->GetArray("Level")->GetTuple1(c));
    ++linesPerLevel[level];
    vtkIdType n;
    const vtkIdType* ids;
    run.DIGs->GetCellPoints(c, n, ids);
    EXPECT_EQ(cd->GetArray("NumberOfVoxels")->GetTuple1(c), 8 * level) << "level " << level;
    EXPECT_EQ(n, 8 * level + 1) << "closed polyline through 8d voxels";
    EXPECT_EQ(ids[0], ids[n - 1]);
    EXPECT_EQ(cd->GetArray("IsClosed")->GetTuple1(c), 1);
    EXPECT_EQ(cd->GetArray("IsZeroMinimal")->GetTuple1(c), 1);
    // Every voxel of the ring of Chebyshev radius d, consecutive ones 26-adjacent.
    std::set<std::pair<int, int>> ring;
    for (vtkIdType i = 0; i + 1 < n; ++i)
    {
      double p[3], q[3];
      run.DIGs->GetPoint(ids[i], p);
      run.DIGs->GetPoint(ids[i + 1], q);
      EXPECT_EQ(std::max(std::fabs(p[0]), std::fabs(p[1])), level);
      EXPECT_LE(std::max(std::fabs(p[0] - q[0]), std::fabs(p[1] - q[1])), 1.0);
      ring.insert({ int(p[0]), int(p[1]) });
    }
    EXPECT_EQ(int(ring.size()), 8 * level);
  }
  EXPECT_EQ(linesPerLevel.size(), 9u);
  for (const auto& entry : linesPerLevel)
  {
    EXPECT_EQ(entry.second, 1) << "one DIG at level " << entry.first;
  }
  EXPECT_EQ(run.Value("Genus"), 0);
}

TEST(DIGExtract, LevelGraphGenusOfClosedMeshes)
{
  auto cases = digtest::KnownGenusMeshes();
  cases.push_back({ "mug", digtest::MakeMug(), 1 });
  std::printf("%-12s %4s %-16s %3s | %5s %7s %6s %6s %5s\n", "mesh", "res", "seed", "tau", "genus",
    "handles", "splits", "merges", "DIGs");
  for (const auto& known : cases)
  {
    const int resolution = 96;
    const auto voxels = Repaired(known.Mesh, resolution);
    for (const auto& seed : SpreadSeeds(voxels))
    {
      for (int tau : { 1, 2, 5, 10 })
      {
        const ChainRun run = Extract(voxels, seed, tau);
        const long long genus = run.Value("Genus");
        char seedText[64];
        std::snprintf(seedText, sizeof(seedText), "(%d,%d,%d)", seed[0], seed[1], seed[2]);
        std::printf("%-12s %4d %-16s %3d | %5lld %7lld %6lld %6lld %5lld\n", known.Name.c_str(),
          resolution, seedText, tau, genus, run.Value("Handles"), run.Value("SplitEvents"),
          run.Value("MergeEvents"), run.Value("NumberOfDIGs"));
        EXPECT_EQ(run.Value("VoxelGenus"), known.Genus) << known.Name;
        if (tau <= 2)
        {
          EXPECT_EQ(genus, known.Genus) << known.Name << " seed " << seedText << " tau " << tau;
          EXPECT_EQ(run.Value("Agrees"), 1);
        }
        else
        {
          EXPECT_LE(genus, known.Genus) << known.Name << " seed " << seedText << " tau " << tau;
        }
      }
    }
  }
}

TEST(DIGExtract, DIGVoxelsLieOnTheirLevelAndStayConnected)
{
  for (const auto& known : digtest::KnownGenusMeshes())
  {
    const auto voxels = Repaired(digtest::Rotate(known.Mesh, 9), 80);
    const auto seed = SpreadSeeds(voxels).front();
    for (int tau : { 1, 3, 7 })
    {
      const ChainRun run = Extract(voxels, seed, tau);
      const double xi = dig::GetFieldValue(run.Distances, "ScaleFactor", 0);
      dig::VoxelSet set;
      double unused;
      std::string error;
      ASSERT_TRUE(dig::ReadVoxelSet(run.Distances, set, unused, error));
      std::vector<std::int32_t> distances;
      ASSERT_TRUE(dig::GatherVoxelValues(run.Distances, "GeodesicDistance", set.Keys, distances));
      std::map<dig::VoxelKey, int> distanceOf;
      for (std::size_t i = 0; i < set.Size(); ++i)
      {
        distanceOf[set.Keys[i]] = distances[i];
      }
      vtkDataArray* level = run.DIGs->GetPointData()->GetArray("Level");
      vtkDataArray* distance = run.DIGs->GetPointData()->GetArray("Distance");
      for (vtkIdType p = 0; p < run.DIGs->GetNumberOfPoints(); ++p)
      {
        double x[3];
        run.DIGs->GetPoint(p, x);
        const auto key = dig::PackVoxel(std::int32_t(std::lround(x[0] * xi)),
          std::int32_t(std::lround(x[1] * xi)), std::int32_t(std::lround(x[2] * xi)));
        ASSERT_EQ(distanceOf.count(key), 1u);
        ASSERT_EQ(distanceOf[key], int(distance->GetTuple1(p)));
        ASSERT_EQ(int(distance->GetTuple1(p)), int(level->GetTuple1(p)) * tau);
      }
      for (const auto& dig : DIGVoxels(run.DIGs, xi))
      {
        ASSERT_TRUE(Connected26(dig.second)) << known.Name << " tau " << tau << " DIG " << dig.first;
      }
    }
  }
}

TEST(DIGExtract, IcosahedronFigure4OneClosedDIGPerLevelUntilTheFarSide)
{
  const auto voxels = Repaired(digtest::MakeIcosahedron(), 128);
  const auto seed = SpreadSeeds(voxels).front();
  for (int tau : { 5, 10, 15 })
  {
    const ChainRun run = Extract(voxels, seed, tau);
    const int maximum = int(dig::GetFieldValue(run.Distances, "MaximumGeodesicDistance", -1));
    // Per level: the DIGs (ComponentId), closed ones, 0-minimal ones.
    std::map<int, std::set<int>> digsAt, closedAt, minimalAt;
    vtkCellData* cd = run.DIGs->GetCellData();
    for (vtkIdType c = 0; c < run.DIGs->GetNumberOfCells(); ++c)
    {
      const int level = int(cd->GetArray("Level")->GetTuple1(c));
      const int id = int(cd->GetArray("ComponentId")->GetTuple1(c));
      digsAt[level].insert(id);
      if (cd->GetArray("IsClosed")->GetTuple1(c) != 0)
      {
        closedAt[level].insert(id);
      }
      if (cd->GetArray("IsZeroMinimal")->GetTuple1(c) != 0)
      {
        minimalAt[level].insert(id);
      }
    }
    std::printf("icosahedron tau %2d (largest distance %d):", tau, maximum);
    for (const auto& entry : digsAt)
    {
      std::printf(" L%d:%zu%s%s", entry.first * tau, entry.second.size(),
        closedAt[entry.first].empty() ? "" : "c", minimalAt[entry.first].empty() ? "" : "m");
    }
    double replaced = 0;
    for (vtkIdType c = 0; c < run.DIGs->GetNumberOfCells(); ++c)
    {
      if (run.DIGs->GetCellType(c) == VTK_VERTEX)
      {
        // every vertex of a DIG carries the DIG's count: add its share
        replaced += cd->GetArray("SteinerReplacements")->GetTuple1(c) /
          cd->GetArray("NumberOfVoxels")->GetTuple1(c);
      }
    }
    std::printf("   (count, c closed, m 0-minimal); Lemma 2 replaced %.0f naive voxels\n", replaced);
    // "Until the far side": every level at least one tau short of the largest distance.
    for (int k = 1; (k + 1) * tau <= maximum; ++k)
    {
      EXPECT_EQ(digsAt[k].size(), 1u) << "tau " << tau << " level " << k;
      EXPECT_EQ(closedAt[k].size(), 1u) << "tau " << tau << " level " << k;
    }
    EXPECT_EQ(run.Value("Genus"), 0);
  }
}

TEST(DIGExtract, MugFigure5HandleFromFourSeeds)
{
  const auto voxels = Repaired(digtest::MakeMug(), 128);
  for (const auto& seed : SpreadSeeds(voxels))
  {
    const ChainRun run = Extract(voxels, seed, 5);
    std::printf("mug seed (%d,%d,%d): genus %lld, paper handles %lld, articulation levels %s\n",
      seed[0], seed[1], seed[2], run.Value("Genus"), run.Value("Handles"),
      run.Table->GetValueByName(0, "ArticulationLevels").ToString().c_str());
    EXPECT_EQ(run.Value("Genus"), 1);
    EXPECT_EQ(run.Value("Handles"), 1);
  }
}

TEST(DIGExtractBadInput, NeedsGeodesicDistances)
{
  const auto voxels = Repaired(digtest::MakeSphere(500), 32);
  vtkNew<vtkDIGExtract> extract;
  vtkNew<digtest::MessageCapture> capture;
  capture->Watch(extract);
  extract->SetInputData(voxels);
  extract->Update();
  EXPECT_NE(capture->Errors.find("GeodesicDistance"), std::string::npos) << capture->Errors;
  EXPECT_EQ(extract->GetDIGs()->GetNumberOfPoints(), 0);
  EXPECT_EQ(extract->GetTopology()->GetNumberOfRows(), 0);
}

TEST(DIGExtract, VoxelListChainEqualsTheImageChain)
{
  auto mesh = digtest::MakeMug();
  std::map<std::string, std::vector<double>> results;
  for (int type : { vtkNaiveVoxelize::IMAGE, vtkNaiveVoxelize::VOXEL_LIST })
  {
    vtkNew<vtkNaiveVoxelize> voxelize;
    voxelize->SetInputData(mesh);
    voxelize->SetResolution(96);
    voxelize->SetOutputType(type);
    vtkNew<vtkGracefulRepair> repair;
    repair->SetInputConnection(voxelize->GetOutputPort());
    repair->SetSourceData(mesh);
    vtkNew<vtkGeodesicBFS> bfs;
    bfs->SetInputConnection(repair->GetOutputPort());
    vtkNew<vtkDIGExtract> extract;
    extract->SetInputConnection(bfs->GetOutputPort());
    extract->SetTau(3);
    extract->Update();
    EXPECT_EQ(std::string(bfs->GetOutput()->GetClassName()),
      type == vtkNaiveVoxelize::IMAGE ? "vtkImageData" : "vtkPolyData");
    std::vector<double>& row = results[bfs->GetOutput()->GetClassName()];
    vtkTable* table = extract->GetTopology();
    ASSERT_EQ(table->GetNumberOfRows(), 1);
    for (const char* column : { "Genus", "Handles", "SplitEvents", "MergeEvents", "NumberOfDIGs",
           "NumberOfVoxels", "EulerCharacteristic", "B0", "B1", "B2" })
    {
      row.push_back(table->GetValueByName(0, column).ToDouble());
    }
    row.push_back(double(extract->GetDIGs()->GetNumberOfPoints()));
    row.push_back(dig::GetFieldValue(bfs->GetOutput(), "MaximumGeodesicDistance", -1));
    EXPECT_EQ(table->GetValueByName(0, "Genus").ToInt(), 1);
  }
  EXPECT_EQ(results["vtkImageData"], results["vtkPolyData"]);
}
