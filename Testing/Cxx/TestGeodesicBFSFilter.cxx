// SPDX-License-Identifier: BSD-3-Clause
// vtkGeodesicBFS on a repaired torus: the automatic seed, seed points and voxels, the naive-only
// domain, the cut-off, the field data and the errors.
#include "digMeshInput.h"
#include "digNames.h"
#include "digPipelineHelpers.h"
#include "digTestErrors.h"
#include "digTestGeodesicBFS.h"
#include "digTestMeshes.h"
#include "digVoxelDataIO.h"
#include "vtkGeodesicBFS.h"
#include "vtkVoxelTopology.h"

#include <vtkCellData.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <set>
#include <string>
#include <vector>

namespace
{
// The GeodesicBFS test support (digTestGeodesicBFS.h) by its own names.
using namespace digtest;
} // namespace

// =============================================================================================
// Filter behaviour
// =============================================================================================

namespace
{
struct TorusFixture : VoxelImage
{
  explicit TorusFixture(vtkSmartPointer<vtkPolyData> mesh)
    : VoxelImage(Voxelize(mesh, 64))
    , Mesh(mesh)
  {
  }
  vtkSmartPointer<vtkPolyData> Mesh;
};

const TorusFixture& Torus()
{
  static const TorusFixture fixture(digtest::Rotate(digtest::MakeTorus(), 5));
  return fixture;
}
} // namespace

TEST(GeodesicBFSFilter, AutomaticSeedIsTheFirstVoxelInCellOrder)
{
  const TorusFixture& t = Torus();
  vtkSmartPointer<vtkImageData> output = RunBFS(t.Image);
  vtkIntArray* distance = DistanceArray(output);
  ASSERT_NE(distance, nullptr);
  // The first non-empty cell of the image.
  auto* labels = vtkUnsignedCharArray::SafeDownCast(t.Image->GetCellData()->GetArray("VoxelLabel"));
  vtkIdType first = 0;
  while (labels->GetValue(first) == 0)
  {
    ++first;
  }
  EXPECT_EQ(distance->GetValue(first), 0);
  EXPECT_EQ(first, t.Voxels.Cells.front());
  EXPECT_EQ(SeedVoxelsOf(output), std::vector<Coord>{ t.Voxels.Coords.front() });
  // The cell's centre is the seed voxel's lattice point over xi.
  double bounds[6];
  t.Image->GetCellBounds(first, bounds);
  for (int a = 0; a < 3; ++a)
  {
    EXPECT_NEAR((bounds[2 * a] + bounds[2 * a + 1]) / 2 * t.Xi, t.Voxels.Coords.front()[a], 1e-9);
  }
  // The input arrays pass through; empty cells are -1.
  EXPECT_NE(output->GetCellData()->GetArray("VoxelLabel"), nullptr);
  EXPECT_NE(output->GetCellData()->GetArray("TriangleId"), nullptr);
  EXPECT_EQ(dig::GetFieldValue(output, dig::names::ScaleFactor, 0), t.Xi);
  for (vtkIdType cell = 0; cell < output->GetNumberOfCells(); ++cell)
  {
    if (labels->GetValue(cell) == 0)
    {
      ASSERT_EQ(distance->GetValue(cell), -1);
    }
  }
  ExpectMatchesReference(output, t.Voxels, t.Domain,
    ReferenceBFS(t.Domain, { t.Voxels.Coords.front() }, 26), "automatic");
}

TEST(GeodesicBFSFilter, SeedPointOnTheSurface)
{
  const TorusFixture& t = Torus();
  for (vtkIdType id : { vtkIdType(7), vtkIdType(901), t.Mesh->GetNumberOfPoints() - 1 })
  {
    double p[3];
    t.Mesh->GetPoint(id, p);
    double offset = 0;
    const Coord expected = NearestVoxelBruteForce(t.Voxels, t.Domain, p, t.Xi, &offset);
    EXPECT_LE(offset, 1.0) << "a mesh vertex is within a voxel of the voxel set";
    vtkNew<digtest::MessageCapture> capture;
    vtkSmartPointer<vtkImageData> output = RunBFS(
      t.Image,
      [&](vtkGeodesicBFS* f) {
        f->SetSeedMode(vtkGeodesicBFS::POINT);
        f->SetSeedPoint(p);
      },
      capture);
    EXPECT_TRUE(capture->Errors.empty()) << capture->Errors;
    EXPECT_EQ(SeedVoxelsOf(output), std::vector<Coord>{ expected });
    const vtkIdType cell = t.Voxels.CellOf.at(expected);
    EXPECT_EQ(DistanceArray(output)->GetValue(cell), 0);
    ExpectMatchesReference(
      output, t.Voxels, t.Domain, ReferenceBFS(t.Domain, { expected }, 26), "seed point");
  }
}

TEST(GeodesicBFSFilter, SeedPointFarFromTheSurfaceIsAnError)
{
  const TorusFixture& t = Torus();
  // The torus' centre is a hole (0.6 world units, about 14 voxels, from the surface), and a
  // point far outside.
  for (const auto& p : std::vector<std::array<double, 3>>{ { 0, 0, 0 }, { 50, -20, 7 } })
  {
    vtkNew<digtest::MessageCapture> capture;
    vtkSmartPointer<vtkImageData> output = RunBFS(
      t.Image,
      [&](vtkGeodesicBFS* f) {
        f->SetSeedMode(vtkGeodesicBFS::POINT);
        f->SetSeedPoint(p[0], p[1], p[2]);
      },
      capture);
    EXPECT_NE(capture->Errors.find("SeedTolerance"), std::string::npos) << capture->Errors;
    EXPECT_NE(capture->Errors.find("place it on the surface"), std::string::npos)
      << capture->Errors;
    EXPECT_EQ(output->GetNumberOfCells(), 0);
    EXPECT_EQ(DistanceArray(output), nullptr);
  }
  // The same through the Seeds input: one bad point spoils the run.
  vtkNew<digtest::MessageCapture> capture;
  double good[3];
  t.Mesh->GetPoint(0, good);
  vtkSmartPointer<vtkPolyData> cloud =
    PointCloud({ { good[0], good[1], good[2] }, { 50, 50, 50 } });
  vtkSmartPointer<vtkImageData> output = RunBFS(
    t.Image, [&](vtkGeodesicBFS* f) { f->SetSeedsData(cloud); }, capture);
  EXPECT_NE(capture->Errors.find("SeedTolerance"), std::string::npos) << capture->Errors;
  EXPECT_EQ(output->GetNumberOfCells(), 0);
  // A larger tolerance accepts a point a few voxels off the surface.
  double near[3];
  t.Mesh->GetPoint(0, near);
  double off = 0;
  const Coord at = NearestVoxelBruteForce(t.Voxels, t.Domain, near, t.Xi);
  const double shifted[3] = { (at[0] + 2.6) / t.Xi, (at[1] + 2.6) / t.Xi, at[2] / t.Xi };
  NearestVoxelBruteForce(t.Voxels, t.Domain, shifted, t.Xi, &off);
  for (double tolerance : { off - 0.01, off + 0.01 })
  {
    capture->Clear();
    output = RunBFS(
      t.Image,
      [&](vtkGeodesicBFS* f) {
        f->SetSeedMode(vtkGeodesicBFS::POINT);
        f->SetSeedPoint(shifted[0], shifted[1], shifted[2]);
        f->SetSeedTolerance(tolerance);
      },
      capture);
    if (tolerance < off)
    {
      EXPECT_NE(capture->Errors.find("SeedTolerance"), std::string::npos) << tolerance;
      EXPECT_EQ(output->GetNumberOfCells(), 0);
    }
    else
    {
      EXPECT_TRUE(capture->Errors.empty()) << capture->Errors;
      EXPECT_EQ(SeedVoxelsOf(output),
        std::vector<Coord>{ NearestVoxelBruteForce(t.Voxels, t.Domain, shifted, t.Xi) });
    }
  }
  // The largest tolerance the filter accepts takes any point to its nearest voxel, promptly.
  const double far[3] = { 50, -20, 7 };
  capture->Clear();
  output = RunBFS(
    t.Image,
    [&](vtkGeodesicBFS* f) {
      f->SetSeedMode(vtkGeodesicBFS::POINT);
      f->SetSeedPoint(far[0], far[1], far[2]);
      f->SetSeedTolerance(1.0e6);
    },
    capture);
  EXPECT_TRUE(capture->Errors.empty()) << capture->Errors;
  EXPECT_EQ(SeedVoxelsOf(output),
    std::vector<Coord>{ NearestVoxelBruteForce(t.Voxels, t.Domain, far, t.Xi) });
}

TEST(GeodesicBFSFilter, SeedVoxelOutsideTheDomainIsAnError)
{
  const TorusFixture& t = Torus();
  // An empty cell inside the image, and a voxel outside the image.
  Coord empty = t.Voxels.Coords.front();
  empty[0] -= 1;
  ASSERT_FALSE(t.Domain.count(empty));
  for (const Coord& c : { empty, Coord{ -5000, 2, 3 } })
  {
    vtkNew<digtest::MessageCapture> capture;
    vtkSmartPointer<vtkImageData> output = RunBFS(
      t.Image,
      [&](vtkGeodesicBFS* f) {
        f->SetSeedMode(vtkGeodesicBFS::VOXEL);
        f->SetSeedVoxel(c[0], c[1], c[2]);
      },
      capture);
    EXPECT_NE(capture->Errors.find("is not a domain voxel"), std::string::npos) << capture->Errors;
    EXPECT_EQ(output->GetNumberOfCells(), 0);
  }
}

TEST(GeodesicBFSFilter, BadConnectivityIsAnError)
{
  const TorusFixture& t = Torus();
  for (int connectivity : { 7, 0, -26 })
  {
    vtkNew<digtest::MessageCapture> capture;
    vtkSmartPointer<vtkImageData> output = RunBFS(
      t.Image, [&](vtkGeodesicBFS* f) { f->SetConnectivity(connectivity); }, capture);
    EXPECT_NE(capture->Errors.find("Connectivity must be 6, 18 or 26"), std::string::npos)
      << capture->Errors;
    EXPECT_EQ(output->GetNumberOfCells(), 0);
  }
}

TEST(GeodesicBFSFilter, InputWithoutScaleFactorIsAnError)
{
  vtkNew<vtkImageData> plain;
  plain->SetDimensions(5, 5, 5);
  vtkNew<vtkUnsignedCharArray> labels;
  labels->SetName("VoxelLabel");
  labels->SetNumberOfValues(plain->GetNumberOfCells());
  labels->Fill(1);
  plain->GetCellData()->AddArray(labels);
  vtkNew<digtest::MessageCapture> capture;
  vtkSmartPointer<vtkImageData> output = RunBFS(plain, {}, capture);
  EXPECT_NE(capture->Errors.find("ScaleFactor"), std::string::npos) << capture->Errors;
  EXPECT_EQ(output->GetNumberOfCells(), 0);
  // An image with no voxels at all.
  capture->Clear();
  vtkNew<vtkImageData> blank;
  blank->SetDimensions(3, 3, 3);
  dig::SetFieldValue(blank, dig::names::ScaleFactor, 2.0);
  vtkNew<vtkUnsignedCharArray> zeros;
  zeros->SetName("VoxelLabel");
  zeros->SetNumberOfValues(blank->GetNumberOfCells());
  zeros->Fill(0);
  blank->GetCellData()->AddArray(zeros);
  output = RunBFS(blank, {}, capture);
  EXPECT_NE(capture->Errors.find("no voxels in the domain"), std::string::npos) << capture->Errors;
  EXPECT_EQ(output->GetNumberOfCells(), 0);
}

TEST(GeodesicBFSFilter, MaximumDistanceCutsOffAndKeepsTheRest)
{
  const TorusFixture& t = Torus();
  for (int connectivity : { 6, 26 })
  {
    vtkSmartPointer<vtkImageData> uncut =
      RunBFS(t.Image, [&](vtkGeodesicBFS* f) { f->SetConnectivity(connectivity); });
    const int maximum = int(dig::GetFieldValue(uncut, "LargestGeodesicDistance", -1));
    ASSERT_GT(maximum, 10);
    for (int cut : { 0, 1, maximum / 3, maximum - 1, maximum, maximum + 5 })
    {
      SCOPED_TRACE(
        "connectivity " + std::to_string(connectivity) + " cut-off " + std::to_string(cut));
      vtkSmartPointer<vtkImageData> output = RunBFS(t.Image, [&](vtkGeodesicBFS* f) {
        f->SetConnectivity(connectivity);
        f->SetMaximumDistance(cut);
      });
      vtkIntArray* a = DistanceArray(uncut);
      vtkIntArray* b = DistanceArray(output);
      ASSERT_NE(b, nullptr);
      std::size_t reached = 0;
      int largest = -1;
      for (vtkIdType cell = 0; cell < a->GetNumberOfTuples(); ++cell)
      {
        const int full = a->GetValue(cell);
        const int got = b->GetValue(cell);
        ASSERT_EQ(got, full <= cut ? full : -1) << "cell " << cell;
        reached += got >= 0;
        largest = std::max(largest, got);
      }
      EXPECT_EQ(largest, std::min(cut, maximum));
      EXPECT_EQ(dig::GetFieldValue(output, "LargestGeodesicDistance", -2), largest);
      EXPECT_EQ(dig::GetFieldValue(output, "NumberOfReachedVoxels", -2), double(reached));
      EXPECT_EQ(dig::GetFieldValue(output, "NumberOfUnreachedVoxels", -2),
        double(t.Domain.size() - reached));
      ExpectBFSInvariants(output, t.Voxels, t.Domain, connectivity, false, "cut-off");
    }
  }
}

TEST(GeodesicBFSFilter, NaiveOnlyDomainIgnoresSteinerVoxels)
{
  const TorusFixture& t = Torus();
  const std::set<Coord> naive = t.Voxels.Domain(true);
  ASSERT_LT(naive.size(), t.Domain.size()) << "the repaired torus has Steiner voxels";
  // First naive voxel in cell order: the automatic seed of the naive domain.
  Coord firstNaive{};
  Coord aSteiner{};
  bool haveSteiner = false;
  for (std::size_t i = 0; i < t.Voxels.Coords.size(); ++i)
  {
    if (t.Voxels.Labels[i] == dig::SteinerLabel && !haveSteiner)
    {
      aSteiner = t.Voxels.Coords[i];
      haveSteiner = true;
    }
  }
  firstNaive = *std::find_if(t.Voxels.Coords.begin(), t.Voxels.Coords.end(),
    [&](const Coord& c) { return naive.count(c) > 0; });
  for (int connectivity : { 18, 26 })
  {
    vtkSmartPointer<vtkImageData> output = RunBFS(t.Image, [&](vtkGeodesicBFS* f) {
      f->SetDomain(vtkVoxelTopology::NAIVE_ONLY);
      f->SetConnectivity(connectivity);
    });
    vtkIntArray* distance = DistanceArray(output);
    ASSERT_NE(distance, nullptr);
    for (std::size_t i = 0; i < t.Voxels.Coords.size(); ++i)
    {
      if (t.Voxels.Labels[i] == dig::SteinerLabel)
      {
        ASSERT_EQ(distance->GetValue(t.Voxels.Cells[i]), -1);
      }
    }
    EXPECT_EQ(SeedVoxelsOf(output), std::vector<Coord>{ firstNaive });
    ExpectMatchesReference(
      output, t.Voxels, naive, ReferenceBFS(naive, { firstNaive }, connectivity), "naive only");
    ExpectBFSInvariants(output, t.Voxels, naive, connectivity, true, "naive only");
  }
  // A Steiner voxel is not a seed of the naive domain, but is one of the full domain.
  ASSERT_TRUE(haveSteiner);
  vtkNew<digtest::MessageCapture> capture;
  vtkSmartPointer<vtkImageData> output = RunBFS(
    t.Image,
    [&](vtkGeodesicBFS* f) {
      f->SetDomain(vtkVoxelTopology::NAIVE_ONLY);
      f->SetSeedMode(vtkGeodesicBFS::VOXEL);
      f->SetSeedVoxel(aSteiner[0], aSteiner[1], aSteiner[2]);
    },
    capture);
  EXPECT_NE(capture->Errors.find("is not a domain voxel"), std::string::npos) << capture->Errors;
  capture->Clear();
  output = RunBFS(
    t.Image,
    [&](vtkGeodesicBFS* f) {
      f->SetSeedMode(vtkGeodesicBFS::VOXEL);
      f->SetSeedVoxel(aSteiner[0], aSteiner[1], aSteiner[2]);
    },
    capture);
  EXPECT_TRUE(capture->Errors.empty()) << capture->Errors;
  EXPECT_EQ(DistanceArray(output)->GetValue(t.Voxels.CellOf.at(aSteiner)), 0);
}

TEST(GeodesicBFSFilter, EmptySeedsInputFallsBackToSeedMode)
{
  const TorusFixture& t = Torus();
  vtkNew<vtkPolyData> none;
  vtkSmartPointer<vtkImageData> output =
    RunBFS(t.Image, [&](vtkGeodesicBFS* f) { f->SetSeedsData(none); });
  EXPECT_EQ(SeedVoxelsOf(output), std::vector<Coord>{ t.Voxels.Coords.front() });
}
