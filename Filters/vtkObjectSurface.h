// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkObjectSurface
 * @brief The surface voxels of an object in a volume (segmentation, thresholded scan, mask) as a
 * voxel set of the suite, with the topology of the surface beside that of the solid.
 *
 * Input: any vtkImageData with a one-component point or cell array (SetInputArrayToProcess(0,
 * ...); by default the active point scalars, else the active cell scalars). Point data are
 * samples at the points, cell data samples at the cell centres. The object is the voxels whose
 * value lies in [LowerThreshold, UpperThreshold] (SelectionMode THRESHOLD) or equals LabelValue
 * (LABEL). See dig::ObjectSurfaceExtractor (digObjectSurface.h) for the rules.
 *
 * Output port 0: the object's surface voxels, the object voxels 6-adjacent to the background, in
 * the representation `OutputType` chooses (an image whose cells are the voxels, or a voxel list;
 * see vtkNaiveVoxelize), on the suite's lattice: spacing h, ScaleFactor 1 / h, cell (i, j, k)
 * centred at (i, j, k) h. Arrays VoxelLabel (1), TriangleId (-1: no mesh), FunctionalAxis (from
 * the mask's gradient). GeodesicBFS, DIGExtract and VoxelTopology read it like any voxel set of
 * the suite. Field data: ScaleFactor, NumberOfVoxels, NumberOfObjectVoxels, LatticeTranslation
 * (world shift of the input onto the lattice, under half a voxel per axis) and Resampling (what
 * was done, as text).
 *
 * Output port 1, a one-row vtkTable: the surface voxel set's NumberOfVoxels,
 * EulerCharacteristic, B0, B1, B2, Genus, GenusNote, IsSeparating, ComplementComponents (as
 * VoxelTopology has them, except that IsSeparating is 1, and Genus given, only when the surface
 * voxels are closed shells, one per component and cavity of the solid, with chi(surface) =
 * 2 chi(solid): then Genus = SolidB1; see digObjectSurface.h); then the solid's SolidVoxels,
 * SolidEulerCharacteristic, SolidB0 (components), SolidB1 (tunnels), SolidB2 (cavities),
 * SolidAdjacency (26/6); ThinVoxels (surface voxels where the object is under 3 voxels thick),
 * Spacing and Resampling.
 *
 * Anisotropic volumes are resampled to `TargetSpacing` (0: the smallest input spacing), nearest
 * neighbor for labels, trilinear then the threshold for a threshold range (the selection
 * interpolated instead when values lie on both sides of the range), one layer at a time;
 * the filter prints what it did (vtkOutputWindow text). A dense image output whose cell arrays
 * would pass `MemoryLimit` is refused with the grid and the size; the voxel list's size follows
 * the surface.
 * @sa dig::ObjectSurfaceExtractor
 */
#ifndef vtkObjectSurface_h
#define vtkObjectSurface_h

#include "DIGFiltersModule.h"
#include "digSetMacros.h"
#include "digVoxelOutput.h"

#include <vtkAlgorithm.h>

#include <string>

class vtkDataArray;
class vtkDataSet;
class vtkImageData;
class vtkTable;

namespace dig
{
struct ObjectGrid;
}

class DIGFILTERS_EXPORT vtkObjectSurface : public vtkAlgorithm
{
public:
  static vtkObjectSurface* New();
  vtkTypeMacro(vtkObjectSurface, vtkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The representations of dig::VoxelOutputType (digVoxelOutput.h), under the names users type.
  enum OutputTypes
  {
    IMAGE = dig::ImageOutput,
    VOXEL_LIST = dig::VoxelListOutput
  };

  ///@{
  /// The representation of the voxel set. Default IMAGE (the input's grid, resampled).
  vtkSetClampMacro(OutputType, int, IMAGE, VOXEL_LIST);
  vtkGetMacro(OutputType, int);
  ///@}

  enum SelectionModes
  {
    THRESHOLD = 0, ///< LowerThreshold <= value <= UpperThreshold
    LABEL = 1      ///< value == LabelValue
  };

  ///@{
  /// How the object's voxels are chosen. Default THRESHOLD.
  vtkSetClampMacro(SelectionMode, int, THRESHOLD, LABEL);
  vtkGetMacro(SelectionMode, int);
  void SetSelectionModeToThreshold() { this->SetSelectionMode(THRESHOLD); }
  void SetSelectionModeToLabel() { this->SetSelectionMode(LABEL); }
  ///@}

  ///@{
  /// The threshold range, inclusive. Default [0.5, VTK_DOUBLE_MAX]: the positive voxels of a
  /// mask or label image.
  vtkSetMacro(LowerThreshold, double);
  vtkGetMacro(LowerThreshold, double);
  vtkSetMacro(UpperThreshold, double);
  vtkGetMacro(UpperThreshold, double);
  ///@}

  ///@{
  /// The label of the object (LABEL mode). Default 1.
  vtkSetMacro(LabelValue, double);
  vtkGetMacro(LabelValue, double);
  ///@}

  ///@{
  /// The spacing of the voxel set, in world units; 0 (default) for the smallest spacing of the
  /// input. Axes of another spacing are resampled.
  vtkSetClampMacro(TargetSpacing, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(TargetSpacing, double);
  ///@}

  ///@{
  /// Largest output, in MiB, the filter will allocate. Default 4096 (4 GiB).
  digSetClampNotNaNMacro(MemoryLimit, 1.0, 1.0e9);
  vtkGetMacro(MemoryLimit, double);
  ///@}

  /// The spacing the last execution used (0 before any).
  vtkGetMacro(UsedSpacing, double);

  /// The volume to read, without a pipeline connection.
  void SetInputData(vtkDataObject* input) { this->SetInputDataObject(0, input); }
  vtkDataSet* GetOutput();
  vtkTable* GetTopology();

protected:
  vtkObjectSurface();
  ~vtkObjectSurface() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  vtkTypeBool ProcessRequest(
    vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestDataObject(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*);

  int OutputType = IMAGE;
  int SelectionMode = THRESHOLD;
  double LowerThreshold = 0.5;
  double UpperThreshold = VTK_DOUBLE_MAX;
  double LabelValue = 1.0;
  double TargetSpacing = 0.0;
  double MemoryLimit = 4096.0;
  double UsedSpacing = 0.0;

private:
  vtkObjectSurface(const vtkObjectSurface&) = delete;
  void operator=(const vtkObjectSurface&) = delete;

  /// The grid of an image of `extent`, `origin` and `spacing` read at its points or cells
  /// (`association`); false with the message (a bad grid, or an image output that MemoryLimit
  /// refuses).
  bool PlanGrid(const int extent[6], const double origin[3], const double spacing[3],
    int association, dig::ObjectGrid& grid, std::string& error);
  /// The association (points or cells) SetInputArrayToProcess names, or -1 when the data must
  /// tell (points then cells).
  int RequestedAssociation();
  std::string GridError; ///< what RequestInformation reported, so RequestData does not repeat it
};

#endif
