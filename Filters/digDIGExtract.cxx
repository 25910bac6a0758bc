// SPDX-License-Identifier: BSD-3-Clause
#include "digDIGExtract.h"

#include "digDisjointSets.h"
#include "digVoxelTopology.h"

#include <algorithm>
#include <map>
#include <sstream>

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

int DIGExtractor::EffectiveEventPersistence() const
{
  return this->EventPersistence >= 0 ? this->EventPersistence : 2 * std::max(1, this->Tau);
}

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

/// What the passes share.
struct DIGExtractor::Context
{
  Context(const VoxelSet& voxels, const std::vector<std::int32_t>& distances,
    DIGExtractResult& result, const ProgressHooks& hooks)
    : Voxels(voxels)
    , Distances(distances)
    , Result(result)
    , Hooks(hooks)
    , Index(MakeIndex(voxels.Keys))
    , Linear(&this->Index.GetLinearPositions())
    , Hood(this->Index)
  {
  }
  static VoxelIndex MakeIndex(const std::vector<VoxelKey>& keys)
  {
    VoxelIndex index;
    index.Build(keys);
    return index;
  }
  const VoxelSet& Voxels;
  const std::vector<std::int32_t>& Distances;
  DIGExtractResult& Result;
  const ProgressHooks& Hooks;
  const VoxelIndex Index;
  const std::vector<std::int64_t>* Linear;
  const Neighbourhood Hood;
  int Maximum = 0;
  std::vector<std::pair<int, int>> Levels;
  std::vector<int> Layer;          ///< per voxel
  std::vector<std::uint8_t> InDIG; ///< per voxel, for the DIG being built
  std::vector<std::uint8_t> Visited;

  std::int64_t Neighbour(std::int64_t v, std::int64_t offset) const
  {
    return this->Index.FindLinear((*this->Linear)[std::size_t(v)] + offset);
  }
};

void DIGExtractor::AssignLayers(Context& context) const
{
  DIGExtractResult& result = context.Result;
  context.Maximum = *std::max_element(context.Distances.begin(), context.Distances.end());
  context.Levels = this->Levels(context.Maximum);
  for (const auto& level : context.Levels)
  {
    result.LevelNumbers.push_back(level.first);
    result.Distances.push_back(level.second);
  }
  const int K = int(context.Levels.size());
  // Layer of every distance: 2i + 1 for L_(i+1), even layers for the bands around them.
  std::vector<int> layerOfDistance(std::size_t(context.Maximum) + 1, 0);
  int i = 0;
  for (int d = 0; d <= context.Maximum; ++d)
  {
    while (i < K && context.Levels[std::size_t(i)].second < d)
    {
      ++i;
    }
    layerOfDistance[std::size_t(d)] =
      (i < K && context.Levels[std::size_t(i)].second == d) ? 2 * i + 1 : 2 * i;
  }
  context.Layer.resize(context.Voxels.Size());
  for (std::size_t v = 0; v < context.Voxels.Size(); ++v)
  {
    context.Layer[v] = layerOfDistance[std::size_t(context.Distances[v])];
  }
}

void DIGExtractor::BuildLevelGraph(Context& context) const
{
  DIGExtractResult& result = context.Result;
  LevelGraphBuilder::Build(
    context.Index, context.Voxels.Keys, context.Layer, context.Distances, result.Graph);
  result.CycleRank = result.Graph.CycleRank;
  result.Genus = result.Graph.Exact ? result.Graph.Genus() : -1;
  result.DIGOfNode.assign(result.Graph.Nodes.size(), -1);
  result.NodeLevel.resize(result.Graph.Nodes.size());
  for (std::size_t i = 0; i < result.Graph.Nodes.size(); ++i)
  {
    const int l = result.Graph.Nodes[i].Layer;
    result.NodeLevel[i] = l % 2 == 1 ? context.Levels[std::size_t(l / 2)].first
                                     : (l == 0 ? 0 : context.Levels[std::size_t(l / 2 - 1)].first);
  }
}

void DIGExtractor::FindEvents(Context& context) const
{
  DIGExtractResult& result = context.Result;
  result.EventPersistence = this->EffectiveEventPersistence();
  result.Events = LevelGraphBuilder::SimplifyEvents(result.Graph, result.EventPersistence);
  result.SplitEvents = result.Events.SplitEvents;
  result.MergeEvents = result.Events.MergeEvents;
  for (std::size_t i = 0; i < result.Graph.Nodes.size(); ++i)
  {
    const int splits = std::max(0, result.Events.UpBranches[i] - 1);
    const int merges = std::max(0, result.Events.DownBranches[i] - 1);
    if (splits + merges > 0)
    {
      result.Articulation.push_back({ int(i), result.Graph.Nodes[i].Distance, splits, merges });
      result.ArticulationDistances.push_back(result.Graph.Nodes[i].Distance);
    }
  }
  auto& distances = result.ArticulationDistances;
  std::sort(distances.begin(), distances.end());
  distances.erase(std::unique(distances.begin(), distances.end()), distances.end());
}

DIG_POPCOUNT_CLONES
void DIGExtractor::ThinDIG(
  Context& context, DIGCurve& dig, const std::vector<std::int64_t>& members) const
{
  const Neighbourhood& hood = context.Hood;
  for (bool changed = true; changed;)
  {
    changed = false;
    for (std::int64_t v : members)
    {
      if (!context.InDIG[std::size_t(v)])
      {
        continue;
      }
      bool present[27] = { false };
      bool needed = false;
      int neighbours = 0;
      for (std::size_t k = 0; k < hood.Linear.size(); ++k)
      {
        const std::int64_t u = context.Neighbour(v, hood.Linear[k]);
        if (u < 0)
        {
          continue;
        }
        needed = needed || context.Distances[std::size_t(u)] == dig.Distance + 1;
        if (context.InDIG[std::size_t(u)])
        {
          present[BlockIndex(hood.Offsets[k])] = true;
          ++neighbours;
        }
      }
      if (!needed && neighbours >= 2 && BlockConnected(present))
      {
        context.InDIG[std::size_t(v)] = 0;
        changed = true;
      }
    }
  }
}

DIG_POPCOUNT_CLONES
void DIGExtractor::ReplaceByTandems(
  Context& context, DIGCurve& dig, const std::vector<std::int64_t>& members) const
{
  const VoxelSet& voxels = context.Voxels;
  const Neighbourhood& hood = context.Hood;
  for (std::int64_t v : members)
  {
    if (!context.InDIG[std::size_t(v)] || voxels.Labels[std::size_t(v)] != NaiveLabel ||
      !IsSimpleInProjection(context.Index, voxels.Keys, voxels.Axes, context.InDIG, v))
    {
      continue;
    }
    bool present[27] = { false };
    int neighbours = 0;
    bool tandem = false;
    const auto cv = UnpackVoxel(voxels.Keys[std::size_t(v)]);
    for (std::size_t k = 0; k < hood.Linear.size(); ++k)
    {
      const std::int64_t u = context.Neighbour(v, hood.Linear[k]);
      if (u < 0 || !context.InDIG[std::size_t(u)])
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
        const std::int64_t p = context.Index.Find(c[0], c[1], c[2]);
        tandem = p >= 0 && p != v && context.InDIG[std::size_t(p)] && std::abs(c[0] - cv[0]) <= 1 &&
          std::abs(c[1] - cv[1]) <= 1 && std::abs(c[2] - cv[2]) <= 1;
      }
    }
    if (tandem && neighbours >= 2 && BlockConnected(present))
    {
      context.InDIG[std::size_t(v)] = 0;
      ++dig.SteinerReplacements;
    }
  }
}

DIG_POPCOUNT_CLONES
void DIGExtractor::WalkDIG(Context& context, DIGCurve& dig) const
{
  const Neighbourhood& hood = context.Hood;
  std::vector<std::uint8_t>& inDIG = context.InDIG;
  std::vector<std::uint8_t>& visited = context.Visited;
  auto digNeighbours = [&](std::int64_t v, bool unvisitedOnly)
  {
    int count = 0;
    for (std::int64_t offset : hood.Linear)
    {
      const std::int64_t u = context.Neighbour(v, offset);
      count +=
        (u >= 0 && inDIG[std::size_t(u)] && !(unvisitedOnly && visited[std::size_t(u)])) ? 1 : 0;
    }
    return count;
  };
  auto walkFrom = [&](std::int64_t start, std::vector<std::int64_t>& walk)
  {
    std::int64_t current = start;
    visited[std::size_t(current)] = 1;
    walk.push_back(current);
    for (;;)
    {
      std::int64_t best = -1;
      int bestOrder = 4, bestFree = 27;
      for (std::size_t k = 0; k < hood.Linear.size(); ++k)
      {
        const std::int64_t u = context.Neighbour(current, hood.Linear[k]);
        if (u < 0 || !inDIG[std::size_t(u)] || visited[std::size_t(u)])
        {
          continue;
        }
        const int order = hood.Order[k];
        const int free = digNeighbours(u, true);
        if (order < bestOrder ||
          (order == bestOrder && (free < bestFree || (free == bestFree && u < best))))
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
  const std::vector<VoxelKey>& keys = context.Voxels.Keys;
  const std::vector<std::int64_t>& main = dig.Walks.front();
  const auto first = UnpackVoxel(keys[std::size_t(main.front())]);
  const auto last = UnpackVoxel(keys[std::size_t(main.back())]);
  dig.WalkClosed = main.size() >= 4 && std::abs(first[0] - last[0]) <= 1 &&
    std::abs(first[1] - last[1]) <= 1 && std::abs(first[2] - last[2]) <= 1;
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
        const std::int64_t u = context.Neighbour(v, offset);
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
}

bool DIGExtractor::ExtractDIGs(Context& context) const
{
  DIGExtractResult& result = context.Result;
  const std::size_t n = context.Voxels.Size();
  std::vector<std::vector<std::int64_t>> members(result.Graph.Nodes.size());
  for (std::size_t v = 0; v < n; ++v)
  {
    if (context.Layer[v] % 2 == 1)
    {
      members[std::size_t(result.Graph.NodeOfVoxel[v])].push_back(std::int64_t(v));
    }
  }
  context.InDIG.assign(n, 0);
  context.Visited.assign(n, 0);
  for (std::size_t node = 0; node < result.Graph.Nodes.size(); ++node)
  {
    if (result.Graph.Nodes[node].Layer % 2 == 0)
    {
      continue;
    }
    if (context.Hooks.Aborted())
    {
      return false;
    }
    DIGCurve dig;
    dig.Level = result.NodeLevel[node];
    dig.Distance = result.Graph.Nodes[node].Distance;
    dig.Node = int(node);
    dig.LevelSetVoxels = members[node].size();
    for (std::int64_t v : members[node])
    {
      context.InDIG[std::size_t(v)] = 1;
    }
    this->ThinDIG(context, dig, members[node]);
    this->ReplaceByTandems(context, dig, members[node]);
    for (std::int64_t v : members[node])
    {
      if (context.InDIG[std::size_t(v)])
      {
        dig.Voxels.push_back(v);
      }
    }
    this->WalkDIG(context, dig);
    // B1 = B0 + B2 - chi with B0 = 1 (a DIG is connected) and B2 = 0 (a level set of a surface
    // distance encloses no cavity): the DIG holds a loop when chi <= 0.
    dig.Closed =
      VoxelTopology::EulerCharacteristicOfSubset(context.Index, context.InDIG, dig.Voxels) <= 0;
    dig.ZeroMinimal = IsZeroMinimal(
      context.Index, context.Voxels.Keys, context.Voxels.Axes, context.InDIG, dig.Voxels);
    for (std::int64_t v : members[node])
    {
      context.InDIG[std::size_t(v)] = 0;
    }
    result.DIGOfNode[node] = int(result.DIGs.size());
    result.DIGs.push_back(std::move(dig));
  }
  return true;
}

DIG_POPCOUNT_CLONES
void DIGExtractor::ApplyPaperHandleRule(Context& context) const
{
  // Pairs of DIGs of level L joined within L .. L + 2 tau, counted at the farthest level where
  // the pair is still two DIGs.
  DIGExtractResult& result = context.Result;
  const std::size_t n = context.Voxels.Size();
  const int K = int(context.Levels.size());
  const int maximum = context.Maximum;
  const int tau = std::max(1, this->Tau);
  const Neighbourhood& hood = context.Hood;
  std::vector<int> digOf(n, -1);
  for (std::size_t v = 0; v < n; ++v)
  {
    if (context.Layer[v] % 2 == 1)
    {
      digOf[v] = result.DIGOfNode[std::size_t(result.Graph.NodeOfVoxel[v])];
    }
  }
  // Voxels bucketed by distance, so that each slab costs only its own voxels.
  std::vector<std::size_t> bucketStart(std::size_t(maximum) + 2, 0);
  for (std::int32_t d : context.Distances)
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
      byDistance[fill[std::size_t(context.Distances[v])]++] = std::uint32_t(v);
    }
  }
  DisjointSets slab(n);
  for (int i = 0; i < K; ++i)
  {
    const int low = context.Levels[std::size_t(i)].second;
    const int high = std::min(maximum, low + 2 * tau);
    const int next = i + 1 < K ? context.Levels[std::size_t(i + 1)].second : -1;
    const std::size_t begin = bucketStart[std::size_t(low)],
                      end = bucketStart[std::size_t(high) + 1];
    for (std::size_t b = begin; b < end; ++b)
    {
      slab.Isolate(byDistance[b]);
    }
    for (std::size_t b = begin; b < end; ++b)
    {
      const std::uint32_t v = byDistance[b];
      for (std::int64_t offset : hood.Linear)
      {
        const std::int64_t u = context.Neighbour(v, offset);
        if (u >= 0 && u < std::int64_t(v) && context.Distances[std::size_t(u)] >= low &&
          context.Distances[std::size_t(u)] <= high)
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
      auto distinct = [](std::vector<int>& list)
      {
        std::sort(list.begin(), list.end());
        list.erase(std::unique(list.begin(), list.end()), list.end());
        return (long long)list.size();
      };
      const long long here = distinct(entry.second.first);
      const long long after = distinct(entry.second.second);
      const long long handles = std::max(0LL, (here - 1) - std::max(0LL, after - 1));
      if (handles > 0)
      {
        const int pair = int(result.HandlePairDistances.size());
        result.HandlePairDistances.push_back(low);
        for (int d : entry.second.first)
        {
          result.DIGs[std::size_t(d)].HandlePair = pair;
        }
        result.PaperHandles += handles;
      }
    }
  }
}

long long DIGExtractor::ReadGenus(
  const VoxelSet& voxels, const std::vector<std::int32_t>& distances) const
{
  if (voxels.Empty() || distances.size() != voxels.Size())
  {
    return -1;
  }
  DIGExtractResult result;
  const ProgressHooks none;
  Context context(voxels, distances, result, none);
  this->AssignLayers(context);
  this->BuildLevelGraph(context);
  return result.Distances.empty() ? -1 : result.Genus;
}

TopologyVerdict JudgeTopology(const TopologyEvidence& evidence)
{
  TopologyVerdict verdict;
  std::ostringstream note;
  const DIGExtractResult& digs = *evidence.DIGs;
  if (digs.Genus < 0)
  {
    verdict.Note = "the distances are not 26-path lengths (26-adjacent voxels differ by more "
                   "than one, as with GeodesicBFS Connectivity 6 or 18): the level graph's "
                   "pieces overlap and its genus rule does not apply";
    return verdict;
  }
  if (digs.Distances.empty())
  {
    note << "no DIG level lies within the geodesic distances 0 .. " << evidence.MaximumDistance
         << " (Tau " << evidence.Tau << "): there are no DIGs to read a genus from";
    verdict.Note = note.str();
    return verdict;
  }
  if (evidence.HasMesh && !evidence.Mesh.HasGenus())
  {
    verdict.Note = "the mesh has no genus: " + evidence.Mesh.Note;
    return verdict;
  }
  if (evidence.AnalysedComponents < evidence.WholeSet.B0)
  {
    note << "only " << evidence.AnalysedComponents << " of " << evidence.WholeSet.B0
         << " voxel components were reached in full (" << evidence.Reached.NumberOfVoxels << " of "
         << evidence.WholeSet.NumberOfVoxels << " voxels): the DIGs read genus " << digs.Genus
         << " on the reached part, whose voxel genus is " << evidence.Reached.Genus
         << "; give every component a seed (GeodesicBFS SeedEveryComponent) and no "
            "MaximumDistance to analyse the whole set";
    verdict.Note = note.str();
    return verdict;
  }
  if (evidence.Reached.Genus < 0)
  {
    verdict.Note = "the voxel set is not a union of closed shells (" + evidence.Reached.GenusNote +
      "): the DIGs bound no closed surface, so they read no genus";
    return verdict;
  }
  verdict.Genus = digs.Genus;
  if (digs.Genus != evidence.Reached.Genus)
  {
    note << "the DIGs read genus " << digs.Genus << " but the voxel set's Betti numbers give "
         << evidence.Reached.Genus << " (B1 " << evidence.Reached.B1 << ")";
    verdict.Agrees = 0;
    verdict.Note = note.str();
    return verdict;
  }
  const TopologyComparison comparison = evidence.HasMesh
    ? MeshTopology::Compare(evidence.Mesh, evidence.Reached)
    : TopologyComparison();
  if (evidence.HasMesh && (evidence.TopologyPreserved == 0 || comparison.Preserved == 0))
  {
    note << "the voxel set does not have the mesh's topology ("
         << (evidence.TopologyPreservedNote.empty() ? comparison.Note
                                                    : evidence.TopologyPreservedNote)
         << "): genus " << digs.Genus << " is the voxel set's, the mesh has genus "
         << evidence.Mesh.Genus;
    verdict.Agrees = 0;
    verdict.Note = note.str();
    return verdict;
  }
  note << "genus " << digs.Genus << " (level-graph cycle rank " << digs.CycleRank
       << ", nodes' own genus " << digs.Genus - digs.CycleRank << ") equals the voxel set's B1 / 2"
       << (evidence.HasMesh ? " and the mesh's genus" : "");
  verdict.Agrees = 1;
  verdict.Note = note.str();
  return verdict;
}

bool DIGExtractor::Execute(const VoxelSet& voxels, const std::vector<std::int32_t>& distances,
  DIGExtractResult& result, const ProgressHooks& hooks) const
{
  result = DIGExtractResult();
  if (voxels.Empty() || distances.size() != voxels.Size())
  {
    return true;
  }
  Context context(voxels, distances, result, hooks);
  this->AssignLayers(context);
  hooks.Progress(0.05);
  this->BuildLevelGraph(context);
  this->FindEvents(context);
  hooks.Progress(0.3);
  if (hooks.Aborted() || !this->ExtractDIGs(context))
  {
    return false;
  }
  hooks.Progress(0.6);
  this->ApplyPaperHandleRule(context);
  hooks.Progress(0.7);
  if (hooks.Aborted())
  {
    return false;
  }
  if (this->ComputeHandleLoops && result.Genus > 0)
  {
    HandleLoopFinder finder;
    ProgressHooks loopHooks{ [&hooks](double p) { hooks.Progress(0.7 + 0.3 * p); }, hooks.Abort };
    // Every distance its own layer: the levels are 1, 2, ..., the largest distance.
    const bool everyDistance = context.Levels.size() == std::size_t(context.Maximum) &&
      (context.Levels.empty() || context.Levels.front().second == 1);
    if (!finder.Find(context.Index, voxels.Keys, result.Graph, distances, result.Genus,
          everyDistance, result.HandleLoops, loopHooks))
    {
      return false;
    }
  }
  hooks.Progress(1.0);
  return true;
}

} // namespace dig
