// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digChain.h
 * @brief The chain `dig` runs (NaiveVoxelize -> GracefulRepair -> GeodesicBFS -> DIGExtract, and
 * VoxelTopology of the naive set) and what its topology table is worth, shared by `dig` and the
 * tests that drive the same chain in process.
 */
#ifndef digChain_h
#define digChain_h

#include "digVolumeInput.h"

#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <array>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataObject;
class vtkDataSet;
class vtkDIGExtract;
class vtkGeodesicBFS;
class vtkGracefulRepair;
class vtkNaiveVoxelize;
class vtkPolyData;
class vtkTable;
class vtkVoxelTopology;

namespace dig
{

struct ChainVerdict;

struct ChainSettings
{
  int Resolution = 128;
  double ScaleFactor = 0.0;         ///< > 0: ScaleFactor mode instead of Resolution
  bool AutomaticResolution = false; ///< NaiveVoxelize's Automatic sizing instead of Resolution
  int MaximumResolution = 1024;     ///< its limit
  int Padding = 2;
  int Tau = 5;
  bool HasSeed = false;
  std::array<double, 3> Seed{ { 0.0, 0.0, 0.0 } };
  bool VoxelList = false;
  double MemoryLimit = 4096.0;     ///< MiB, NaiveVoxelize's MemoryLimit
  digvolume::VolumeOptions Volume; ///< how a volume's object is selected (volumes only)
};

class Chain
{
public:
  /// A mesh: NaiveVoxelize -> GracefulRepair -> GeodesicBFS -> DIGExtract, and VoxelTopology of
  /// the naive set.
  Chain(vtkPolyData* mesh, const ChainSettings& settings);
  /// A volume read by `reader`: ObjectSurface -> GeodesicBFS -> DIGExtract.
  Chain(vtkAlgorithm* reader, const ChainSettings& settings);
  ~Chain();

  bool IsVolume() const { return this->Surface != nullptr; }
  /// The volume's ObjectSurface stage (null for a mesh), and what was done with the selection.
  vtkObjectSurface* ObjectSurface() const { return this->Surface; }
  const std::string& SelectionNote() const { return this->Selection; }

  struct Stage
  {
    const char* Name;
    vtkAlgorithm* Algorithm;
  };
  /// In the order they must be updated.
  const std::vector<Stage>& Stages() const { return this->StageList; }

  /// After `stage` was updated: whether it failed (an output marked dig::names::FailedStage,
  /// i.e. an error, an abort or no memory, here or upstream).
  static bool Failed(const Stage& stage);

  vtkDataSet* Voxels() const;       ///< GeodesicBFS's output: the repaired voxels and distances
  vtkPolyData* DIGs() const;        ///< DIGExtract port 0
  vtkPolyData* LevelGraph() const;  ///< DIGExtract port 1
  vtkPolyData* HandleLoops() const; ///< DIGExtract port 3
  vtkTable* Topology() const;       ///< DIGExtract port 2
  /// The table printed before the DIGs': VoxelTopology of NaiveVoxelize's output for a mesh,
  /// ObjectSurface's surface and solid topology for a volume.
  vtkTable* FirstTopology() const;
  /// JudgeChain of this chain's tables.
  ChainVerdict Verdict() const;

private:
  vtkNew<vtkNaiveVoxelize> Voxelize;
  vtkNew<vtkGracefulRepair> Repair;
  vtkNew<vtkGeodesicBFS> BFS;
  vtkNew<vtkDIGExtract> Extract;
  vtkNew<vtkVoxelTopology> NaiveVoxelTopology;
  vtkSmartPointer<vtkObjectSurface> Surface;
  std::string Selection;
  std::vector<Stage> StageList;
  /// GeodesicBFS and DIGExtract on `voxels` (the stages both kinds of input share).
  void ConnectAnalysis(vtkAlgorithm* voxels, const ChainSettings& settings);
};

/// What the topology table of a chain is worth. Scripts read it from dig's exit status.
struct ChainVerdict
{
  enum Status
  {
    Verified = 0,  ///< the DIGs' genus agrees with the voxel set's, which has the mesh's topology
    Disagrees = 3, ///< two independent readings of the topology differ
    Unknown = 4    ///< the topology could not be checked (open or non-manifold mesh, no level...)
  };
  Status Result = Unknown;
  std::vector<std::string> Reasons;  ///< why it is not Verified
  std::vector<std::string> Warnings; ///< about the mesh, whatever the result
};

/**
 * Reads the DIGExtract topology table (`Genus`, `Agrees` 1 / 0 / -1, `TopologyNote`,
 * `NumberOfLevels`, the voxel Betti numbers; any of them may be absent and is then unknown) and
 * the mesh topology field values of the voxel set (MeshIsClosed, MeshIsManifold, MeshGenus,
 * MeshTopologyNote) into one verdict:
 * - Unknown when the mesh is open, non-manifold or non-orientable: its genus is not defined,
 *   whatever the voxels say;
 * - otherwise Disagrees when the table says so, or when the voxel set's Betti numbers are not
 *   the mesh's (the resolution is too coarse for the object);
 * - otherwise Unknown when the table says so (or says nothing) or when no level exists;
 * - Verified only when none of these holds.
 * For a volume, `objectSurface` (ObjectSurface's table) stands where the mesh's topology does:
 * Unknown, with its note, when it gives no genus (the surface voxels are no separating shell,
 * or the solid and its surface do not match).
 */
ChainVerdict JudgeChain(
  vtkTable* topology, vtkDataObject* voxels, vtkTable* objectSurface = nullptr);

} // namespace dig

#endif
