// SPDX-License-Identifier: BSD-3-Clause
#include "vtkGeodesicBFS.h"

#include "digGeodesicBFS.h"
#include "digNames.h"
#include "digParallel.h"
#include "digPipelineHelpers.h"
#include "digProgressHooks.h"
#include "digVoxelDataIO.h"
#include "digVoxelSet.h"
#include "digVoxelTopology.h"

#include <vtkAlgorithmOutput.h>
#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointSet.h>

#include <cmath>
#include <sstream>
#include <string>
#include <utility>

vtkStandardNewMacro(vtkGeodesicBFS);

vtkGeodesicBFS::vtkGeodesicBFS()
{
  this->SetNumberOfInputPorts(2);
}

void vtkGeodesicBFS::SetSeedsConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkGeodesicBFS::SetSeedsData(vtkDataObject* seeds)
{
  this->SetInputData(1, seeds);
}

int vtkGeodesicBFS::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  }
  else
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkGeodesicBFS::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  dig::RequestWholeInput(inputVector[0]->GetInformationObject(0));
  if (inputVector[1]->GetNumberOfInformationObjects() > 0)
  {
    dig::RequestWholeInput(inputVector[1]->GetInformationObject(0));
  }
  return 1;
}

vtkTypeBool vtkGeodesicBFS::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return dig::GuardedSuperclassRequest(this, "GeodesicBFS", request, inputVector, outputVector);
}

namespace
{
/// Adds a seed to every component of the domain that holds none: its first voxel in cell order.
void SeedUnseededComponents(
  const dig::VoxelSet& domain, const dig::VoxelIndex& index, std::vector<std::int64_t>& seeds)
{
  std::vector<std::int32_t> componentOf;
  const long long components =
    dig::VoxelTopology::CountComponents(domain.Keys, index, &componentOf);
  std::vector<std::uint8_t> seeded(std::size_t(components), 0);
  for (std::int64_t seed : seeds)
  {
    seeded[std::size_t(componentOf[std::size_t(seed)])] = 1;
  }
  for (std::size_t v = 0; v < domain.Size(); ++v)
  {
    if (!seeded[std::size_t(componentOf[v])])
    {
      seeded[std::size_t(componentOf[v])] = 1;
      seeds.push_back(std::int64_t(v));
    }
  }
}

/// The input's voxels of the domain (all, or only the naive ones) and the tuple each was read
/// from; false, with the reason, when there are none.
bool ReadDomain(vtkDataSet* image, bool naiveOnly, dig::VoxelSet& domain, dig::VoxelTuples& tuples,
  double& xi, std::string& error)
{
  if (!dig::ReadVoxelSet(image, domain, xi, error, &tuples))
  {
    return false;
  }
  const bool wasEmpty = domain.Empty();
  if (naiveOnly)
  {
    dig::VoxelTuples naiveTuples;
    for (std::size_t i = 0; i < domain.Size(); ++i)
    {
      if (domain.Labels[i] == dig::NaiveLabel)
      {
        naiveTuples.push_back(tuples[i]);
      }
    }
    domain = domain.NaiveVoxels();
    tuples.swap(naiveTuples);
  }
  if (domain.Empty())
  {
    // Say which: an empty voxel set (ObjectSurface's when its selection holds no voxel, with
    // its table's GenusNote saying so), or a domain that leaves every voxel out.
    const double objectVoxels = dig::GetFieldValue(image, dig::names::NumberOfObjectVoxels, -1.0);
    error = naiveOnly && !wasEmpty ? "the input has no voxels in the domain (Domain NaiveOnly: "
                                     "no voxel is labelled naive)"
      : objectVoxels == 0.0
      ? "the input has no voxels in the domain: ObjectSurface selected no voxel of its volume "
        "(see its Threshold or LabelValue and the array's range)"
      : "the input has no voxels in the domain (an empty voxel set)";
    return false;
  }
  return true;
}

/// The input with the distances (active scalars) and the search's field values.
void WriteDistances(vtkDataSet* image, const dig::VoxelSet& domain, const dig::VoxelTuples& tuples,
  const std::vector<std::int64_t>& seeds, std::size_t givenSeeds, int connectivity,
  const dig::GeodesicBFSResult& result, vtkDataSet* output)
{
  output->ShallowCopy(image);
  vtkNew<vtkIntArray> distances;
  distances->SetName(dig::names::GeodesicDistance);
  dig::ScatterVoxelValues(tuples, result.Distances, -1, output, distances);
  dig::VoxelAttributes(output)->AddArray(distances);
  dig::VoxelAttributes(output)->SetActiveScalars(dig::names::GeodesicDistance);

  vtkNew<vtkIntArray> seedVoxels;
  seedVoxels->SetName(dig::names::SeedVoxels);
  seedVoxels->SetNumberOfComponents(3);
  for (std::int64_t seed : seeds)
  {
    const auto c = dig::UnpackVoxel(domain.Keys[std::size_t(seed)]);
    seedVoxels->InsertNextTypedTuple(c.data());
  }
  vtkNew<vtkFieldData> fieldData;
  fieldData->ShallowCopy(image->GetFieldData());
  output->SetFieldData(fieldData);
  output->GetFieldData()->AddArray(seedVoxels);
  dig::SetFieldCount(output, dig::names::NumberOfGivenSeeds, vtkIdType(givenSeeds));
  dig::SetFieldCount(output, dig::names::GeodesicConnectivity, connectivity);
  dig::SetFieldCount(output, dig::names::LargestGeodesicDistance, result.LargestDistanceReached);
  dig::SetFieldCount(output, dig::names::NumberOfReachedVoxels, vtkIdType(result.Reached));
  dig::SetFieldCount(
    output, dig::names::NumberOfUnreachedVoxels, vtkIdType(domain.Size() - result.Reached));
}
} // namespace

int vtkGeodesicBFS::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* image = vtkDataSet::GetData(inputVector[0]);
  vtkPointSet* seedPoints = inputVector[1]->GetNumberOfInformationObjects() > 0
    ? vtkPointSet::GetData(inputVector[1])
    : nullptr;
  vtkDataSet* output = vtkDataSet::GetData(outputVector);
  output->Initialize();
  if (dig::IsQuietEmptyRank())
  {
    return 1; // rank 0 holds the voxels of a distributed run (digParallel.h)
  }
  if (this->Connectivity != 6 && this->Connectivity != 18 && this->Connectivity != 26)
  {
    vtkErrorMacro(
      "GeodesicBFS: Connectivity must be 6, 18 or 26 (got " << this->Connectivity << ").");
    return 1;
  }
  dig::VoxelSet domain;
  dig::VoxelTuples tuples;
  double xi = 0.0;
  std::string error;
  if (!ReadDomain(image, this->Domain == vtkVoxelTopology::NAIVE_ONLY, domain, tuples, xi, error))
  {
    vtkErrorMacro("GeodesicBFS: " << error << ".");
    return 1;
  }
  dig::VoxelIndex index;
  index.Build(domain.Keys);
  this->UpdateProgress(0.1);

  std::vector<std::int64_t> seeds;
  if (!this->FindGivenSeeds(seedPoints, index, domain.Keys, xi, seeds))
  {
    return 1;
  }
  const std::size_t givenSeeds = seeds.size();

  dig::GeodesicBFS bfs;
  bfs.Connectivity = this->Connectivity;
  bfs.MaximumDistance = this->MaximumDistance;
  const dig::ProgressHooks hooks = dig::FilterProgress(this, 0.1, 0.9);
  dig::GeodesicBFSResult result;
  bool finished = bfs.Execute(index, domain.Size(), seeds, result, hooks);
  if (finished && this->SeedEveryComponent && result.Reached < domain.Size())
  {
    // One more search from all seeds gives every component its distances.
    SeedUnseededComponents(domain, index, seeds);
    finished = bfs.Execute(index, domain.Size(), seeds, result, hooks);
  }
  if (!finished)
  {
    vtkWarningMacro("GeodesicBFS: aborted.");
    return 1;
  }
  WriteDistances(image, domain, tuples, seeds, givenSeeds, this->Connectivity, result, output);
  this->UpdateProgress(1.0);
  return 1;
}

bool vtkGeodesicBFS::FindGivenSeeds(vtkPointSet* seedPoints, const dig::VoxelIndex& index,
  const std::vector<std::uint64_t>& keys, double xi, std::vector<std::int64_t>& seeds)
{
  auto seedFromWorld = [&](const double world[3]) -> bool {
    if (!std::isfinite(world[0]) || !std::isfinite(world[1]) || !std::isfinite(world[2]))
    {
      vtkErrorMacro("GeodesicBFS: the seed (" << world[0] << ", " << world[1] << ", " << world[2]
                                              << ") has a NaN or infinite coordinate.");
      return false;
    }
    const dig::Point3 scaled{ { world[0] * xi, world[1] * xi, world[2] * xi } };
    const std::int64_t at =
      dig::GeodesicBFS::NearestVoxel(index, keys, scaled, this->SeedTolerance);
    if (at < 0)
    {
      vtkErrorMacro("GeodesicBFS: the seed ("
        << world[0] << ", " << world[1] << ", " << world[2] << ") is farther than SeedTolerance ("
        << this->SeedTolerance << " voxels) from every domain voxel: place it on the surface.");
      return false;
    }
    seeds.push_back(at);
    return true;
  };
  if (seedPoints && seedPoints->GetNumberOfPoints() > 0)
  {
    for (vtkIdType i = 0; i < seedPoints->GetNumberOfPoints(); ++i)
    {
      double p[3];
      seedPoints->GetPoint(i, p);
      if (!seedFromWorld(p))
      {
        return false;
      }
    }
    return true;
  }
  if (this->SeedMode == POINT)
  {
    return seedFromWorld(this->SeedPoint);
  }
  if (this->SeedMode == VOXEL)
  {
    const std::int64_t at = index.Find(this->SeedVoxel[0], this->SeedVoxel[1], this->SeedVoxel[2]);
    if (at < 0)
    {
      vtkErrorMacro("GeodesicBFS: SeedVoxel (" << this->SeedVoxel[0] << ", " << this->SeedVoxel[1]
                                               << ", " << this->SeedVoxel[2]
                                               << ") is not a domain voxel.");
      return false;
    }
    seeds.push_back(at);
    return true;
  }
  seeds.push_back(0);
  return true;
}

void vtkGeodesicBFS::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const char* modes[] = { "Automatic", "Point", "Voxel" };
  os << indent << "SeedMode: " << modes[this->SeedMode] << "\n";
  os << indent << "SeedPoint: (" << this->SeedPoint[0] << ", " << this->SeedPoint[1] << ", "
     << this->SeedPoint[2] << ")\n";
  os << indent << "SeedVoxel: (" << this->SeedVoxel[0] << ", " << this->SeedVoxel[1] << ", "
     << this->SeedVoxel[2] << ")\n";
  os << indent << "SeedTolerance: " << this->SeedTolerance << "\n";
  os << indent
     << "Domain: " << (this->Domain == vtkVoxelTopology::NAIVE_ONLY ? "naive only" : "all voxels")
     << "\n";
  os << indent << "Connectivity: " << this->Connectivity << "\n";
  os << indent << "MaximumDistance: " << this->MaximumDistance << "\n";
  os << indent << "SeedEveryComponent: " << this->SeedEveryComponent << "\n";
}
