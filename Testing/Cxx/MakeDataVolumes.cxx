// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MakeDataVolumes.cxx
 * @brief Regenerates the shipped volume Data/labels.vti (digtest::MakeLabelsVolume: a CT-like
 * label volume, spacing 0.62 x 0.62 x 1.33, with a genus-2 solid, a ball with a cavity and a ball
 * with a handle one voxel thick). Usage: MakeDataVolumes [output folder, default Data/].
 * Not run by ctest: the file is committed; TestDataVolume checks that it is what this writes.
 */
#include "digTestVolumes.h"

#include <vtkNew.h>
#include <vtkXMLImageDataWriter.h>

#include <iostream>
#include <string>

int main(int argc, char* argv[])
{
  const std::string folder = argc > 1 ? argv[1] : DIG_DATA_DIR;
  const std::string path = folder + "/" + digtest::LabelsVolumeFile;
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetInputData(digtest::MakeLabelsVolume());
  writer->SetFileName(path.c_str());
  // Inline binary: Debian 12's expat makes VTK 9.2 unable to read appended-mode files back.
  writer->SetDataModeToBinary();
  writer->SetCompressorTypeToZLib();
  if (writer->Write() != 1)
  {
    std::cerr << "MakeDataVolumes: cannot write " << path << "\n";
    return 1;
  }
  std::cout << "wrote " << path << "\n";
  return 0;
}
