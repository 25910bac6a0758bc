// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNaiveVoxelize.h"

#include "digMemory.h"
#include "digMeshInput.h"
#include "digMeshTopology.h"
#include "digNaiveVoxelize.h"
#include "digNames.h"
#include "digParallel.h"
#include "digPipelineHelpers.h"
#include "digProgressHooks.h"
#include "digResolutionSearch.h"
#include "digTriangleSoup.h"
#include "digVoxelDataIO.h"
#include "digVoxelSet.h"

#include <vtkAlgorithmOutput.h>
#include <vtkCellData.h>
#include <vtkDemandDrivenPipeline.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkStreamingDemandDrivenPipeline.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

vtkStandardNewMacro(vtkNaiveVoxelize);

vtkNaiveVoxelize::vtkNaiveVoxelize() = default;
vtkNaiveVoxelize::~vtkNaiveVoxelize() = default;

const dig::ResolutionSearchResult& vtkNaiveVoxelize::SearchResolution(
  vtkPolyData* mesh, double longest)
{
  if (this->Search && this->SearchMesh == mesh && this->SearchMeshTime == mesh->GetMTime() &&
    this->SearchSettingsTime == this->GetMTime())
  {
    return *this->Search;
  }
  dig::TriangleSoup world;
  dig::SoupReport report;
  dig::BuildTriangleSoup(mesh, 1.0, world, report);
  dig::ResolutionSearch search;
  search.MaximumResolution = this->MaximumResolution;
  search.MemoryLimit = this->MemoryLimit * 1024.0 * 1024.0;
  this->Search.reset(new dig::ResolutionSearchResult);
  if (!search.Execute(world, longest, dig::MeshTopology::Compute(world), *this->Search,
        dig::FilterProgress(this, 0.0, 0.5)))
  {
    this->Search->Note = "aborted";
  }
  this->SearchNarrowestFeature = dig::ResolutionSearch::NarrowestFeature(world);
  this->SearchSufficientResolution =
    dig::ResolutionSearch::SufficientResolution(longest, this->SearchNarrowestFeature);
  this->SearchMesh = mesh;
  this->SearchMeshTime = mesh->GetMTime();
  this->SearchSettingsTime = this->GetMTime();
  return *this->Search;
}

int vtkNaiveVoxelize::FillInputPortInformation(int, vtkInformation* info)
{
  // Any data object: ComputeLattice refuses what is not a vtkPolyData with its class. With
  // vtkPolyData here, a multiblock input made the composite executive run the filter per block,
  // and ParaView crashed in its post filter (the output types did not match).
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
  return 1;
}

bool vtkNaiveVoxelize::ComputeLattice(
  vtkPolyData* mesh, double& xi, std::array<std::int64_t, 6>& cells, std::string& error)
{
  std::ostringstream message;
  message << "NaiveVoxelize: ";
  vtkDataObject* input =
    this->GetNumberOfInputConnections(0) > 0 ? this->GetInputDataObject(0, 0) : nullptr;
  if (!mesh && input && !vtkPolyData::SafeDownCast(input))
  {
    // The port takes any data object, so that a composite input reaches this message instead
    // of the composite executive running the filter block by block.
    message << "the input is a " << input->GetClassName()
            << ", not a triangle mesh (vtkPolyData): merge its blocks or extract its surface first "
               "(Merge Blocks, Extract Surface).";
    error = message.str();
    return false;
  }
  if (!mesh || mesh->GetNumberOfPoints() == 0)
  {
    message << "the input mesh is empty (no points).";
    error = message.str();
    return false;
  }
  if (mesh->GetNumberOfPolys() + mesh->GetNumberOfStrips() == 0)
  {
    message << "the input has no polygons or triangle strips to voxelize ("
            << mesh->GetNumberOfLines() << " lines, " << mesh->GetNumberOfVerts() << " vertices).";
    error = message.str();
    return false;
  }
  double bounds[6];
  if (const vtkIdType nonFinite = dig::ComputeMeshBounds(mesh, bounds))
  {
    message << nonFinite << " input points have NaN or infinite coordinates.";
    error = message.str();
    return false;
  }
  const double longest =
    std::max(bounds[1] - bounds[0], std::max(bounds[3] - bounds[2], bounds[5] - bounds[4]));
  if (this->SizingMode == RESOLUTION)
  {
    if (!(longest > 0.0))
    {
      message << "the input's bounding box has zero size; Resolution mode "
                 "cannot choose a scale factor (use ScaleFactor mode).";
      error = message.str();
      return false;
    }
    xi = double(this->Resolution) / longest;
  }
  else if (this->SizingMode == AUTOMATIC)
  {
    if (!(longest > 0.0))
    {
      message << "the input's bounding box has zero size; Automatic sizing cannot choose a "
                 "scale factor.";
      error = message.str();
      return false;
    }
    const dig::ResolutionSearchResult& search = this->SearchResolution(mesh, longest);
    if (!search.Found)
    {
      message << "SizingMode Automatic: " << search.Note << ".";
      error = message.str();
      return false;
    }
    xi = search.ScaleFactor;
  }
  else
  {
    xi = this->ScaleFactor;
    if (!(xi >= this->GetScaleFactorMinValue() && xi <= this->GetScaleFactorMaxValue()))
    {
      message << "the scale factor must be positive and finite, within ScaleFactor's range "
              << this->GetScaleFactorMinValue() << " .. " << this->GetScaleFactorMaxValue()
              << " (got " << xi << ").";
      error = message.str();
      return false;
    }
  }
  if (!(xi > 0.0) || !std::isfinite(xi))
  {
    message << "the scale factor must be positive and finite (got " << xi << ").";
    error = message.str();
    return false;
  }
  cells = dig::LatticeBoundsOfMesh(bounds, xi, this->Padding);
  for (std::int64_t c : cells)
  {
    if (c < dig::MinimumCoordinate || c > dig::MaximumCoordinate)
    {
      // As doubles: beyond 2^62 the integers are clamped (LatticeBoundsOfMesh).
      auto span = [&](int a) {
        std::ostringstream text;
        text << "[" << std::floor(xi * bounds[2 * a] + 0.5) - this->Padding << ", "
             << std::floor(xi * bounds[2 * a + 1] + 0.5) + this->Padding << "]";
        return text.str();
      };
      message
        << "at scale factor " << xi << " the mesh spans lattice coordinates " << span(0) << " x "
        << span(1) << " x " << span(2) << ", beyond the supported range [" << dig::MinimumCoordinate
        << ", " << dig::MaximumCoordinate
        << "] (huge coordinates or scale factor; the lattice is anchored at the world origin).";
      error = message.str();
      return false;
    }
  }
  if (this->OutputType == VOXEL_LIST)
  {
    // A voxel list keeps its voxel centres as float points.
    const double reach =
      std::max(std::fabs(double(cells[0])), std::fabs(double(cells[1] + 1))) / xi;
    const double reachYZ = std::max({ std::fabs(double(cells[2])), std::fabs(double(cells[3] + 1)),
                             std::fabs(double(cells[4])), std::fabs(double(cells[5] + 1)) }) /
      xi;
    if (std::max(reach, reachYZ) > double(std::numeric_limits<float>::max()))
    {
      message << "the mesh reaches world coordinates of " << std::max(reach, reachYZ)
              << ", beyond the float range of a voxel list's points; choose the image output "
                 "(OutputType).";
      error = message.str();
      return false;
    }
  }
  const double needed = dig::NumberOfCells(cells) * dig::VoxelImageBytesPerCell;
  if (this->OutputType == IMAGE && needed > this->MemoryLimit * 1024.0 * 1024.0)
  {
    message
      << "the output grid of " << (cells[1] - cells[0] + 1) << " x " << (cells[3] - cells[2] + 1)
      << " x " << (cells[5] - cells[4] + 1) << " voxels would need " << dig::FormatBytes(needed)
      << " of cell arrays, more than MemoryLimit ("
      << dig::FormatBytes(this->MemoryLimit * 1024.0 * 1024.0)
      << "). Lower the Resolution or ScaleFactor, raise MemoryLimit, or choose the voxel list "
         "output (OutputType), whose size follows the voxels, not the grid.";
    error = message.str();
    return false;
  }
  return true;
}

vtkPolyData* vtkNaiveVoxelize::WholeMesh(vtkPolyData* piece)
{
  // In a distributed run, the mesh RequestInformation gathered: the gather is collective, and
  // only the information pass runs on every rank alike (digParallel.h).
  return dig::NumberOfProcesses() > 1 ? this->GatheredMesh.Get() : piece;
}

int vtkNaiveVoxelize::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkDataSet");
  return 1;
}

int vtkNaiveVoxelize::RequestDataObject(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  dig::EnsureVoxelOutput(outputVector->GetInformationObject(0), this->OutputType == VOXEL_LIST);
  return 1;
}

int vtkNaiveVoxelize::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  // The extent depends on the whole mesh's bounds: bring this rank's piece up to date first,
  // then, in a distributed run, gather the pieces of all ranks, here and never in RequestData
  // (collective; digParallel.h), for either output type.
  const bool distributed = dig::NumberOfProcesses() > 1;
  vtkSmartPointer<vtkPolyData> mesh;
  if (this->OutputType != VOXEL_LIST || distributed)
  {
    mesh = dig::UpdateAndGatherMeshInput(this, 0);
  }
  // RequestData reads it on rank 0 only (the other ranks' outputs stay empty).
  this->GatheredMesh = distributed && dig::ProcessRank() == 0 ? mesh : nullptr;
  if (this->OutputType == VOXEL_LIST)
  {
    return 1; // no extent to announce: the lattice is computed in RequestData
  }
  double xi = 0.0;
  std::array<std::int64_t, 6> cells;
  this->LatticeError.clear();
  if (!this->ComputeLattice(mesh, xi, cells, this->LatticeError))
  {
    if (!dig::IsQuietEmptyRank()) // every rank finds the same error: rank 0 reports it
    {
      vtkErrorMacro(<< this->LatticeError);
    }
    const int empty[6] = { 0, -1, 0, -1, 0, -1 };
    outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), empty, 6);
    if (vtkImageData* output = vtkImageData::GetData(outInfo))
    {
      output->Initialize();
    }
    return 1;
  }
  const std::array<int, 6> extent = dig::PointExtentOfCells(cells);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent.data(), 6);
  const double spacing[3] = { 1.0 / xi, 1.0 / xi, 1.0 / xi };
  const double origin[3] = { -0.5 / xi, -0.5 / xi, -0.5 / xi };
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  outInfo->Set(CAN_PRODUCE_SUB_EXTENT(), 0);
  return 1;
}

int vtkNaiveVoxelize::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // The whole mesh is needed for any part of the lattice.
  dig::RequestMeshPiece(inputVector[0]->GetInformationObject(0));
  return 1;
}

vtkTypeBool vtkNaiveVoxelize::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return dig::GuardedSuperclassRequest(this, "NaiveVoxelize", request, inputVector, outputVector);
}

int vtkNaiveVoxelize::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* mesh = this->WholeMesh(vtkPolyData::GetData(inputVector[0]));
  vtkDataSet* output = vtkDataSet::GetData(outputVector);
  output->Initialize();
  this->UsedScaleFactor = 0.0;
  if (dig::IsQuietEmptyRank())
  {
    return 1; // rank 0 holds the voxels of a distributed run
  }

  double xi = 0.0;
  std::array<std::int64_t, 6> cells;
  std::string error;
  if (!this->ComputeLattice(mesh, xi, cells, error))
  {
    if (this->OutputType == VOXEL_LIST || error != this->LatticeError) // not reported yet
    {
      vtkErrorMacro(<< error);
    }
    return 1;
  }
  this->UpdateProgress(0.0);

  dig::TriangleSoup soup;
  dig::SoupReport report;
  dig::BuildTriangleSoup(mesh, xi, soup, report);
  if (!report.BadCell.empty())
  {
    vtkErrorMacro("NaiveVoxelize: the input mesh is invalid: " << report.BadCell << ".");
    return 1;
  }
  if (report.NonFinitePoints > 0)
  {
    vtkErrorMacro("NaiveVoxelize: " << report.NonFinitePoints
                                    << " input points have NaN or infinite coordinates.");
    return 1;
  }
  if (report.Lines + report.Vertices > 0)
  {
    vtkWarningMacro("NaiveVoxelize: ignored "
      << report.Lines << " lines and " << report.Vertices
      << " vertices; only polygons and strips are voxelized.");
  }

  // Refuse up front what the chain could not hold: the voxels, estimated from the triangles'
  // areas before any is made, and the work of every stage on them (and the grid's arrays).
  const double estimatedVoxels = double(dig::EstimateNaiveVoxels(soup));
  const bool image = vtkImageData::SafeDownCast(output) != nullptr;
  const double chainBytes = estimatedVoxels * dig::ChainBytesPerVoxel +
    (image ? dig::NumberOfCells(cells) * dig::ChainBytesPerImageCell : 0.0);
  if (chainBytes > this->MemoryLimit * 1024.0 * 1024.0)
  {
    vtkErrorMacro("NaiveVoxelize: the "
      << (image ? "voxel image" : "voxel list") << " of about " << estimatedVoxels
      << " voxels (estimated from the triangles' areas at scale factor " << xi
      << ") would need about " << dig::FormatBytes(chainBytes)
      << " in NaiveVoxelize and the stages after it (GracefulRepair, GeodesicBFS, DIGExtract), "
         "more "
         "than MemoryLimit ("
      << dig::FormatBytes(this->MemoryLimit * 1024.0 * 1024.0)
      << "). Lower the Resolution or ScaleFactor, or raise MemoryLimit.");
    return 1;
  }

  const dig::ProgressHooks hooks = dig::FilterProgress(this, 0.0, 0.9);
  dig::VoxelSet voxels;
  std::size_t degenerate = 0;
  if (!dig::NaiveVoxelizer().Execute(
        soup, voxels, hooks, &degenerate, std::size_t(estimatedVoxels)))
  {
    vtkWarningMacro("NaiveVoxelize: aborted.");
    return 1;
  }
  if (voxels.Empty())
  {
    // Every triangle has zero area at this scale (e.g. one far-away point shrinks the rest).
    vtkErrorMacro("NaiveVoxelize: no voxel: all " << soup.Size()
                                                  << " triangles have zero area at "
                                                     "scale factor "
                                                  << xi << ".");
    return 1;
  }

  if (auto* image = vtkImageData::SafeDownCast(output))
  {
    dig::SetUpLatticeImage(image, cells, xi);
  }
  else if (double(voxels.Size()) >= dig::MaximumVoxelListSize)
  {
    vtkErrorMacro("NaiveVoxelize: " << voxels.Size() << " voxels; a voxel list holds fewer than "
                                    << dig::MaximumVoxelListSize << ".");
    return 1;
  }
  else if (double(voxels.Size()) * dig::VoxelListBytesPerVoxel >
    this->MemoryLimit * 1024.0 * 1024.0)
  {
    vtkErrorMacro("NaiveVoxelize: the voxel list of "
      << voxels.Size() << " voxels would need "
      << dig::FormatBytes(double(voxels.Size()) * dig::VoxelListBytesPerVoxel)
      << ", more than MemoryLimit (" << dig::FormatBytes(this->MemoryLimit * 1024.0 * 1024.0)
      << ").");
    return 1;
  }
  dig::WriteVoxelArrays(voxels, output, xi);
  dig::SetFieldCount(output, dig::names::NumberOfVoxels, vtkIdType(voxels.Size()));
  dig::SetFieldCount(output, "NumberOfTriangles", vtkIdType(soup.Size()));
  dig::SetFieldCount(output, "NumberOfDegenerateTriangles", vtkIdType(degenerate));
  dig::SetFieldCount(output, dig::names::MeshFingerprint, vtkIdType(dig::Fingerprint(soup)));
  dig::SetMeshTopologyFields(output, dig::MeshTopology::Compute(soup));
  this->ChosenResolution = 0;
  if (this->SizingMode == AUTOMATIC && this->Search && this->Search->Found)
  {
    this->ChosenResolution = this->Search->Resolution;
    dig::SetFieldCount(output, "ChosenResolution", this->Search->Resolution);
    vtkNew<vtkIntArray> trail;
    trail->SetName("ResolutionTrail");
    const char* components[] = { "Resolution", "TopologyPreserved", "B0", "B1", "B2",
      "EulerCharacteristic", "NumberOfVoxels" };
    trail->SetNumberOfComponents(7);
    for (int c = 0; c < 7; ++c)
    {
      trail->SetComponentName(c, components[c]);
    }
    for (const dig::ResolutionTrial& t : this->Search->Trail)
    {
      const int tuple[7] = { t.Resolution, t.Comparison.Preserved, int(t.Topology.B0),
        int(t.Topology.B1), int(t.Topology.B2), int(t.Topology.EulerCharacteristic),
        int(std::min<std::size_t>(t.Topology.NumberOfVoxels, 2147483647)) };
      trail->InsertNextTypedTuple(tuple);
    }
    output->GetFieldData()->AddArray(trail);
    dig::SetFieldValue(output, "NarrowestFeature", this->SearchNarrowestFeature);
    dig::SetFieldCount(output, "SufficientResolution", this->SearchSufficientResolution);
  }
  this->UsedScaleFactor = xi;
  if (degenerate > 0)
  {
    vtkWarningMacro(
      "NaiveVoxelize: skipped " << degenerate << " zero-area triangles of " << soup.Size() << ".");
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkNaiveVoxelize::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OutputType: " << dig::VoxelOutputTypeName(this->OutputType) << "\n";
  os << indent << "SizingMode: "
     << (this->SizingMode == RESOLUTION
            ? "Resolution"
            : (this->SizingMode == SCALE_FACTOR ? "ScaleFactor" : "Automatic"))
     << "\n";
  os << indent << "MaximumResolution: " << this->MaximumResolution << "\n";
  os << indent << "ChosenResolution: " << this->ChosenResolution << "\n";
  os << indent << "Resolution: " << this->Resolution << "\n";
  os << indent << "ScaleFactor: " << this->ScaleFactor << "\n";
  os << indent << "Padding: " << this->Padding << "\n";
  os << indent << "MemoryLimit (MiB): " << this->MemoryLimit << "\n";
  os << indent << "UsedScaleFactor: " << this->UsedScaleFactor << "\n";
}
