// SPDX-License-Identifier: BSD-3-Clause
#include "digDIGCurves.h"

#include "digNeighborCells.h"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <deque>
#include <functional>

namespace dig
{

namespace
{
/// A component's 26-graph: local ids 0 .. m - 1 (key order), the neighbors of v in
/// Neighbors[Start[v] .. Start[v + 1]).
struct LocalGraph
{
  struct Range
  {
    const int* First;
    const int* Last;
    const int* begin() const { return this->First; }
    const int* end() const { return this->Last; }
  };
  std::vector<int> Start{ 0 };
  std::vector<int> Neighbors;

  std::size_t size() const { return this->Start.size() - 1; }
  Range operator[](std::size_t v) const
  {
    return { this->Neighbors.data() + this->Start[v], this->Neighbors.data() + this->Start[v + 1] };
  }
};

/// Breadth-first distances from `start` over the allowed local ids (-1 where not reached).
std::vector<int> Distances(
  const LocalGraph& adjacent, const std::vector<std::uint8_t>& allowed, int start)
{
  std::vector<int> distance(adjacent.size(), -1);
  std::vector<int> queue{ start };
  distance[std::size_t(start)] = 0;
  for (std::size_t head = 0; head < queue.size(); ++head)
  {
    const int v = queue[head];
    for (int u : adjacent[std::size_t(v)])
    {
      if (allowed[std::size_t(u)] && distance[std::size_t(u)] < 0)
      {
        distance[std::size_t(u)] = distance[std::size_t(v)] + 1;
        queue.push_back(u);
      }
    }
  }
  return distance;
}

/// A cut of the allowed voxels: the ball (Inside) and the side A of its shell; the cocycle is
/// the edges from the ball to side A.
struct Cut
{
  std::vector<std::uint8_t> Inside;
  std::vector<std::uint8_t> SideA;
  std::vector<int> Sources; ///< ball voxels next to side A
};

/// Grows a ball around `start` until its shell has two 26-components and the rest stays
/// connected (see the header); false when no radius does.
bool FindCut(
  const LocalGraph& adjacent, const std::vector<std::uint8_t>& allowed, int start, Cut& cut)
{
  const std::size_t m = adjacent.size();
  const std::vector<int> distance = Distances(adjacent, allowed, start);
  const int reached =
    int(std::count_if(distance.begin(), distance.end(), [](int d) { return d >= 0; }));
  const int deepest = *std::max_element(distance.begin(), distance.end());
  int inBall = 0;
  for (int radius = 0; radius + 1 <= deepest; ++radius)
  {
    inBall += int(std::count(distance.begin(), distance.end(), radius));
    // The shell's 26-components.
    std::vector<int> side(m, -1);
    int components = 0;
    for (std::size_t s = 0; s < m; ++s)
    {
      if (distance[s] != radius + 1 || side[s] >= 0)
      {
        continue;
      }
      std::vector<int> stack{ int(s) };
      side[s] = components;
      while (!stack.empty())
      {
        const int v = stack.back();
        stack.pop_back();
        for (int u : adjacent[std::size_t(v)])
        {
          if (distance[std::size_t(u)] == radius + 1 && side[std::size_t(u)] < 0)
          {
            side[std::size_t(u)] = components;
            stack.push_back(u);
          }
        }
      }
      ++components;
    }
    if (components < 2)
    {
      continue;
    }
    // The rest (beyond the ball) connected?
    std::vector<std::uint8_t> rest(m, 0);
    int first = -1;
    for (std::size_t v = 0; v < m; ++v)
    {
      rest[v] = distance[v] > radius;
      first = first < 0 && rest[v] ? int(v) : first;
    }
    const std::vector<int> across = Distances(adjacent, rest, first);
    const int connected =
      int(std::count_if(across.begin(), across.end(), [](int d) { return d >= 0; }));
    if (connected != reached - inBall)
    {
      continue;
    }
    cut.Inside.assign(m, 0);
    cut.SideA.assign(m, 0);
    cut.Sources.clear();
    for (std::size_t v = 0; v < m; ++v)
    {
      cut.Inside[v] = distance[v] >= 0 && distance[v] <= radius;
      cut.SideA[v] = distance[v] == radius + 1 && side[v] == 0;
    }
    for (std::size_t v = 0; v < m; ++v)
    {
      if (distance[v] == radius)
      {
        for (int u : adjacent[v])
        {
          if (cut.SideA[std::size_t(u)])
          {
            cut.Sources.push_back(int(v));
            break;
          }
        }
      }
    }
    return true;
  }
  return false;
}

bool Crosses(const Cut& cut, int a, int b)
{
  return (cut.Inside[std::size_t(a)] && cut.SideA[std::size_t(b)]) ||
    (cut.Inside[std::size_t(b)] && cut.SideA[std::size_t(a)]);
}

/// The shortest closed walk over the allowed voxels that crosses the cut an odd number of
/// times (a simple, chordless cycle; see the header), as local ids; empty when none exists.
std::vector<int> ShortestOddCycle(
  const LocalGraph& adjacent, const std::vector<std::uint8_t>& allowed, const Cut& cut)
{
  const std::size_t m = adjacent.size();
  std::vector<int> best;
  std::vector<int> parent(2 * m, -1), depth(2 * m, -1);
  for (int source : cut.Sources)
  {
    if (!allowed[std::size_t(source)])
    {
      continue;
    }
    std::vector<int> visited{ 2 * source };
    depth[std::size_t(2 * source)] = 0;
    const int target = 2 * source + 1;
    for (std::size_t head = 0; head < visited.size() && depth[std::size_t(target)] < 0; ++head)
    {
      const int state = visited[head];
      if (!best.empty() && depth[std::size_t(state)] + 1 >= int(best.size()))
      {
        break; // cannot beat the best cycle any more
      }
      const int v = state / 2, sheet = state % 2;
      for (int u : adjacent[std::size_t(v)])
      {
        if (!allowed[std::size_t(u)])
        {
          continue;
        }
        const int next = 2 * u + (sheet ^ (Crosses(cut, v, u) ? 1 : 0));
        if (depth[std::size_t(next)] < 0)
        {
          depth[std::size_t(next)] = depth[std::size_t(state)] + 1;
          parent[std::size_t(next)] = state;
          visited.push_back(next);
        }
      }
    }
    if (depth[std::size_t(target)] > 0 &&
      (best.empty() || depth[std::size_t(target)] < int(best.size())))
    {
      best.clear();
      for (int state = target; state != 2 * source; state = parent[std::size_t(state)])
      {
        best.push_back(state / 2);
      }
      std::reverse(best.begin(), best.end()); // source's successor ... source
    }
    for (int state : visited)
    {
      depth[std::size_t(state)] = -1;
      parent[std::size_t(state)] = -1;
    }
  }
  return best;
}

/// Crossings of the cut along a closed walk (local ids).
int CrossingParity(const Cut& cut, const std::vector<int>& cycle)
{
  int parity = 0;
  for (std::size_t i = 0; i < cycle.size(); ++i)
  {
    parity ^= Crosses(cut, cycle[i], cycle[(i + 1) % cycle.size()]) ? 1 : 0;
  }
  return parity;
}

/// For a small component (the ball cut fails where 26-adjacency lets the loop skip any ball,
/// e.g. the 8 voxels around a voxel of a plane): the shortest chordless cycle that is not a sum
/// of triangle boundaries of the 26-graph (not null-homologous in its flag complex, whose
/// homology is the cubes'), by enumeration and mod-2 elimination; empty when there is none or
/// the enumeration is too large.
std::vector<int> ShortestCycleBySearch(const LocalGraph& adjacent)
{
  const std::size_t m = adjacent.size();
  auto isAdjacent = [&](int a, int b) {
    return std::find(adjacent[std::size_t(a)].begin(), adjacent[std::size_t(a)].end(), b) !=
      adjacent[std::size_t(a)].end();
  };
  // Edges a < b, numbered.
  std::vector<std::vector<int>> edgeId(m, std::vector<int>(m, -1));
  int edges = 0;
  for (std::size_t a = 0; a < m; ++a)
  {
    for (int b : adjacent[a])
    {
      if (int(a) < b)
      {
        edgeId[a][std::size_t(b)] = edgeId[std::size_t(b)][a] = edges++;
      }
    }
  }
  const std::size_t words = std::size_t(edges) / 64 + 1;
  using Vector = std::vector<std::uint64_t>;
  auto flip = [](
                Vector& v, int bit) { v[std::size_t(bit) / 64] ^= std::uint64_t(1) << (bit % 64); };
  auto lowest = [](const Vector& v) {
    for (std::size_t w = 0; w < v.size(); ++w)
    {
      if (v[w])
      {
        return int(w * 64) + __builtin_ctzll(v[w]);
      }
    }
    return -1;
  };
  // Triangle boundaries reduced to a basis with distinct lowest bits.
  std::vector<Vector> basis(static_cast<std::size_t>(edges));
  std::vector<std::uint8_t> hasPivot(std::size_t(edges), 0);
  auto reduce = [&](Vector v) {
    for (int pivot = lowest(v); pivot >= 0 && hasPivot[std::size_t(pivot)]; pivot = lowest(v))
    {
      for (std::size_t w = 0; w < words; ++w)
      {
        v[w] ^= basis[std::size_t(pivot)][w];
      }
    }
    return v;
  };
  for (std::size_t a = 0; a < m; ++a)
  {
    for (int b : adjacent[a])
    {
      for (int c : adjacent[a])
      {
        if (int(a) < b && b < c && isAdjacent(b, c))
        {
          Vector v(words, 0);
          flip(v, edgeId[a][std::size_t(b)]);
          flip(v, edgeId[a][std::size_t(c)]);
          flip(v, edgeId[std::size_t(b)][std::size_t(c)]);
          v = reduce(v);
          const int pivot = lowest(v);
          if (pivot >= 0)
          {
            basis[std::size_t(pivot)] = v;
            hasPivot[std::size_t(pivot)] = 1;
          }
        }
      }
    }
  }
  // Chordless cycles through their lowest voxel, depth first, shortest non-boundary kept.
  std::vector<int> best, path;
  long long budget = 2000000;
  std::function<void(int)> extend = [&](int v) {
    if (--budget < 0 || (!best.empty() && path.size() + 1 > best.size()))
    {
      return;
    }
    for (int u : adjacent[std::size_t(v)])
    {
      if (u == path.front() && path.size() >= 4)
      {
        Vector cycle(words, 0);
        for (std::size_t i = 0; i < path.size(); ++i)
        {
          flip(cycle, edgeId[std::size_t(path[i])][std::size_t(path[(i + 1) % path.size()])]);
        }
        if (lowest(reduce(cycle)) >= 0 && (best.empty() || path.size() < best.size()))
        {
          best = path;
        }
        continue;
      }
      if (u <= path.front() || std::find(path.begin(), path.end(), u) != path.end())
      {
        continue;
      }
      // Chordless: u touches no path voxel but v (and the first, which closes the cycle).
      bool chord = false;
      for (std::size_t i = 1; i + 1 < path.size() && !chord; ++i)
      {
        chord = isAdjacent(u, path[i]);
      }
      if (chord)
      {
        continue;
      }
      path.push_back(u);
      extend(u);
      path.pop_back();
    }
  };
  for (std::size_t s = 0; s < m && budget > 0; ++s)
  {
    path.assign(1, int(s));
    extend(int(s));
  }
  return budget < 0 ? std::vector<int>{} : best;
}

/// A shortest path between two voxels far apart (double sweep), as local ids.
std::vector<int> LongShortestPath(
  const LocalGraph& adjacent, const std::vector<std::uint8_t>& allowed, int start)
{
  auto farthest = [](const std::vector<int>& distance) {
    return int(std::max_element(distance.begin(), distance.end()) - distance.begin());
  };
  const int from = farthest(Distances(adjacent, allowed, start));
  const std::vector<int> distance = Distances(adjacent, allowed, from);
  std::vector<int> path{ farthest(distance) };
  while (distance[std::size_t(path.back())] > 0)
  {
    for (int u : adjacent[std::size_t(path.back())])
    {
      if (distance[std::size_t(u)] == distance[std::size_t(path.back())] - 1)
      {
        path.push_back(u);
        break;
      }
    }
  }
  return path;
}
} // namespace

DIGCurveBuilder::DIGCurveBuilder(const VoxelIndex& index, const std::vector<VoxelKey>& keys,
  const std::vector<std::uint8_t>& labels, const std::vector<std::uint8_t>& axes)
  : Index(index)
  , Keys(keys)
  , Labels(labels)
  , Axes(axes)
{
}

std::array<int, 2> DIGCurveBuilder::Pixel(std::int64_t voxel, int axis) const
{
  const auto c = UnpackVoxel(this->Keys[std::size_t(voxel)]);
  return { { c[(axis + 1) % 3], c[(axis + 2) % 3] } };
}

bool DIGCurveBuilder::IsSimple(
  const std::vector<std::int64_t>& walk, std::size_t i, bool closed) const
{
  const std::size_t n = walk.size();
  const int axis = this->Axes[std::size_t(walk[i])] % 3;
  const auto own = this->Pixel(walk[i], axis);
  // The nearest walk voxels before and after q with another pixel of F(q), in q's piece (the
  // run of walk voxels on q's functional plane): a tandem (walk neighbors on one pixel) is one
  // pixel of the projected path, and a voxel whose neighbor lies on another plane ends its
  // piece, like an end of an open walk.
  auto neighbor = [&](int direction, std::array<int, 2>& pixel) {
    for (std::size_t step = 1; step < n; ++step)
    {
      if (!closed && ((direction < 0 && step > i) || (direction > 0 && i + step >= n)))
      {
        return false; // past an end of an open walk
      }
      const std::size_t j = (i + n + std::size_t(direction) * step) % n;
      if (this->Axes[std::size_t(walk[j])] % 3 != axis)
      {
        return false; // past the end of q's piece
      }
      pixel = this->Pixel(walk[j], axis);
      if (pixel != own)
      {
        return true;
      }
    }
    return false;
  };
  std::array<int, 2> before{}, after{};
  if (n < 3 || !neighbor(-1, before) || !neighbor(+1, after))
  {
    return false;
  }
  return std::max(std::abs(before[0] - after[0]), std::abs(before[1] - after[1])) <= 1;
}

std::vector<std::int64_t> DIGCurveBuilder::SimpleVoxels(
  const std::vector<std::int64_t>& walk, bool closed) const
{
  std::vector<std::int64_t> simple;
  for (std::size_t i = 0; i < walk.size(); ++i)
  {
    if (this->IsSimple(walk, i, closed))
    {
      simple.push_back(walk[i]);
    }
  }
  return simple;
}

/**
 * One Build call: the component as a small graph (local ids 0 .. m - 1 in key order, 26-adjacency
 * lists in NeighborOffsets order), the walks drawn so far and which voxels the walk being
 * improved holds. Build runs its passes in order: DrawOpenWalk or DrawLoops, JoinWalks, Finish.
 */
class DIGCurveBuilder::Drawing
{
public:
  Drawing(const DIGCurveBuilder& builder, const std::vector<std::int64_t>& component);

  /// B1 = 0: a shortest path between two far voxels, improved by Lemma 2.
  void DrawOpenWalk();
  /// B1 = `loops` >= 1: closed walks through ball cuts (see the header); the open walk when
  /// none is found.
  void DrawLoops(long long loops);
  /// Bridges (shortest paths in the component) between walks that do not meet.
  void JoinWalks();
  /// The walks with the simple voxels left on them.
  DIGPaths Finish();

private:
  /// Adjacency: per local id, its neighbors in the component, in NeighborOffsets order.
  void BuildGraph();
  int LocalOf(std::int64_t position) const;
  bool Adjacent(int a, int b) const;
  std::vector<std::int64_t> GlobalWalk(const std::vector<int>& walk) const;
  void Mark(const std::vector<int>& walk, std::uint8_t value);
  void Emit(const std::vector<int>& walk, bool closed);

  /// The loop through `cut`: on the naive voxels first when `naiveFirst`, else (or when they
  /// do not go around) on all of the component; empty when none crosses the cut oddly.
  std::vector<int> LoopThrough(const Cut& cut, bool naiveFirst) const;
  /// The exhaustive search for a ring too small for any ball to cut.
  void DrawSmallRing();
  /// The start of the next cut: the voxel farthest from the `drawn` ones.
  int FarthestFrom(const std::vector<std::uint8_t>& drawn) const;

  /// Lemma 2, then swaps, until no simple voxel can be replaced (see the header).
  void Improve(std::vector<int>& walk, bool closed);
  /// One replacement of the simple voxel at position i of the walk; false when none helps.
  bool ReplaceSimpleVoxel(std::vector<int>& walk, std::size_t i, bool closed);
  /// The voxels that may take the place of the voxel between walk neighbors p and r: Lemma 2's
  /// Steiner voxels in tandem with p or r (the first `tandems`), then any voxel next to both.
  std::vector<int> ReplacementCandidates(int p, int r, std::size_t& tandems) const;
  /// The simple voxels among walk positions centre - 3 .. centre + 3 (cyclically when closed).
  int SimpleAround(const std::vector<int>& walk, std::size_t centre, bool closed) const;
  /// Does voxel u touch walk voxels other than the allowed ones?
  bool TouchesOthers(int u, std::initializer_list<int> allowed) const;

  /// Re-routing of the simple voxels still left on a closed walk (see the header).
  void Reroute(std::vector<int>& walk);
  /// The shortest detour from `from` to `to` around the simple voxel at `centre` that avoids
  /// the `kept` part of the walk (flagged in `inKept`) and keeps it simple and chordless; empty
  /// when the bounded search finds none.
  std::vector<int> FindDetour(const std::vector<int>& kept, const std::vector<std::uint8_t>& inKept,
    int from, int to, const std::array<std::int32_t, 3>& centre) const;

  const DIGCurveBuilder& Builder;
  std::vector<std::int64_t> Global;
  LocalGraph Adjacency;
  std::vector<std::uint8_t> Naive;
  std::vector<std::uint8_t> Everything;
  std::vector<std::uint8_t> OnPath;
  DIGPaths Paths;
};

DIGCurveBuilder::Drawing::Drawing(
  const DIGCurveBuilder& builder, const std::vector<std::int64_t>& component)
  : Builder(builder)
  , Global(component)
{
  if (!std::is_sorted(this->Global.begin(), this->Global.end()))
  {
    std::sort(this->Global.begin(), this->Global.end());
  }
  this->BuildGraph();
  const std::size_t m = this->Global.size();
  this->Naive.resize(m);
  for (std::size_t v = 0; v < m; ++v)
  {
    this->Naive[v] = builder.Labels[std::size_t(this->Global[v])] == NaiveLabel;
  }
  this->Everything.assign(m, 1);
  this->OnPath.assign(m, 0);
}

void DIGCurveBuilder::Drawing::BuildGraph()
{
  // From the component's own keys, not the index: they are few and stay in cache, where the
  // index's words of successive voxels lie far apart in memory. Row r of a voxel's block holds
  // the keys (x - 1 .. x + 1, y + dy, z + dz); the rows of successive voxels (key order) start
  // at increasing keys, so one cursor per row into the sorted keys only moves forward: linear
  // in m.
  const std::size_t m = this->Global.size();
  std::vector<VoxelKey> keys(m);
  for (std::size_t v = 0; v < m; ++v)
  {
    keys[v] = this->Builder.Keys[std::size_t(this->Global[v])];
  }
  this->Adjacency.Start.reserve(m + 1);
  this->Adjacency.Neighbors.reserve(8 * m);
  std::array<std::size_t, 9> cursor{};
  std::array<int, 27> local;
  auto inRange = [](std::int64_t c) { return c >= MinimumCoordinate && c <= MaximumCoordinate; };
  for (std::size_t v = 0; v < m; ++v)
  {
    const std::array<std::int32_t, 3> p = UnpackVoxel(keys[v]);
    for (std::size_t r = 0; r < 9; ++r)
    {
      const std::int64_t y = std::int64_t(p[1]) + std::int64_t(r % 3) - 1;
      const std::int64_t z = std::int64_t(p[2]) + std::int64_t(r / 3) - 1;
      for (std::size_t k = 0; k < 3; ++k)
      {
        local[3 * r + k] = -1;
      }
      if (!inRange(y) || !inRange(z))
      {
        continue;
      }
      std::size_t& c = cursor[r];
      const std::int64_t firstX = std::max<std::int64_t>(p[0] - 1, MinimumCoordinate);
      const VoxelKey lowest = PackVoxel(std::int32_t(firstX), std::int32_t(y), std::int32_t(z));
      while (c < m && keys[c] < lowest)
      {
        ++c;
      }
      std::size_t j = c;
      for (std::size_t k = 0; k < 3; ++k)
      {
        const std::int64_t x = std::int64_t(p[0]) + std::int64_t(k) - 1;
        if (!inRange(x))
        {
          continue;
        }
        const VoxelKey key = PackVoxel(std::int32_t(x), std::int32_t(y), std::int32_t(z));
        while (j < m && keys[j] < key)
        {
          ++j;
        }
        local[3 * r + k] = j < m && keys[j] == key ? int(j) : -1;
      }
    }
    for (std::uint8_t cell : NeighborCells::NeighborOrder)
    {
      if (local[cell] >= 0)
      {
        this->Adjacency.Neighbors.push_back(local[cell]);
      }
    }
    this->Adjacency.Start.push_back(int(this->Adjacency.Neighbors.size()));
  }
}

int DIGCurveBuilder::Drawing::LocalOf(std::int64_t position) const
{
  const auto it = std::lower_bound(this->Global.begin(), this->Global.end(), position);
  return it != this->Global.end() && *it == position ? int(it - this->Global.begin()) : -1;
}

bool DIGCurveBuilder::Drawing::Adjacent(int a, int b) const
{
  const auto& list = this->Adjacency[std::size_t(a)];
  return std::find(list.begin(), list.end(), b) != list.end();
}

std::vector<std::int64_t> DIGCurveBuilder::Drawing::GlobalWalk(const std::vector<int>& walk) const
{
  std::vector<std::int64_t> global(walk.size());
  for (std::size_t i = 0; i < walk.size(); ++i)
  {
    global[i] = this->Global[std::size_t(walk[i])];
  }
  return global;
}

void DIGCurveBuilder::Drawing::Mark(const std::vector<int>& walk, std::uint8_t value)
{
  for (int v : walk)
  {
    this->OnPath[std::size_t(v)] = value;
  }
}

void DIGCurveBuilder::Drawing::Emit(const std::vector<int>& walk, bool closed)
{
  this->Paths.Walks.push_back(this->GlobalWalk(walk));
  this->Paths.WalkClosed.push_back(closed ? 1 : 0);
}

void DIGCurveBuilder::Drawing::DrawOpenWalk()
{
  std::vector<int> walk = LongShortestPath(this->Adjacency, this->Everything, 0);
  std::fill(this->OnPath.begin(), this->OnPath.end(), 0);
  this->Mark(walk, 1);
  this->Improve(walk, false);
  this->Emit(walk, false);
}

void DIGCurveBuilder::Drawing::DrawLoops(long long loops)
{
  const std::size_t m = this->Global.size();
  std::vector<std::uint8_t> drawn(m, 0); // voxels of the loops so far
  int start = 0;
  for (long long loop = 0; loop < loops; ++loop)
  {
    Cut cut;
    if (!FindCut(this->Adjacency, this->Everything, start, cut))
    {
      if (loop == 0 && m <= 40)
      {
        this->DrawSmallRing();
      }
      break;
    }
    std::vector<int> cycle = this->LoopThrough(cut, loop == 0);
    if (cycle.size() < 3 || CrossingParity(cut, cycle) == 0)
    {
      break;
    }
    const int shared =
      int(std::count_if(cycle.begin(), cycle.end(), [&](int v) { return drawn[std::size_t(v)]; }));
    if (loop > 0 && 2 * shared >= int(cycle.size()))
    {
      break;
    }
    std::fill(this->OnPath.begin(), this->OnPath.end(), 0);
    this->Mark(cycle, 1);
    this->Improve(cycle, true);
    this->Reroute(cycle);
    for (int v : cycle)
    {
      drawn[std::size_t(v)] = 1;
    }
    this->Emit(cycle, true);
    start = this->FarthestFrom(drawn);
  }
  if (this->Paths.Walks.empty())
  {
    this->DrawOpenWalk();
  }
}

std::vector<int> DIGCurveBuilder::Drawing::LoopThrough(const Cut& cut, bool naiveFirst) const
{
  // Naive voxels first (the paper's construction), when they go around by themselves.
  std::vector<int> cycle;
  if (naiveFirst)
  {
    cycle = ShortestOddCycle(this->Adjacency, this->Naive, cut);
  }
  if (cycle.empty())
  {
    cycle = ShortestOddCycle(this->Adjacency, this->Everything, cut);
  }
  return cycle;
}

void DIGCurveBuilder::Drawing::DrawSmallRing()
{
  std::vector<int> cycle = ShortestCycleBySearch(this->Adjacency);
  if (!cycle.empty())
  {
    this->Mark(cycle, 1);
    this->Improve(cycle, true);
    this->Emit(cycle, true);
  }
}

int DIGCurveBuilder::Drawing::FarthestFrom(const std::vector<std::uint8_t>& drawn) const
{
  const std::size_t m = this->Global.size();
  std::vector<int> queue;
  std::vector<int> distance(m, -1);
  for (std::size_t v = 0; v < m; ++v)
  {
    if (drawn[v])
    {
      distance[v] = 0;
      queue.push_back(int(v));
    }
  }
  for (std::size_t head = 0; head < queue.size(); ++head)
  {
    for (int u : this->Adjacency[std::size_t(queue[head])])
    {
      if (distance[std::size_t(u)] < 0)
      {
        distance[std::size_t(u)] = distance[std::size_t(queue[head])] + 1;
        queue.push_back(u);
      }
    }
  }
  return int(std::max_element(distance.begin(), distance.end()) - distance.begin());
}

int DIGCurveBuilder::Drawing::SimpleAround(
  const std::vector<int>& walk, std::size_t centre, bool closed) const
{
  const std::vector<std::int64_t> global = this->GlobalWalk(walk);
  const std::size_t n = walk.size();
  int count = 0;
  for (int offset = -3; offset <= 3; ++offset)
  {
    const long long j = (long long)centre + offset;
    if (!closed && (j < 0 || j >= (long long)n))
    {
      continue;
    }
    count += this->Builder.IsSimple(
               global, std::size_t((j % (long long)n + (long long)n) % (long long)n), closed)
      ? 1
      : 0;
  }
  return count;
}

bool DIGCurveBuilder::Drawing::TouchesOthers(int u, std::initializer_list<int> allowed) const
{
  for (int w : this->Adjacency[std::size_t(u)])
  {
    if (this->OnPath[std::size_t(w)] &&
      std::find(allowed.begin(), allowed.end(), w) == allowed.end())
    {
      return true;
    }
  }
  return false;
}

void DIGCurveBuilder::Drawing::Improve(std::vector<int>& walk, bool closed)
{
  for (int round = 0; round < 8 * int(walk.size()) + 8; ++round)
  {
    const std::size_t n = walk.size();
    if (n < 4)
    {
      return;
    }
    const std::vector<std::int64_t> global = this->GlobalWalk(walk);
    bool changed = false;
    for (std::size_t i = 0; i < n && !changed; ++i)
    {
      if ((!closed && (i == 0 || i + 1 == n)) || !this->Builder.IsSimple(global, i, closed))
      {
        continue;
      }
      changed = this->ReplaceSimpleVoxel(walk, i, closed);
    }
    if (!changed)
    {
      return;
    }
  }
}

DIG_POPCOUNT_CLONES
std::vector<int> DIGCurveBuilder::Drawing::ReplacementCandidates(
  int p, int r, std::size_t& tandems) const
{
  const DIGCurveBuilder& builder = this->Builder;
  std::vector<int> candidates;
  for (int partner : { p, r })
  {
    const std::int64_t g = this->Global[std::size_t(partner)];
    const int axis = builder.Axes[std::size_t(g)] % 3;
    for (int step : { -1, 1 })
    {
      auto c = UnpackVoxel(builder.Keys[std::size_t(g)]);
      c[axis] += step;
      const std::int64_t u = builder.Index.Find(c[0], c[1], c[2]);
      const int lu = u >= 0 ? this->LocalOf(u) : -1;
      if (lu >= 0 && builder.Labels[std::size_t(u)] == SteinerLabel)
      {
        candidates.push_back(lu);
      }
    }
  }
  tandems = candidates.size();
  for (int v : this->Adjacency[std::size_t(p)])
  {
    if (this->Adjacent(v, r))
    {
      candidates.push_back(v);
    }
  }
  return candidates;
}

bool DIGCurveBuilder::Drawing::ReplaceSimpleVoxel(
  std::vector<int>& walk, std::size_t i, bool closed)
{
  const std::size_t n = walk.size();
  const std::size_t ip = (i + n - 1) % n, ir = (i + 1) % n;
  const int p = walk[ip], q = walk[i], r = walk[ir];
  const int o = (closed || ip >= 1) ? walk[(ip + n - 1) % n] : -1;
  const int t = (closed || ir + 1 < n) ? walk[(ir + 1) % n] : -1;
  const int before = this->SimpleAround(walk, i, closed);
  std::size_t tandems = 0;
  const std::vector<int> candidates = this->ReplacementCandidates(p, r, tandems);
  for (std::size_t k = 0; k < candidates.size(); ++k)
  {
    const int u = candidates[k];
    if (this->OnPath[std::size_t(u)] || !this->Adjacent(u, p) || !this->Adjacent(u, r))
    {
      continue;
    }
    // u takes q's place; where it also touches o (or t), it takes p's (r's) as well: the
    // paper's replacement of a pair by one Steiner voxel.
    const bool dropP = o >= 0 && o != r && this->Adjacent(u, o);
    const bool dropR = !dropP && t >= 0 && t != p && this->Adjacent(u, t);
    if (this->TouchesOthers(u, { o, p, q, r, t }) || (!dropP && o >= 0 && this->Adjacent(u, o)) ||
      (!dropR && t >= 0 && this->Adjacent(u, t)))
    {
      continue;
    }
    std::vector<int> trial = walk;
    trial[i] = u;
    std::size_t centre = i;
    if (dropP)
    {
      trial.erase(trial.begin() + std::ptrdiff_t(ip));
      centre = ip < i ? i - 1 : i;
    }
    else if (dropR)
    {
      trial.erase(trial.begin() + std::ptrdiff_t(ir));
      centre = ir < i ? i - 1 : i;
    }
    if (this->SimpleAround(trial, centre % trial.size(), closed) >= before && !(dropP || dropR))
    {
      continue;
    }
    this->OnPath[std::size_t(q)] = 0;
    if (dropP)
    {
      this->OnPath[std::size_t(p)] = 0;
    }
    if (dropR)
    {
      this->OnPath[std::size_t(r)] = 0;
    }
    this->OnPath[std::size_t(u)] = 1;
    walk.swap(trial);
    if (k < tandems)
    {
      this->Paths.SteinerReplacements++;
      this->Paths.Replacements.push_back(this->Global[std::size_t(u)]);
    }
    return true;
  }
  return false;
}

// Re-routing: around a simple voxel still left at position i of a closed walk, the shortest
// other way through C between the walk voxels Reach steps before and after it, within
// Chebyshev distance Radius of it, that keeps the walk simple and chordless and leaves no
// simple voxel near the change (depth first, bounded).
constexpr int RerouteReach = 4, RerouteRadius = 5;

void DIGCurveBuilder::Drawing::Reroute(std::vector<int>& walk)
{
  constexpr int Reach = RerouteReach;
  const std::size_t m = this->Global.size();
  for (int round = 0; round < 64; ++round)
  {
    const std::size_t n = walk.size();
    if (n < std::size_t(2 * Reach + 6))
    {
      return;
    }
    const std::vector<std::int64_t> global = this->GlobalWalk(walk);
    std::size_t i = n;
    for (std::size_t k = 0; k < n && i == n; ++k)
    {
      i = this->Builder.IsSimple(global, k, true) ? k : n;
    }
    if (i == n)
    {
      return;
    }
    auto at = [&](long long j) {
      return walk[std::size_t((j % (long long)n + (long long)n) % (long long)n)];
    };
    const int from = at((long long)i - Reach - 1), to = at((long long)i + Reach + 1);
    std::vector<int> kept;
    for (long long j = (long long)i + Reach + 1; j <= (long long)i + (long long)n - Reach - 1; ++j)
    {
      kept.push_back(at(j));
    }
    std::vector<std::uint8_t> inKept(m, 0);
    for (int v : kept)
    {
      inKept[std::size_t(v)] = 1;
    }
    inKept[std::size_t(from)] = inKept[std::size_t(to)] = 1;
    const std::vector<int> best = this->FindDetour(
      kept, inKept, from, to, UnpackVoxel(this->Builder.Keys[std::size_t(global[i])]));
    if (best.empty())
    {
      return;
    }
    for (long long j = (long long)i - Reach; j <= (long long)i + Reach; ++j)
    {
      this->OnPath[std::size_t(at(j))] = 0;
    }
    kept.insert(kept.end(), best.begin(), best.end());
    walk.swap(kept);
    this->Mark(walk, 1);
  }
}

std::vector<int> DIGCurveBuilder::Drawing::FindDetour(const std::vector<int>& kept,
  const std::vector<std::uint8_t>& inKept, int from, int to,
  const std::array<std::int32_t, 3>& centre) const
{
  constexpr int Reach = RerouteReach, Radius = RerouteRadius;
  auto near = [&](int v) {
    const auto c = UnpackVoxel(this->Builder.Keys[std::size_t(this->Global[std::size_t(v)])]);
    return std::max({ std::abs(c[0] - centre[0]), std::abs(c[1] - centre[1]),
             std::abs(c[2] - centre[2]) }) <= Radius;
  };
  std::vector<int> path, best;
  long long budget = 200000;
  std::function<void(int)> extend = [&](int last) {
    if (--budget < 0 || path.size() > std::size_t(2 * Reach + 4) ||
      (!best.empty() && path.size() >= best.size()))
    {
      return;
    }
    if (!path.empty() && this->Adjacent(last, to))
    {
      std::vector<int> trial = kept;
      trial.insert(trial.end(), path.begin(), path.end());
      const std::vector<std::int64_t> g = this->GlobalWalk(trial);
      const std::size_t t = trial.size();
      bool ok = true;
      for (long long k = (long long)kept.size() - 3; k < (long long)t + 3 && ok; ++k)
      {
        ok = !this->Builder.IsSimple(
          g, std::size_t((k % (long long)t + (long long)t) % (long long)t), true);
      }
      if (ok)
      {
        best = path;
      }
      return;
    }
    for (int v : this->Adjacency[std::size_t(last)])
    {
      if (inKept[std::size_t(v)] || !near(v) ||
        std::find(path.begin(), path.end(), v) != path.end())
      {
        continue;
      }
      // Chordless: v touches no kept voxel but `from` (when it comes first) and `to`, and no
      // path voxel but the last.
      bool chord = false;
      for (int w : this->Adjacency[std::size_t(v)])
      {
        const bool allowed = w == last || (w == from && path.empty()) || w == to;
        chord = chord ||
          (!allowed &&
            (inKept[std::size_t(w)] || std::find(path.begin(), path.end(), w) != path.end()));
      }
      if (chord)
      {
        continue;
      }
      path.push_back(v);
      extend(v);
      path.pop_back();
    }
  };
  extend(from);
  return best;
}

void DIGCurveBuilder::Drawing::JoinWalks()
{
  // Loops drawn through different cuts of a branching component may not meet: join them by
  // shortest paths inside the component, so that the DIG stays connected.
  const std::size_t m = this->Global.size();
  for (;;)
  {
    std::vector<int> part(m, -1);
    for (const auto& walk : this->Paths.Walks)
    {
      for (std::int64_t g : walk)
      {
        part[std::size_t(this->LocalOf(g))] = 0;
      }
    }
    // Grow part 1 from the first walk's voxels through the drawn voxels.
    std::vector<int> stack{ this->LocalOf(this->Paths.Walks.front().front()) };
    part[std::size_t(stack.front())] = 1;
    while (!stack.empty())
    {
      const int v = stack.back();
      stack.pop_back();
      for (int u : this->Adjacency[std::size_t(v)])
      {
        if (part[std::size_t(u)] == 0)
        {
          part[std::size_t(u)] = 1;
          stack.push_back(u);
        }
      }
    }
    if (std::find(part.begin(), part.end(), 0) == part.end())
    {
      return;
    }
    // Breadth first from the joined part to the nearest drawn voxel outside it.
    std::vector<int> previous(m, -2), queue;
    for (std::size_t v = 0; v < m; ++v)
    {
      if (part[v] == 1)
      {
        previous[v] = -1;
        queue.push_back(int(v));
      }
    }
    int reached = -1;
    for (std::size_t head = 0; head < queue.size() && reached < 0; ++head)
    {
      for (int u : this->Adjacency[std::size_t(queue[head])])
      {
        if (previous[std::size_t(u)] == -2)
        {
          previous[std::size_t(u)] = queue[head];
          queue.push_back(u);
          if (part[std::size_t(u)] == 0)
          {
            reached = u;
            break;
          }
        }
      }
    }
    std::vector<int> bridge;
    for (int v = reached; v >= 0; v = previous[std::size_t(v)])
    {
      bridge.push_back(v);
    }
    this->Emit(bridge, false);
  }
}

DIGPaths DIGCurveBuilder::Drawing::Finish()
{
  DIGPaths& paths = this->Paths;
  for (std::size_t w = 0; w < paths.Walks.size(); ++w)
  {
    const auto simple = this->Builder.SimpleVoxels(paths.Walks[w], paths.WalkClosed[w] != 0);
    paths.Simple.insert(paths.Simple.end(), simple.begin(), simple.end());
  }
  std::sort(paths.Simple.begin(), paths.Simple.end());
  paths.Simple.erase(std::unique(paths.Simple.begin(), paths.Simple.end()), paths.Simple.end());
  paths.SimplePixels = paths.Simple.size();
  return std::move(paths);
}

DIGPaths DIGCurveBuilder::Build(const std::vector<std::int64_t>& component, long long euler) const
{
  if (component.empty())
  {
    return DIGPaths();
  }
  Drawing drawing(*this, component);
  const long long loops = 1 - euler; // B1 of a connected level-set piece (B2 = 0)
  if (loops <= 0)
  {
    drawing.DrawOpenWalk();
  }
  else
  {
    drawing.DrawLoops(loops);
  }
  drawing.JoinWalks();
  return drawing.Finish();
}

} // namespace dig
