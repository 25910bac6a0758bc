// SPDX-License-Identifier: BSD-3-Clause
// GeodesicBFS and Lemma 3 of the paper: d_g = d_inf of the projections on an axis-aligned
// square, and how far tilted planar patches are from it.
#include "digGeodesicBFS.h"
#include "digGracefulRepair.h"
#include "digMeshInput.h"
#include "digNaiveVoxelize.h"
#include "digNames.h"
#include "digPipelineHelpers.h"
#include "digTestChain.h"
#include "digTestGeodesicBFS.h"
#include "digTestMeshes.h"
#include "digVoxelDataIO.h"
#include "vtkGeodesicBFS.h"

#include <vtkIntArray.h>
#include <vtkNew.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <set>
#include <vector>

namespace
{
// The GeodesicBFS test support (digTestGeodesicBFS.h) by its own names.
using namespace digtest;
} // namespace

// =============================================================================================
// Lemma 3: on a naive planar patch, d_g = d_inf of the projections on the functional plane
// =============================================================================================

TEST(GeodesicBFSLemma3, HandBuiltAxisAlignedSquaresAreChebyshev)
{
  // A 17 x 17 square of voxels in each coordinate plane, at negative and positive offsets.
  for (int normalAxis = 0; normalAxis < 3; ++normalAxis)
  {
    const int u = (normalAxis + 1) % 3, v = (normalAxis + 2) % 3;
    std::set<Coord> square;
    std::vector<dig::VoxelKey> keys;
    for (int a = -9; a <= 7; ++a)
    {
      for (int b = -3; b <= 13; ++b)
      {
        Coord c{ 0, 0, 0 };
        c[normalAxis] = -4;
        c[u] = a;
        c[v] = b;
        square.insert(c);
        keys.push_back(dig::PackVoxel(c[0], c[1], c[2]));
      }
    }
    std::sort(keys.begin(), keys.end());
    dig::VoxelIndex index;
    index.Build(keys);
    for (std::int64_t seed : { std::int64_t(0), std::int64_t(keys.size() / 2), std::int64_t(100) })
    {
      const auto s = dig::UnpackVoxel(keys[std::size_t(seed)]);
      for (int connectivity : { 6, 18, 26 })
      {
        dig::GeodesicBFS bfs;
        bfs.Connectivity = connectivity;
        dig::GeodesicBFSResult result;
        ASSERT_TRUE(bfs.Execute(index, keys.size(), { seed }, result));
        EXPECT_EQ(result.Reached, keys.size());
        for (std::size_t i = 0; i < keys.size(); ++i)
        {
          const auto c = dig::UnpackVoxel(keys[i]);
          const int du = c[u] - s[u], dv = c[v] - s[v];
          // 18 and 26 contain the in-plane diagonals: Chebyshev; 6 only the axes: Manhattan.
          const int expected = connectivity == 6 ? std::abs(du) + std::abs(dv) : Chebyshev(du, dv);
          ASSERT_EQ(result.Distances[i], expected)
            << "normal axis " << normalAxis << " connectivity " << connectivity;
        }
      }
    }
  }
}

TEST(GeodesicBFSLemma3, FlatSquareMeshThroughTheChainIsChebyshev)
{
  // The square [-10.2, 10.2]^2 at z = 0.3 with xi = 1: naive voxels (i, j, 0), |i|, |j| <= 10.
  const vtkSmartPointer<vtkImageData> image =
    digtest::Repaired(digtest::MakeSquare(10.2, 0.3), 0, 1.0);
  const ImageVoxels voxels = ReadImageVoxels(image);
  std::size_t naive = 0;
  for (std::size_t i = 0; i < voxels.Coords.size(); ++i)
  {
    naive += voxels.Labels[i] == dig::NaiveLabel;
    if (voxels.Labels[i] == dig::NaiveLabel)
    {
      EXPECT_EQ(voxels.Coords[i][2], 0);
    }
  }
  ASSERT_EQ(naive, 21u * 21u);
  for (bool automatic : { true, false })
  {
    const Coord seed = automatic ? Coord{ -10, -10, 0 } : Coord{ 3, -2, 0 };
    vtkSmartPointer<vtkImageData> output = RunBFS(image, [&](vtkGeodesicBFS* f) {
      if (!automatic)
      {
        f->SetSeedMode(vtkGeodesicBFS::VOXEL);
        f->SetSeedVoxel(seed[0], seed[1], seed[2]);
      }
    });
    EXPECT_EQ(SeedVoxelsOf(output), std::vector<Coord>{ seed });
    vtkIntArray* distance = DistanceArray(output);
    ASSERT_NE(distance, nullptr);
    for (std::size_t i = 0; i < voxels.Coords.size(); ++i)
    {
      const Coord& c = voxels.Coords[i];
      const int d = distance->GetValue(voxels.Cells[i]);
      if (voxels.Labels[i] == dig::NaiveLabel)
      {
        ASSERT_EQ(d, Chebyshev(c[0] - seed[0], c[1] - seed[1]))
          << "voxel (" << c[0] << ", " << c[1] << ")";
      }
      else
      {
        EXPECT_GE(d, Chebyshev(c[0] - seed[0], c[1] - seed[1]));
      }
    }
    EXPECT_EQ(dig::GetFieldValue(output, "LargestGeodesicDistance", -1),
      automatic ? 20 : 13); // from (-10, -10) to (10, 10); from (3, -2) to (-10, *)
  }
}

TEST(GeodesicBFSLemma3, TiltedPlanarPatchesMeasured)
{
  // A planar quad (two triangles) of half side 14 voxels with unit normal
  // n = (sin t cos p, sin t sin p, cos t), centred off the lattice. Distances from four seeds
  // are compared with d_inf of the projections on the functional plane F (orthogonal to the
  // largest |n| component, here z). What must hold, and is asserted: d_g >= d_inf (each 26-step
  // moves each projected coordinate by at most 1); d_g = d_inf exactly when the quad is
  // axis-aligned; and the repaired set, a superset of the naive one, never makes a naive voxel
  // farther. How much larger d_g is than d_inf is measured and printed, over the naive voxels
  // (the same voxels in both rows) and over all voxels of the set.
  const double degree = std::acos(-1.0) / 180.0;
  std::printf("\nLemma 3 on tilted planar quads (half side 14 voxels, 26-connectivity, 4 seeds; "
              "dev = d_g - d_inf of the projections on F):\n");
  std::printf("%4s %4s %-16s | %-5s %6s %6s %5s | %7s %5s %8s %7s | %5s %8s\n", "tilt", "phi",
    "normal", "set", "voxels", "Stein.", "jumps", "unreach", "max", "mean", "%exact", "max*",
    "mean*");
  std::printf("%4s %4s %-16s | %-5s %6s %6s %5s | %30s | %14s\n", "", "", "", "", "", "", "",
    "over the naive voxels", "* all voxels");
  for (double tilt : { 0.0, 15.0, 30.0, 38.0, 44.0 })
  {
    for (double phi : { 0.0, 30.0, 45.0 })
    {
      if (tilt == 0.0 && phi > 0.0)
      {
        continue;
      }
      const double n[3] = { std::sin(tilt * degree) * std::cos(phi * degree),
        std::sin(tilt * degree) * std::sin(phi * degree), std::cos(tilt * degree) };
      // In-plane orthonormal basis e1, e2.
      double e1[3] = { n[2], 0.0, -n[0] };
      const double l1 = std::sqrt(e1[0] * e1[0] + e1[2] * e1[2]);
      e1[0] /= l1;
      e1[2] /= l1;
      const double e2[3] = { n[1] * e1[2] - n[2] * e1[1], n[2] * e1[0] - n[0] * e1[2],
        n[0] * e1[1] - n[1] * e1[0] };
      const double centre[3] = { 0.31, -0.17, 0.23 };
      const double half = 14.0;
      dig::TriangleSoup soup;
      for (int corner = 0; corner < 4; ++corner)
      {
        const double a = (corner == 1 || corner == 2) ? half : -half;
        const double b = corner >= 2 ? half : -half;
        soup.Points.push_back({ { centre[0] + a * e1[0] + b * e2[0],
          centre[1] + a * e1[1] + b * e2[1], centre[2] + a * e1[2] + b * e2[2] } });
      }
      soup.Triangles = { { { 0, 1, 2 } }, { { 0, 2, 3 } } };
      const int w = 2; // functional axis: |n_z| is the largest for every tilt here
      ASSERT_GT(std::abs(n[2]), std::max(std::abs(n[0]), std::abs(n[1])));

      dig::VoxelSet sets[2];
      dig::GracefulRepairStatistics statistics;
      ASSERT_TRUE(dig::NaiveVoxelizer().Execute(soup, sets[0]));
      ASSERT_TRUE(dig::GracefulRepairer().Execute(soup, sets[1], statistics));
      ASSERT_FALSE(sets[0].Empty());
      ASSERT_EQ(sets[1].NaiveVoxels().Keys, sets[0].Keys);
      // Seeds: the naive voxels over the columns nearest four points of the quad.
      std::vector<dig::VoxelKey> seedKeys;
      {
        dig::VoxelIndex index;
        index.Build(sets[0].Keys);
        for (const auto& target : std::vector<std::array<double, 2>>{
               { 0.31, -0.17 }, { 6.4, 3.2 }, { -7.6, 5.1 }, { 2.2, -9.3 } })
        {
          const int x = int(std::floor(target[0] + 0.5)), y = int(std::floor(target[1] + 0.5));
          std::int64_t found = -1;
          for (int z = -30; z <= 30 && found < 0; ++z)
          {
            found = index.Find(x, y, z);
          }
          ASSERT_GE(found, 0);
          seedKeys.push_back(sets[0].Keys[std::size_t(found)]);
        }
      }
      // naiveDistance[seed][naive voxel] from the naive run, to compare the repaired one with.
      std::vector<std::vector<std::int32_t>> naiveDistance(seedKeys.size());
      for (int repaired = 0; repaired < 2; ++repaired)
      {
        const dig::VoxelSet& voxels = sets[repaired];
        for (std::uint8_t axis : voxels.Axes)
        {
          ASSERT_EQ(axis, w);
        }
        dig::VoxelIndex index;
        index.Build(voxels.Keys);
        std::size_t samples = 0, exact = 0, unreached = 0, allSamples = 0;
        long long sum = 0, allSum = 0;
        int worst = 0, allWorst = 0;
        for (std::size_t k = 0; k < seedKeys.size(); ++k)
        {
          const auto s = dig::UnpackVoxel(seedKeys[k]);
          const std::int64_t seed = index.Find(s[0], s[1], s[2]);
          ASSERT_GE(seed, 0);
          dig::GeodesicBFS bfs;
          dig::GeodesicBFSResult result;
          ASSERT_TRUE(bfs.Execute(index, voxels.Size(), { seed }, result));
          std::size_t naiveAt = 0;
          for (std::size_t i = 0; i < voxels.Size(); ++i)
          {
            const int d = result.Distances[i];
            const bool naive = voxels.Labels[i] == dig::NaiveLabel;
            if (naive)
            {
              if (!repaired)
              {
                naiveDistance[k].push_back(d);
              }
              else
              {
                // A superset domain can only shorten paths.
                const int before = naiveDistance[k][naiveAt];
                ASSERT_TRUE(before < 0 || (d >= 0 && d <= before))
                  << "tilt " << tilt << " phi " << phi << ": " << d << " > " << before;
              }
              ++naiveAt;
            }
            if (d < 0)
            {
              unreached += naive;
              continue;
            }
            const auto c = dig::UnpackVoxel(voxels.Keys[i]);
            const int deviation = d - Chebyshev(c[0] - s[0], c[1] - s[1]);
            ASSERT_GE(deviation, 0) << "tilt " << tilt << " phi " << phi;
            allWorst = std::max(allWorst, deviation);
            allSum += deviation;
            ++allSamples;
            if (naive)
            {
              worst = std::max(worst, deviation);
              sum += deviation;
              exact += deviation == 0;
              ++samples;
            }
          }
          if (tilt == 0.0)
          {
            // Lemma 3 holds exactly on the axis-aligned square.
            EXPECT_EQ(allWorst, 0);
            EXPECT_EQ(result.Reached, voxels.Size());
          }
        }
        char normal[32];
        std::snprintf(normal, sizeof(normal), "(%.2f,%.2f,%.2f)", n[0], n[1], n[2]);
        char jumps[16] = "-";
        if (repaired)
        {
          std::snprintf(jumps, sizeof(jumps), "%zu", statistics.Jumps);
        }
        std::printf("%4.0f %4.0f %-16s | %-5s %6zu %6zu %5s | %7zu %5d %8.4f %6.1f%% | %5d %8.4f\n",
          tilt, phi, normal, repaired ? "rep" : "naive", voxels.Size(),
          voxels.CountLabel(dig::SteinerLabel), jumps, unreached, worst,
          samples ? double(sum) / double(samples) : 0.0,
          samples ? 100.0 * double(exact) / double(samples) : 0.0, allWorst,
          allSamples ? double(allSum) / double(allSamples) : 0.0);
      }
    }
  }
}
