// SPDX-License-Identifier: BSD-3-Clause
#include "digDIGTestChain.h"

#include "digGeodesicBFS.h"
#include "digNames.h"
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

vtkSmartPointer<vtkImageData> Repaired(vtkPolyData* mesh, int resolution, double scaleFactor)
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

ChainRun Extract(vtkImageData* voxels, const std::vector<std::array<int, 3>>& seeds, int tau,
  const std::vector<int>& distances, const std::function<void(vtkDIGExtract*)>& configure)
{
  vtkNew<vtkGeodesicBFS> bfs;
  bfs->SetInputData(voxels);
  if (seeds.size() == 1)
  {
    bfs->SetSeedMode(vtkGeodesicBFS::VOXEL);
    bfs->SetSeedVoxel(seeds[0][0], seeds[0][1], seeds[0][2]);
  }
  else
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
  vtkNew<vtkDIGExtract> extract;
  extract->SetInputConnection(bfs->GetOutputPort());
  extract->SetTau(tau);
  for (int d : distances)
  {
    extract->AddExplicitDistance(d);
  }
  if (configure)
  {
    configure(extract);
  }
  extract->Update();
  ChainRun run;
  run.Distances = bfs->GetImageDataOutput();
  run.DIGs = extract->GetDIGs();
  run.Graph = extract->GetLevelGraph();
  run.Table = extract->GetTopology();
  run.HandleLoops = extract->GetHandleLoops();
  run.Articulation = extract->GetArticulationPoints();
  return run;
}

ChainRun Extract(vtkImageData* voxels, const std::array<int, 3>& seed, int tau,
  const std::vector<int>& distances, const std::function<void(vtkDIGExtract*)>& configure)
{
  return Extract(voxels, std::vector<std::array<int, 3>>{ seed }, tau, distances, configure);
}

ImageVoxelSet ReadVoxels(vtkImageData* voxels)
{
  ImageVoxelSet result;
  std::string error;
  EXPECT_TRUE(dig::ReadVoxelSet(voxels, result.Set, result.ScaleFactor, error)) << error;
  return result;
}

std::vector<std::array<int, 3>> SeedVoxels(vtkImageData* voxels,
  const std::vector<std::array<double, 3>>& points, std::size_t count, unsigned randomSeed)
{
  const ImageVoxelSet read = ReadVoxels(voxels);
  const dig::VoxelSet& set = read.Set;
  std::vector<std::array<int, 3>> seeds;
  std::set<std::array<int, 3>> taken;
  auto add = [&](const std::array<int, 3>& c)
  {
    if (taken.insert(c).second)
    {
      seeds.push_back(c);
    }
  };
  auto at = [&set](std::size_t i)
  {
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

std::array<int, 3> NearestVoxel(vtkImageData* voxels, const std::array<double, 3>& point)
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

std::vector<std::array<int, 3>> SpreadSeeds(vtkImageData* voxels)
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
