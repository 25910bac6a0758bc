// SPDX-License-Identifier: BSD-3-Clause
#include "digTriangleSoup.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>

namespace dig
{

bool NaiveVoxelizer::Execute(const TriangleSoup& soup, VoxelSet& output, const ProgressHooks& hooks,
  std::size_t* degenerate, std::size_t estimate) const
{
  return CollectVoxels(
    soup,
    [](std::int32_t id, const CanonicalTriangle& triangle, VoxelSink& sink) {
      const std::uint8_t axis = std::uint8_t(triangle.FunctionalAxis);
      triangle.ForEachNaiveVoxel(
        [&](const std::array<std::int64_t, 3>& c) { sink.Emit(c, id, NaiveLabel, axis); });
    },
    hooks, output, estimate > 0 ? estimate : EstimateNaiveVoxels(soup, 32), nullptr, degenerate,
    0.0, 1.0, MayHaveNaiveColumn());
}

std::size_t EstimateNaiveVoxels(const TriangleSoup& soup, std::size_t stride)
{
  stride = std::max<std::size_t>(1, stride);
  const std::size_t samples = (soup.Size() + stride - 1) / stride;
  vtkSMPThreadLocal<double> sums(0.0); // without the exemplar a double starts undefined
  vtkSMPTools::For(0, vtkIdType(samples), [&](vtkIdType first, vtkIdType last) {
    double& sum = sums.Local();
    for (vtkIdType k = first; k < last; ++k)
    {
      // Columns of the projection on the functional plane: at most its area, plus half its
      // perimeter (bounded by the L1 perimeter, no square root), plus one. The axis of the
      // largest normal component gives the largest area, whatever the vertex order.
      const auto& ids = soup.Triangles[std::size_t(k) * stride];
      const Point3& a = soup.Points[std::size_t(ids[0])];
      const Point3& b = soup.Points[std::size_t(ids[1])];
      const Point3& c = soup.Points[std::size_t(ids[2])];
      const double e1[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
      const double e2[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
      const double n[3] = { std::fabs(e1[1] * e2[2] - e1[2] * e2[1]),
        std::fabs(e1[2] * e2[0] - e1[0] * e2[2]), std::fabs(e1[0] * e2[1] - e1[1] * e2[0]) };
      const int w = (n[0] >= n[1] && n[0] >= n[2]) ? 0 : (n[1] >= n[2] ? 1 : 2);
      const int u = (w + 1) % 3, v = (w + 2) % 3;
      const double perimeter = std::fabs(e1[u]) + std::fabs(e1[v]) + std::fabs(e2[u]) +
        std::fabs(e2[v]) + std::fabs(c[u] - b[u]) + std::fabs(c[v] - b[v]);
      const double estimate = 0.5 * n[w] + 0.5 * perimeter + 1.0;
      sum += std::isfinite(estimate) ? estimate : 0.0;
    }
  });
  double total = 0.0;
  for (double sum : sums)
  {
    total += sum;
  }
  return std::size_t(std::min(total * double(stride), 1e12));
}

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
  std::vector<std::array<VoxelKey, 4>> ranges(sinks.size(), { { ~VoxelKey(0), 0, ~VoxelKey(0), 0 } });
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
  const std::int64_t minY = std::int64_t(lowY) + MinimumCoordinate, maxY = std::int64_t(highY) + MinimumCoordinate;
  const std::int64_t minZ = std::int64_t(lowZ) + MinimumCoordinate, maxZ = std::int64_t(highZ) + MinimumCoordinate;
  // Buckets in key order: the rows (z, y) of the entries' bounding box when there are no more
  // of them than entries, so that a bucket is one row, sorted by insertion; otherwise slabs of
  // 2^shift z values, no more of them than a sixteenth of the entries (a sparse set spread over
  // a huge range must not get a huge histogram), each sorted by std::sort.
  const std::uint64_t yBase = std::uint64_t(minY - MinimumCoordinate);
  const std::uint64_t zBase = std::uint64_t(minZ - MinimumCoordinate);
  const std::uint64_t rowsPerZ = std::uint64_t(maxY - minY + 1);
  const bool byRow = double(rowsPerZ) * double(maxZ - minZ + 1) <= double(std::max<std::size_t>(1024, total));
  int shift = 0;
  while (!byRow &&
    ((maxZ - minZ) >> shift) + 1 > std::int64_t(std::max<std::size_t>(1024, total / 16)))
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
  std::vector<std::vector<std::size_t>> start(sinks.size(), std::vector<std::size_t>(buckets + 1, 0));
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

std::uint64_t Fingerprint(const TriangleSoup& soup)
{
  // FNV-1a over 64-bit words, with a shift to spread the high bits of each product.
  std::uint64_t hash = 0xcbf29ce484222325ull;
  auto mix = [&hash](std::uint64_t word) {
    hash ^= word;
    hash *= 0x100000001b3ull;
    hash ^= hash >> 29;
  };
  mix(soup.Points.size());
  mix(soup.Triangles.size());
  for (const Point3& p : soup.Points)
  {
    for (double c : p)
    {
      std::uint64_t bits;
      std::memcpy(&bits, &c, sizeof(bits));
      mix(bits);
    }
  }
  for (const auto& t : soup.Triangles)
  {
    for (std::int64_t id : t)
    {
      mix(std::uint64_t(id));
    }
  }
  return hash;
}

} // namespace dig
