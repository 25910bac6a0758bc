// SPDX-License-Identifier: BSD-3-Clause
#include "digHandleLoops.h"

#include "digDisjointSets.h"
#include "digGeodesicBFS.h"
#include "digMemory.h"
#include "digNeighborCells.h"
#include "digVoxelTopology.h"

#include <vtkSMPThreadLocal.h>
#include <vtkSMPTools.h>

#include <algorithm>
#include <deque>

namespace dig
{
namespace
{
/// A spanning forest of a level graph: per node the tree edge to its parent (-1 at a root) and
/// its depth.
struct SpanningForest
{
  std::vector<int> ParentEdge;
  std::vector<int> Depth;
  std::vector<std::uint8_t> InTree; ///< per edge
};

SpanningForest MakeSpanningForest(const LevelGraph& graph)
{
  std::vector<std::vector<int>> up, down;
  graph.Adjacency(up, down);
  const std::size_t count = graph.Nodes.size();
  SpanningForest forest;
  forest.ParentEdge.assign(count, -1);
  forest.Depth.assign(count, -1);
  forest.InTree.assign(graph.Edges.size(), 0);
  // Roots: per graph component its lowest node (lowest layer, then lowest id).
  std::vector<int> order(count);
  for (std::size_t i = 0; i < count; ++i)
  {
    order[i] = int(i);
  }
  std::stable_sort(order.begin(), order.end(), [&graph](int a, int b) {
    return graph.Nodes[std::size_t(a)].Layer < graph.Nodes[std::size_t(b)].Layer;
  });
  std::deque<int> queue;
  for (int root : order)
  {
    if (forest.Depth[std::size_t(root)] >= 0)
    {
      continue;
    }
    forest.Depth[std::size_t(root)] = 0;
    queue.push_back(root);
    while (!queue.empty())
    {
      const int node = queue.front();
      queue.pop_front();
      for (const auto* edges : { &up[std::size_t(node)], &down[std::size_t(node)] })
      {
        for (int e : *edges)
        {
          const LevelGraphEdge& edge = graph.Edges[std::size_t(e)];
          const int other = edge.Lower == node ? edge.Upper : edge.Lower;
          if (forest.Depth[std::size_t(other)] < 0)
          {
            forest.Depth[std::size_t(other)] = forest.Depth[std::size_t(node)] + 1;
            forest.ParentEdge[std::size_t(other)] = e;
            forest.InTree[std::size_t(e)] = 1;
            queue.push_back(other);
          }
        }
      }
    }
  }
  return forest;
}

/// The part of a level graph a cycle is drawn in: the nodes and edges of the tree path that a
/// closing edge's cycle follows, and which steps between two of its nodes may be taken.
class Corridor
{
public:
  /// The tree path between the ends of edge `closing`; Valid() is false when they lie in
  /// different trees (which cannot happen for an edge of the graph).
  Corridor(const LevelGraph& graph, const SpanningForest& forest, int closing)
    : Graph(graph)
  {
    const LevelGraphEdge& e = graph.Edges[std::size_t(closing)];
    int a = e.Lower, b = e.Upper;
    this->Nodes = { a, b };
    auto parent = [&](int node) {
      const LevelGraphEdge& up = graph.Edges[std::size_t(forest.ParentEdge[std::size_t(node)])];
      return up.Lower == node ? up.Upper : up.Lower;
    };
    while (a != b)
    {
      int& deeper = forest.Depth[std::size_t(a)] >= forest.Depth[std::size_t(b)] ? a : b;
      if (forest.ParentEdge[std::size_t(deeper)] < 0)
      {
        this->Nodes.clear();
        return;
      }
      this->Edges.push_back(forest.ParentEdge[std::size_t(deeper)]);
      deeper = parent(deeper);
      this->Nodes.push_back(deeper);
    }
    std::sort(this->Nodes.begin(), this->Nodes.end());
    this->Nodes.erase(std::unique(this->Nodes.begin(), this->Nodes.end()), this->Nodes.end());
    std::sort(this->Edges.begin(), this->Edges.end());
    // Per node pair of the path: may every contact between them be crossed? On an exact graph
    // the contact two voxels of the pair touch through is one of the pair's edges, so that only
    // a pair with edges off the path (a double edge) needs EdgeBetween.
    for (int edge : this->Edges)
    {
      const LevelGraphEdge& step = graph.Edges[std::size_t(edge)];
      const auto between = std::equal_range(graph.Edges.begin(), graph.Edges.end(), step,
        [](const LevelGraphEdge& x, const LevelGraphEdge& y) {
          return x.Lower != y.Lower ? x.Lower < y.Lower : x.Upper < y.Upper;
        });
      bool every = true;
      for (auto it = between.first; it != between.second; ++it)
      {
        every = every && this->OnPath(int(it - graph.Edges.begin()));
      }
      this->Pairs.push_back({ PairOf(step.Lower, step.Upper), every });
    }
    std::sort(this->Pairs.begin(), this->Pairs.end());
  }

  bool Valid() const { return !this->Nodes.empty(); }

  /// May the walk step from voxel x (of node nodeX) to voxel w of another node nodeW: is nodeW
  /// on the path, and the contact x and w touch through one of the path's edges?
  bool MayCross(const VoxelIndex& index, const std::vector<VoxelKey>& keys, std::int64_t x,
    std::int64_t w, int nodeX, int nodeW) const
  {
    if (!this->Graph.Exact)
    {
      return std::binary_search(this->Nodes.begin(), this->Nodes.end(), nodeW) &&
        this->OnPath(this->Graph.EdgeBetween(index, keys, x, w));
    }
    const std::uint64_t pair = PairOf(nodeX, nodeW);
    const auto it = std::lower_bound(
      this->Pairs.begin(), this->Pairs.end(), std::pair<std::uint64_t, bool>{ pair, false });
    if (it == this->Pairs.end() || it->first != pair)
    {
      return false; // no edge of the path joins the two nodes
    }
    return it->second || this->OnPath(this->Graph.EdgeBetween(index, keys, x, w));
  }

private:
  static std::uint64_t PairOf(int a, int b)
  {
    return (std::uint64_t(std::uint32_t(std::min(a, b))) << 32) | std::uint32_t(std::max(a, b));
  }
  bool OnPath(int edge) const
  {
    return std::binary_search(this->Edges.begin(), this->Edges.end(), edge);
  }

  const LevelGraph& Graph;
  std::vector<int> Nodes; ///< sorted
  std::vector<int> Edges; ///< the tree path's, sorted
  std::vector<std::pair<std::uint64_t, bool>> Pairs;
};

/// Draws the cycle that edge `closing` makes with the tree (see the header); empty if the
/// tree path cannot be walked (it always can on a graph built from these voxels).
DIG_POPCOUNT_CLONES
std::vector<std::int64_t> DrawCycle(const VoxelIndex& index, const std::vector<VoxelKey>& keys,
  const LevelGraph& graph, const SpanningForest& forest, int closing,
  std::vector<std::uint64_t>& visited)
{
  const LevelGraphEdge& e = graph.Edges[std::size_t(closing)];
  const Corridor corridor(graph, forest, closing);
  if (!corridor.Valid())
  {
    return {};
  }
  // Breadth first from the upper voxel to the lower one, meeting neighbors in NeighborOrder.
  // `visited` (one bit per list position, a spare word) is cleared on the visited voxels before
  // returning. Every visited voxel's node is on the path, as the first one's is. A queue entry
  // carries what its expansion reads (linear position, node) and its parent's entry, so that
  // the search reads no per-voxel array but the index, the flags and the neighbors' nodes.
  struct Step
  {
    std::int64_t Linear;
    std::int64_t Voxel;
    std::int32_t Node;
    std::int32_t Parent; ///< queue entry of the voxel it was reached from
  };
  const NeighborCells neighbors(index);
  auto flag = [&visited](
                std::int64_t v) { visited[std::size_t(v >> 6)] ^= std::uint64_t(1) << (v & 63); };
  BlockPositions block;
  std::vector<Step> queue;
  ReserveOnHugePages(queue, keys.size()); // the corridor may be most of the voxels
  queue.push_back({ index.GetLinearPositions()[std::size_t(e.UpperVoxel)], e.UpperVoxel,
    graph.NodeOfVoxel[std::size_t(e.UpperVoxel)], -1 });
  flag(e.UpperVoxel);
  std::size_t found = e.UpperVoxel == e.LowerVoxel ? 0 : queue.max_size();
  for (std::size_t head = 0; head < queue.size() && found == queue.max_size(); ++head)
  {
    const Step x = queue[head];
    if (head + SearchPrefetchDistance < queue.size())
    {
      neighbors.Prefetch(queue[head + SearchPrefetchDistance].Linear);
    }
    neighbors.ReadUnflagged(x.Linear, visited.data(), block);
    for (std::uint8_t cell : NeighborCells::NeighborOrder)
    {
      const std::int64_t w = block[cell];
      if (w < 0)
      {
        continue;
      }
      const int nodeW = graph.NodeOfVoxel[std::size_t(w)];
      if (nodeW != x.Node && !corridor.MayCross(index, keys, x.Voxel, w, x.Node, nodeW))
      {
        continue;
      }
      flag(w);
      queue.push_back({ neighbors.CellLinear(x.Linear, cell), w, nodeW, std::int32_t(head) });
      if (w == e.LowerVoxel)
      {
        found = queue.size() - 1;
        break;
      }
    }
  }
  std::vector<std::int64_t> loop;
  if (found != queue.max_size())
  {
    for (std::int64_t at = std::int64_t(found); at >= 0; at = queue[std::size_t(at)].Parent)
    {
      loop.push_back(queue[std::size_t(at)].Voxel);
    }
    std::reverse(loop.begin(), loop.end());
  }
  for (const Step& step : queue)
  {
    flag(step.Voxel);
  }
  return loop;
}

/// What DrawCycle needs per voxel.
struct SearchScratch
{
  std::vector<std::uint64_t> Visited;
};

/// The edges a spanning forest leaves out, in edge order: each closes one independent cycle.
std::vector<int> ClosingEdges(const SpanningForest& forest)
{
  std::vector<int> closing;
  for (std::size_t e = 0; e < forest.InTree.size(); ++e)
  {
    if (!forest.InTree[e])
    {
      closing.push_back(int(e));
    }
  }
  return closing;
}

/// The level graph with every distance its own layer.
void BuildTauOneGraph(const VoxelIndex& index, const std::vector<VoxelKey>& keys,
  const std::vector<std::int32_t>& distances, LevelGraph& graph)
{
  const std::vector<int> layer(distances.begin(), distances.end());
  LevelGraphBuilder::Build(index, keys, layer, distances, graph);
}
} // namespace

DIG_POPCOUNT_CLONES
void HandleLoopFinder::MarkTube(const VoxelIndex& index, const std::vector<std::int64_t>& loop,
  std::vector<std::uint8_t>& removed)
{
  const auto offsets = index.NeighborOffsets(26);
  const std::vector<std::int64_t>& linear = index.GetLinearPositions();
  for (std::int64_t v : loop)
  {
    removed[std::size_t(v)] = 1;
    for (std::int64_t offset : offsets)
    {
      const std::int64_t w = index.FindLinear(linear[std::size_t(v)] + offset);
      if (w >= 0)
      {
        removed[std::size_t(w)] = 1;
      }
    }
  }
}

namespace
{
/// The list position of the first voxel of the z plane after voxel p's.
std::size_t NextPlane(const std::vector<VoxelKey>& keys, std::size_t p)
{
  const VoxelKey plane = keys[p] >> (2 * CoordinateBits);
  return std::size_t(std::lower_bound(keys.begin() + std::ptrdiff_t(p), keys.end(),
                       (plane + 1) << (2 * CoordinateBits)) -
    keys.begin());
}

/// Unites each voxel of [first, last) left (not `removed`) with its earlier 26-neighbors left
/// at list positions >= lowest; returns the number of unions that joined two sets.
DIG_POPCOUNT_CLONES
std::size_t UniteWithEarlierNeighbors(const VoxelIndex& index,
  const std::vector<std::uint8_t>& removed, std::size_t first, std::size_t last, std::size_t lowest,
  DisjointSets& sets)
{
  const NeighborCells neighbors(index);
  const std::vector<std::int64_t>& linear = index.GetLinearPositions();
  BlockPositions block;
  std::size_t unions = 0;
  for (std::size_t v = first; v < last; ++v)
  {
    if (removed[v])
    {
      continue;
    }
    neighbors.Read(linear[v], block, 5);
    JoinEarlierNeighbors(
      block, [&](std::int64_t u) { return u >= std::int64_t(lowest) && !removed[std::size_t(u)]; },
      [&](std::int64_t u) { unions += sets.Unite(std::uint32_t(u), std::uint32_t(v)) ? 1 : 0; });
  }
  return unions;
}
} // namespace

long long HandleLoopFinder::CountComponentsLeft(const VoxelIndex& index,
  const std::vector<VoxelKey>& keys, const std::vector<std::uint8_t>& removed)
{
  // Components = voxels left - unions that joined two sets. The list is cut into chunks of
  // whole z planes, united in parallel within themselves (each chunk's sets stay in its own
  // part of the union-find); then the first plane of each chunk is joined to the plane below.
  const std::size_t n = keys.size();
  const std::size_t threads = std::size_t(std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads()));
  std::vector<std::size_t> starts{ 0 };
  for (std::size_t c = 1; threads > 1 && c < 4 * threads; ++c)
  {
    const std::size_t at = c * n / (4 * threads);
    const std::size_t start = at < n ? NextPlane(keys, at) : n;
    if (start > starts.back() && start < n)
    {
      starts.push_back(start);
    }
  }
  starts.push_back(n);
  DisjointSets sets(n);
  std::vector<std::size_t> unions(starts.size() - 1, 0);
  vtkSMPTools::For(0, vtkIdType(unions.size()), 1, [&](vtkIdType first, vtkIdType last) {
    for (vtkIdType c = first; c < last; ++c)
    {
      unions[std::size_t(c)] = UniteWithEarlierNeighbors(index, removed, starts[std::size_t(c)],
        starts[std::size_t(c) + 1], starts[std::size_t(c)], sets);
    }
  });
  long long components =
    (long long)(n - std::size_t(std::count(removed.begin(), removed.end(), 1)));
  for (std::size_t c = 0; c < unions.size(); ++c)
  {
    components -= (long long)unions[c];
    if (c > 0)
    {
      components -= (long long)UniteWithEarlierNeighbors(
        index, removed, starts[c], NextPlane(keys, starts[c]), 0, sets);
    }
  }
  return components;
}

std::vector<std::int64_t> HandleLoopFinder::DrawFirstCycle(
  const VoxelIndex& index, const std::vector<VoxelKey>& keys, const LevelGraph& graph)
{
  const SpanningForest forest = MakeSpanningForest(graph);
  const std::vector<int> closing = ClosingEdges(forest);
  if (closing.empty())
  {
    return {};
  }
  std::vector<std::uint64_t> visited(keys.size() / 64 + 2, 0);
  return DrawCycle(index, keys, graph, forest, closing.front(), visited);
}

bool HandleLoopFinder::Find(const VoxelIndex& index, const std::vector<VoxelKey>& keys,
  const LevelGraph& graph, const std::vector<std::int32_t>& distances, long long genus,
  bool everyDistanceALayer, std::vector<HandleLoop>& loops, const ProgressHooks& hooks,
  const std::vector<std::int64_t>* firstCycle) const
{
  loops.clear();
  const std::size_t n = keys.size();
  if (genus <= 0 || n == 0)
  {
    return true;
  }
  std::vector<std::uint8_t> removed(n, 0);
  // The voxels' 26-components: on an exact level graph of them, its components (two 26-adjacent
  // voxels of two nodes share a lattice point, so their nodes share an edge).
  const long long components = graph.Exact && graph.NodeOfVoxel.size() == n
    ? graph.Components
    : CountComponentsLeft(index, keys, removed);
  // Per thread: DrawCycle's visited flags (clear between calls).
  vtkSMPThreadLocal<SearchScratch> scratch;
  const long long threads = std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
  // Tries the cycles of `source` in edge order until there are `genus` loops. They are drawn in
  // parallel, as many at a time as loops are missing (at most one per thread), and accepted in
  // edge order.
  auto take = [&](const LevelGraph& source, int sourceId) {
    const SpanningForest forest = MakeSpanningForest(source);
    const std::vector<int> closing = ClosingEdges(forest);
    for (std::size_t first = 0; first < closing.size() && (long long)loops.size() < genus;)
    {
      if (hooks.Aborted())
      {
        return false;
      }
      const std::size_t last = std::min(
        closing.size(), first + std::size_t(std::min(threads, genus - (long long)loops.size())));
      std::vector<std::vector<std::int64_t>> cycles(last - first);
      // The DIG graph's first cycle may have been drawn by the caller already.
      const bool given = sourceId == 0 && first == 0 && firstCycle;
      if (given)
      {
        cycles[0] = *firstCycle;
      }
      vtkSMPTools::For(vtkIdType(first + (given ? 1 : 0)), vtkIdType(last), 1,
        [&](vtkIdType begin, vtkIdType end) {
          SearchScratch& search = scratch.Local();
          search.Visited.resize(n / 64 + 2, 0);
          for (vtkIdType c = begin; c < end; ++c)
          {
            cycles[std::size_t(c) - first] =
              DrawCycle(index, keys, source, forest, closing[std::size_t(c)], search.Visited);
          }
        });
      for (std::vector<std::int64_t>& loop : cycles)
      {
        if (loop.size() < 3)
        {
          continue;
        }
        std::vector<std::uint8_t> trial = removed;
        MarkTube(index, loop, trial);
        if (CountComponentsLeft(index, keys, trial) <= components)
        {
          removed.swap(trial);
          loops.push_back({ std::move(loop), sourceId });
        }
      }
      first = last;
    }
    return true;
  };
  if (!take(graph, 0))
  {
    return false;
  }
  hooks.Progress(0.3);
  LevelGraph other;
  if ((long long)loops.size() < genus && !everyDistanceALayer)
  {
    BuildTauOneGraph(index, keys, distances, other);
    if (!take(other, 1))
    {
      return false;
    }
  }
  // Further seeds: each the voxel farthest from all seeds so far (lowest position on ties).
  std::vector<std::int64_t> seeds;
  for (std::size_t v = 0; v < n; ++v)
  {
    if (distances[v] == 0)
    {
      seeds.push_back(std::int64_t(v));
    }
  }
  GeodesicBFS bfs;
  for (int extra = 0; extra < this->MaximumExtraSeeds && (long long)loops.size() < genus; ++extra)
  {
    GeodesicBFSResult fromAll;
    if (!bfs.Execute(index, n, seeds, fromAll))
    {
      return false;
    }
    const auto farthest = std::max_element(fromAll.Distances.begin(), fromAll.Distances.end());
    if (farthest == fromAll.Distances.end() || *farthest <= 0)
    {
      break;
    }
    const std::int64_t seed = std::int64_t(farthest - fromAll.Distances.begin());
    seeds.push_back(seed);
    GeodesicBFSResult fromSeed;
    if (!bfs.Execute(index, n, { seed }, fromSeed))
    {
      return false;
    }
    // Voxels of other components stay unreached (-1): give them their own layer below.
    BuildTauOneGraph(index, keys, fromSeed.Distances, other);
    if (!take(other, extra + 2))
    {
      return false;
    }
    hooks.Progress(0.3 + 0.7 * (extra + 1) / this->MaximumExtraSeeds);
  }
  hooks.Progress(1.0);
  return true;
}

} // namespace dig
