// SPDX-License-Identifier: BSD-3-Clause
#include "digParallel.h"

#include <vtkAlgorithm.h>
#include <vtkAlgorithmOutput.h>
#include <vtkAppendPolyData.h>
#include <vtkDataObject.h>
#include <vtkDataSetAttributes.h>
#include <vtkInformation.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkUnsignedCharArray.h>

#include <vector>

namespace dig
{

namespace
{
vtkMultiProcessController* Controller()
{
  return vtkMultiProcessController::GetGlobalController();
}

/// `piece` without its duplicate ghost cells (the copies of cells another rank owns), so that
/// the gathered mesh holds every cell once; `piece` itself when it has none.
vtkSmartPointer<vtkPolyData> OwnedCells(vtkPolyData* piece)
{
  vtkUnsignedCharArray* ghosts = piece->GetCellGhostArray();
  bool any = false;
  for (vtkIdType c = 0; ghosts && !any && c < ghosts->GetNumberOfValues(); ++c)
  {
    any = (ghosts->GetValue(c) & vtkDataSetAttributes::DUPLICATECELL) != 0;
  }
  if (!any)
  {
    return piece;
  }
  auto owned = vtkSmartPointer<vtkPolyData>::New();
  owned->DeepCopy(piece);
  owned->BuildCells();
  ghosts = owned->GetCellGhostArray();
  for (vtkIdType c = 0; c < ghosts->GetNumberOfValues(); ++c)
  {
    if (ghosts->GetValue(c) & vtkDataSetAttributes::DUPLICATECELL)
    {
      owned->DeleteCell(c);
    }
  }
  owned->RemoveDeletedCells();
  return owned;
}
}

int ProcessRank()
{
  vtkMultiProcessController* controller = Controller();
  return controller ? controller->GetLocalProcessId() : 0;
}

int NumberOfProcesses()
{
  vtkMultiProcessController* controller = Controller();
  return controller ? controller->GetNumberOfProcesses() : 1;
}

bool IsQuietEmptyRank()
{
  return NumberOfProcesses() > 1 && ProcessRank() > 0;
}

vtkSmartPointer<vtkPolyData> GatherPolyData(vtkPolyData* piece)
{
  vtkMultiProcessController* controller = Controller();
  if (!controller || controller->GetNumberOfProcesses() <= 1)
  {
    return piece;
  }

  // Every rank sends something, so that the collective call matches on all of them.
  vtkSmartPointer<vtkPolyData> sent =
    piece ? OwnedCells(piece) : vtkSmartPointer<vtkPolyData>::New();
  std::vector<vtkSmartPointer<vtkDataObject>> received;
  if (!controller->AllGather(sent.Get(), received) ||
    int(received.size()) != controller->GetNumberOfProcesses())
  {
    return nullptr;
  }

  // received[r] is rank r's piece. Empty pieces are left out of the append: they would make
  // vtkAppendPolyData drop the arrays they lack.
  std::vector<vtkPolyData*> pieces;
  for (const auto& object : received)
  {
    vtkPolyData* part = vtkPolyData::SafeDownCast(object);
    if (part && (part->GetNumberOfPoints() > 0 || part->GetNumberOfCells() > 0))
    {
      pieces.push_back(part);
    }
  }
  auto whole = vtkSmartPointer<vtkPolyData>::New();
  if (pieces.size() == 1)
  {
    whole->ShallowCopy(pieces[0]);
  }
  else if (pieces.size() > 1)
  {
    vtkNew<vtkAppendPolyData> append;
    // Float points stay float, double stays double: the voxels of a triangle do not change.
    append->SetOutputPointsPrecision(vtkAlgorithm::DEFAULT_PRECISION);
    for (vtkPolyData* part : pieces) // rank order
    {
      append->AddInputData(part);
    }
    append->Update();
    whole->ShallowCopy(append->GetOutput());
  }
  return whole;
}

void RequestMeshPiece(vtkInformation* info)
{
  if (!info)
  {
    return;
  }
  info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), ProcessRank());
  info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), NumberOfProcesses());
  info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
}

vtkSmartPointer<vtkPolyData> UpdateAndGatherMeshInput(vtkAlgorithm* algorithm, int port)
{
  vtkPolyData* piece = nullptr;
  if (algorithm && port >= 0 && port < algorithm->GetNumberOfInputPorts() &&
    algorithm->GetNumberOfInputConnections(port) > 0)
  {
    // The request RequestUpdateExtent will make, so that the upstream executes once.
    RequestMeshPiece(algorithm->GetInputInformation(port, 0));
    if (vtkAlgorithm* producer = algorithm->GetInputAlgorithm(port, 0))
    {
      producer->Update(algorithm->GetInputConnection(port, 0)->GetIndex());
    }
    piece = vtkPolyData::SafeDownCast(algorithm->GetInputDataObject(port, 0));
  }
  return GatherPolyData(piece);
}

} // namespace dig
