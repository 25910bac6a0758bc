// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digDIGTestChain.h
 * @brief Test support for the DIGExtract tests: the chain up to DIGExtract on a mesh, its
 * outputs, and seed sets (extreme points, named points, random surface voxels).
 */
#ifndef digDIGTestChain_h
#define digDIGTestChain_h

#include "digVoxelSet.h"

#include <vtkImageData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTable.h>

#include <array>
#include <functional>
#include <string>
#include <vector>

class vtkDIGExtract;

namespace digtest
{

/// The repaired voxel image of a mesh (NaiveVoxelize at `resolution`, or at `scaleFactor` when
/// it is positive, then GracefulRepair).
vtkSmartPointer<vtkImageData> Repaired(vtkPolyData* mesh, int resolution, double scaleFactor = 0);

/// The outputs of GeodesicBFS and DIGExtract on a voxel image.
struct ChainRun
{
  vtkSmartPointer<vtkImageData> Distances;
  vtkSmartPointer<vtkPolyData> DIGs;
  vtkSmartPointer<vtkPolyData> Graph;
  vtkSmartPointer<vtkTable> Table;
  vtkSmartPointer<vtkPolyData> HandleLoops;
  vtkSmartPointer<vtkPolyData> Articulation;
  long long Value(const char* column) const;
  std::string Text(const char* column) const;
  bool Has(const char* column) const;
};

/// GeodesicBFS from the seed voxels (lattice coordinates; several: one multi-source search),
/// then DIGExtract with `tau` (and explicit `distances` when given); `configure` may set more
/// DIGExtract properties.
ChainRun Extract(vtkImageData* voxels, const std::vector<std::array<int, 3>>& seeds, int tau,
  const std::vector<int>& distances = {},
  const std::function<void(vtkDIGExtract*)>& configure = {});
ChainRun Extract(vtkImageData* voxels, const std::array<int, 3>& seed, int tau,
  const std::vector<int>& distances = {},
  const std::function<void(vtkDIGExtract*)>& configure = {});

/// The voxels of an image of the suite, with their scale factor.
struct ImageVoxelSet
{
  dig::VoxelSet Set;
  double ScaleFactor = 0;
};
ImageVoxelSet ReadVoxels(vtkImageData* voxels);

/// Seeds spread over the object: the voxels of least and greatest x, y and z (ties: lowest
/// key), the voxels nearest to `points` (world coordinates), then voxels drawn at random from
/// `randomSeed` until there are `count`, all distinct.
std::vector<std::array<int, 3>> SeedVoxels(vtkImageData* voxels,
  const std::vector<std::array<double, 3>>& points, std::size_t count, unsigned randomSeed);

/// The voxel nearest to a world point.
std::array<int, 3> NearestVoxel(vtkImageData* voxels, const std::array<double, 3>& point);

/// Four seeds by farthest-point sampling: the voxel of least x, then each time the voxel
/// farthest (Euclidean) from the seeds so far.
std::vector<std::array<int, 3>> SpreadSeeds(vtkImageData* voxels);

/// "(x,y,z)".
std::string Format(const std::array<int, 3>& voxel);

} // namespace digtest

#endif
