// SPDX-License-Identifier: BSD-3-Clause
// DIGExtract: iso-contour geodesics on hand-worked sets, the genus they reveal on closed meshes
// of known genus, the paper's figures, and what the topology table says where a genus means
// nothing or only part of the object was analysed; its level graph builder and events, field for
// field, against the reference ones (digTestLevelGraph.h) on random sets and layers.
#include "digDIGExtract.h"
#include "digGeodesicBFS.h"
#include "digHandleShapes.h"
#include "digMeshInput.h"
#include "digNames.h"
#include "digPipelineHelpers.h"
#include "digTestChain.h"
#include "digTestErrors.h"
#include "digTestLevelGraph.h"
#include "digTestMeshes.h"
#include "digTestTopology.h"
#include "digVoxelDataIO.h"
#include "digVoxelSet.h"
#include "vtkDIGExtract.h"
#include "vtkGeodesicBFS.h"
#include "vtkNaiveVoxelize.h"

#include <vtkAppendPolyData.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkVariant.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <random>
#include <set>
#include <sstream>

namespace
{
using digtest::ChainRun;
using digtest::Extract;
using digtest::Repaired;
using digtest::SpreadSeeds;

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
} // namespace

TEST(DIGExtract, PlanarSquareGivesChebyshevRingsWithoutCorners)
{
  // The lattice square [-10, 10]^2 at z = 0, seed at its centre. The voxels at distance d are
  // the Chebyshev ring of radius d (8d of them); by Lemma 1 its four corners are simple (their
  // neighbors on the ring are 0-adjacent), so the DIG, 0-minimal, has 8d - 4 voxels.
  const auto voxels = Repaired(digtest::MakeSquare(10, 0), 0, 1.0);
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
    EXPECT_EQ(cd->GetArray("NumberOfVoxels")->GetTuple1(c), 8 * level - 4) << "level " << level;
    EXPECT_EQ(n, 8 * level - 3) << "closed polyline through 8d - 4 voxels";
    EXPECT_EQ(ids[0], ids[n - 1]);
    EXPECT_EQ(cd->GetArray("IsClosed")->GetTuple1(c), 1);
    EXPECT_EQ(cd->GetArray("IsZeroMinimal")->GetTuple1(c), 1);
    EXPECT_EQ(cd->GetArray("SimplePixels")->GetTuple1(c), 0);
    // Voxels of the ring of Chebyshev radius d but its corners, consecutive ones 26-adjacent.
    std::set<std::pair<int, int>> ring;
    for (vtkIdType i = 0; i + 1 < n; ++i)
    {
      double p[3], q[3];
      run.DIGs->GetPoint(ids[i], p);
      run.DIGs->GetPoint(ids[i + 1], q);
      EXPECT_EQ(std::max(std::fabs(p[0]), std::fabs(p[1])), level);
      EXPECT_FALSE(std::fabs(p[0]) == level && std::fabs(p[1]) == level) << "a corner";
      EXPECT_LE(std::max(std::fabs(p[0] - q[0]), std::fabs(p[1] - q[1])), 1.0);
      ring.insert({ int(p[0]), int(p[1]) });
    }
    EXPECT_EQ(int(ring.size()), 8 * level - 4);
  }
  EXPECT_EQ(linesPerLevel.size(), 9u);
  for (const auto& entry : linesPerLevel)
  {
    EXPECT_EQ(entry.second, 1) << "one DIG at level " << entry.first;
  }
  // An open square has no genus: the table says so instead of printing one.
  EXPECT_EQ(run.Value("Genus"), -1);
  EXPECT_EQ(run.Value("Agrees"), -1);
  EXPECT_EQ(run.Value("MeshIsClosed"), 0);
  EXPECT_NE(run.Text("TopologyNote").find("the mesh has no genus"), std::string::npos)
    << run.Text("TopologyNote");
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
          resolution, seedText, tau, genus, run.Value("PaperHandles"), run.Value("SplitEvents"),
          run.Value("MergeEvents"), run.Value("NumberOfDIGs"));
        EXPECT_EQ(run.Value("VoxelGenus"), known.Genus) << known.Name;
        EXPECT_EQ(run.Value("LevelGraphCycleRank") + run.Value("NodeGenus"), genus);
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
        ASSERT_EQ(digtest::BruteForceComponents(dig.second, 26), 1)
          << known.Name << " tau " << tau << " DIG " << dig.first;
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
    const int maximum = int(dig::GetFieldValue(run.Distances, "LargestGeodesicDistance", -1));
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
    std::printf(
      "   (count, c closed, m 0-minimal); Lemma 2 replaced %.0f naive voxels\n", replaced);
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
      seed[0], seed[1], seed[2], run.Value("Genus"), run.Value("PaperHandles"),
      run.Table->GetValueByName(0, "ArticulationDistances").ToString().c_str());
    EXPECT_EQ(run.Value("Genus"), 1);
    EXPECT_EQ(run.Value("PaperHandles"), 1);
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

  // Distances no path through the voxels has (2^31 - 1 took DIGExtract beyond 120 s and 16 GiB
  // building one level per Tau): refused; the largest possible one is read.
  digtest::ChainSettings settings;
  settings.Last = digtest::ChainStage::GeodesicBFS;
  const ChainRun measured = digtest::RunAnalysis(voxels, settings);
  for (const int largest : { 2147483647, -2 })
  {
    vtkNew<vtkImageData> tampered;
    tampered->DeepCopy(measured.Distances);
    auto* distances =
      vtkIntArray::SafeDownCast(tampered->GetCellData()->GetArray(dig::names::GeodesicDistance));
    ASSERT_NE(distances, nullptr);
    vtkIdType reached = 0, first = -1;
    for (vtkIdType c = 0; c < distances->GetNumberOfValues(); ++c)
    {
      if (distances->GetValue(c) >= 0)
      {
        first = first < 0 ? c : first;
        ++reached;
      }
    }
    distances->SetValue(first, largest < 0 ? std::int32_t(reached - 1) : largest);
    vtkNew<vtkDIGExtract> tamperedExtract;
    vtkNew<digtest::MessageCapture> tamperedCapture;
    tamperedCapture->Watch(tamperedExtract);
    tamperedExtract->SetInputData(tampered);
    tamperedExtract->Update();
    if (largest > 0)
    {
      EXPECT_NE(tamperedCapture->Errors.find(
                  "DIGExtract: GeodesicDistance reaches 2147483647, but a path through the " +
                  std::to_string(reached) + " voxels with a distance is shorter"),
        std::string::npos)
        << tamperedCapture->Errors;
      EXPECT_EQ(tamperedExtract->GetTopology()->GetNumberOfRows(), 0);
    }
    else
    {
      EXPECT_TRUE(tamperedCapture->Errors.empty()) << tamperedCapture->Errors;
    }
  }
}

TEST(DIGExtract, VoxelListChainEqualsTheImageChain)
{
  auto mesh = digtest::MakeMug();
  std::map<std::string, std::vector<double>> results;
  for (int type : { vtkNaiveVoxelize::IMAGE, vtkNaiveVoxelize::VOXEL_LIST })
  {
    digtest::ChainSettings settings;
    settings.Resolution = 96;
    settings.OutputType = type;
    settings.Tau = 3;
    const ChainRun run = digtest::RunChain(mesh, settings);
    EXPECT_EQ(std::string(run.Distances->GetClassName()),
      type == vtkNaiveVoxelize::IMAGE ? "vtkImageData" : "vtkPolyData");
    std::vector<double>& row = results[run.Distances->GetClassName()];
    vtkTable* table = run.Table;
    ASSERT_EQ(table->GetNumberOfRows(), 1);
    for (const char* column : { "Genus", "PaperHandles", "SplitEvents", "MergeEvents",
           "NumberOfDIGs", "NumberOfVoxels", "EulerCharacteristic", "B0", "B1", "B2" })
    {
      row.push_back(table->GetValueByName(0, column).ToDouble());
    }
    row.push_back(double(run.DIGs->GetNumberOfPoints()));
    row.push_back(dig::GetFieldValue(run.Distances, "LargestGeodesicDistance", -1));
    EXPECT_EQ(table->GetValueByName(0, "Genus").ToInt(), 1);
  }
  EXPECT_EQ(results["vtkImageData"], results["vtkPolyData"]);
}

namespace
{
vtkSmartPointer<vtkPolyData> Together(vtkPolyData* a, vtkPolyData* b)
{
  vtkNew<vtkAppendPolyData> append;
  append->AddInputData(a);
  append->AddInputData(b);
  append->Update();
  return append->GetOutput();
}

/// The voxel of least key (the first in cell order) of an image.
std::array<int, 3> FirstVoxel(vtkImageData* voxels)
{
  const auto c = dig::UnpackVoxel(digtest::ReadVoxels(voxels).Set.Keys.front());
  return { c[0], c[1], c[2] };
}
} // namespace

TEST(DIGExtractPieces, EveryComponentIsAnalysedAndSummed)
{
  // A sphere and a torus in one mesh; the seed on the sphere. GeodesicBFS seeds the torus too
  // (SeedEveryComponent), and the DIGs of both give genus 0 + 1.
  const auto mesh =
    Together(digtest::MakeSphere(), digtest::Translate(digtest::MakeTorus(), 4, 0, 0));
  const auto voxels = Repaired(mesh, 96);
  const ChainRun run = Extract(voxels, FirstVoxel(voxels), 2);
  EXPECT_EQ(run.Value("Genus"), 1);
  EXPECT_EQ(run.Value("Components"), 2);
  EXPECT_EQ(run.Value("AnalysedComponents"), 2);
  EXPECT_EQ(run.Text("GenusByComponent"), "0,1");
  EXPECT_EQ(run.Value("MeshGenus"), 1);
  EXPECT_EQ(run.Value("Agrees"), 1) << run.Text("TopologyNote");
  EXPECT_EQ(run.Value("HandleLoops"), 1);
  // Two tori: genus 2, one per torus.
  const auto tori =
    Repaired(Together(digtest::MakeTorus(), digtest::Translate(digtest::MakeTorus(), 4, 0, 0)), 96);
  const ChainRun both = Extract(tori, FirstVoxel(tori), 2);
  EXPECT_EQ(both.Value("Genus"), 2);
  EXPECT_EQ(both.Text("GenusByComponent"), "1,1");
  EXPECT_EQ(both.Value("Agrees"), 1) << both.Text("TopologyNote");
}

TEST(DIGExtractPieces, APartAnalysedIsNeverVerified)
{
  const auto mesh =
    Together(digtest::MakeTorus(), digtest::Translate(digtest::MakeTorus(), 4, 0, 0));
  const auto voxels = Repaired(mesh, 96);
  // One seed, and no seed for the other torus: the DIGs cover one torus only.
  vtkNew<vtkGeodesicBFS> bfs;
  bfs->SetInputData(voxels);
  bfs->SeedEveryComponentOff();
  vtkNew<vtkDIGExtract> extract;
  extract->SetInputConnection(bfs->GetOutputPort());
  extract->SetTau(2);
  extract->Update();
  vtkTable* table = extract->GetTopology();
  EXPECT_EQ(table->GetValueByName(0, "Genus").ToInt(), -1);
  EXPECT_EQ(table->GetValueByName(0, "Agrees").ToInt(), -1);
  EXPECT_EQ(table->GetValueByName(0, "Components").ToInt(), 2);
  EXPECT_EQ(table->GetValueByName(0, "AnalysedComponents").ToInt(), 1);
  // The reached part's numbers beside the whole set's.
  EXPECT_EQ(table->GetValueByName(0, "VoxelGenus").ToInt(), 1);
  EXPECT_EQ(table->GetValueByName(0, "WholeSetGenus").ToInt(), 2);
  const std::string note = table->GetValueByName(0, "TopologyNote").ToString();
  EXPECT_NE(note.find("only 1 of 2 voxel components"), std::string::npos) << note;
  EXPECT_EQ(extract->GetGenus(), -1);
  // A cut-off leaves part of the one component without distances: not verified either.
  const auto torus = Repaired(digtest::MakeTorus(), 96);
  vtkNew<vtkGeodesicBFS> cut;
  cut->SetInputData(torus);
  cut->SetMaximumDistance(30);
  extract->SetInputConnection(cut->GetOutputPort());
  extract->Update();
  EXPECT_EQ(extract->GetTopology()->GetValueByName(0, "Genus").ToInt(), -1);
  EXPECT_EQ(extract->GetTopology()->GetValueByName(0, "AnalysedComponents").ToInt(), 0);
}

TEST(DIGExtractUnknown, NoGenusWhereItMeansNothing)
{
  const auto torus = Repaired(digtest::MakeTorus(), 64);
  const auto seed = FirstVoxel(torus);
  // No level at all.
  const ChainRun none = Extract(torus, seed, 100000);
  EXPECT_EQ(none.Value("NumberOfLevels"), 0);
  EXPECT_EQ(none.Value("Genus"), -1);
  EXPECT_EQ(none.Value("Agrees"), -1);
  EXPECT_NE(none.Text("TopologyNote").find("no DIG level"), std::string::npos);
  EXPECT_EQ(none.Value("VoxelGenus"), 1);

  // Distances that are not 26-path lengths (6-paths): levels of non-consecutive layers touch.
  digtest::ChainSettings sixPaths;
  sixPaths.Tau = 1;
  sixPaths.ConfigureBFS = [](vtkGeodesicBFS* bfs) { bfs->SetConnectivity(6); };
  const ChainRun six = digtest::RunAnalysis(torus, sixPaths);
  EXPECT_EQ(six.Table->GetValueByName(0, "Genus").ToInt(), -1);
  EXPECT_NE(
    six.Table->GetValueByName(0, "TopologyNote").ToString().find("26-path"), std::string::npos);

  // An open sphere (a cap cut off) and a non-manifold mesh (a fin on a sphere's edge).
  auto sphere = digtest::MakeSphere(2000);
  vtkNew<vtkCellArray> kept;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < sphere->GetNumberOfCells(); ++c)
  {
    sphere->GetCellPoints(c, ids);
    double p[3];
    sphere->GetPoint(ids->GetId(0), p);
    if (p[2] < 0.9)
    {
      kept->InsertNextCell(ids);
    }
  }
  vtkNew<vtkPolyData> open;
  open->SetPoints(sphere->GetPoints());
  open->SetPolys(kept);
  vtkNew<vtkPolyData> finned;
  finned->DeepCopy(sphere);
  sphere->GetCellPoints(0, ids);
  double a[3], b[3];
  sphere->GetPoint(ids->GetId(0), a);
  sphere->GetPoint(ids->GetId(1), b);
  const vtkIdType tip =
    finned->GetPoints()->InsertNextPoint(2 * a[0] - 0.5 * (a[0] + b[0]) + 0.0, 2 * a[1], 2 * a[2]);
  const vtkIdType fin[3] = { ids->GetId(0), ids->GetId(1), tip };
  finned->GetPolys()->InsertNextCell(3, fin);
  for (vtkPolyData* mesh : { static_cast<vtkPolyData*>(open), static_cast<vtkPolyData*>(finned) })
  {
    const auto voxels = Repaired(mesh, 64);
    const ChainRun run = Extract(voxels, FirstVoxel(voxels), 2);
    EXPECT_EQ(run.Value("Genus"), -1);
    EXPECT_EQ(run.Value("Agrees"), -1);
    EXPECT_EQ(run.Value("MeshGenus"), -1);
    EXPECT_NE(run.Text("TopologyNote").find("the mesh has no genus"), std::string::npos)
      << run.Text("TopologyNote");
  }
}

TEST(DIGExtractUnknown, JudgeTopologyInOrderOfReasons)
{
  dig::DIGExtractResult digs;
  digs.LevelDistances = { 2, 4 };
  digs.Genus = 1;
  digs.CycleRank = 1;
  dig::TopologyEvidence evidence;
  evidence.DIGs = &digs;
  evidence.Reached.B0 = evidence.Reached.B2 = 1;
  evidence.Reached.B1 = 2;
  evidence.Reached.Genus = 1;
  evidence.WholeSet = evidence.Reached;
  evidence.AnalysedComponents = 1;
  EXPECT_EQ(dig::JudgeTopology(evidence).Agrees, 1);
  EXPECT_EQ(dig::JudgeTopology(evidence).Genus, 1);
  // The mesh's topology: the same (verified), then GracefulRepair says it was not preserved.
  evidence.HasMesh = true;
  evidence.Mesh.Components = 1;
  evidence.Mesh.Genus = 1;
  evidence.Mesh.EulerCharacteristic = 0;
  evidence.Reached.EulerCharacteristic = 0;
  EXPECT_EQ(dig::JudgeTopology(evidence).Agrees, 1) << dig::JudgeTopology(evidence).Note;
  evidence.TopologyPreserved = 0;
  evidence.TopologyPreservedNote = "B1 2 where the mesh gives 2, B2 2 where the mesh gives 1";
  dig::TopologyVerdict verdict = dig::JudgeTopology(evidence);
  EXPECT_EQ(verdict.Agrees, 0);
  EXPECT_EQ(verdict.Genus, 1);
  EXPECT_NE(verdict.Note.find("B2 2 where the mesh gives 1"), std::string::npos) << verdict.Note;
  evidence.TopologyPreserved = 1;
  // A mesh of another genus than the voxel set's: disagrees even without GracefulRepair's say.
  evidence.Mesh.Genus = 2;
  evidence.Mesh.EulerCharacteristic = -2;
  EXPECT_EQ(dig::JudgeTopology(evidence).Agrees, 0);
  evidence.Mesh.Genus = 1;
  evidence.Mesh.EulerCharacteristic = 0;
  // The DIGs reading another genus than the voxel set's.
  digs.Genus = 2;
  EXPECT_EQ(dig::JudgeTopology(evidence).Agrees, 0);
  digs.Genus = 1;
  // Unknown: voxel set not closed shells, part unreached, open mesh, no level, not exact.
  evidence.Reached.Genus = -1;
  EXPECT_EQ(dig::JudgeTopology(evidence).Genus, -1);
  evidence.AnalysedComponents = 0;
  EXPECT_NE(dig::JudgeTopology(evidence).Note.find("only 0 of 1"), std::string::npos);
  evidence.Mesh.Genus = -1;
  evidence.Mesh.Note = "3 boundary edges";
  EXPECT_NE(dig::JudgeTopology(evidence).Note.find("3 boundary edges"), std::string::npos);
  digs.LevelDistances.clear();
  EXPECT_NE(dig::JudgeTopology(evidence).Note.find("no DIG level"), std::string::npos);
  digs.Graph.Exact = false;
  const dig::TopologyVerdict inexact = dig::JudgeTopology(evidence);
  EXPECT_EQ(inexact.Agrees, -1);
  EXPECT_NE(inexact.Note.find("26-path"), std::string::npos);
  // An exact graph whose components - chi / 2 is negative (cavities): not blamed on the
  // distances, and never a genus.
  digs.Graph.Exact = true;
  digs.Genus = -3;
  digs.LevelDistances = { 2, 4 };
  evidence.AnalysedComponents = 1;
  evidence.HasMesh = false;
  const dig::TopologyVerdict cavities = dig::JudgeTopology(evidence);
  EXPECT_EQ(cavities.Genus, -1);
  EXPECT_NE(cavities.Note.find("not a union of closed shells"), std::string::npos) << cavities.Note;
  evidence.Reached.Genus = 1;
  const dig::TopologyVerdict negative = dig::JudgeTopology(evidence);
  EXPECT_EQ(negative.Genus, -1);
  EXPECT_EQ(negative.Agrees, -1);
  EXPECT_NE(negative.Note.find("components - chi / 2 = -3"), std::string::npos) << negative.Note;
}

TEST(DIGExtractUnknown, SetsThatAreNotClosedShellsGiveNoGenusForAnyComponent)
{
  // A thin torus (tube 0.12 of its radius) on coarse lattices, turned: where the repaired set
  // is not a union of closed orientable shells (B2 != B0: cavities; B1 odd), components - chi / 2
  // means nothing (it gave -3 for a set with eight cavities). The graph is exact: the note
  // names the shells, not the distances, and neither a component nor the nodes show a genus.
  const auto torus = digtest::MakeTorus(1.0, 0.12, 160, 24);
  int notShells = 0, shells = 0;
  for (unsigned turn = 0; turn < 6; ++turn)
  {
    for (const int resolution : { 20, 24, 28, 32, 36 })
    {
      SCOPED_TRACE("turn " + std::to_string(turn) + ", resolution " + std::to_string(resolution));
      const auto voxels = Repaired(digtest::Rotate(torus, turn), resolution);
      const ChainRun run = Extract(voxels, FirstVoxel(voxels), 5);
      if (run.Value("VoxelGenus") >= 0)
      {
        ++shells;
        continue;
      }
      ++notShells;
      EXPECT_TRUE(run.Value("B2") != run.Value("B0") || run.Value("B1") % 2 == 1);
      EXPECT_EQ(run.Value("Genus"), -1);
      EXPECT_EQ(run.Value("Agrees"), -1);
      EXPECT_EQ(run.Value("NodeGenus"), -1);
      const std::string genera = run.Text("GenusByComponent");
      EXPECT_EQ(genera, std::string(genera.size() > 2 ? "-1,-1" : "-1")) << genera;
      EXPECT_NE(run.Text("TopologyNote").find("not a union of closed shells"), std::string::npos)
        << run.Text("TopologyNote");
    }
  }
  EXPECT_GT(notShells, 0); // the property was put to the test
  std::cout << notShells << " of " << notShells + shells << " sets are not closed shells\n";
}

TEST(DIGExtract, GenusBySeedWhenSeveralSeedsAreGiven)
{
  const auto voxels = Repaired(digtest::MakeMug(), 96);
  const auto seeds = SpreadSeeds(voxels);
  const ChainRun run = Extract(voxels, seeds, 3);
  EXPECT_EQ(run.Value("Genus"), 1);
  EXPECT_EQ(run.Text("GenusBySeed"), "1,1,1,1");
  EXPECT_EQ(run.Value("Agrees"), 1) << run.Text("TopologyNote");
  // One seed: no such column.
  EXPECT_FALSE(Extract(voxels, seeds.front(), 3).Has("GenusBySeed"));
  // 40 seeds, the same four again and again (a mesh's 22,512 points as seeds took minutes: a
  // reading per seed): the first 32 are read, each voxel once, and the text says so.
  std::vector<std::array<int, 3>> many;
  for (int i = 0; i < 40; ++i)
  {
    many.push_back(seeds[std::size_t(i) % seeds.size()]);
  }
  const auto start = std::chrono::steady_clock::now();
  const ChainRun repeated = Extract(voxels, many, 3);
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::string expected;
  for (int i = 0; i < 32; ++i)
  {
    expected += (i > 0 ? "," : "") + std::string("1");
  }
  EXPECT_EQ(repeated.Text("GenusBySeed"), expected + ",... (the first 32 of 40 seeds)");
  EXPECT_EQ(repeated.Value("Agrees"), 1) << repeated.Text("TopologyNote");
  std::cout << "40 seeds (4 distinct): " << seconds << " s\n";
}

TEST(DIGExtract, HandlePairsMarkThePaperRulesDIGs)
{
  const auto voxels = Repaired(digtest::MakeMug(), 128);
  for (const auto& seed : SpreadSeeds(voxels))
  {
    const ChainRun run = Extract(voxels, seed, 5);
    vtkCellData* cd = run.DIGs->GetCellData();
    std::map<int, std::set<int>> digsOfPair;
    std::map<int, std::set<int>> levelsOfPair;
    for (vtkIdType c = 0; c < run.DIGs->GetNumberOfCells(); ++c)
    {
      const int pair = int(cd->GetArray("HandlePair")->GetTuple1(c));
      if (pair >= 0)
      {
        digsOfPair[pair].insert(int(cd->GetArray("ComponentId")->GetTuple1(c)));
        levelsOfPair[pair].insert(int(cd->GetArray("Level")->GetTuple1(c)));
      }
    }
    // One group per counted handle here (the mug's one handle), two or more DIGs of one level
    // each, and its distance in HandlePairDistances.
    EXPECT_EQ((long long)digsOfPair.size(), run.Value("PaperHandles"));
    std::string levels;
    for (const auto& entry : digsOfPair)
    {
      EXPECT_GE(entry.second.size(), 2u);
      ASSERT_EQ(levelsOfPair[entry.first].size(), 1u);
      levels +=
        (levels.empty() ? "" : ",") + std::to_string(5 * *levelsOfPair[entry.first].begin());
    }
    EXPECT_EQ(run.Text("HandlePairDistances"), levels);
  }
}

namespace
{
/// Distances by breadth-first search over `connectivity`-paths from `seed` (a list position),
/// then from the first voxel of every component left unreached: 26-path lengths as GeodesicBFS
/// gives them, or 6-path ones, in which 26-adjacent voxels may differ by more than one.
std::vector<std::int32_t> PathLengths(const dig::VoxelIndex& index,
  const std::vector<dig::VoxelKey>& keys, std::int64_t seed, int connectivity)
{
  std::vector<std::int32_t> distance(keys.size(), -1);
  const std::vector<std::int64_t> offsets = index.NeighborOffsets(connectivity);
  const std::vector<std::int64_t>& linear = index.GetLinearPositions();
  auto spread = [&](std::int64_t from) {
    std::vector<std::int64_t> queue{ from };
    distance[std::size_t(from)] = 0;
    for (std::size_t head = 0; head < queue.size(); ++head)
    {
      const std::int64_t v = queue[head];
      for (std::int64_t offset : offsets)
      {
        const std::int64_t u = index.FindLinear(linear[std::size_t(v)] + offset);
        if (u >= 0 && distance[std::size_t(u)] < 0)
        {
          distance[std::size_t(u)] = distance[std::size_t(v)] + 1;
          queue.push_back(u);
        }
      }
    }
  };
  spread(seed);
  for (std::size_t v = 0; v < keys.size(); ++v)
  {
    if (distance[v] < 0)
    {
      spread(std::int64_t(v));
    }
  }
  return distance;
}

/// DIGExtract's layers for levels every `tau`: 2 i + 1 on the level i tau, 2 i below it.
std::vector<int> TauLayers(const std::vector<std::int32_t>& distances, int tau)
{
  std::vector<int> layer(distances.size());
  for (std::size_t v = 0; v < distances.size(); ++v)
  {
    const int d = distances[v];
    layer[v] = d > 0 && d % tau == 0 ? 2 * (d / tau) - 1 : 2 * (d / tau);
  }
  return layer;
}

/// A random voxel set in a box of side 3 .. 20: cells drawn independently (many pieces that
/// touch at edges and corners), or balls with smaller balls cut out (cavities and tunnels).
dig::VoxelSet RandomBlob(std::mt19937& random)
{
  const int side = std::uniform_int_distribution<int>(3, 20)(random);
  const std::array<int, 3> origin{ std::uniform_int_distribution<int>(-40, 40)(random),
    std::uniform_int_distribution<int>(-40, 40)(random),
    std::uniform_int_distribution<int>(-40, 40)(random) };
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  struct Ball
  {
    double X, Y, Z, Radius;
    bool Solid;
  };
  std::vector<Ball> balls;
  const bool independent = random() % 3 == 0;
  const double density = 0.1 + 0.8 * unit(random);
  for (int i = int(random() % 6); i >= 0 && !independent; --i)
  {
    balls.push_back({ side * unit(random), side * unit(random), side * unit(random),
      1 + 0.4 * side * unit(random), i == 0 || random() % 3 != 0 });
  }
  dig::VoxelSet set;
  for (int z = 0; z < side; ++z)
  {
    for (int y = 0; y < side; ++y)
    {
      for (int x = 0; x < side; ++x)
      {
        bool inside = independent && unit(random) < density;
        for (const Ball& b : balls)
        {
          const double r2 = (x - b.X) * (x - b.X) + (y - b.Y) * (y - b.Y) + (z - b.Z) * (z - b.Z);
          if (r2 <= b.Radius * b.Radius)
          {
            inside = b.Solid;
          }
        }
        if (inside)
        {
          set.PushBack(
            dig::PackVoxel(origin[0] + x, origin[1] + y, origin[2] + z), dig::NaiveLabel, 0, 0);
        }
      }
    }
  }
  return set;
}

/// A voxel set with its index and the path lengths (PathLengths) from one of its voxels.
struct SetWithDistances
{
  dig::VoxelSet Set;
  dig::VoxelIndex Index;
  std::vector<std::int32_t> Distances;

  /// Indexes `set` and measures from a voxel drawn from `random`.
  SetWithDistances(dig::VoxelSet set, std::mt19937& random, int connectivity)
    : Set(std::move(set))
  {
    this->Index.Build(this->Set.Keys, 1);
    const std::int64_t seed = std::int64_t(random() % this->Set.Size());
    this->Distances = PathLengths(this->Index, this->Set.Keys, seed, connectivity);
  }
};

/// The repaired voxel shell of `mesh` turned by `turn` at `resolution`, with 26-path lengths
/// from a voxel drawn from `random`.
SetWithDistances TurnedShell(vtkPolyData* mesh, unsigned turn, int resolution, std::mt19937& random)
{
  return SetWithDistances(
    digtest::ReadVoxels(Repaired(digtest::Rotate(mesh, turn), resolution)).Set, random, 26);
}

/// LevelGraphBuilder::Build on 1 and 2 threads, and SimplifyEvents, against the references;
/// counts the cases.
void ExpectBuildEqualsReference(const dig::VoxelSet& set, const std::vector<int>& layer,
  const std::vector<std::int32_t>& distances, const std::string& where, int& cases)
{
  dig::VoxelIndex index;
  index.Build(set.Keys, 1);
  dig::LevelGraph expected;
  digtest::ReferenceLevelGraph(index, set.Keys, layer, distances, expected);
  for (int threads : { 1, 2 })
  {
    vtkSMPTools::Initialize(threads);
    dig::LevelGraph actual;
    dig::LevelGraphBuilder::Build(index, set.Keys, layer, distances, actual);
    digtest::ExpectSameLevelGraph(expected, actual, where + " threads " + std::to_string(threads));
  }
  for (int persistence : { 0, 1, 2, 5, 20, 1000 })
  {
    digtest::ExpectSameEvents(digtest::ReferenceLevelGraphEvents(expected, persistence),
      dig::LevelGraphBuilder::SimplifyEvents(expected, persistence),
      where + " persistence " + std::to_string(persistence));
  }
  vtkSMPTools::Initialize(0);
  ++cases;
}
} // namespace

TEST(LevelGraph, BuildEqualsTheReferenceOnRandomSets)
{
  // Random blobs: layers by Tau 1 .. 10 from 26-path lengths (the builder's contract), from
  // 6-path lengths (inexact: points in three nodes), and layers drawn at random per voxel.
  std::mt19937 random(20261221u);
  int cases = 0, inexact = 0;
  // No voxel, one voxel.
  dig::VoxelSet tiny;
  ExpectBuildEqualsReference(tiny, {}, {}, "no voxel", cases);
  tiny.PushBack(dig::PackVoxel(3, -4, 5), dig::NaiveLabel, 0, 0);
  ExpectBuildEqualsReference(tiny, { 0 }, { 0 }, "one voxel", cases);
  for (int trial = 0; trial < 150; ++trial)
  {
    dig::VoxelSet blob = RandomBlob(random);
    if (blob.Empty())
    {
      continue;
    }
    const int connectivity = trial % 4 == 3 ? 6 : 26;
    const SetWithDistances measured(std::move(blob), random, connectivity);
    const dig::VoxelSet& set = measured.Set;
    const dig::VoxelIndex& index = measured.Index;
    const std::vector<std::int32_t>& distances = measured.Distances;
    const std::string where = "blob " + std::to_string(trial);
    for (int tau = 1 + trial % 3; tau <= 10; tau += 3)
    {
      ExpectBuildEqualsReference(set, TauLayers(distances, tau), distances,
        where + " connectivity " + std::to_string(connectivity) + " tau " + std::to_string(tau),
        cases);
    }
    std::vector<int> layer(set.Size());
    std::vector<std::int32_t> shuffled(set.Size());
    const int layers = 2 + int(random() % 4);
    for (std::size_t v = 0; v < set.Size(); ++v)
    {
      layer[v] = int(random() % unsigned(layers));
      shuffled[v] = std::int32_t(random() % 50);
    }
    dig::LevelGraph graph;
    digtest::ReferenceLevelGraph(index, set.Keys, layer, shuffled, graph);
    inexact += !graph.Exact;
    ExpectBuildEqualsReference(set, layer, shuffled, where + " random layers", cases);
  }
  // The shells of the test meshes, turned at random, at several resolutions, every Tau.
  auto meshes = digtest::KnownGenusMeshes();
  meshes.push_back({ "mug", digtest::MakeMug(), 1 });
  for (const auto& known : meshes)
  {
    for (int resolution : { 12, 24, 40 })
    {
      const unsigned turn = unsigned(random() % 1000);
      const SetWithDistances shell = TurnedShell(known.Mesh, turn, resolution, random);
      const dig::VoxelSet& set = shell.Set;
      const std::vector<std::int32_t>& distances = shell.Distances;
      for (int tau = 1; tau <= 10; ++tau)
      {
        ExpectBuildEqualsReference(set, TauLayers(distances, tau), distances,
          known.Name + " turn " + std::to_string(turn) + " resolution " +
            std::to_string(resolution) + " tau " + std::to_string(tau),
          cases);
      }
    }
  }
  std::printf(
    "%d cases compared with the reference (%d inexact random-layer ones)\n", cases, inexact);
  EXPECT_GE(cases, 700);
  EXPECT_GT(inexact, 0);
}

namespace
{
/// The paper's handle rule as the result holds it: the pairs' distances and each DIG's pair.
std::string DescribePaperRule(const dig::DIGExtractResult& r)
{
  std::ostringstream text;
  text << "paper handles " << r.PaperHandles << " at";
  for (int d : r.HandlePairDistances)
  {
    text << ' ' << d;
  }
  text << "; pair of each DIG";
  for (const dig::DIGCurve& c : r.DIGs)
  {
    text << ' ' << c.HandlePair;
  }
  return text.str();
}

/// DIGExtract with the paper's rule read on the level graph where it can be and on the voxels
/// everywhere: the same handle groups. Counts the cases, those with an exact graph, and those
/// with an exact graph and handles.
void ExpectPaperRuleOnTheGraphEqualsTheVoxels(const dig::VoxelSet& set,
  const std::vector<std::int32_t>& distances, dig::DIGExtractor extractor, const std::string& where,
  int counts[3])
{
  extractor.ComputeHandleLoops = false;
  dig::DIGExtractResult onGraph, onVoxels;
  extractor.PaperRuleOnVoxels = false;
  ASSERT_TRUE(extractor.Execute(set, distances, onGraph)) << where;
  extractor.PaperRuleOnVoxels = true;
  ASSERT_TRUE(extractor.Execute(set, distances, onVoxels)) << where;
  EXPECT_EQ(DescribePaperRule(onVoxels), DescribePaperRule(onGraph)) << where;
  ++counts[0];
  counts[1] += onGraph.Graph.Exact ? 1 : 0;
  counts[2] += onGraph.Graph.Exact && onGraph.PaperHandles > 0 ? 1 : 0;
}
} // namespace

TEST(DIGExtract, PaperRuleOnTheLevelGraphEqualsTheRuleOnTheVoxels)
{
  // Random blobs (many pieces, cavities, tunnels) with 26-path distances (an exact graph) and
  // 6-path ones (inexact: read on the voxels), and the shells of the test meshes turned at
  // random, from random seeds, at every Tau from 1 to 8, with a last level and at explicit
  // distances (slabs that cut a band: read on the voxels).
  std::mt19937 random(20261225u);
  int counts[3] = { 0, 0, 0 };
  for (int trial = 0; trial < 200; ++trial)
  {
    dig::VoxelSet blob = RandomBlob(random);
    if (blob.Empty())
    {
      continue;
    }
    const int connectivity = trial % 5 == 4 ? 6 : 26;
    const SetWithDistances measured(std::move(blob), random, connectivity);
    const dig::VoxelSet& set = measured.Set;
    const std::vector<std::int32_t>& distances = measured.Distances;
    const std::string where =
      "blob " + std::to_string(trial) + " connectivity " + std::to_string(connectivity);
    for (int tau = 1 + trial % 2; tau <= 8; tau += 2)
    {
      dig::DIGExtractor extractor;
      extractor.Tau = tau;
      ExpectPaperRuleOnTheGraphEqualsTheVoxels(
        set, distances, extractor, where + " tau " + std::to_string(tau), counts);
    }
    dig::DIGExtractor explicitLevels;
    explicitLevels.ExplicitDistances = { 1, 3, 4, 9, int(random() % 20) };
    ExpectPaperRuleOnTheGraphEqualsTheVoxels(
      set, distances, explicitLevels, where + " explicit distances", counts);
  }
  auto meshes = digtest::KnownGenusMeshes();
  meshes.push_back({ "mug", digtest::MakeMug(), 1 });
  for (const digtest::HandleShape& shape : digtest::HandleTestShapes())
  {
    meshes.push_back({ shape.Name, shape.Mesh, shape.Genus });
  }
  for (const auto& known : meshes)
  {
    for (int resolution : { 24, 48 })
    {
      const unsigned turn = unsigned(random() % 1000);
      const SetWithDistances shell = TurnedShell(known.Mesh, turn, resolution, random);
      const dig::VoxelSet& set = shell.Set;
      const std::vector<std::int32_t>& distances = shell.Distances;
      const std::string where =
        known.Name + " turn " + std::to_string(turn) + " resolution " + std::to_string(resolution);
      for (int tau = 1; tau <= 8; ++tau)
      {
        dig::DIGExtractor extractor;
        extractor.Tau = tau;
        ExpectPaperRuleOnTheGraphEqualsTheVoxels(
          set, distances, extractor, where + " tau " + std::to_string(tau), counts);
        // Levels that stop early, or a few far apart: the band after a level runs past its
        // slab, which is then read on the voxels.
        extractor.LastLevel = 1 + int(random() % 4);
        ExpectPaperRuleOnTheGraphEqualsTheVoxels(set, distances, extractor,
          where + " tau " + std::to_string(tau) + " last level " +
            std::to_string(extractor.LastLevel),
          counts);
        const int largest = *std::max_element(distances.begin(), distances.end());
        dig::DIGExtractor sparse;
        sparse.Tau = tau;
        for (int level = 0; level < 3; ++level)
        {
          sparse.ExplicitDistances.push_back(1 + int(random() % unsigned(std::max(1, largest))));
        }
        ExpectPaperRuleOnTheGraphEqualsTheVoxels(
          set, distances, sparse, where + " tau " + std::to_string(tau) + " sparse", counts);
      }
    }
  }
  std::printf("%d cases, %d with an exact level graph, %d of them with paper handles\n", counts[0],
    counts[1], counts[2]);
  EXPECT_GE(counts[1], 700);
  EXPECT_GE(counts[2], 100);
  EXPECT_GT(counts[0], counts[1]);
}

namespace
{
/// Every field of a DIGExtract result, one line per item, in the result's own order.
std::vector<std::string> DescribeResult(const dig::DIGExtractResult& r)
{
  std::vector<std::string> lines;
  auto list = [](const auto& values) {
    std::ostringstream text;
    for (const auto& v : values)
    {
      text << ' ' << +v;
    }
    return text.str();
  };
  auto add = [&lines](const std::ostringstream& text) { lines.push_back(text.str()); };
  std::ostringstream head;
  head << "levels" << list(r.LevelNumbers) << " at" << list(r.LevelDistances) << "; genus "
       << r.Genus << " cycle rank " << r.CycleRank << " persistence " << r.EventPersistence
       << " splits " << r.SplitEvents << " merges " << r.MergeEvents << " paper handles "
       << r.PaperHandles << " at" << list(r.HandlePairDistances) << "; articulation at"
       << list(r.ArticulationDistances);
  add(head);
  for (const dig::ArticulationEvent& event : r.Articulation)
  {
    std::ostringstream text;
    text << "event node " << event.Node << " distance " << event.Distance << " splits "
         << event.Splits << " merges " << event.Merges;
    add(text);
  }
  std::ostringstream nodes;
  nodes << "nodes " << r.Graph.Nodes.size() << " edges " << r.Graph.Edges.size() << " DIG of node"
        << list(r.DIGOfNode) << "; level of node" << list(r.NodeLevel);
  add(nodes);
  for (std::size_t d = 0; d < r.DIGs.size(); ++d)
  {
    const dig::DIGCurve& c = r.DIGs[d];
    std::ostringstream text;
    text << "DIG " << d << " level " << c.Level << " distance " << c.Distance << " node " << c.Node
         << " of " << c.LevelSetVoxels << " closed " << c.Closed << " zero-minimal "
         << c.ZeroMinimal << " pair " << c.HandlePair << " replacements " << c.SteinerReplacements
         << list(c.Replacements) << " simple " << c.SimplePixels << list(c.Simple) << " voxels"
         << list(c.Voxels) << " walks closed" << list(c.WalksClosed);
    add(text);
    for (const auto& walk : c.Walks)
    {
      std::ostringstream w;
      w << "  walk" << list(walk);
      add(w);
    }
  }
  for (const dig::HandleLoop& loop : r.HandleLoops)
  {
    std::ostringstream text;
    text << "loop from " << loop.Source << ":" << list(loop.Voxels);
    add(text);
  }
  return lines;
}

/// The reached voxels of a voxel image and their 26-path distances from `seeds`.
struct ExtractInput
{
  dig::VoxelSet Voxels;
  std::vector<std::int32_t> Distances;
};

ExtractInput DistancesFrom(const dig::VoxelSet& all, const std::vector<std::array<int, 3>>& seeds)
{
  dig::VoxelIndex index;
  index.Build(all.Keys);
  std::vector<std::int64_t> positions;
  for (const auto& seed : seeds)
  {
    positions.push_back(index.Find(seed[0], seed[1], seed[2]));
  }
  dig::GeodesicBFSResult bfs;
  EXPECT_TRUE(dig::GeodesicBFS().Execute(index, all.Size(), positions, bfs));
  ExtractInput input;
  for (std::size_t i = 0; i < all.Size(); ++i)
  {
    if (bfs.Distances[i] >= 0)
    {
      input.Voxels.PushBack(all.Keys[i], all.Labels[i], all.TriangleIds[i], all.Axes[i]);
      input.Distances.push_back(bfs.Distances[i]);
    }
  }
  return input;
}
} // namespace

TEST(DIGExtract, TheResultDoesNotDependOnTheThreadCount)
{
  // Every field of the result (DIGs with their walks, replacements and simple voxels, events,
  // handle pairs, handle loops) on 1 thread with the extractor's own index and on 2 threads
  // with the caller's, over shapes of genus 0 to 4, seeds
  // (extreme, on a handle, random, several at once), Tau and explicit distances.
  vtkSMPTools::SetBackend("STDThread");
  std::vector<digtest::HandleShape> shapes = digtest::HandleTestShapes();
  shapes.push_back(digtest::MakeImplicitTorus());
  shapes.push_back(digtest::MakeTwoArmedBody());
  shapes.push_back({ "mug", digtest::MakeMug(), 1, {} });
  shapes.push_back({ "icosahedron", digtest::MakeIcosahedron(), 0, {} });
  int cases = 0;
  for (std::size_t s = 0; s < shapes.size(); ++s)
  {
    const digtest::HandleShape shape = digtest::Rotated(shapes[s], unsigned(s) + 3);
    for (int resolution : { 48, 80 })
    {
      const auto image = Repaired(shape.Mesh, resolution);
      const dig::VoxelSet all = digtest::ReadVoxels(image).Set;
      const auto seeds = digtest::SeedVoxels(image, shape.SeedPoints, 8, unsigned(resolution + s));
      ASSERT_GE(seeds.size(), 8u);
      const std::vector<std::vector<std::array<int, 3>>> seedSets = { { seeds[0] }, { seeds[4] },
        { seeds[7] }, { seeds[1], seeds[5], seeds[7] } };
      for (std::size_t k = 0; k < seedSets.size(); ++k)
      {
        const ExtractInput input = DistancesFrom(all, seedSets[k]);
        for (int tau : { 1, 2, 3, 5, 0 })
        {
          dig::DIGExtractor extractor;
          extractor.Tau = std::max(tau, 1);
          if (tau == 0)
          {
            extractor.ExplicitDistances = { 2, 5, 6, 11, 12, 13, 30 };
          }
          std::vector<std::string> described[2];
          for (int threads : { 1, 2 })
          {
            vtkSMPTools::Initialize(threads);
            ASSERT_EQ(vtkSMPTools::GetEstimatedNumberOfThreads(), threads);
            dig::DIGExtractResult result;
            if (threads == 1)
            {
              ASSERT_TRUE(extractor.Execute(input.Voxels, input.Distances, result));
            }
            else // with the caller's index, as vtkDIGExtract runs it
            {
              dig::VoxelIndex index;
              index.Build(input.Voxels.Keys);
              ASSERT_TRUE(extractor.Execute(input.Voxels, index, input.Distances, result));
            }
            described[threads - 1] = DescribeResult(result);
          }
          const std::string where = shape.Name + " res " + std::to_string(resolution) +
            " seed set " + std::to_string(k) +
            (tau > 0 ? " tau " + std::to_string(tau) : " explicit distances");
          ASSERT_EQ(described[0].size(), described[1].size()) << where;
          for (std::size_t line = 0; line < described[0].size(); ++line)
          {
            ASSERT_EQ(described[0][line], described[1][line]) << where << " line " << line;
          }
          ++cases;
        }
      }
    }
  }
  vtkSMPTools::Initialize(0);
  std::printf("%d cases, each on 1 and 2 threads\n", cases);
}
