// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digPipelineHelpers.h
 * @brief What every VTK filter of the suite does around its algorithm: output data types and
 * input requests, progress and abort, failures, and the topology tables.
 */
#ifndef digPipelineHelpers_h
#define digPipelineHelpers_h

#include "DIGFiltersModule.h"
#include "digMeshTopology.h"
#include "digNames.h"
#include "digProgressHooks.h"
#include "digVoxelTopology.h"

#include <vtkAlgorithm.h>
#include <vtkDemandDrivenPipeline.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkType.h>

#include <functional>
#include <string>
#include <type_traits>

class vtkDataObject;
class vtkTable;

namespace dig
{

/// Makes the output data object of `outputInformation` a vtkPolyData (voxel list) or a
/// vtkImageData, for RequestDataObject.
DIGFILTERS_EXPORT void EnsureVoxelOutput(vtkInformation* outputInformation, bool voxelList);

/// Asks the upstream for all of its data on this input (whole extent, piece 0 of 1): the
/// algorithms of the suite need the whole surface.
DIGFILTERS_EXPORT void RequestWholeInput(vtkInformation* inputInformation);

/// Sets the topology columns (NumberOfVoxels, EulerCharacteristic, B0, B1, B2, Genus,
/// GenusNote, IsSeparating, ComplementComponents) of the first row of `table`, adding the row
/// and the columns when missing. `genusName` renames Genus (and GenusNote) where the table has
/// a Genus of its own.
DIGFILTERS_EXPORT void AppendTopologyRow(
  vtkTable* table, const VoxelTopologyResult& result, const std::string& genusName = names::Genus);

/// Adds the mesh's topology (MeshEulerCharacteristic, MeshComponents, MeshIsClosed,
/// MeshIsManifold, MeshGenus, MeshTopologyNote) and the comparison with `voxels`
/// (TopologyPreserved 1 / 0 / -1 and TopologyPreservedNote, the reason) to the first row of
/// `table`.
DIGFILTERS_EXPORT void AppendMeshTopologyColumns(
  vtkTable* table, const MeshTopologyResult& mesh, const VoxelTopologyResult& voxels);

/// Progress and abort of a VTK filter for the algorithms: the algorithm's progress p becomes
/// the filter's begin + (end - begin) p; abort is vtkAlgorithm::CheckAbort, which also tells the
/// executive that the output is incomplete, so that the next Update executes again.
DIGFILTERS_EXPORT ProgressHooks FilterProgress(vtkAlgorithm* filter, double begin, double end);

/// The stage that failed upstream of `data` (its names::FailedStage field value; empty when
/// `data` is not marked).
DIGFILTERS_EXPORT std::string FailedStageOf(vtkDataObject* data);

/**
 * Every filter of the suite runs its pipeline requests through this (from ProcessRequest;
 * `process` is the superclass's ProcessRequest), so that bad input never ends the process:
 * - REQUEST_DATA with an input marked names::FailedStage: the outputs stay empty and marked,
 *   without any message (the failing stage has said why);
 * - a std::bad_alloc (or another std::exception) thrown by any request: an error that names
 *   `stage`, the outputs emptied, and the process lives;
 * - REQUEST_DATA that leaves every output empty (an error, an abort) marks them failed.
 */
DIGFILTERS_EXPORT vtkTypeBool GuardedProcessRequest(vtkAlgorithm* filter, const char* stage,
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector,
  const std::function<vtkTypeBool()>& process);

/// The request methods of a filter derived from vtkAlgorithm itself (nullptr: it has none).
template <typename Filter>
struct RequestMethods
{
  using Method = int (Filter::*)(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  Method DataObject = nullptr;
  Method Information = nullptr;
  Method Data = nullptr;
};

/// ProcessRequest of a filter derived from vtkAlgorithm itself, dispatched the way
/// vtkPolyDataAlgorithm and its kin dispatch theirs: REQUEST_DATA_OBJECT, REQUEST_INFORMATION
/// and REQUEST_DATA to `methods`, REQUEST_UPDATE_EXTENT asks for the whole first input
/// (RequestWholeInput), and any other request, or one without a method, goes to
/// vtkAlgorithm::ProcessRequest.
template <typename Filter>
vtkTypeBool DispatchRequest(Filter* filter, vtkInformation* request,
  vtkInformationVector** inputVector, vtkInformationVector* outputVector,
  const RequestMethods<Filter>& methods)
{
  static_assert(std::is_same<typename Filter::Superclass, vtkAlgorithm>::value,
    "DispatchRequest stands for vtkAlgorithm's subclasses, not for a subclass of one of them");
  typename RequestMethods<Filter>::Method method = nullptr;
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA_OBJECT()))
  {
    method = methods.DataObject;
  }
  else if (request->Has(vtkDemandDrivenPipeline::REQUEST_INFORMATION()))
  {
    method = methods.Information;
  }
  else if (request->Has(vtkStreamingDemandDrivenPipeline::REQUEST_UPDATE_EXTENT()))
  {
    RequestWholeInput(inputVector[0]->GetInformationObject(0));
    return 1;
  }
  else if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
  {
    method = methods.Data;
  }
  return method ? (filter->*method)(request, inputVector, outputVector)
                : filter->vtkAlgorithm::ProcessRequest(request, inputVector, outputVector);
}

/// ProcessRequest of a filter whose superclass (vtkDataSetAlgorithm, vtkImageAlgorithm, ...)
/// dispatches the requests to its methods: the superclass's, through GuardedProcessRequest.
template <typename Filter>
vtkTypeBool GuardedSuperclassRequest(Filter* filter, const char* stage, vtkInformation* request,
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return GuardedProcessRequest(filter, stage, request, inputVector, outputVector, [&]() {
    return filter->Filter::Superclass::ProcessRequest(request, inputVector, outputVector);
  });
}

} // namespace dig

#endif
