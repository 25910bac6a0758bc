// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkGracefulRepair
 * @brief Adds Steiner voxels to a naive voxelization so that it is a well-formed surface.
 *
 * Input port 0: a vtkNaiveVoxelize output (image or voxel list; the output has the same
 * representation). Input port 1 (`Source`): the mesh it was
 * voxelized from. The filter works on the image's lattice (its ScaleFactor field value) and
 * refuses an image and a mesh that do not belong together (the mesh's naive voxels at that
 * scale factor must be exactly the image's VoxelLabel = 1 cells).
 *
 * Every naive voxel stays. Steiner voxels get `TriangleId`/`FunctionalAxis` of the triangle
 * that caused them:
 * - RepairJumps (default on): one Steiner voxel per jump of every naive triangle (a tandem with
 *   one jump voxel, 0-adjacent to the other; the candidate nearer the plane wins), `VoxelLabel`
 *   2, inside that triangle's supercover (the lowest id when several triangles made it).
 * - CloseTunnels (default on): the topology voxels, `VoxelLabel` 3, where triangles of
 *   different orientation meet, so that the set has the mesh's topology: no 6-tunnel, no false
 *   cavity, no false handle (dig::TopologyRepairer states the construction, its guarantee and
 *   the condition: every feature of the object at least 4 voxels across).
 * See dig::GracefulRepairer for the exact rules.
 *
 * The filter checks itself: field values `TopologyPreserved` (1 when the result's B0, B1, B2
 * and Euler characteristic are the mesh's, 0 when not, with a warning; -1 when the mesh is open
 * or not manifold) and `TopologyPreservedNote`; the mesh's own topology (`Mesh*`, see
 * dig::SetMeshTopologyFields). Also `NumberOfJumps`, `NumberOfSteinerVoxels`,
 * `NumberOfJumpSteinerVoxels`, `NumberOfTopologySteinerVoxels`; `NumberOfVoxels` counts naive
 * and Steiner voxels.
 * @sa dig::GracefulRepairer dig::TopologyRepairer
 */
#ifndef vtkGracefulRepair_h
#define vtkGracefulRepair_h

#include "DIGFiltersModule.h"

#include <vtkDataSetAlgorithm.h>
#include <vtkSmartPointer.h> // for GatheredSource

class vtkAlgorithmOutput;
class vtkDataObject;
class vtkPolyData;

class DIGFILTERS_EXPORT vtkGracefulRepair : public vtkDataSetAlgorithm
{
public:
  static vtkGracefulRepair* New();
  vtkTypeMacro(vtkGracefulRepair, vtkDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Repair the jumps inside each naive triangle. Default on.
  vtkSetMacro(RepairJumps, bool);
  vtkGetMacro(RepairJumps, bool);
  vtkBooleanMacro(RepairJumps, bool);
  ///@}

  ///@{
  /// Add the topology voxels (the name is the property's first, from when it closed the
  /// 6-tunnels only). Default on.
  vtkSetMacro(CloseTunnels, bool);
  vtkGetMacro(CloseTunnels, bool);
  vtkBooleanMacro(CloseTunnels, bool);
  ///@}

  /// The surface mesh the image was voxelized from (input port 1).
  void SetSourceConnection(vtkAlgorithmOutput* output);
  void SetSourceData(vtkDataObject* mesh);

protected:
  vtkGracefulRepair();
  ~vtkGracefulRepair() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// Every request through dig::GuardedProcessRequest (digPipelineHelpers.h).
  vtkTypeBool ProcessRequest(
    vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  bool RepairJumps = true;
  bool CloseTunnels = true;

private:
  /// The whole Source mesh, gathered by RequestInformation in a distributed run (digParallel.h).
  vtkSmartPointer<vtkPolyData> GatheredSource;

  vtkGracefulRepair(const vtkGracefulRepair&) = delete;
  void operator=(const vtkGracefulRepair&) = delete;
};

#endif
