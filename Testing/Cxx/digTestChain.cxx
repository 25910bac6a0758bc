// SPDX-License-Identifier: BSD-3-Clause
#include "digTestChain.h"

#include "digGeodesicBFS.h"
#include "digMeshInput.h"
#include "digNames.h"
#include "digPipelineHelpers.h"
#include "digTestErrors.h"
#include "digVoxelDataIO.h"
#include "digVoxelSet.h"
#include "vtkDIGExtract.h"
#include "vtkGeodesicBFS.h"
#include "vtkGracefulRepair.h"
#include "vtkNaiveVoxelize.h"

#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkVariant.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <set>

namespace digtest
{

long long ChainRun::Value(const char* column) const
{
  EXPECT_TRUE(this->Has(column)) << "no column " << column;
  return this->Has(column) ? this->Table->GetValueByName(0, column).ToLongLong() : -999;
}

std::string ChainRun::Text(const char* column) const
{
  EXPECT_TRUE(this->Has(column)) << "no column " << column;
  return this->Has(column) ? this->Table->GetValueByName(0, column).ToString() : std::string();
}

bool ChainRun::Has(const char* column) const
{
  return this->Table && this->Table->GetNumberOfRows() == 1 &&
    this->Table->GetColumnByName(column) != nullptr;
}

namespace
{
/// GeodesicBFS, then DIGExtract unless the chain stops at the BFS, on `voxels`.
void Analyse(vtkDataSet* voxels, const ChainSettings& settings, ChainRun& run)
{
  run.Voxels = voxels;
  vtkNew<vtkGeodesicBFS> bfs;
  if (settings.Capture)
  {
    settings.Capture->Watch(bfs);
  }
  bfs->SetInputData(voxels);
  const auto& seeds = settings.Seeds;
  if (seeds.size() == 1)
  {
    bfs->SetSeedMode(vtkGeodesicBFS::VOXEL);
    bfs->SetSeedVoxel(seeds[0][0], seeds[0][1], seeds[0][2]);
  }
  else if (seeds.size() > 1)
  {
    const double xi = dig::GetFieldValue(voxels, dig::names::ScaleFactor, 1.0);
    vtkNew<vtkPoints> points;
    for (const auto& s : seeds)
    {
      points->InsertNextPoint(s[0] / xi, s[1] / xi, s[2] / xi);
    }
    vtkNew<vtkPolyData> cloud;
    cloud->SetPoints(points);
    bfs->SetSeedsData(cloud);
  }
  if (settings.ConfigureBFS)
  {
    settings.ConfigureBFS(bfs);
  }
  if (settings.Last == ChainStage::GeodesicBFS)
  {
    bfs->Update();
    run.Distances = bfs->GetOutput();
    return;
  }
  vtkNew<vtkDIGExtract> extract;
  if (settings.Capture)
  {
    settings.Capture->Watch(extract);
  }
  extract->SetInputConnection(bfs->GetOutputPort());
  extract->SetTau(settings.Tau);
  for (int d : settings.Distances)
  {
    extract->AddExplicitDistance(d);
  }
  if (settings.ConfigureExtract)
  {
    settings.ConfigureExtract(extract);
  }
  extract->Update();
  run.Distances = bfs->GetOutput();
  run.DIGs = extract->GetDIGs();
  run.Graph = extract->GetLevelGraph();
  run.Table = extract->GetTopology();
  run.HandleLoops = extract->GetHandleLoops();
  run.Articulation = extract->GetArticulationPoints();
}
} // namespace

ChainRun RunChain(vtkPolyData* mesh, const ChainSettings& settings)
{
  vtkNew<vtkNaiveVoxelize> voxelize;
  if (settings.Capture)
  {
    settings.Capture->Watch(voxelize);
  }
  voxelize->SetInputData(mesh);
  if (settings.ScaleFactor > 0)
  {
    voxelize->SetSizingModeToScaleFactor();
    voxelize->SetScaleFactor(settings.ScaleFactor);
  }
  else
  {
    voxelize->SetResolution(settings.Resolution);
  }
  voxelize->SetOutputType(settings.OutputType);
  ChainRun run;
  if (settings.Last == ChainStage::NaiveVoxelize)
  {
    voxelize->Update();
    run.Naive = run.Voxels = voxelize->GetOutput();
    return run;
  }
  vtkNew<vtkGracefulRepair> repair;
  if (settings.Capture)
  {
    settings.Capture->Watch(repair);
  }
  repair->SetInputConnection(voxelize->GetOutputPort());
  repair->SetSourceData(mesh);
  if (settings.ConfigureRepair)
  {
    settings.ConfigureRepair(repair);
  }
  repair->Update();
  run.Naive = voxelize->GetOutput();
  run.Voxels = repair->GetOutput();
  if (settings.Last != ChainStage::GracefulRepair)
  {
    Analyse(run.Voxels, settings, run);
  }
  return run;
}

ChainRun RunAnalysis(vtkDataSet* voxels, const ChainSettings& settings)
{
  ChainRun run;
  Analyse(voxels, settings, run);
  return run;
}

vtkSmartPointer<vtkImageData> Repaired(vtkPolyData* mesh, int resolution, double scaleFactor)
{
  ChainSettings settings;
  settings.Last = ChainStage::GracefulRepair;
  settings.Resolution = resolution;
  settings.ScaleFactor = scaleFactor;
  return vtkImageData::SafeDownCast(RunChain(mesh, settings).Voxels);
}

ChainRun Extract(vtkDataSet* voxels, const std::vector<std::array<int, 3>>& seeds, int tau,
  const std::vector<int>& distances, const std::function<void(vtkDIGExtract*)>& configure)
{
  ChainSettings settings;
  settings.Seeds = seeds;
  settings.Tau = tau;
  settings.Distances = distances;
  settings.ConfigureExtract = configure;
  return RunAnalysis(voxels, settings);
}

ChainRun Extract(vtkDataSet* voxels, const std::array<int, 3>& seed, int tau,
  const std::vector<int>& distances, const std::function<void(vtkDIGExtract*)>& configure)
{
  return Extract(voxels, std::vector<std::array<int, 3>>{ seed }, tau, distances, configure);
}

ImageVoxelSet ReadVoxels(vtkDataSet* voxels)
{
  ImageVoxelSet result;
  std::string error;
  EXPECT_TRUE(dig::ReadVoxelSet(voxels, result.Set, result.ScaleFactor, error)) << error;
  return result;
}

std::vector<std::array<int, 3>> SeedVoxels(vtkDataSet* voxels,
  const std::vector<std::array<double, 3>>& points, std::size_t count, unsigned randomSeed)
{
  const ImageVoxelSet read = ReadVoxels(voxels);
  const dig::VoxelSet& set = read.Set;
  std::vector<std::array<int, 3>> seeds;
  std::set<std::array<int, 3>> taken;
  auto add = [&](const std::array<int, 3>& c) {
    if (taken.insert(c).second)
    {
      seeds.push_back(c);
    }
  };
  auto at = [&set](std::size_t i) {
    const auto c = dig::UnpackVoxel(set.Keys[i]);
    return std::array<int, 3>{ { c[0], c[1], c[2] } };
  };
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int sign : { -1, 1 })
    {
      std::size_t best = 0;
      for (std::size_t i = 1; i < set.Size(); ++i)
      {
        if (sign * at(i)[axis] > sign * at(best)[axis])
        {
          best = i;
        }
      }
      add(at(best));
    }
  }
  dig::VoxelIndex index;
  index.Build(set.Keys);
  for (const auto& p : points)
  {
    const dig::Point3 scaled{ { p[0] * read.ScaleFactor, p[1] * read.ScaleFactor,
      p[2] * read.ScaleFactor } };
    const std::int64_t nearest =
      dig::GeodesicBFS::NearestVoxel(index, set.Keys, scaled, std::numeric_limits<double>::max());
    if (nearest >= 0)
    {
      add(at(std::size_t(nearest)));
    }
  }
  std::mt19937 engine(randomSeed);
  while (seeds.size() < std::min(count, set.Size()))
  {
    add(at(std::size_t(engine() % set.Size())));
  }
  return seeds;
}

std::array<int, 3> NearestVoxel(vtkDataSet* voxels, const std::array<double, 3>& point)
{
  const ImageVoxelSet read = ReadVoxels(voxels);
  dig::VoxelIndex index;
  index.Build(read.Set.Keys);
  const double xi = read.ScaleFactor;
  const std::int64_t nearest = dig::GeodesicBFS::NearestVoxel(index, read.Set.Keys,
    { { point[0] * xi, point[1] * xi, point[2] * xi } }, std::numeric_limits<double>::max());
  const auto c = dig::UnpackVoxel(read.Set.Keys[std::size_t(std::max<std::int64_t>(nearest, 0))]);
  return { { c[0], c[1], c[2] } };
}

std::vector<std::array<int, 3>> SpreadSeeds(vtkDataSet* voxels)
{
  const dig::VoxelSet set = ReadVoxels(voxels).Set;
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

std::string Format(const std::array<int, 3>& voxel)
{
  return "(" + std::to_string(voxel[0]) + "," + std::to_string(voxel[1]) + "," +
    std::to_string(voxel[2]) + ")";
}

} // namespace digtest
