// SPDX-License-Identifier: BSD-3-Clause
// dig::GatherPolyData, ProcessRank, NumberOfProcesses, IsQuietEmptyRank and RequestMeshPiece.
//
// Without arguments (ctest TestParallelGather): one process, checked without a global controller
// and with a vtkDummyController (what a serial pvpython sets): the piece itself comes back.
// With --mpi (ctest TestParallelGatherMPI runs it under mpiexec -n 2): a vtkMPIController is
// the global controller and every rank must receive the pieces of all ranks in rank order.
#include "digParallel.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataSetAttributes.h>
#include <vtkDummyController.h>
#include <vtkInformation.h>
#include <vtkMPIController.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <cstring>

namespace
{

/// `count` triangles of the plane z = `z`, triangle t with its first point at x = t.
vtkSmartPointer<vtkPolyData> MakePiece(int count, double z)
{
  auto piece = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  for (int t = 0; t < count; ++t)
  {
    const vtkIdType first = points->InsertNextPoint(t, 0.0, z);
    points->InsertNextPoint(t + 1.0, 0.0, z);
    points->InsertNextPoint(t, 1.0, z);
    const vtkIdType ids[3] = { first, first + 1, first + 2 };
    polys->InsertNextCell(3, ids);
  }
  piece->SetPoints(points);
  piece->SetPolys(polys);
  return piece;
}

/// Marks the cells of `piece` from `first` on as duplicate ghost cells (another rank owns them).
void MarkGhosts(vtkPolyData* piece, vtkIdType first)
{
  vtkNew<vtkUnsignedCharArray> ghosts;
  ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
  ghosts->SetNumberOfValues(piece->GetNumberOfCells());
  for (vtkIdType c = 0; c < piece->GetNumberOfCells(); ++c)
  {
    ghosts->SetValue(c, c >= first ? vtkDataSetAttributes::DUPLICATECELL : 0);
  }
  piece->GetCellData()->AddArray(ghosts);
}

/// Restores the global controller a test replaced.
class GlobalControllerGuard
{
public:
  GlobalControllerGuard()
    : Saved(vtkMultiProcessController::GetGlobalController())
  {
  }
  ~GlobalControllerGuard() { vtkMultiProcessController::SetGlobalController(this->Saved); }

private:
  vtkMultiProcessController* Saved;
};

void ExpectSerial()
{
  EXPECT_EQ(dig::ProcessRank(), 0);
  EXPECT_EQ(dig::NumberOfProcesses(), 1);
  EXPECT_FALSE(dig::IsQuietEmptyRank());
  auto piece = MakePiece(3, 0.0);
  vtkSmartPointer<vtkPolyData> whole = dig::GatherPolyData(piece);
  EXPECT_EQ(whole.Get(), piece.Get()) << "one process: the piece itself, no copy";
  EXPECT_EQ(dig::GatherPolyData(nullptr).Get(), nullptr);
  MarkGhosts(piece, 2);
  EXPECT_EQ(dig::GatherPolyData(piece).Get(), piece.Get()) << "one process: ghosts and all";
  EXPECT_EQ(piece->GetNumberOfPolys(), 3);

  vtkNew<vtkInformation> info;
  dig::RequestMeshPiece(info);
  EXPECT_EQ(info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()), 0);
  EXPECT_EQ(info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()), 1);
  EXPECT_EQ(info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS()), 0);
  dig::RequestMeshPiece(nullptr); // no input information: nothing to do, no crash
}

bool RunningUnderMPI()
{
  return vtkMPIController::SafeDownCast(vtkMultiProcessController::GetGlobalController()) !=
    nullptr;
}

} // namespace

TEST(ParallelGather, WithoutController)
{
  GlobalControllerGuard guard;
  vtkMultiProcessController::SetGlobalController(nullptr);
  ExpectSerial();
}

TEST(ParallelGather, DummyController)
{
  if (RunningUnderMPI())
  {
    GTEST_SKIP() << "checked in the serial run";
  }
  GlobalControllerGuard guard;
  vtkNew<vtkDummyController> controller;
  vtkMultiProcessController::SetGlobalController(controller);
  ExpectSerial();
}

TEST(ParallelGather, RanksAndPieceRequest)
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (!RunningUnderMPI())
  {
    GTEST_SKIP() << "needs --mpi";
  }
  const int rank = controller->GetLocalProcessId();
  const int size = controller->GetNumberOfProcesses();
  EXPECT_EQ(dig::ProcessRank(), rank);
  EXPECT_EQ(dig::NumberOfProcesses(), size);
  EXPECT_EQ(dig::IsQuietEmptyRank(), size > 1 && rank > 0);
  vtkNew<vtkInformation> info;
  dig::RequestMeshPiece(info);
  EXPECT_EQ(info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()), rank);
  EXPECT_EQ(info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()), size);
}

TEST(ParallelGather, AllPiecesInRankOrderOnEveryRank)
{
  if (!RunningUnderMPI())
  {
    GTEST_SKIP() << "needs --mpi";
  }
  const int rank = dig::ProcessRank();
  const int size = dig::NumberOfProcesses();
  // rank r: r + 1 triangles at z = r
  auto piece = MakePiece(rank + 1, double(rank));
  vtkSmartPointer<vtkPolyData> whole = dig::GatherPolyData(piece);
  ASSERT_NE(whole.Get(), nullptr);
  if (size == 1)
  {
    EXPECT_EQ(whole.Get(), piece.Get());
    return;
  }
  EXPECT_NE(whole.Get(), piece.Get());
  const vtkIdType expected = vtkIdType(size) * (size + 1) / 2;
  ASSERT_EQ(whole->GetNumberOfPolys(), expected);
  EXPECT_EQ(whole->GetNumberOfPoints(), 3 * expected);
  EXPECT_EQ(whole->GetPoints()->GetDataType(), VTK_DOUBLE);
  // cells in rank order, each piece's order kept: rank r's triangle t is at (t, 0, r)
  vtkIdType cell = 0;
  for (int r = 0; r < size; ++r)
  {
    for (int t = 0; t <= r; ++t, ++cell)
    {
      vtkIdType npts;
      const vtkIdType* ids;
      whole->GetCellPoints(cell, npts, ids);
      ASSERT_EQ(npts, 3);
      double p[3];
      whole->GetPoint(ids[0], p);
      EXPECT_EQ(p[0], double(t)) << "cell " << cell;
      EXPECT_EQ(p[2], double(r)) << "cell " << cell;
    }
  }
}

TEST(ParallelGather, GhostCellsLeftOut)
{
  if (!RunningUnderMPI())
  {
    GTEST_SKIP() << "needs --mpi";
  }
  const int rank = dig::ProcessRank();
  const int size = dig::NumberOfProcesses();
  // rank r owns r + 1 triangles and holds 2 more as ghosts
  auto piece = MakePiece(rank + 3, double(rank));
  MarkGhosts(piece, rank + 1);
  vtkSmartPointer<vtkPolyData> whole = dig::GatherPolyData(piece);
  ASSERT_NE(whole.Get(), nullptr);
  EXPECT_EQ(piece->GetNumberOfPolys(), rank + 3) << "the input piece is not modified";
  const vtkIdType expected = size == 1 ? 3 : vtkIdType(size) * (size + 1) / 2;
  ASSERT_EQ(whole->GetNumberOfPolys(), expected);
  vtkIdType cell = 0;
  for (int r = 0; r < size && size > 1; ++r)
  {
    for (int t = 0; t <= r; ++t, ++cell)
    {
      vtkIdType npts;
      const vtkIdType* ids;
      whole->GetCellPoints(cell, npts, ids);
      double p[3];
      whole->GetPoint(ids[0], p);
      EXPECT_EQ(p[0], double(t)) << "cell " << cell;
      EXPECT_EQ(p[2], double(r)) << "cell " << cell;
    }
  }
}

TEST(ParallelGather, EmptyAndMissingPieces)
{
  if (!RunningUnderMPI())
  {
    GTEST_SKIP() << "needs --mpi";
  }
  const int rank = dig::ProcessRank();
  // Only rank 0 holds data, as after a serial reader; the other ranks pass null.
  auto piece = MakePiece(4, 0.5);
  vtkSmartPointer<vtkPolyData> whole = dig::GatherPolyData(rank == 0 ? piece.Get() : nullptr);
  ASSERT_NE(whole.Get(), nullptr);
  EXPECT_EQ(whole->GetNumberOfPolys(), 4);
  EXPECT_EQ(whole->GetNumberOfPoints(), 12);
  // Nobody holds data: an empty mesh everywhere, not null.
  vtkNew<vtkPolyData> empty;
  vtkSmartPointer<vtkPolyData> none = dig::GatherPolyData(empty);
  ASSERT_NE(none.Get(), nullptr);
  EXPECT_EQ(none->GetNumberOfPoints(), 0);
  EXPECT_EQ(none->GetNumberOfCells(), 0);
}

int main(int argc, char** argv)
{
  bool mpi = false;
  for (int i = 1; i < argc; ++i)
  {
    mpi = mpi || std::strcmp(argv[i], "--mpi") == 0;
  }
  vtkSmartPointer<vtkMPIController> controller;
  if (mpi)
  {
    controller = vtkSmartPointer<vtkMPIController>::New();
    controller->Initialize(&argc, &argv);
    vtkMultiProcessController::SetGlobalController(controller);
  }
  ::testing::InitGoogleTest(&argc, argv);
  int failed = RUN_ALL_TESTS() != 0 ? 1 : 0;
  if (controller)
  {
    // every rank's verdict counts
    int anyFailed = 0;
    controller->AllReduce(&failed, &anyFailed, 1, vtkCommunicator::MAX_OP);
    failed = anyFailed;
    vtkMultiProcessController::SetGlobalController(nullptr);
    controller->Finalize();
  }
  return failed;
}
