// SPDX-License-Identifier: BSD-3-Clause
// dig <mesh> [--resolution N | --scale-factor XI] [--padding P] [--output DIR]
// Runs NaiveVoxelize -> GracefulRepair -> VoxelTopology on a mesh file (.vtp .stl .ply .obj),
// writes the voxel images and prints the topology table.
#include "vtkGracefulRepair.h"
#include "vtkNaiveVoxelize.h"
#include "vtkVoxelTopology.h"

#include <vtkAbstractArray.h>
#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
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
#include <vtkXMLPolyDataReader.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <unistd.h>

namespace
{
void Usage()
{
  std::cerr << "usage: dig <mesh.vtp|.stl|.ply|.obj> [--resolution N | --scale-factor XI]\n"
               "           [--padding P] [--output DIR]\n"
               "Voxelizes the mesh (naive model), adds the Steiner voxels of the graceful repair,\n"
               "writes naive.vti and voxels.vti to DIR (default: .) and prints the topology.\n";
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

// Progress on a terminal: one line per stage, rewritten in place.
void ShowProgress(vtkObject* caller, unsigned long, void*, void* callData)
{
  if (!isatty(STDERR_FILENO))
  {
    return;
  }
  const double progress = *static_cast<double*>(callData);
  std::fprintf(stderr, "\r%-16s %3d%%%s", caller->GetClassName() + 3, int(progress * 100 + 0.5),
    progress >= 1.0 ? "\n" : "");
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
  int resolution = 128, padding = 2;
  double scaleFactor = 0.0;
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
    else if (arg == "--output")
      outputDir = value();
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
  vtkSmartPointer<vtkAlgorithm> reader = MakeReader(input);
  if (!reader)
  {
    std::cerr << "dig: cannot read " << input << " (expected .vtp, .stl, .ply or .obj)\n";
    return 2;
  }
  if (access(input.c_str(), R_OK) != 0)
  {
    std::cerr << "dig: cannot open " << input << "\n";
    return 2;
  }

  vtkNew<vtkCallbackCommand> progress;
  progress->SetCallback(ShowProgress);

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
  voxelize->AddObserver(vtkCommand::ProgressEvent, progress);

  vtkNew<vtkGracefulRepair> repair;
  repair->SetInputConnection(voxelize->GetOutputPort());
  repair->SetSourceConnection(reader->GetOutputPort());
  repair->AddObserver(vtkCommand::ProgressEvent, progress);

  vtkNew<vtkVoxelTopology> topology;
  topology->SetInputConnection(repair->GetOutputPort());
  vtkNew<vtkVoxelTopology> naiveTopology;
  naiveTopology->SetInputConnection(voxelize->GetOutputPort());

  topology->Update();
  naiveTopology->Update();
  vtkImageData* voxels = repair->GetOutput();
  if (voxels->GetNumberOfCells() == 0)
  {
    std::cerr << "dig: no voxels were produced (see the errors above)\n";
    return 1;
  }

  vtkNew<vtkXMLImageDataWriter> writer;
  // Inline binary: Debian 12's expat makes VTK 9.2 unable to read appended-mode files back.
  writer->SetDataModeToBinary();
  writer->SetInputConnection(voxelize->GetOutputPort());
  writer->SetFileName((outputDir + "/naive.vti").c_str());
  writer->Write();
  writer->SetInputConnection(repair->GetOutputPort());
  writer->SetFileName((outputDir + "/voxels.vti").c_str());
  writer->Write();

  vtkFieldData* fd = voxels->GetFieldData();
  auto field = [fd](const char* name) {
    vtkAbstractArray* a = fd->GetAbstractArray(name);
    return a ? a->GetVariantValue(0).ToString() : std::string("?");
  };
  std::printf("dig: %s\n", input.c_str());
  std::printf("  scale factor %s, %s triangles (%s degenerate), grid %d x %d x %d\n",
    field("ScaleFactor").c_str(), field("NumberOfTriangles").c_str(),
    field("NumberOfDegenerateTriangles").c_str(), voxels->GetDimensions()[0] - 1,
    voxels->GetDimensions()[1] - 1, voxels->GetDimensions()[2] - 1);
  std::printf("  voxels %s, of which Steiner %s (jump repair %s, tunnel closing %s)\n",
    field("NumberOfVoxels").c_str(), field("NumberOfSteinerVoxels").c_str(),
    field("NumberOfJumpSteinerVoxels").c_str(), field("NumberOfTunnelSteinerVoxels").c_str());
  std::printf("Topology of the naive voxel set N(S):\n");
  PrintRow(naiveTopology->GetOutput());
  std::printf("Topology of the repaired voxel set:\n");
  PrintRow(topology->GetOutput());
  std::printf("Wrote %s/naive.vti and %s/voxels.vti\n", outputDir.c_str(), outputDir.c_str());
  return 0;
}
