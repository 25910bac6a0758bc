// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkDIGPipelineController
 * @brief ParaView's pipeline controller, with the default colouring of the DIG voxel images.
 *
 * ParaView 5.11 colours a new representation by its input's active scalars (the ColorArrayName
 * domain, vtkSMArrayListDomain::SetDefaultValues), except that a 3D vtkImageData first gets the
 * Outline representation (vtkSMRepresentationTypeDomain) and the controller then drops the
 * colouring of outlines (vtkSMParaViewPipelineControllerWithRendering::PostInitializeProxy);
 * the RepresentationType hint that makes the voxels Surface comes after that, and no hint sets a
 * colour. For producers whose XML hints hold `<DIGColoring/>`, this subclass restores the
 * active-scalars default once the representation type is final, and makes the `VoxelLabel`
 * colour map categorical (naive, jump Steiner, topology Steiner) the first time it is made.
 *
 * Producers may also give display properties per output port with
 * `<DIGRepresentation port="N" LineWidth="5" RenderLinesAsTubes="1" AmbientColor="r g b"
 * DiffuseColor="r g b" PointSize="12" RenderPointsAsSpheres="1" ColorArrayName=""/>` (any
 * subset; ColorArrayName="" for a solid colour): DIGExtract's handle loops show as thick lines
 * of their own colour.
 *
 * The plugin installs it as an object-factory override of
 * vtkSMParaViewPipelineControllerWithRendering, which the GUI's Apply (pqApplyBehavior) and
 * paraview.simple.Show both instantiate: the same colouring in both.
 */
#ifndef vtkDIGPipelineController_h
#define vtkDIGPipelineController_h

#include <vtkSMParaViewPipelineControllerWithRendering.h>

class vtkDIGPipelineController : public vtkSMParaViewPipelineControllerWithRendering
{
public:
  static vtkDIGPipelineController* New();
  // No vtkTypeMacro on purpose: GetClassName() stays the superclass's, so that Python (which
  // has no wrapper for this class) wraps the object as the controller paraview.simple expects.
  using Superclass = vtkSMParaViewPipelineControllerWithRendering;

  /// Show calls this once the representation type is chosen, before it sets up colour maps.
  bool RegisterRepresentationProxy(vtkSMProxy* proxy) override;

protected:
  vtkDIGPipelineController() = default;
  ~vtkDIGPipelineController() override = default;

private:
  vtkDIGPipelineController(const vtkDIGPipelineController&) = delete;
  void operator=(const vtkDIGPipelineController&) = delete;
};

#endif
