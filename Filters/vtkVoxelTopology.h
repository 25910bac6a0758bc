// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkVoxelTopology
 * @brief Euler characteristic and Betti numbers of a voxel image of the suite: the independent
 * check of every topological claim the suite makes.
 *
 * The voxels (cells with VoxelLabel != 0, or == 1 with `Domain` = NAIVE_ONLY) are read as a union
 * of closed unit cubes: 26-adjacency for the set, 6-adjacency for the complement. The output is a
 * one-row vtkTable: `NumberOfVoxels`, `EulerCharacteristic` (V - E + F - C), `B0` (26-components),
 * `B1` (B0 + B2 - chi), `B2` (6-components of the padded complement minus one), `Genus` (B1/2 for
 * closed shells, -1 otherwise), `GenusNote` (why), `IsSeparating` (the complement is not
 * 6-connected), `ComplementComponents`. Linear in the number of voxels; see dig::VoxelTopology.
 * When the input carries its mesh's topology (NaiveVoxelize's `Mesh*` field values), the row
 * shows it beside the voxels' (`MeshEulerCharacteristic`, `MeshComponents`, `MeshIsClosed`,
 * `MeshIsManifold`, `MeshGenus`, `MeshTopologyNote`) with `TopologyPreserved` (1 when the
 * voxels have the mesh's B0, B1, B2 and Euler characteristic, 0 when not, -1 when the mesh is
 * open or not manifold) and `TopologyPreservedNote`, the reason.
 * @sa dig::VoxelTopology
 */
#ifndef vtkVoxelTopology_h
#define vtkVoxelTopology_h

#include "DIGFiltersModule.h"

#include <vtkTableAlgorithm.h>

class DIGFILTERS_EXPORT vtkVoxelTopology : public vtkTableAlgorithm
{
public:
  static vtkVoxelTopology* New();
  vtkTypeMacro(vtkVoxelTopology, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Which voxels of a suite voxel set a filter reads: this filter's and vtkGeodesicBFS's
  /// `Domain`.
  enum VoxelDomain
  {
    ALL_VOXELS = 0, ///< naive and Steiner voxels (VoxelLabel != 0)
    NAIVE_ONLY = 1  ///< VoxelLabel == 1
  };

  ///@{
  /// Which voxels make the set. Default ALL_VOXELS.
  vtkSetClampMacro(Domain, int, ALL_VOXELS, NAIVE_ONLY);
  vtkGetMacro(Domain, int);
  ///@}

protected:
  vtkVoxelTopology() = default;
  ~vtkVoxelTopology() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// Every request through dig::GuardedProcessRequest (digPipelineHelpers.h).
  vtkTypeBool ProcessRequest(
    vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Domain = ALL_VOXELS;

private:
  vtkVoxelTopology(const vtkVoxelTopology&) = delete;
  void operator=(const vtkVoxelTopology&) = delete;
};

#endif
