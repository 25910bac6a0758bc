// SPDX-License-Identifier: BSD-3-Clause
#include "digGeodesicBFS.h"

#include "digMemory.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <memory>

#if defined(__GNUC__)
#define DIG_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define DIG_ALWAYS_INLINE inline
#endif

namespace dig
{

namespace
{
// The neighborhood is walked as 9 rows along x, row r = 3 (dz + 1) + (dy + 1) starting at the
// cell (x - 1, y + dy, z + dz): RowCells(c)[r] says which of its cells x - 1, x, x + 1 (bits 0,
// 1, 2) connectivity c takes.
constexpr std::array<unsigned, 9> RowCells(int connectivity)
{
  std::array<unsigned, 9> cells{};
  const int largest = connectivity == 6 ? 1 : (connectivity == 18 ? 2 : 3);
  for (int r = 0; r < 9; ++r)
  {
    const int order = (r / 3 != 1) + (r % 3 != 1); // nonzero dz, dy
    cells[std::size_t(r)] =
      (order + 1 <= largest ? 5u : 0u) | (order >= 1 && order <= largest ? 2u : 0u);
  }
  return cells;
}

// For a 3-cell window (bit k: cell k present): the present cells of a row take consecutive list
// positions, Rank + j for the j-th. Compact[cells][window] has bit j set for each present cell
// the connectivity takes; Select[window][j] is the cell k of the j-th present one.
struct WindowTables
{
  std::uint8_t Compact[8][8];
  std::uint8_t Select[8][3];
  constexpr WindowTables()
    : Compact()
    , Select()
  {
    for (unsigned cells = 0; cells < 8; ++cells)
    {
      for (unsigned window = 0; window < 8; ++window)
      {
        unsigned j = 0, bits = 0;
        for (unsigned k = 0; k < 3; ++k)
        {
          if (window & (1u << k))
          {
            bits |= (cells & (1u << k)) ? 1u << j : 0u;
            this->Select[window][j] = std::uint8_t(k);
            ++j;
          }
        }
        this->Compact[cells][window] = std::uint8_t(bits);
      }
    }
  }
};
constexpr WindowTables Tables;

// One level's voxels (linear positions): grown without initialising, as every entry is written
// before it is read.
class LevelBuffer
{
public:
  void Reserve(std::size_t size)
  {
    if (size > this->Capacity)
    {
      this->Capacity = std::max(size, 2 * this->Capacity);
      this->Voxels.reset(new std::int64_t[this->Capacity]);
    }
  }
  std::int64_t* Data() const { return this->Voxels.get(); }

private:
  std::unique_ptr<std::int64_t[]> Voxels;
  std::size_t Capacity = 0;
};

struct Search
{
  const VoxelIndex& Index;
  std::int32_t* Distance; // per list position
  std::uint64_t* Visited; // one bit per list position, with a spare last word
  std::int64_t* Next;     // the level being settled, with room for all it can hold
  std::size_t NextSize;

  // Visited bits of the list positions rank, rank + 1, rank + 2 (bits 0, 1, 2).
  unsigned VisitedWindow(std::int64_t rank) const { return ThreeBitsAt(this->Visited, rank); }

  void Settle(std::int64_t rank, std::int64_t linear, std::int32_t distance)
  {
    this->Visited[std::size_t(rank >> 6)] |= std::uint64_t(1) << (rank & 63);
    this->Distance[rank] = distance;
    this->Next[this->NextSize++] = linear;
  }

  // Settles the unvisited neighbors of the voxels [first, last) at distance `next`. Templated
  // on the connectivity so that each row's cell mask is a constant. An empty row costs one
  // look-up; the rank and the visited bits are read only for rows with members.
  template <int Connectivity>
  DIG_ALWAYS_INLINE void Expand(const std::int64_t* first, const std::int64_t* last,
    const std::int64_t (&rowOffset)[9], std::int32_t next)
  {
    constexpr std::array<unsigned, 9> cells = RowCells(Connectivity);
    for (const std::int64_t* voxel = first; voxel != last; ++voxel)
    {
      // The frontier is in search order, not memory order (VoxelIndex::Prefetch).
      if (std::size_t(last - voxel) > SearchPrefetchDistance)
      {
#pragma GCC unroll 9
        for (std::size_t r = 0; r < 9; ++r)
        {
          if (cells[r] != 0)
          {
            this->Index.Prefetch(voxel[SearchPrefetchDistance] + rowOffset[r]);
          }
        }
      }
#pragma GCC unroll 9
      for (std::size_t r = 0; r < 9; ++r)
      {
        if (cells[r] == 0)
        {
          continue;
        }
        const std::int64_t at = *voxel + rowOffset[r];
        const unsigned window = this->Index.Window3(at);
        if (!(window & cells[r]))
        {
          continue;
        }
        const std::int64_t before = this->Index.Rank(at);
        unsigned fresh = Tables.Compact[cells[r]][window] & ~this->VisitedWindow(before);
        while (fresh)
        {
          const unsigned j = unsigned(__builtin_ctz(fresh));
          this->Settle(before + j, at + Tables.Select[window][j], next);
          fresh &= fresh - 1;
        }
      }
    }
  }
};
} // namespace

// Shifts, masks and popcounts dominate: besides the POPCNT clone (DIG_POPCOUNT_CLONES), one for
// x86-64-v3, whose BMI2 shifts and masks save about a fifth of the instructions; picked at run
// time.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define DIG_BFS_CLONES __attribute__((target_clones("arch=x86-64-v3", "popcnt", "default")))
#else
#define DIG_BFS_CLONES DIG_POPCOUNT_CLONES
#endif

DIG_BFS_CLONES
bool GeodesicBFS::Execute(const VoxelIndex& index, std::size_t numberOfVoxels,
  const std::vector<std::int64_t>& seeds, GeodesicBFSResult& result,
  const ProgressHooks& hooks) const
{
  // Reset, keeping the capacity of Distances: a caller that reuses the result reuses its pages.
  result.Distances.clear();
  result.LargestDistanceReached = -1;
  result.Reached = 0;
  if (this->Connectivity != 6 && this->Connectivity != 18 && this->Connectivity != 26)
  {
    return false;
  }
  std::int64_t rowOffset[9];
  for (int r = 0; r < 9; ++r)
  {
    rowOffset[r] =
      (std::int64_t(r / 3 - 1) * index.Dimensions[1] + (r % 3 - 1)) * index.Dimensions[0] - 1;
  }
  // Per list position, not per grid cell: visited bits take n / 8 bytes and stay in cache. Only
  // two levels are held, as linear positions: on a shell they are small and stay warm too.
  ReserveOnHugePages(result.Distances, numberOfVoxels);
  result.Distances.assign(numberOfVoxels, -1);
  std::vector<std::uint64_t> visited(numberOfVoxels / 64 + 2, 0);
  const std::int64_t* linear = index.GetLinearPositions().data();
  LevelBuffer frontier, next;
  next.Reserve(std::min(seeds.size(), numberOfVoxels));
  Search search{ index, result.Distances.data(), visited.data(), next.Data(), 0 };
  for (std::int64_t seed : seeds)
  {
    if (seed >= 0 && std::size_t(seed) < numberOfVoxels && result.Distances[std::size_t(seed)] < 0)
    {
      search.Settle(seed, linear[seed], 0);
    }
  }
  std::size_t reached = search.NextSize;
  result.LargestDistanceReached = reached > 0 ? 0 : -1;
  // A level is expanded in chunks that end where a progress report is due.
  const std::size_t reportEvery = std::max<std::size_t>(numberOfVoxels / 20, 65536);
  std::size_t expanded = 0, nextReport = reportEvery;
  for (std::int32_t level = 0;
       search.NextSize > 0 && (this->MaximumDistance < 0 || level < this->MaximumDistance); ++level)
  {
    std::swap(frontier, next);
    const std::size_t size = search.NextSize;
    // Each voxel settles at most Connectivity neighbors, and no more than are unreached.
    next.Reserve(std::min(size * std::size_t(this->Connectivity), numberOfVoxels - reached));
    search.Next = next.Data();
    search.NextSize = 0;
    const std::int64_t* voxels = frontier.Data();
    for (std::size_t first = 0; first < size;)
    {
      const std::size_t last = std::min(size, first + (nextReport - expanded));
      switch (this->Connectivity)
      {
        case 6:
          search.Expand<6>(voxels + first, voxels + last, rowOffset, level + 1);
          break;
        case 18:
          search.Expand<18>(voxels + first, voxels + last, rowOffset, level + 1);
          break;
        default:
          search.Expand<26>(voxels + first, voxels + last, rowOffset, level + 1);
          break;
      }
      expanded += last - first;
      first = last;
      if (expanded == nextReport)
      {
        nextReport += reportEvery;
        hooks.Progress(double(expanded) / double(numberOfVoxels));
        if (hooks.Aborted())
        {
          return false;
        }
      }
    }
    reached += search.NextSize;
    if (search.NextSize > 0)
    {
      result.LargestDistanceReached = level + 1;
    }
  }
  result.Reached = reached;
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
