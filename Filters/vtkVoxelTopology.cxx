// SPDX-License-Identifier: BSD-3-Clause
#include "vtkVoxelTopology.h"

#include "digMeshTopology.h"
#include "digParallel.h"
#include "digPipelineHelpers.h"
#include "digVoxelDataIO.h"
#include "digVoxelSet.h"
#include "digVoxelTopology.h"

#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkTable.h>

vtkStandardNewMacro(vtkVoxelTopology);

int vtkVoxelTopology::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  return 1;
}

int vtkVoxelTopology::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  dig::RequestWholeInput(inputVector[0]->GetInformationObject(0));
  return 1;
}

vtkTypeBool vtkVoxelTopology::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return dig::GuardedSuperclassRequest(this, "VoxelTopology", request, inputVector, outputVector);
}

int vtkVoxelTopology::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* image = vtkDataSet::GetData(inputVector[0]);
  vtkTable* output = vtkTable::GetData(outputVector);
  output->Initialize();
  if (dig::IsQuietEmptyRank())
  {
    return 1; // rank 0 holds the voxels of a distributed run (digParallel.h)
  }
  dig::VoxelSet voxels;
  double xi = 0.0;
  std::string error;
  if (!dig::ReadVoxelSet(image, voxels, xi, error))
  {
    vtkErrorMacro("VoxelTopology: " << error << ".");
    return 1;
  }
  this->UpdateProgress(0.2);
  if (this->Domain == NAIVE_ONLY)
  {
    voxels = voxels.NaiveVoxels();
  }
  const dig::VoxelTopologyResult result = dig::VoxelTopology().Compute(voxels);
  dig::AppendTopologyRow(output, result);
  // Beside it, the topology of the mesh the voxels came from, where the input carries it.
  dig::MeshTopologyResult mesh;
  if (dig::GetMeshTopologyFields(image, mesh))
  {
    dig::AppendMeshTopologyColumns(output, mesh, result);
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkVoxelTopology::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Domain: " << (this->Domain == NAIVE_ONLY ? "naive only" : "all voxels") << "\n";
}
