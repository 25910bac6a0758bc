// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDIGPipelineController.h"

#include "digNames.h"

#include <vtkObjectFactory.h>
#include <vtkPVXMLElement.h>
#include <vtkSMPVRepresentationProxy.h>
#include <vtkSMProperty.h>
#include <vtkSMPropertyHelper.h>
#include <vtkSMSourceProxy.h>
#include <vtkVersion.h>

#include <cstring>

vtkStandardNewMacro(vtkDIGPipelineController);

namespace
{
bool WantsDIGColoring(vtkSMProxy* representation)
{
  vtkSMProperty* input = representation->GetProperty("Input");
  vtkSMProxy* producer = input ? vtkSMPropertyHelper(input).GetAsProxy() : nullptr;
  vtkPVXMLElement* hints = producer ? producer->GetHints() : nullptr;
  return hints && hints->FindNestedElementByName("DIGColoring");
}

// VoxelLabel 1 naive, 2 jump Steiner, 3 topology Steiner as three colours with a legend (0,
// empty, is blanked).
void MakeVoxelLabelCategorical(vtkSMProxy* representation)
{
  vtkSMProperty* lutProperty = representation->GetProperty("LookupTable");
  vtkSMProxy* lut = lutProperty ? vtkSMPropertyHelper(lutProperty).GetAsProxy() : nullptr;
  if (!lut || !lut->GetProperty("Annotations") ||
    vtkSMPropertyHelper(lut, "Annotations").GetNumberOfElements() != 0)
  {
    return; // the user's (or a state file's) map stays
  }
  const char* annotations[] = { "1", "naive", "2", "Steiner (jump)", "3", "Steiner (topology)" };
  vtkSMPropertyHelper annotationsHelper(lut, "Annotations");
  annotationsHelper.SetNumberOfElements(6);
  for (unsigned int i = 0; i < 6; ++i)
  {
    annotationsHelper.Set(i, annotations[i]);
  }
  // Grey-blue, orange, magenta.
  const double colours[] = { 0.70, 0.74, 0.80, 0.95, 0.55, 0.10, 0.85, 0.20, 0.65 };
  vtkSMPropertyHelper(lut, "IndexedColors").Set(colours, 9);
  vtkSMPropertyHelper(lut, "IndexedLookup").Set(1); // "Interpret Values As Categories"
  lut->UpdateVTKObjects();
}

// `<DIGRepresentation port="N" LineWidth="5" .../>` hints: display properties for the
// representations of output port N (the handle loops as thick lines of their own colour).
// ColorArrayName="" turns scalar colouring off, so the solid colours show.
void ApplyRepresentationHints(vtkSMProxy* representation)
{
  vtkSMProperty* input = representation->GetProperty("Input");
  vtkSMProxy* producer = input ? vtkSMPropertyHelper(input).GetAsProxy() : nullptr;
  vtkPVXMLElement* hints = producer ? producer->GetHints() : nullptr;
  if (!hints)
  {
    return;
  }
  const unsigned int port = vtkSMPropertyHelper(input).GetOutputPort();
  for (unsigned int i = 0; i < hints->GetNumberOfNestedElements(); ++i)
  {
    vtkPVXMLElement* hint = hints->GetNestedElement(i);
    int hintPort = -1;
    if (std::strcmp(hint->GetName(), "DIGRepresentation") != 0 ||
      !hint->GetScalarAttribute("port", &hintPort) || hintPort != int(port))
    {
      continue;
    }
    const char* colorArray = hint->GetAttribute("ColorArrayName");
    if (colorArray && !*colorArray)
    {
      vtkSMPVRepresentationProxy::SetScalarColoring(representation, nullptr, 0);
    }
    for (const char* name : { "LineWidth", "PointSize" })
    {
      double value;
      if (representation->GetProperty(name) && hint->GetScalarAttribute(name, &value))
      {
        vtkSMPropertyHelper(representation, name).Set(value);
      }
    }
    for (const char* name : { "RenderLinesAsTubes", "RenderPointsAsSpheres" })
    {
      int value;
      if (representation->GetProperty(name) && hint->GetScalarAttribute(name, &value))
      {
        vtkSMPropertyHelper(representation, name).Set(value);
      }
    }
    for (const char* name : { "AmbientColor", "DiffuseColor" })
    {
      double colour[3];
      if (representation->GetProperty(name) && hint->GetVectorAttribute(name, 3, colour) == 3)
      {
        vtkSMPropertyHelper(representation, name).Set(colour, 3);
      }
    }
    representation->UpdateVTKObjects();
  }
}

// Registered when the plugin library is loaded (GUI, pvpython, pvbatch alike).
class vtkDIGControllerFactory : public vtkObjectFactory
{
public:
  static vtkDIGControllerFactory* New()
  {
    auto* f = new vtkDIGControllerFactory;
    f->InitializeObjectBase();
    return f;
  }
  vtkTypeMacro(vtkDIGControllerFactory, vtkObjectFactory);
  const char* GetVTKSourceVersion() override { return VTK_SOURCE_VERSION; }
  const char* GetDescription() override { return "DIG plugin: default colouring of voxel images"; }

protected:
  vtkDIGControllerFactory()
  {
    this->RegisterOverride("vtkSMParaViewPipelineControllerWithRendering",
      "vtkDIGPipelineController", "DIG default colouring", 1,
      []() -> vtkObject* { return vtkDIGPipelineController::New(); });
  }
};

const bool FactoryRegistered = []() {
  vtkDIGControllerFactory* factory = vtkDIGControllerFactory::New();
  vtkObjectFactory::RegisterFactory(factory);
  factory->Delete();
  return true;
}();
} // namespace

bool vtkDIGPipelineController::RegisterRepresentationProxy(vtkSMProxy* proxy)
{
  const bool dig = proxy && proxy->GetProperty("ColorArrayName") && WantsDIGColoring(proxy) &&
    !vtkSMPVRepresentationProxy::GetUsingScalarColoring(proxy);
  if (dig)
  {
    const char* type = proxy->GetProperty("Representation")
      ? vtkSMPropertyHelper(proxy, "Representation").GetAsString()
      : nullptr;
    if (type && std::strcmp(type, "Outline") != 0) // outlines stay uncoloured, as in ParaView
    {
      proxy->GetProperty("ColorArrayName")->ResetToDomainDefaults();
      proxy->UpdateVTKObjects();
    }
  }
  // The superclass makes the colour map of the array chosen above and rescales it.
  if (!this->Superclass::RegisterRepresentationProxy(proxy))
  {
    return false;
  }
  ApplyRepresentationHints(proxy);
  if (dig && vtkSMPVRepresentationProxy::GetUsingScalarColoring(proxy))
  {
    const char* array = vtkSMPropertyHelper(proxy, "ColorArrayName").GetInputArrayNameToProcess();
    if (array && std::strcmp(array, dig::names::VoxelLabel) == 0)
    {
      MakeVoxelLabelCategorical(proxy);
    }
  }
  return true;
}
