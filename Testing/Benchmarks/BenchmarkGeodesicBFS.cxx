// SPDX-License-Identifier: BSD-3-Clause
// Benchmark (not a test): dig::GeodesicBFS on the shell of a Resolution-512 torus, against a
// plain BFS over a hash set of packed voxel keys, in the same process on the same voxels.
//
//   BenchmarkGeodesicBFS [runs = 7] [resolution = 512] [nu = 512] [nv = 256]
//
// Prints the number of voxels, the median time of each BFS over the runs, the voxels settled
// per second (median) and the ratio. The BFS itself runs on one thread (it is sequential); the
// voxelization before it uses vtkSMPTools as configured (VTK_SMP_BACKEND_IN_USE).
#include "digGeodesicBFS.h"
#include "digImageBridge.h"
#include "digTestMeshes.h"
#include "vtkGracefulRepair.h"
#include "vtkNaiveVoxelize.h"

#include <vtkImageData.h>
#include <vtkNew.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace
{
using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b)
{
  return std::chrono::duration<double>(b - a).count();
}

double Median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// The reference: textbook BFS, domain in a std::unordered_set of packed keys, distances in a
// std::unordered_map, a vector as the FIFO. Neighbour keys are formed by adding the packed
// offset (every coordinate field holds x - MinimumCoordinate > 0, so +-1 never borrows across
// fields for the coordinates a mesh produces).
struct HashBFSResult
{
  std::size_t Reached = 0;
  int MaximumDistance = -1;
  long long DistanceSum = 0;
};

HashBFSResult HashBFS(const std::unordered_set<dig::VoxelKey>& domain, dig::VoxelKey seed)
{
  std::vector<dig::VoxelKey> offsets;
  for (int dz = -1; dz <= 1; ++dz)
  {
    for (int dy = -1; dy <= 1; ++dy)
    {
      for (int dx = -1; dx <= 1; ++dx)
      {
        if (dx || dy || dz)
        {
          const std::int64_t o = (std::int64_t(dz) << (2 * dig::CoordinateBits)) +
            (std::int64_t(dy) << dig::CoordinateBits) + dx;
          offsets.push_back(dig::VoxelKey(o));
        }
      }
    }
  }
  std::unordered_map<dig::VoxelKey, int> distance;
  distance.reserve(domain.size());
  std::vector<dig::VoxelKey> queue;
  queue.reserve(domain.size());
  distance[seed] = 0;
  queue.push_back(seed);
  HashBFSResult result;
  for (std::size_t head = 0; head < queue.size(); ++head)
  {
    const dig::VoxelKey current = queue[head];
    const int next = distance[current] + 1;
    for (dig::VoxelKey offset : offsets)
    {
      const dig::VoxelKey neighbour = current + offset;
      if (domain.count(neighbour) && distance.emplace(neighbour, next).second)
      {
        queue.push_back(neighbour);
      }
    }
  }
  result.Reached = queue.size();
  for (const auto& entry : distance)
  {
    result.MaximumDistance = std::max(result.MaximumDistance, entry.second);
    result.DistanceSum += entry.second;
  }
  return result;
}
} // namespace

int main(int argc, char* argv[])
{
  const int runs = argc > 1 ? std::max(5, std::atoi(argv[1])) : 7;
  const int resolution = argc > 2 ? std::atoi(argv[2]) : 512;
  const int nu = argc > 3 ? std::atoi(argv[3]) : 512;
  const int nv = argc > 4 ? std::atoi(argv[4]) : 256;

  const auto t0 = Clock::now();
  auto torus = digtest::MakeTorus(1.0, 0.4, nu, nv);
  vtkNew<vtkNaiveVoxelize> voxelize;
  voxelize->SetInputData(torus);
  voxelize->SetResolution(resolution);
  vtkNew<vtkGracefulRepair> repair;
  repair->SetInputConnection(voxelize->GetOutputPort());
  repair->SetSourceData(torus);
  repair->Update();
  dig::VoxelSet voxels;
  double xi = 0;
  std::string error;
  if (!dig::ReadVoxelSet(repair->GetOutput(), voxels, xi, error))
  {
    std::fprintf(stderr, "BenchmarkGeodesicBFS: %s\n", error.c_str());
    return 1;
  }
  const auto t1 = Clock::now();
  std::printf("torus %dx%d (%lld triangles), Resolution %d: %zu voxels (%zu Steiner), "
              "set-up %.2f s\n",
    nu, nv, static_cast<long long>(torus->GetNumberOfCells()), resolution, voxels.Size(),
    voxels.CountLabel(dig::SteinerLabel), Seconds(t0, t1));

  // Index (built once per set, as vtkGeodesicBFS does) and hash set, timed for information.
  std::vector<double> indexTimes, hashBuildTimes, bfsTimes, hashTimes;
  dig::VoxelIndex index;
  std::unordered_set<dig::VoxelKey> hashSet;
  for (int run = 0; run < runs; ++run)
  {
    const auto a = Clock::now();
    index.Build(voxels.Keys);
    const auto b = Clock::now();
    hashSet = std::unordered_set<dig::VoxelKey>(voxels.Keys.begin(), voxels.Keys.end());
    const auto c = Clock::now();
    indexTimes.push_back(Seconds(a, b));
    hashBuildTimes.push_back(Seconds(b, c));
  }

  const std::vector<std::int64_t> seeds = { 0 };
  dig::GeodesicBFS bfs; // 26-connectivity, no cut-off
  dig::GeodesicBFSResult result;
  HashBFSResult reference;
  bool agree = true;
  for (int run = 0; run < runs; ++run)
  {
    const auto a = Clock::now();
    if (!bfs.Execute(index, voxels.Size(), seeds, result))
    {
      std::fprintf(stderr, "BenchmarkGeodesicBFS: the BFS failed\n");
      return 1;
    }
    const auto b = Clock::now();
    reference = HashBFS(hashSet, voxels.Keys.front());
    const auto c = Clock::now();
    bfsTimes.push_back(Seconds(a, b));
    hashTimes.push_back(Seconds(b, c));
    long long sum = 0;
    for (std::int32_t d : result.Distances)
    {
      sum += d;
    }
    agree = agree && reference.Reached == result.Reached &&
      reference.MaximumDistance == result.MaximumDistance && reference.DistanceSum == sum;
  }

  const double bfsMedian = Median(bfsTimes), hashMedian = Median(hashTimes);
  const double settled = double(result.Reached);
  std::printf("reached %zu of %zu voxels, maximum distance %d; hash reference %s\n",
    result.Reached, voxels.Size(), result.MaximumDistance,
    agree ? "agrees (reached, maximum, sum of distances)" : "DISAGREES");
  std::printf("median of %d runs (min .. max):\n", runs);
  std::printf("  VoxelIndex build        %8.2f ms (%.2f .. %.2f)\n", 1e3 * Median(indexTimes),
    1e3 * *std::min_element(indexTimes.begin(), indexTimes.end()),
    1e3 * *std::max_element(indexTimes.begin(), indexTimes.end()));
  std::printf("  unordered_set build     %8.2f ms (%.2f .. %.2f)\n", 1e3 * Median(hashBuildTimes),
    1e3 * *std::min_element(hashBuildTimes.begin(), hashBuildTimes.end()),
    1e3 * *std::max_element(hashBuildTimes.begin(), hashBuildTimes.end()));
  std::printf("  dig::GeodesicBFS        %8.2f ms (%.2f .. %.2f)  %7.2f M voxels/s\n",
    1e3 * bfsMedian, 1e3 * *std::min_element(bfsTimes.begin(), bfsTimes.end()),
    1e3 * *std::max_element(bfsTimes.begin(), bfsTimes.end()), settled / bfsMedian / 1e6);
  std::printf("  hash-set reference BFS  %8.2f ms (%.2f .. %.2f)  %7.2f M voxels/s\n",
    1e3 * hashMedian, 1e3 * *std::min_element(hashTimes.begin(), hashTimes.end()),
    1e3 * *std::max_element(hashTimes.begin(), hashTimes.end()), settled / hashMedian / 1e6);
  std::printf("  ratio (hash time / GeodesicBFS time): %.1fx\n", hashMedian / bfsMedian);
  return agree ? 0 : 1;
}
