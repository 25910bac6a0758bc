// SPDX-License-Identifier: BSD-3-Clause
#include "digGracefulRepair.h"

namespace dig
{

bool GracefulRepairer::Execute(const TriangleSoup& soup, VoxelSet& output,
  GracefulRepairStatistics& statistics, const ProgressHooks& hooks) const
{
  statistics = GracefulRepairStatistics();
  const bool repairJumps = this->RepairJumps;
  const bool closeTunnels = this->CloseTunnels;
  std::vector<std::size_t> counts(TunnelSteiner + 1, 0);
  std::size_t jumps = 0;
  const bool done = CollectVoxels(
    soup,
    [repairJumps, closeTunnels](
      std::int32_t id, const CanonicalTriangle& triangle, VoxelSink& sink) {
      const std::uint8_t axis = std::uint8_t(triangle.FunctionalAxis);
      triangle.ForEachNaiveVoxel(
        [&](const std::array<std::int64_t, 3>& c) { sink.Emit(c, id, Naive, axis); });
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
            sink.Emit(c, id, TunnelSteiner, axis);
          });
        }
      }
    },
    hooks, output, &counts, &jumps);
  if (!done)
  {
    return false;
  }
  statistics.NaiveVoxels = counts[Naive];
  statistics.Jumps = jumps;
  statistics.JumpSteinerVoxels = counts[JumpSteiner];
  statistics.TunnelSteinerVoxels = counts[TunnelSteiner];
  return true;
}

} // namespace dig
