// SPDX-License-Identifier: BSD-3-Clause
#include "digGracefulRepair.h"

#include "digCollectVoxels.h"
#include "digFixedChunks.h"
#include "digNaiveVoxelize.h"

#include <algorithm>
#include <vector>

namespace dig
{

bool GracefulRepairer::Execute(const TriangleSoup& soup, VoxelSet& output,
  GracefulRepairStatistics& statistics, const ProgressHooks& hooks) const
{
  VoxelSet naive;
  ProgressHooks naiveHooks = hooks;
  naiveHooks.Report = [&hooks](double p) { hooks.Progress(0.5 * p); };
  ProgressHooks repairHooks = hooks;
  repairHooks.Report = [&hooks](double p) { hooks.Progress(0.5 + 0.5 * p); };
  return NaiveVoxelizer().Execute(soup, naive, naiveHooks) &&
    this->Repair(soup, naive, output, statistics, repairHooks);
}

namespace
{
/// Merges the sorted voxel lists `a` and `b` into `output` (which must differ from both), in
/// parallel: fixed chunks of a's entries, each with the entries of b whose keys fall among
/// theirs, so that equal keys meet in one chunk. `takeA(i)` says whether a's entry i is kept;
/// b's entry is dropped when its key is that of a kept entry of a. A first pass counts each
/// chunk's entries, a second writes them at their place: the output does not depend on the
/// number of threads.
template <typename TakeA>
void MergeSorted(const VoxelSet& a, const VoxelSet& b, VoxelSet& output, const TakeA& takeA)
{
  // Small enough that the tests' sets (a few thousand voxels) span several chunks.
  constexpr std::size_t chunk = std::size_t(1) << 12;
  const std::size_t chunks = std::max<std::size_t>(1, FixedChunkCount(a.Size(), chunk));
  std::vector<std::size_t> aStart(chunks + 1), bStart(chunks + 1);
  for (std::size_t c = 0; c < chunks; ++c)
  {
    aStart[c] = std::min(c * chunk, a.Size());
    bStart[c] = c == 0
      ? 0
      : std::size_t(
          std::lower_bound(b.Keys.begin(), b.Keys.end(), a.Keys[aStart[c]]) - b.Keys.begin());
  }
  aStart[chunks] = a.Size();
  bStart[chunks] = b.Size();
  // One chunk's merge; with `out` null it only counts.
  auto mergeChunk = [&](std::size_t c, VoxelSet* out, std::size_t at) {
    std::size_t i = aStart[c], j = bStart[c], written = 0;
    auto put = [&](const VoxelSet& from, std::size_t k) {
      if (out)
      {
        out->Keys[at + written] = from.Keys[k];
        out->Labels[at + written] = from.Labels[k];
        out->TriangleIds[at + written] = from.TriangleIds[k];
        out->Axes[at + written] = from.Axes[k];
      }
      ++written;
    };
    while (i < aStart[c + 1] || j < bStart[c + 1])
    {
      if (j == bStart[c + 1] || (i < aStart[c + 1] && a.Keys[i] <= b.Keys[j]))
      {
        if (takeA(i))
        {
          j += j < bStart[c + 1] && a.Keys[i] == b.Keys[j] ? 1 : 0;
          put(a, i);
        }
        ++i;
        continue;
      }
      put(b, j++);
    }
    return written;
  };
  std::vector<std::size_t> start(chunks + 1, 0);
  ForEachFixedChunk(chunks, 1,
    [&](std::size_t c, std::size_t, std::size_t) { start[c + 1] = mergeChunk(c, nullptr, 0); });
  for (std::size_t c = 0; c < chunks; ++c)
  {
    start[c + 1] += start[c];
  }
  output.Clear();
  output.Resize(start.back());
  ForEachFixedChunk(
    chunks, 1, [&](std::size_t c, std::size_t, std::size_t) { mergeChunk(c, &output, start[c]); });
}
} // namespace

bool GracefulRepairer::Repair(const TriangleSoup& soup, const VoxelSet& naive, VoxelSet& output,
  GracefulRepairStatistics& statistics, const ProgressHooks& hooks) const
{
  statistics = GracefulRepairStatistics();
  output.Clear();
  // The jump voxels, sorted; those on naive voxels are dropped in the merge below.
  VoxelSet jumps;
  std::size_t jumpCount = 0;
  if (this->RepairJumps)
  {
    const bool done = CollectVoxels(
      soup,
      [](std::int32_t id, const CanonicalTriangle& triangle, VoxelSink& sink) {
        const std::uint8_t axis = std::uint8_t(triangle.FunctionalAxis);
        ForEachJump(triangle, sink.Scratch,
          [&](const std::array<std::int64_t, 3>& steiner, const std::array<std::int64_t, 3>&,
            const std::array<std::int64_t, 3>&) {
            sink.Emit(steiner, id, SteinerLabel, axis);
            ++sink.Events;
          });
      },
      hooks, jumps, 0, &jumpCount, nullptr, 0.0, 0.2, MayHaveNaiveColumn()); // jumps need columns
    if (!done)
    {
      return false;
    }
  }

  // N(S) and the jump voxels: the surface the topology repair never removes from. A jump voxel
  // on a naive voxel is that naive voxel; a repaired input's Steiner voxels are recomputed.
  VoxelSet surface;
  MergeSorted(
    naive, jumps, surface, [&naive](std::size_t i) { return naive.Labels[i] == NaiveLabel; });
  statistics.NaiveVoxels = naive.CountLabel(NaiveLabel);
  statistics.JumpSteinerVoxels = surface.Size() - statistics.NaiveVoxels;
  statistics.Jumps = jumpCount;
  jumps = VoxelSet();

  if (!this->CloseTunnels)
  {
    output = std::move(surface);
    hooks.Progress(1.0);
    return true;
  }
  VoxelSet added;
  ProgressHooks topologyHooks = hooks;
  topologyHooks.Report = [&hooks](double p) { hooks.Progress(0.2 + 0.8 * p); };
  if (!TopologyRepairer().Execute(soup, surface, added, statistics.Topology, topologyHooks))
  {
    return false;
  }
  MergeSorted(surface, added, output, [](std::size_t) { return true; }); // disjoint keys
  hooks.Progress(1.0);
  return true;
}

} // namespace dig
