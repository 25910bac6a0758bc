// dig_chain <mesh.vtp|mesh.stl> [tau]
// Reads a closed triangle mesh, runs NaiveVoxelize -> GracefulRepair -> GeodesicBFS ->
// DIGExtract and prints the topology table (DIGExtract's port 2).
#include <vtkDIGExtract.h>
#include <vtkGeodesicBFS.h>
#include <vtkGracefulRepair.h>
#include <vtkNaiveVoxelize.h>

#include <vtkAbstractArray.h>
#include <vtkNew.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkTable.h>
#include <vtkVariant.h>
#include <vtkXMLPolyDataReader.h>

#include <cstdio>
#include <cstdlib>
#include <string>

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: dig_chain <mesh.vtp|mesh.stl> [tau]\n");
    return 2;
  }
  const std::string path = argv[1];
  const int tau = argc > 2 ? std::atoi(argv[2]) : 5;

  vtkSmartPointer<vtkAlgorithm> reader;
  if (path.size() > 4 && path.compare(path.size() - 4, 4, ".stl") == 0)
  {
    vtkNew<vtkSTLReader> stl;
    stl->SetFileName(path.c_str());
    reader = stl;
  }
  else
  {
    vtkNew<vtkXMLPolyDataReader> vtp;
    vtp->SetFileName(path.c_str());
    reader = vtp;
  }

  vtkNew<vtkNaiveVoxelize> voxelize; // the naive voxel set, 128 voxels along the longest side
  voxelize->SetInputConnection(reader->GetOutputPort());
  voxelize->SetResolution(128);

  vtkNew<vtkGracefulRepair> repair; // adds the Steiner voxels; Source is the mesh itself
  repair->SetInputConnection(voxelize->GetOutputPort());
  repair->SetSourceConnection(reader->GetOutputPort());

  vtkNew<vtkGeodesicBFS> bfs; // geodesic distance from the first voxel
  bfs->SetInputConnection(repair->GetOutputPort());

  vtkNew<vtkDIGExtract> extract; // DIGs every tau voxels, level graph, topology
  extract->SetInputConnection(bfs->GetOutputPort());
  extract->SetTau(tau);
  extract->Update();

  vtkTable* topology = extract->GetTopology();
  if (!topology || topology->GetNumberOfRows() == 0)
  {
    std::fprintf(stderr, "dig_chain: no topology for %s (see the errors above)\n", path.c_str());
    return 1;
  }
  std::printf("Topology of %s (tau %d):\n", path.c_str(), tau);
  for (vtkIdType c = 0; c < topology->GetNumberOfColumns(); ++c)
  {
    std::printf(
      "  %-22s %s\n", topology->GetColumnName(c), topology->GetValue(0, c).ToString().c_str());
  }
  return 0;
}
