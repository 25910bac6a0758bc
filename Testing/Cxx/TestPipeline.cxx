// SPDX-License-Identifier: BSD-3-Clause
// A C++ VTK pipeline against the module: reader -> vtkNaiveVoxelize -> XML image writer, and the
// written file read back; a voxel list with empty and repeated points read back by the rule.
#include "digTestMeshes.h"
#include "digVoxelDataIO.h"
#include "digVoxelSet.h"
#include "vtkGracefulRepair.h"
#include "vtkNaiveVoxelize.h"

#include <vtkCellData.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkSTLReader.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLImageDataWriter.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <random>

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

namespace
{
/// Per-voxel values scattered at the tuples land on those points and nowhere else (-1 on the
/// others), and gather back.
void ExpectValuesGoToTheTuplesReadFrom(
  vtkPolyData* list, const dig::VoxelSet& read, const dig::VoxelTuples& tuples)
{
  std::vector<std::int32_t> values(read.Size());
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    values[i] = std::int32_t(7 * i + 1);
  }
  vtkNew<vtkIntArray> scattered;
  scattered->SetName("Scattered");
  dig::ScatterVoxelValues(tuples, values, -1, list, scattered);
  ASSERT_EQ(scattered->GetNumberOfTuples(), list->GetNumberOfPoints());
  std::vector<std::int32_t> expected(std::size_t(list->GetNumberOfPoints()), -1);
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    expected[std::size_t(tuples[i])] = values[i];
  }
  EXPECT_TRUE(std::equal(expected.begin(), expected.end(), scattered->GetPointer(0)));
  list->GetPointData()->AddArray(scattered);
  std::vector<std::int32_t> gathered;
  ASSERT_TRUE(dig::GatherVoxelValues(list, "Scattered", tuples, gathered));
  EXPECT_EQ(gathered, values);
  list->GetPointData()->RemoveArray("Scattered");
}
} // namespace

TEST(Pipeline, VoxelListKeepsTheFirstNonEmptyPointOfEachKeyAndNamesIt)
{
  // A list in key order (the suite's own lists take the parallel path) of 200,000 points, three
  // fixed chunks of 65536 and more: empty points, keys repeated up to four times with empty and
  // non-empty labels, and one run of a repeated key across the first chunk boundary (65536). The
  // rule, as the sequential reading applies it: a point is kept when its label is not empty and
  // its key is not the last kept key.
  dig::VoxelSet written;
  std::mt19937 engine(7);
  std::uniform_int_distribution<int> repeats(1, 4), label(0, 3);
  std::int32_t x = 0;
  while (written.Size() < 200000)
  {
    const bool acrossTheBoundary = written.Size() >= 65530 && written.Size() < 65536;
    const int copies = acrossTheBoundary ? 12 : repeats(engine);
    for (int k = 0; k < copies; ++k)
    {
      written.PushBack(dig::PackVoxel(x % 500, x / 500, 3), std::uint8_t(label(engine)),
        std::int32_t(written.Size()), std::uint8_t(k % 3));
    }
    ++x;
  }
  dig::VoxelSet expected;
  for (std::size_t i = 0; i < written.Size(); ++i)
  {
    if (written.Labels[i] != dig::EmptyLabel &&
      (expected.Empty() || expected.Keys.back() != written.Keys[i]))
    {
      expected.PushBack(
        written.Keys[i], written.Labels[i], written.TriangleIds[i], written.Axes[i]);
    }
  }
  ASSERT_GT(expected.Size(), 1000u);
  vtkNew<vtkPolyData> list;
  dig::WriteVoxelArrays(written, list, 4.0);
  const int threadsBefore = vtkSMPTools::GetEstimatedNumberOfThreads();
  for (int threads : { 1, 2 })
  {
    vtkSMPTools::Initialize(threads);
    dig::VoxelSet read;
    dig::VoxelTuples tuples;
    double xi = 0;
    std::string error;
    ASSERT_TRUE(dig::ReadVoxelSet(list, read, xi, error, &tuples)) << error;
    EXPECT_EQ(read.Keys, expected.Keys) << threads << " threads";
    EXPECT_EQ(read.Labels, expected.Labels) << threads << " threads";
    EXPECT_EQ(read.TriangleIds, expected.TriangleIds) << threads << " threads";
    EXPECT_EQ(read.Axes, expected.Axes) << threads << " threads";
    // Each voxel's tuple is the point it was read from (its TriangleId is the point's index).
    ASSERT_EQ(tuples.size(), read.Size());
    EXPECT_TRUE(std::equal(tuples.begin(), tuples.end(), expected.TriangleIds.begin()))
      << threads << " threads";
    ExpectValuesGoToTheTuplesReadFrom(list, read, tuples);
  }
  vtkSMPTools::Initialize(threadsBefore);

  // The same points in random order: the list is read by sorting, and the tuples follow.
  std::vector<std::size_t> order(written.Size());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), engine);
  dig::VoxelSet shuffled;
  for (std::size_t i : order)
  {
    shuffled.PushBack(written.Keys[i], written.Labels[i], written.TriangleIds[i], written.Axes[i]);
  }
  vtkNew<vtkPolyData> shuffledList;
  dig::WriteVoxelArrays(shuffled, shuffledList, 4.0);
  dig::VoxelSet read;
  dig::VoxelTuples tuples;
  double xi = 0;
  std::string error;
  ASSERT_TRUE(dig::ReadVoxelSet(shuffledList, read, xi, error, &tuples)) << error;
  EXPECT_EQ(read.Keys, expected.Keys);
  ASSERT_EQ(tuples.size(), read.Size());
  for (std::size_t i = 0; i < read.Size(); ++i)
  {
    // The voxel came from a non-empty point of its key: the one its TriangleId names.
    const std::size_t point = std::size_t(tuples[i]);
    ASSERT_LT(point, shuffled.Size());
    EXPECT_EQ(shuffled.Keys[point], read.Keys[i]);
    EXPECT_NE(shuffled.Labels[point], dig::EmptyLabel);
    EXPECT_EQ(shuffled.TriangleIds[point], read.TriangleIds[i]);
  }
  ExpectValuesGoToTheTuplesReadFrom(shuffledList, read, tuples);
}
