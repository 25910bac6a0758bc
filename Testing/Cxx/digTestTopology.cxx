// SPDX-License-Identifier: BSD-3-Clause
#include "digTestTopology.h"

#include <algorithm>
#include <cstdlib>
#include <deque>
#include <set>

namespace digtest
{

ElementCounts BruteForceElements(const std::vector<LatticePoint>& points)
{
  std::set<LatticePoint> elements;
  for (const LatticePoint& p : points)
  {
    for (int dz = -1; dz <= 1; ++dz)
    {
      for (int dy = -1; dy <= 1; ++dy)
      {
        for (int dx = -1; dx <= 1; ++dx)
        {
          elements.insert({ 2 * p[0] + dx, 2 * p[1] + dy, 2 * p[2] + dz });
        }
      }
    }
  }
  long long byDimension[4] = { 0, 0, 0, 0 };
  for (const LatticePoint& e : elements)
  {
    ++byDimension[(e[0] % 2 == 0) + (e[1] % 2 == 0) + (e[2] % 2 == 0)];
  }
  ElementCounts counts;
  counts.Vertices = byDimension[0];
  counts.Edges = byDimension[1];
  counts.Faces = byDimension[2];
  counts.Cubes = byDimension[3];
  return counts;
}

long long BruteForceComponents(const std::vector<LatticePoint>& points, int connectivity)
{
  // Neighbors: offsets with at most 1 (6), 2 (18) or 3 (26) non-zero coordinates.
  const int reach = connectivity == 6 ? 1 : connectivity == 18 ? 2 : 3;
  std::set<LatticePoint> unvisited(points.begin(), points.end());
  long long components = 0;
  while (!unvisited.empty())
  {
    ++components;
    std::deque<LatticePoint> queue{ *unvisited.begin() };
    unvisited.erase(unvisited.begin());
    while (!queue.empty())
    {
      const LatticePoint p = queue.front();
      queue.pop_front();
      for (int dz = -1; dz <= 1; ++dz)
      {
        for (int dy = -1; dy <= 1; ++dy)
        {
          for (int dx = -1; dx <= 1; ++dx)
          {
            if (std::abs(dx) + std::abs(dy) + std::abs(dz) > reach)
            {
              continue;
            }
            auto it = unvisited.find({ p[0] + dx, p[1] + dy, p[2] + dz });
            if (it != unvisited.end())
            {
              queue.push_back(*it);
              unvisited.erase(it);
            }
          }
        }
      }
    }
  }
  return components;
}

long long BruteForceComplementComponents(const std::vector<LatticePoint>& points)
{
  if (points.empty())
  {
    return 1;
  }
  LatticePoint lo = points[0], hi = points[0];
  for (const LatticePoint& p : points)
  {
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min(lo[a], p[a] - 1);
      hi[a] = std::max(hi[a], p[a] + 1);
    }
  }
  const int nx = hi[0] - lo[0] + 1, ny = hi[1] - lo[1] + 1, nz = hi[2] - lo[2] + 1;
  auto cell = [&](int x, int y, int z) { return (std::size_t(z) * ny + y) * nx + x; };
  std::vector<char> state(std::size_t(nx) * ny * nz, 0); // 0 empty, 1 set or visited
  for (const LatticePoint& p : points)
  {
    state[cell(p[0] - lo[0], p[1] - lo[1], p[2] - lo[2])] = 1;
  }
  const int steps[6][3] = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 },
    { 0, 0, -1 } };
  long long components = 0;
  for (int z = 0; z < nz; ++z)
  {
    for (int y = 0; y < ny; ++y)
    {
      for (int x = 0; x < nx; ++x)
      {
        if (state[cell(x, y, z)])
        {
          continue;
        }
        ++components;
        std::deque<LatticePoint> queue{ { x, y, z } };
        state[cell(x, y, z)] = 1;
        while (!queue.empty())
        {
          const LatticePoint p = queue.front();
          queue.pop_front();
          for (const auto& s : steps)
          {
            const int qx = p[0] + s[0], qy = p[1] + s[1], qz = p[2] + s[2];
            if (qx >= 0 && qy >= 0 && qz >= 0 && qx < nx && qy < ny && qz < nz &&
              !state[cell(qx, qy, qz)])
            {
              state[cell(qx, qy, qz)] = 1;
              queue.push_back({ qx, qy, qz });
            }
          }
        }
      }
    }
  }
  return components;
}

BruteForceTopologyResult BruteForceTopology(const std::vector<LatticePoint>& points)
{
  BruteForceTopologyResult r;
  r.EulerCharacteristic = BruteForceElements(points).Euler();
  r.B0 = BruteForceComponents(points);
  r.ComplementComponents = BruteForceComplementComponents(points);
  r.B2 = r.ComplementComponents - 1;
  r.B1 = r.B0 + r.B2 - r.EulerCharacteristic;
  return r;
}

std::vector<LatticePoint> PointsOf(const dig::VoxelSet& voxels)
{
  std::vector<LatticePoint> points;
  points.reserve(voxels.Size());
  for (dig::VoxelKey key : voxels.Keys)
  {
    const auto c = dig::UnpackVoxel(key);
    points.push_back({ c[0], c[1], c[2] });
  }
  return points;
}

dig::VoxelSet BallShell(int radius)
{
  const long long r2 = 1LL * radius * radius;
  auto inside = [&](long long x, long long y, long long z) { return x * x + y * y + z * z <= r2; };
  dig::VoxelSet shell;
  for (int z = -radius; z <= radius; ++z)
  {
    for (int y = -radius; y <= radius; ++y)
    {
      for (int x = -radius; x <= radius; ++x)
      {
        if (inside(x, y, z) &&
          (!inside(x + 1, y, z) || !inside(x - 1, y, z) || !inside(x, y + 1, z) ||
            !inside(x, y - 1, z) || !inside(x, y, z + 1) || !inside(x, y, z - 1)))
        {
          shell.PushBack(dig::PackVoxel(x, y, z), dig::NaiveLabel, 0, 0);
        }
      }
    }
  }
  return shell;
}

} // namespace digtest
