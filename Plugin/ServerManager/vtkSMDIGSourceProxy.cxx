// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSMDIGSourceProxy.h"

#include <vtkObjectFactory.h>
#include <vtkPVXMLElement.h>
#include <vtkSMProperty.h>
#include <vtkSMPropertyIterator.h>
#include <vtkSmartPointer.h>

vtkStandardNewMacro(vtkSMDIGSourceProxy);

bool vtkSMDIGSourceProxy::IsExecutionResult(vtkSMProperty* property)
{
  vtkPVXMLElement* hints = property ? property->GetHints() : nullptr;
  return property && property->GetInformationOnly() && hints &&
    hints->FindNestedElementByName("ExecutionResult");
}

void vtkSMDIGSourceProxy::ForgetResults()
{
  vtkSmartPointer<vtkSMPropertyIterator> it;
  it.TakeReference(this->NewPropertyIterator());
  for (it->Begin(); !it->IsAtEnd(); it->Next())
  {
    if (IsExecutionResult(it->GetProperty()))
    {
      it->GetProperty()->ResetToXMLDefaults();
    }
  }
}

void vtkSMDIGSourceProxy::MarkDirty(vtkSMProxy* modifiedProxy)
{
  const bool wasCurrent = !this->NeedsUpdate;
  this->Superclass::MarkDirty(modifiedProxy);
  if (wasCurrent && this->NeedsUpdate)
  {
    this->ForgetResults();
    this->InvokeEvent(ResultsChangedEvent);
  }
}

void vtkSMDIGSourceProxy::PostUpdateData(bool usingCache)
{
  const bool executed = this->NeedsUpdate;
  this->Superclass::PostUpdateData(usingCache); // clears NeedsUpdate
  if (executed)
  {
    this->UpdatePropertyInformation();
    this->InvokeEvent(ResultsChangedEvent);
  }
}

void vtkSMDIGSourceProxy::UpdatePropertyInformationInternal(vtkSMProperty* property)
{
  this->Superclass::UpdatePropertyInformationInternal(property);
  if (this->NeedsUpdate)
  {
    // The filter still holds its previous execution's values (or none yet).
    this->ForgetResults();
  }
}

void vtkSMDIGSourceProxy::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "HasCurrentResults: " << this->HasCurrentResults() << "\n";
}
