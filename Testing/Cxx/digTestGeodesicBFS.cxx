// SPDX-License-Identifier: BSD-3-Clause
#include "digTestGeodesicBFS.h"

#include "digMeshInput.h"
#include "digNames.h"
#include "digPipelineHelpers.h"
#include "digTestChain.h"
#include "digVoxelDataIO.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <queue>
#include <utility>

namespace digtest
{

namespace
{
bool IsNeighborStep(int dx, int dy, int dz, int connectivity)
{
  const int nonZero = (dx != 0) + (dy != 0) + (dz != 0);
  if (nonZero == 0)
  {
    return false;
  }
  switch (connectivity)
  {
    case 6:
      return nonZero == 1;
    case 18:
      return nonZero <= 2;
    default:
      return true; // 26
  }
}
} // namespace

std::vector<Coord> Neighbors(const Coord& c, int connectivity)
{
  std::vector<Coord> result;
  for (int dz = -1; dz <= 1; ++dz)
  {
    for (int dy = -1; dy <= 1; ++dy)
    {
      for (int dx = -1; dx <= 1; ++dx)
      {
        if (IsNeighborStep(dx, dy, dz, connectivity))
        {
          result.push_back({ c[0] + dx, c[1] + dy, c[2] + dz });
        }
      }
    }
  }
  return result;
}

DistanceMap ReferenceBFS(
  const std::set<Coord>& domain, const std::vector<Coord>& seeds, int connectivity, int cutOff)
{
  DistanceMap distance;
  std::queue<Coord> queue;
  for (const Coord& s : seeds)
  {
    if (domain.count(s) && !distance.count(s))
    {
      distance[s] = 0;
      queue.push(s);
    }
  }
  while (!queue.empty())
  {
    const Coord c = queue.front();
    queue.pop();
    const int d = distance[c];
    if (cutOff >= 0 && d >= cutOff)
    {
      continue;
    }
    for (const Coord& n : Neighbors(c, connectivity))
    {
      if (domain.count(n) && !distance.count(n))
      {
        distance[n] = d + 1;
        queue.push(n);
      }
    }
  }
  return distance;
}

int Chebyshev(int du, int dv)
{
  return std::max(std::abs(du), std::abs(dv));
}

std::set<Coord> ImageVoxels::Domain(bool naiveOnly) const
{
  std::set<Coord> result;
  for (std::size_t i = 0; i < this->Coords.size(); ++i)
  {
    if (!naiveOnly || this->Labels[i] == dig::NaiveLabel)
    {
      result.insert(this->Coords[i]);
    }
  }
  return result;
}

ImageVoxels ReadImageVoxels(vtkImageData* image)
{
  ImageVoxels result;
  auto* labels =
    vtkUnsignedCharArray::SafeDownCast(image->GetCellData()->GetArray(dig::names::VoxelLabel));
  EXPECT_NE(labels, nullptr);
  if (!labels)
  {
    return result;
  }
  int e[6];
  image->GetExtent(e);
  const int nx = e[1] - e[0], ny = e[3] - e[2], nz = e[5] - e[4];
  EXPECT_EQ(vtkIdType(nx) * ny * nz, labels->GetNumberOfTuples());
  for (int k = 0; k < nz; ++k)
  {
    for (int j = 0; j < ny; ++j)
    {
      for (int i = 0; i < nx; ++i)
      {
        const vtkIdType cell = i + vtkIdType(nx) * (j + vtkIdType(ny) * k);
        const std::uint8_t label = labels->GetValue(cell);
        if (label != dig::EmptyLabel)
        {
          const Coord c{ e[0] + i, e[2] + j, e[4] + k };
          result.Coords.push_back(c);
          result.Cells.push_back(cell);
          result.Labels.push_back(label);
          result.CellOf[c] = cell;
        }
      }
    }
  }
  return result;
}

VoxelImage::VoxelImage(vtkSmartPointer<vtkImageData> image)
  : Image(std::move(image))
  , Voxels(ReadImageVoxels(this->Image))
  , Domain(this->Voxels.Domain(false))
  , Xi(dig::GetFieldValue(this->Image, dig::names::ScaleFactor, 0))
{
}

vtkIntArray* DistanceArray(vtkImageData* image)
{
  return vtkIntArray::SafeDownCast(image->GetCellData()->GetArray(dig::names::GeodesicDistance));
}

vtkSmartPointer<vtkImageData> Voxelize(vtkPolyData* mesh, int resolution, bool repair)
{
  ChainSettings settings;
  settings.Resolution = resolution;
  settings.Last = repair ? ChainStage::GracefulRepair : ChainStage::NaiveVoxelize;
  return vtkImageData::SafeDownCast(RunChain(mesh, settings).Voxels);
}

vtkSmartPointer<vtkImageData> RunBFS(vtkImageData* image,
  const std::function<void(vtkGeodesicBFS*)>& configure, MessageCapture* capture)
{
  ChainSettings settings;
  settings.Last = ChainStage::GeodesicBFS;
  settings.ConfigureBFS = configure;
  settings.Capture = capture;
  return vtkImageData::SafeDownCast(RunAnalysis(image, settings).Distances);
}

void ExpectMatchesReference(vtkImageData* output, const ImageVoxels& voxels,
  const std::set<Coord>& domain, const DistanceMap& reference, const std::string& what)
{
  SCOPED_TRACE(what);
  vtkIntArray* distance = DistanceArray(output);
  ASSERT_NE(distance, nullptr);
  ASSERT_EQ(distance->GetNumberOfTuples(), output->GetNumberOfCells());
  // Empty cells are -1.
  vtkIdType nonEmptyReached = 0;
  for (vtkIdType cell = 0; cell < distance->GetNumberOfTuples(); ++cell)
  {
    nonEmptyReached += distance->GetValue(cell) >= 0;
  }
  std::size_t mismatches = 0;
  int maximum = -1;
  for (std::size_t i = 0; i < voxels.Coords.size(); ++i)
  {
    const Coord& c = voxels.Coords[i];
    const auto found = reference.find(c);
    const int expected = domain.count(c) && found != reference.end() ? found->second : -1;
    const int got = distance->GetValue(voxels.Cells[i]);
    if (got != expected && mismatches++ < 5)
    {
      ADD_FAILURE() << "voxel (" << c[0] << ", " << c[1] << ", " << c[2] << "): distance " << got
                    << ", reference " << expected;
    }
    maximum = std::max(maximum, expected);
  }
  EXPECT_EQ(mismatches, 0u);
  EXPECT_EQ(nonEmptyReached, vtkIdType(reference.size())) << "reached cells outside the voxels";
  EXPECT_EQ(dig::GetFieldValue(output, "LargestGeodesicDistance", -2), maximum);
  EXPECT_EQ(dig::GetFieldValue(output, "NumberOfReachedVoxels", -2), double(reference.size()));
  EXPECT_EQ(dig::GetFieldValue(output, "NumberOfUnreachedVoxels", -2),
    double(domain.size() - reference.size()));
}

void ExpectBFSInvariants(vtkImageData* output, const ImageVoxels& voxels,
  const std::set<Coord>& domain, int connectivity, bool complete, const std::string& what)
{
  SCOPED_TRACE(what);
  vtkIntArray* distance = DistanceArray(output);
  ASSERT_NE(distance, nullptr);
  auto at = [&](const Coord& c) {
    const auto cell = voxels.CellOf.find(c);
    return cell == voxels.CellOf.end() ? -1 : distance->GetValue(cell->second);
  };
  std::size_t failures = 0, zeros = 0;
  for (const Coord& c : voxels.Coords)
  {
    const int d = at(c);
    if (!domain.count(c))
    {
      EXPECT_EQ(d, -1);
      continue;
    }
    if (d < 0)
    {
      continue;
    }
    zeros += d == 0;
    bool hasParent = d == 0;
    for (const Coord& n : Neighbors(c, connectivity))
    {
      if (!domain.count(n))
      {
        continue;
      }
      const int e = at(n);
      if (e < 0)
      {
        // Only a cut-off search leaves a domain neighbor of a reached voxel unreached.
        if (complete && failures++ < 5)
        {
          ADD_FAILURE() << "reached voxel with an unreached domain neighbor";
        }
        continue;
      }
      if (std::abs(e - d) > 1 && failures++ < 5)
      {
        ADD_FAILURE() << "neighbors at distances " << d << " and " << e;
      }
      hasParent = hasParent || e == d - 1;
    }
    if (!hasParent && failures++ < 5)
    {
      ADD_FAILURE() << "voxel (" << c[0] << ", " << c[1] << ", " << c[2] << ") at distance " << d
                    << " has no neighbor at " << d - 1;
    }
  }
  EXPECT_EQ(failures, 0u);
  EXPECT_GE(zeros, 1u);
}

std::vector<Coord> SeedVoxelsOf(vtkImageData* output)
{
  std::vector<Coord> result;
  auto* seeds = vtkIntArray::SafeDownCast(output->GetFieldData()->GetArray("SeedVoxels"));
  EXPECT_NE(seeds, nullptr);
  if (seeds)
  {
    EXPECT_EQ(seeds->GetNumberOfComponents(), 3);
    for (vtkIdType i = 0; i < seeds->GetNumberOfTuples(); ++i)
    {
      result.push_back({ seeds->GetTypedComponent(i, 0), seeds->GetTypedComponent(i, 1),
        seeds->GetTypedComponent(i, 2) });
    }
  }
  return result;
}

Coord NearestVoxelBruteForce(const ImageVoxels& voxels, const std::set<Coord>& domain,
  const double world[3], double xi, double* distanceOut)
{
  double best = 1e300;
  Coord result{ 0, 0, 0 };
  for (const Coord& c : voxels.Coords) // cell order = key order
  {
    if (!domain.count(c))
    {
      continue;
    }
    double d2 = 0;
    for (int a = 0; a < 3; ++a)
    {
      d2 += (c[a] - world[a] * xi) * (c[a] - world[a] * xi);
    }
    if (d2 < best)
    {
      best = d2;
      result = c;
    }
  }
  if (distanceOut)
  {
    *distanceOut = std::sqrt(best);
  }
  return result;
}

vtkSmartPointer<vtkPolyData> PointCloud(const std::vector<std::array<double, 3>>& points)
{
  vtkNew<vtkPoints> p;
  vtkNew<vtkCellArray> vertices;
  for (const auto& q : points)
  {
    const vtkIdType id = p->InsertNextPoint(q.data());
    vertices->InsertNextCell(1, &id);
  }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(p);
  cloud->SetVerts(vertices);
  return cloud;
}

} // namespace digtest
