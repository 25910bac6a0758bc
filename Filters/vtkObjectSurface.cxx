// SPDX-License-Identifier: BSD-3-Clause
#include "vtkObjectSurface.h"

#include "digMemory.h"
#include "digNames.h"
#include "digObjectSurface.h"
#include "digParallel.h"
#include "digPipelineHelpers.h"
#include "digVoxelDataIO.h"
#include "digVoxelSet.h"
#include "digVoxelTopology.h"

#include <vtkAlgorithmOutput.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDataSetAttributes.h>
#include <vtkDemandDrivenPipeline.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkStringArray.h>
#include <vtkTable.h>

#include <algorithm>
#include <sstream>
#include <type_traits>

vtkStandardNewMacro(vtkObjectSurface);

vtkObjectSurface::vtkObjectSurface()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(2);
  // The active point scalars, else the active cell scalars.
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS_THEN_CELLS, vtkDataSetAttributes::SCALARS);
}

vtkDataSet* vtkObjectSurface::GetOutput()
{
  return vtkDataSet::SafeDownCast(this->GetOutputDataObject(0));
}

vtkTable* vtkObjectSurface::GetTopology()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(1));
}

int vtkObjectSurface::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkObjectSurface::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 1 ? "vtkTable" : "vtkDataSet");
  return 1;
}

vtkTypeBool vtkObjectSurface::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Guarded as every filter of the suite: a failure marks the outputs (the next stage then
  // stays quiet), a failed input passes on, and an exception (std::bad_alloc) is an error.
  return dig::GuardedProcessRequest(
    this, "ObjectSurface", request, inputVector, outputVector, [&]() {
      return dig::DispatchRequest(this, request, inputVector, outputVector,
        { &vtkObjectSurface::RequestDataObject, &vtkObjectSurface::RequestInformation,
          &vtkObjectSurface::RequestData });
    });
}

int vtkObjectSurface::RequestDataObject(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  dig::EnsureVoxelOutput(outputVector->GetInformationObject(0), this->OutputType == VOXEL_LIST);
  vtkInformation* tableInfo = outputVector->GetInformationObject(1);
  if (!vtkTable::SafeDownCast(tableInfo->Get(vtkDataObject::DATA_OBJECT())))
  {
    tableInfo->Set(vtkDataObject::DATA_OBJECT(), vtkSmartPointer<vtkTable>::New());
  }
  return 1;
}

int vtkObjectSurface::RequestedAssociation()
{
  vtkInformation* info = this->GetInputArrayInformation(0);
  if (info && info->Has(vtkDataObject::FIELD_ASSOCIATION()))
  {
    const int association = info->Get(vtkDataObject::FIELD_ASSOCIATION());
    if (association == vtkDataObject::FIELD_ASSOCIATION_POINTS ||
      association == vtkDataObject::FIELD_ASSOCIATION_CELLS)
    {
      return association;
    }
  }
  return -1;
}

namespace
{
/// "'a', 'b'" (the names of the arrays of `data`), or "none".
std::string ArrayNames(vtkFieldData* data)
{
  std::string names;
  for (int i = 0; i < data->GetNumberOfArrays(); ++i)
  {
    const char* name = data->GetArrayName(i);
    names += (names.empty() ? "'" : ", '") + std::string(name ? name : "(unnamed)") + "'";
  }
  return names.empty() ? "none" : names;
}

/// Samples per axis and the first sample's centre of a grid of `extent` read at its points or
/// its cells (a flat axis, one point, has one cell whose centre is that point).
void SampleGeometry(const int extent[6], const double origin[3], const double spacing[3],
  int association, std::array<std::int64_t, 3>& dimensions, std::array<double, 3>& firstCentre)
{
  const bool cells = association == vtkDataObject::FIELD_ASSOCIATION_CELLS;
  for (int a = 0; a < 3; ++a)
  {
    const std::int64_t points = std::int64_t(extent[2 * a + 1]) - extent[2 * a] + 1;
    const bool cellsAlong = cells && points > 1;
    dimensions[a] = cellsAlong ? points - 1 : points;
    firstCentre[a] = origin[a] + spacing[a] * (double(extent[2 * a]) + (cellsAlong ? 0.5 : 0.0));
  }
}

template <typename T>
constexpr int ValueTypeOf()
{
  if (std::is_floating_point<T>::value)
  {
    return sizeof(T) == 4 ? dig::ScalarVolume::Float32 : dig::ScalarVolume::Float64;
  }
  const bool sign = std::is_signed<T>::value;
  switch (sizeof(T))
  {
    case 1:
      return sign ? dig::ScalarVolume::Int8 : dig::ScalarVolume::UInt8;
    case 2:
      return sign ? dig::ScalarVolume::Int16 : dig::ScalarVolume::UInt16;
    case 4:
      return sign ? dig::ScalarVolume::Int32 : dig::ScalarVolume::UInt32;
    default:
      return sign ? dig::ScalarVolume::Int64 : dig::ScalarVolume::UInt64;
  }
}

template <typename ArrayType, typename Value>
void AddColumn(vtkTable* table, const char* name, Value value)
{
  vtkNew<ArrayType> column;
  column->SetName(name);
  column->InsertNextValue(value);
  table->AddColumn(column);
}
} // namespace

bool vtkObjectSurface::PlanGrid(const int extent[6], const double origin[3],
  const double spacing[3], int association, dig::ObjectGrid& grid, std::string& error)
{
  std::array<std::int64_t, 3> dimensions;
  std::array<double, 3> firstCentre;
  SampleGeometry(extent, origin, spacing, association, dimensions, firstCentre);
  std::ostringstream message;
  message << "ObjectSurface: ";
  std::string reason;
  if (!dig::PlanObjectGrid(dimensions, { { spacing[0], spacing[1], spacing[2] } }, firstCentre,
        this->TargetSpacing, grid, reason))
  {
    message << reason << ".";
    error = message.str();
    return false;
  }
  const double needed = grid.NumberOfCells() * dig::VoxelImageBytesPerCell;
  if (this->OutputType == IMAGE && needed > this->MemoryLimit * 1024.0 * 1024.0)
  {
    message << "the output grid of " << grid.Dimensions[0] << " x " << grid.Dimensions[1] << " x "
            << grid.Dimensions[2] << " voxels of spacing " << grid.Spacing
            << (grid.Resampled() ? " (resampled)" : "") << " would need "
            << dig::FormatBytes(needed) << " of cell arrays, more than MemoryLimit ("
            << dig::FormatBytes(this->MemoryLimit * 1024.0 * 1024.0)
            << "). Choose the voxel list output (OutputType), whose size follows the surface, a "
               "larger TargetSpacing, or raise MemoryLimit.";
    error = message.str();
    return false;
  }
  return true;
}

int vtkObjectSurface::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  this->GridError.clear();
  if (this->OutputType == VOXEL_LIST)
  {
    return 1; // no extent to announce
  }
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  int association = this->RequestedAssociation();
  if (association < 0 && this->GetNumberOfInputConnections(0) > 0)
  {
    // Points or cells: the data tell. Bring the input up to date first, with the request
    // RequestUpdateExtent will make, so that the upstream executes once.
    dig::RequestWholeInput(inInfo);
    if (vtkAlgorithm* producer = this->GetInputAlgorithm(0, 0))
    {
      producer->Update(this->GetInputConnection(0, 0)->GetIndex());
    }
    this->GetInputArrayToProcess(0, vtkImageData::GetData(inInfo), association);
  }
  int extent[6] = { 0, -1, 0, -1, 0, -1 };
  double origin[3] = { 0, 0, 0 }, spacing[3] = { 1, 1, 1 };
  if (inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  }
  if (inInfo->Has(vtkDataObject::ORIGIN()))
  {
    inInfo->Get(vtkDataObject::ORIGIN(), origin);
  }
  if (inInfo->Has(vtkDataObject::SPACING()))
  {
    inInfo->Get(vtkDataObject::SPACING(), spacing);
  }
  dig::ObjectGrid grid;
  if (!this->PlanGrid(extent, origin, spacing, association, grid, this->GridError))
  {
    if (!dig::IsQuietEmptyRank()) // every rank finds the same error: rank 0 reports it
    {
      vtkErrorMacro(<< this->GridError);
    }
    const int empty[6] = { 0, -1, 0, -1, 0, -1 };
    outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), empty, 6);
    return 1;
  }
  const std::array<int, 6> outExtent = dig::PointExtentOfCells(grid.CellBounds());
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), outExtent.data(), 6);
  const double h = grid.Spacing;
  const double outSpacing[3] = { h, h, h };
  const double outOrigin[3] = { -0.5 * h, -0.5 * h, -0.5 * h };
  outInfo->Set(vtkDataObject::SPACING(), outSpacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), outOrigin, 3);
  outInfo->Set(CAN_PRODUCE_SUB_EXTENT(), 0);
  return 1;
}

int vtkObjectSurface::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* image = vtkImageData::GetData(inputVector[0]);
  vtkDataSet* output = vtkDataSet::GetData(outputVector, 0);
  vtkTable* table = vtkTable::GetData(outputVector, 1);
  output->Initialize();
  table->Initialize();
  this->UsedSpacing = 0.0;
  if (dig::IsQuietEmptyRank())
  {
    return 1; // rank 0 holds the voxels of a distributed run (digParallel.h)
  }
  if (!image || image->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("ObjectSurface: the input image is empty.");
    return 1;
  }
  int association = -1;
  vtkDataArray* array = this->GetInputArrayToProcess(0, image, association);
  vtkInformation* selected = this->GetInputArrayInformation(0);
  const bool named = selected && selected->Has(vtkDataObject::FIELD_NAME()) &&
    selected->Get(vtkDataObject::FIELD_NAME())[0] != '\0';
  if (!array && !named)
  {
    // No name (pvpython's ObjectSurface(Input=reader) before the reader has run leaves Scalars
    // [None, '']): the active scalars, as by default.
    if ((array = image->GetPointData()->GetScalars()))
    {
      association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
    }
    else if ((array = image->GetCellData()->GetScalars()))
    {
      association = vtkDataObject::FIELD_ASSOCIATION_CELLS;
    }
  }
  if (!array)
  {
    if (named)
    {
      vtkErrorMacro("ObjectSurface: the input has no array '"
        << selected->Get(vtkDataObject::FIELD_NAME())
        << "' (point arrays: " << ArrayNames(image->GetPointData())
        << "; cell arrays: " << ArrayNames(image->GetCellData()) << ").");
    }
    else
    {
      vtkErrorMacro(
        "ObjectSurface: the input has no array to read: select a point or cell array "
        "(SetInputArrayToProcess, ParaView's Scalars), or give the image active scalars.");
    }
    return 1;
  }
  const char* name = array->GetName() ? array->GetName() : "(unnamed)";
  if (association != vtkDataObject::FIELD_ASSOCIATION_POINTS &&
    association != vtkDataObject::FIELD_ASSOCIATION_CELLS)
  {
    vtkErrorMacro("ObjectSurface: the array '" << name << "' is neither a point nor a cell array.");
    return 1;
  }
  const bool cells = association == vtkDataObject::FIELD_ASSOCIATION_CELLS;
  const vtkIdType expected = cells ? image->GetNumberOfCells() : image->GetNumberOfPoints();
  if (array->GetNumberOfComponents() != 1 || array->GetNumberOfTuples() != expected)
  {
    vtkErrorMacro("ObjectSurface: the "
      << (cells ? "cell" : "point") << " array '" << name << "' has "
      << array->GetNumberOfComponents() << " components and " << array->GetNumberOfTuples()
      << " tuples; one component per " << (cells ? "cell" : "point") << " (" << expected
      << ") is needed.");
    return 1;
  }
  // A contiguous array of one of the usual value types (a copy if the array is implicit or
  // stored otherwise).
  vtkSmartPointer<vtkDataArray> values = array;
  if (!array->HasStandardMemoryLayout())
  {
    values = vtk::TakeSmartPointer(vtkDataArray::CreateDataArray(array->GetDataType()));
    values->DeepCopy(array);
  }
  dig::ScalarVolume volume;
  volume.Values = values->GetVoidPointer(0);
  switch (values->GetDataType())
  {
    vtkTemplateMacro(volume.Type = ValueTypeOf<VTK_TT>());
    default:
      vtkErrorMacro("ObjectSurface: the array '"
        << name << "' is of type " << values->GetDataTypeAsString() << ", not a numeric type.");
      return 1;
  }
  if (vtkMatrix3x3* direction = image->GetDirectionMatrix())
  {
    if (!direction->IsIdentity())
    {
      vtkWarningMacro(
        "ObjectSurface: the image's direction matrix is not the identity; the voxel "
        "set lies along the image's index axes (the topology does not depend on it).");
    }
  }
  int extent[6];
  image->GetExtent(extent);
  double origin[3], spacing[3];
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  volume.Spacing = { { spacing[0], spacing[1], spacing[2] } };
  SampleGeometry(extent, origin, spacing, association, volume.Dimensions, volume.FirstCentre);
  dig::ObjectGrid grid;
  std::string error;
  if (!this->PlanGrid(extent, origin, spacing, association, grid, error))
  {
    if (this->OutputType == VOXEL_LIST || error != this->GridError) // not reported yet
    {
      vtkErrorMacro(<< error);
    }
    return 1;
  }
  if (vtkImageData::SafeDownCast(output))
  {
    const std::array<int, 6> announced = dig::PointExtentOfCells(grid.CellBounds());
    const int* whole =
      outputVector->GetInformationObject(0)->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
    if (!whole || !std::equal(announced.begin(), announced.end(), whole))
    {
      vtkErrorMacro("ObjectSurface: the input's grid changed since the pipeline's information "
                    "pass (its array moved between points and cells?); update again.");
      return 1;
    }
  }

  dig::ObjectSurfaceExtractor extractor;
  extractor.Selection.Mode =
    this->SelectionMode == LABEL ? dig::ObjectSelection::Label : dig::ObjectSelection::Threshold;
  extractor.Selection.Lower = this->LowerThreshold;
  extractor.Selection.Upper = this->UpperThreshold;
  extractor.Selection.LabelValue = this->LabelValue;
  extractor.TargetSpacing = this->TargetSpacing;
  this->UpdateProgress(0.0);
  dig::ObjectSurfaceResult result;
  if (!extractor.Execute(volume, result, error, dig::FilterProgress(this, 0.0, 0.9)))
  {
    if (error.empty())
    {
      vtkWarningMacro("ObjectSurface: aborted.");
    }
    else
    {
      vtkErrorMacro("ObjectSurface: " << error << ".");
    }
    return 1;
  }
  const std::string done = result.Grid.Describe();
  if (grid.Resampled())
  {
    vtkOutputWindowDisplayText(("ObjectSurface: " + done + ".\n").c_str());
  }

  const double xi = 1.0 / grid.Spacing;
  const dig::VoxelSet& surface = result.Surface;
  if (auto* outImage = vtkImageData::SafeDownCast(output))
  {
    dig::SetUpLatticeImage(outImage, grid.CellBounds(), xi);
  }
  else if (double(surface.Size()) >= dig::MaximumVoxelListSize ||
    double(surface.Size()) * dig::VoxelListBytesPerVoxel > this->MemoryLimit * 1024.0 * 1024.0)
  {
    vtkErrorMacro("ObjectSurface: the voxel list of "
      << surface.Size() << " voxels would need "
      << dig::FormatBytes(double(surface.Size()) * dig::VoxelListBytesPerVoxel)
      << ", more than MemoryLimit (" << dig::FormatBytes(this->MemoryLimit * 1024.0 * 1024.0)
      << ") or the 2^31 voxels a list holds.");
    return 1;
  }
  dig::WriteVoxelArrays(surface, output, xi);
  dig::SetFieldCount(output, dig::names::NumberOfVoxels, vtkIdType(surface.Size()));
  dig::SetFieldCount(
    output, dig::names::NumberOfObjectVoxels, vtkIdType(result.SolidTopology.NumberOfVoxels));
  vtkNew<vtkDoubleArray> translation;
  translation->SetName("LatticeTranslation");
  translation->SetNumberOfComponents(3);
  translation->InsertNextTuple(grid.Translation.data());
  output->GetFieldData()->AddArray(translation);
  dig::SetFieldString(output, "Resampling", done);

  const dig::VoxelTopologyResult& solid = result.SolidTopology;
  dig::AppendTopologyRow(table, result.SurfaceTopology);
  AddColumn<vtkIdTypeArray>(table, "SolidVoxels", vtkIdType(solid.NumberOfVoxels));
  AddColumn<vtkIdTypeArray>(
    table, "SolidEulerCharacteristic", vtkIdType(solid.EulerCharacteristic));
  AddColumn<vtkIdTypeArray>(table, "SolidB0", vtkIdType(solid.B0));
  AddColumn<vtkIdTypeArray>(table, "SolidB1", vtkIdType(solid.B1));
  AddColumn<vtkIdTypeArray>(table, "SolidB2", vtkIdType(solid.B2));
  AddColumn<vtkStringArray>(table, "SolidAdjacency",
    vtkStdString("26/6: object voxels 26-adjacent, background 6-adjacent (closed cubes)"));
  AddColumn<vtkIdTypeArray>(table, "ThinVoxels", vtkIdType(result.ThinVoxels));
  AddColumn<vtkDoubleArray>(table, "Spacing", grid.Spacing);
  AddColumn<vtkStringArray>(table, "Resampling", vtkStdString(done));
  this->UsedSpacing = grid.Spacing;
  this->UpdateProgress(1.0);
  return 1;
}

void vtkObjectSurface::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OutputType: " << dig::VoxelOutputTypeName(this->OutputType) << "\n";
  os << indent << "SelectionMode: " << (this->SelectionMode == LABEL ? "label" : "threshold")
     << "\n";
  os << indent << "LowerThreshold: " << this->LowerThreshold << "\n";
  os << indent << "UpperThreshold: " << this->UpperThreshold << "\n";
  os << indent << "LabelValue: " << this->LabelValue << "\n";
  os << indent << "TargetSpacing: " << this->TargetSpacing << "\n";
  os << indent << "MemoryLimit (MiB): " << this->MemoryLimit << "\n";
  os << indent << "UsedSpacing: " << this->UsedSpacing << "\n";
}
