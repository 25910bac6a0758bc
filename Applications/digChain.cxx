// SPDX-License-Identifier: BSD-3-Clause
#include "digChain.h"

#include "digMeshTopology.h"
#include "digNames.h"
#include "digPipelineHelpers.h"
#include "digVoxelDataIO.h"
#include "digVoxelTopology.h"
#include "vtkDIGExtract.h"
#include "vtkGeodesicBFS.h"
#include "vtkGracefulRepair.h"
#include "vtkNaiveVoxelize.h"
#include "vtkVoxelTopology.h"

#include <vtkAbstractArray.h>
#include <vtkDataSet.h>
#include <vtkPolyData.h>
#include <vtkTable.h>
#include <vtkVariant.h>

#include <sstream>

namespace dig
{

Chain::Chain(vtkPolyData* mesh, const ChainSettings& settings)
{
  this->Voxelize->SetInputData(mesh);
  if (settings.ScaleFactor > 0.0)
  {
    this->Voxelize->SetSizingModeToScaleFactor();
    this->Voxelize->SetScaleFactor(settings.ScaleFactor);
  }
  else if (settings.AutomaticResolution)
  {
    this->Voxelize->SetSizingModeToAutomatic();
    this->Voxelize->SetMaximumResolution(settings.MaximumResolution);
  }
  else
  {
    this->Voxelize->SetResolution(settings.Resolution);
  }
  this->Voxelize->SetPadding(settings.Padding);
  this->Voxelize->SetMemoryLimit(settings.MemoryLimit);
  this->Voxelize->SetOutputType(
    settings.VoxelList ? vtkNaiveVoxelize::VOXEL_LIST : vtkNaiveVoxelize::IMAGE);

  this->Repair->SetInputConnection(this->Voxelize->GetOutputPort());
  this->Repair->SetSourceData(mesh);
  this->ConnectAnalysis(this->Repair, settings);
  this->NaiveVoxelTopology->SetInputConnection(this->Voxelize->GetOutputPort());

  this->StageList = { { "NaiveVoxelize", this->Voxelize }, { "GracefulRepair", this->Repair },
    { "GeodesicBFS", this->BFS }, { "DIGExtract", this->Extract },
    { "VoxelTopology (naive)", this->NaiveVoxelTopology } };
}

Chain::Chain(vtkAlgorithm* reader, const ChainSettings& settings)
{
  this->Surface =
    digvolume::MakeObjectSurface(reader, settings.Volume, settings.VoxelList, this->Selection);
  this->Surface->SetMemoryLimit(settings.MemoryLimit);
  this->ConnectAnalysis(this->Surface, settings);
  this->StageList = { { "ObjectSurface", this->Surface }, { "GeodesicBFS", this->BFS },
    { "DIGExtract", this->Extract } };
}

void Chain::ConnectAnalysis(vtkAlgorithm* voxels, const ChainSettings& settings)
{
  this->BFS->SetInputConnection(voxels->GetOutputPort(0));
  if (settings.HasSeed)
  {
    this->BFS->SetSeedMode(vtkGeodesicBFS::POINT);
    this->BFS->SetSeedPoint(settings.Seed[0], settings.Seed[1], settings.Seed[2]);
  }
  this->Extract->SetInputConnection(this->BFS->GetOutputPort());
  this->Extract->SetTau(settings.Tau);
}

Chain::~Chain() = default;

bool Chain::Failed(const Stage& stage)
{
  for (int port = 0; port < stage.Algorithm->GetNumberOfOutputPorts(); ++port)
  {
    if (!FailedStageOf(stage.Algorithm->GetOutputDataObject(port)).empty())
    {
      return true;
    }
  }
  return false;
}

vtkDataSet* Chain::Voxels() const
{
  return this->BFS->GetOutput();
}

vtkPolyData* Chain::DIGs() const
{
  return this->Extract->GetDIGs();
}

vtkPolyData* Chain::LevelGraph() const
{
  return this->Extract->GetLevelGraph();
}

vtkPolyData* Chain::HandleLoops() const
{
  return this->Extract->GetHandleLoops();
}

vtkTable* Chain::Topology() const
{
  return this->Extract->GetTopology();
}

vtkTable* Chain::FirstTopology() const
{
  return this->Surface ? this->Surface->GetTopology() : this->NaiveVoxelTopology->GetOutput();
}

namespace
{
/// The first-row value of `column`, when the table has it and it is a number.
bool TableNumber(vtkTable* table, const char* column, long long& value)
{
  vtkAbstractArray* array = table ? table->GetColumnByName(column) : nullptr;
  if (!array || array->GetNumberOfValues() < 1)
  {
    return false;
  }
  bool valid = false;
  value = array->GetVariantValue(0).ToLongLong(&valid);
  return valid;
}

std::string TableText(vtkTable* table, const char* column)
{
  vtkAbstractArray* array = table ? table->GetColumnByName(column) : nullptr;
  return array && array->GetNumberOfValues() > 0 ? array->GetVariantValue(0).ToString()
                                                 : std::string();
}
} // namespace

ChainVerdict Chain::Verdict() const
{
  return JudgeChain(
    this->Topology(), this->Voxels(), this->Surface ? this->FirstTopology() : nullptr);
}

namespace
{
/// Why a chain's topology is not verified, gathered before the verdict is given.
struct Findings
{
  std::vector<std::string> Disagreements;
  std::vector<std::string> Unknowns;
  std::string MeshHasNoGenus; ///< not empty: the object has no genus, whatever the voxels say
  std::vector<std::string> Warnings;
};

/// What DIGExtract's own check (Agrees, TopologyNote) says.
void ReadDIGVerdict(vtkTable* topology, Findings& findings)
{
  long long agrees = -1, genus = -1, voxelGenus = -1, levels = -1;
  const bool hasAgrees = TableNumber(topology, names::Agrees, agrees);
  TableNumber(topology, names::Genus, genus);
  TableNumber(topology, names::VoxelGenus, voxelGenus);
  const bool hasLevels = TableNumber(topology, names::NumberOfLevels, levels);
  const std::string note = TableText(topology, names::TopologyNote);
  if (hasLevels && levels == 0)
  {
    // Without a level the DIGs say nothing: a genus read from them is no disagreement.
    findings.Unknowns.push_back("no level lies within the geodesic distances (Tau is larger "
                                "than the largest distance)" +
      (note.empty() ? std::string() : ": " + note));
  }
  else if (hasAgrees && agrees == 0 && voxelGenus < 0)
  {
    // The voxel set's own genus is undefined (not closed shells): nothing to disagree with.
    findings.Unknowns.push_back("the voxel set has no genus to check the DIGs' against" +
      (note.empty() ? std::string() : ": " + note));
  }
  else if (hasAgrees && agrees == 0)
  {
    std::ostringstream reason;
    reason << "the genus read from the DIGs (" << genus << ") is not the voxel set's ("
           << voxelGenus << ")";
    findings.Disagreements.push_back(note.empty() ? reason.str() : note);
  }
  else if (!hasAgrees || agrees != 1)
  {
    findings.Unknowns.push_back(
      note.empty() ? "the topology table does not say that its genus was checked" : note);
  }
}

/// Whether the voxel set stands for the input: the mesh's topology (the Mesh* field values of
/// `voxels`), or for a volume ObjectSurface's table.
void CompareWithInput(
  vtkTable* topology, vtkDataObject* voxels, vtkTable* objectSurface, Findings& findings)
{
  MeshTopologyResult mesh;
  long long surfaceGenus = -1;
  if (objectSurface)
  {
    // A volume: ObjectSurface says whether its surface voxels stand for the solid.
    if (!TableNumber(objectSurface, names::Genus, surfaceGenus) || surfaceGenus < 0)
    {
      const std::string why = TableText(objectSurface, "GenusNote");
      findings.Unknowns.push_back(
        "the object's surface voxels give no genus" + (why.empty() ? std::string() : ": " + why));
    }
  }
  else if (GetMeshTopologyFields(voxels, mesh))
  {
    if (!mesh.IsClosed || !mesh.IsManifold || !mesh.HasGenus())
    {
      findings.MeshHasNoGenus = "the mesh has no genus: " +
        (mesh.Note.empty() ? std::string(mesh.IsClosed ? "it is not manifold" : "it is open")
                           : mesh.Note);
      findings.Warnings.push_back(
        findings.MeshHasNoGenus + "; the numbers read from its voxels are not the object's");
    }
    else
    {
      VoxelTopologyResult voxelTopology;
      long long b0, b1, b2, chi;
      if (TableNumber(topology, names::B0, b0) && TableNumber(topology, names::B1, b1) &&
        TableNumber(topology, names::B2, b2) &&
        TableNumber(topology, names::EulerCharacteristic, chi))
      {
        voxelTopology.B0 = b0;
        voxelTopology.B1 = b1;
        voxelTopology.B2 = b2;
        voxelTopology.EulerCharacteristic = chi;
        const TopologyComparison comparison = MeshTopology::Compare(mesh, voxelTopology);
        if (comparison.Preserved == 0)
        {
          findings.Disagreements.push_back("the voxel set does not have the mesh's topology (" +
            comparison.Note + "; the mesh has genus " + std::to_string(mesh.Genus) +
            "): raise the resolution");
        }
      }
      else
      {
        findings.Unknowns.push_back("the topology table lacks the voxel set's Betti numbers");
      }
    }
  }
  else
  {
    findings.Unknowns.push_back("the voxel set does not carry its mesh's topology");
  }
}
} // namespace

ChainVerdict JudgeChain(vtkTable* topology, vtkDataObject* voxels, vtkTable* objectSurface)
{
  Findings findings;
  ReadDIGVerdict(topology, findings);
  CompareWithInput(topology, voxels, objectSurface, findings);
  ChainVerdict verdict;
  verdict.Warnings = findings.Warnings;
  if (!findings.MeshHasNoGenus.empty())
  {
    // Whatever the voxels say, the object's genus is not defined.
    verdict.Result = ChainVerdict::Unknown;
    verdict.Reasons.push_back(findings.MeshHasNoGenus);
  }
  else if (!findings.Disagreements.empty())
  {
    verdict.Result = ChainVerdict::Disagrees;
    verdict.Reasons = findings.Disagreements;
  }
  else if (!findings.Unknowns.empty())
  {
    verdict.Result = ChainVerdict::Unknown;
    verdict.Reasons = findings.Unknowns;
  }
  else
  {
    verdict.Result = ChainVerdict::Verified;
  }
  return verdict;
}

} // namespace dig
