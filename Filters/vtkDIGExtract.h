// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkDIGExtract
 * @brief Discrete iso-contour geodesics of a GeodesicBFS output, their level graph and the
 * topology they reveal (genus, the paper's handles, split and merge events).
 *
 * Input: a vtkGeodesicBFS output (cell arrays GeodesicDistance, VoxelLabel, FunctionalAxis).
 * Levels: k * `Tau` for k = `FirstLevel` .. `LastLevel` (-1: up to the largest distance), or
 * the explicit `Distances` when any are given. See dig::DIGExtractor for the exact rules of
 * components, thinning, walks, 0-minimality and the level graph.
 *
 * Output port 0, vtkPolyData of DIGs: a point per DIG voxel (its centre), a vertex cell per
 * voxel and a polyline per walk (closed DIGs repeat their first point). Point arrays `Level`,
 * `Distance`, `ComponentId`, `VoxelLabel`; cell arrays `Level`, `ComponentId`, `IsClosed`,
 * `IsZeroMinimal`, `NumberOfVoxels`, `SteinerReplacements` (Lemma 2) on vertices and lines alike.
 * Output port 1, vtkPolyData level graph: a point per node at its voxels' centroid, a line per
 * edge; point arrays `Level`, `Distance`, `Size`, `NodeKind` (0 DIG, 1 band). On both polydata
 * outputs `Level` is the active point scalars, so ParaView colours them by level on Show.
 * Output port 2, vtkTable, one row: `Genus` (cycle rank of the level graph), `Handles` (the
 * paper's rule), `SplitEvents`, `MergeEvents`, `ArticulationLevels` (distances, text),
 * `NumberOfLevels`, `NumberOfDIGs`, then `B0`, `B1`, `B2`, `EulerCharacteristic` and `VoxelGenus`
 * of VoxelTopology on the same (reached) voxels, and `Agrees` (Genus == VoxelGenus).
 */
#ifndef vtkDIGExtract_h
#define vtkDIGExtract_h

#include "DIGFiltersModule.h"

#include <vtkAlgorithm.h>

#include <vector>

class vtkPolyData;
class vtkTable;

class DIGFILTERS_EXPORT vtkDIGExtract : public vtkAlgorithm
{
public:
  static vtkDIGExtract* New();
  vtkTypeMacro(vtkDIGExtract, vtkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Spacing of the levels, in voxels of geodesic distance. Default 5.
  vtkSetClampMacro(Tau, int, 1, 1000000);
  vtkGetMacro(Tau, int);
  ///@}

  ///@{
  /// First k of the levels k * Tau. Default 1.
  vtkSetClampMacro(FirstLevel, int, 0, VTK_INT_MAX);
  vtkGetMacro(FirstLevel, int);
  ///@}

  ///@{
  /// Last k; -1 (default) for every level up to the largest distance.
  vtkSetClampMacro(LastLevel, int, -1, VTK_INT_MAX);
  vtkGetMacro(LastLevel, int);
  ///@}

  ///@{
  /// Explicit level distances; when any are set they replace the Tau levels.
  void AddDistance(int distance);
  void RemoveAllDistances();
  int GetNumberOfDistances() const { return int(this->Distances.size()); }
  ///@}

  /// The GeodesicBFS output to read, without a pipeline connection.
  void SetInputData(vtkDataObject* input) { this->SetInputDataObject(0, input); }

  vtkPolyData* GetDIGs();
  vtkPolyData* GetLevelGraph();
  vtkTable* GetTopology();

  ///@{
  /// Key numbers of the Topology table of the last execution, for ParaView's information-only
  /// properties (the panel cannot show a table cell); -1 before a successful execution.
  vtkGetMacro(Genus, int);
  vtkGetMacro(Handles, int);
  vtkGetMacro(NumberOfLevels, int);
  vtkGetMacro(NumberOfDIGs, int);
  ///@}

protected:
  vtkDIGExtract();
  ~vtkDIGExtract() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  vtkTypeBool ProcessRequest(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*);

  int Tau = 5;
  int FirstLevel = 1;
  int LastLevel = -1;
  std::vector<int> Distances;

  int Genus = -1;
  int Handles = -1;
  int NumberOfLevels = -1;
  int NumberOfDIGs = -1;

private:
  vtkDIGExtract(const vtkDIGExtract&) = delete;
  void operator=(const vtkDIGExtract&) = delete;
};

#endif
