// SPDX-License-Identifier: BSD-3-Clause
// vtkObjectSurface / dig::ObjectSurfaceExtractor: the surface voxels of objects in volumes and
// the topology of surface and solid, against brute force (std::set surface, thin voxels, cube
// elements, BFS components: digTestVolumes.h, digTestTopology.h) on volumes of known topology;
// the relation chi(surface) = 2 chi(solid) where the surface is a union of closed shells, and
// its refusal where it is not; the lattice rule, resampling, array selection, memory limit, bad
// input, and GeodesicBFS / DIGExtract / VoxelTopology downstream.
#include "digObjectSurface.h"
#include "digPipelineHelpers.h"
#include "digTestChain.h"
#include "digTestErrors.h"
#include "digTestMeshes.h"
#include "digTestTopology.h"
#include "digTestVolumes.h"
#include "digVoxelDataIO.h"
#include "digVoxelSet.h"
#include "digVoxelTopology.h"
#include "vtkGeodesicBFS.h"
#include "vtkObjectSurface.h"
#include "vtkVoxelTopology.h"

#include <vtkCallbackCommand.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkOutputWindow.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLImageDataReader.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <iterator>
#include <random>
#include <set>

namespace
{

using digtest::LabelVolume;
using digtest::LatticePoint;

long long Value(vtkTable* table, const char* column)
{
  EXPECT_NE(table->GetColumnByName(column), nullptr) << column;
  return table->GetValueByName(0, column).ToLongLong();
}

std::string Text(vtkTable* table, const char* column)
{
  return table->GetValueByName(0, column).ToString();
}

/// Runs the filter on `image`; `configure` sets its properties.
struct SurfaceRun
{
  vtkNew<vtkObjectSurface> Filter;
  vtkNew<digtest::MessageCapture> Messages;
  dig::VoxelSet Voxels;
  double Xi = 0.0;

  template <typename Configure>
  SurfaceRun(vtkImageData* image, Configure configure)
  {
    this->Messages->Watch(this->Filter);
    this->Filter->SetInputData(image);
    configure(this->Filter.Get());
    this->Filter->Update();
    std::string error;
    if (this->Filter->GetOutput()->GetNumberOfPoints() > 0)
    {
      EXPECT_TRUE(dig::ReadVoxelSet(this->Filter->GetOutput(), this->Voxels, this->Xi, error))
        << error;
    }
  }
  explicit SurfaceRun(vtkImageData* image)
    : SurfaceRun(image, [](vtkObjectSurface*) {})
  {
  }
  vtkTable* Table() { return this->Filter->GetTopology(); }
};

std::vector<LatticePoint> Sorted(std::vector<LatticePoint> points)
{
  std::sort(points.begin(), points.end());
  return points;
}

std::vector<LatticePoint> PointsOf(
  const dig::VoxelSet& voxels, const LatticePoint& shift = { 0, 0, 0 })
{
  std::vector<LatticePoint> points = digtest::PointsOf(voxels);
  for (LatticePoint& p : points)
  {
    for (int a = 0; a < 3; ++a)
    {
      p[a] -= shift[a];
    }
  }
  return Sorted(points);
}

/// What brute force says about the object `object` (index points).
struct Oracle
{
  std::vector<LatticePoint> Surface;
  digtest::BruteForceTopologyResult SurfaceTopology, SolidTopology;
  std::size_t ThinVoxels = 0;
  std::size_t Critical = 0;
  explicit Oracle(const std::vector<LatticePoint>& object)
    : Surface(Sorted(digtest::BruteForceSurface(object)))
    , SurfaceTopology(digtest::BruteForceTopology(this->Surface))
    , SolidTopology(digtest::BruteForceTopology(object))
    , ThinVoxels(digtest::BruteForceThinVoxels(object))
    , Critical(digtest::BruteForceCriticalConfigurations(object))
  {
  }
  bool ClosedShells() const
  {
    return this->SurfaceTopology.B0 == this->SurfaceTopology.B2 &&
      this->SurfaceTopology.B1 % 2 == 0;
  }
  bool Relation() const
  {
    return this->ClosedShells() &&
      this->SurfaceTopology.B0 == this->SolidTopology.B0 + this->SolidTopology.B2 &&
      this->SurfaceTopology.EulerCharacteristic == 2 * this->SolidTopology.EulerCharacteristic;
  }
};

/// The filter's surface and table equal brute force on `volume` (spacing 1, origin 0: the
/// lattice is the index grid).
void ExpectBruteForce(SurfaceRun& run, const Oracle& oracle)
{
  vtkTable* t = run.Table();
  ASSERT_EQ(t->GetNumberOfRows(), 1);
  EXPECT_EQ(PointsOf(run.Voxels), oracle.Surface);
  EXPECT_EQ(Value(t, "NumberOfVoxels"), (long long)oracle.Surface.size());
  EXPECT_EQ(Value(t, "EulerCharacteristic"), oracle.SurfaceTopology.EulerCharacteristic);
  EXPECT_EQ(Value(t, "B0"), oracle.SurfaceTopology.B0);
  EXPECT_EQ(Value(t, "B1"), oracle.SurfaceTopology.B1);
  EXPECT_EQ(Value(t, "B2"), oracle.SurfaceTopology.B2);
  EXPECT_EQ(Value(t, "ComplementComponents"), oracle.SurfaceTopology.ComplementComponents);
  EXPECT_EQ(Value(t, "SolidEulerCharacteristic"), oracle.SolidTopology.EulerCharacteristic);
  EXPECT_EQ(Value(t, "SolidB0"), oracle.SolidTopology.B0);
  EXPECT_EQ(Value(t, "SolidB1"), oracle.SolidTopology.B1);
  EXPECT_EQ(Value(t, "SolidB2"), oracle.SolidTopology.B2);
  EXPECT_EQ(Value(t, "ThinVoxels"), (long long)oracle.ThinVoxels);
  // The verdict follows from those counts.
  const bool shell = oracle.Relation();
  EXPECT_EQ(Value(t, "IsSeparating"), shell ? 1 : 0) << Text(t, "GenusNote");
  EXPECT_EQ(Value(t, "Genus"), shell ? oracle.SurfaceTopology.B1 / 2 : -1) << Text(t, "GenusNote");
}

void Print(const std::string& name, vtkTable* t)
{
  std::cout << name << ": surface " << Value(t, "NumberOfVoxels") << " voxels chi "
            << Value(t, "EulerCharacteristic") << " B " << Value(t, "B0") << " " << Value(t, "B1")
            << " " << Value(t, "B2") << " genus " << Value(t, "Genus") << " separating "
            << Value(t, "IsSeparating") << "; solid " << Value(t, "SolidVoxels") << " voxels chi "
            << Value(t, "SolidEulerCharacteristic") << " B " << Value(t, "SolidB0") << " "
            << Value(t, "SolidB1") << " " << Value(t, "SolidB2") << "; thin "
            << Value(t, "ThinVoxels") << "\n  " << Text(t, "GenusNote") << "\n";
}

vtkSmartPointer<vtkImageData> UnitImage(const LabelVolume& volume, bool cellData = false)
{
  return digtest::ToImage(volume, { { 1.0, 1.0, 1.0 } }, { { 0.0, 0.0, 0.0 } }, cellData);
}

// --- Solids of known topology ---------------------------------------------------------------

struct KnownSolid
{
  const char* Name;
  LabelVolume Volume;
  long long SolidB0, SolidB1, SolidB2;
  bool Shell; ///< the surface voxels are a separating shell (no thin part, no touching)
};

std::vector<KnownSolid> KnownSolids()
{
  return {
    { "solid torus", digtest::SolidTorus(9.0, 3.5), 1, 1, 0, true },
    { "genus-3 plate", digtest::Genus3Plate(), 1, 3, 0, true },
    { "ball with a cavity", digtest::BallWithCavity(9.0, 4.5), 1, 0, 1, true },
    { "two separate balls", digtest::TwoBalls(5.0, { { 13, 0, 0 } }), 2, 0, 0, true },
    { "two balls sharing a face", digtest::TwoBalls(5.0, { { 11, 0, 0 } }), 1, 0, 0, false },
    { "two balls sharing an edge", digtest::TwoBalls(5.0, { { 11, 1, 0 } }), 1, 0, 0, false },
    { "two balls sharing a corner", digtest::TwoBalls(5.0, { { 11, 1, 1 } }), 1, 0, 0, false },
    { "two overlapping balls", digtest::TwoBalls(5.0, { { 8, 0, 0 } }), 1, 0, 0, true },
    { "one-voxel sheet", digtest::Sheet(12), 1, 0, 0, false },
    { "box with a one-voxel handle", digtest::BoxWithThinHandle(), 1, 1, 0, false },
  };
}

TEST(ObjectSurface, KnownSolidsAgainstBruteForce)
{
  for (const KnownSolid& solid : KnownSolids())
  {
    SCOPED_TRACE(solid.Name);
    const Oracle oracle(solid.Volume.Points(1));
    // The volumes are what their names say (independently of the filter).
    ASSERT_EQ(oracle.SolidTopology.B0, solid.SolidB0);
    ASSERT_EQ(oracle.SolidTopology.B1, solid.SolidB1);
    ASSERT_EQ(oracle.SolidTopology.B2, solid.SolidB2);
    auto image = UnitImage(solid.Volume);
    SurfaceRun run(image);
    EXPECT_TRUE(run.Messages->Errors.empty()) << run.Messages->Errors;
    ExpectBruteForce(run, oracle);
    Print(solid.Name, run.Table());
    vtkTable* t = run.Table();
    EXPECT_EQ(Value(t, "IsSeparating"), solid.Shell ? 1 : 0);
    if (solid.Shell)
    {
      // The relation, exactly: one shell per component and cavity, chi doubled, genera equal.
      EXPECT_EQ(Value(t, "B0"), solid.SolidB0 + solid.SolidB2);
      EXPECT_EQ(Value(t, "EulerCharacteristic"), 2 * Value(t, "SolidEulerCharacteristic"));
      EXPECT_EQ(Value(t, "Genus"), solid.SolidB1);
      EXPECT_EQ(Value(t, "ThinVoxels"), 0);
    }
    else
    {
      EXPECT_EQ(Value(t, "Genus"), -1);
      EXPECT_FALSE(Text(t, "GenusNote").empty());
    }
  }
}

TEST(ObjectSurface, TheFailuresSayWhy)
{
  {
    SurfaceRun run(UnitImage(digtest::Sheet(12)));
    EXPECT_EQ(Value(run.Table(), "ThinVoxels"), 144);
    EXPECT_NE(Text(run.Table(), "GenusNote").find("under 3 voxels thick"), std::string::npos);
  }
  {
    SurfaceRun run(UnitImage(digtest::BoxWithThinHandle()));
    EXPECT_GT(Value(run.Table(), "ThinVoxels"), 0);
    EXPECT_EQ(Value(run.Table(), "SolidB1"), 1);
    EXPECT_NE(Text(run.Table(), "GenusNote").find("genus unknown"), std::string::npos);
  }
  for (const std::array<int, 3>& offset : { std::array<int, 3>{ { 11, 0, 0 } },
         std::array<int, 3>{ { 11, 1, 0 } }, std::array<int, 3>{ { 11, 1, 1 } } })
  {
    SurfaceRun run(UnitImage(digtest::TwoBalls(5.0, offset)));
    vtkTable* t = run.Table();
    // One solid (26-adjacency), one surface component, but two inner sides: not closed shells.
    EXPECT_EQ(Value(t, "SolidB0"), 1);
    EXPECT_EQ(Value(t, "B0"), 1);
    EXPECT_EQ(Value(t, "B2"), 2);
    EXPECT_EQ(Value(t, "ThinVoxels"), 0);
    EXPECT_NE(Text(t, "GenusNote").find("touch"), std::string::npos) << Text(t, "GenusNote");
  }
}

/// Brute force: 6-components of the interior of `object` (its voxels whose 6 neighbors are in it).
long long InteriorComponents(const std::vector<LatticePoint>& object)
{
  const std::vector<LatticePoint> surface = digtest::BruteForceSurface(object);
  const std::set<LatticePoint> boundary(surface.begin(), surface.end());
  std::vector<LatticePoint> interior;
  std::copy_if(object.begin(), object.end(), std::back_inserter(interior),
    [&](const LatticePoint& p) { return !boundary.count(p); });
  return digtest::BruteForceComponents(interior, 6);
}

// Random solids: unions of random balls in a 22^3 box, some hollowed. Every count is compared
// with brute force, and B2(surface) = B2(solid) + the interior's 6-components always; how often
// the relation holds is measured, with thin voxels and non-well-composed configurations.
TEST(ObjectSurface, RandomSolidsAgainstBruteForce)
{
  std::mt19937 random(20261216u);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int cases = 0, relation = 0, thin = 0, relationThin = 0, wellComposedThick = 0,
      relationWellComposedThick = 0;
  for (int c = 0; c < 120; ++c)
  {
    SCOPED_TRACE(c);
    LabelVolume volume(22, 22, 22);
    const int balls = 1 + int(unit(random) * 5);
    std::vector<std::array<double, 4>> spheres;
    for (int b = 0; b < balls; ++b)
    {
      spheres.push_back({ { 4 + 14 * unit(random), 4 + 14 * unit(random), 4 + 14 * unit(random),
        (c % 3 == 0 ? 1.0 : 2.5) + 4.0 * unit(random) } });
    }
    const bool hollow = c % 4 == 1;
    volume.Paint(
      [&](double x, double y, double z) {
        bool in = false;
        for (const auto& s : spheres)
        {
          const double d2 =
            (x - s[0]) * (x - s[0]) + (y - s[1]) * (y - s[1]) + (z - s[2]) * (z - s[2]);
          in = in || d2 <= s[3] * s[3];
        }
        const double dc = (x - 11) * (x - 11) + (y - 11) * (y - 11) + (z - 11) * (z - 11);
        return in && !(hollow && dc < 6.0);
      },
      1);
    const std::vector<LatticePoint> object = volume.Points(1);
    if (object.empty())
    {
      continue;
    }
    ++cases;
    const Oracle oracle(object);
    SurfaceRun run(UnitImage(volume));
    ExpectBruteForce(run, oracle);
    EXPECT_EQ(oracle.SurfaceTopology.B2, oracle.SolidTopology.B2 + InteriorComponents(object));
    relation += oracle.Relation();
    thin += oracle.ThinVoxels > 0;
    relationThin += oracle.ThinVoxels > 0 && oracle.Relation();
    if (oracle.ThinVoxels == 0 && oracle.Critical == 0)
    {
      ++wellComposedThick;
      relationWellComposedThick += oracle.Relation();
    }
  }
  std::cout << "random solids: " << cases << " cases, the relation holds on " << relation << "; "
            << thin << " with thin voxels (the relation holds on " << relationThin << " of them); "
            << wellComposedThick << " thick and well-composed (the relation holds on "
            << relationWellComposedThick << ")\n";
  EXPECT_GT(relation, 30);
  EXPECT_GT(cases - relation, 10);
}

TEST(ObjectSurface, AgreesWithVoxelTopologyAndThreads)
{
  const LabelVolume volume = digtest::Genus3Plate();
  auto image = UnitImage(volume);
  std::vector<dig::VoxelKey> keysOneThread;
  std::vector<std::uint8_t> axesOneThread;
  for (int threads : { 1, 2 })
  {
    SCOPED_TRACE(threads);
    vtkSMPTools::Initialize(threads);
    SurfaceRun run(image);
    // VoxelTopology on the output reads the same counts as the filter's own (streamed) ones.
    vtkNew<vtkVoxelTopology> topology;
    topology->SetInputConnection(run.Filter->GetOutputPort(0));
    topology->Update();
    for (const char* column :
      { "NumberOfVoxels", "EulerCharacteristic", "B0", "B1", "B2", "ComplementComponents" })
    {
      EXPECT_EQ(Value(topology->GetOutput(), column), Value(run.Table(), column)) << column;
    }
    if (threads == 1)
    {
      keysOneThread = run.Voxels.Keys;
      axesOneThread = run.Voxels.Axes;
    }
    else
    {
      EXPECT_EQ(run.Voxels.Keys, keysOneThread);
      EXPECT_EQ(run.Voxels.Axes, axesOneThread);
    }
  }
  vtkSMPTools::Initialize(0);
}

// A tall volume (many slabs per thread) gives the same as brute force.
TEST(ObjectSurface, ManySlabs)
{
  LabelVolume volume(12, 12, 150);
  volume.Paint(
    [](double x, double y, double z) {
      const double r = 3.5 + 1.5 * std::sin(z / 7.0);
      return z >= 2 && z <= 147 && (x - 5.5) * (x - 5.5) + (y - 5.5) * (y - 5.5) <= r * r &&
        !(int(z) % 37 == 10 && x > 4 && x < 7 && y > 4 && y < 7);
    },
    1);
  const Oracle oracle(volume.Points(1));
  SurfaceRun run(UnitImage(volume));
  ExpectBruteForce(run, oracle);
}

// --- The voxels themselves --------------------------------------------------------------------

TEST(ObjectSurface, FunctionalAxisFollowsTheNormal)
{
  // A half-space x + 2y + 5z <= 60 in a box: the top face's voxels away from the box's sides
  // have normal (1, 2, 5): axis z. A half-space 4x + y + z <= 60: axis x. The sheet: axis z.
  for (int which = 0; which < 3; ++which)
  {
    SCOPED_TRACE(which);
    LabelVolume volume(24, 24, 24);
    volume.Paint(
      [&](double x, double y, double z) {
        const bool box = x >= 1 && y >= 1 && z >= 1 && x <= 22 && y <= 22 && z <= 22;
        if (which == 0)
        {
          return box && x + 2 * y + 5 * z <= 80;
        }
        if (which == 1)
        {
          return box && 4 * x + y + z <= 60;
        }
        return x >= 2 && y >= 2 && x <= 20 && y <= 20 && z == 10;
      },
      1);
    SurfaceRun run(UnitImage(volume));
    std::size_t checked = 0;
    for (std::size_t i = 0; i < run.Voxels.Size(); ++i)
    {
      const auto c = dig::UnpackVoxel(run.Voxels.Keys[i]);
      const bool awayFromSides =
        c[0] >= 4 && c[1] >= 4 && c[2] >= 4 && c[0] <= 19 && c[1] <= 19 && c[2] <= 19;
      if (!awayFromSides)
      {
        continue;
      }
      const int expected = which == 1 ? 0 : 2;
      EXPECT_EQ(int(run.Voxels.Axes[i]), expected) << c[0] << " " << c[1] << " " << c[2];
      ++checked;
    }
    EXPECT_GT(checked, 20u);
    for (std::size_t i = 0; i < run.Voxels.Size(); ++i)
    {
      EXPECT_EQ(run.Voxels.Labels[i], dig::NaiveLabel);
      EXPECT_EQ(run.Voxels.TriangleIds[i], -1);
    }
  }
}

// --- Lattice, association, resampling -----------------------------------------------------------

TEST(ObjectSurface, OffLatticeOriginIsTranslatedOntoTheLattice)
{
  const LabelVolume volume = digtest::SolidTorus(6.0, 2.5);
  const Oracle oracle(volume.Points(1));
  const double h = 0.5;
  // First voxel centre (10.13, -3.37, 0.2): nearest lattice points 20 h, -7 h, 0 h.
  for (bool cellData : { false, true })
  {
    SCOPED_TRACE(cellData);
    const std::array<double, 3> centre = { { 10.13, -3.37, 0.2 } };
    const std::array<double, 3> origin = cellData
      ? std::array<double, 3>{ { centre[0] - 0.5 * h, centre[1] - 0.5 * h, centre[2] - 0.5 * h } }
      : centre;
    auto image = digtest::ToImage(volume, { { h, h, h } }, origin, cellData);
    for (int outputType : { vtkObjectSurface::IMAGE, vtkObjectSurface::VOXEL_LIST })
    {
      SurfaceRun run(image, [&](vtkObjectSurface* f) { f->SetOutputType(outputType); });
      EXPECT_TRUE(run.Messages->Errors.empty()) << run.Messages->Errors;
      EXPECT_DOUBLE_EQ(run.Xi, 1.0 / h);
      EXPECT_EQ(PointsOf(run.Voxels, { 20, -7, 0 }), oracle.Surface);
      vtkDataArray* translation =
        run.Filter->GetOutput()->GetFieldData()->GetArray("LatticeTranslation");
      ASSERT_NE(translation, nullptr);
      EXPECT_NEAR(translation->GetComponent(0, 0), 10.0 - 10.13, 1e-12);
      EXPECT_NEAR(translation->GetComponent(0, 1), -3.5 + 3.37, 1e-12);
      EXPECT_NEAR(translation->GetComponent(0, 2), -0.2, 1e-12);
      // Every translation is under half a voxel.
      for (int a = 0; a < 3; ++a)
      {
        EXPECT_LE(std::abs(translation->GetComponent(0, a)), 0.5 * h);
      }
      if (auto* out = vtkImageData::SafeDownCast(run.Filter->GetOutput()))
      {
        // The suite's lattice rule: cell (i, j, k) centred at (i, j, k) h.
        int extent[6];
        out->GetExtent(extent);
        EXPECT_EQ(extent[0], 20);
        EXPECT_EQ(extent[2], -7);
        EXPECT_EQ(extent[4], 0);
        EXPECT_DOUBLE_EQ(out->GetOrigin()[0], -0.5 * h);
        EXPECT_DOUBLE_EQ(out->GetSpacing()[2], h);
        EXPECT_EQ(extent[1] - extent[0], volume.Dimensions[0]);
      }
      EXPECT_EQ(Value(run.Table(), "Genus"), 1);
    }
  }
}

TEST(ObjectSurface, PointAndCellArraysAreSelected)
{
  // Points carry a torus, cells (one fewer per axis) a ball: the selected array decides.
  const LabelVolume torus = digtest::SolidTorus(6.0, 2.5);
  auto image = UnitImage(torus);
  LabelVolume ball(torus.Dimensions[0] - 1, torus.Dimensions[1] - 1, torus.Dimensions[2] - 1);
  ball.Paint([&](double x, double y,
               double z) { return (x - 8) * (x - 8) + (y - 8) * (y - 8) + (z - 4) * (z - 4) <= 9; },
    7);
  vtkNew<vtkUnsignedCharArray> cells;
  cells->SetName("Ball");
  cells->SetNumberOfValues(vtkIdType(ball.Values.size()));
  std::copy(ball.Values.begin(), ball.Values.end(), cells->GetPointer(0));
  image->GetCellData()->AddArray(cells);
  {
    SurfaceRun run(image); // default: the active point scalars
    EXPECT_EQ(Value(run.Table(), "SolidB1"), 1);
  }
  {
    SurfaceRun run(image, [](vtkObjectSurface* f) {
      f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "Ball");
      f->SetSelectionModeToLabel();
      f->SetLabelValue(7);
    });
    EXPECT_TRUE(run.Messages->Errors.empty()) << run.Messages->Errors;
    const Oracle oracle(ball.Points(7));
    // Cell centres at index + 1/2 with origin 0: the lattice point of cell (i, j, k) is
    // round(i + 1/2) = i + 1 (half-way rounds up), a translation of -1/2.
    EXPECT_EQ(PointsOf(run.Voxels, { 1, 1, 1 }), oracle.Surface);
    EXPECT_EQ(Value(run.Table(), "SolidB1"), 0);
    EXPECT_EQ(Value(run.Table(), "Genus"), 0);
  }
}

/// Brute-force resampling of a label volume of spacing `s` to spacing h: nearest neighbor
/// (half-way rounds up) from the first sample on.
LabelVolume NearestResample(const LabelVolume& in, const std::array<double, 3>& s, double h)
{
  std::array<int, 3> dims;
  for (int a = 0; a < 3; ++a)
  {
    dims[a] = int(std::floor((in.Dimensions[a] - 1) * s[a] / h + 1e-9)) + 1;
  }
  LabelVolume out(dims[0], dims[1], dims[2]);
  for (int z = 0; z < dims[2]; ++z)
  {
    for (int y = 0; y < dims[1]; ++y)
    {
      for (int x = 0; x < dims[0]; ++x)
      {
        const int ix = int(std::floor(x * h / s[0] + 0.5)),
                  iy = int(std::floor(y * h / s[1] + 0.5)),
                  iz = int(std::floor(z * h / s[2] + 0.5));
        out.Set(x, y, z,
          in.Get(std::min(ix, in.Dimensions[0] - 1), std::min(iy, in.Dimensions[1] - 1),
            std::min(iz, in.Dimensions[2] - 1)));
      }
    }
  }
  return out;
}

class TextCapture : public vtkOutputWindow
{
public:
  static TextCapture* New() { return new TextCapture; }
  void DisplayText(const char* text) override { this->Text += text; }
  std::string Text;
};

TEST(ObjectSurface, AnisotropicLabelsAreResampledByNearestNeighbor)
{
  const LabelVolume volume = digtest::SolidTorus(7.0, 3.0);
  const std::array<double, 3> spacing = { { 0.62, 0.62, 1.33 } };
  auto image = digtest::ToImage(volume, spacing, { { 0.0, 0.0, 0.0 } });
  vtkNew<TextCapture> window;
  vtkSmartPointer<vtkOutputWindow> previous = vtkOutputWindow::GetInstance();
  vtkOutputWindow::SetInstance(window);
  SurfaceRun run(image, [](vtkObjectSurface* f) { f->SetSelectionModeToLabel(); });
  vtkOutputWindow::SetInstance(previous);
  const LabelVolume resampled = NearestResample(volume, spacing, 0.62);
  const Oracle oracle(resampled.Points(1));
  EXPECT_EQ(PointsOf(run.Voxels), oracle.Surface);
  EXPECT_DOUBLE_EQ(run.Filter->GetUsedSpacing(), 0.62);
  EXPECT_EQ(Value(run.Table(), "SolidB1"), oracle.SolidTopology.B1);
  Print("resampled torus", run.Table());
  EXPECT_EQ(Value(run.Table(), "Genus"), 1);
  // Nearest neighbor leaves sharp ridges (8 voxels here) whose topology is the solid's: the
  // note names them, the genus stands.
  EXPECT_EQ(Value(run.Table(), "ThinVoxels"), (long long)oracle.ThinVoxels);
  EXPECT_GT(oracle.ThinVoxels, 0u);
  EXPECT_NE(Text(run.Table(), "GenusNote").find("the solid's all the same"), std::string::npos);
  // What was done is printed, and kept in the table and the field data.
  EXPECT_NE(window->Text.find("resampled 25 x 25 x 11 voxels of spacing 0.62 x 0.62 x 1.33 to "
                              "25 x 25 x 22 of spacing 0.62 (nearest neighbor)"),
    std::string::npos)
    << window->Text;
  EXPECT_NE(Text(run.Table(), "Resampling").find("nearest neighbor"), std::string::npos);
  EXPECT_EQ(
    dig::GetFieldString(run.Filter->GetOutput(), "Resampling"), Text(run.Table(), "Resampling"));
  EXPECT_TRUE(run.Messages->Errors.empty() && run.Messages->Warnings.empty());
}

TEST(ObjectSurface, ScalarsAreInterpolatedThenThresholded)
{
  // A smooth field f = distance to a torus's core circle, sampled at spacing (1, 1, 2), then
  // resampled to 0.5 by trilinear interpolation and thresholded: compare with a brute-force
  // trilinear interpolation of the same samples.
  const std::array<int, 3> dims = { { 26, 24, 9 } };
  const std::array<double, 3> s = { { 1.0, 1.0, 2.0 } };
  auto field = [&](int x, int y, int z) {
    const double px = x * s[0] - 12.5, py = y * s[1] - 11.5, pz = z * s[2] - 8.0;
    return float(std::hypot(std::hypot(px, py) - 7.0, pz));
  };
  vtkNew<vtkImageData> image;
  image->SetDimensions(dims.data());
  image->SetSpacing(s.data());
  vtkNew<vtkFloatArray> values;
  values->SetName("Distance");
  for (int z = 0; z < dims[2]; ++z)
  {
    for (int y = 0; y < dims[1]; ++y)
    {
      for (int x = 0; x < dims[0]; ++x)
      {
        values->InsertNextValue(field(x, y, z));
      }
    }
  }
  image->GetPointData()->SetScalars(values);
  const double h = 0.5, lower = -1.0, upper = 3.2;
  SurfaceRun run(image, [&](vtkObjectSurface* f) {
    f->SetTargetSpacing(h);
    f->SetLowerThreshold(lower);
    f->SetUpperThreshold(upper);
  });
  std::array<int, 3> out;
  for (int a = 0; a < 3; ++a)
  {
    out[a] = int(std::floor((dims[a] - 1) * s[a] / h + 1e-9)) + 1;
  }
  LabelVolume expected(out[0], out[1], out[2]);
  for (int z = 0; z < out[2]; ++z)
  {
    for (int y = 0; y < out[1]; ++y)
    {
      for (int x = 0; x < out[0]; ++x)
      {
        const double t[3] = { x * h / s[0], y * h / s[1], z * h / s[2] };
        int i0[3];
        double f[3];
        for (int a = 0; a < 3; ++a)
        {
          i0[a] = std::min(int(std::floor(t[a])), dims[a] - 1);
          f[a] = t[a] - i0[a];
        }
        double v = 0.0;
        for (int k = 0; k < 8; ++k)
        {
          int c[3];
          double weight = 1.0;
          for (int a = 0; a < 3; ++a)
          {
            const int bit = (k >> a) & 1;
            c[a] = std::min(i0[a] + bit, dims[a] - 1);
            weight *= bit ? f[a] : 1.0 - f[a];
          }
          v += weight * field(c[0], c[1], c[2]);
        }
        expected.Set(x, y, z, v >= lower && v <= upper ? 1 : 0);
      }
    }
  }
  const Oracle oracle(expected.Points(1));
  EXPECT_EQ(PointsOf(run.Voxels), oracle.Surface);
  EXPECT_EQ(Value(run.Table(), "SolidB1"), 1);
  EXPECT_EQ(Value(run.Table(), "Genus"), 1);
  EXPECT_NE(Text(run.Table(), "Resampling").find("trilinear"), std::string::npos);
}

TEST(ObjectSurface, AThresholdRangeInsideTheValuesIsNotBlendedAcross)
{
  // Labels 0, 1 and 3 and the range [0.5, 1.5]: blending 0 with 3 passes through 1, so the
  // values' trilinear interpolation would put a shell of label 1 around label 3 (one ball read
  // as 5 components of genus 2, and exit 0). The selection is interpolated instead, and so the
  // object is voxel for voxel what the volume without label 3 gives with the default threshold
  // (its values are the selection already). Random balls, spacings and target spacings.
  std::mt19937 random(20261225u);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double steps[] = { 1.5, 2.0, 3.0, 5.0, 8.0 };
  int nonEmpty = 0;
  for (int c = 0; c < 40; ++c)
  {
    SCOPED_TRACE(c);
    const std::array<double, 3> spacing = { { c % 3 == 0 ? 1.25 : 1.0, 1.0, steps[c % 5] } };
    const int nz = int(40.0 / spacing[2]) + 3;
    LabelVolume labels(34, 26, nz), selection(34, 26, nz);
    const double ra = 3.0 + 6.0 * unit(random), rb = 3.0 + 6.0 * unit(random);
    const double ax = 10.0 + 4.0 * unit(random), bx = ax + ra + rb + 4.0 * unit(random) - 2.0;
    const double cz = 20.0 + 4.0 * unit(random);
    for (int z = 0; z < nz; ++z)
    {
      for (int y = 0; y < 26; ++y)
      {
        for (int x = 0; x < 34; ++x)
        {
          const double px = x * spacing[0], pz = z * spacing[2];
          const bool a = std::hypot(std::hypot(px - ax, y - 12.5), pz - cz) <= ra;
          const bool b = std::hypot(std::hypot(px - bx, y - 12.5), pz - cz) <= rb;
          labels.Set(x, y, z, b ? 3 : a ? 1 : 0);
          selection.Set(x, y, z, !b && a ? 1 : 0);
        }
      }
    }
    const double target = c % 4 == 3 ? 0.5 : 0.0;
    SurfaceRun band(digtest::ToImage(labels, spacing, { { 0, 0, 0 } }), [&](vtkObjectSurface* f) {
      f->SetLowerThreshold(0.5);
      f->SetUpperThreshold(1.5);
      f->SetTargetSpacing(target);
      f->SetOutputType(vtkObjectSurface::VOXEL_LIST);
    });
    SurfaceRun alone(
      digtest::ToImage(selection, spacing, { { 0, 0, 0 } }), [&](vtkObjectSurface* f) {
        f->SetTargetSpacing(target);
        f->SetOutputType(vtkObjectSurface::VOXEL_LIST);
      });
    EXPECT_TRUE(band.Messages->Errors.empty()) << band.Messages->Errors;
    EXPECT_EQ(PointsOf(band.Voxels), PointsOf(alone.Voxels));
    for (const char* column : { "SolidB0", "SolidB1", "SolidB2", "Genus" })
    {
      EXPECT_EQ(Value(band.Table(), column), Value(alone.Table(), column)) << column;
    }
    EXPECT_NE(Text(band.Table(), "Resampling").find("trilinear interpolation of the selection"),
      std::string::npos);
    EXPECT_NE(
      Text(alone.Table(), "Resampling").find("(trilinear interpolation, then the threshold)"),
      std::string::npos);
    // A ball less a ball that at most bites into it: one solid, no tunnel, no cavity.
    if (!band.Voxels.Keys.empty())
    {
      ++nonEmpty;
      EXPECT_EQ(Value(band.Table(), "SolidB0"), 1);
      EXPECT_EQ(Value(band.Table(), "SolidB1"), 0);
      EXPECT_EQ(Value(band.Table(), "SolidB2"), 0);
    }
  }
  EXPECT_GE(nonEmpty, 36);
}

TEST(ObjectSurface, TargetSpacingAndNoResampling)
{
  const LabelVolume volume = digtest::SolidTorus(5.0, 2.0);
  auto image = UnitImage(volume);
  {
    SurfaceRun run(image, [](vtkObjectSurface* f) {
      f->SetTargetSpacing(0.5);
      f->SetSelectionModeToLabel();
    });
    auto* out = vtkImageData::SafeDownCast(run.Filter->GetOutput());
    ASSERT_NE(out, nullptr);
    EXPECT_EQ(out->GetDimensions()[0] - 1, 2 * (volume.Dimensions[0] - 1) + 1);
    EXPECT_EQ(Value(run.Table(), "Genus"), 1);
  }
  {
    SurfaceRun run(image);
    EXPECT_NE(Text(run.Table(), "Resampling").find("no resampling"), std::string::npos);
    EXPECT_DOUBLE_EQ(run.Filter->GetUsedSpacing(), 1.0);
  }
}

TEST(ObjectSurface, ExtentOffsetAndFlatImages)
{
  // An extent that does not start at 0: the lattice follows the world position.
  const LabelVolume volume = digtest::SolidTorus(6.0, 2.5);
  const Oracle oracle(volume.Points(1));
  auto image = UnitImage(volume);
  const int* d = image->GetDimensions();
  image->SetExtent(10, 10 + d[0] - 1, -4, -4 + d[1] - 1, 3, 3 + d[2] - 1);
  SurfaceRun run(image);
  EXPECT_EQ(PointsOf(run.Voxels, { 10, -4, 3 }), oracle.Surface);
  EXPECT_EQ(Value(run.Table(), "Genus"), 1);
  // A direction matrix: a warning, and the voxels along the index axes.
  image->SetDirectionMatrix(0, -1, 0, 1, 0, 0, 0, 0, 1);
  SurfaceRun rotated(image);
  EXPECT_NE(rotated.Messages->Warnings.find("direction matrix"), std::string::npos);
  EXPECT_EQ(PointsOf(rotated.Voxels, { 10, -4, 3 }), oracle.Surface);
  // A single layer (a 2-D image) is a sheet one voxel thick: counted, never a shell.
  LabelVolume flat(12, 12, 1);
  flat.Paint([](double x, double y, double) { return x > 2 && x < 9 && y > 2 && y < 9; }, 1);
  for (bool cells : { false, true })
  {
    SurfaceRun flatRun(UnitImage(flat, cells));
    EXPECT_TRUE(flatRun.Messages->Errors.empty()) << flatRun.Messages->Errors;
    EXPECT_EQ(Value(flatRun.Table(), "NumberOfVoxels"), 36);
    EXPECT_EQ(Value(flatRun.Table(), "ThinVoxels"), 36);
    EXPECT_EQ(Value(flatRun.Table(), "IsSeparating"), 0);
    EXPECT_EQ(Value(flatRun.Table(), "SolidEulerCharacteristic"), 1);
  }
}

// --- Limits and bad input ---------------------------------------------------------------------

TEST(ObjectSurface, MemoryLimitRefusesOnlyTheImageThatPassesIt)
{
  const LabelVolume volume = digtest::SolidTorus(20.0, 6.0); // 57 x 57 x 17 voxels
  auto image = UnitImage(volume);
  {
    // 0.25 spacing: 225 x 225 x 65 cells, 7 bytes each: 23 MB > 16 MiB.
    SurfaceRun run(image, [](vtkObjectSurface* f) {
      f->SetTargetSpacing(0.25);
      f->SetMemoryLimit(16);
    });
    EXPECT_NE(
      run.Messages->Errors.find("225 x 225 x 65 voxels of spacing 0.25 (resampled) would need"),
      std::string::npos)
      << run.Messages->Errors;
    EXPECT_NE(run.Messages->Errors.find("MemoryLimit"), std::string::npos);
    EXPECT_EQ(run.Filter->GetOutput()->GetNumberOfPoints(), 0);
    EXPECT_EQ(run.Table()->GetNumberOfRows(), 0);
  }
  {
    // The voxel list of the same grid follows the surface: under the limit.
    SurfaceRun run(image, [](vtkObjectSurface* f) {
      f->SetTargetSpacing(0.25);
      f->SetMemoryLimit(16);
      f->SetOutputType(vtkObjectSurface::VOXEL_LIST);
    });
    EXPECT_TRUE(run.Messages->Errors.empty()) << run.Messages->Errors;
    EXPECT_EQ(Value(run.Table(), "Genus"), 1);
  }
}

TEST(ObjectSurface, BadInputIsRefusedClearly)
{
  const LabelVolume volume = digtest::SolidTorus(5.0, 2.0);
  {
    vtkNew<vtkImageData> image; // no points
    SurfaceRun run(image);
    EXPECT_NE(run.Messages->Errors.find("empty"), std::string::npos) << run.Messages->Errors;
  }
  {
    auto image = UnitImage(volume);
    image->GetPointData()->SetScalars(nullptr);
    SurfaceRun run(image);
    EXPECT_NE(run.Messages->Errors.find("no array to read"), std::string::npos)
      << run.Messages->Errors;
    EXPECT_EQ(run.Filter->GetOutput()->GetNumberOfPoints(), 0);
  }
  {
    // An array asked for by a name the image does not have: the name, and what it has.
    auto image = UnitImage(volume);
    SurfaceRun run(image, [](vtkObjectSurface* f) {
      f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Nope");
    });
    EXPECT_NE(run.Messages->Errors.find(
                "the input has no array 'Nope' (point arrays: 'Labels'; cell arrays: none)"),
      std::string::npos)
      << run.Messages->Errors;
    EXPECT_EQ(run.Filter->GetOutput()->GetNumberOfPoints(), 0);
  }
  {
    auto image = UnitImage(volume);
    vtkNew<vtkDoubleArray> vectors;
    vectors->SetName("Vectors");
    vectors->SetNumberOfComponents(3);
    vectors->SetNumberOfTuples(image->GetNumberOfPoints());
    vectors->Fill(1.0);
    image->GetPointData()->AddArray(vectors);
    SurfaceRun run(image, [](vtkObjectSurface* f) {
      f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Vectors");
    });
    EXPECT_NE(run.Messages->Errors.find("has 3 components"), std::string::npos)
      << run.Messages->Errors;
  }
  {
    auto image = digtest::ToImage(volume, { { 1.0, 0.0, 1.0 } }, { { 0, 0, 0 } });
    SurfaceRun run(image);
    EXPECT_NE(run.Messages->Errors.find("spacing must be positive"), std::string::npos)
      << run.Messages->Errors;
  }
  {
    auto image = digtest::ToImage(volume, { { 1e-9, 1e-9, 1e-9 } }, { { 5.0, 0, 0 } });
    SurfaceRun run(
      image, [](vtkObjectSurface* f) { f->SetOutputType(vtkObjectSurface::VOXEL_LIST); });
    EXPECT_NE(run.Messages->Errors.find("beyond the supported range"), std::string::npos)
      << run.Messages->Errors;
  }
  for (const int type : { vtkObjectSurface::IMAGE, vtkObjectSurface::VOXEL_LIST })
  {
    // A failure is said once: the outputs are marked, and the next stage stays quiet (it added
    // "not a voxel set of the DIG suite" before ObjectSurface was guarded as the other filters).
    auto image = UnitImage(volume);
    SurfaceRun run(image, [type](vtkObjectSurface* f) {
      f->SetOutputType(type);
      f->SetTargetSpacing(1e-6);
    });
    EXPECT_NE(run.Messages->Errors.find("beyond the supported range"), std::string::npos)
      << run.Messages->Errors;
    vtkNew<vtkGeodesicBFS> bfs;
    run.Messages->Watch(bfs);
    bfs->SetInputConnection(run.Filter->GetOutputPort(0));
    bfs->Update();
    EXPECT_EQ(run.Messages->Errors.find("GeodesicBFS"), std::string::npos) << run.Messages->Errors;
    EXPECT_EQ(dig::FailedStageOf(bfs->GetOutputDataObject(0)), "ObjectSurface");
  }
  {
    // Nothing selected: an empty voxel set, and the table says so.
    auto image = UnitImage(volume);
    SurfaceRun run(image, [](vtkObjectSurface* f) {
      f->SetSelectionModeToLabel();
      f->SetLabelValue(9);
    });
    EXPECT_TRUE(run.Messages->Errors.empty()) << run.Messages->Errors;
    EXPECT_EQ(Value(run.Table(), "NumberOfVoxels"), 0);
    EXPECT_EQ(Value(run.Table(), "Genus"), -1);
    EXPECT_NE(Text(run.Table(), "GenusNote").find("empty"), std::string::npos);
    // The next stage, which cannot go on, says why there is nothing to measure.
    vtkNew<vtkGeodesicBFS> bfs;
    run.Messages->Watch(bfs);
    bfs->SetInputConnection(run.Filter->GetOutputPort(0));
    bfs->Update();
    EXPECT_NE(run.Messages->Errors.find(
                "no voxels in the domain: ObjectSurface selected no voxel of its volume"),
      std::string::npos)
      << run.Messages->Errors;
  }
  {
    // NaN is background in threshold mode.
    vtkNew<vtkImageData> image;
    image->SetDimensions(6, 6, 6);
    vtkNew<vtkDoubleArray> values;
    values->SetNumberOfValues(216);
    values->Fill(std::nan(""));
    values->SetValue(2 * 36 + 2 * 6 + 2, 1.0);
    image->GetPointData()->SetScalars(values);
    SurfaceRun run(image);
    EXPECT_EQ(Value(run.Table(), "SolidVoxels"), 1);
  }
}

TEST(ObjectSurface, ReportsProgressAndHonoursAbort)
{
  LabelVolume volume(20, 20, 400);
  volume.Paint(
    [](double x, double y, double z) {
      return z > 1 && z < 398 && (x - 9.5) * (x - 9.5) + (y - 9.5) * (y - 9.5) < 40;
    },
    1);
  auto image = UnitImage(volume);
  std::size_t fullRunEvents = 0;
  for (double abortAt : { 2.0, 0.3 })
  {
    SCOPED_TRACE(abortAt);
    digtest::ProgressWatch watch;
    watch.AbortAt = abortAt;
    vtkNew<vtkCallbackCommand> observer;
    observer->SetCallback(digtest::ProgressWatch::Callback);
    observer->SetClientData(&watch);
    SurfaceRun run(
      image, [&](vtkObjectSurface* f) { f->AddObserver(vtkCommand::ProgressEvent, observer); });
    EXPECT_TRUE(std::is_sorted(watch.Values.begin(), watch.Values.end()));
    if (abortAt > 1.0)
    {
      ASSERT_GE(watch.Values.size(), 8u);
      EXPECT_EQ(watch.Values.back(), 1.0);
      EXPECT_EQ(Value(run.Table(), "Genus"), 0);
      fullRunEvents = watch.Values.size();
    }
    else
    {
      EXPECT_NE(run.Messages->Warnings.find("aborted"), std::string::npos)
        << run.Messages->Warnings;
      EXPECT_EQ(run.Filter->GetOutput()->GetNumberOfPoints(), 0);
      EXPECT_EQ(run.Table()->GetNumberOfRows(), 0);
      EXPECT_LT(watch.Values.size(), fullRunEvents);
    }
  }
}

// --- Downstream --------------------------------------------------------------------------------

TEST(ObjectSurface, GeodesicBFSAndDIGExtractRunUnchanged)
{
  for (int outputType : { vtkObjectSurface::IMAGE, vtkObjectSurface::VOXEL_LIST })
  {
    for (int which = 0; which < 2; ++which)
    {
      SCOPED_TRACE(outputType * 10 + which);
      const LabelVolume volume =
        which == 0 ? digtest::SolidTorus(12.0, 4.0) : digtest::Genus3Plate();
      const long long genus = which == 0 ? 1 : 3;
      auto image = digtest::ToImage(volume, { { 0.8, 0.8, 0.8 } }, { { -3.3, 1.1, 0.0 } });
      vtkNew<digtest::MessageCapture> messages;
      vtkNew<vtkObjectSurface> surface;
      messages->Watch(surface);
      surface->SetInputData(image);
      surface->SetOutputType(outputType);
      surface->SetSelectionModeToLabel();
      surface->Update();
      vtkDataSet* voxels = vtkDataSet::SafeDownCast(surface->GetOutputDataObject(0));
      digtest::ChainSettings settings;
      settings.Tau = 2;
      settings.Capture = messages;
      const digtest::ChainRun run = digtest::RunAnalysis(voxels, settings);
      vtkNew<vtkVoxelTopology> topology;
      messages->Watch(topology);
      topology->SetInputData(voxels);
      topology->Update();
      EXPECT_TRUE(messages->Errors.empty()) << messages->Errors;
      vtkTable* table = run.Table;
      ASSERT_EQ(table->GetNumberOfRows(), 1);
      EXPECT_EQ(Value(table, "Genus"), genus);
      EXPECT_EQ(Value(table, "VoxelGenus"), genus);
      EXPECT_EQ(Value(table, "Agrees"), 1);
      EXPECT_EQ(Value(topology->GetOutput(), "Genus"), genus);
      EXPECT_EQ(Value(surface->GetTopology(), "Genus"), genus);
      EXPECT_EQ(Value(surface->GetTopology(), "SolidB1"), genus);
      // Every voxel is reached (one component).
      EXPECT_EQ(dig::GetFieldValue(run.Distances, "NumberOfUnreachedVoxels", -1), 0);
    }
  }
}

// --- The shipped volume ------------------------------------------------------------------------

TEST(ObjectSurface, ShippedVolumeIsWhatMakeDataVolumesWritesAndReadsRight)
{
  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName(digtest::DataPath(digtest::LabelsVolumeFile).c_str());
  reader->Update();
  vtkImageData* shipped = reader->GetOutput();
  const auto made = digtest::MakeLabelsVolume();
  ASSERT_EQ(shipped->GetNumberOfPoints(), made->GetNumberOfPoints());
  for (int a = 0; a < 3; ++a)
  {
    EXPECT_DOUBLE_EQ(shipped->GetSpacing()[a], made->GetSpacing()[a]);
    EXPECT_DOUBLE_EQ(shipped->GetOrigin()[a], made->GetOrigin()[a]);
  }
  auto* values = vtkUnsignedCharArray::SafeDownCast(shipped->GetPointData()->GetArray("Labels"));
  ASSERT_NE(values, nullptr);
  auto* expected = vtkUnsignedCharArray::SafeDownCast(made->GetPointData()->GetScalars());
  EXPECT_TRUE(std::equal(values->GetPointer(0), values->GetPointer(0) + values->GetNumberOfValues(),
    expected->GetPointer(0)));
  struct Expected
  {
    int Label;
    long long SolidB0, SolidB1, SolidB2, SurfaceB0, Genus;
  };
  for (const Expected& e :
    { Expected{ 1, 1, 2, 0, 1, 2 }, Expected{ 2, 1, 0, 1, 2, 0 }, Expected{ 3, 1, 1, 0, 1, -1 } })
  {
    SCOPED_TRACE(e.Label);
    SurfaceRun run(shipped, [&](vtkObjectSurface* f) {
      f->SetSelectionModeToLabel();
      f->SetLabelValue(e.Label);
      f->SetOutputType(vtkObjectSurface::VOXEL_LIST);
    });
    Print("labels.vti label " + std::to_string(e.Label), run.Table());
    EXPECT_EQ(Value(run.Table(), "SolidB0"), e.SolidB0);
    EXPECT_EQ(Value(run.Table(), "SolidB1"), e.SolidB1);
    EXPECT_EQ(Value(run.Table(), "SolidB2"), e.SolidB2);
    EXPECT_EQ(Value(run.Table(), "B0"), e.SurfaceB0);
    EXPECT_EQ(Value(run.Table(), "Genus"), e.Genus);
    EXPECT_EQ(Value(run.Table(), "IsSeparating"), e.Genus >= 0 ? 1 : 0);
  }
}

} // namespace
