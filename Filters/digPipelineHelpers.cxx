// SPDX-License-Identifier: BSD-3-Clause
#include "digPipelineHelpers.h"

#include "digNames.h"
#include "digParallel.h"

#include <vtkAlgorithm.h>
#include <vtkDataObject.h>
#include <vtkDataSet.h>
#include <vtkDemandDrivenPipeline.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkStringArray.h>
#include <vtkTable.h>

#include <algorithm>
#include <exception>
#include <new>
#include <system_error>

namespace dig
{

void EnsureVoxelOutput(vtkInformation* outInfo, bool voxelList)
{
  vtkDataObject* current = outInfo->Get(vtkDataObject::DATA_OBJECT());
  const bool matches = voxelList ? vtkPolyData::SafeDownCast(current) != nullptr
                                 : vtkImageData::SafeDownCast(current) != nullptr;
  if (!matches)
  {
    vtkSmartPointer<vtkDataObject> created;
    if (voxelList)
    {
      created = vtkSmartPointer<vtkPolyData>::New();
    }
    else
    {
      created = vtkSmartPointer<vtkImageData>::New();
    }
    outInfo->Set(vtkDataObject::DATA_OBJECT(), created);
  }
}

namespace
{
template <typename ArrayType, typename Value>
void SetColumnValue(vtkTable* table, const std::string& name, Value value)
{
  auto* column = ArrayType::SafeDownCast(table->GetColumnByName(name.c_str()));
  if (!column)
  {
    vtkNew<ArrayType> created;
    created->SetName(name.c_str());
    created->SetNumberOfValues(std::max<vtkIdType>(1, table->GetNumberOfRows()));
    table->AddColumn(created);
    column = created;
  }
  column->SetValue(0, value);
}
} // namespace

void AppendTopologyRow(
  vtkTable* table, const VoxelTopologyResult& result, const std::string& genusName)
{
  SetColumnValue<vtkIdTypeArray>(table, names::NumberOfVoxels, vtkIdType(result.NumberOfVoxels));
  SetColumnValue<vtkIdTypeArray>(
    table, names::EulerCharacteristic, vtkIdType(result.EulerCharacteristic));
  SetColumnValue<vtkIdTypeArray>(table, names::B0, vtkIdType(result.B0));
  SetColumnValue<vtkIdTypeArray>(table, names::B1, vtkIdType(result.B1));
  SetColumnValue<vtkIdTypeArray>(table, names::B2, vtkIdType(result.B2));
  SetColumnValue<vtkIdTypeArray>(table, genusName, vtkIdType(result.Genus));
  SetColumnValue<vtkStringArray>(
    table, genusName + names::NoteSuffix, vtkStdString(result.GenusNote));
  SetColumnValue<vtkIntArray>(table, names::IsSeparating, result.IsSeparating ? 1 : 0);
  SetColumnValue<vtkIdTypeArray>(
    table, names::ComplementComponents, vtkIdType(result.ComplementComponents));
}

void AppendMeshTopologyColumns(
  vtkTable* table, const MeshTopologyResult& mesh, const VoxelTopologyResult& voxels)
{
  SetColumnValue<vtkIdTypeArray>(
    table, names::MeshEulerCharacteristic, vtkIdType(mesh.EulerCharacteristic));
  SetColumnValue<vtkIdTypeArray>(table, names::MeshComponents, vtkIdType(mesh.Components));
  SetColumnValue<vtkIntArray>(table, names::MeshIsClosed, mesh.IsClosed ? 1 : 0);
  SetColumnValue<vtkIntArray>(table, names::MeshIsManifold, mesh.IsManifold ? 1 : 0);
  SetColumnValue<vtkIdTypeArray>(table, names::MeshGenus, vtkIdType(mesh.Genus));
  SetColumnValue<vtkStringArray>(table, names::MeshTopologyNote, vtkStdString(mesh.Note));
  const TopologyComparison comparison = MeshTopology::Compare(mesh, voxels);
  SetColumnValue<vtkIntArray>(table, names::TopologyPreserved, comparison.Preserved);
  SetColumnValue<vtkStringArray>(
    table, names::TopologyPreservedNote, vtkStdString(comparison.Note));
}

ProgressHooks FilterProgress(vtkAlgorithm* filter, double begin, double end)
{
  ProgressHooks hooks;
  hooks.Report = [filter, begin, end](
                   double p) { filter->UpdateProgress(begin + (end - begin) * p); };
  hooks.Abort = [filter]() { return filter->CheckAbort(); };
  return hooks;
}

std::string FailedStageOf(vtkDataObject* data)
{
  auto* stage = data && data->GetFieldData()
    ? vtkStringArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(names::FailedStage))
    : nullptr;
  return stage && stage->GetNumberOfValues() > 0 ? stage->GetValue(0) : std::string();
}

namespace
{
bool IsEmptyOutput(vtkDataObject* data)
{
  if (auto* table = vtkTable::SafeDownCast(data))
  {
    return table->GetNumberOfRows() == 0;
  }
  auto* set = vtkDataSet::SafeDownCast(data);
  return !set || (set->GetNumberOfPoints() == 0 && set->GetNumberOfCells() == 0);
}

void MarkFailed(vtkInformationVector* outputVector, const std::string& stage, bool empty)
{
  for (int i = 0; i < outputVector->GetNumberOfInformationObjects(); ++i)
  {
    vtkDataObject* output =
      outputVector->GetInformationObject(i)->Get(vtkDataObject::DATA_OBJECT());
    if (!output)
    {
      continue;
    }
    if (empty)
    {
      output->Initialize();
    }
    vtkNew<vtkStringArray> marker;
    marker->SetName(names::FailedStage);
    marker->InsertNextValue(stage);
    output->GetFieldData()->AddArray(marker);
  }
}
} // namespace

vtkTypeBool GuardedProcessRequest(vtkAlgorithm* filter, const char* stage, vtkInformation* request,
  vtkInformationVector** inputVector, vtkInformationVector* outputVector,
  const std::function<vtkTypeBool()>& process)
{
  const bool data = request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()) != 0;
  if (data)
  {
    for (int port = 0; port < filter->GetNumberOfInputPorts(); ++port)
    {
      for (int i = 0; i < inputVector[port]->GetNumberOfInformationObjects(); ++i)
      {
        const std::string failed = FailedStageOf(
          inputVector[port]->GetInformationObject(i)->Get(vtkDataObject::DATA_OBJECT()));
        if (!failed.empty())
        {
          MarkFailed(outputVector, failed, true);
          return 1;
        }
      }
    }
  }
  std::string failure;
  try
  {
    const vtkTypeBool result = process();
    if (data && !IsQuietEmptyRank())
    {
      bool empty = true;
      for (int i = 0; i < outputVector->GetNumberOfInformationObjects() && empty; ++i)
      {
        empty =
          IsEmptyOutput(outputVector->GetInformationObject(i)->Get(vtkDataObject::DATA_OBJECT()));
      }
      if (empty)
      {
        MarkFailed(outputVector, stage, false);
      }
    }
    return result;
  }
  catch (const std::bad_alloc&)
  {
    failure = "out of memory: the system could not give this execution the memory it needs "
              "(a finer lattice, or voxels spread over a huge box, need more). Lower the "
              "Resolution (or ScaleFactor), or MemoryLimit so that NaiveVoxelize refuses such "
              "sizes before it starts";
  }
  catch (const std::system_error& exception)
  {
    failure = std::string("the system refused a resource (") + exception.what() +
      "): memory or threads are short";
  }
  catch (const std::exception& exception)
  {
    failure = std::string("internal error: ") + exception.what();
  }
  vtkErrorWithObjectMacro(filter, << stage << ": " << failure << ".");
  MarkFailed(outputVector, stage, true);
  return 1;
}

void RequestWholeInput(vtkInformation* info)
{
  if (!info)
  {
    return;
  }
  if (info->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    int extent[6];
    info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
    info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent, 6);
  }
  info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
  info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
  info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
}

} // namespace dig
