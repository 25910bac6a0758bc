// SPDX-License-Identifier: BSD-3-Clause
#include "digGeodesicBFS.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace dig
{

// Rank look-ups dominate: compile a hardware-popcount clone too, picked at run time.
DIG_POPCOUNT_CLONES
bool GeodesicBFS::Execute(const VoxelIndex& index, std::size_t numberOfVoxels,
  const std::vector<std::int64_t>& seeds, GeodesicBFSResult& result, const ProgressHooks& hooks) const
{
  result = GeodesicBFSResult();
  if (this->Connectivity != 6 && this->Connectivity != 18 && this->Connectivity != 26)
  {
    return false;
  }
  // The neighbourhood as 9 rows along x: the linear offset of the row's x-1 cell and which of
  // x-1, x, x+1 (bits 0, 1, 2) the connectivity takes, so that one Window3 serves a row.
  struct Row
  {
    std::int64_t Offset;
    unsigned Allowed;
  };
  std::vector<Row> rows;
  for (int dz = -1; dz <= 1; ++dz)
  {
    for (int dy = -1; dy <= 1; ++dy)
    {
      unsigned allowed = 0;
      for (int dx = -1; dx <= 1; ++dx)
      {
        const int order = (dx != 0) + (dy != 0) + (dz != 0);
        const int largest = this->Connectivity == 6 ? 1 : (this->Connectivity == 18 ? 2 : 3);
        if (order >= 1 && order <= largest)
        {
          allowed |= 1u << (dx + 1);
        }
      }
      if (allowed)
      {
        rows.push_back({ (std::int64_t(dz) * index.Dimensions[1] + dy) * index.Dimensions[0] - 1, allowed });
      }
    }
  }
  result.Distances.assign(numberOfVoxels, -1);
  std::int32_t* distance = result.Distances.data();
  const std::int64_t* linear = index.GetLinearPositions().data();
  // Every voxel enters the queue at most once: the queue is the visiting order.
  std::vector<std::int32_t> queue(numberOfVoxels);
  std::size_t head = 0, tail = 0;
  for (std::int64_t seed : seeds)
  {
    if (seed >= 0 && std::size_t(seed) < numberOfVoxels && distance[seed] < 0)
    {
      distance[seed] = 0;
      queue[tail++] = std::int32_t(seed);
    }
  }
  const std::size_t reportEvery = std::max<std::size_t>(numberOfVoxels / 20, 65536);
  std::size_t nextReport = reportEvery;
  const std::int32_t cutOff = this->CutOff;
  while (head < tail)
  {
    const std::int32_t current = queue[head++];
    const std::int32_t next = distance[current] + 1;
    if (cutOff >= 0 && next > cutOff)
    {
      break; // FIFO order: every voxel still queued is at the cut-off already
    }
    const std::int64_t position = linear[current];
    for (const Row& row : rows)
    {
      std::int64_t before;
      const unsigned window = index.Window3(position + row.Offset, before);
      unsigned present = window & row.Allowed;
      while (present)
      {
        const unsigned bit = unsigned(__builtin_ctz(present));
        present &= present - 1;
        const std::int64_t neighbour = before + __builtin_popcount(window & ((1u << bit) - 1u));
        if (distance[neighbour] < 0)
        {
          distance[neighbour] = next;
          queue[tail++] = std::int32_t(neighbour);
        }
      }
    }
    if (head >= nextReport)
    {
      nextReport += reportEvery;
      hooks.Progress(double(head) / double(numberOfVoxels));
      if (hooks.Aborted())
      {
        return false;
      }
    }
  }
  result.Reached = tail;
  result.MaximumDistance = tail > 0 ? distance[queue[tail - 1]] : -1;
  return true;
}

std::int64_t GeodesicBFS::NearestVoxel(
  const VoxelIndex& index, const std::vector<VoxelKey>& keys, const Point3& point, double tolerance)
{
  if (!(tolerance >= 0.0) || !std::isfinite(point[0]) || !std::isfinite(point[1]) ||
    !std::isfinite(point[2]))
  {
    return -1;
  }
  // The search window: lattice points within the tolerance, clamped to the index box (only it
  // can hold voxels), so that a large tolerance or a far point costs at most one sweep of the
  // box instead of (2 tolerance)^3 look-ups. Computed in double: no integer overflow.
  const double radius = std::ceil(tolerance) + 1.0;
  std::array<std::int64_t, 3> lo, hi;
  for (int a = 0; a < 3; ++a)
  {
    const double c = std::floor(point[a] + 0.5);
    const double first = double(index.Origin[a]);
    const double last = first + double(index.Dimensions[a]) - 1.0;
    if (c + radius < first || c - radius > last)
    {
      return -1;
    }
    lo[a] = std::int64_t(std::max(c - radius, first));
    hi[a] = std::int64_t(std::min(c + radius, last));
  }
  std::int64_t best = -1;
  double bestDistance = tolerance * tolerance;
  for (std::int64_t z = lo[2]; z <= hi[2]; ++z)
  {
    for (std::int64_t y = lo[1]; y <= hi[1]; ++y)
    {
      for (std::int64_t x = lo[0]; x <= hi[0]; ++x)
      {
        const std::int64_t at = index.Find(std::int32_t(x), std::int32_t(y), std::int32_t(z));
        if (at < 0)
        {
          continue;
        }
        const double d2 = (x - point[0]) * (x - point[0]) + (y - point[1]) * (y - point[1]) +
          (z - point[2]) * (z - point[2]);
        if (d2 < bestDistance || (d2 == bestDistance && (best < 0 || keys[at] < keys[best])))
        {
          bestDistance = d2;
          best = at;
        }
      }
    }
  }
  return best;
}

} // namespace dig
