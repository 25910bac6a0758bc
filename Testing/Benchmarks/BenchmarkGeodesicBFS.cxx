// SPDX-License-Identifier: BSD-3-Clause
// Benchmark (not a test): dig::GeodesicBFS on the shell of a Resolution-512 torus, against a
// plain BFS over a hash set of packed voxel keys, in the same process on the same voxels.
//
//   BenchmarkGeodesicBFS [runs = 7] [resolution = 512] [nu = 512] [nv = 256]
//
// Each measurement runs once cold (left out of the medians) and then `runs` times. Prints the
// number of voxels and, as medians over the warm runs (min .. max), the times of:
// - VoxelIndex build and unordered_set build (each BFS's domain structure, built once per set);
// - GeodesicBFS::Execute, the whole call: allocating and initialising the distances and the
//   visited bits, then the search (the same result object each run, so its memory is reused);
// - its set-up alone (Execute with MaximumDistance 0: every allocation and initialisation, no
//   search), and the search alone = Execute - set-up: the voxels settled per second of the
//   BFS proper;
// - the first Execute of the process (its result memory may be fresh: Documentation/Design.md
// section 9);
// - the hash-set reference BFS, and vtkGeodesicBFS (the whole filter on the repaired image:
//   reading the voxels from the image, the index, the BFS and the output array) for context.
// Voxels per second are given per wall second and per CPU second (the CPU time of the process:
// on a loaded machine the wall time also holds time the thread waited for a core); the load
// average is printed before and after. Everything runs on one thread except the voxelization set
// up before it (vtkSMPTools as configured, VTK_SMP_BACKEND_IN_USE).
#include "digBenchmarkSupport.h"
#include "digGeodesicBFS.h"
#include "digMeshInput.h"
#include "digNames.h"
#include "digPipelineHelpers.h"
#include "digTestChain.h"
#include "digTestMeshes.h"
#include "digVoxelDataIO.h"
#include "digVoxelSet.h"
#include "vtkGeodesicBFS.h"

#include <vtkImageData.h>
#include <vtkNew.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace
{
using namespace digbench;

/// Process CPU time (all threads), seconds.
double CpuSeconds()
{
  return ProcessUsage::Now().Cpu;
}

// The reference: textbook BFS, domain in a std::unordered_set of packed keys, distances in a
// std::unordered_map, a vector as the FIFO. Neighbor keys are formed by adding the packed
// offset (every coordinate field holds x - MinimumCoordinate > 0, so +-1 never borrows across
// fields for the coordinates a mesh produces).
struct HashBFSResult
{
  std::size_t Reached = 0;
  int LargestDistanceReached = -1;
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
      const dig::VoxelKey neighbor = current + offset;
      if (domain.count(neighbor) && distance.emplace(neighbor, next).second)
      {
        queue.push_back(neighbor);
      }
    }
  }
  result.Reached = queue.size();
  for (const auto& entry : distance)
  {
    result.LargestDistanceReached = std::max(result.LargestDistanceReached, entry.second);
    result.DistanceSum += entry.second;
  }
  return result;
}
} // namespace

int main(int argc, char* argv[])
{
  const int runs = (argc > 1 ? std::max(5, std::atoi(argv[1])) : 7) + 1; // + the first, cold run
  const int resolution = argc > 2 ? std::atoi(argv[2]) : 512;
  const int nu = argc > 3 ? std::atoi(argv[3]) : 512;
  const int nv = argc > 4 ? std::atoi(argv[4]) : 256;

  const std::string loadBefore = LoadAverage();
  const auto t0 = Clock::now();
  auto torus = digtest::MakeTorus(1.0, 0.4, nu, nv);
  const vtkSmartPointer<vtkImageData> repaired = digtest::Repaired(torus, resolution);
  dig::VoxelSet voxels;
  double xi = 0;
  std::string error;
  if (!dig::ReadVoxelSet(repaired, voxels, xi, error))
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
  std::vector<double> indexTimes, hashBuildTimes;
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
  dig::GeodesicBFS setUp;
  setUp.MaximumDistance = 0; // the seed only: allocation and initialisation, no search
  dig::GeodesicBFSResult result, seedOnly;
  HashBFSResult reference;
  bool agree = true;
  double firstCall = 0;
  std::vector<double> bfsTimes, bfsCpuTimes, setUpTimes, hashTimes;
  for (int run = 0; run < runs; ++run)
  {
    const auto a = Clock::now();
    const double cpuA = CpuSeconds();
    if (!bfs.Execute(index, voxels.Size(), seeds, result))
    {
      std::fprintf(stderr, "BenchmarkGeodesicBFS: the BFS failed\n");
      return 1;
    }
    const double cpuB = CpuSeconds();
    const auto b = Clock::now();
    setUp.Execute(index, voxels.Size(), seeds, seedOnly);
    const auto c = Clock::now();
    reference = HashBFS(hashSet, voxels.Keys.front());
    const auto d = Clock::now();
    long long sum = 0;
    for (std::int32_t distance : result.Distances)
    {
      sum += distance;
    }
    agree = agree && reference.Reached == result.Reached &&
      reference.LargestDistanceReached == result.LargestDistanceReached &&
      reference.DistanceSum == sum;
    if (run == 0)
    {
      firstCall = Seconds(a, b); // the first touch of the result's memory
      continue;
    }
    bfsTimes.push_back(Seconds(a, b));
    bfsCpuTimes.push_back(cpuB - cpuA);
    setUpTimes.push_back(Seconds(b, c));
    hashTimes.push_back(Seconds(c, d));
  }

  // The whole filter, for context: its time is mostly the dense image (Documentation/Design.md
  // section 9).
  std::vector<double> filterTimes;
  vtkNew<vtkGeodesicBFS> filter;
  filter->SetInputData(repaired);
  for (int run = 0; run < runs; ++run)
  {
    filter->Modified();
    const auto a = Clock::now();
    filter->Update();
    if (run > 0)
    {
      filterTimes.push_back(Seconds(a, Clock::now()));
    }
  }

  const double settled = double(result.Reached);
  const double bfsMedian = Median(bfsTimes), hashMedian = Median(hashTimes);
  const double searchMedian = bfsMedian - Median(setUpTimes);
  std::printf("reached %zu of %zu voxels, maximum distance %d; hash reference %s\n", result.Reached,
    voxels.Size(), result.LargestDistanceReached,
    agree ? "agrees (reached, maximum, sum of distances)" : "DISAGREES");
  auto line = [&](const char* what, const std::vector<double>& times, bool rate) {
    std::printf("  %-34s %8.2f ms (%.2f .. %.2f)", what, 1e3 * Median(times),
      1e3 * *std::min_element(times.begin(), times.end()),
      1e3 * *std::max_element(times.begin(), times.end()));
    if (rate)
    {
      std::printf("  %7.2f M voxels/s", settled / Median(times) / 1e6);
    }
    std::printf("\n");
  };
  std::printf(
    "median of %d warm runs (min .. max; the first run is left out, see below):\n", runs - 1);
  indexTimes.erase(indexTimes.begin());
  hashBuildTimes.erase(hashBuildTimes.begin());
  line("VoxelIndex build", indexTimes, false);
  line("unordered_set build", hashBuildTimes, false);
  line("GeodesicBFS::Execute (whole call)", bfsTimes, true);
  std::printf("  %-34s %8.2f ms                %7.2f M voxels/s per CPU second\n",
    "  the same, CPU time", 1e3 * Median(bfsCpuTimes), settled / Median(bfsCpuTimes) / 1e6);
  line("  set-up alone (MaximumDistance 0)", setUpTimes, false);
  std::printf("  %-34s %8.2f ms                %7.2f M voxels/s\n",
    "  search alone (call - set-up)", 1e3 * searchMedian, settled / searchMedian / 1e6);
  line("hash-set reference BFS", hashTimes, true);
  line("vtkGeodesicBFS filter (image)", filterTimes, false);
  std::printf("  %-34s %8.2f ms (the first of the process)\n", "first GeodesicBFS::Execute call",
    1e3 * firstCall);
  std::printf("ratio (hash time / GeodesicBFS time): %.1fx whole call, %.1fx search alone\n",
    hashMedian / bfsMedian, hashMedian / searchMedian);
  std::printf("load average before %s, after %s\n", loadBefore.c_str(), LoadAverage().c_str());
  return agree ? 0 : 1;
}
