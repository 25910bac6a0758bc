// SPDX-License-Identifier: BSD-3-Clause
// The filters on bad input (issue 13): cells that name missing points, memory the machine does
// not have, scale factors out of range, NaN seeds, aborts. Every case gives one clear error and
// an empty output, the process lives, and the chain stops at the first failure. Cases that
// would crash or eat memory on a defect run in a child process (gtest death-test machinery)
// with a limit on its address space.
#include "digChain.h"
#include "digNames.h"
#include "digPipelineHelpers.h"
#include "digTestChain.h"
#include "digTestErrors.h"
#include "digTestMeshes.h"
#include "digVoxelDataIO.h"
#include "digVoxelSet.h"
#include "digVoxelTopology.h"
#include "vtkDIGExtract.h"
#include "vtkGeodesicBFS.h"
#include "vtkGracefulRepair.h"
#include "vtkNaiveVoxelize.h"
#include "vtkObjectSurface.h"
#include "vtkVoxelTopology.h"

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPointSet.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkTable.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <malloc.h>
#include <sys/resource.h>

namespace
{
#define EXPECT_HAS(text, piece)                                                                    \
  EXPECT_NE((text).find(piece), std::string::npos) << "no '" << (piece) << "' in: " << (text)

/// A closed tetrahedron with one polygon id replaced by `badId`.
vtkSmartPointer<vtkPolyData> TetrahedronNaming(vtkIdType badId, bool asStrip = false)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(4, 0, 0);
  points->InsertNextPoint(0, 4, 0);
  points->InsertNextPoint(0, 0, 4);
  vtkNew<vtkCellArray> polys, strips;
  const vtkIdType faces[4][3] = { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 }, { 1, 2, badId } };
  for (int f = 0; f < 4; ++f)
  {
    (asStrip && f == 3 ? strips : polys)->InsertNextCell(3, faces[f]);
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  if (asStrip)
  {
    mesh->SetStrips(strips);
  }
  return mesh;
}

bool IsEmpty(vtkDataSet* data)
{
  return data->GetNumberOfPoints() == 0 && data->GetNumberOfCells() == 0;
}

/// Current size of this process's address space, in bytes.
rlim_t AddressSpaceInUse()
{
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key)
  {
    if (key == "VmSize:")
    {
      rlim_t kiB;
      status >> kiB;
      return kiB * 1024;
    }
    status.ignore(1 << 20, '\n');
  }
  return 0;
}

void LimitAddressSpace(rlim_t bytes)
{
  const rlimit limit = { bytes, bytes };
  setrlimit(RLIMIT_AS, &limit);
}
} // namespace

TEST(BadCells, PointIdsPastThePointListAreRefusedNamingTheCellAndTheId)
{
  // A huge id (which read far outside memory), the first missing id and one more (which read
  // freed memory and gave a genus), a negative id; in a polygon and in a strip.
  for (const bool strip : { false, true })
  {
    for (const vtkIdType bad :
      { vtkIdType(4000000000LL), vtkIdType(4), vtkIdType(5), vtkIdType(-1) })
    {
      SCOPED_TRACE(std::to_string(bad) + (strip ? " in a strip" : " in a polygon"));
      vtkNew<vtkNaiveVoxelize> voxelize;
      vtkNew<digtest::MessageCapture> capture;
      capture->Watch(voxelize);
      voxelize->SetInputData(TetrahedronNaming(bad, strip));
      voxelize->SetResolution(16);
      voxelize->SetOutputType(vtkNaiveVoxelize::VOXEL_LIST);
      voxelize->Update();
      const std::string cell = strip ? "cell 3 (triangle strip 0)" : "cell 3 (polygon 3)";
      EXPECT_HAS(capture->Errors,
        "NaiveVoxelize: the input mesh is invalid: " + cell + " names point " +
          std::to_string(bad) + ", but the mesh has 4 points (ids 0 .. 3).");
      EXPECT_TRUE(IsEmpty(voxelize->GetOutput()));
    }
  }
}

TEST(BadCells, GracefulRepairChecksItsSourceMeshToo)
{
  vtkSmartPointer<vtkPolyData> good = TetrahedronNaming(3);
  vtkNew<vtkNaiveVoxelize> voxelize;
  voxelize->SetInputData(good);
  voxelize->SetResolution(16);
  vtkNew<vtkGracefulRepair> repair;
  repair->SetInputConnection(voxelize->GetOutputPort());
  repair->SetSourceData(TetrahedronNaming(4000000000LL));
  vtkNew<digtest::MessageCapture> capture;
  capture->Watch(repair);
  repair->Update();
  EXPECT_HAS(capture->Errors,
    "GracefulRepair: the Source mesh is invalid: cell 3 (polygon 3) names point 4000000000");
  EXPECT_TRUE(IsEmpty(repair->GetOutput()));
}

TEST(BadCells, InconsistentCellArraysAreRefused)
{
  // Offsets that run past the connectivity: walking them reads beyond the array.
  vtkSmartPointer<vtkPolyData> mesh = TetrahedronNaming(3);
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  for (vtkIdType o : { 0, 3, 6, 99 })
  {
    offsets->InsertNextValue(o);
  }
  for (vtkIdType id : { 0, 2, 1, 0, 1, 3 })
  {
    connectivity->InsertNextValue(id);
  }
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, connectivity);
  mesh->SetPolys(polys);
  vtkNew<vtkNaiveVoxelize> voxelize;
  vtkNew<digtest::MessageCapture> capture;
  capture->Watch(voxelize);
  voxelize->SetInputData(mesh);
  voxelize->SetResolution(16);
  voxelize->Update();
  EXPECT_HAS(capture->Errors, "the polygon cell array is inconsistent");
  EXPECT_TRUE(IsEmpty(voxelize->GetOutput()));
}

namespace
{
/// Runs in a child: exits 0 when the voxel list of a 2e9-voxel triangle is refused up front.
void RefuseHugeTriangle()
{
  LimitAddressSpace(AddressSpaceInUse() + (rlim_t(3) << 30));
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(0, 1, 0);
  vtkNew<vtkCellArray> polys;
  const vtkIdType ids[3] = { 0, 1, 2 };
  polys->InsertNextCell(3, ids);
  vtkNew<vtkPolyData> triangle;
  triangle->SetPoints(points);
  triangle->SetPolys(polys);
  {
    vtkNew<vtkNaiveVoxelize> voxelize; // the default MemoryLimit, 4 GiB
    vtkNew<digtest::MessageCapture> capture;
    capture->Watch(voxelize);
    voxelize->SetInputData(triangle);
    voxelize->SetResolution(65536);
    voxelize->SetOutputType(vtkNaiveVoxelize::VOXEL_LIST);
    const auto start = std::chrono::steady_clock::now();
    voxelize->Update();
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const bool refused = capture->Errors.find("would need") != std::string::npos;
    if (!refused || !IsEmpty(voxelize->GetOutput()) || seconds > 5.0)
    {
      std::fprintf(stderr, "not refused up front (%.1f s): %s\n", seconds, capture->Errors.c_str());
      std::exit(1);
    }
  }
  std::exit(0);
}
} // namespace

TEST(Memory, HugeVoxelSetsAreRefusedBeforeAnyVoxelIsMade)
{
  // One triangle across 65536 voxels: about 2.1e9 voxels. The estimate refuses it at once; the
  // child's address space is limited so that a missing guard fails instead of eating memory.
  EXPECT_EXIT(RefuseHugeTriangle(), ::testing::ExitedWithCode(0), "");
}

TEST(Memory, TheLimitCoversTheWholeChainNotOnlyTheVoxelList)
{
  // The mug at 256: about 580 thousand voxels estimated; the chain needs about 200 bytes each
  // (dig::ChainBytesPerVoxel), 111 MiB, which a 64 MiB limit refuses and a 256 MiB one allows.
  vtkSmartPointer<vtkPolyData> mug = digtest::MakeMug();
  for (const double limit : { 64.0, 256.0 })
  {
    vtkNew<vtkNaiveVoxelize> voxelize;
    vtkNew<digtest::MessageCapture> capture;
    capture->Watch(voxelize);
    voxelize->SetInputData(mug);
    voxelize->SetResolution(256);
    voxelize->SetOutputType(vtkNaiveVoxelize::VOXEL_LIST);
    voxelize->SetMemoryLimit(limit);
    voxelize->Update();
    if (limit < 100)
    {
      EXPECT_HAS(capture->Errors, "NaiveVoxelize: the voxel list of about 581187 voxels");
      EXPECT_HAS(capture->Errors,
        "in NaiveVoxelize and the stages after it (GracefulRepair, "
        "GeodesicBFS, DIGExtract), more than MemoryLimit (64.0 MiB)");
      EXPECT_TRUE(IsEmpty(voxelize->GetOutput()));
    }
    else
    {
      EXPECT_TRUE(capture->Errors.empty()) << capture->Errors;
      EXPECT_EQ(voxelize->GetOutput()->GetNumberOfPoints(), 238001);
    }
  }
}

namespace
{
/// Runs in a child: NaiveVoxelize (on two threads, so that the allocation fails in a worker
/// thread) or GracefulRepair on a large input with 64 MiB of address space to spare; exits 0
/// when the filter reported the lack of memory and left its output empty, marked failed.
void RunOutOfMemory(bool repair)
{
  // Blocks from 64 KiB on come from mmap and go back to the system when freed: a large
  // allocation of the filter then needs new address space.
  mallopt(M_MMAP_THRESHOLD, 64 * 1024);
  vtkSmartPointer<vtkPolyData> mug = digtest::MakeMug();
  vtkNew<vtkNaiveVoxelize> voxelize;
  voxelize->SetInputData(mug);
  voxelize->SetResolution(repair ? 1024 : 2048);
  voxelize->SetOutputType(vtkNaiveVoxelize::VOXEL_LIST);
  voxelize->SetMemoryLimit(voxelize->GetMemoryLimitMaxValue()); // no refusal up front
  vtkNew<vtkGracefulRepair> repairer;
  repairer->SetInputConnection(voxelize->GetOutputPort());
  repairer->SetSourceData(mug);
  vtkAlgorithm* filter = repair ? static_cast<vtkAlgorithm*>(repairer) : voxelize;
  if (repair)
  {
    voxelize->Update();
  }
  vtkNew<digtest::MessageCapture> capture;
  capture->Watch(filter);
  malloc_trim(0);
  vtkSMPTools::Initialize(2);
  LimitAddressSpace(AddressSpaceInUse() + (rlim_t(64) << 20));
  filter->Update();
  LimitAddressSpace(RLIM_INFINITY);
  vtkDataSet* output = vtkDataSet::SafeDownCast(filter->GetOutputDataObject(0));
  const char* stage = repair ? "GracefulRepair" : "NaiveVoxelize";
  if (capture->Errors.find(std::string(stage) + ": out of memory") == std::string::npos ||
    !IsEmpty(output) || dig::FailedStageOf(output) != stage)
  {
    std::fprintf(stderr, "failed stage '%s', errors: %s\n", dig::FailedStageOf(output).c_str(),
      capture->Errors.c_str());
    std::exit(1);
  }
  std::exit(0);
}

/// A voxel list of two voxels two million voxels apart, with geodesic distances: an index over
/// its bounding box would need about 10^18 bytes.
vtkSmartPointer<vtkPolyData> FarApartVoxels()
{
  dig::VoxelSet voxels;
  voxels.PushBack(dig::PackVoxel(-1000000, -1000000, -1000000), dig::NaiveLabel, 0, 0);
  voxels.PushBack(dig::PackVoxel(1000000, 1000000, 1000000), dig::NaiveLabel, 1, 0);
  auto list = vtkSmartPointer<vtkPolyData>::New();
  dig::WriteVoxelArrays(voxels, list, 1.0);
  vtkNew<vtkIntArray> distances;
  distances->SetName(dig::names::GeodesicDistance);
  dig::ScatterVoxelValues(voxels.Keys, { 0, 1 }, -1, list, distances);
  list->GetPointData()->AddArray(distances);
  return list;
}
} // namespace

TEST(Memory, OutOfMemoryInAnyFilterIsAnErrorAndTheProcessLives)
{
  // std::bad_alloc, from any thread, becomes an error naming the stage and an empty output.
  EXPECT_EXIT(RunOutOfMemory(false), ::testing::ExitedWithCode(0), "");
  EXPECT_EXIT(RunOutOfMemory(true), ::testing::ExitedWithCode(0), "");
  // The filters that index a voxel set's bounding box, on a set whose box no machine holds.
  vtkSmartPointer<vtkPolyData> far = FarApartVoxels();
  vtkNew<vtkGeodesicBFS> bfs;
  vtkNew<vtkDIGExtract> extract;
  vtkNew<vtkVoxelTopology> topology;
  const std::pair<vtkAlgorithm*, const char*> filters[] = { { bfs, "GeodesicBFS" },
    { extract, "DIGExtract" }, { topology, "VoxelTopology" } };
  for (const auto& filter : filters)
  {
    SCOPED_TRACE(filter.second);
    vtkNew<digtest::MessageCapture> capture;
    capture->Watch(filter.first);
    filter.first->SetInputDataObject(0, far);
    filter.first->Update();
    EXPECT_HAS(capture->Errors, std::string(filter.second) + ": out of memory");
    vtkDataObject* output =
      filter.first->GetOutputDataObject(filter.first == extract.Get() ? 2 : 0);
    EXPECT_EQ(dig::FailedStageOf(output), filter.second);
  }
}

TEST(ScaleFactor, ValuesOutsideItsRangeAreRefusedNotClamped)
{
  // A mesh a nanometre wide: ScaleFactor 1e12 gives a thousand voxels across, 2e12 is refused.
  vtkSmartPointer<vtkPolyData> mesh = TetrahedronNaming(3);
  vtkNew<vtkPoints> tiny;
  for (vtkIdType i = 0; i < 4; ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    tiny->InsertNextPoint(p[0] * 2.5e-11, p[1] * 2.5e-11, p[2] * 2.5e-11);
  }
  mesh->SetPoints(tiny);
  for (const double xi : { 1e12, 2e12, 0.0, 1e-13 })
  {
    vtkNew<vtkNaiveVoxelize> voxelize;
    vtkNew<digtest::MessageCapture> capture;
    capture->Watch(voxelize);
    voxelize->SetInputData(mesh);
    voxelize->SetSizingModeToScaleFactor();
    voxelize->SetScaleFactor(xi);
    voxelize->SetOutputType(vtkNaiveVoxelize::VOXEL_LIST);
    EXPECT_EQ(voxelize->GetScaleFactor(), xi); // kept as given: the proxy and the class agree
    voxelize->Update();
    if (xi == 1e12)
    {
      EXPECT_TRUE(capture->Errors.empty()) << capture->Errors;
      EXPECT_GT(voxelize->GetOutput()->GetNumberOfPoints(), 1000);
    }
    else
    {
      EXPECT_HAS(capture->Errors, "within ScaleFactor's range 1e-12 .. 1e+12");
      EXPECT_TRUE(IsEmpty(voxelize->GetOutput()));
    }
  }
}

TEST(ScaleFactor, NaNLimitsAndTolerancesAreRefusedAndTheValueKept)
{
  // vtkSetClampMacro stored a NaN: a NaN MemoryLimit turned the memory guard off (1.36 M cells
  // accepted where 1 MiB refuses), a NaN SeedTolerance failed every seed.
  vtkNew<vtkNaiveVoxelize> voxelize;
  vtkNew<vtkObjectSurface> surface;
  vtkNew<vtkGeodesicBFS> bfs;
  vtkNew<digtest::MessageCapture> capture;
  for (vtkAlgorithm* filter : { static_cast<vtkAlgorithm*>(voxelize),
         static_cast<vtkAlgorithm*>(surface), static_cast<vtkAlgorithm*>(bfs) })
  {
    capture->Watch(filter);
  }
  voxelize->SetMemoryLimit(1.0);
  voxelize->SetMemoryLimit(std::nan(""));
  surface->SetMemoryLimit(std::nan(""));
  bfs->SetSeedTolerance(std::nan(""));
  EXPECT_EQ(voxelize->GetMemoryLimit(), 1.0);
  EXPECT_EQ(surface->GetMemoryLimit(), 4096.0);
  EXPECT_EQ(bfs->GetSeedTolerance(), 2.0);
  EXPECT_HAS(capture->Errors, "MemoryLimit cannot be NaN; it stays 1.");
  EXPECT_HAS(capture->Errors, "MemoryLimit cannot be NaN; it stays 4096.");
  EXPECT_HAS(capture->Errors, "SeedTolerance cannot be NaN; it stays 2.");
  // Values out of range are still clamped, as vtkSetClampMacro does.
  voxelize->SetMemoryLimit(-5.0);
  EXPECT_EQ(voxelize->GetMemoryLimit(), 1.0);
  EXPECT_EQ(voxelize->GetMemoryLimitMaxValue(), 1.0e9);
  // The 1 MiB guard still holds: a sphere at Resolution 256 needs more.
  voxelize->SetInputData(digtest::MakeSphere());
  voxelize->SetResolution(256);
  voxelize->Update();
  EXPECT_HAS(capture->Errors, "more than MemoryLimit");
}

TEST(FarPoints, OnePointFarAwayIsHandledOrRefusedWithTheReason)
{
  // One corner of the tetrahedron at -1e300 (found by TestFuzzMeshes): Resolution mode shrinks
  // the others to a point. A voxel list cannot hold such coordinates in its float points; the
  // image can. With every triangle collapsed to zero area there is no voxel at all: an error.
  vtkSmartPointer<vtkPolyData> far = TetrahedronNaming(3);
  far->GetPoints()->SetPoint(3, 0, 0, -1e300);
  for (const int type : { vtkNaiveVoxelize::VOXEL_LIST, vtkNaiveVoxelize::IMAGE })
  {
    vtkNew<vtkNaiveVoxelize> voxelize;
    vtkNew<digtest::MessageCapture> capture;
    capture->Watch(voxelize);
    voxelize->SetInputData(far);
    voxelize->SetResolution(16);
    voxelize->SetOutputType(type);
    voxelize->Update();
    if (type == vtkNaiveVoxelize::VOXEL_LIST)
    {
      EXPECT_HAS(capture->Errors,
        "beyond the float range of a voxel list's points; choose the image output");
      EXPECT_TRUE(IsEmpty(voxelize->GetOutput()));
    }
    else
    {
      EXPECT_TRUE(capture->Errors.empty()) << capture->Errors;
      EXPECT_GT(dig::GetFieldValue(voxelize->GetOutput(), "NumberOfVoxels", 0), 0);
    }
  }
  // Two triangles whose second and third corners coincide once scaled, and a degenerate one
  // that reaches the far point (a point no cell uses does not size the lattice): no voxel.
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->InsertNextPoint(0, 0, -1e300);
  points->InsertNextPoint(1e-300, 0, 0);
  points->InsertNextPoint(0, 1e-300, 0);
  points->InsertNextPoint(1e-300, 1e-300, 0);
  vtkNew<vtkCellArray> polys;
  const vtkIdType a[3] = { 1, 2, 3 }, b[3] = { 2, 3, 1 }, toFar[3] = { 0, 0, 1 };
  polys->InsertNextCell(3, a);
  polys->InsertNextCell(3, b);
  polys->InsertNextCell(3, toFar);
  vtkNew<vtkPolyData> collapsed;
  collapsed->SetPoints(points);
  collapsed->SetPolys(polys);
  vtkNew<vtkNaiveVoxelize> voxelize;
  vtkNew<digtest::MessageCapture> capture;
  capture->Watch(voxelize);
  voxelize->SetInputData(collapsed);
  voxelize->SetResolution(16);
  voxelize->Update();
  EXPECT_HAS(capture->Errors, "NaiveVoxelize: no voxel: all 3 triangles have zero area");
  EXPECT_TRUE(IsEmpty(voxelize->GetOutput()));
}

TEST(BadCells, InputsThatAreNotTriangleMeshesAreRefusedWithTheirClass)
{
  // A multiblock (what Group Datasets gives) reached the composite executive, which ran the
  // filter block by block; in ParaView that crashed. An unstructured grid was refused by the
  // executive without a word of NaiveVoxelize's.
  vtkNew<vtkMultiBlockDataSet> blocks;
  blocks->SetNumberOfBlocks(1);
  blocks->SetBlock(0, digtest::MakeTorus());
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(digtest::MakeTorus()->GetPoints());
  for (vtkDataObject* input :
    { static_cast<vtkDataObject*>(blocks), static_cast<vtkDataObject*>(grid) })
  {
    for (const int type : { vtkNaiveVoxelize::IMAGE, vtkNaiveVoxelize::VOXEL_LIST })
    {
      vtkNew<vtkNaiveVoxelize> voxelize;
      vtkNew<digtest::MessageCapture> capture;
      capture->Watch(voxelize);
      voxelize->SetInputData(input);
      voxelize->SetResolution(32);
      voxelize->SetOutputType(type);
      voxelize->Update();
      EXPECT_HAS(capture->Errors,
        std::string("NaiveVoxelize: the input is a ") + input->GetClassName() +
          ", not a triangle mesh (vtkPolyData)");
      auto* output = vtkDataSet::SafeDownCast(voxelize->GetOutputDataObject(0));
      ASSERT_NE(output, nullptr);
      EXPECT_EQ(output->GetNumberOfCells(), 0);
      // The same filter on a mesh then works.
      voxelize->SetInputData(digtest::MakeTorus());
      voxelize->Update();
      EXPECT_GT(vtkDataSet::SafeDownCast(voxelize->GetOutputDataObject(0))->GetNumberOfPoints(), 0);
    }
  }
}

TEST(BadCells, VoxelArraysOfSeveralComponentsAreRefused)
{
  // A 3-component VoxelLabel with one tuple per cell was read flat: B0 982 for a torus.
  for (const int type : { vtkNaiveVoxelize::IMAGE, vtkNaiveVoxelize::VOXEL_LIST })
  {
    vtkNew<vtkNaiveVoxelize> voxelize;
    voxelize->SetInputData(digtest::MakeTorus());
    voxelize->SetResolution(24);
    voxelize->SetOutputType(type);
    voxelize->Update();
    vtkSmartPointer<vtkDataSet> voxels;
    voxels.TakeReference(voxelize->GetOutput()->NewInstance());
    voxels->DeepCopy(voxelize->GetOutput());
    vtkDataSetAttributes* attributes = type == vtkNaiveVoxelize::IMAGE
      ? static_cast<vtkDataSetAttributes*>(voxels->GetCellData())
      : static_cast<vtkDataSetAttributes*>(voxels->GetPointData());
    auto* labels = vtkUnsignedCharArray::SafeDownCast(attributes->GetArray(dig::names::VoxelLabel));
    ASSERT_NE(labels, nullptr);
    vtkNew<vtkUnsignedCharArray> wide;
    wide->SetName(dig::names::VoxelLabel);
    wide->SetNumberOfComponents(3);
    wide->SetNumberOfTuples(labels->GetNumberOfTuples());
    for (vtkIdType t = 0; t < labels->GetNumberOfTuples(); ++t)
    {
      for (int c = 0; c < 3; ++c)
      {
        wide->SetTypedComponent(t, c, labels->GetValue(t));
      }
    }
    attributes->AddArray(wide); // replaces the one-component array of that name
    vtkNew<vtkVoxelTopology> topology;
    vtkNew<digtest::MessageCapture> capture;
    capture->Watch(topology);
    topology->SetInputData(voxels);
    topology->Update();
    EXPECT_HAS(capture->Errors, dig::names::VoxelLabel);
    EXPECT_HAS(capture->Errors,
      type == vtkNaiveVoxelize::IMAGE ? "with one value per cell" : "with one value per point");
    EXPECT_EQ(topology->GetOutput()->GetNumberOfRows(), 0);
  }
}

TEST(BadCells, VoxelSetsOffTheLatticeAreRefused)
{
  // A voxel list shifted by half a voxel was snapped to other voxels (B0 178 for a torus), and
  // an image whose extent reaches past lattice coordinate 2^20 - 1 packed wrapped keys.
  auto voxelize = [](int type) {
    vtkNew<vtkNaiveVoxelize> filter;
    filter->SetInputData(digtest::MakeTorus());
    filter->SetResolution(24);
    filter->SetOutputType(type);
    filter->Update();
    vtkSmartPointer<vtkDataSet> copy;
    copy.TakeReference(filter->GetOutput()->NewInstance());
    copy->DeepCopy(filter->GetOutput());
    return copy;
  };
  auto topologyErrors = [](vtkDataSet* voxels, vtkIdType& rows) {
    vtkNew<vtkVoxelTopology> topology;
    vtkNew<digtest::MessageCapture> capture;
    capture->Watch(topology);
    topology->SetInputData(voxels);
    topology->Update();
    rows = topology->GetOutput()->GetNumberOfRows();
    return capture->Errors;
  };
  const double xi = dig::GetFieldValue(voxelize(vtkNaiveVoxelize::VOXEL_LIST), "ScaleFactor", 0);
  ASSERT_GT(xi, 0.0);
  for (const double shift : { 0.1, 0.5 })
  {
    auto list = voxelize(vtkNaiveVoxelize::VOXEL_LIST);
    vtkPoints* points = vtkPointSet::SafeDownCast(list)->GetPoints();
    for (vtkIdType p = 0; p < points->GetNumberOfPoints(); ++p)
    {
      double x[3];
      points->GetPoint(p, x);
      points->SetPoint(p, x[0] + shift / xi, x[1], x[2]);
    }
    vtkIdType rows = 0;
    const std::string errors = topologyErrors(list, rows);
    if (shift > 0.25)
    {
      EXPECT_HAS(errors, "more than a quarter voxel from the lattice");
      EXPECT_EQ(rows, 0);
    }
    else
    {
      EXPECT_TRUE(errors.empty()) << errors; // within the float centres' tolerance: read
      EXPECT_EQ(rows, 1);
    }
  }
  const vtkSmartPointer<vtkDataSet> imageVoxels = voxelize(vtkNaiveVoxelize::IMAGE);
  auto* image = vtkImageData::SafeDownCast(imageVoxels);
  ASSERT_NE(image, nullptr);
  int extent[6];
  image->GetExtent(extent);
  const int move = int(dig::MaximumCoordinate) - extent[0] - 5; // the far cells beyond 2^20 - 1
  image->SetExtent(extent[0] + move, extent[1] + move, extent[2], extent[3], extent[4], extent[5]);
  vtkIdType rows = 0;
  const std::string errors = topologyErrors(image, rows);
  EXPECT_HAS(errors, "beyond the supported range");
  EXPECT_EQ(rows, 0);
}

TEST(Seeds, ANaNSeedHasItsOwnMessage)
{
  vtkNew<vtkNaiveVoxelize> voxelize;
  voxelize->SetInputData(digtest::MakeTorus());
  voxelize->SetResolution(32);
  vtkNew<vtkGeodesicBFS> bfs;
  bfs->SetInputConnection(voxelize->GetOutputPort());
  bfs->SetSeedMode(vtkGeodesicBFS::POINT);
  bfs->SetSeedPoint(std::nan(""), 0, 0);
  vtkNew<digtest::MessageCapture> capture;
  capture->Watch(bfs);
  bfs->Update();
  EXPECT_HAS(
    capture->Errors, "GeodesicBFS: the seed (nan, 0, 0) has a NaN or infinite coordinate.");
  EXPECT_EQ(capture->Errors.find("SeedTolerance"), std::string::npos) << capture->Errors;
}

TEST(Chain, StopsAtTheFirstErrorWhichIsReportedOnce)
{
  // Points without polygons: NaiveVoxelize fails; the filters after it (dig's chain: repair,
  // BFS, DIGExtract, VoxelTopology) stay quiet and empty, marked with the stage that failed.
  vtkSmartPointer<vtkPolyData> mesh = TetrahedronNaming(3);
  mesh->SetPolys(vtkNew<vtkCellArray>());
  dig::Chain chain(mesh, dig::ChainSettings());
  vtkNew<digtest::MessageCapture> capture;
  for (const dig::Chain::Stage& stage : chain.Stages())
  {
    capture->Watch(stage.Algorithm);
  }
  for (const dig::Chain::Stage& stage : chain.Stages())
  {
    stage.Algorithm->Update();
    EXPECT_TRUE(dig::Chain::Failed(stage)) << stage.Name;
  }
  EXPECT_HAS(capture->Errors, "NaiveVoxelize: the input has no polygons or triangle strips");
  EXPECT_EQ(capture->Errors.find("ERROR:"), capture->Errors.rfind("ERROR:")) << capture->Errors;
  EXPECT_TRUE(capture->Warnings.empty()) << capture->Warnings;
  EXPECT_EQ(chain.Topology()->GetNumberOfRows(), 0);
  EXPECT_EQ(chain.FirstTopology()->GetNumberOfRows(), 0);
  EXPECT_EQ(dig::FailedStageOf(chain.Topology()), "NaiveVoxelize");
  EXPECT_EQ(dig::FailedStageOf(chain.Voxels()), "NaiveVoxelize");
  // Fixed upstream, the whole chain runs again and carries no mark.
  vtkSmartPointer<vtkPolyData> torus = digtest::MakeTorus();
  chain.Stages()[0].Algorithm->SetInputDataObject(0, torus);
  chain.Stages()[1].Algorithm->SetInputDataObject(1, torus);
  capture->Clear();
  chain.Stages()[3].Algorithm->Update();
  EXPECT_TRUE(capture->Errors.empty()) << capture->Errors;
  EXPECT_EQ(chain.Topology()->GetNumberOfRows(), 1);
  EXPECT_EQ(dig::FailedStageOf(chain.Topology()), "");
}

namespace
{
/// Aborts its filter at its `At`-th progress event with a value above 0 (never when `At` is 0,
/// which only counts them in Seen), as ParaView's abort button does
/// (SetAbortExecuteAndUpdateTime), and clears the flag again when the filter reports the abort,
/// still inside the execution (as ParaView does once the abort is handled).
struct AbortAt
{
  int At = 1;
  int Seen = 0;
  bool Aborted = false;
  static void OnProgress(vtkObject* caller, unsigned long, void* data, void* callData)
  {
    auto* self = static_cast<AbortAt*>(data);
    if (*static_cast<double*>(callData) > 0.0 && ++self->Seen == self->At)
    {
      self->Aborted = true;
      static_cast<vtkAlgorithm*>(caller)->SetAbortExecuteAndUpdateTime();
    }
  }
  static void OnWarning(vtkObject* caller, unsigned long, void*, void*)
  {
    static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(0);
  }
  /// Updates `filter` with this watch on its progress and warnings, and takes the watch off.
  void Update(vtkAlgorithm* filter)
  {
    vtkNew<vtkCallbackCommand> progress, warning;
    progress->SetCallback(AbortAt::OnProgress);
    progress->SetClientData(this);
    warning->SetCallback(AbortAt::OnWarning);
    const unsigned long progressTag = filter->AddObserver(vtkCommand::ProgressEvent, progress);
    const unsigned long warningTag = filter->AddObserver(vtkCommand::WarningEvent, warning);
    filter->Update();
    filter->RemoveObserver(progressTag);
    filter->RemoveObserver(warningTag);
  }
};
} // namespace

TEST(Abort, DIGExtractAbortedAtAnyProgressReportRunsAgain)
{
  // On 2 threads DIGExtract draws the first handle loop on a thread of its own while the DIG
  // curves run: an abort at any of its progress reports, those in between included, must end
  // the execution with outputs empty (or complete, after the last ones) and let the next
  // update run in full.
  vtkSMPTools::SetBackend("STDThread");
  vtkSMPTools::Initialize(2);
  digtest::ChainSettings settings;
  settings.Last = digtest::ChainStage::GeodesicBFS;
  settings.OutputType = vtkNaiveVoxelize::VOXEL_LIST;
  settings.Resolution = 96;
  const digtest::ChainRun chain = digtest::RunChain(digtest::MakeTorus(), settings);
  auto digPoints = [](vtkDIGExtract* extract) {
    return vtkPolyData::SafeDownCast(extract->GetOutputDataObject(0))->GetNumberOfPoints();
  };
  AbortAt count;
  count.At = 0;
  vtkNew<vtkDIGExtract> whole;
  whole->SetInputData(chain.Distances);
  count.Update(whole);
  ASSERT_EQ(whole->GetGenus(), 1);
  ASSERT_EQ(whole->GetNumberOfHandleLoops(), 1);
  ASSERT_GT(count.Seen, 5);
  std::printf("%d progress reports\n", count.Seen);
  for (int at = 1; at <= count.Seen; ++at)
  {
    SCOPED_TRACE("aborted at progress report " + std::to_string(at));
    vtkNew<vtkDIGExtract> extract;
    extract->SetInputData(chain.Distances);
    AbortAt abort;
    abort.At = at;
    abort.Update(extract);
    ASSERT_TRUE(abort.Aborted);
    // Aborted after the outputs were filled (the last reports) or before: never half of them.
    const bool filled = extract->GetNumberOfHandleLoops() >= 0;
    EXPECT_EQ(digPoints(extract) > 0, filled);
    extract->Update(); // nothing changed: the aborted output must not count as up to date
    EXPECT_EQ(extract->GetGenus(), 1);
    EXPECT_EQ(extract->GetNumberOfHandleLoops(), 1);
    EXPECT_EQ(digPoints(extract), digPoints(whole));
  }
  vtkSMPTools::Initialize(0);
}

TEST(Abort, TheNextUpdateExecutesAgain)
{
  // (An image whose extent is empty is executed again anyway: its extent misses the update
  // extent. A voxel list has no extent to tell.)
  vtkSmartPointer<vtkPolyData> sphere = digtest::MakeSphere(60000);
  for (const int type : { vtkNaiveVoxelize::VOXEL_LIST, vtkNaiveVoxelize::IMAGE })
  {
    SCOPED_TRACE(type == vtkNaiveVoxelize::IMAGE ? "image" : "voxel list");
    vtkNew<vtkNaiveVoxelize> voxelize;
    voxelize->SetInputData(sphere);
    voxelize->SetResolution(64);
    voxelize->SetOutputType(type);
    AbortAt abort;
    abort.Update(voxelize);
    ASSERT_TRUE(abort.Aborted);
    EXPECT_TRUE(IsEmpty(voxelize->GetOutput()));
    // Nothing changed since: the aborted output must not count as up to date.
    voxelize->Update();
    EXPECT_GT(voxelize->GetOutput()->GetNumberOfCells(), 0);
    EXPECT_EQ(dig::FailedStageOf(voxelize->GetOutput()), "");
  }
}
