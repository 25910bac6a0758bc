// SPDX-License-Identifier: BSD-3-Clause
// A C++ VTK pipeline against the module: reader -> vtkNaiveVoxelize -> XML image writer, and the
// written file read back.
#include "digTestMeshes.h"
#include "digVoxelDataIO.h"
#include "digVoxelSet.h"
#include "vtkGracefulRepair.h"
#include "vtkNaiveVoxelize.h"

#include <vtkCellData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkSTLReader.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLImageDataWriter.h>

#include <gtest/gtest.h>

#include <cstdio>

TEST(Pipeline, ReaderVoxelizeWriterRoundTrip)
{
  vtkNew<vtkSTLReader> reader;
  reader->SetFileName(digtest::DataPath("torus.stl").c_str());
  vtkNew<vtkNaiveVoxelize> voxelize;
  voxelize->SetInputConnection(reader->GetOutputPort());
  voxelize->SetResolution(64);
  vtkNew<vtkGracefulRepair> repair;
  repair->SetInputConnection(voxelize->GetOutputPort());
  repair->SetSourceConnection(reader->GetOutputPort());

  const std::string path = ::testing::TempDir() + "dig_pipeline_torus.vti";
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetInputConnection(repair->GetOutputPort());
  writer->SetFileName(path.c_str());
  writer->SetDataModeToBinary(); // appended data does not read back with Debian 12's expat
  ASSERT_EQ(writer->Write(), 1);

  vtkImageData* produced = repair->GetImageDataOutput();
  dig::VoxelSet voxels;
  double xi = 0;
  std::string error;
  ASSERT_TRUE(dig::ReadVoxelSet(produced, voxels, xi, error)) << error;
  EXPECT_GT(voxels.Size(), 1000u);
  EXPECT_EQ(dig::GetFieldValue(produced, "NumberOfVoxels", -1), double(voxels.Size()));

  vtkNew<vtkXMLImageDataReader> back;
  back->SetFileName(path.c_str());
  back->Update();
  vtkImageData* read = back->GetOutput();
  int a[6], b[6];
  produced->GetExtent(a);
  read->GetExtent(b);
  for (int i = 0; i < 6; ++i)
  {
    EXPECT_EQ(a[i], b[i]);
  }
  dig::VoxelSet readVoxels;
  double readXi = 0;
  ASSERT_TRUE(dig::ReadVoxelSet(read, readVoxels, readXi, error)) << error;
  EXPECT_EQ(readXi, xi);
  EXPECT_EQ(readVoxels.Keys, voxels.Keys);
  EXPECT_EQ(readVoxels.Labels, voxels.Labels);
  EXPECT_EQ(readVoxels.TriangleIds, voxels.TriangleIds);
  std::remove(path.c_str());
}

TEST(Pipeline, ModifiedInputReexecutesWithTheNewExtent)
{
  auto small = digtest::MakeSphere(1000);
  vtkNew<vtkNaiveVoxelize> voxelize;
  voxelize->SetInputData(small);
  voxelize->SetSizingModeToScaleFactor();
  voxelize->SetScaleFactor(10);
  voxelize->Update();
  int before[6];
  voxelize->GetImageDataOutput()->GetExtent(before);
  voxelize->SetScaleFactor(20);
  voxelize->Update();
  int after[6];
  voxelize->GetImageDataOutput()->GetExtent(after);
  EXPECT_EQ(before[1], 10 + 2 + 1);
  EXPECT_EQ(after[1], 20 + 2 + 1);
}
