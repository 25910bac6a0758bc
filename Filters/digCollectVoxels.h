// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digCollectVoxels.h
 * @brief The parallel, deterministic voxel collection over a triangle soup.
 *
 * CollectVoxels runs a per-triangle producer in parallel (vtkSMPTools) in chunks, so that
 * progress is reported and abort is checked from the calling thread between chunks, then sorts
 * what the producers emitted by (key, label, triangle id) and keeps the first entry per key. The
 * result is therefore identical for any number of threads and any triangle order that keeps the
 * ids: a voxel gets the lowest label (naive before Steiner) and, for that label, the lowest
 * triangle id that produced it.
 */
#ifndef digCollectVoxels_h
#define digCollectVoxels_h

#include "DIGFiltersModule.h"
#include "digMemory.h"
#include "digProgressHooks.h"
#include "digTriangleRaster.h"
#include "digTriangleSoup.h"
#include "digVoxelSet.h"

#include <vtkSMPThreadLocal.h>
#include <vtkSMPTools.h>

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <new>
#include <vector>

namespace dig
{

/// One voxel emitted by a producer, packed into one 128-bit integer so that sorting compares
/// integers: key in the high 64 bits, then label, triangle id and axis. A producer may use label
/// values above SteinerLabel to name Steiner causes (lower values win); CollectVoxels keeps them.
struct VoxelEntry
{
  unsigned __int128 Packed;

  VoxelEntry() = default; // trivial: big entry buffers are not zero-filled before being written
  VoxelEntry(VoxelKey key, std::int32_t triangleId, std::uint8_t label, std::uint8_t axis)
    : Packed((static_cast<unsigned __int128>(key) << 64) | (std::uint64_t(label) << 40) |
        (std::uint64_t(std::uint32_t(triangleId)) << 8) | axis)
  {
  }
  VoxelKey Key() const { return VoxelKey(this->Packed >> 64); }
  std::uint8_t Label() const { return std::uint8_t(std::uint64_t(this->Packed) >> 40); }
  std::int32_t TriangleId() const
  {
    return std::int32_t(std::uint32_t(std::uint64_t(this->Packed) >> 8));
  }
  std::uint8_t Axis() const { return std::uint8_t(this->Packed); }
};

/// Order of CollectVoxels: by key, then label, then triangle id.
inline bool operator<(const VoxelEntry& a, const VoxelEntry& b)
{
  return a.Packed < b.Packed;
}

/// What one thread's producer calls write into.
struct VoxelSink
{
  std::vector<VoxelEntry, BufferAllocator<VoxelEntry>> Entries;
  std::size_t Events = 0;            ///< a count the producer may keep (e.g. jumps found)
  std::size_t Degenerate = 0;        ///< zero-area triangles met (skipped)
  std::vector<std::int32_t> Scratch; ///< reusable per-thread buffer for the producer

  void Emit(const std::array<std::int64_t, 3>& c, std::int32_t triangleId, std::uint8_t label,
    std::uint8_t axis)
  {
    this->Entries.emplace_back(
      PackVoxel(std::int32_t(c[0]), std::int32_t(c[1]), std::int32_t(c[2])), triangleId, label,
      axis);
  }
};

/**
 * Sorts the entries of all sinks by (key, label, triangle id) and keeps the first entry of each
 * key, emptying the sinks. Entries are first distributed into buckets in key order, rows (z, y)
 * or, for a sparse set, slabs of z values; then every bucket is sorted on its own, in parallel.
 */
DIGFILTERS_EXPORT void MergeSinkEntries(std::vector<VoxelSink*>& sinks, VoxelSet& output);

/// The prefilter of CollectVoxels that lets every triangle through.
struct EveryTriangle
{
  bool operator()(const Point3&, const Point3&, const Point3&) const { return true; }
};

/**
 * Runs produce(triangleId, triangle, sink) for every non-degenerate triangle that
 * mayProduce(a, b, c) (the raw vertices) accepts, in parallel, and
 * merges the entries into `output` (MergeSinkEntries): a voxel gets the lowest label any
 * producer gave it and, for that label, the lowest triangle id. Progress goes from
 * `progressBegin` to `progressEnd`. Returns false (output cleared) when aborted. `events`
 * receives the producers' sum, `degenerate` the number of zero-area triangles skipped.
 * `expectedEntries`, an upper estimate of all entries, is reserved in every thread's sink: only
 * the pages a thread writes become memory, and no sink is copied as it grows.
 */
template <typename Producer, typename Prefilter = EveryTriangle>
bool CollectVoxels(const TriangleSoup& soup, Producer&& produce, const ProgressHooks& hooks,
  VoxelSet& output, std::size_t expectedEntries = 0, std::size_t* events = nullptr,
  std::size_t* degenerate = nullptr, double progressBegin = 0.0, double progressEnd = 1.0,
  Prefilter mayProduce = Prefilter())
{
  output.Clear();
  vtkSMPThreadLocal<VoxelSink> sinks;
  const std::size_t n = soup.Size();
  const std::size_t chunks = n < 20000 ? 1 : 20;
  const double span = progressEnd - progressBegin;
  std::atomic<bool> outOfMemory(false);
  for (std::size_t chunk = 0; chunk < chunks; ++chunk)
  {
    if (hooks.Aborted())
    {
      return false;
    }
    const vtkIdType begin = vtkIdType(n * chunk / chunks);
    const vtkIdType end = vtkIdType(n * (chunk + 1) / chunks);
    vtkSMPTools::For(begin, end, 256, [&](vtkIdType first, vtkIdType last) {
      // An exception must not leave a worker thread (std::terminate): it is rethrown below.
      try
      {
        VoxelSink& sink = sinks.Local();
        if (sink.Entries.capacity() < expectedEntries)
        {
          sink.Entries.reserve(expectedEntries);
        }
        for (vtkIdType t = first; t < last; ++t)
        {
          const auto& ids = soup.Triangles[std::size_t(t)];
          if (!mayProduce(soup.Points[std::size_t(ids[0])], soup.Points[std::size_t(ids[1])],
                soup.Points[std::size_t(ids[2])]))
          {
            continue; // the producer would emit nothing (and the triangle is not degenerate)
          }
          const CanonicalTriangle triangle = soup.Triangle(std::size_t(t));
          if (triangle.Degenerate)
          {
            ++sink.Degenerate;
          }
          else
          {
            produce(std::int32_t(t), triangle, sink);
          }
        }
      }
      catch (const std::bad_alloc&)
      {
        outOfMemory = true;
      }
    });
    if (outOfMemory)
    {
      throw std::bad_alloc();
    }
    hooks.Progress(progressBegin + span * 0.8 * double(chunk + 1) / double(chunks));
  }
  if (hooks.Aborted())
  {
    return false;
  }
  std::vector<VoxelSink*> all;
  std::size_t eventSum = 0, degenerateSum = 0;
  for (auto& sink : sinks)
  {
    all.push_back(&sink);
    eventSum += sink.Events;
    degenerateSum += sink.Degenerate;
  }
  MergeSinkEntries(all, output);
  hooks.Progress(progressBegin + span * 0.95);
  if (events)
  {
    *events = eventSum;
  }
  if (degenerate)
  {
    *degenerate = degenerateSum;
  }
  hooks.Progress(progressEnd);
  return true;
}

} // namespace dig

#endif
