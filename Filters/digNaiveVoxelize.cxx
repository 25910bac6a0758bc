// SPDX-License-Identifier: BSD-3-Clause
#include "digNaiveVoxelize.h"

#include "digCollectVoxels.h"

#include <vtkSMPThreadLocal.h>
#include <vtkSMPTools.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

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

} // namespace dig
