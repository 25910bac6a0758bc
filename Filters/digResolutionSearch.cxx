// SPDX-License-Identifier: BSD-3-Clause
#include "digResolutionSearch.h"

#include "digGracefulRepair.h"
#include "digMemory.h"
#include "digNaiveVoxelize.h"

#include <vtkSMPThreadLocal.h>
#include <vtkSMPTools.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace dig
{

TriangleSoup ScaledSoup(const TriangleSoup& world, double xi)
{
  TriangleSoup soup;
  soup.Points.resize(world.Points.size());
  for (std::size_t i = 0; i < world.Points.size(); ++i)
  {
    const Point3& p = world.Points[i];
    soup.Points[i] = { { xi * p[0], xi * p[1], xi * p[2] } };
  }
  soup.Triangles = world.Triangles;
  return soup;
}

double ResolutionSearch::EstimatedTrialBytes(const TriangleSoup& world, double xi)
{
  // Voxel entries, the naive and repaired lists and the repair's tiles: about 64 bytes per
  // voxel; VoxelTopology's bit index over the bounding box: about 0.2 bytes per cell.
  const TriangleSoup soup = ScaledSoup(world, xi);
  double lo[3] = { 0, 0, 0 }, hi[3] = { 0, 0, 0 };
  for (std::size_t i = 0; i < soup.Points.size(); ++i)
  {
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = i == 0 ? soup.Points[i][a] : std::min(lo[a], soup.Points[i][a]);
      hi[a] = i == 0 ? soup.Points[i][a] : std::max(hi[a], soup.Points[i][a]);
    }
  }
  const double cells = (hi[0] - lo[0] + 3) * (hi[1] - lo[1] + 3) * (hi[2] - lo[2] + 3);
  return 64.0 * double(EstimateNaiveVoxels(soup)) + 0.2 * cells;
}

bool ResolutionSearch::Trial(const TriangleSoup& world, double longest,
  const MeshTopologyResult& mesh, int resolution, ResolutionTrial& trial,
  const ProgressHooks& hooks)
{
  trial = ResolutionTrial();
  trial.Resolution = resolution;
  trial.ScaleFactor = double(resolution) / longest;
  const TriangleSoup soup = ScaledSoup(world, trial.ScaleFactor);
  VoxelSet naive, repaired;
  GracefulRepairStatistics statistics;
  if (!NaiveVoxelizer().Execute(soup, naive, hooks) ||
    !GracefulRepairer().Repair(soup, naive, repaired, statistics, hooks))
  {
    return false;
  }
  trial.Topology = VoxelTopology().Compute(repaired);
  trial.Comparison = MeshTopology::Compare(mesh, trial.Topology);
  return true;
}

bool ResolutionSearch::Execute(const TriangleSoup& world, double longest,
  const MeshTopologyResult& mesh, ResolutionSearchResult& result, const ProgressHooks& hooks) const
{
  result = ResolutionSearchResult();
  if (!mesh.HasGenus())
  {
    result.Note =
      "it needs a closed, manifold mesh, whose topology the voxels can keep (" + mesh.Note + ")";
    return true;
  }
  if (!(longest > 0.0) || !std::isfinite(longest))
  {
    result.Note = "the mesh's bounding box has no size";
    return true;
  }
  const int lowest = std::max(1, this->LowerBound);
  const int highest = std::max(lowest, this->MaximumResolution);
  std::ostringstream refused;
  // One trial, or false when it may not be made (memory) or was aborted.
  auto attempt = [&](int resolution, bool& preserved) {
    const double xi = double(resolution) / longest;
    const double bytes = EstimatedTrialBytes(world, xi);
    if (bytes > this->MemoryLimit)
    {
      refused << "a trial at resolution " << resolution << " would need about "
              << FormatBytes(bytes) << ", more than the memory limit ("
              << FormatBytes(this->MemoryLimit) << ")";
      return false;
    }
    ResolutionTrial trial;
    ProgressHooks quiet;
    quiet.Abort = hooks.Abort;
    if (!Trial(world, longest, mesh, resolution, trial, quiet))
    {
      return false;
    }
    preserved = trial.Comparison.Preserved == 1;
    result.Trail.push_back(trial);
    hooks.Progress(std::min(0.95, 0.1 * double(result.Trail.size())));
    return true;
  };

  // Doubling.
  int failed = 0, found = 0;
  for (int resolution = lowest;;)
  {
    bool preserved = false;
    if (!attempt(resolution, preserved))
    {
      if (hooks.Aborted())
      {
        return false;
      }
      break; // memory: no larger trial either
    }
    if (preserved)
    {
      found = resolution;
      break;
    }
    failed = resolution;
    if (resolution >= highest)
    {
      break;
    }
    resolution = std::min(highest, 2 * resolution);
  }
  if (found == 0)
  {
    std::ostringstream note;
    note << "no resolution from " << lowest << " to " << std::max(failed, lowest)
         << " keeps the mesh's topology";
    if (!result.Trail.empty())
    {
      note << "; at " << result.Trail.back().Resolution << ": "
           << result.Trail.back().Comparison.Note;
    }
    if (refused.tellp() > 0)
    {
      note << "; " << refused.str();
    }
    else if (failed >= highest)
    {
      note << "; MaximumResolution is " << highest;
    }
    result.Note = note.str();
    return true;
  }
  // Bisection between the last failure and the first success, then a check of the stretch
  // above the answer: topology flickers near a feature's threshold (a lattice can be right by
  // luck), so an answer is kept only when the resolutions checked above it, up to twice it,
  // keep the topology too; a failure there becomes the new lower end.
  for (;;)
  {
    while (found - failed > 1 && failed > 0)
    {
      const int middle = failed + (found - failed) / 2;
      bool preserved = false;
      if (!attempt(middle, preserved))
      {
        return false; // smaller than a trial already made: only an abort stops it
      }
      (preserved ? found : failed) = middle;
    }
    int flicker = 0;
    for (const int above : { found + 1, found + 2, found + 3, found + (found + 9) / 10,
           found + found / 4, found + found / 2, 2 * found })
    {
      if (above > highest || above <= found)
      {
        continue;
      }
      bool preserved = false;
      const auto known = std::find_if(result.Trail.begin(), result.Trail.end(),
        [above](const ResolutionTrial& t) { return t.Resolution == above; });
      if (known != result.Trail.end())
      {
        preserved = known->Comparison.Preserved == 1;
      }
      else if (!attempt(above, preserved))
      {
        if (hooks.Aborted())
        {
          return false;
        }
        break; // memory: the stretch above cannot be checked further
      }
      if (!preserved)
      {
        flicker = above;
      }
    }
    if (flicker == 0)
    {
      break;
    }
    // The smallest success above the flicker, among the trials made; else double from it.
    failed = flicker;
    found = 0;
    for (const ResolutionTrial& t : result.Trail)
    {
      if (t.Resolution > failed && t.Comparison.Preserved == 1 &&
        (found == 0 || t.Resolution < found))
      {
        found = t.Resolution;
      }
    }
    while (found == 0)
    {
      const int next = std::min(highest, 2 * failed);
      bool preserved = false;
      if (next <= failed || !attempt(next, preserved))
      {
        if (hooks.Aborted())
        {
          return false;
        }
        result.Note = "the topology flickers up to the largest resolution tried (" +
          std::to_string(failed) + " does not keep it)";
        return true;
      }
      (preserved ? found : failed) = next;
    }
  }
  result.Found = true;
  result.Resolution = found;
  result.ScaleFactor = double(found) / longest;
  hooks.Progress(1.0);
  return true;
}

namespace
{

using Vector = std::array<double, 3>;

Vector Sub(const Point3& a, const Point3& b)
{
  return { { a[0] - b[0], a[1] - b[1], a[2] - b[2] } };
}
Vector Cross(const Vector& a, const Vector& b)
{
  return { { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] } };
}
double Dot(const Vector& a, const Vector& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/// Triangles binned on a uniform grid, for the rays of NarrowestFeature.
class TriangleGrid
{
public:
  explicit TriangleGrid(const TriangleSoup& soup)
    : Soup(soup)
  {
    for (std::size_t i = 0; i < soup.Points.size(); ++i)
    {
      for (int a = 0; a < 3; ++a)
      {
        this->Lo[a] = i == 0 ? soup.Points[i][a] : std::min(this->Lo[a], soup.Points[i][a]);
        this->Hi[a] = i == 0 ? soup.Points[i][a] : std::max(this->Hi[a], soup.Points[i][a]);
      }
    }
    const double extent = std::max(
      this->Hi[0] - this->Lo[0], std::max(this->Hi[1] - this->Lo[1], this->Hi[2] - this->Lo[2]));
    const double perAxis = std::min(128.0, std::max(1.0, 2.0 * std::cbrt(double(soup.Size()))));
    this->Cell = std::max(extent / perAxis, 1e-12);
    for (int a = 0; a < 3; ++a)
    {
      this->Cells[a] = std::int64_t((this->Hi[a] - this->Lo[a]) / this->Cell) + 1;
    }
    const std::size_t cells = std::size_t(this->Cells[0] * this->Cells[1] * this->Cells[2]);
    this->Start.assign(cells + 1, 0);
    for (int pass = 0; pass < 2; ++pass)
    {
      std::vector<std::uint32_t> next;
      if (pass == 1)
      {
        for (std::size_t c = 1; c <= cells; ++c)
        {
          this->Start[c] += this->Start[c - 1];
        }
        this->Items.resize(this->Start[cells]);
        next.assign(this->Start.begin(), this->Start.end() - 1);
      }
      for (std::size_t t = 0; t < soup.Size(); ++t)
      {
        std::int64_t lo[3], hi[3];
        for (int a = 0; a < 3; ++a)
        {
          double mn = std::numeric_limits<double>::infinity(), mx = -mn;
          for (std::int64_t id : soup.Triangles[t])
          {
            mn = std::min(mn, soup.Points[std::size_t(id)][a]);
            mx = std::max(mx, soup.Points[std::size_t(id)][a]);
          }
          lo[a] = this->CellOf(mn, a);
          hi[a] = this->CellOf(mx, a);
        }
        for (std::int64_t z = lo[2]; z <= hi[2]; ++z)
          for (std::int64_t y = lo[1]; y <= hi[1]; ++y)
            for (std::int64_t x = lo[0]; x <= hi[0]; ++x)
            {
              const std::size_t c = std::size_t((z * this->Cells[1] + y) * this->Cells[0] + x);
              if (pass == 0)
              {
                ++this->Start[c + 1];
              }
              else
              {
                this->Items[next[c]++] = std::uint32_t(t);
              }
            }
      }
    }
  }

  std::int64_t CellOf(double v, int axis) const
  {
    return std::min(this->Cells[axis] - 1,
      std::max<std::int64_t>(0, std::int64_t((v - this->Lo[axis]) / this->Cell)));
  }

  /// The first triangle the ray from `origin` along unit `direction` meets (skipping `skip`,
  /// which returns true for triangles to ignore), and its distance; -1 when none.
  template <typename Skip>
  std::int64_t FirstHit(
    const Point3& origin, const Vector& direction, Skip&& skip, double& distance) const
  {
    // 3-D DDA over the cells, nearest hit first.
    std::int64_t cell[3], step[3];
    double next[3], delta[3];
    for (int a = 0; a < 3; ++a)
    {
      cell[a] = this->CellOf(origin[a], a);
      step[a] = direction[a] > 0 ? 1 : -1;
      const double boundary =
        this->Lo[a] + double(cell[a] + (direction[a] > 0 ? 1 : 0)) * this->Cell;
      delta[a] = direction[a] != 0 ? this->Cell / std::fabs(direction[a])
                                   : std::numeric_limits<double>::infinity();
      next[a] = direction[a] != 0 ? (boundary - origin[a]) / direction[a]
                                  : std::numeric_limits<double>::infinity();
    }
    double best = std::numeric_limits<double>::infinity();
    std::int64_t hit = -1;
    for (;;)
    {
      const std::size_t c =
        std::size_t((cell[2] * this->Cells[1] + cell[1]) * this->Cells[0] + cell[0]);
      for (std::uint32_t k = this->Start[c]; k < this->Start[c + 1]; ++k)
      {
        const std::uint32_t t = this->Items[k];
        if (skip(t))
        {
          continue;
        }
        const auto& ids = this->Soup.Triangles[t];
        const Point3& a = this->Soup.Points[std::size_t(ids[0])];
        const Point3& b = this->Soup.Points[std::size_t(ids[1])];
        const Point3& cc = this->Soup.Points[std::size_t(ids[2])];
        // Moeller-Trumbore.
        const Vector e1 = Sub(b, a), e2 = Sub(cc, a);
        const Vector p = Cross(direction, e2);
        const double det = Dot(e1, p);
        if (std::fabs(det) < 1e-300)
        {
          continue;
        }
        const Vector s = Sub(origin, a);
        const double u = Dot(s, p) / det;
        if (u < 0.0 || u > 1.0)
        {
          continue;
        }
        const Vector q = Cross(s, e1);
        const double v = Dot(direction, q) / det;
        if (v < 0.0 || u + v > 1.0)
        {
          continue;
        }
        const double along = Dot(e2, q) / det;
        if (along > 0.0 && along < best)
        {
          best = along;
          hit = t;
        }
      }
      const int axis =
        next[0] < next[1] ? (next[0] < next[2] ? 0 : 2) : (next[1] < next[2] ? 1 : 2);
      if (best <= next[axis])
      {
        break; // nothing in a later cell comes nearer
      }
      cell[axis] += step[axis];
      if (cell[axis] < 0 || cell[axis] >= this->Cells[axis])
      {
        break;
      }
      next[axis] += delta[axis];
    }
    distance = best;
    return hit;
  }

private:
  const TriangleSoup& Soup;
  double Lo[3] = { 0, 0, 0 }, Hi[3] = { 0, 0, 0 };
  double Cell = 1;
  std::int64_t Cells[3] = { 1, 1, 1 };
  std::vector<std::uint32_t> Start;
  std::vector<std::uint32_t> Items;
};

} // namespace

double ResolutionSearch::NarrowestFeature(const TriangleSoup& world)
{
  const TriangleGrid grid(world);
  const double cosine = std::cos(15.0 * 3.141592653589793 / 180.0);
  // Samples: the centroid, and for meshes of moderate size three more points per triangle.
  const bool more = world.Size() <= 50000;
  vtkSMPThreadLocal<double> narrowest(std::numeric_limits<double>::infinity());
  vtkSMPTools::For(0, vtkIdType(world.Size()), [&](vtkIdType first, vtkIdType last) {
    double& local = narrowest.Local();
    for (vtkIdType t = first; t < last; ++t)
    {
      const auto& ids = world.Triangles[std::size_t(t)];
      const Point3* v[3] = { &world.Points[std::size_t(ids[0])], &world.Points[std::size_t(ids[1])],
        &world.Points[std::size_t(ids[2])] };
      Vector normal = Cross(Sub(*v[1], *v[0]), Sub(*v[2], *v[0]));
      const double length = std::sqrt(Dot(normal, normal));
      if (!(length > 0.0) || !std::isfinite(length))
      {
        continue;
      }
      for (double& c : normal)
      {
        c /= length;
      }
      // Triangles that share a vertex with t (by position) are its own neighborhood.
      auto skip = [&](std::uint32_t s) {
        if (s == std::uint32_t(t))
        {
          return true;
        }
        for (std::int64_t id : world.Triangles[s])
        {
          const Point3& p = world.Points[std::size_t(id)];
          if (p == *v[0] || p == *v[1] || p == *v[2])
          {
            return true;
          }
        }
        return false;
      };
      const double weights[4][3] = { { 1.0 / 3, 1.0 / 3, 1.0 / 3 }, { 4.0 / 6, 1.0 / 6, 1.0 / 6 },
        { 1.0 / 6, 4.0 / 6, 1.0 / 6 }, { 1.0 / 6, 1.0 / 6, 4.0 / 6 } };
      for (int sample = 0; sample < (more ? 4 : 1); ++sample)
      {
        Point3 p;
        for (int a = 0; a < 3; ++a)
        {
          p[a] = weights[sample][0] * (*v[0])[a] + weights[sample][1] * (*v[1])[a] +
            weights[sample][2] * (*v[2])[a];
        }
        for (const double sign : { 1.0, -1.0 })
        {
          const Vector direction{ { sign * normal[0], sign * normal[1], sign * normal[2] } };
          double distance = 0.0;
          const std::int64_t hit = grid.FirstHit(p, direction, skip, distance);
          if (hit < 0 || distance >= local)
          {
            continue;
          }
          const auto& h = world.Triangles[std::size_t(hit)];
          Vector n = Cross(Sub(world.Points[std::size_t(h[1])], world.Points[std::size_t(h[0])]),
            Sub(world.Points[std::size_t(h[2])], world.Points[std::size_t(h[0])]));
          const double nl = std::sqrt(Dot(n, n));
          if (nl > 0.0 && std::fabs(Dot(n, direction)) >= cosine * nl)
          {
            local = distance; // a double normal
          }
        }
      }
    }
  });
  double result = std::numeric_limits<double>::infinity();
  for (double value : narrowest)
  {
    result = std::min(result, value);
  }
  return result;
}

int ResolutionSearch::SufficientResolution(double longest, double narrowest)
{
  if (!std::isfinite(narrowest) || !(narrowest > 0.0))
  {
    return 0;
  }
  return std::max(1, int(std::ceil(4.0 * longest / narrowest)));
}

} // namespace dig
