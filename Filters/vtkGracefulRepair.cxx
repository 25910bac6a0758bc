// SPDX-License-Identifier: BSD-3-Clause
#include "vtkGracefulRepair.h"

#include "digGracefulRepair.h"
#include "digMeshInput.h"
#include "digMeshTopology.h"
#include "digNaiveVoxelize.h"
#include "digNames.h"
#include "digParallel.h"
#include "digPipelineHelpers.h"
#include "digTriangleSoup.h"
#include "digVoxelDataIO.h"
#include "digVoxelSet.h"
#include "digVoxelTopology.h"

#include <vtkAlgorithmOutput.h>
#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkGracefulRepair);

vtkGracefulRepair::vtkGracefulRepair()
{
  this->SetNumberOfInputPorts(2);
}

void vtkGracefulRepair::SetSourceConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkGracefulRepair::SetSourceData(vtkDataObject* mesh)
{
  this->SetInputData(1, mesh);
}

int vtkGracefulRepair::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkDataSet" : "vtkPolyData");
  return 1;
}

int vtkGracefulRepair::RequestInformation(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // In a distributed run, the Source pieces of all ranks: collective, so here and never in
  // RequestData (digParallel.h).
  // RequestData reads it on rank 0 only (the other ranks' outputs stay empty).
  this->GatheredSource = nullptr;
  if (dig::NumberOfProcesses() > 1)
  {
    vtkSmartPointer<vtkPolyData> source = dig::UpdateAndGatherMeshInput(this, 1);
    if (dig::ProcessRank() == 0)
    {
      this->GatheredSource = source;
    }
  }
  return this->Superclass::RequestInformation(request, inputVector, outputVector);
}

int vtkGracefulRepair::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  dig::RequestWholeInput(inputVector[0]->GetInformationObject(0));
  dig::RequestMeshPiece(inputVector[1]->GetInformationObject(0));
  return 1;
}

vtkTypeBool vtkGracefulRepair::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return dig::GuardedSuperclassRequest(this, "GracefulRepair", request, inputVector, outputVector);
}

int vtkGracefulRepair::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0]);
  // In a distributed run, the mesh pieces of all ranks, gathered by RequestInformation.
  vtkPolyData* mesh = dig::NumberOfProcesses() > 1 ? this->GatheredSource.Get()
                                                   : vtkPolyData::GetData(inputVector[1]);
  vtkDataSet* output = vtkDataSet::GetData(outputVector);
  output->Initialize();
  if (dig::IsQuietEmptyRank())
  {
    return 1;
  }

  dig::VoxelSet naive;
  double xi = 0.0;
  std::string error;
  if (!dig::ReadVoxelSet(input, naive, xi, error))
  {
    vtkErrorMacro("GracefulRepair: " << error << ".");
    return 1;
  }
  if (!mesh || mesh->GetNumberOfPolys() + mesh->GetNumberOfStrips() == 0)
  {
    vtkErrorMacro("GracefulRepair: the Source input (the mesh the image was voxelized from) is "
                  "missing or has no polygons.");
    return 1;
  }
  dig::TriangleSoup soup;
  dig::SoupReport report;
  dig::BuildTriangleSoup(mesh, xi, soup, report);
  if (!report.BadCell.empty())
  {
    vtkErrorMacro("GracefulRepair: the Source mesh is invalid: " << report.BadCell << ".");
    return 1;
  }
  if (report.NonFinitePoints > 0)
  {
    vtkErrorMacro("GracefulRepair: the Source mesh has "
      << report.NonFinitePoints << " points with NaN or infinite coordinates.");
    return 1;
  }

  dig::GracefulRepairer repairer;
  repairer.RepairJumps = this->RepairJumps;
  repairer.CloseTunnels = this->CloseTunnels;
  dig::VoxelSet repaired;
  dig::GracefulRepairStatistics statistics;
  // NaiveVoxelize's output names its mesh (MeshFingerprint): then its naive voxels are used as
  // they are. Any other voxel set is checked against the mesh by voxelizing the mesh again.
  vtkIdType fingerprint = 0;
  const bool named = dig::GetFieldCount(input, dig::names::MeshFingerprint, fingerprint);
  if (named && fingerprint != vtkIdType(dig::Fingerprint(soup)))
  {
    vtkErrorMacro("GracefulRepair: the image and the Source mesh do not belong together: the "
                  "image was voxelized from another mesh (or at another scale factor). Connect "
                  "the mesh that NaiveVoxelize voxelized.");
    return 1;
  }
  dig::VoxelSet recomputedNaive;
  if (!named &&
    !dig::NaiveVoxelizer().Execute(soup, recomputedNaive, dig::FilterProgress(this, 0.0, 0.3)))
  {
    vtkWarningMacro("GracefulRepair: aborted.");
    return 1;
  }
  if (!named && recomputedNaive.Keys != naive.NaiveVoxels().Keys)
  {
    vtkErrorMacro("GracefulRepair: the image and the Source mesh do not belong together: at the "
                  "image's scale factor "
      << xi << " the mesh gives " << recomputedNaive.Size() << " naive voxels, the image holds "
      << naive.CountLabel(dig::NaiveLabel)
      << " (different voxels). Connect the mesh that NaiveVoxelize voxelized.");
    return 1;
  }
  if (!repairer.Repair(soup, named ? naive : recomputedNaive, repaired, statistics,
        dig::FilterProgress(this, named ? 0.0 : 0.3, 0.9)))
  {
    vtkWarningMacro("GracefulRepair: aborted.");
    return 1;
  }

  int extent[6];
  auto* image = vtkImageData::SafeDownCast(input);
  std::array<std::int32_t, 6> bounds;
  if (image && (image->GetExtent(extent), true) && repaired.GetBounds(bounds) &&
    (bounds[0] < extent[0] || bounds[1] >= extent[1] || bounds[2] < extent[2] ||
      bounds[3] >= extent[3] || bounds[4] < extent[4] || bounds[5] >= extent[5]))
  {
    vtkErrorMacro("GracefulRepair: Steiner voxels fall outside the input grid; the image was "
                  "cropped after voxelization.");
    return 1;
  }

  if (image)
  {
    output->CopyStructure(image);
  }
  output->GetFieldData()->ShallowCopy(input->GetFieldData());
  dig::WriteVoxelArrays(repaired, output, xi);
  dig::SetFieldCount(output, dig::names::NumberOfVoxels, vtkIdType(repaired.Size()));
  dig::SetFieldCount(output, "NumberOfJumps", vtkIdType(statistics.Jumps));
  dig::SetFieldCount(output, "NumberOfSteinerVoxels", vtkIdType(statistics.SteinerVoxels()));
  dig::SetFieldCount(output, "NumberOfJumpSteinerVoxels", vtkIdType(statistics.JumpSteinerVoxels));
  dig::SetFieldCount(
    output, "NumberOfTopologySteinerVoxels", vtkIdType(statistics.TopologySteinerVoxels()));
  dig::SetFieldCount(output, "NumberOfTopologyZoneTiles", vtkIdType(statistics.Topology.ZoneTiles));

  // The filter checks itself: the repaired set against the mesh's own topology, which
  // NaiveVoxelize's output carries for its mesh.
  dig::MeshTopologyResult meshTopology;
  if (!named || !dig::GetMeshTopologyFields(input, meshTopology))
  {
    meshTopology = dig::MeshTopology::Compute(soup);
    dig::SetMeshTopologyFields(output, meshTopology);
  }
  const dig::VoxelTopologyResult voxelTopology = dig::VoxelTopology().Compute(repaired);
  dig::VoxelTopology::Remember(repaired.Keys, voxelTopology); // for DIGExtract downstream
  const dig::TopologyComparison comparison =
    dig::MeshTopology::Compare(meshTopology, voxelTopology);
  dig::SetFieldCount(output, dig::names::TopologyPreserved, comparison.Preserved);
  dig::SetFieldString(output, dig::names::TopologyPreservedNote, comparison.Note);
  if (comparison.Preserved == 0)
  {
    vtkWarningMacro("GracefulRepair: the repaired voxel set does not have the mesh's topology ("
      << comparison.Note
      << "): a feature of the mesh (a wall, a gap, a tube or a hole) is too narrow for the "
         "lattice at scale factor "
      << xi
      << " (the repair keeps the topology when every one spans at least 4 voxels). A finer "
         "Resolution, a larger ScaleFactor, or NaiveVoxelize's SizingMode Automatic resolves it.");
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkGracefulRepair::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RepairJumps: " << this->RepairJumps << "\n";
  os << indent << "CloseTunnels: " << this->CloseTunnels << "\n";
}
