// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkNaiveVoxelize
 * @brief Naive voxelization N(S, xi) of a triangle mesh (DIG paper, section 2).
 *
 * Every triangle t is digitized in the naive model on its functional plane F(t): for each
 * lattice column of F(t) in the closed projection of t, the one voxel whose functional
 * coordinate is floor(w + 1/2), w the height of t's plane over the column. The output is a
 * vtkImageData whose cells are the voxels; cell (i, j, k) is lattice voxel (i, j, k), centred at
 * the world point (i, j, k) / xi, so the same triangle gives the same voxels wherever it stands.
 *
 * Rules that make the result unique:
 * - Vertices are sorted lexicographically before any arithmetic: the voxels do not depend on
 *   vertex order, orientation, or the order triangles are processed (nor on the thread count).
 * - Functional axis: largest |normal component|; ties go to the lowest axis (x before y before z).
 * - A lattice point on a projected edge or vertex belongs to the projection (closed test).
 * - A height exactly half-way between two lattice coordinates rounds up (towards +infinity).
 * - A voxel made by several triangles keeps the lowest triangle id in `TriangleId`.
 *
 * Input: vtkPolyData. Polygons are triangulated (ear clipping), strips split; lines and vertices
 * are ignored with a warning; zero-area triangles are skipped and counted.
 * `TriangleId` counts triangles in that order (polygons, then strips): for a triangle mesh it is
 * the polygon's index.
 *
 * Output (`OutputType`): a vtkImageData whose cells are the voxels (default), or a voxel list,
 * a vtkPolyData with one point per voxel at its centre (arrays on the points).
 * Output arrays: `VoxelLabel` (uint8, 1 on N(S), 0 elsewhere), `TriangleId` (int32, -1 on
 * empty cells), `FunctionalAxis` (int8: 0, 1, 2; -1 on empty cells). Field data: `ScaleFactor`,
 * `NumberOfVoxels`, `NumberOfTriangles`, `NumberOfDegenerateTriangles`, and the mesh's own
 * topology (`MeshEulerCharacteristic`, `MeshComponents`, `MeshIsClosed`, `MeshIsManifold`,
 * `MeshGenus`, `MeshTopologyNote`; see dig::MeshTopology).
 *
 * Sizing: `SizingMode` Resolution (xi = Resolution / longest bounding-box side), ScaleFactor
 * (xi given), or Automatic: the smallest Resolution from 16 up to `MaximumResolution` at which
 * the repaired voxel set keeps the mesh's topology (dig::ResolutionSearch: doubling, then
 * bisection, on voxel lists; it needs a closed, manifold mesh and errors with what the largest
 * trial gave when no Resolution works). Automatic adds the field values `ChosenResolution`,
 * `ResolutionTrail` (one tuple per trial: Resolution, TopologyPreserved, B0, B1, B2,
 * EulerCharacteristic, NumberOfVoxels), `NarrowestFeature` (world units) and
 * `SufficientResolution`, the bound computed from the mesh alone (0 when unknown).
 * `Padding` empty voxels surround the surface. `MemoryLimit` (MiB) bounds the whole
 * chain that starts here: before any voxel is made, a mesh is refused, with the size it would
 * need, when its voxels (estimated from the triangles' areas, dig::EstimateNaiveVoxels) would
 * need more in NaiveVoxelize, GracefulRepair, GeodesicBFS and DIGExtract together
 * (dig::ChainBytesPerVoxel, plus dig::ChainBytesPerImageCell per grid cell of an image), or
 * when the image's own cell arrays would.
 *
 * Bad input (a cell naming a point the mesh lacks, NaN coordinates, no polygons, a lattice out
 * of range, too little memory) gives an error and an empty output, never a crash.
 *
 * The image extent depends on the mesh bounds, which the pipeline only knows once the input
 * has executed; RequestInformation therefore updates the input before it reports the extent.
 * @sa dig::NaiveVoxelizer dig::ResolutionSearch
 */
#ifndef vtkNaiveVoxelize_h
#define vtkNaiveVoxelize_h

#include "DIGFiltersModule.h"
#include "digSetMacros.h"
#include "digVoxelOutput.h"

#include <vtkDataSetAlgorithm.h>
#include <vtkSmartPointer.h>

#include <array>
#include <cstdint>
#include <memory> // for Search
#include <string>

class vtkPolyData;
namespace dig
{
struct ResolutionSearchResult;
}

class DIGFILTERS_EXPORT vtkNaiveVoxelize : public vtkDataSetAlgorithm
{
public:
  static vtkNaiveVoxelize* New();
  vtkTypeMacro(vtkNaiveVoxelize, vtkDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The representations of dig::VoxelOutputType (digVoxelOutput.h), under the names users type.
  enum OutputTypes
  {
    IMAGE = dig::ImageOutput,
    VOXEL_LIST = dig::VoxelListOutput
  };

  ///@{
  /// The representation of the output. Default IMAGE. VOXEL_LIST costs memory and time in
  /// proportion to the voxels, not the grid, for resolutions a dense image cannot hold.
  vtkSetClampMacro(OutputType, int, IMAGE, VOXEL_LIST);
  vtkGetMacro(OutputType, int);
  ///@}

  enum SizingModes
  {
    RESOLUTION = 0,
    SCALE_FACTOR = 1,
    AUTOMATIC = 2
  };

  ///@{
  /// How xi is chosen: RESOLUTION (default), SCALE_FACTOR or AUTOMATIC.
  vtkSetClampMacro(SizingMode, int, RESOLUTION, AUTOMATIC);
  vtkGetMacro(SizingMode, int);
  void SetSizingModeToResolution() { this->SetSizingMode(RESOLUTION); }
  void SetSizingModeToScaleFactor() { this->SetSizingMode(SCALE_FACTOR); }
  void SetSizingModeToAutomatic() { this->SetSizingMode(AUTOMATIC); }
  ///@}

  ///@{
  /// The largest Resolution the AUTOMATIC search tries. Default 1024.
  vtkSetClampMacro(MaximumResolution, int, 16, 65536);
  vtkGetMacro(MaximumResolution, int);
  ///@}

  /// The Resolution the last AUTOMATIC execution chose (0 otherwise).
  vtkGetMacro(ChosenResolution, int);

  ///@{
  /// Voxels along the longest bounding-box side (RESOLUTION mode). Default 128.
  vtkSetClampMacro(Resolution, int, 1, 65536);
  vtkGetMacro(Resolution, int);
  ///@}

  ///@{
  /// xi, voxels per world unit (SCALE_FACTOR mode), in GetScaleFactorMinValue() ..
  /// GetScaleFactorMaxValue() (1e-12 .. 1e12). Default 1. Not clamped: a value outside the range
  /// (zero, negative, NaN) is kept and refused by the execution with an error, because a clamp
  /// would silently voxelize at another scale.
  vtkSetMacro(ScaleFactor, double);
  vtkGetMacro(ScaleFactor, double);
  double GetScaleFactorMinValue() { return 1.0e-12; }
  double GetScaleFactorMaxValue() { return 1.0e12; }
  ///@}

  ///@{
  /// Empty voxels around the surface on every side, 0 .. 64. Default 2.
  vtkSetClampMacro(Padding, int, 0, 64);
  vtkGetMacro(Padding, int);
  ///@}

  ///@{
  /// Largest memory, in MiB, the chain from this filter's output may need (see above),
  /// 1 .. 1e9. Default 4096 (4 GiB).
  digSetClampNotNaNMacro(MemoryLimit, 1.0, 1.0e9);
  vtkGetMacro(MemoryLimit, double);
  ///@}

  /// The scale factor used by the last execution (0 before any).
  vtkGetMacro(UsedScaleFactor, double);

protected:
  vtkNaiveVoxelize();
  ~vtkNaiveVoxelize() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestDataObject(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// Every request through dig::GuardedProcessRequest (digPipelineHelpers.h).
  vtkTypeBool ProcessRequest(
    vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int OutputType = IMAGE;
  int SizingMode = RESOLUTION;
  int Resolution = 128;
  double ScaleFactor = 1.0;
  int Padding = 2;
  double MemoryLimit = 4096.0;
  int MaximumResolution = 1024;
  double UsedScaleFactor = 0.0;
  int ChosenResolution = 0;

private:
  vtkNaiveVoxelize(const vtkNaiveVoxelize&) = delete;
  void operator=(const vtkNaiveVoxelize&) = delete;

  /// Computes xi and the cell bounds from the mesh; false with an error message when the
  /// mesh or the settings cannot be voxelized, the reason in `error`.
  bool ComputeLattice(
    vtkPolyData* mesh, double& xi, std::array<std::int64_t, 6>& cells, std::string& error);
  std::string LatticeError; ///< what RequestInformation reported, so RequestData does not repeat it

  /// The AUTOMATIC search for `mesh`, made once per mesh and settings (RequestInformation and
  /// RequestData both need it).
  const dig::ResolutionSearchResult& SearchResolution(vtkPolyData* mesh, double longest);
  std::unique_ptr<dig::ResolutionSearchResult> Search;
  double SearchNarrowestFeature = 0.0;
  int SearchSufficientResolution = 0;
  vtkMTimeType SearchMeshTime = 0, SearchSettingsTime = 0;
  vtkPolyData* SearchMesh = nullptr;

  /// The whole mesh: `piece` itself in a single process, in a distributed run the pieces of all
  /// ranks that RequestInformation gathered (see digParallel.h).
  vtkPolyData* WholeMesh(vtkPolyData* piece);
  vtkSmartPointer<vtkPolyData> GatheredMesh; ///< gathered by RequestInformation (several ranks)
};

#endif
