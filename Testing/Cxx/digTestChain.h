// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digTestChain.h
 * @brief Test support: the suite's chain (NaiveVoxelize -> GracefulRepair -> GeodesicBFS ->
 * DIGExtract) on a mesh or on voxels, each stage's output kept, and seed sets (extreme points,
 * named points, random surface voxels).
 */
#ifndef digTestChain_h
#define digTestChain_h

#include "digVoxelSet.h"

#include <vtkDataSet.h>
#include <vtkImageData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTable.h>

#include <array>
#include <functional>
#include <string>
#include <vector>

class vtkDIGExtract;
class vtkGeodesicBFS;
class vtkGracefulRepair;

namespace digtest
{
class MessageCapture;

/// The stages of the chain, in order.
enum class ChainStage
{
  NaiveVoxelize,
  GracefulRepair,
  GeodesicBFS,
  DIGExtract
};

/// What RunChain and RunAnalysis run: each filter's defaults but for these.
struct ChainSettings
{
  ChainStage Last = ChainStage::DIGExtract; ///< the chain stops after this stage
  int Resolution = 64;                      ///< NaiveVoxelize's
  double ScaleFactor = 0; ///< > 0: NaiveVoxelize sizes the lattice by ScaleFactor instead
  int OutputType = 0;     ///< NaiveVoxelize's: vtkNaiveVoxelize::IMAGE (0) or VOXEL_LIST
  /// GeodesicBFS's seeds, lattice voxels: none, its own seed mode; one, Voxel mode; several,
  /// one multi-source search (the Seeds input).
  std::vector<std::array<int, 3>> Seeds;
  int Tau = 5;                ///< DIGExtract's
  std::vector<int> Distances; ///< DIGExtract's explicit distances
  /// Called on each filter after the settings above, before it runs.
  std::function<void(vtkGracefulRepair*)> ConfigureRepair;
  std::function<void(vtkGeodesicBFS*)> ConfigureBFS;
  std::function<void(vtkDIGExtract*)> ConfigureExtract;
  MessageCapture* Capture = nullptr; ///< watches every stage that runs
};

/// The outputs of the stages that ran (null for the others).
struct ChainRun
{
  vtkSmartPointer<vtkDataSet> Naive; ///< NaiveVoxelize's
  /// The voxels the analysis runs on: GracefulRepair's output (NaiveVoxelize's when the chain
  /// stops there; the given voxels for RunAnalysis).
  vtkSmartPointer<vtkDataSet> Voxels;
  vtkSmartPointer<vtkDataSet> Distances; ///< GeodesicBFS's
  vtkSmartPointer<vtkPolyData> DIGs;     ///< DIGExtract's ports 0 to 4
  vtkSmartPointer<vtkPolyData> Graph;
  vtkSmartPointer<vtkTable> Table;
  vtkSmartPointer<vtkPolyData> HandleLoops;
  vtkSmartPointer<vtkPolyData> Articulation;
  /// A column of the one-row topology table (a failure when there is none).
  long long Value(const char* column) const;
  std::string Text(const char* column) const;
  bool Has(const char* column) const;
};

/// The chain on a mesh, from NaiveVoxelize to settings.Last.
ChainRun RunChain(vtkPolyData* mesh, const ChainSettings& settings);
/// The chain's analysis on voxels (an image or a voxel list of the suite): GeodesicBFS, then
/// DIGExtract unless settings.Last is GeodesicBFS.
ChainRun RunAnalysis(vtkDataSet* voxels, const ChainSettings& settings);

/// The repaired voxel image of a mesh (NaiveVoxelize at `resolution`, or at `scaleFactor` when
/// it is positive, then GracefulRepair).
vtkSmartPointer<vtkImageData> Repaired(vtkPolyData* mesh, int resolution, double scaleFactor = 0);

/// RunAnalysis from the seed voxels with `tau` (and explicit `distances` when given);
/// `configure` may set more DIGExtract properties.
ChainRun Extract(vtkDataSet* voxels, const std::vector<std::array<int, 3>>& seeds, int tau,
  const std::vector<int>& distances = {},
  const std::function<void(vtkDIGExtract*)>& configure = {});
ChainRun Extract(vtkDataSet* voxels, const std::array<int, 3>& seed, int tau,
  const std::vector<int>& distances = {},
  const std::function<void(vtkDIGExtract*)>& configure = {});

/// The voxels of an image or voxel list of the suite, with their scale factor.
struct ImageVoxelSet
{
  dig::VoxelSet Set;
  double ScaleFactor = 0;
};
ImageVoxelSet ReadVoxels(vtkDataSet* voxels);

/// Seeds spread over the object: the voxels of least and greatest x, y and z (ties: lowest
/// key), the voxels nearest to `points` (world coordinates), then voxels drawn at random from
/// `randomSeed` until there are `count`, all distinct.
std::vector<std::array<int, 3>> SeedVoxels(vtkDataSet* voxels,
  const std::vector<std::array<double, 3>>& points, std::size_t count, unsigned randomSeed);

/// The voxel nearest to a world point.
std::array<int, 3> NearestVoxel(vtkDataSet* voxels, const std::array<double, 3>& point);

/// Four seeds by farthest-point sampling: the voxel of least x, then each time the voxel
/// farthest (Euclidean) from the seeds so far.
std::vector<std::array<int, 3>> SpreadSeeds(vtkDataSet* voxels);

/// "(x,y,z)".
std::string Format(const std::array<int, 3>& voxel);

} // namespace digtest

#endif
