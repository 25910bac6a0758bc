// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkGeodesicBFS
 * @brief Geodesic distance d_g(s, v) on the voxel surface: shortest 26-path (or 18-, 6-path)
 * length from a seed voxel, by breadth-first search inside the voxel set.
 *
 * Input port 0: a voxel image or voxel list of the suite (NaiveVoxelize or GracefulRepair
 * output); the output has the same representation. Optional
 * input port 1 (`Seeds`): a vtkPointSet whose points, in world coordinates, are all seeds
 * (multi-source distance: the distance to the nearest seed); when connected it overrides
 * `SeedMode`.
 *
 * Seeds (`SeedMode`):
 * - AUTOMATIC (default): the first domain voxel in cell order (lowest z, then y, then x). It
 *   exists for any non-empty input, so the filter works as soon as it is applied.
 * - POINT: `SeedPoint` in world coordinates; the nearest domain voxel is used.
 * - VOXEL: `SeedVoxel`, lattice coordinates (i, j, k) of a domain voxel, for scripts.
 * A world seed farther than `SeedTolerance` voxels (Euclidean, default 2) from every domain
 * voxel is an error, not a silent jump across the object.
 *
 * `SeedEveryComponent` (default on): a 26-component of the domain that holds no seed gets one,
 * its first voxel in cell order, so that every component has distances and DIGExtract analyses
 * the whole object (one seed per component); off, such components stay unreached (-1).
 *
 * `Domain` (vtkVoxelTopology::VoxelDomain, as VoxelTopology's): ALL_VOXELS (VoxelLabel != 0,
 * default) or NAIVE_ONLY. `Connectivity` 26 (default, the paper), 18 or 6. `MaximumDistance`
 * >= 0 stops the search after that distance (-1: none).
 *
 * Output: the input plus the voxel array `GeodesicDistance` (int32; -1 where empty, outside
 * the domain or unreached). Field data: `SeedVoxels` (lattice coordinates, one tuple per seed:
 * the given seeds, then those SeedEveryComponent added), `NumberOfGivenSeeds`,
 * `GeodesicConnectivity`, `LargestGeodesicDistance`, `NumberOfReachedVoxels`,
 * `NumberOfUnreachedVoxels` (domain voxels). Linear time and memory in the number of domain
 * voxels (plus one component labelling when some voxel is left unreached).
 * @sa dig::GeodesicBFS
 */
#ifndef vtkGeodesicBFS_h
#define vtkGeodesicBFS_h

#include "DIGFiltersModule.h"
#include "digSetMacros.h"
#include "vtkVoxelTopology.h" // for VoxelDomain

#include <vtkDataSetAlgorithm.h>

#include <cstdint>
#include <vector>

class vtkAlgorithmOutput;
class vtkDataObject;
class vtkPointSet;
namespace dig
{
class VoxelIndex;
class VoxelSet;
}

class DIGFILTERS_EXPORT vtkGeodesicBFS : public vtkDataSetAlgorithm
{
public:
  static vtkGeodesicBFS* New();
  vtkTypeMacro(vtkGeodesicBFS, vtkDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum SeedModes
  {
    AUTOMATIC = 0,
    POINT = 1,
    VOXEL = 2
  };

  ///@{
  /// How the seed is chosen when no Seeds input is connected. Default AUTOMATIC.
  vtkSetClampMacro(SeedMode, int, AUTOMATIC, VOXEL);
  vtkGetMacro(SeedMode, int);
  ///@}

  ///@{
  /// Seed in world coordinates (POINT mode).
  vtkSetVector3Macro(SeedPoint, double);
  vtkGetVector3Macro(SeedPoint, double);
  ///@}

  ///@{
  /// Seed voxel in lattice coordinates (VOXEL mode).
  vtkSetVector3Macro(SeedVoxel, int);
  vtkGetVector3Macro(SeedVoxel, int);
  ///@}

  ///@{
  /// Largest distance, in voxels, from a world seed to the voxel that stands for it. Default 2.
  digSetClampNotNaNMacro(SeedTolerance, 0.0, 1.0e6);
  vtkGetMacro(SeedTolerance, double);
  ///@}

  ///@{
  /// Give every 26-component of the domain without a seed its first voxel as a seed. Default on.
  vtkSetMacro(SeedEveryComponent, vtkTypeBool);
  vtkGetMacro(SeedEveryComponent, vtkTypeBool);
  vtkBooleanMacro(SeedEveryComponent, vtkTypeBool);
  ///@}

  ///@{
  /// Which voxels the paths may use (vtkVoxelTopology::VoxelDomain). Default ALL_VOXELS.
  vtkSetClampMacro(Domain, int, vtkVoxelTopology::ALL_VOXELS, vtkVoxelTopology::NAIVE_ONLY);
  vtkGetMacro(Domain, int);
  ///@}

  ///@{
  /// Neighborhood of a path step: 26 (default), 18 or 6; other values are refused at execution.
  vtkSetMacro(Connectivity, int);
  vtkGetMacro(Connectivity, int);
  ///@}

  ///@{
  /// Stop the search after this distance; -1 (default) for no cut-off.
  vtkSetClampMacro(MaximumDistance, int, -1, VTK_INT_MAX);
  vtkGetMacro(MaximumDistance, int);
  ///@}

  /// Optional seed points (input port 1).
  void SetSeedsConnection(vtkAlgorithmOutput* output);
  void SetSeedsData(vtkDataObject* seeds);

protected:
  vtkGeodesicBFS();
  ~vtkGeodesicBFS() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// Every request through dig::GuardedProcessRequest (digPipelineHelpers.h).
  vtkTypeBool ProcessRequest(
    vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int SeedMode = AUTOMATIC;
  double SeedPoint[3] = { 0.0, 0.0, 0.0 };
  int SeedVoxel[3] = { 0, 0, 0 };
  double SeedTolerance = 2.0;
  int Domain = vtkVoxelTopology::ALL_VOXELS;
  int Connectivity = 26;
  int MaximumDistance = -1;
  vtkTypeBool SeedEveryComponent = 1;

private:
  /// The given seeds as positions in the domain list (false, with an error, when one is not
  /// on the domain).
  bool FindGivenSeeds(vtkPointSet* seedPoints, const dig::VoxelIndex& index,
    const std::vector<std::uint64_t>& keys, double xi, std::vector<std::int64_t>& seeds);
  vtkGeodesicBFS(const vtkGeodesicBFS&) = delete;
  void operator=(const vtkGeodesicBFS&) = delete;
};

#endif
