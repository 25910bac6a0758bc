// SPDX-License-Identifier: BSD-3-Clause
#include "digGracefulRepair.h"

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

bool GracefulRepairer::Repair(const TriangleSoup& soup, const VoxelSet& naive, VoxelSet& output,
  GracefulRepairStatistics& statistics, const ProgressHooks& hooks) const
{
  statistics = GracefulRepairStatistics();
  output.Clear();
  const bool repairJumps = this->RepairJumps;
  const bool closeTunnels = this->CloseTunnels;
  // Steiner candidates only; a tunnel candidate that is a naive voxel of its own triangle is
  // not emitted (that naive voxel wins anyway), which leaves a few per cent of them.
  VoxelSet candidates;
  std::size_t jumps = 0;
  const bool done = CollectVoxels(
    soup,
    [repairJumps, closeTunnels](
      std::int32_t id, const CanonicalTriangle& triangle, VoxelSink& sink) {
      const std::uint8_t axis = std::uint8_t(triangle.FunctionalAxis);
      if (repairJumps)
      {
        ForEachJump(triangle, sink.Scratch,
          [&](const std::array<std::int64_t, 3>& steiner, const std::array<std::int64_t, 3>&,
            const std::array<std::int64_t, 3>&) {
            sink.Emit(steiner, id, JumpSteiner, axis);
            ++sink.Events;
          });
      }
      if (closeTunnels)
      {
        const double functionalSign = triangle.ProjectionSign(triangle.FunctionalAxis);
        for (int other = 0; other < 3; ++other)
        {
          if (other == triangle.FunctionalAxis)
          {
            continue;
          }
          const std::array<int, 2> axes = PlaneAxes(other);
          triangle.ForEachColumn(other, [&](std::int64_t u, std::int64_t v, double height) {
            std::array<std::int64_t, 3> c;
            c[axes[0]] = u;
            c[axes[1]] = v;
            c[other] = RoundToLattice(height);
            if (!triangle.IsNaiveVoxel(c, functionalSign))
            {
              sink.Emit(c, id, TunnelSteiner, axis);
            }
          });
        }
      }
    },
    hooks, candidates, 0, &jumps, nullptr, 0.0, 0.9);
  if (!done)
  {
    return false;
  }

  // Merge the two sorted lists; a candidate on a naive voxel loses to it.
  const std::size_t n = naive.Size();
  output.Reserve(n + candidates.Size());
  std::size_t i = 0, j = 0;
  std::size_t naiveCount = 0;
  while (i < n || j < candidates.Size())
  {
    if (i < n && naive.Labels[i] != NaiveLabel)
    {
      ++i; // a repaired input's Steiner voxels are recomputed
      continue;
    }
    if (j == candidates.Size() || (i < n && naive.Keys[i] <= candidates.Keys[j]))
    {
      if (j < candidates.Size() && naive.Keys[i] == candidates.Keys[j])
      {
        ++j;
      }
      output.PushBack(naive.Keys[i], NaiveLabel, naive.TriangleIds[i], naive.Axes[i]);
      ++naiveCount;
      ++i;
      continue;
    }
    const std::uint8_t label = candidates.Labels[j];
    (label == JumpSteiner ? statistics.JumpSteinerVoxels : statistics.TunnelSteinerVoxels)++;
    output.PushBack(candidates.Keys[j], SteinerLabel, candidates.TriangleIds[j], candidates.Axes[j]);
    ++j;
  }
  statistics.NaiveVoxels = naiveCount;
  statistics.Jumps = jumps;
  hooks.Progress(1.0);
  return true;
}

} // namespace dig
