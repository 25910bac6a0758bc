// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDIGExtract.h"

#include "digDIGExtract.h"
#include "digImageBridge.h"
#include "digParallel.h"
#include "digVoxelTopology.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDemandDrivenPipeline.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkUnsignedCharArray.h>

#include <sstream>

vtkStandardNewMacro(vtkDIGExtract);

vtkDIGExtract::vtkDIGExtract()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(3);
}

void vtkDIGExtract::AddDistance(int distance)
{
  this->Distances.push_back(distance);
  this->Modified();
}

void vtkDIGExtract::RemoveAllDistances()
{
  if (!this->Distances.empty())
  {
    this->Distances.clear();
    this->Modified();
  }
}

vtkPolyData* vtkDIGExtract::GetDIGs()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(0));
}

vtkPolyData* vtkDIGExtract::GetLevelGraph()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(1));
}

vtkTable* vtkDIGExtract::GetTopology()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(2));
}

int vtkDIGExtract::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  return 1;
}

int vtkDIGExtract::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 2 ? "vtkTable" : "vtkPolyData");
  return 1;
}

vtkTypeBool vtkDIGExtract::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
  {
    // Unknown until this execution says otherwise, also when the guard skips it (a stage
    // upstream failed): the panel must never show the previous execution's numbers.
    this->Genus = this->Handles = this->NumberOfLevels = this->NumberOfDIGs = -1;
  }
  return dig::GuardedProcessRequest(this, "DIGExtract", request, inputVector, outputVector,
    [&]() -> vtkTypeBool {
      if (request->Has(vtkStreamingDemandDrivenPipeline::REQUEST_UPDATE_EXTENT()))
      {
        dig::RequestWholeInput(inputVector[0]->GetInformationObject(0));
        return 1;
      }
      if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
      {
        return this->RequestData(request, inputVector, outputVector);
      }
      return this->Superclass::ProcessRequest(request, inputVector, outputVector);
    });
}

namespace
{
template <typename ArrayType>
vtkSmartPointer<ArrayType> NamedArray(const char* name)
{
  auto array = vtkSmartPointer<ArrayType>::New();
  array->SetName(name);
  return array;
}
} // namespace

int vtkDIGExtract::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* image = vtkDataSet::GetData(inputVector[0]);
  vtkPolyData* digsOut = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* graphOut = vtkPolyData::GetData(outputVector, 1);
  vtkTable* table = vtkTable::GetData(outputVector, 2);
  digsOut->Initialize();
  graphOut->Initialize();
  table->Initialize();
  this->Genus = this->Handles = this->NumberOfLevels = this->NumberOfDIGs = -1;
  if (dig::IsQuietEmptyRank())
  {
    return 1; // rank 0 holds the voxels of a distributed run (digParallel.h)
  }

  dig::VoxelSet all;
  double xi = 0.0;
  std::string error;
  if (!dig::ReadVoxelSet(image, all, xi, error))
  {
    vtkErrorMacro("DIGExtract: " << error << ".");
    return 1;
  }
  std::vector<std::int32_t> allDistances;
  if (!dig::GatherVoxelValues(image, dig::names::GeodesicDistance, all.Keys, allDistances))
  {
    vtkErrorMacro("DIGExtract: the input has no int32 cell array 'GeodesicDistance': apply "
                  "GeodesicBFS first.");
    return 1;
  }
  // The DIGs live on the reached voxels.
  dig::VoxelSet reached;
  std::vector<std::int32_t> distances;
  for (std::size_t i = 0; i < all.Size(); ++i)
  {
    if (allDistances[i] >= 0)
    {
      reached.PushBack(all.Keys[i], all.Labels[i], all.TriangleIds[i], all.Axes[i]);
      distances.push_back(allDistances[i]);
    }
  }
  if (reached.Empty())
  {
    vtkErrorMacro("DIGExtract: no voxel has a geodesic distance (GeodesicDistance is -1 everywhere).");
    return 1;
  }

  dig::DIGExtractor extractor;
  extractor.Tau = this->Tau;
  extractor.FirstLevel = this->FirstLevel;
  extractor.LastLevel = this->LastLevel;
  extractor.ExplicitDistances = this->Distances;
  const dig::ProgressHooks hooks = dig::FilterProgress(this, 0.0, 0.8);
  dig::DIGExtractResult result;
  if (!extractor.Execute(reached, distances, result, hooks))
  {
    vtkWarningMacro("DIGExtract: aborted.");
    return 1;
  }
  if (result.Distances.empty())
  {
    vtkWarningMacro("DIGExtract: no level lies within the geodesic distances 0 .. "
      << *std::max_element(distances.begin(), distances.end()) << " (Tau " << this->Tau << ").");
  }

  // Port 0: DIG voxels and walks.
  {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    vtkNew<vtkCellArray> verts, lines;
    auto level = NamedArray<vtkIntArray>("Level");
    auto distance = NamedArray<vtkIntArray>("Distance");
    auto component = NamedArray<vtkIntArray>("ComponentId");
    auto label = NamedArray<vtkUnsignedCharArray>("VoxelLabel");
    auto cellLevel = NamedArray<vtkIntArray>("Level");
    auto cellComponent = NamedArray<vtkIntArray>("ComponentId");
    auto cellClosed = NamedArray<vtkUnsignedCharArray>("IsClosed");
    auto cellMinimal = NamedArray<vtkUnsignedCharArray>("IsZeroMinimal");
    auto cellSize = NamedArray<vtkIdTypeArray>("NumberOfVoxels");
    auto cellReplacements = NamedArray<vtkIdTypeArray>("SteinerReplacements");
    std::vector<vtkIdType> pointOf(reached.Size(), -1);
    auto addCellValues = [&](const dig::DIGCurve& dig, int id) {
      cellLevel->InsertNextValue(dig.Level);
      cellComponent->InsertNextValue(id);
      cellClosed->InsertNextValue(dig.Closed ? 1 : 0);
      cellMinimal->InsertNextValue(dig.ZeroMinimal ? 1 : 0);
      cellSize->InsertNextValue(vtkIdType(dig.Voxels.size()));
      cellReplacements->InsertNextValue(vtkIdType(dig.SteinerReplacements));
    };
    for (std::size_t d = 0; d < result.DIGs.size(); ++d)
    {
      const dig::DIGCurve& dig = result.DIGs[d];
      for (std::int64_t v : dig.Voxels)
      {
        const auto c = dig::UnpackVoxel(reached.Keys[std::size_t(v)]);
        const vtkIdType p = points->InsertNextPoint(c[0] / xi, c[1] / xi, c[2] / xi);
        pointOf[std::size_t(v)] = p;
        level->InsertNextValue(dig.Level);
        distance->InsertNextValue(dig.Distance);
        component->InsertNextValue(int(d));
        label->InsertNextValue(reached.Labels[std::size_t(v)]);
        verts->InsertNextCell(1, &p);
        addCellValues(dig, int(d));
      }
    }
    // Lines come after the vertices in vtkPolyData's cell order.
    for (std::size_t d = 0; d < result.DIGs.size(); ++d)
    {
      const dig::DIGCurve& dig = result.DIGs[d];
      for (std::size_t w = 0; w < dig.Walks.size(); ++w)
      {
        const auto& walk = dig.Walks[w];
        const bool close = w == 0 && dig.WalkClosed;
        if (walk.size() < 2)
        {
          continue;
        }
        lines->InsertNextCell(vtkIdType(walk.size() + (close ? 1 : 0)));
        for (std::int64_t v : walk)
        {
          lines->InsertCellPoint(pointOf[std::size_t(v)]);
        }
        if (close)
        {
          lines->InsertCellPoint(pointOf[std::size_t(walk.front())]);
        }
        addCellValues(dig, int(d));
      }
    }
    digsOut->SetPoints(points);
    digsOut->SetVerts(verts);
    digsOut->SetLines(lines);
    digsOut->GetPointData()->AddArray(level);
    digsOut->GetPointData()->AddArray(distance);
    digsOut->GetPointData()->AddArray(component);
    digsOut->GetPointData()->AddArray(label);
    digsOut->GetPointData()->SetActiveScalars("Level");
    for (vtkDataArray* a : { static_cast<vtkDataArray*>(cellLevel), static_cast<vtkDataArray*>(cellComponent),
           static_cast<vtkDataArray*>(cellClosed), static_cast<vtkDataArray*>(cellMinimal),
           static_cast<vtkDataArray*>(cellSize), static_cast<vtkDataArray*>(cellReplacements) })
    {
      digsOut->GetCellData()->AddArray(a);
    }
  }

  // Port 1: the level graph.
  {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    vtkNew<vtkCellArray> lines;
    auto level = NamedArray<vtkIntArray>("Level");
    auto distance = NamedArray<vtkIntArray>("Distance");
    auto size = NamedArray<vtkIdTypeArray>("Size");
    auto kind = NamedArray<vtkUnsignedCharArray>("NodeKind");
    for (const auto& node : result.Nodes)
    {
      points->InsertNextPoint(node.Centroid[0] / xi, node.Centroid[1] / xi, node.Centroid[2] / xi);
      level->InsertNextValue(node.Level);
      distance->InsertNextValue(node.Distance);
      size->InsertNextValue(vtkIdType(node.Size));
      kind->InsertNextValue(node.DIG >= 0 ? 0 : 1);
    }
    for (const auto& edge : result.Edges)
    {
      const vtkIdType ids[2] = { edge.first, edge.second };
      lines->InsertNextCell(2, ids);
    }
    graphOut->SetPoints(points);
    graphOut->SetLines(lines);
    graphOut->GetPointData()->AddArray(level);
    graphOut->GetPointData()->AddArray(distance);
    graphOut->GetPointData()->AddArray(size);
    graphOut->GetPointData()->AddArray(kind);
    graphOut->GetPointData()->SetActiveScalars("Level"); // ParaView colours it by Level on Show
  }

  // Port 2: the topology table, with the independent check beside it.
  {
    const dig::VoxelTopologyResult voxelTopology = dig::VoxelTopology().Compute(reached);
    std::ostringstream levels;
    for (std::size_t i = 0; i < result.ArticulationDistances.size(); ++i)
    {
      levels << (i ? "," : "") << result.ArticulationDistances[i];
    }
    auto addColumn = [table](vtkAbstractArray* column) { table->AddColumn(column); };
    auto genus = NamedArray<vtkIdTypeArray>("Genus");
    genus->InsertNextValue(vtkIdType(result.Genus));
    auto handles = NamedArray<vtkIdTypeArray>("Handles");
    handles->InsertNextValue(vtkIdType(result.PaperHandles));
    auto splits = NamedArray<vtkIdTypeArray>("SplitEvents");
    splits->InsertNextValue(vtkIdType(result.SplitEvents));
    auto merges = NamedArray<vtkIdTypeArray>("MergeEvents");
    merges->InsertNextValue(vtkIdType(result.MergeEvents));
    auto articulation = NamedArray<vtkStringArray>("ArticulationLevels");
    articulation->InsertNextValue(levels.str());
    auto levelCount = NamedArray<vtkIdTypeArray>("NumberOfLevels");
    levelCount->InsertNextValue(vtkIdType(result.Distances.size()));
    auto digCount = NamedArray<vtkIdTypeArray>("NumberOfDIGs");
    digCount->InsertNextValue(vtkIdType(result.DIGs.size()));
    for (vtkAbstractArray* column : { static_cast<vtkAbstractArray*>(genus),
           static_cast<vtkAbstractArray*>(handles), static_cast<vtkAbstractArray*>(splits),
           static_cast<vtkAbstractArray*>(merges), static_cast<vtkAbstractArray*>(articulation),
           static_cast<vtkAbstractArray*>(levelCount), static_cast<vtkAbstractArray*>(digCount) })
    {
      addColumn(column);
    }
    dig::AppendTopologyRow(table, voxelTopology, "VoxelGenus");
    auto agrees = NamedArray<vtkIntArray>("Agrees");
    agrees->InsertNextValue(voxelTopology.Genus >= 0 && voxelTopology.Genus == result.Genus ? 1 : 0);
    addColumn(agrees);
  }
  this->Genus = int(result.Genus);
  this->Handles = int(result.PaperHandles);
  this->NumberOfLevels = int(result.Distances.size());
  this->NumberOfDIGs = int(result.DIGs.size());
  this->UpdateProgress(1.0);
  return 1;
}

void vtkDIGExtract::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Tau: " << this->Tau << "\n";
  os << indent << "FirstLevel: " << this->FirstLevel << "\n";
  os << indent << "LastLevel: " << this->LastLevel << "\n";
  os << indent << "Distances:";
  for (int d : this->Distances)
  {
    os << " " << d;
  }
  os << "\n";
  os << indent << "Genus: " << this->Genus << "\n";
  os << indent << "Handles: " << this->Handles << "\n";
  os << indent << "NumberOfLevels: " << this->NumberOfLevels << "\n";
  os << indent << "NumberOfDIGs: " << this->NumberOfDIGs << "\n";
}
