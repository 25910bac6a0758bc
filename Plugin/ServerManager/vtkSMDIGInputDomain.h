// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkSMDIGInputDomain
 * @brief Input domain of the DIG filters: a triangle mesh, or a DIG voxel set in either
 * representation.
 *
 * The Filters menu enables a filter when every domain of its Input accepts the selected output
 * (pqFiltersMenuReaction). A voxel set comes as a vtkImageData whose cells are the voxels (its
 * arrays on the cells) or as a voxel list, a vtkPolyData with one point per voxel (its arrays
 * on the points); vtkSMInputArrayDomain asks for one attribute type, so it cannot accept both
 * and only them. XML:
 *
 *     <DIGInputDomain name="voxel_set" kind="voxels" array="GeodesicDistance" />
 *     <DIGInputDomain name="mesh" kind="mesh" />
 *
 * kind="voxels": a voxel set of the suite (its ScaleFactor field array), a vtkImageData with
 * the cell array `array` or a vtkPolyData with the point array `array` (default VoxelLabel,
 * which every voxel set has).
 * kind="mesh": a vtkPolyData with cells and no VoxelLabel point array (neither a voxel list
 * nor DIGExtract's DIGs).
 */
#ifndef vtkSMDIGInputDomain_h
#define vtkSMDIGInputDomain_h

#include "DIGServerManagerModule.h"

#include <vtkSMDomain.h>

#include <string>

class vtkPVDataInformation;

class DIGSERVERMANAGER_EXPORT vtkSMDIGInputDomain : public vtkSMDomain
{
public:
  static vtkSMDIGInputDomain* New();
  vtkTypeMacro(vtkSMDIGInputDomain, vtkSMDomain);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// True when every input of the (input) property, unchecked ones first, is accepted.
  int IsInDomain(vtkSMProperty* property) override;

  /// Whether one output, described by its data information, is accepted.
  bool Accepts(vtkPVDataInformation* info) const;

protected:
  vtkSMDIGInputDomain();
  ~vtkSMDIGInputDomain() override = default;

  int ReadXMLAttributes(vtkSMProperty* property, vtkPVXMLElement* element) override;

private:
  vtkSMDIGInputDomain(const vtkSMDIGInputDomain&) = delete;
  void operator=(const vtkSMDIGInputDomain&) = delete;

  bool WantsMesh = false;
  std::string ArrayName; ///< XML attribute "array"; dig::names::VoxelLabel by default
};

#endif
