// SPDX-License-Identifier: BSD-3-Clause
#include "digCollectVoxels.h"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <memory>

namespace dig
{

namespace
{
/// Sorts the entries of one row (z, y): insertion sort, as a row holds a few entries.
void SortRow(VoxelEntry* begin, VoxelEntry* end)
{
  if (end - begin > 32)
  {
    std::sort(begin, end);
    return;
  }
  for (VoxelEntry* i = begin + 1; i < end; ++i)
  {
    const VoxelEntry value = *i;
    VoxelEntry* j = i;
    for (; j > begin && value < *(j - 1); --j)
    {
      *j = *(j - 1);
    }
    *j = value;
  }
}

} // namespace

void MergeSinkEntries(std::vector<VoxelSink*>& sinks, VoxelSet& output)
{
  output.Clear();
  std::size_t total = 0;
  for (const VoxelSink* sink : sinks)
  {
    total += sink->Entries.size();
  }
  if (total == 0)
  {
    return;
  }
  // The y and z ranges of the entries (a pass over them costs less than tracking every Emit).
  const vtkIdType numberOfSinks = vtkIdType(sinks.size());
  std::vector<std::array<VoxelKey, 4>> ranges(
    sinks.size(), { { ~VoxelKey(0), 0, ~VoxelKey(0), 0 } });
  vtkSMPTools::For(0, numberOfSinks, 1, [&](vtkIdType first, vtkIdType last) {
    for (vtkIdType s = first; s < last; ++s)
    {
      VoxelKey lowZ = ~VoxelKey(0), highZ = 0, lowY = ~VoxelKey(0), highY = 0;
      for (const VoxelEntry& e : sinks[std::size_t(s)]->Entries)
      {
        const VoxelKey key = e.Key();
        const VoxelKey z = key >> (2 * CoordinateBits);
        const VoxelKey y = (key >> CoordinateBits) & ((VoxelKey(1) << CoordinateBits) - 1);
        lowZ = std::min(lowZ, z);
        highZ = std::max(highZ, z);
        lowY = std::min(lowY, y);
        highY = std::max(highY, y);
      }
      ranges[std::size_t(s)] = { { lowY, highY, lowZ, highZ } };
    }
  });
  VoxelKey lowY = ~VoxelKey(0), highY = 0, lowZ = ~VoxelKey(0), highZ = 0;
  for (const auto& range : ranges)
  {
    lowY = std::min(lowY, range[0]);
    highY = std::max(highY, range[1]);
    lowZ = std::min(lowZ, range[2]);
    highZ = std::max(highZ, range[3]);
  }
  const std::int64_t minY = std::int64_t(lowY) + MinimumCoordinate,
                     maxY = std::int64_t(highY) + MinimumCoordinate;
  const std::int64_t minZ = std::int64_t(lowZ) + MinimumCoordinate,
                     maxZ = std::int64_t(highZ) + MinimumCoordinate;
  // Buckets in key order: the rows (z, y) of the entries' bounding box when there are no more
  // of them than entries, so that a bucket is one row, sorted by insertion; otherwise slabs of
  // 2^shift z values, no more of them than a sixteenth of the entries (a sparse set spread over
  // a huge range must not get a huge histogram), each sorted by std::sort.
  const std::uint64_t yBase = std::uint64_t(minY - MinimumCoordinate);
  const std::uint64_t zBase = std::uint64_t(minZ - MinimumCoordinate);
  const std::uint64_t rowsPerZ = std::uint64_t(maxY - minY + 1);
  const bool byRow =
    double(rowsPerZ) * double(maxZ - minZ + 1) <= double(std::max<std::size_t>(1024, total));
  int shift = 0;
  while (
    !byRow && ((maxZ - minZ) >> shift) + 1 > std::int64_t(std::max<std::size_t>(1024, total / 16)))
  {
    ++shift;
  }
  const std::size_t buckets = byRow ? std::size_t(rowsPerZ * std::uint64_t(maxZ - minZ + 1))
                                    : std::size_t(((maxZ - minZ) >> shift) + 1);
  constexpr VoxelKey coordinateMask = (VoxelKey(1) << CoordinateBits) - 1;
  auto bucketOf = [=](const VoxelEntry& e) {
    const VoxelKey key = e.Key();
    const VoxelKey z = (key >> (2 * CoordinateBits)) - zBase;
    return byRow ? std::size_t(z * rowsPerZ + (((key >> CoordinateBits) & coordinateMask) - yBase))
                 : std::size_t(z >> shift);
  };

  // Per sink and bucket: how many entries, then where they go.
  std::vector<std::vector<std::size_t>> start(
    sinks.size(), std::vector<std::size_t>(buckets + 1, 0));
  vtkSMPTools::For(0, numberOfSinks, 1, [&](vtkIdType first, vtkIdType last) {
    for (vtkIdType s = first; s < last; ++s)
    {
      for (const VoxelEntry& e : sinks[std::size_t(s)]->Entries)
      {
        ++start[std::size_t(s)][bucketOf(e)];
      }
    }
  });
  std::vector<std::size_t> bucketStart(buckets + 1, 0);
  std::size_t running = 0;
  for (std::size_t b = 0; b < buckets; ++b)
  {
    bucketStart[b] = running;
    for (auto& sinkStart : start)
    {
      const std::size_t count = sinkStart[b];
      sinkStart[b] = running;
      running += count;
    }
  }
  bucketStart[buckets] = running;

  std::unique_ptr<VoxelEntry[], decltype(&std::free)> entries(
    static_cast<VoxelEntry*>(AllocateBuffer(total * sizeof(VoxelEntry))), &std::free);
  vtkSMPTools::For(0, numberOfSinks, 1, [&](vtkIdType first, vtkIdType last) {
    for (vtkIdType s = first; s < last; ++s)
    {
      std::vector<std::size_t>& next = start[std::size_t(s)];
      for (const VoxelEntry& e : sinks[std::size_t(s)]->Entries)
      {
        entries[next[bucketOf(e)]++] = e;
      }
      decltype(VoxelSink::Entries)().swap(sinks[std::size_t(s)]->Entries);
    }
  });
  start.clear();

  // Sort every bucket and count its distinct keys; then every bucket writes its own part. A
  // task takes many buckets: rows hold a few entries each.
  const vtkIdType grain = vtkIdType(std::max<std::size_t>(16, buckets / 1024));
  std::vector<std::size_t> firstOutput(buckets + 1, 0);
  vtkSMPTools::For(0, vtkIdType(buckets), grain, [&](vtkIdType first, vtkIdType last) {
    for (vtkIdType b = first; b < last; ++b)
    {
      VoxelEntry* begin = entries.get() + bucketStart[std::size_t(b)];
      VoxelEntry* end = entries.get() + bucketStart[std::size_t(b) + 1];
      if (byRow)
      {
        SortRow(begin, end);
      }
      else
      {
        std::sort(begin, end);
      }
      std::size_t distinct = 0;
      for (VoxelEntry* it = begin; it != end; ++it)
      {
        distinct += (it == begin || (it - 1)->Key() != it->Key());
      }
      firstOutput[std::size_t(b) + 1] = distinct;
    }
  });
  for (std::size_t b = 0; b < buckets; ++b)
  {
    firstOutput[b + 1] += firstOutput[b];
  }
  const std::size_t size = firstOutput[buckets];
  output.Keys.resize(size);
  output.Labels.resize(size);
  output.TriangleIds.resize(size);
  output.Axes.resize(size);
  vtkSMPTools::For(0, vtkIdType(buckets), grain, [&](vtkIdType first, vtkIdType last) {
    std::size_t out = firstOutput[std::size_t(first)];
    for (std::size_t i = bucketStart[std::size_t(first)]; i < bucketStart[std::size_t(last)]; ++i)
    {
      // Buckets hold disjoint keys: the first entry of each key run is kept.
      const VoxelEntry& e = entries[i];
      if (i > bucketStart[std::size_t(first)] && entries[i - 1].Key() == e.Key())
      {
        continue;
      }
      output.Keys[out] = e.Key();
      output.Labels[out] = e.Label();
      output.TriangleIds[out] = e.TriangleId();
      output.Axes[out] = e.Axis();
      ++out;
    }
  });
}

} // namespace dig
