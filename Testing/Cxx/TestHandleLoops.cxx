// SPDX-License-Identifier: BSD-3-Clause
// DIGExtract's HandleLoops output (port 3): one loop per unit of genus, each a closed 26-path
// of voxels that does not separate the surface, checked with VoxelTopology (an oracle
// independent of the level graph), and on a torus once around the hole or once around the tube.
#include "digHandleLoops.h"
#include "digHandleShapes.h"
#include "digNames.h"
#include "digNeighborCells.h"
#include "digTestChain.h"
#include "digTestMeshes.h"
#include "digVoxelDataIO.h"
#include "digVoxelSet.h"
#include "digVoxelTopology.h"
#include "vtkDIGExtract.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkPointData.h>
#include <vtkSMPTools.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <set>

namespace
{
using Voxel = std::array<int, 3>;

/// The loops of port 3 as lattice voxels (the closing repeat of the first point dropped).
std::vector<std::vector<Voxel>> LoopsOf(vtkPolyData* loops, double xi)
{
  std::vector<std::vector<Voxel>> result;
  vtkCellArray* lines = loops->GetLines();
  vtkNew<vtkIdList> ids;
  for (lines->InitTraversal(); lines->GetNextCell(ids);)
  {
    std::vector<Voxel> loop;
    EXPECT_GE(ids->GetNumberOfIds(), 4);
    EXPECT_EQ(ids->GetId(0), ids->GetId(ids->GetNumberOfIds() - 1)) << "a closed polyline";
    for (vtkIdType i = 0; i + 1 < ids->GetNumberOfIds(); ++i)
    {
      double x[3];
      loops->GetPoint(ids->GetId(i), x);
      loop.push_back(
        { int(std::lround(x[0] * xi)), int(std::lround(x[1] * xi)), int(std::lround(x[2] * xi)) });
    }
    result.push_back(loop);
  }
  return result;
}

bool Adjacent26(const Voxel& a, const Voxel& b)
{
  const int d = std::max({ std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2]) });
  return d == 1;
}

/// The keys of `set` without the voxels of `loops` and their 26-neighbors.
std::vector<dig::VoxelKey> WithoutTubes(
  const dig::VoxelSet& set, const std::vector<std::vector<Voxel>>& loops)
{
  std::set<dig::VoxelKey> tube;
  for (const auto& loop : loops)
  {
    for (const Voxel& v : loop)
    {
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
          {
            tube.insert(dig::PackVoxel(v[0] + dx, v[1] + dy, v[2] + dz));
          }
    }
  }
  std::vector<dig::VoxelKey> left;
  for (dig::VoxelKey key : set.Keys)
  {
    if (!tube.count(key))
    {
      left.push_back(key);
    }
  }
  return left;
}

/// Everything the issue asks of the loops of one run; returns the number of loops.
std::size_t CheckLoops(const digtest::ChainRun& run, const std::string& where)
{
  const digtest::ImageVoxelSet voxels = digtest::ReadVoxels(run.Distances);
  const dig::VoxelTopologyResult whole = dig::VoxelTopology().Compute(voxels.Set);
  const auto loops = LoopsOf(run.HandleLoops, voxels.ScaleFactor);
  EXPECT_EQ((long long)loops.size(), run.Value("Genus")) << where;
  EXPECT_EQ((long long)loops.size(), run.Value("HandleLoops")) << where;
  std::set<dig::VoxelKey> inSet(voxels.Set.Keys.begin(), voxels.Set.Keys.end());
  vtkDataArray* length = run.HandleLoops->GetCellData()->GetArray("Length");
  vtkDataArray* handle = run.HandleLoops->GetCellData()->GetArray("HandleId");
  for (std::size_t h = 0; h < loops.size(); ++h)
  {
    const auto& loop = loops[h];
    const std::string which = where + " loop " + std::to_string(h);
    EXPECT_EQ(handle->GetTuple1(vtkIdType(h)), double(h)) << which;
    EXPECT_EQ(length->GetTuple1(vtkIdType(h)), double(loop.size())) << which;
    // A closed 26-path of voxels of the set, no voxel twice.
    std::set<Voxel> distinct(loop.begin(), loop.end());
    EXPECT_EQ(distinct.size(), loop.size()) << which;
    for (std::size_t i = 0; i < loop.size(); ++i)
    {
      EXPECT_EQ(inSet.count(dig::PackVoxel(loop[i][0], loop[i][1], loop[i][2])), 1u) << which;
      EXPECT_TRUE(Adjacent26(loop[i], loop[(i + 1) % loop.size()]))
        << which << " step " << i << " of " << loop.size();
    }
    // Non-separating, and not a loop around nothing: the set minus the loop's tube is one
    // 26-component, encloses nothing (the tube cuts the shell), and has one tunnel fewer.
    const dig::VoxelTopologyResult cut =
      dig::VoxelTopology().Compute(WithoutTubes(voxels.Set, { loop }));
    EXPECT_EQ(cut.B0, whole.B0) << which << ": the loop separates the surface";
    EXPECT_EQ(cut.B2, whole.B2 - 1) << which << ": the tube does not cut through the shell";
    EXPECT_EQ(cut.B1, whole.B1 - 1) << which;
  }
  // Jointly non-separating: no two loops go around the same handle.
  const dig::VoxelTopologyResult allCut =
    dig::VoxelTopology().Compute(WithoutTubes(voxels.Set, loops));
  EXPECT_EQ(allCut.B0, whole.B0) << where << ": the loops together separate the surface";
  return loops.size();
}

/// Winding numbers of a closed loop around a torus's axis and around its core circle.
std::array<int, 2> TorusWindings(
  const std::vector<Voxel>& loop, double xi, const digtest::HandleShape& torus)
{
  const auto& a = torus.HoleAxis;
  const auto& c = torus.HoleCentre;
  // Two unit vectors across the axis.
  std::array<double, 3> u = std::abs(a[0]) < 0.9 ? std::array<double, 3>{ { 1, 0, 0 } }
                                                 : std::array<double, 3>{ { 0, 1, 0 } };
  const double ua = u[0] * a[0] + u[1] * a[1] + u[2] * a[2];
  for (int i = 0; i < 3; ++i)
  {
    u[i] -= ua * a[i];
  }
  const double un = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  for (double& x : u)
  {
    x /= un;
  }
  const std::array<double, 3> v{ { a[1] * u[2] - a[2] * u[1], a[2] * u[0] - a[0] * u[2],
    a[0] * u[1] - a[1] * u[0] } };
  auto angles = [&](const Voxel& voxel) {
    const double p[3] = { voxel[0] / xi - c[0], voxel[1] / xi - c[1], voxel[2] / xi - c[2] };
    const double h = p[0] * a[0] + p[1] * a[1] + p[2] * a[2];
    const double x = p[0] * u[0] + p[1] * u[1] + p[2] * u[2];
    const double y = p[0] * v[0] + p[1] * v[1] + p[2] * v[2];
    return std::array<double, 2>{ { std::atan2(y, x),
      std::atan2(h, std::hypot(x, y) - torus.CoreRadius) } };
  };
  const double pi = std::acos(-1.0);
  std::array<double, 2> total{ { 0, 0 } };
  for (std::size_t i = 0; i < loop.size(); ++i)
  {
    const auto from = angles(loop[i]), to = angles(loop[(i + 1) % loop.size()]);
    for (int k = 0; k < 2; ++k)
    {
      double step = to[k] - from[k];
      step -= 2 * pi * std::round(step / (2 * pi));
      total[k] += step;
    }
  }
  return { { int(std::lround(total[0] / (2 * pi))), int(std::lround(total[1] / (2 * pi))) } };
}
} // namespace

TEST(HandleLoops, OneNonSeparatingClosedPathPerUnitOfGenus)
{
  std::vector<digtest::HandleShape> shapes = digtest::HandleTestShapes();
  shapes.push_back(digtest::MakeImplicitTorus());
  digtest::HandleShape mug;
  mug.Name = "mug.vtp";
  mug.Mesh = digtest::MakeMug();
  mug.Genus = 1;
  shapes.push_back(mug);
  std::printf("%-13s %4s %-16s %3s | %5s %5s  %s\n", "shape", "res", "seed", "tau", "genus",
    "loops", "lengths (source: 0 DIG graph, 1 tau 1, k>1 further seed)");
  for (const auto& base : shapes)
  {
    const digtest::HandleShape shape = digtest::Rotated(base, 5);
    const auto voxels = digtest::Repaired(shape.Mesh, 96);
    const auto seeds = digtest::SeedVoxels(voxels, shape.SeedPoints, 8, 3);
    for (std::size_t s = 0; s < seeds.size(); s += 3) // three spread seeds per shape
    {
      for (int tau : { 1, 5 })
      {
        const digtest::ChainRun run = digtest::Extract(voxels, seeds[s], tau);
        const std::string where =
          shape.Name + " seed " + digtest::Format(seeds[s]) + " tau " + std::to_string(tau);
        EXPECT_EQ(run.Value("Genus"), shape.Genus) << where;
        CheckLoops(run, where);
        std::string lengths;
        vtkDataArray* length = run.HandleLoops->GetCellData()->GetArray("Length");
        vtkDataArray* source = run.HandleLoops->GetCellData()->GetArray("Source");
        for (vtkIdType h = 0; h < run.HandleLoops->GetNumberOfCells(); ++h)
        {
          lengths += " " + std::to_string(int(length->GetTuple1(h))) + "(" +
            std::to_string(int(source->GetTuple1(h))) + ")";
        }
        std::printf("%-13s %4d %-16s %3d | %5lld %5lld %s\n", shape.Name.c_str(), 96,
          digtest::Format(seeds[s]).c_str(), tau, run.Value("Genus"), run.Value("HandleLoops"),
          lengths.c_str());
      }
    }
  }
}

TEST(HandleLoops, TorusLoopGoesOnceAroundTheHoleOrTheTube)
{
  const digtest::HandleShape base = digtest::MakeImplicitTorus();
  for (unsigned rotation : { 0u, 3u, 8u })
  {
    const digtest::HandleShape torus = digtest::Rotated(base, rotation);
    for (int resolution : { 64, 128 })
    {
      const auto voxels = digtest::Repaired(torus.Mesh, resolution);
      for (const auto& seed : digtest::SeedVoxels(voxels, torus.SeedPoints, 9, rotation))
      {
        const digtest::ChainRun run = digtest::Extract(voxels, seed, 2);
        const std::string where = "turn " + std::to_string(rotation) + " res " +
          std::to_string(resolution) + " seed " + digtest::Format(seed);
        ASSERT_EQ(CheckLoops(run, where), 1u) << where;
        const double xi = dig::GetFieldValue(run.Distances, dig::names::ScaleFactor, 0);
        const auto w = TorusWindings(LoopsOf(run.HandleLoops, xi).front(), xi, torus);
        const bool aroundHole = std::abs(w[0]) == 1 && w[1] == 0;
        const bool aroundTube = w[0] == 0 && std::abs(w[1]) == 1;
        EXPECT_TRUE(aroundHole || aroundTube)
          << where << ": winding " << w[0] << " around the axis, " << w[1] << " around the tube";
      }
    }
  }
}

TEST(HandleLoops, TheOracleSeesASeparatingLoop)
{
  // A closed DIG on a sphere separates it: the same test that the handle loops pass must fail
  // for it (so the non-separation checks above can fail).
  const auto voxels = digtest::Repaired(digtest::MakeSphere(), 64);
  const auto seed = digtest::SpreadSeeds(voxels).front();
  const digtest::ChainRun run = digtest::Extract(voxels, seed, 20);
  EXPECT_EQ(run.Value("Genus"), 0);
  EXPECT_EQ(run.HandleLoops->GetNumberOfCells(), 0);
  const digtest::ImageVoxelSet set = digtest::ReadVoxels(run.Distances);
  const double xi = set.ScaleFactor;
  // The first walk of a closed DIG of the first level, as a loop.
  vtkCellData* cd = run.DIGs->GetCellData();
  std::vector<Voxel> ring;
  for (vtkIdType c = 0; c < run.DIGs->GetNumberOfCells() && ring.empty(); ++c)
  {
    if (run.DIGs->GetCellType(c) == VTK_POLY_LINE && cd->GetArray("IsClosed")->GetTuple1(c) == 1)
    {
      vtkNew<vtkIdList> ids;
      run.DIGs->GetCellPoints(c, ids);
      for (vtkIdType i = 0; i + 1 < ids->GetNumberOfIds(); ++i)
      {
        double x[3];
        run.DIGs->GetPoint(ids->GetId(i), x);
        ring.push_back({ int(std::lround(x[0] * xi)), int(std::lround(x[1] * xi)),
          int(std::lround(x[2] * xi)) });
      }
    }
  }
  ASSERT_GT(ring.size(), 8u);
  const dig::VoxelTopologyResult cut =
    dig::VoxelTopology().Compute(WithoutTubes(set.Set, { ring }));
  EXPECT_EQ(cut.B0, 2) << "a DIG ring cuts a sphere in two";
  // And HandleLoopFinder's own acceptance test rejects it.
  dig::VoxelIndex index;
  index.Build(set.Set.Keys);
  std::vector<std::int64_t> positions;
  for (const Voxel& v : ring)
  {
    positions.push_back(index.Find(v[0], v[1], v[2]));
  }
  std::vector<std::uint8_t> removed(set.Set.Size(), 0);
  dig::HandleLoopFinder::MarkTube(index, positions, removed);
  EXPECT_EQ(dig::HandleLoopFinder::CountComponentsLeft(index, set.Set.Keys, removed), 2);
}

// The scans that join each voxel to its earlier neighbors (CountComponentsLeft, the level
// graph) unite it with EarlierRepresentatives only: for every set of earlier cells, exactly the
// lowest cell of each group of them joined through 26-adjacency, by a flood over coordinates.
TEST(HandleLoops, EarlierRepresentativesAreTheLowestCellOfEachAdjacentGroup)
{
  auto adjacent = [](int a, int b) {
    // Cell c = (dx + 1) + 3 (dy + 1) + 9 (dz + 1).
    return std::abs(a % 3 - b % 3) <= 1 && std::abs(a / 3 % 3 - b / 3 % 3) <= 1 &&
      std::abs(a / 9 - b / 9) <= 1;
  };
  for (unsigned cells = 0; cells < 8192; ++cells)
  {
    unsigned expected = 0, seen = 0;
    for (int seed = 0; seed < 13; ++seed)
    {
      if (!((cells >> seed) & 1u) || ((seen >> seed) & 1u))
      {
        continue;
      }
      expected |= 1u << seed; // the lowest cell of a group not met yet
      std::vector<int> stack{ seed };
      seen |= 1u << seed;
      while (!stack.empty())
      {
        const int a = stack.back();
        stack.pop_back();
        for (int b = 0; b < 13; ++b)
        {
          if (((cells >> b) & 1u) && !((seen >> b) & 1u) && adjacent(a, b))
          {
            seen |= 1u << b;
            stack.push_back(b);
          }
        }
      }
    }
    ASSERT_EQ(dig::EarlierRepresentatives(cells), expected) << "cells " << cells;
    if ((cells >> 4) & 1u) // cell 4, right below the voxel, touches all others: one union
    {
      EXPECT_EQ(__builtin_popcount(expected), 1) << "cells " << cells;
    }
  }
}

TEST(HandleLoops, ComponentsLeftAgreeWithVoxelTopologyOnAnyThreadCount)
{
  // CountComponentsLeft (a union-find over the whole index, in parallel chunks of z planes)
  // against VoxelTopology on the voxels left, on 1 and 2 threads: nothing removed, random
  // voxels removed (a few, a fifth, half), every third z plane removed (many components, and
  // chunks that meet across a gap), and tubes around random voxels.
  vtkSMPTools::SetBackend("STDThread");
  const std::vector<std::pair<std::string, vtkSmartPointer<vtkPolyData>>> meshes = {
    { "torus", digtest::MakeImplicitTorus().Mesh }, { "pretzel", digtest::MakePretzel().Mesh },
    { "mug", digtest::MakeMug() }, { "sphere", digtest::MakeSphere() }
  };
  std::mt19937 random(7);
  int cases = 0;
  for (const auto& mesh : meshes)
  {
    for (int resolution : { 48, 96 })
    {
      const dig::VoxelSet set = digtest::ReadVoxels(digtest::Repaired(mesh.second, resolution)).Set;
      dig::VoxelIndex index;
      index.Build(set.Keys);
      const std::size_t n = set.Size();
      std::vector<std::vector<std::uint8_t>> removals;
      removals.emplace_back(n, 0);
      for (double fraction : { 0.02, 0.2, 0.5 })
      {
        std::bernoulli_distribution drop(fraction);
        removals.emplace_back(n, 0);
        for (auto& flag : removals.back())
        {
          flag = drop(random) ? 1 : 0;
        }
      }
      removals.emplace_back(n, 0);
      for (std::size_t v = 0; v < n; ++v)
      {
        removals.back()[v] = dig::UnpackVoxel(set.Keys[v])[2] % 3 == 0 ? 1 : 0;
      }
      for (int tubes : { 1, 3, 12 })
      {
        std::vector<std::int64_t> centres;
        for (int t = 0; t < tubes; ++t)
        {
          centres.push_back(std::int64_t(random() % n));
        }
        removals.emplace_back(n, 0);
        dig::HandleLoopFinder::MarkTube(index, centres, removals.back());
      }
      for (std::size_t r = 0; r < removals.size(); ++r)
      {
        std::vector<dig::VoxelKey> left;
        for (std::size_t v = 0; v < n; ++v)
        {
          if (!removals[r][v])
          {
            left.push_back(set.Keys[v]);
          }
        }
        dig::VoxelIndex leftIndex;
        leftIndex.Build(left);
        const long long expected = dig::VoxelTopology::CountComponents(left, leftIndex);
        for (int threads : { 1, 2 })
        {
          vtkSMPTools::Initialize(threads);
          EXPECT_EQ(
            dig::HandleLoopFinder::CountComponentsLeft(index, set.Keys, removals[r]), expected)
            << mesh.first << " res " << resolution << " removal " << r << " threads " << threads;
        }
        ++cases;
      }
    }
  }
  vtkSMPTools::Initialize(0);
  std::printf("%d removals, each on 1 and 2 threads\n", cases);
}
