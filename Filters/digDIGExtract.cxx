// SPDX-License-Identifier: BSD-3-Clause
#include "digDIGExtract.h"

#include "digDisjointSets.h"
#include "digVoxelTopology.h"

#include <algorithm>
#include <map>

namespace dig
{

namespace
{
/// The 26 neighbour offsets and their adjacency order (1 face, 2 edge, 3 corner).
struct Neighbourhood
{
  std::vector<std::array<int, 3>> Offsets = NeighbourhoodOffsets(26);
  std::vector<std::int64_t> Linear;
  std::vector<int> Order;
  explicit Neighbourhood(const VoxelIndex& index)
    : Linear(index.NeighbourOffsets(26))
  {
    for (const auto& d : this->Offsets)
    {
      this->Order.push_back((d[0] != 0) + (d[1] != 0) + (d[2] != 0));
    }
  }
};

/// Are the marked cells of a 3x3x3 block (centre excluded) 26-connected among themselves?
bool BlockConnected(const bool present[27])
{
  int first = -1, count = 0;
  for (int i = 0; i < 27; ++i)
  {
    if (i != 13 && present[i])
    {
      first = first < 0 ? i : first;
      ++count;
    }
  }
  if (count <= 1)
  {
    return true;
  }
  bool seen[27] = { false };
  int stack[27], top = 0, reached = 1;
  stack[top++] = first;
  seen[first] = true;
  while (top > 0)
  {
    const int c = stack[--top];
    const int cx = c % 3, cy = (c / 3) % 3, cz = c / 9;
    for (int n = 0; n < 27; ++n)
    {
      if (n == 13 || seen[n] || !present[n])
      {
        continue;
      }
      const int nx = n % 3, ny = (n / 3) % 3, nz = n / 9;
      if (std::abs(nx - cx) <= 1 && std::abs(ny - cy) <= 1 && std::abs(nz - cz) <= 1)
      {
        seen[n] = true;
        stack[top++] = n;
        ++reached;
      }
    }
  }
  return reached == count;
}

int BlockIndex(const std::array<int, 3>& d)
{
  return (d[0] + 1) + 3 * (d[1] + 1) + 9 * (d[2] + 1);
}
} // namespace

std::vector<std::pair<int, int>> DIGExtractor::Levels(int maximum) const
{
  std::vector<std::pair<int, int>> levels;
  if (!this->ExplicitDistances.empty())
  {
    std::vector<int> sorted = this->ExplicitDistances;
    std::sort(sorted.begin(), sorted.end());
    sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
    int position = 0;
    for (int d : sorted)
    {
      if (d >= 0 && d <= maximum)
      {
        levels.push_back({ ++position, d });
      }
    }
    return levels;
  }
  const int tau = std::max(1, this->Tau);
  const int last = this->LastLevel < 0 ? maximum / tau : std::min(this->LastLevel, maximum / tau);
  for (int k = std::max(0, this->FirstLevel); k <= last; ++k)
  {
    levels.push_back({ k, k * tau });
  }
  return levels;
}

bool DIGExtractor::IsSimpleInProjection(const VoxelIndex& index, const std::vector<VoxelKey>& keys,
  const std::vector<std::uint8_t>& axes, const std::vector<std::uint8_t>& inDIG, std::int64_t q)
{
  static const auto offsets = NeighbourhoodOffsets(26);
  const auto c = UnpackVoxel(keys[std::size_t(q)]);
  const int f = axes[std::size_t(q)] % 3;
  const int a0 = f == 0 ? 1 : 0, a1 = f == 2 ? 1 : 2;
  bool covered[3][3] = { { false } };
  for (const auto& d : offsets)
  {
    const std::int64_t n = index.Find(c[0] + d[0], c[1] + d[1], c[2] + d[2]);
    if (n >= 0 && inDIG[std::size_t(n)])
    {
      covered[d[a0] + 1][d[a1] + 1] = true;
    }
  }
  // 8-components of the uncovered window pixels, centre excluded.
  bool seen[3][3] = { { false } };
  int components = 0;
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      if ((i == 1 && j == 1) || covered[i][j] || seen[i][j])
      {
        continue;
      }
      ++components;
      int stack[9][2], top = 0;
      stack[top][0] = i;
      stack[top++][1] = j;
      seen[i][j] = true;
      while (top > 0)
      {
        --top;
        const int ci = stack[top][0], cj = stack[top][1];
        for (int ni = std::max(0, ci - 1); ni <= std::min(2, ci + 1); ++ni)
        {
          for (int nj = std::max(0, cj - 1); nj <= std::min(2, cj + 1); ++nj)
          {
            if ((ni == 1 && nj == 1) || covered[ni][nj] || seen[ni][nj])
            {
              continue;
            }
            seen[ni][nj] = true;
            stack[top][0] = ni;
            stack[top++][1] = nj;
          }
        }
      }
    }
  }
  return components <= 1;
}

bool DIGExtractor::IsZeroMinimal(const VoxelIndex& index, const std::vector<VoxelKey>& keys,
  const std::vector<std::uint8_t>& axes, const std::vector<std::uint8_t>& inDIG,
  const std::vector<std::int64_t>& dig)
{
  for (std::int64_t q : dig)
  {
    if (IsSimpleInProjection(index, keys, axes, inDIG, q))
    {
      return false;
    }
  }
  return true;
}

DIG_POPCOUNT_CLONES
bool DIGExtractor::Execute(const VoxelSet& voxels, const std::vector<std::int32_t>& distances,
  DIGExtractResult& result, const ProgressHooks& hooks) const
{
  result = DIGExtractResult();
  const std::size_t n = voxels.Size();
  if (n == 0 || distances.size() != n)
  {
    return true;
  }
  const int maximum = *std::max_element(distances.begin(), distances.end());
  const auto levels = this->Levels(maximum);
  for (const auto& level : levels)
  {
    result.LevelNumbers.push_back(level.first);
    result.Distances.push_back(level.second);
  }
  const int K = int(levels.size());

  // Layer of every distance: 2i + 1 for L_(i+1), even layers for the bands around them.
  std::vector<int> layerOfDistance(std::size_t(maximum) + 1, 0);
  {
    int i = 0;
    for (int d = 0; d <= maximum; ++d)
    {
      while (i < K && levels[std::size_t(i)].second < d)
      {
        ++i;
      }
      layerOfDistance[std::size_t(d)] =
        (i < K && levels[std::size_t(i)].second == d) ? 2 * i + 1 : 2 * i;
    }
  }
  std::vector<int> layer(n);
  for (std::size_t v = 0; v < n; ++v)
  {
    layer[v] = layerOfDistance[std::size_t(distances[v])];
  }

  VoxelIndex index;
  index.Build(voxels.Keys);
  const Neighbourhood hood(index);
  const std::vector<std::int64_t>& linear = index.GetLinearPositions();
  hooks.Progress(0.1);

  // Nodes: 26-components of each layer.
  DisjointSets sets(n);
  for (std::size_t v = 0; v < n; ++v)
  {
    for (std::int64_t offset : hood.Linear)
    {
      if (offset >= 0)
      {
        continue; // each pair once, from its later voxel
      }
      const std::int64_t u = index.FindLinear(linear[v] + offset);
      if (u >= 0 && layer[std::size_t(u)] == layer[v])
      {
        sets.Unite(std::uint32_t(u), std::uint32_t(v));
      }
    }
  }
  std::vector<int> nodeOf(n, -1);
  for (std::size_t v = 0; v < n; ++v)
  {
    const std::uint32_t root = sets.Find(std::uint32_t(v));
    if (nodeOf[root] < 0)
    {
      nodeOf[root] = int(result.Nodes.size());
      LevelGraphNode node;
      node.Layer = layer[v];
      node.Level = layer[v] % 2 == 1 ? levels[std::size_t(layer[v] / 2)].first
                                     : (layer[v] == 0 ? 0 : levels[std::size_t(layer[v] / 2 - 1)].first);
      node.Distance = distances[v];
      result.Nodes.push_back(node);
    }
    nodeOf[v] = nodeOf[root];
    LevelGraphNode& node = result.Nodes[std::size_t(nodeOf[v])];
    const auto c = UnpackVoxel(voxels.Keys[v]);
    for (int a = 0; a < 3; ++a)
    {
      node.Centroid[a] += c[a];
    }
    ++node.Size;
    node.Distance = std::min(node.Distance, int(distances[v]));
  }
  for (auto& node : result.Nodes)
  {
    for (int a = 0; a < 3; ++a)
    {
      node.Centroid[a] /= double(node.Size);
    }
  }
  hooks.Progress(0.3);
  if (hooks.Aborted())
  {
    return false;
  }

  // Edges between nodes of touching voxels.
  std::vector<std::pair<int, int>> edges;
  for (std::size_t v = 0; v < n; ++v)
  {
    for (std::int64_t offset : hood.Linear)
    {
      const std::int64_t u = index.FindLinear(linear[v] + offset);
      if (u >= 0 && layer[std::size_t(u)] < layer[v])
      {
        edges.push_back({ nodeOf[std::size_t(u)], nodeOf[v] });
      }
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  result.Edges = edges;
  DisjointSets graph(result.Nodes.size());
  long long unions = 0;
  std::vector<int> up(result.Nodes.size(), 0), down(result.Nodes.size(), 0);
  for (const auto& e : edges)
  {
    unions += graph.Unite(std::uint32_t(e.first), std::uint32_t(e.second)) ? 1 : 0;
    ++up[std::size_t(e.first)];
    ++down[std::size_t(e.second)];
  }
  result.GraphComponents = (long long)result.Nodes.size() - unions;
  result.Genus = (long long)edges.size() - (long long)result.Nodes.size() + result.GraphComponents;
  std::vector<int> articulation;
  for (std::size_t i = 0; i < result.Nodes.size(); ++i)
  {
    const int l = result.Nodes[i].Layer;
    if (up[i] >= 2)
    {
      result.SplitEvents += up[i] - 1;
      // The two branches show at the next DIG level above the node.
      const int next = (l % 2 == 1 ? l + 2 : l + 1) / 2;
      if (next < K)
      {
        articulation.push_back(levels[std::size_t(next)].second);
      }
    }
    if (down[i] >= 2)
    {
      result.MergeEvents += down[i] - 1;
      const int at = (l % 2 == 1 ? l : l + 1) / 2;
      if (at < K)
      {
        articulation.push_back(levels[std::size_t(at)].second);
      }
    }
  }
  std::sort(articulation.begin(), articulation.end());
  articulation.erase(std::unique(articulation.begin(), articulation.end()), articulation.end());
  result.ArticulationDistances = articulation;
  hooks.Progress(0.5);

  // DIGs: the nodes of odd layers, thinned, walked and measured.
  std::vector<std::vector<std::int64_t>> members(result.Nodes.size());
  for (std::size_t v = 0; v < n; ++v)
  {
    if (layer[v] % 2 == 1)
    {
      members[std::size_t(nodeOf[v])].push_back(std::int64_t(v));
    }
  }
  std::vector<std::uint8_t> inDIG(n, 0);
  std::vector<std::uint8_t> visited(n, 0);
  for (std::size_t node = 0; node < result.Nodes.size(); ++node)
  {
    if (result.Nodes[node].Layer % 2 == 0)
    {
      continue;
    }
    DIGCurve dig;
    dig.Level = result.Nodes[node].Level;
    dig.Distance = result.Nodes[node].Distance;
    dig.LevelSetVoxels = members[node].size();
    std::vector<std::int64_t>& kept = members[node];
    for (std::int64_t v : kept)
    {
      inDIG[std::size_t(v)] = 1;
    }
    // Thinning.
    for (bool changed = true; changed;)
    {
      changed = false;
      for (std::int64_t v : kept)
      {
        if (!inDIG[std::size_t(v)])
        {
          continue;
        }
        bool present[27] = { false };
        bool needed = false;
        int neighbours = 0;
        for (std::size_t k = 0; k < hood.Linear.size(); ++k)
        {
          const std::int64_t u = index.FindLinear(linear[std::size_t(v)] + hood.Linear[k]);
          if (u < 0)
          {
            continue;
          }
          needed = needed || distances[std::size_t(u)] == dig.Distance + 1;
          if (inDIG[std::size_t(u)])
          {
            present[BlockIndex(hood.Offsets[k])] = true;
            ++neighbours;
          }
        }
        if (!needed && neighbours >= 2 && BlockConnected(present))
        {
          inDIG[std::size_t(v)] = 0;
          changed = true;
        }
      }
    }
    // Lemma 2 (Steiner repair), as far as it keeps the DIG connected: a naive voxel that is
    // simple in its projection, next to a Steiner voxel of the DIG that forms a tandem with one
    // of its DIG neighbours, is replaced by that tandem (the Steiner voxel is in the DIG
    // already, at the same distance), unless it is an end point or holds the DIG together.
    for (std::int64_t v : kept)
    {
      if (!inDIG[std::size_t(v)] || voxels.Labels[std::size_t(v)] != NaiveLabel ||
        !IsSimpleInProjection(index, voxels.Keys, voxels.Axes, inDIG, v))
      {
        continue;
      }
      bool present[27] = { false };
      int neighbours = 0;
      bool tandem = false;
      for (std::size_t k = 0; k < hood.Linear.size(); ++k)
      {
        const std::int64_t u = index.FindLinear(linear[std::size_t(v)] + hood.Linear[k]);
        if (u < 0 || !inDIG[std::size_t(u)])
        {
          continue;
        }
        present[BlockIndex(hood.Offsets[k])] = true;
        ++neighbours;
        if (voxels.Labels[std::size_t(u)] != SteinerLabel)
        {
          continue;
        }
        // u forms a tandem with a DIG neighbour p of v: p and u are face neighbours along p's
        // functional axis (they project to one pixel of F(p)).
        const std::uint8_t axis = voxels.Axes[std::size_t(u)];
        for (int side = -1; side <= 1 && !tandem; side += 2)
        {
          auto c = UnpackVoxel(voxels.Keys[std::size_t(u)]);
          c[axis % 3] += side;
          const std::int64_t p = index.Find(c[0], c[1], c[2]);
          tandem = p >= 0 && p != v && inDIG[std::size_t(p)] &&
            std::abs(c[0] - UnpackVoxel(voxels.Keys[std::size_t(v)])[0]) <= 1 &&
            std::abs(c[1] - UnpackVoxel(voxels.Keys[std::size_t(v)])[1]) <= 1 &&
            std::abs(c[2] - UnpackVoxel(voxels.Keys[std::size_t(v)])[2]) <= 1;
        }
      }
      if (tandem && neighbours >= 2 && BlockConnected(present))
      {
        inDIG[std::size_t(v)] = 0;
        ++dig.SteinerReplacements;
      }
    }
    for (std::int64_t v : kept)
    {
      if (inDIG[std::size_t(v)])
      {
        dig.Voxels.push_back(v);
      }
    }

    // Walks.
    auto digNeighbours = [&](std::int64_t v, bool unvisitedOnly) {
      int count = 0;
      for (std::int64_t offset : hood.Linear)
      {
        const std::int64_t u = index.FindLinear(linear[std::size_t(v)] + offset);
        count += (u >= 0 && inDIG[std::size_t(u)] && !(unvisitedOnly && visited[std::size_t(u)])) ? 1 : 0;
      }
      return count;
    };
    auto walkFrom = [&](std::int64_t start, std::vector<std::int64_t>& walk) {
      std::int64_t current = start;
      visited[std::size_t(current)] = 1;
      walk.push_back(current);
      for (;;)
      {
        std::int64_t best = -1;
        int bestOrder = 4, bestFree = 27;
        for (std::size_t k = 0; k < hood.Linear.size(); ++k)
        {
          const std::int64_t u = index.FindLinear(linear[std::size_t(current)] + hood.Linear[k]);
          if (u < 0 || !inDIG[std::size_t(u)] || visited[std::size_t(u)])
          {
            continue;
          }
          const int order = hood.Order[k];
          const int free = digNeighbours(u, true);
          if (order < bestOrder || (order == bestOrder && (free < bestFree || (free == bestFree && u < best))))
          {
            best = u;
            bestOrder = order;
            bestFree = free;
          }
        }
        if (best < 0)
        {
          return;
        }
        current = best;
        visited[std::size_t(current)] = 1;
        walk.push_back(current);
      }
    };
    std::int64_t start = -1;
    int fewest = 27;
    for (std::int64_t v : dig.Voxels)
    {
      const int count = digNeighbours(v, false);
      if (count < fewest)
      {
        fewest = count;
        start = v;
      }
    }
    dig.Walks.emplace_back();
    walkFrom(start, dig.Walks.back());
    const std::vector<std::int64_t>& main = dig.Walks.front();
    const auto first = UnpackVoxel(voxels.Keys[std::size_t(main.front())]);
    const auto last = UnpackVoxel(voxels.Keys[std::size_t(main.back())]);
    dig.WalkClosed = main.size() >= 4 && std::abs(first[0] - last[0]) <= 1 &&
      std::abs(first[1] - last[1]) <= 1 && std::abs(first[2] - last[2]) <= 1;
    // B1 = B0 + B2 - chi with B0 = 1 (a DIG is connected) and B2 = 0 (a level set of a surface
    // distance encloses no cavity): the DIG holds a loop when chi <= 0.
    dig.Closed = VoxelTopology::EulerCharacteristicOfSubset(index, inDIG, dig.Voxels) <= 0;
    for (bool more = true; more;)
    {
      more = false;
      for (std::int64_t v : dig.Voxels)
      {
        if (visited[std::size_t(v)])
        {
          continue;
        }
        // A branch: start next to the visited part so that the polyline attaches.
        std::int64_t anchor = -1;
        for (std::int64_t offset : hood.Linear)
        {
          const std::int64_t u = index.FindLinear(linear[std::size_t(v)] + offset);
          if (u >= 0 && inDIG[std::size_t(u)] && visited[std::size_t(u)])
          {
            anchor = u;
            break;
          }
        }
        if (anchor < 0)
        {
          continue;
        }
        std::vector<std::int64_t> walk{ anchor };
        walkFrom(v, walk);
        dig.Walks.push_back(walk);
        more = true;
      }
    }
    dig.ZeroMinimal = IsZeroMinimal(index, voxels.Keys, voxels.Axes, inDIG, dig.Voxels);
    for (std::int64_t v : kept)
    {
      inDIG[std::size_t(v)] = 0;
    }
    result.Nodes[node].DIG = int(result.DIGs.size());
    result.DIGs.push_back(std::move(dig));
  }
  hooks.Progress(0.8);
  if (hooks.Aborted())
  {
    return false;
  }

  // The paper's handle rule: pairs of DIGs of level L joined within L .. L + 2 tau, counted at
  // the farthest level where the pair is still two DIGs.
  const int tau = std::max(1, this->Tau);
  std::vector<int> digOf(n, -1);
  for (std::size_t v = 0; v < n; ++v)
  {
    if (layer[v] % 2 == 1)
    {
      digOf[v] = result.Nodes[std::size_t(nodeOf[v])].DIG;
    }
  }
  // Voxels bucketed by distance, so that each slab costs only its own voxels.
  std::vector<std::size_t> bucketStart(std::size_t(maximum) + 2, 0);
  for (std::int32_t d : distances)
  {
    ++bucketStart[std::size_t(d) + 1];
  }
  for (std::size_t d = 1; d < bucketStart.size(); ++d)
  {
    bucketStart[d] += bucketStart[d - 1];
  }
  std::vector<std::uint32_t> byDistance(n);
  {
    std::vector<std::size_t> fill(bucketStart.begin(), bucketStart.end() - 1);
    for (std::size_t v = 0; v < n; ++v)
    {
      byDistance[fill[std::size_t(distances[v])]++] = std::uint32_t(v);
    }
  }
  DisjointSets slab(n);
  for (int i = 0; i < K; ++i)
  {
    const int low = levels[std::size_t(i)].second;
    const int high = std::min(maximum, low + 2 * tau);
    const int next = i + 1 < K ? levels[std::size_t(i + 1)].second : -1;
    const std::size_t begin = bucketStart[std::size_t(low)], end = bucketStart[std::size_t(high) + 1];
    for (std::size_t b = begin; b < end; ++b)
    {
      slab.Isolate(byDistance[b]);
    }
    for (std::size_t b = begin; b < end; ++b)
    {
      const std::uint32_t v = byDistance[b];
      for (std::int64_t offset : hood.Linear)
      {
        const std::int64_t u = index.FindLinear(linear[v] + offset);
        if (u >= 0 && u < std::int64_t(v) && distances[std::size_t(u)] >= low &&
          distances[std::size_t(u)] <= high)
        {
          slab.Unite(std::uint32_t(u), v);
        }
      }
    }
    // Per slab component: the DIGs of level L and of the next level it holds.
    std::map<std::uint32_t, std::pair<std::vector<int>, std::vector<int>>> holds;
    for (int d : { low, next })
    {
      if (d < 0 || d > high)
      {
        continue;
      }
      for (std::size_t b = bucketStart[std::size_t(d)]; b < bucketStart[std::size_t(d) + 1]; ++b)
      {
        const std::uint32_t v = byDistance[b];
        auto& entry = holds[slab.Find(v)];
        (d == low ? entry.first : entry.second).push_back(digOf[v]);
      }
    }
    for (auto& entry : holds)
    {
      auto distinct = [](std::vector<int>& list) {
        std::sort(list.begin(), list.end());
        list.erase(std::unique(list.begin(), list.end()), list.end());
        return (long long)list.size();
      };
      const long long here = distinct(entry.second.first);
      const long long after = distinct(entry.second.second);
      result.PaperHandles += std::max(0LL, (here - 1) - std::max(0LL, after - 1));
    }
  }
  hooks.Progress(1.0);
  return true;
}

} // namespace dig
