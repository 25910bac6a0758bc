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

/// The lattice rows and z layers the entries span (offset coordinates, as in the keys).
struct EntryRange
{
  VoxelKey LowY = ~VoxelKey(0), HighY = 0, LowZ = ~VoxelKey(0), HighZ = 0;

  void Add(const EntryRange& other)
  {
    this->LowY = std::min(this->LowY, other.LowY);
    this->HighY = std::max(this->HighY, other.HighY);
    this->LowZ = std::min(this->LowZ, other.LowZ);
    this->HighZ = std::max(this->HighZ, other.HighZ);
  }
};

/// The y and z ranges of all the entries, in parallel over the sinks (a pass over them costs
/// less than tracking every Emit).
EntryRange RangeOfEntries(const std::vector<VoxelSink*>& sinks)
{
  std::vector<EntryRange> ranges(sinks.size());
  vtkSMPTools::For(0, vtkIdType(sinks.size()), 1, [&](vtkIdType first, vtkIdType last) {
    for (vtkIdType s = first; s < last; ++s)
    {
      EntryRange range;
      for (const VoxelEntry& e : sinks[std::size_t(s)]->Entries)
      {
        const VoxelKey key = e.Key();
        const VoxelKey z = key >> (2 * CoordinateBits);
        const VoxelKey y = (key >> CoordinateBits) & ((VoxelKey(1) << CoordinateBits) - 1);
        range.LowZ = std::min(range.LowZ, z);
        range.HighZ = std::max(range.HighZ, z);
        range.LowY = std::min(range.LowY, y);
        range.HighY = std::max(range.HighY, y);
      }
      ranges[std::size_t(s)] = range;
    }
  });
  EntryRange all;
  for (const EntryRange& range : ranges)
  {
    all.Add(range);
  }
  return all;
}

/// Buckets in key order: the rows (z, y) of the entries' bounding box when there are no more
/// of them than entries, so that a bucket is one row, sorted by insertion; otherwise slabs of
/// 2^Shift z values, no more of them than a sixteenth of the entries (a sparse set spread over
/// a huge range must not get a huge histogram), each sorted by std::sort.
struct Bucketing
{
  bool ByRow = false;
  int Shift = 0;
  std::size_t Buckets = 0;
  VoxelKey YBase = 0, ZBase = 0, RowsPerZ = 0;

  Bucketing(const EntryRange& range, std::size_t total)
  {
    this->YBase = range.LowY;
    this->ZBase = range.LowZ;
    this->RowsPerZ = range.HighY - range.LowY + 1;
    const VoxelKey layers = range.HighZ - range.LowZ + 1;
    this->ByRow =
      double(this->RowsPerZ) * double(layers) <= double(std::max<std::size_t>(1024, total));
    while (!this->ByRow &&
      ((layers - 1) >> this->Shift) + 1 > VoxelKey(std::max<std::size_t>(1024, total / 16)))
    {
      ++this->Shift;
    }
    this->Buckets = this->ByRow ? std::size_t(this->RowsPerZ * layers)
                                : std::size_t(((layers - 1) >> this->Shift) + 1);
  }

  std::size_t Of(const VoxelEntry& e) const
  {
    constexpr VoxelKey coordinateMask = (VoxelKey(1) << CoordinateBits) - 1;
    const VoxelKey key = e.Key();
    const VoxelKey z = (key >> (2 * CoordinateBits)) - this->ZBase;
    return this->ByRow
      ? std::size_t(z * this->RowsPerZ + (((key >> CoordinateBits) & coordinateMask) - this->YBase))
      : std::size_t(z >> this->Shift);
  }
};

using EntryBuffer = std::unique_ptr<VoxelEntry[], decltype(&std::free)>;

/// Moves every sink's entries into one buffer, bucket after bucket (a counting sort by bucket;
/// within a bucket, sink order), and empties the sinks. `bucketStart` gets each bucket's first
/// entry, and the total at the end.
EntryBuffer DistributeIntoBuckets(std::vector<VoxelSink*>& sinks, const Bucketing& bucketing,
  std::size_t total, std::vector<std::size_t>& bucketStart)
{
  const std::size_t buckets = bucketing.Buckets;
  // Per sink and bucket: how many entries, then where they go. The bucket-sized vectors (a row
  // each: megabytes) on huge pages, as they are fresh memory on every call.
  std::vector<std::vector<std::size_t>> start(sinks.size());
  for (auto& sinkStart : start)
  {
    ResizeOnHugePages(sinkStart, buckets + 1);
  }
  vtkSMPTools::For(0, vtkIdType(sinks.size()), 1, [&](vtkIdType first, vtkIdType last) {
    for (vtkIdType s = first; s < last; ++s)
    {
      for (const VoxelEntry& e : sinks[std::size_t(s)]->Entries)
      {
        ++start[std::size_t(s)][bucketing.Of(e)];
      }
    }
  });
  bucketStart.clear();
  ResizeOnHugePages(bucketStart, buckets + 1);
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

  EntryBuffer entries(
    static_cast<VoxelEntry*>(AllocateBuffer(total * sizeof(VoxelEntry))), &std::free);
  vtkSMPTools::For(0, vtkIdType(sinks.size()), 1, [&](vtkIdType first, vtkIdType last) {
    for (vtkIdType s = first; s < last; ++s)
    {
      std::vector<std::size_t>& next = start[std::size_t(s)];
      for (const VoxelEntry& e : sinks[std::size_t(s)]->Entries)
      {
        entries[next[bucketing.Of(e)]++] = e;
      }
      decltype(VoxelSink::Entries)().swap(sinks[std::size_t(s)]->Entries);
    }
  });
  return entries;
}

/// Sorts every bucket and counts its distinct keys; then every bucket writes its own part of
/// `output`, the first entry of each key run. A task takes many buckets: rows hold a few
/// entries each.
void SortBucketsIntoVoxels(VoxelEntry* entries, const std::vector<std::size_t>& bucketStart,
  const Bucketing& bucketing, VoxelSet& output)
{
  const std::size_t buckets = bucketing.Buckets;
  const vtkIdType grain = vtkIdType(std::max<std::size_t>(16, buckets / 1024));
  std::vector<std::size_t> firstOutput;
  ResizeOnHugePages(firstOutput, buckets + 1);
  vtkSMPTools::For(0, vtkIdType(buckets), grain, [&](vtkIdType first, vtkIdType last) {
    for (vtkIdType b = first; b < last; ++b)
    {
      VoxelEntry* begin = entries + bucketStart[std::size_t(b)];
      VoxelEntry* end = entries + bucketStart[std::size_t(b) + 1];
      if (bucketing.ByRow)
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
  output.Resize(size); // on huge pages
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
  const Bucketing bucketing(RangeOfEntries(sinks), total);
  std::vector<std::size_t> bucketStart;
  const EntryBuffer entries = DistributeIntoBuckets(sinks, bucketing, total, bucketStart);
  SortBucketsIntoVoxels(entries.get(), bucketStart, bucketing, output);
}

} // namespace dig
