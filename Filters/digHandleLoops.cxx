// SPDX-License-Identifier: BSD-3-Clause
#include "digHandleLoops.h"

#include "digGeodesicBFS.h"
#include "digVoxelTopology.h"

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

/// Draws the cycle that edge `closing` makes with the tree (see the header); empty if the
/// tree path cannot be walked (it always can on a graph built from these voxels).
std::vector<std::int64_t> DrawCycle(const VoxelIndex& index, const std::vector<VoxelKey>& keys,
  const LevelGraph& graph, const SpanningForest& forest, int closing,
  std::vector<std::int32_t>& previous)
{
  const LevelGraphEdge& e = graph.Edges[std::size_t(closing)];
  // The tree path between the two ends: nodes and edges.
  std::vector<int> nodes, edges;
  int a = e.Lower, b = e.Upper;
  nodes.push_back(a);
  nodes.push_back(b);
  auto parent = [&](int node) {
    const LevelGraphEdge& up = graph.Edges[std::size_t(forest.ParentEdge[std::size_t(node)])];
    return up.Lower == node ? up.Upper : up.Lower;
  };
  while (a != b)
  {
    int& deeper = forest.Depth[std::size_t(a)] >= forest.Depth[std::size_t(b)] ? a : b;
    if (forest.ParentEdge[std::size_t(deeper)] < 0)
    {
      return {}; // different trees: cannot happen for an edge of the graph
    }
    edges.push_back(forest.ParentEdge[std::size_t(deeper)]);
    deeper = parent(deeper);
    nodes.push_back(deeper);
  }
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  std::sort(edges.begin(), edges.end());
  auto inCorridor = [&nodes](
                      int node) { return std::binary_search(nodes.begin(), nodes.end(), node); };
  auto allowed = [&edges](
                   int edge) { return std::binary_search(edges.begin(), edges.end(), edge); };

  // Breadth first from the upper voxel to the lower one; `previous` (per list position, -1
  // when unvisited) is reset on the visited voxels before returning.
  const auto offsets = index.NeighborOffsets(26);
  const std::vector<std::int64_t>& linear = index.GetLinearPositions();
  std::vector<std::int64_t> visited{ e.UpperVoxel };
  previous[std::size_t(e.UpperVoxel)] = std::int32_t(e.UpperVoxel);
  bool found = e.UpperVoxel == e.LowerVoxel;
  for (std::size_t head = 0; head < visited.size() && !found; ++head)
  {
    const std::int64_t x = visited[head];
    const int nodeX = graph.NodeOfVoxel[std::size_t(x)];
    for (std::int64_t offset : offsets)
    {
      const std::int64_t w = index.FindLinear(linear[std::size_t(x)] + offset);
      if (w < 0 || previous[std::size_t(w)] >= 0)
      {
        continue;
      }
      const int nodeW = graph.NodeOfVoxel[std::size_t(w)];
      if (nodeW != nodeX && (!inCorridor(nodeW) || !allowed(graph.EdgeBetween(index, keys, x, w))))
      {
        continue;
      }
      if (nodeW == nodeX && !inCorridor(nodeW))
      {
        continue;
      }
      previous[std::size_t(w)] = std::int32_t(x);
      visited.push_back(w);
      if (w == e.LowerVoxel)
      {
        found = true;
        break;
      }
    }
  }
  std::vector<std::int64_t> loop;
  if (found)
  {
    for (std::int64_t v = e.LowerVoxel;; v = previous[std::size_t(v)])
    {
      loop.push_back(v);
      if (v == e.UpperVoxel)
      {
        break;
      }
    }
    std::reverse(loop.begin(), loop.end());
  }
  for (std::int64_t v : visited)
  {
    previous[std::size_t(v)] = -1;
  }
  return loop;
}

/// The level graph with every distance its own layer.
void BuildTauOneGraph(const VoxelIndex& index, const std::vector<VoxelKey>& keys,
  const std::vector<std::int32_t>& distances, LevelGraph& graph)
{
  const std::vector<int> layer(distances.begin(), distances.end());
  LevelGraphBuilder::Build(index, keys, layer, distances, graph);
}
} // namespace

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

long long HandleLoopFinder::CountComponentsLeft(const VoxelIndex& index,
  const std::vector<VoxelKey>& keys, const std::vector<std::uint8_t>& removed)
{
  std::vector<VoxelKey> left;
  left.reserve(keys.size());
  for (std::size_t v = 0; v < keys.size(); ++v)
  {
    if (!removed[v])
    {
      left.push_back(keys[v]);
    }
  }
  if (left.size() == keys.size())
  {
    return VoxelTopology::CountComponents(keys, index);
  }
  VoxelIndex leftIndex;
  leftIndex.Build(left);
  return VoxelTopology::CountComponents(left, leftIndex);
}

bool HandleLoopFinder::Find(const VoxelIndex& index, const std::vector<VoxelKey>& keys,
  const LevelGraph& graph, const std::vector<std::int32_t>& distances, long long genus,
  bool everyDistanceALayer, std::vector<HandleLoop>& loops, const ProgressHooks& hooks) const
{
  loops.clear();
  const std::size_t n = keys.size();
  if (genus <= 0 || n == 0)
  {
    return true;
  }
  std::vector<std::int32_t> previous(n, -1);
  std::vector<std::uint8_t> removed(n, 0);
  const long long components = CountComponentsLeft(index, keys, removed);
  // Tries every cycle of `source` until there are `genus` loops.
  auto take = [&](const LevelGraph& source, int sourceId) {
    const SpanningForest forest = MakeSpanningForest(source);
    for (std::size_t e = 0; e < source.Edges.size() && (long long)loops.size() < genus; ++e)
    {
      if (forest.InTree[e])
      {
        continue;
      }
      if (hooks.Aborted())
      {
        return false;
      }
      std::vector<std::int64_t> loop = DrawCycle(index, keys, source, forest, int(e), previous);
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
