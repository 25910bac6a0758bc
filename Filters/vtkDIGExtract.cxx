// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDIGExtract.h"

#include "digDIGExtract.h"
#include "digGeodesicBFS.h"
#include "digNames.h"
#include "digParallel.h"
#include "digPipelineHelpers.h"
#include "digProgressHooks.h"
#include "digVoxelDataIO.h"
#include "digVoxelSet.h"
#include "digVoxelTopology.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDemandDrivenPipeline.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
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
#include <vtkSMPTools.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <map>
#include <sstream>

vtkStandardNewMacro(vtkDIGExtract);

namespace
{
namespace names = dig::names;

/// Output ports.
enum Port
{
  DIGsPort = 0,
  LevelGraphPort = 1,
  TopologyPort = 2,
  HandleLoopsPort = 3,
  ArticulationPort = 4,
  NumberOfPorts = 5
};

template <typename ArrayType>
vtkSmartPointer<ArrayType> NamedArray(const char* name)
{
  auto array = vtkSmartPointer<ArrayType>::New();
  array->SetName(name);
  return array;
}

/// Adds the arrays to point, cell or row data, in this order.
void AddArrays(vtkFieldData* data, std::initializer_list<vtkAbstractArray*> arrays)
{
  for (vtkAbstractArray* array : arrays)
  {
    data->AddArray(array);
  }
}

/// The points of an output, in world coordinates: double precision.
vtkSmartPointer<vtkPoints> NewWorldPoints()
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  return points;
}

/// Gives `output` what a Fill method built: its points, its vertex and line cells (either may be
/// null), its point arrays, the one ParaView colours by on Show (the active scalars), and its cell
/// arrays.
void SetPolyData(vtkPolyData* output, vtkPoints* points, vtkCellArray* verts, vtkCellArray* lines,
  std::initializer_list<vtkAbstractArray*> pointArrays, const char* activeScalars,
  std::initializer_list<vtkAbstractArray*> cellArrays)
{
  output->SetPoints(points);
  if (verts)
  {
    output->SetVerts(verts);
  }
  if (lines)
  {
    output->SetLines(lines);
  }
  AddArrays(output->GetPointData(), pointArrays);
  output->GetPointData()->SetActiveScalars(activeScalars);
  AddArrays(output->GetCellData(), cellArrays);
}

std::string Join(const std::vector<long long>& values)
{
  std::ostringstream text;
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    text << (i ? "," : "") << values[i];
  }
  return text.str();
}

/// A world point at a lattice position (voxel centre, or a centroid).
void InsertLatticePoint(vtkPoints* points, const double c[3], double xi)
{
  points->InsertNextPoint(c[0] / xi, c[1] / xi, c[2] / xi);
}

void InsertVoxelCentre(vtkPoints* points, dig::VoxelKey key, double xi)
{
  const auto c = dig::UnpackVoxel(key);
  const double lattice[3] = { double(c[0]), double(c[1]), double(c[2]) };
  InsertLatticePoint(points, lattice, xi);
}
/// The voxels of `voxels` that have a distance (>= 0), with their distances, in list order.
void KeepReached(const dig::VoxelSet& voxels, const std::vector<std::int32_t>& distances,
  dig::VoxelSet& reached, std::vector<std::int32_t>& reachedDistances)
{
  for (std::size_t v = 0; v < voxels.Size(); ++v)
  {
    if (distances[v] >= 0)
    {
      reached.PushBack(voxels.Keys[v], voxels.Labels[v], voxels.TriangleIds[v], voxels.Axes[v]);
      reachedDistances.push_back(distances[v]);
    }
  }
}
} // namespace

/// The voxels DIGExtract works on.
struct vtkDIGExtract::Input
{
  dig::VoxelSet All;
  std::vector<std::int32_t> AllDistances;
  double ScaleFactor = 0.0;
  bool EveryVoxelReached = false;
  /// The reached voxels and their distances: the whole set when every voxel has a distance
  /// (no copy), otherwise the part kept in ReachedPart / PartDistances.
  const dig::VoxelSet& Reached() const
  {
    return this->EveryVoxelReached ? this->All : this->ReachedPart;
  }
  const std::vector<std::int32_t>& Distances() const
  {
    return this->EveryVoxelReached ? this->AllDistances : this->PartDistances;
  }
  dig::VoxelSet ReachedPart;
  std::vector<std::int32_t> PartDistances;
  /// The index of the reached voxels, built once for every pass that needs one (box-sized:
  /// 470 MiB for a torus at Resolution 2048).
  dig::VoxelIndex ReachedIndex;
};

vtkDIGExtract::vtkDIGExtract()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(NumberOfPorts);
}

void vtkDIGExtract::AddExplicitDistance(int distance)
{
  this->ExplicitDistances.push_back(distance);
  this->Modified();
}

void vtkDIGExtract::RemoveAllExplicitDistances()
{
  if (!this->ExplicitDistances.empty())
  {
    this->ExplicitDistances.clear();
    this->Modified();
  }
}

vtkPolyData* vtkDIGExtract::GetDIGs()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(DIGsPort));
}

vtkPolyData* vtkDIGExtract::GetLevelGraph()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(LevelGraphPort));
}

vtkTable* vtkDIGExtract::GetTopology()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(TopologyPort));
}

vtkPolyData* vtkDIGExtract::GetHandleLoops()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(HandleLoopsPort));
}

vtkPolyData* vtkDIGExtract::GetArticulationPoints()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(ArticulationPort));
}

int vtkDIGExtract::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  return 1;
}

int vtkDIGExtract::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == TopologyPort ? "vtkTable" : "vtkPolyData");
  return 1;
}

vtkTypeBool vtkDIGExtract::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
  {
    // Unknown until this execution says otherwise, also when the guard skips it (a stage
    // upstream failed): the panel must never show the previous execution's numbers.
    this->Genus = this->PaperHandles = this->NumberOfLevels = this->NumberOfDIGs = -1;
  }
  return dig::GuardedProcessRequest(this, "DIGExtract", request, inputVector, outputVector, [&]() {
    return dig::DispatchRequest(
      this, request, inputVector, outputVector, { nullptr, nullptr, &vtkDIGExtract::RequestData });
  });
}

bool vtkDIGExtract::ReadInput(vtkDataSet* data, Input& input)
{
  std::string error;
  dig::VoxelTuples tuples;
  if (!dig::ReadVoxelSet(data, input.All, input.ScaleFactor, error, &tuples))
  {
    vtkErrorMacro("DIGExtract: " << error << ".");
    return false;
  }
  if (!dig::GatherVoxelValues(data, names::GeodesicDistance, tuples, input.AllDistances))
  {
    vtkErrorMacro("DIGExtract: the input has no int32 array 'GeodesicDistance' with one value "
                  "per voxel: apply GeodesicBFS first.");
    return false;
  }
  // The DIGs live on the reached voxels: usually all of them.
  input.EveryVoxelReached = std::all_of(input.AllDistances.begin(), input.AllDistances.end(),
    [](std::int32_t distance) { return distance >= 0; });
  if (!input.EveryVoxelReached)
  {
    KeepReached(input.All, input.AllDistances, input.ReachedPart, input.PartDistances);
  }
  if (input.Reached().Empty())
  {
    vtkErrorMacro(
      "DIGExtract: no voxel has a geodesic distance (GeodesicDistance is -1 everywhere).");
    return false;
  }
  // A path length is below the number of voxels: a larger value is not GeodesicBFS's (the
  // levels, one per Tau up to the largest distance, would fill the memory).
  const std::int32_t largest =
    *std::max_element(input.Distances().begin(), input.Distances().end());
  if (std::size_t(largest) >= input.Reached().Size())
  {
    vtkErrorMacro("DIGExtract: GeodesicDistance reaches "
      << largest << ", but a path through the " << input.Reached().Size()
      << " voxels with a distance is shorter: these are not GeodesicBFS's distances.");
    return false;
  }
  input.ReachedIndex.Build(input.Reached().Keys);
  return true;
}

void vtkDIGExtract::FillDIGs(
  const Input& input, const dig::DIGExtractResult& result, vtkPolyData* output)
{
  // Sized first and filled per DIG in parallel: a DIG's points, vertex cells and lines start at
  // the counts of the DIGs before it. Points: the DIGs' voxels; cells: one vertex per point,
  // then the walks of two or more voxels (one line each, repeating the first voxel when closed).
  const std::size_t digs = result.DIGs.size();
  std::vector<vtkIdType> firstPoint(digs + 1, 0), firstLine(digs + 1, 0), firstLineId(digs + 1, 0);
  for (std::size_t d = 0; d < digs; ++d)
  {
    const dig::DIGCurve& dig = result.DIGs[d];
    vtkIdType lineCount = 0, lineIds = 0;
    for (std::size_t w = 0; w < dig.Walks.size(); ++w)
    {
      if (dig.Walks[w].size() >= 2)
      {
        ++lineCount;
        lineIds += vtkIdType(dig.Walks[w].size()) + (dig.WalksClosed[w] != 0 ? 1 : 0);
      }
    }
    firstPoint[d + 1] = firstPoint[d] + vtkIdType(dig.Voxels.size());
    firstLine[d + 1] = firstLine[d] + lineCount;
    firstLineId[d + 1] = firstLineId[d] + lineIds;
  }
  const vtkIdType numberOfPoints = firstPoint[digs], numberOfLines = firstLine[digs];
  const vtkIdType numberOfCells = numberOfPoints + numberOfLines;
  auto sized = [](auto array, vtkIdType values) {
    array->SetNumberOfValues(values);
    return array;
  };
  auto coordinates = vtkSmartPointer<vtkDoubleArray>::New();
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(numberOfPoints);
  auto level = sized(NamedArray<vtkIntArray>(names::Level), numberOfPoints);
  auto distance = sized(NamedArray<vtkIntArray>(names::Distance), numberOfPoints);
  auto component = sized(NamedArray<vtkIntArray>(names::ComponentId), numberOfPoints);
  auto label = sized(NamedArray<vtkUnsignedCharArray>(names::VoxelLabel), numberOfPoints);
  auto simple = sized(NamedArray<vtkUnsignedCharArray>(names::IsSimplePixel), numberOfPoints);
  auto replacement =
    sized(NamedArray<vtkUnsignedCharArray>(names::IsSteinerReplacement), numberOfPoints);
  auto cellLevel = sized(NamedArray<vtkIntArray>(names::Level), numberOfCells);
  auto cellComponent = sized(NamedArray<vtkIntArray>(names::ComponentId), numberOfCells);
  auto cellClosed = sized(NamedArray<vtkUnsignedCharArray>(names::IsClosed), numberOfCells);
  auto cellMinimal = sized(NamedArray<vtkUnsignedCharArray>(names::IsZeroMinimal), numberOfCells);
  auto cellSize = sized(NamedArray<vtkIdTypeArray>(names::NumberOfVoxels), numberOfCells);
  auto cellReplacements =
    sized(NamedArray<vtkIdTypeArray>(names::SteinerReplacements), numberOfCells);
  auto cellSimple = sized(NamedArray<vtkIdTypeArray>(names::SimplePixels), numberOfCells);
  auto cellPair = sized(NamedArray<vtkIntArray>(names::HandlePair), numberOfCells);
  auto vertOffsets = sized(vtkSmartPointer<vtkIdTypeArray>::New(), numberOfPoints + 1);
  auto vertIds = sized(vtkSmartPointer<vtkIdTypeArray>::New(), numberOfPoints);
  auto lineOffsets = sized(vtkSmartPointer<vtkIdTypeArray>::New(), numberOfLines + 1);
  auto lineIds = sized(vtkSmartPointer<vtkIdTypeArray>::New(), firstLineId[digs]);
  auto setCellValues = [&](const dig::DIGCurve& dig, int id, vtkIdType cell) {
    cellLevel->SetValue(cell, dig.Level);
    cellComponent->SetValue(cell, id);
    cellClosed->SetValue(cell, dig.Closed ? 1 : 0);
    cellMinimal->SetValue(cell, dig.ZeroMinimal ? 1 : 0);
    cellSize->SetValue(cell, vtkIdType(dig.Voxels.size()));
    cellReplacements->SetValue(cell, vtkIdType(dig.SteinerReplacements));
    cellSimple->SetValue(cell, vtkIdType(dig.SimplePixels));
    cellPair->SetValue(cell, dig.HandlePair);
  };
  const double xi = input.ScaleFactor;
  const dig::VoxelSet& reached = input.Reached();
  vtkSMPTools::For(0, vtkIdType(digs), [&](vtkIdType begin, vtkIdType end) {
    for (std::size_t d = std::size_t(begin); d < std::size_t(end); ++d)
    {
      const dig::DIGCurve& dig = result.DIGs[d];
      vtkIdType p = firstPoint[d];
      for (std::int64_t v : dig.Voxels)
      {
        const auto c = dig::UnpackVoxel(reached.Keys[std::size_t(v)]);
        const double centre[3] = { c[0] / xi, c[1] / xi, c[2] / xi };
        coordinates->SetTypedTuple(p, centre);
        level->SetValue(p, dig.Level);
        distance->SetValue(p, dig.Distance);
        component->SetValue(p, int(d));
        label->SetValue(p, reached.Labels[std::size_t(v)]);
        simple->SetValue(p, std::binary_search(dig.Simple.begin(), dig.Simple.end(), v) ? 1 : 0);
        replacement->SetValue(p,
          std::find(dig.Replacements.begin(), dig.Replacements.end(), v) != dig.Replacements.end()
            ? 1
            : 0);
        vertOffsets->SetValue(p, p);
        vertIds->SetValue(p, p);
        setCellValues(dig, int(d), p);
        ++p;
      }
      // dig.Voxels is sorted: a walk's voxel is found there by binary search.
      auto pointOf = [&](std::int64_t v) {
        return firstPoint[d] +
          vtkIdType(std::lower_bound(dig.Voxels.begin(), dig.Voxels.end(), v) - dig.Voxels.begin());
      };
      vtkIdType line = firstLine[d], id = firstLineId[d];
      for (std::size_t w = 0; w < dig.Walks.size(); ++w)
      {
        const auto& walk = dig.Walks[w];
        if (walk.size() < 2)
        {
          continue;
        }
        lineOffsets->SetValue(line, id);
        for (std::int64_t v : walk)
        {
          lineIds->SetValue(id++, pointOf(v));
        }
        if (dig.WalksClosed[w] != 0)
        {
          lineIds->SetValue(id++, pointOf(walk.front()));
        }
        setCellValues(dig, int(d), numberOfPoints + line);
        ++line;
      }
    }
  });
  vertOffsets->SetValue(numberOfPoints, numberOfPoints);
  lineOffsets->SetValue(numberOfLines, firstLineId[digs]);
  vtkNew<vtkPoints> points;
  points->SetData(coordinates);
  vtkNew<vtkCellArray> verts, lines;
  verts->SetData(vertOffsets, vertIds);
  lines->SetData(lineOffsets, lineIds);
  SetPolyData(output, points, verts, lines,
    { level, distance, component, label, simple, replacement }, names::Level,
    { cellLevel, cellComponent, cellClosed, cellMinimal, cellSize, cellReplacements, cellSimple,
      cellPair });
}

void vtkDIGExtract::FillLevelGraph(
  const Input& input, const dig::DIGExtractResult& result, vtkPolyData* output)
{
  const dig::LevelGraph& graph = result.Graph;
  auto points = NewWorldPoints();
  vtkNew<vtkCellArray> lines;
  auto level = NamedArray<vtkIntArray>(names::Level);
  auto distance = NamedArray<vtkIntArray>(names::Distance);
  auto size = NamedArray<vtkIdTypeArray>(names::Size);
  auto kind = NamedArray<vtkUnsignedCharArray>(names::NodeKind);
  auto euler = NamedArray<vtkIntArray>(names::EulerCharacteristic);
  auto genus = NamedArray<vtkDoubleArray>(names::NodeGenus);
  auto component = NamedArray<vtkIntArray>(names::GraphComponent);
  auto pruned = NamedArray<vtkUnsignedCharArray>(names::Pruned);
  auto splits = NamedArray<vtkIntArray>(names::Splits);
  auto merges = NamedArray<vtkIntArray>(names::Merges);
  for (std::size_t i = 0; i < graph.Nodes.size(); ++i)
  {
    const dig::LevelGraphNode& node = graph.Nodes[i];
    InsertLatticePoint(points, node.Centroid.data(), input.ScaleFactor);
    level->InsertNextValue(result.NodeLevel[i]);
    distance->InsertNextValue(node.Distance);
    size->InsertNextValue(vtkIdType(node.Size));
    kind->InsertNextValue(result.DIGOfNode[i] >= 0 ? 0 : 1);
    euler->InsertNextValue(int(node.EulerCharacteristic));
    genus->InsertNextValue(node.Genus);
    component->InsertNextValue(node.Component);
    pruned->InsertNextValue(result.Events.Pruned[i]);
    splits->InsertNextValue(std::max(0, result.Events.UpBranches[i] - 1));
    merges->InsertNextValue(std::max(0, result.Events.DownBranches[i] - 1));
  }
  auto contactEuler = NamedArray<vtkIntArray>(names::ContactEulerCharacteristic);
  auto contactPoints = NamedArray<vtkIdTypeArray>(names::ContactPoints);
  for (const auto& edge : graph.Edges)
  {
    const vtkIdType ids[2] = { edge.Lower, edge.Upper };
    lines->InsertNextCell(2, ids);
    contactEuler->InsertNextValue(int(edge.EulerCharacteristic));
    contactPoints->InsertNextValue(vtkIdType(edge.Vertices));
  }
  SetPolyData(output, points, nullptr, lines,
    { level, distance, size, kind, euler, genus, component, pruned, splits, merges }, names::Level,
    { contactEuler, contactPoints });
}

void vtkDIGExtract::FillHandleLoops(
  const Input& input, const dig::DIGExtractResult& result, vtkPolyData* output)
{
  auto points = NewWorldPoints();
  vtkNew<vtkCellArray> lines;
  auto pointHandle = NamedArray<vtkIntArray>(names::HandleId);
  auto handle = NamedArray<vtkIntArray>(names::HandleId);
  auto length = NamedArray<vtkIdTypeArray>(names::Length);
  auto source = NamedArray<vtkIntArray>(names::Source);
  for (std::size_t h = 0; h < result.HandleLoops.size(); ++h)
  {
    const auto& loop = result.HandleLoops[h].Voxels;
    const vtkIdType first = points->GetNumberOfPoints();
    for (std::int64_t v : loop)
    {
      InsertVoxelCentre(points, input.Reached().Keys[std::size_t(v)], input.ScaleFactor);
      pointHandle->InsertNextValue(int(h));
    }
    lines->InsertNextCell(vtkIdType(loop.size() + 1));
    for (std::size_t i = 0; i < loop.size(); ++i)
    {
      lines->InsertCellPoint(first + vtkIdType(i));
    }
    lines->InsertCellPoint(first); // closed
    handle->InsertNextValue(int(h));
    length->InsertNextValue(vtkIdType(loop.size()));
    source->InsertNextValue(result.HandleLoops[h].Source);
  }
  SetPolyData(
    output, points, nullptr, lines, { pointHandle }, names::HandleId, { handle, length, source });
}

void vtkDIGExtract::FillArticulationPoints(
  const Input& input, const dig::DIGExtractResult& result, vtkPolyData* output)
{
  auto points = NewWorldPoints();
  vtkNew<vtkCellArray> verts;
  auto distance = NamedArray<vtkIntArray>(names::Distance);
  auto level = NamedArray<vtkIntArray>(names::Level);
  auto splits = NamedArray<vtkIntArray>(names::Splits);
  auto merges = NamedArray<vtkIntArray>(names::Merges);
  auto node = NamedArray<vtkIntArray>(names::NodeId);
  for (const auto& event : result.Articulation)
  {
    InsertLatticePoint(
      points, result.Graph.Nodes[std::size_t(event.Node)].Centroid.data(), input.ScaleFactor);
    const vtkIdType p = points->GetNumberOfPoints() - 1;
    verts->InsertNextCell(1, &p);
    distance->InsertNextValue(event.Distance);
    level->InsertNextValue(result.NodeLevel[std::size_t(event.Node)]);
    splits->InsertNextValue(event.Splits);
    merges->InsertNextValue(event.Merges);
    node->InsertNextValue(event.Node);
  }
  SetPolyData(
    output, points, verts, nullptr, { distance, level, splits, merges, node }, names::Level, {});
}

dig::DIGExtractor vtkDIGExtract::MakeExtractor() const
{
  dig::DIGExtractor extractor;
  extractor.Tau = this->Tau;
  extractor.FirstLevel = this->FirstLevel;
  extractor.LastLevel = this->LastLevel;
  extractor.ExplicitDistances = this->ExplicitDistances;
  extractor.EventPersistence = this->EventPersistence;
  extractor.ComputeHandleLoops = this->ComputeHandleLoops != 0;
  return extractor;
}

namespace
{
/// The components of the whole voxel set every voxel of which was reached.
long long CountAnalysedComponents(
  const dig::VoxelSet& all, const std::vector<std::int32_t>& distances)
{
  dig::VoxelIndex index;
  index.Build(all.Keys);
  std::vector<std::int32_t> componentOf;
  const long long components = dig::VoxelTopology::CountComponents(all.Keys, index, &componentOf);
  std::vector<std::uint8_t> partial(std::size_t(components), 0);
  for (std::size_t v = 0; v < all.Size(); ++v)
  {
    partial[std::size_t(componentOf[v])] |= distances[v] < 0 ? 1 : 0;
  }
  return components - std::count(partial.begin(), partial.end(), std::uint8_t(1));
}
} // namespace

dig::TopologyEvidence vtkDIGExtract::GatherEvidence(
  vtkDataSet* data, const Input& input, const dig::DIGExtractResult& result) const
{
  dig::TopologyEvidence evidence;
  evidence.DIGs = &result;
  evidence.LargestDistance = *std::max_element(input.Distances().begin(), input.Distances().end());
  evidence.Tau = this->Tau;
  // Usually GracefulRepair's repaired set, whose topology it computed and remembered.
  if (!dig::VoxelTopology::Recall(input.Reached().Keys, evidence.Reached))
  {
    evidence.Reached = dig::VoxelTopology().Compute(input.Reached().Keys, input.ReachedIndex);
  }
  const bool everything = input.EveryVoxelReached;
  evidence.WholeSet = evidence.Reached;
  if (!everything && !dig::VoxelTopology::Recall(input.All.Keys, evidence.WholeSet))
  {
    evidence.WholeSet = dig::VoxelTopology().Compute(input.All);
  }
  evidence.AnalysedComponents =
    everything ? evidence.WholeSet.B0 : CountAnalysedComponents(input.All, input.AllDistances);
  evidence.HasMesh = dig::GetMeshTopologyFields(data, evidence.Mesh);
  evidence.TopologyPreserved = int(dig::GetFieldValue(data, names::TopologyPreserved, -2));
  evidence.TopologyPreservedNote = dig::GetFieldString(data, names::TopologyPreservedNote);
  return evidence;
}

std::string vtkDIGExtract::ReadGenusBySeed(vtkDataSet* data, const Input& input,
  const dig::DIGExtractResult& result, dig::TopologyVerdict& verdict) const
{
  std::vector<long long> bySeed;
  vtkDataArray* seeds = data->GetFieldData()->GetArray(names::SeedVoxels);
  const vtkIdType givenSeeds = vtkIdType(dig::GetFieldValue(
    data, names::NumberOfGivenSeeds, seeds ? double(seeds->GetNumberOfTuples()) : 0.0));
  if (!seeds || seeds->GetNumberOfComponents() != 3 || givenSeeds <= 1 || result.Genus < 0)
  {
    return std::string();
  }
  const std::vector<long long> componentGenera = result.Graph.ComponentGenera();
  const dig::VoxelIndex& index = input.ReachedIndex;
  dig::GeodesicBFS bfs;
  bfs.Connectivity = int(dig::GetFieldValue(data, names::GeodesicConnectivity, 26));
  const dig::DIGExtractor extractor = this->MakeExtractor();
  // Each reading is a search and an extraction of its own: a seed voxel given twice is read
  // once, and at most MaximumSeedsReadAlone are (22,512 seeds, a mesh's points, took minutes).
  std::map<std::int64_t, long long> readFrom;
  const vtkIdType seedCount = std::min(givenSeeds, seeds->GetNumberOfTuples());
  for (vtkIdType s = 0; s < std::min<vtkIdType>(seedCount, MaximumSeedsReadAlone); ++s)
  {
    const std::int64_t seed = index.Find(std::int32_t(seeds->GetComponent(s, 0)),
      std::int32_t(seeds->GetComponent(s, 1)), std::int32_t(seeds->GetComponent(s, 2)));
    if (const auto known = readFrom.find(seed); known != readFrom.end())
    {
      bySeed.push_back(known->second);
      continue;
    }
    dig::GeodesicBFSResult fromSeed;
    if (seed < 0 || !bfs.Execute(index, input.Reached().Size(), { seed }, fromSeed))
    {
      bySeed.push_back(-1);
      continue;
    }
    dig::VoxelSet part;
    std::vector<std::int32_t> distances;
    KeepReached(input.Reached(), fromSeed.Distances, part, distances);
    bySeed.push_back(extractor.ReadGenus(part, distances));
    readFrom[seed] = bySeed.back();
    const int node = result.Graph.NodeOfVoxel[std::size_t(seed)];
    const long long expected =
      componentGenera[std::size_t(result.Graph.Nodes[std::size_t(node)].Component)];
    if (verdict.Agrees == 1 && bySeed.back() != expected)
    {
      std::ostringstream note;
      note << "seed " << s + 1 << " alone reads genus " << bySeed.back()
           << " on its component, the DIGs of all seeds " << expected;
      verdict.Agrees = 0;
      verdict.Note = note.str();
    }
  }
  const bool more = seedCount > vtkIdType(bySeed.size());
  return Join(bySeed) +
    (more ? ",... (the first " + std::to_string(bySeed.size()) + " of " +
          std::to_string(seedCount) + " seeds)"
          : std::string());
}

void vtkDIGExtract::FillTopology(
  vtkDataSet* data, const Input& input, const dig::DIGExtractResult& result, vtkTable* table)
{
  const dig::TopologyEvidence evidence = this->GatherEvidence(data, input, result);
  dig::TopologyVerdict verdict = dig::JudgeTopology(evidence);
  // The genus read from each given seed alone (its component), beside its component's genus.
  const std::string bySeed = this->ReadGenusBySeed(data, input, result, verdict);

  auto addCount = [table](const char* name, long long value) {
    auto column = NamedArray<vtkIdTypeArray>(name);
    column->InsertNextValue(vtkIdType(value));
    table->AddColumn(column);
  };
  auto addText = [table](const char* name, const std::string& value) {
    auto column = NamedArray<vtkStringArray>(name);
    column->InsertNextValue(value);
    table->AddColumn(column);
  };
  const std::vector<long long> articulation(
    result.ArticulationDistances.begin(), result.ArticulationDistances.end());
  const std::vector<long long> pairDistances(
    result.HandlePairDistances.begin(), result.HandlePairDistances.end());
  // The level graph's genus rule holds for closed orientable shells and an exact graph only:
  // otherwise the per-node and per-component genera are unknown (-1), as the Genus column (the
  // formula can give any number there: -3 for a set with eight cavities).
  const bool shells = result.Graph.Exact && evidence.Reached.Genus >= 0;
  addCount(names::Genus, verdict.Genus);
  addCount(names::LevelGraphCycleRank, result.CycleRank);
  addCount(names::NodeGenus, shells && result.Genus >= 0 ? result.Genus - result.CycleRank : -1);
  addCount(names::PaperHandles, result.PaperHandles);
  addText(names::HandlePairDistances, Join(pairDistances));
  addCount(names::HandleLoops, (long long)result.HandleLoops.size());
  addCount(names::SplitEvents, result.SplitEvents);
  addCount(names::MergeEvents, result.MergeEvents);
  addText(names::ArticulationDistances, Join(articulation));
  addCount(names::EventPersistence, result.EventPersistence);
  addCount(names::NumberOfLevels, (long long)result.LevelDistances.size());
  addCount(names::NumberOfDIGs, (long long)result.DIGs.size());
  if (!bySeed.empty())
  {
    addText(names::GenusBySeed, bySeed);
  }
  addCount(names::Components, evidence.WholeSet.B0);
  addCount(names::AnalysedComponents, evidence.AnalysedComponents);
  std::vector<long long> componentGenera = result.Graph.ComponentGenera();
  for (long long& genus : componentGenera)
  {
    genus = shells && genus >= 0 ? genus : -1;
  }
  addText(names::GenusByComponent, Join(componentGenera));
  dig::AppendTopologyRow(table, evidence.Reached, names::VoxelGenus);
  addCount(names::WholeSetVoxels, (long long)evidence.WholeSet.NumberOfVoxels);
  addCount(names::WholeSetEulerCharacteristic, evidence.WholeSet.EulerCharacteristic);
  addCount(names::WholeSetB0, evidence.WholeSet.B0);
  addCount(names::WholeSetB1, evidence.WholeSet.B1);
  addCount(names::WholeSetB2, evidence.WholeSet.B2);
  addCount(names::WholeSetGenus, evidence.WholeSet.Genus);
  if (evidence.HasMesh)
  {
    addCount(names::MeshEulerCharacteristic, evidence.Mesh.EulerCharacteristic);
    addCount(names::MeshComponents, evidence.Mesh.Components);
    addCount(names::MeshIsClosed, evidence.Mesh.IsClosed ? 1 : 0);
    addCount(names::MeshIsManifold, evidence.Mesh.IsManifold ? 1 : 0);
    addCount(names::MeshGenus, evidence.Mesh.Genus);
    addText(names::MeshTopologyNote, evidence.Mesh.Note);
  }
  if (evidence.TopologyPreserved != -2)
  {
    addCount(names::TopologyPreserved, evidence.TopologyPreserved);
    addText(names::TopologyPreservedNote, evidence.TopologyPreservedNote);
  }
  auto agrees = NamedArray<vtkIntArray>(names::Agrees);
  agrees->InsertNextValue(verdict.Agrees);
  table->AddColumn(agrees);
  addText(names::TopologyNote, verdict.Note);
  this->Genus = int(verdict.Genus);
}

int vtkDIGExtract::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* data = vtkDataSet::GetData(inputVector[0]);
  vtkPolyData* digsOut = vtkPolyData::GetData(outputVector, DIGsPort);
  vtkPolyData* graphOut = vtkPolyData::GetData(outputVector, LevelGraphPort);
  vtkTable* table = vtkTable::GetData(outputVector, TopologyPort);
  vtkPolyData* loopsOut = vtkPolyData::GetData(outputVector, HandleLoopsPort);
  vtkPolyData* articulationOut = vtkPolyData::GetData(outputVector, ArticulationPort);
  for (vtkDataObject* output : { static_cast<vtkDataObject*>(digsOut),
         static_cast<vtkDataObject*>(graphOut), static_cast<vtkDataObject*>(table),
         static_cast<vtkDataObject*>(loopsOut), static_cast<vtkDataObject*>(articulationOut) })
  {
    output->Initialize();
  }
  this->Genus = this->PaperHandles = this->NumberOfLevels = this->NumberOfDIGs =
    this->NumberOfHandleLoops = -1;
  if (dig::IsQuietEmptyRank())
  {
    return 1; // rank 0 holds the voxels of a distributed run (digParallel.h)
  }

  Input input;
  if (!this->ReadInput(data, input))
  {
    return 1;
  }
  const dig::DIGExtractor extractor = this->MakeExtractor();
  const dig::ProgressHooks hooks = dig::FilterProgress(this, 0.0, 0.8);
  dig::DIGExtractResult result;
  if (!extractor.Execute(input.Reached(), input.ReachedIndex, input.Distances(), result, hooks))
  {
    vtkWarningMacro("DIGExtract: aborted.");
    return 1;
  }
  if (result.LevelDistances.empty())
  {
    vtkWarningMacro("DIGExtract: no level lies within the geodesic distances 0 .. "
      << *std::max_element(input.Distances().begin(), input.Distances().end()) << " (Tau "
      << this->Tau << ").");
  }
  this->FillDIGs(input, result, digsOut);
  this->FillLevelGraph(input, result, graphOut);
  this->FillHandleLoops(input, result, loopsOut);
  this->FillArticulationPoints(input, result, articulationOut);
  this->UpdateProgress(0.85);
  this->FillTopology(data, input, result, table);
  this->PaperHandles = int(result.PaperHandles);
  this->NumberOfLevels = int(result.LevelDistances.size());
  this->NumberOfDIGs = int(result.DIGs.size());
  this->NumberOfHandleLoops = int(result.HandleLoops.size());
  this->UpdateProgress(1.0);
  return 1;
}

void vtkDIGExtract::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Tau: " << this->Tau << "\n";
  os << indent << "FirstLevel: " << this->FirstLevel << "\n";
  os << indent << "LastLevel: " << this->LastLevel << "\n";
  os << indent << "ExplicitDistances:";
  for (int d : this->ExplicitDistances)
  {
    os << " " << d;
  }
  os << "\n";
  os << indent << "EventPersistence: " << this->EventPersistence << "\n";
  os << indent << "ComputeHandleLoops: " << this->ComputeHandleLoops << "\n";
  os << indent << "Genus: " << this->Genus << "\n";
  os << indent << "PaperHandles: " << this->PaperHandles << "\n";
  os << indent << "NumberOfLevels: " << this->NumberOfLevels << "\n";
  os << indent << "NumberOfDIGs: " << this->NumberOfDIGs << "\n";
  os << indent << "NumberOfHandleLoops: " << this->NumberOfHandleLoops << "\n";
}
