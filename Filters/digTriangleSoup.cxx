// SPDX-License-Identifier: BSD-3-Clause
#include "digTriangleSoup.h"

namespace dig
{

std::size_t TriangleSoup::CountDegenerate() const
{
  std::size_t count = 0;
  for (std::size_t t = 0; t < this->Size(); ++t)
  {
    count += this->Triangle(t).Degenerate ? 1 : 0;
  }
  return count;
}

bool NaiveVoxelizer::Execute(
  const TriangleSoup& soup, VoxelSet& output, const ProgressHooks& hooks) const
{
  return CollectVoxels(
    soup,
    [](std::int32_t id, const CanonicalTriangle& triangle, VoxelSink& sink) {
      const std::uint8_t axis = std::uint8_t(triangle.FunctionalAxis);
      triangle.ForEachNaiveVoxel(
        [&](const std::array<std::int64_t, 3>& c) { sink.Emit(c, id, NaiveLabel, axis); });
    },
    hooks, output);
}

} // namespace dig
