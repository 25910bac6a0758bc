// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkDIGExtract
 * @brief Discrete iso-contour geodesics of a GeodesicBFS output, their level graph and the
 * topology they reveal (genus, handle loops, the paper's handle pairs, articulation points).
 *
 * Input: a vtkGeodesicBFS output (voxel arrays GeodesicDistance, VoxelLabel, FunctionalAxis).
 * Levels: k * `Tau` for k = `FirstLevel` .. `LastLevel` (-1: up to the largest distance), or
 * the `ExplicitDistances` when any are given. See dig::DIGExtractor (digDIGExtract.h) for the
 * passes: layers, level graph, events, DIG curves (digDIGCurves.h: shortest paths in the level
 * sets, Lemma 2 replacements), the paper's handle rule, handle loops.
 *
 * Output port 0 (`DIGs`), vtkPolyData: a point per DIG voxel (its centre), a vertex cell per
 * voxel and a polyline per walk (closed walks repeat their first point); each DIG is a subset
 * of its level set, a simple 26-path without chords (digDIGCurves.h). Point arrays `Level`,
 * `Distance`, `ComponentId`, `VoxelLabel`, `IsSimplePixel` (Lemma 1), `IsSteinerReplacement`
 * (put in by Lemma 2); cell arrays `Level`, `ComponentId`, `IsClosed`, `IsZeroMinimal` (no
 * simple pixel), `NumberOfVoxels`, `SteinerReplacements`, `SimplePixels` and `HandlePair` (the
 * paper's handle group, -1 for none) on vertices and lines alike.
 *
 * Output port 1 (`LevelGraph`), vtkPolyData: a point per node at its voxels' centroid, a line
 * per edge (one per connected contact, so two nodes may have several). Point arrays `Level`,
 * `Distance`, `Size`, `NodeKind` (0 DIG, 1 band), `EulerCharacteristic`, `NodeGenus` (the
 * node's own genus), `GraphComponent`, `Pruned` (on a branch that EventPersistence removed),
 * `Splits`, `Merges`; cell arrays `ContactEulerCharacteristic`, `ContactPoints`.
 *
 * Output port 2 (`Topology`), vtkTable, one row: `Genus` (-1 unknown) = `LevelGraphCycleRank` +
 * `NodeGenus`; `PaperHandles` (the paper's rule) and `HandlePairDistances`; `HandleLoops` (how
 * many); `SplitEvents`, `MergeEvents`, `ArticulationDistances`, `EventPersistence`;
 * `NumberOfLevels`, `NumberOfDIGs`; `GenusBySeed` when more than one seed was given (the genus
 * read from each of the first 32 seeds alone); `Components` (of the whole voxel set),
 * `AnalysedComponents` (reached in full), `GenusByComponent`; VoxelTopology's `NumberOfVoxels`,
 * `EulerCharacteristic`, `B0`, `B1`, `B2`, `VoxelGenus`, ... of the reached voxels and
 * `WholeSet*` of all voxels; the mesh's own topology (`Mesh*`) and GracefulRepair's
 * `TopologyPreserved` when the input carries them; `Agrees` (1 verified, 0 disagrees, -1
 * unknown) and `TopologyNote` (why, per dig::JudgeTopology).
 *
 * Output port 3 (`HandleLoops`), vtkPolyData: one closed polyline of voxel centres per unit of
 * genus (dig::HandleLoopFinder), the first point repeated at the end; cell arrays `HandleId`,
 * `Length` (voxels, i.e. 26-steps around the loop) and `Source` (0: the DIGs' level graph, 1: the
 * same seed at Tau 1, k >= 2: further seed k - 1); point array `HandleId`.
 *
 * Output port 4 (`ArticulationPoints`), vtkPolyData: a vertex per split or merge event node of
 * the simplified level graph, at its centroid; point arrays `Distance`, `Level`, `Splits`,
 * `Merges`, `NodeId`.
 *
 * On the polydata outputs `Level` (`HandleId` on the loops) is the active point scalars.
 * @sa dig::DIGExtractor
 */
#ifndef vtkDIGExtract_h
#define vtkDIGExtract_h

#include "DIGFiltersModule.h"

#include <vtkAlgorithm.h>

#include <vector>

class vtkDataSet;
class vtkPolyData;
class vtkTable;

namespace dig
{
class DIGExtractor;
struct DIGExtractResult;
struct TopologyEvidence;
struct TopologyVerdict;
}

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
  void AddExplicitDistance(int distance);
  void RemoveAllExplicitDistances();
  int GetNumberOfExplicitDistances() const { return int(this->ExplicitDistances.size()); }
  ///@}

  ///@{
  /// A split event counts only when the branch it opens lives at least this many distance
  /// units; -1 (default) for 2 * Tau.
  vtkSetClampMacro(EventPersistence, int, -1, VTK_INT_MAX);
  vtkGetMacro(EventPersistence, int);
  ///@}

  ///@{
  /// Build the handle loops (port 3). Default on.
  vtkSetMacro(ComputeHandleLoops, vtkTypeBool);
  vtkGetMacro(ComputeHandleLoops, vtkTypeBool);
  vtkBooleanMacro(ComputeHandleLoops, vtkTypeBool);
  ///@}

  /// The GeodesicBFS output to read, without a pipeline connection.
  void SetInputData(vtkDataObject* input) { this->SetInputDataObject(0, input); }

  vtkPolyData* GetDIGs();
  vtkPolyData* GetLevelGraph();
  vtkTable* GetTopology();
  vtkPolyData* GetHandleLoops();
  vtkPolyData* GetArticulationPoints();

  ///@{
  /// Key numbers of the Topology table of the last execution, for ParaView's information-only
  /// properties (the panel cannot show a table cell); -1 before a successful execution (and
  /// Genus -1 when unknown).
  vtkGetMacro(Genus, int);
  vtkGetMacro(PaperHandles, int);
  vtkGetMacro(NumberOfLevels, int);
  vtkGetMacro(NumberOfDIGs, int);
  vtkGetMacro(NumberOfHandleLoops, int);
  ///@}

protected:
  vtkDIGExtract();
  ~vtkDIGExtract() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  vtkTypeBool ProcessRequest(
    vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*);

  int Tau = 5;
  int FirstLevel = 1;
  int LastLevel = -1;
  std::vector<int> ExplicitDistances;
  int EventPersistence = -1;
  vtkTypeBool ComputeHandleLoops = 1;

  int Genus = -1;
  int PaperHandles = -1;
  int NumberOfLevels = -1;
  int NumberOfDIGs = -1;
  int NumberOfHandleLoops = -1;

private:
  vtkDIGExtract(const vtkDIGExtract&) = delete;
  void operator=(const vtkDIGExtract&) = delete;

  struct Input;
  /// The extractor with this filter's levels and settings.
  dig::DIGExtractor MakeExtractor() const;
  bool ReadInput(vtkDataSet* data, Input& input);
  void FillDIGs(const Input& input, const dig::DIGExtractResult& result, vtkPolyData* output);
  void FillLevelGraph(const Input& input, const dig::DIGExtractResult& result, vtkPolyData* output);
  void FillHandleLoops(
    const Input& input, const dig::DIGExtractResult& result, vtkPolyData* output);
  void FillArticulationPoints(
    const Input& input, const dig::DIGExtractResult& result, vtkPolyData* output);
  /// What the genus is checked against: the voxels' topology, the mesh's, the repair's verdict.
  dig::TopologyEvidence GatherEvidence(
    vtkDataSet* data, const Input& input, const dig::DIGExtractResult& result) const;
  /// With more than one given seed, the genus each of the first MaximumSeedsReadAlone reads
  /// alone (-1 where it cannot), as GenusBySeed's text (empty: no such column); sets `verdict`
  /// to disagree where one differs from its component's genus.
  std::string ReadGenusBySeed(vtkDataSet* data, const Input& input,
    const dig::DIGExtractResult& result, dig::TopologyVerdict& verdict) const;
  static constexpr vtkIdType MaximumSeedsReadAlone = 32;
  void FillTopology(
    vtkDataSet* data, const Input& input, const dig::DIGExtractResult& result, vtkTable* table);
};

#endif
