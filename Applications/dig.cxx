// SPDX-License-Identifier: BSD-3-Clause
// dig <mesh> [--resolution N | --scale-factor XI] [--padding P] [--tau T] [--seed x,y,z]
//     [--output DIR]
// Runs the whole chain NaiveVoxelize -> GracefulRepair -> GeodesicBFS -> DIGExtract on a mesh
// file (.vtp .stl .ply .obj), writes the outputs and prints the topology table. A volume goes
// through ObjectSurface instead of the first two stages (digVolumeInput.h).
#include "digVolumeInput.h"
#include "vtkDIGExtract.h"
#include "vtkGeodesicBFS.h"
#include "vtkGracefulRepair.h"
#include "vtkNaiveVoxelize.h"
#include "vtkVoxelTopology.h"

#include <vtkAbstractArray.h>
#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkTable.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLWriter.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <unistd.h>
#include <vector>

namespace
{
void Usage()
{
  std::cerr << "usage: dig <mesh.vtp|.stl|.ply|.obj> [--resolution N | --scale-factor XI]\n"
               "           [--padding P] [--tau T] [--seed x,y,z] [--voxel-list] [--timings]\n"
               "           [--output DIR]\n"
               "Voxelizes the mesh (naive model, default resolution 128), adds the Steiner voxels\n"
               "of the graceful repair, measures geodesic distance from the seed (world point;\n"
               "default: the first voxel), extracts the DIGs every T voxels (default 5), writes\n"
               "voxels.vti (voxels.vtp with --voxel-list, the sparse representation for large\n"
               "resolutions), digs.vtp and levelgraph.vtp to DIR (default: .) and prints the\n"
               "topology read from the DIGs beside the voxel set's Betti numbers. Each stage's\n"
               "progress goes to stderr (one line rewritten in place on a terminal).\n"
            << digvolume::VolumeUsage();
}

bool EndsWith(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

vtkSmartPointer<vtkAlgorithm> MakeReader(const std::string& path)
{
  if (EndsWith(path, ".vtp"))
  {
    auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    reader->SetFileName(path.c_str());
    return reader;
  }
  if (EndsWith(path, ".stl"))
  {
    auto reader = vtkSmartPointer<vtkSTLReader>::New();
    reader->SetFileName(path.c_str());
    return reader;
  }
  if (EndsWith(path, ".ply"))
  {
    auto reader = vtkSmartPointer<vtkPLYReader>::New();
    reader->SetFileName(path.c_str());
    return reader;
  }
  if (EndsWith(path, ".obj"))
  {
    auto reader = vtkSmartPointer<vtkOBJReader>::New();
    reader->SetFileName(path.c_str());
    return reader;
  }
  return nullptr;
}

// Progress of the stage being updated, on stderr so that it never mixes with the table on
// stdout. On a terminal one line per stage is rewritten in place ('\r'); otherwise (a log, a
// pipe) a few plain lines per stage: its start, each quarter reached and its end.
struct ProgressLine
{
  bool Terminal = isatty(STDERR_FILENO) != 0;
  const char* Stage = "";
  std::chrono::steady_clock::time_point Start;
  int Shown = -1; // last percent written (terminal) or last quarter written (plain lines)

  double Elapsed() const
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - this->Start).count();
  }
  void Write(int percent, bool last) const
  {
    std::fprintf(stderr, this->Terminal ? "\r%-22s %3d%% %8.2f s%s" : "dig: %-22s %3d%% %8.2f s%s",
      this->Stage, percent, this->Elapsed(), last || !this->Terminal ? "\n" : "");
    std::fflush(stderr);
  }
  void Begin(const char* stage)
  {
    this->Stage = stage;
    this->Start = std::chrono::steady_clock::now();
    this->Shown = 0;
    this->Write(0, false);
  }
  void Update(double progress)
  {
    const int percent = std::min(99, std::max(0, int(progress * 100.0))); // 100 is End's
    const int shown = this->Terminal ? percent : percent / 25;
    if (shown > this->Shown)
    {
      this->Shown = shown;
      this->Write(percent, false);
    }
  }
  void End() const { this->Write(100, true); }
};

void OnProgress(vtkObject*, unsigned long, void* clientData, void* callData)
{
  static_cast<ProgressLine*>(clientData)->Update(*static_cast<double*>(callData));
}

void PrintRow(vtkTable* table)
{
  for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
  {
    vtkAbstractArray* column = table->GetColumn(c);
    std::printf("  %-22s %s\n", column->GetName(), column->GetVariantValue(0).ToString().c_str());
  }
}
} // namespace

int main(int argc, char* argv[])
{
  std::string input, outputDir = ".";
  int resolution = 128, padding = 2, tau = 5;
  double scaleFactor = 0.0;
  bool hasSeed = false, voxelList = false, timings = false;
  double seed[3] = { 0, 0, 0 };
  digvolume::VolumeOptions volumeOptions;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc)
      {
        std::cerr << "dig: " << arg << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (arg == "--resolution")
      resolution = std::atoi(value().c_str());
    else if (arg == "--scale-factor")
      scaleFactor = std::atof(value().c_str());
    else if (arg == "--padding")
      padding = std::atoi(value().c_str());
    else if (arg == "--tau")
      tau = std::atoi(value().c_str());
    else if (arg == "--seed")
    {
      const std::string text = value();
      if (std::sscanf(text.c_str(), "%lf,%lf,%lf", &seed[0], &seed[1], &seed[2]) != 3)
      {
        std::cerr << "dig: --seed takes x,y,z (got " << text << ")\n";
        return 2;
      }
      hasSeed = true;
    }
    else if (arg == "--voxel-list")
      voxelList = true;
    else if (arg == "--timings")
      timings = true;
    else if (arg == "--output")
      outputDir = value();
    else if (digvolume::IsVolumeOption(arg))
    {
      std::string error;
      if (!digvolume::ParseVolumeOption(arg, value(), volumeOptions, error))
      {
        std::cerr << "dig: " << error << "\n";
        return 2;
      }
    }
    else if (arg == "--help" || arg == "-h")
    {
      Usage();
      return 0;
    }
    else if (!arg.empty() && arg[0] == '-')
    {
      std::cerr << "dig: unknown option " << arg << "\n";
      Usage();
      return 2;
    }
    else
      input = arg;
  }
  if (input.empty())
  {
    Usage();
    return 2;
  }
  const bool volume = digvolume::IsVolumeFile(input);
  vtkSmartPointer<vtkAlgorithm> reader = volume ? digvolume::MakeVolumeReader(input) : MakeReader(input);
  if (!reader)
  {
    std::cerr << "dig: cannot read " << input
              << " (expected .vtp, .stl, .ply or .obj, or a volume .vti .mha .mhd .nrrd .nhdr .nii .nii.gz)\n";
    return 2;
  }
  if (access(input.c_str(), R_OK) != 0)
  {
    std::cerr << "dig: cannot open " << input << "\n";
    return 2;
  }

  ProgressLine progressLine;
  vtkNew<vtkCallbackCommand> progress;
  progress->SetCallback(OnProgress);
  progress->SetClientData(&progressLine);
  reader->AddObserver(vtkCommand::ProgressEvent, progress);

  vtkNew<vtkNaiveVoxelize> voxelize;
  voxelize->SetInputConnection(reader->GetOutputPort());
  if (scaleFactor > 0.0)
  {
    voxelize->SetSizingModeToScaleFactor();
    voxelize->SetScaleFactor(scaleFactor);
  }
  else
  {
    voxelize->SetResolution(resolution);
  }
  voxelize->SetPadding(padding);
  voxelize->SetOutputType(voxelList ? vtkNaiveVoxelize::VOXEL_LIST : vtkNaiveVoxelize::IMAGE);
  voxelize->AddObserver(vtkCommand::ProgressEvent, progress);

  vtkNew<vtkGracefulRepair> repair;
  repair->SetInputConnection(voxelize->GetOutputPort());
  repair->SetSourceConnection(reader->GetOutputPort());
  repair->AddObserver(vtkCommand::ProgressEvent, progress);

  std::string selection;
  vtkSmartPointer<vtkObjectSurface> surface =
    volume ? digvolume::MakeObjectSurface(reader, volumeOptions, voxelList, selection) : nullptr;
  if (surface)
  {
    surface->AddObserver(vtkCommand::ProgressEvent, progress);
  }

  vtkNew<vtkGeodesicBFS> bfs;
  bfs->SetInputConnection(volume ? surface->GetOutputPort(0) : repair->GetOutputPort());
  if (hasSeed)
  {
    bfs->SetSeedMode(vtkGeodesicBFS::POINT);
    bfs->SetSeedPoint(seed);
  }
  bfs->AddObserver(vtkCommand::ProgressEvent, progress);

  vtkNew<vtkDIGExtract> extract;
  extract->SetInputConnection(bfs->GetOutputPort());
  extract->SetTau(tau);
  extract->AddObserver(vtkCommand::ProgressEvent, progress);

  vtkNew<vtkVoxelTopology> naiveTopology;
  naiveTopology->SetInputConnection(voxelize->GetOutputPort());
  naiveTopology->AddObserver(vtkCommand::ProgressEvent, progress);

  // Each stage updated on its own, so that --timings can say where the time goes.
  std::vector<std::pair<const char*, vtkAlgorithm*>> stages = { { "read", reader },
    { "NaiveVoxelize", voxelize }, { "GracefulRepair", repair }, { "GeodesicBFS", bfs },
    { "DIGExtract", extract }, { "VoxelTopology (naive)", naiveTopology } };
  if (volume)
  {
    stages = { { "read", reader }, { "ObjectSurface", surface }, { "GeodesicBFS", bfs }, { "DIGExtract", extract } };
  }
  std::vector<double> seconds;
  for (const auto& stage : stages)
  {
    progressLine.Begin(stage.first);
    stage.second->Update();
    seconds.push_back(progressLine.Elapsed());
    progressLine.End();
  }
  if (timings)
  {
    for (std::size_t i = 0; i < seconds.size(); ++i)
    {
      std::printf("  %-22s %8.3f s\n", stages[i].first, seconds[i]);
    }
  }
  vtkDataSet* voxels = bfs->GetOutput();
  vtkTable* table = extract->GetTopology();
  if (voxels->GetNumberOfPoints() == 0 || table->GetNumberOfRows() == 0)
  {
    std::cerr << "dig: the chain produced no result (see the errors above)\n";
    return 1;
  }

  // Inline binary: Debian 12's expat makes VTK 9.2 unable to read appended-mode files back.
  const std::string voxelFile = outputDir + (voxelList ? "/voxels.vtp" : "/voxels.vti");
  vtkSmartPointer<vtkXMLWriter> voxelWriter;
  if (voxelList)
  {
    voxelWriter = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
  }
  else
  {
    voxelWriter = vtkSmartPointer<vtkXMLImageDataWriter>::New();
  }
  voxelWriter->SetDataModeToBinary();
  voxelWriter->SetInputConnection(bfs->GetOutputPort());
  voxelWriter->SetFileName(voxelFile.c_str());
  vtkNew<vtkXMLPolyDataWriter> polyWriter;
  polyWriter->SetDataModeToBinary();
  polyWriter->SetInputConnection(extract->GetOutputPort(0));
  polyWriter->SetFileName((outputDir + "/digs.vtp").c_str());
  if (!voxelWriter->Write() || !polyWriter->Write())
  {
    std::cerr << "dig: cannot write to " << outputDir << "\n";
    return 1;
  }
  polyWriter->SetInputConnection(extract->GetOutputPort(1));
  polyWriter->SetFileName((outputDir + "/levelgraph.vtp").c_str());
  polyWriter->Write();

  vtkFieldData* fd = voxels->GetFieldData();
  auto field = [fd](const char* name) {
    vtkAbstractArray* a = fd->GetAbstractArray(name);
    return a ? a->GetVariantValue(0).ToString() : std::string("?");
  };
  if (volume)
  {
    digvolume::PrintVolumeSummary(stdout, input, reader, surface, selection);
  }
  else
  {
    std::printf("dig: %s\n", input.c_str());
    std::printf("  scale factor %s, %s triangles (%s degenerate)", field("ScaleFactor").c_str(),
      field("NumberOfTriangles").c_str(), field("NumberOfDegenerateTriangles").c_str());
    if (auto* image = vtkImageData::SafeDownCast(voxels))
    {
      std::printf(", grid %d x %d x %d", image->GetDimensions()[0] - 1,
        image->GetDimensions()[1] - 1, image->GetDimensions()[2] - 1);
    }
    std::printf("\n");
    std::printf("  voxels %s, of which Steiner %s (jump repair %s, tunnel closing %s)\n",
      field("NumberOfVoxels").c_str(), field("NumberOfSteinerVoxels").c_str(),
      field("NumberOfJumpSteinerVoxels").c_str(), field("NumberOfTopologySteinerVoxels").c_str());
  }
  vtkDataArray* seeds = fd->GetArray("SeedVoxels");
  std::printf("  seed voxel (%g, %g, %g), largest geodesic distance %s, tau %d\n",
    seeds->GetComponent(0, 0), seeds->GetComponent(0, 1), seeds->GetComponent(0, 2),
    field("MaximumGeodesicDistance").c_str(), tau);
  if (volume)
  {
    std::printf("The object's surface voxels beside the solid object (ObjectSurface):\n");
    PrintRow(surface->GetTopology());
  }
  else
  {
    std::printf("Naive voxel set N(S) alone:\n");
    PrintRow(naiveTopology->GetOutput());
  }
  std::printf("Topology read from the DIGs (and the repaired voxel set's Betti numbers):\n");
  PrintRow(table);
  std::printf("Wrote %s, %s/digs.vtp, %s/levelgraph.vtp\n", voxelFile.c_str(),
    outputDir.c_str(), outputDir.c_str());
  return 0;
}
