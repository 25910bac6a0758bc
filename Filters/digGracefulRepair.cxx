// SPDX-License-Identifier: BSD-3-Clause
#include "digGracefulRepair.h"

#include "digCollectVoxels.h"
#include "digNaiveVoxelize.h"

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
/// Merges two sorted voxel lists with distinct keys into `output` (which must differ from
/// both).
void MergeDisjoint(const VoxelSet& a, const VoxelSet& b, VoxelSet& output)
{
  output.Clear();
  output.Reserve(a.Size() + b.Size());
  std::size_t i = 0, j = 0;
  while (i < a.Size() || j < b.Size())
  {
    const bool fromA = j == b.Size() || (i < a.Size() && a.Keys[i] < b.Keys[j]);
    const VoxelSet& from = fromA ? a : b;
    const std::size_t k = fromA ? i++ : j++;
    output.PushBack(from.Keys[k], from.Labels[k], from.TriangleIds[k], from.Axes[k]);
  }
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

  // N(S) and the jump voxels: the surface the topology repair never removes from.
  VoxelSet surface;
  surface.Reserve(naive.Size() + jumps.Size());
  std::size_t i = 0, j = 0;
  while (i < naive.Size() || j < jumps.Size())
  {
    if (i < naive.Size() && naive.Labels[i] != NaiveLabel)
    {
      ++i; // a repaired input's Steiner voxels are recomputed
      continue;
    }
    if (j == jumps.Size() || (i < naive.Size() && naive.Keys[i] <= jumps.Keys[j]))
    {
      if (j < jumps.Size() && naive.Keys[i] == jumps.Keys[j])
      {
        ++j; // a jump voxel on a naive voxel is that naive voxel
      }
      surface.PushBack(naive.Keys[i], NaiveLabel, naive.TriangleIds[i], naive.Axes[i]);
      ++statistics.NaiveVoxels;
      ++i;
      continue;
    }
    surface.PushBack(jumps.Keys[j], SteinerLabel, jumps.TriangleIds[j], jumps.Axes[j]);
    ++statistics.JumpSteinerVoxels;
    ++j;
  }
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
  MergeDisjoint(surface, added, output);
  hooks.Progress(1.0);
  return true;
}

} // namespace dig
