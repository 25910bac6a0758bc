// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSMDIGInputDomain.h"

#include "digNames.h"

#include <vtkDataObject.h>
#include <vtkObjectFactory.h>
#include <vtkPVDataInformation.h>
#include <vtkPVXMLElement.h>
#include <vtkSMSourceProxy.h>
#include <vtkSMUncheckedPropertyHelper.h>
#include <vtkType.h>

#include <cstring>

vtkStandardNewMacro(vtkSMDIGInputDomain);

vtkSMDIGInputDomain::vtkSMDIGInputDomain()
  : ArrayName(dig::names::VoxelLabel)
{
}

int vtkSMDIGInputDomain::ReadXMLAttributes(vtkSMProperty* property, vtkPVXMLElement* element)
{
  if (!this->Superclass::ReadXMLAttributes(property, element))
  {
    return 0;
  }
  const char* kind = element->GetAttributeOrDefault("kind", "voxels");
  if (std::strcmp(kind, "mesh") == 0)
  {
    this->WantsMesh = true;
  }
  else if (std::strcmp(kind, "voxels") != 0)
  {
    vtkErrorMacro("DIGInputDomain kind must be \"voxels\" or \"mesh\", not \"" << kind << "\".");
    return 0;
  }
  this->ArrayName = element->GetAttributeOrDefault("array", dig::names::VoxelLabel);
  return 1;
}

bool vtkSMDIGInputDomain::Accepts(vtkPVDataInformation* info) const
{
  if (!info)
  {
    return false;
  }
  const int type = info->GetDataSetType();
  const bool image =
    type == VTK_IMAGE_DATA || type == VTK_STRUCTURED_POINTS || type == VTK_UNIFORM_GRID;
  const bool polyData = type == VTK_POLY_DATA;
  if (this->WantsMesh)
  {
    return polyData && info->GetNumberOfCells() > 0 &&
      !info->GetArrayInformation(dig::names::VoxelLabel, vtkDataObject::POINT);
  }
  // The suite's voxel sets carry their scale factor (field data); the DIGs, a vtkPolyData with a
  // VoxelLabel point array too, do not, and no voxel filter reads them.
  const char* name = this->ArrayName.c_str();
  return info->GetArrayInformation(dig::names::ScaleFactor, vtkDataObject::FIELD) &&
    ((image && info->GetArrayInformation(name, vtkDataObject::CELL)) ||
      (polyData && info->GetArrayInformation(name, vtkDataObject::POINT)));
}

int vtkSMDIGInputDomain::IsInDomain(vtkSMProperty* property)
{
  if (this->IsOptional)
  {
    return vtkSMDomain::IN_DOMAIN;
  }
  if (!property)
  {
    return vtkSMDomain::NOT_IN_DOMAIN;
  }
  vtkSMUncheckedPropertyHelper inputs(property);
  if (inputs.GetNumberOfElements() == 0)
  {
    return vtkSMDomain::NOT_IN_DOMAIN;
  }
  for (unsigned int i = 0; i < inputs.GetNumberOfElements(); ++i)
  {
    auto* source = vtkSMSourceProxy::SafeDownCast(inputs.GetAsProxy(i));
    if (!source || !this->Accepts(source->GetDataInformation(inputs.GetOutputPort(i))))
    {
      return vtkSMDomain::NOT_IN_DOMAIN;
    }
  }
  return vtkSMDomain::IN_DOMAIN;
}

void vtkSMDIGInputDomain::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Kind: " << (this->WantsMesh ? "mesh" : "voxels") << "\n";
  os << indent << "ArrayName: " << this->ArrayName << "\n";
}
