// SPDX-License-Identifier: BSD-3-Clause
#include "digTriangleSoup.h"

namespace dig
{

bool NaiveVoxelizer::Execute(const TriangleSoup& soup, VoxelSet& output, const ProgressHooks& hooks,
  std::size_t* degenerate) const
{
  return CollectVoxels(
    soup,
    [](std::int32_t id, const CanonicalTriangle& triangle, VoxelSink& sink) {
      const std::uint8_t axis = std::uint8_t(triangle.FunctionalAxis);
      triangle.ForEachNaiveVoxel(
        [&](const std::array<std::int64_t, 3>& c) { sink.Emit(c, id, NaiveLabel, axis); });
    },
    hooks, output, nullptr, nullptr, degenerate);
}

} // namespace dig
