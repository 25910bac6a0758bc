// SPDX-License-Identifier: BSD-3-Clause
#include "digDIGExtract.h"

#include "digDIGCurves.h"
#include "digDisjointSets.h"
#include "digMemory.h"
#include "digNeighborCells.h"
#include "digVoxelTopology.h"

#include <vtkSMPThreadLocal.h>
#include <vtkSMPTools.h>

#include <algorithm>
#include <exception>
#include <limits>
#include <memory>
#include <numeric>
#include <sstream>
#include <thread>
#include <tuple>

namespace dig
{

namespace
{
/**
 * Work run on a std::thread of its own beside the vtkSMPTools loops of the caller's thread, or
 * not at all (`start` false). The work must not call vtkSMPTools (its STDThread backend keeps
 * one flag for "inside a parallel loop", which a second thread would confuse) nor report
 * progress (ParaView takes it on the main thread only). Finish waits for it and rethrows what
 * it threw; the destructor waits too, so that no return path leaves it running.
 */
class SideTask
{
public:
  template <typename Work>
  SideTask(bool start, Work&& work)
  {
    if (start)
    {
      this->Thread = std::thread([this, work]() {
        try
        {
          work();
        }
        catch (...)
        {
          this->Error = std::current_exception();
        }
      });
    }
  }
  SideTask(const SideTask&) = delete;
  SideTask& operator=(const SideTask&) = delete;
  ~SideTask()
  {
    if (this->Thread.joinable())
    {
      this->Thread.join();
    }
  }
  /// Waits for the work; true when it ran (false when it was not started).
  bool Finish()
  {
    if (!this->Thread.joinable())
    {
      return false;
    }
    this->Thread.join();
    if (this->Error)
    {
      std::rethrow_exception(this->Error);
    }
    return true;
  }

private:
  std::thread Thread;
  std::exception_ptr Error;
};

/// The linear offsets of the 26 neighbors in the index box.
struct Neighborhood
{
  std::vector<std::int64_t> Linear;
  explicit Neighborhood(const VoxelIndex& index)
    : Linear(index.NeighborOffsets(26))
  {
  }
};
} // namespace

int DIGExtractor::EffectiveEventPersistence() const
{
  return this->EventPersistence >= 0 ? this->EventPersistence : 2 * std::max(1, this->Tau);
}

std::vector<std::pair<int, int>> DIGExtractor::Levels(int largestDistance) const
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
      if (d >= 0 && d <= largestDistance)
      {
        levels.push_back({ ++position, d });
      }
    }
    return levels;
  }
  const int tau = std::max(1, this->Tau);
  const int last =
    this->LastLevel < 0 ? largestDistance / tau : std::min(this->LastLevel, largestDistance / tau);
  for (int k = std::max(0, this->FirstLevel); k <= last; ++k)
  {
    levels.push_back({ k, k * tau });
  }
  return levels;
}

/// What the passes share.
struct DIGExtractor::Context
{
  /// `index`: the caller's index of the voxels, or null to build one here.
  Context(const VoxelSet& voxels, const VoxelIndex* index,
    const std::vector<std::int32_t>& distances, DIGExtractResult& result,
    const ProgressHooks& hooks)
    : Voxels(voxels)
    , Distances(distances)
    , Result(result)
    , Hooks(hooks)
    , OwnIndex(index ? nullptr : MakeIndex(voxels.Keys))
    , Index(index ? *index : *this->OwnIndex)
    , Linear(&this->Index.GetLinearPositions())
    , Hood(this->Index)
  {
  }
  static std::unique_ptr<const VoxelIndex> MakeIndex(const std::vector<VoxelKey>& keys)
  {
    auto index = std::make_unique<VoxelIndex>();
    index->Build(keys);
    return index;
  }
  const VoxelSet& Voxels;
  const std::vector<std::int32_t>& Distances;
  DIGExtractResult& Result;
  const ProgressHooks& Hooks;
  const std::unique_ptr<const VoxelIndex> OwnIndex;
  const VoxelIndex& Index;
  const std::vector<std::int64_t>* Linear;
  const Neighborhood Hood;
  int LargestDistance = 0;
  std::vector<std::pair<int, int>> Levels;
  std::vector<int> LayerOfDistance; ///< per distance 0 .. LargestDistance
  std::vector<int> Layer;           ///< per voxel

  std::int64_t Neighbor(std::int64_t v, std::int64_t offset) const
  {
    return this->Index.FindLinear((*this->Linear)[std::size_t(v)] + offset);
  }
};

void DIGExtractor::AssignLayers(Context& context) const
{
  DIGExtractResult& result = context.Result;
  context.LargestDistance = *std::max_element(context.Distances.begin(), context.Distances.end());
  context.Levels = this->Levels(context.LargestDistance);
  for (const auto& level : context.Levels)
  {
    result.LevelNumbers.push_back(level.first);
    result.LevelDistances.push_back(level.second);
  }
  const int K = int(context.Levels.size());
  // Layer of every distance: 2i + 1 for L_(i+1), even layers for the bands around them.
  std::vector<int>& layerOfDistance = context.LayerOfDistance;
  layerOfDistance.assign(std::size_t(context.LargestDistance) + 1, 0);
  int i = 0;
  for (int d = 0; d <= context.LargestDistance; ++d)
  {
    while (i < K && context.Levels[std::size_t(i)].second < d)
    {
      ++i;
    }
    layerOfDistance[std::size_t(d)] =
      (i < K && context.Levels[std::size_t(i)].second == d) ? 2 * i + 1 : 2 * i;
  }
  ResizeOnHugePages(context.Layer, context.Voxels.Size());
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

namespace
{
/// The voxels of each DIG node (odd layer), grouped by node in key order: those of the d-th
/// DIG are Voxels[Start[d] .. Start[d + 1]).
struct DIGMembers
{
  std::vector<std::size_t> Start;
  std::vector<std::int64_t> Voxels;

  DIGMembers(const LevelGraph& graph, const std::vector<int>& digOfNode)
  {
    std::size_t digs = 0;
    for (int d : digOfNode)
    {
      digs += d >= 0 ? 1 : 0;
    }
    this->Start.assign(digs + 1, 0);
    for (int node : graph.NodeOfVoxel)
    {
      const int d = digOfNode[std::size_t(node)];
      this->Start[std::size_t(d) + 1] += d >= 0 ? 1 : 0;
    }
    for (std::size_t d = 1; d < this->Start.size(); ++d)
    {
      this->Start[d] += this->Start[d - 1];
    }
    ResizeOnHugePages(this->Voxels, this->Start.back());
    std::vector<std::size_t> fill(this->Start.begin(), this->Start.end() - 1);
    for (std::size_t v = 0; v < graph.NodeOfVoxel.size(); ++v)
    {
      const int d = digOfNode[std::size_t(graph.NodeOfVoxel[v])];
      if (d >= 0)
      {
        this->Voxels[fill[std::size_t(d)]++] = std::int64_t(v);
      }
    }
  }
  std::size_t Size(std::size_t d) const { return this->Start[d + 1] - this->Start[d]; }
};

/// The DIG of a level-graph node from its voxels (key order). `marks`, one per voxel, is zero
/// and left so.
void DrawDIG(const VoxelIndex& index, const DIGCurveBuilder& builder, const LevelGraphNode& piece,
  const std::int64_t* first, const std::int64_t* last, std::vector<std::uint8_t>& marks,
  DIGCurve& dig)
{
  dig.Distance = piece.Distance;
  dig.LevelSetVoxels = std::size_t(last - first);
  DIGPaths paths = builder.Build(std::vector<std::int64_t>(first, last), piece.EulerCharacteristic);
  dig.Walks = std::move(paths.Walks);
  dig.WalksClosed = std::move(paths.WalkClosed);
  dig.SteinerReplacements = paths.SteinerReplacements;
  dig.Replacements = std::move(paths.Replacements);
  dig.SimplePixels = paths.SimplePixels;
  dig.Simple = std::move(paths.Simple);
  for (const auto& walk : dig.Walks)
  {
    dig.Voxels.insert(dig.Voxels.end(), walk.begin(), walk.end());
  }
  std::sort(dig.Voxels.begin(), dig.Voxels.end());
  dig.Voxels.erase(std::unique(dig.Voxels.begin(), dig.Voxels.end()), dig.Voxels.end());
  // B1 = B0 + B2 - chi with B0 = 1 (a DIG is connected) and B2 = 0 (a curve encloses no
  // cavity): the DIG holds a loop when chi <= 0.
  for (std::int64_t v : dig.Voxels)
  {
    marks[std::size_t(v)] = 1;
  }
  dig.Closed = VoxelTopology::EulerCharacteristicOfSubset(index, marks, dig.Voxels) <= 0;
  for (std::int64_t v : dig.Voxels)
  {
    marks[std::size_t(v)] = 0;
  }
  dig.ZeroMinimal = dig.SimplePixels == 0;
}
} // namespace

bool DIGExtractor::ExtractDIGs(Context& context) const
{
  // The DIGs are independent: drawn in parallel, each into its own slot, in batches of about
  // an eighth of the DIG voxels so that an abort is seen (on this thread) between batches.
  // (Each batch ends when its slowest DIG does: with twentieths, and the first handle loop
  // drawn beside them, dig on Data/torus.stl at 1024 took 0.134-0.149 s here, 0.117-0.134 s
  // with eighths.)
  DIGExtractResult& result = context.Result;
  const LevelGraph& graph = result.Graph;
  for (std::size_t node = 0; node < graph.Nodes.size(); ++node)
  {
    if (graph.Nodes[node].Layer % 2 == 1)
    {
      result.DIGOfNode[node] = int(result.DIGs.size());
      result.DIGs.emplace_back();
      result.DIGs.back().Node = int(node);
      result.DIGs.back().Level = result.NodeLevel[node];
    }
  }
  const DIGMembers members(graph, result.DIGOfNode);
  const DIGCurveBuilder builder(
    context.Index, context.Voxels.Keys, context.Voxels.Labels, context.Voxels.Axes);
  // Per thread: the DIG voxels of the one being drawn (adjacent levels' DIGs touch).
  const std::size_t n = context.Voxels.Size();
  vtkSMPThreadLocal<std::vector<std::uint8_t>> marks;
  const std::size_t batch = std::max<std::size_t>(members.Voxels.size() / 8, 1);
  for (std::size_t first = 0; first < result.DIGs.size();)
  {
    if (context.Hooks.Aborted())
    {
      return false;
    }
    context.Hooks.Progress(
      0.3 + 0.3 * double(members.Start[first]) / double(members.Voxels.size()));
    std::size_t last = first, voxels = 0;
    while (last < result.DIGs.size() && (last == first || voxels < batch))
    {
      voxels += members.Size(last++);
    }
    vtkSMPTools::For(vtkIdType(first), vtkIdType(last), 1, [&](vtkIdType begin, vtkIdType end) {
      std::vector<std::uint8_t>& mark = marks.Local();
      mark.resize(n, 0);
      for (vtkIdType d = begin; d < end; ++d)
      {
        DIGCurve& dig = result.DIGs[std::size_t(d)];
        DrawDIG(context.Index, builder, graph.Nodes[std::size_t(dig.Node)],
          members.Voxels.data() + members.Start[std::size_t(d)],
          members.Voxels.data() + members.Start[std::size_t(d) + 1], mark, dig);
      }
    });
    first = last;
  }
  return true;
}

namespace
{
/// The voxels ordered by distance: those at distance d are Voxels[Start[d] .. Start[d + 1]), so
/// that a slab of distances costs only its own voxels.
struct DistanceBuckets
{
  std::vector<std::size_t> Start;
  std::vector<std::uint32_t> Voxels;

  DistanceBuckets(const std::vector<std::int32_t>& distances, int largestDistance)
    : Start(std::size_t(largestDistance) + 2, 0)
    , Voxels(distances.size())
  {
    for (std::int32_t d : distances)
    {
      ++this->Start[std::size_t(d) + 1];
    }
    for (std::size_t d = 1; d < this->Start.size(); ++d)
    {
      this->Start[d] += this->Start[d - 1];
    }
    std::vector<std::size_t> fill(this->Start.begin(), this->Start.end() - 1);
    for (std::size_t v = 0; v < distances.size(); ++v)
    {
      this->Voxels[fill[std::size_t(distances[v])]++] = std::uint32_t(v);
    }
  }
  std::size_t Begin(int distance) const { return this->Start[std::size_t(distance)]; }
  std::size_t End(int distance) const { return this->Start[std::size_t(distance) + 1]; }
};

/// A component of one level's slab that holds DIGs of the level which the next level does not
/// hold together: `Handles` handles, counted on `DIGs` (ascending).
struct HandleGroup
{
  long long Handles = 0;
  std::vector<int> DIGs;
};

/// The slab components' DIG holdings: per voxel of the level (side 0) and of the next level
/// (side 1), its component's root, its side and its DIG; grouped by root, ascending.
struct SlabHolding
{
  std::uint32_t Root;
  std::uint32_t Side;
  int DIG;
  bool operator<(const SlabHolding& other) const
  {
    return std::tie(this->Root, this->Side, this->DIG) <
      std::tie(other.Root, other.Side, other.DIG);
  }
  bool operator==(const SlabHolding& other) const
  {
    return this->Root == other.Root && this->Side == other.Side && this->DIG == other.DIG;
  }
};

/// What one thread needs for its slabs: a union-find (sized on first use) and the slab's voxels
/// in list order.
struct SlabScratch
{
  DisjointSets Sets{ 0 };
  std::vector<std::uint32_t> Voxels;
  std::vector<std::uint32_t> Spare;
};

/// The voxels of distances low .. high in list order (each bucket is; they are merged in pairs),
/// so that a slab's neighbor look-ups walk the index forward instead of once per distance.
void SlabInListOrder(const DistanceBuckets& buckets, int low, int high, SlabScratch& scratch)
{
  std::vector<std::uint32_t>& merged = scratch.Voxels;
  merged.assign(buckets.Voxels.begin() + std::ptrdiff_t(buckets.Begin(low)),
    buckets.Voxels.begin() + std::ptrdiff_t(buckets.End(high)));
  scratch.Spare.resize(merged.size());
  std::vector<std::size_t> runs; // run k is merged[runs[k] .. runs[k + 1])
  for (int d = low; d <= high + 1; ++d)
  {
    runs.push_back((d <= high ? buckets.Begin(d) : buckets.End(high)) - buckets.Begin(low));
  }
  while (runs.size() > 2)
  {
    std::vector<std::size_t> joined{ 0 };
    for (std::size_t k = 0; k + 1 < runs.size(); k += 2)
    {
      const std::size_t end = k + 2 < runs.size() ? runs[k + 2] : runs[k + 1];
      std::merge(merged.begin() + std::ptrdiff_t(runs[k]),
        merged.begin() + std::ptrdiff_t(runs[k + 1]), merged.begin() + std::ptrdiff_t(runs[k + 1]),
        merged.begin() + std::ptrdiff_t(end), scratch.Spare.begin() + std::ptrdiff_t(runs[k]));
      joined.push_back(end);
    }
    merged.swap(scratch.Spare);
    runs.swap(joined);
  }
}

/// The handle groups of one level from its slab components' holdings (sorted, unique).
std::vector<HandleGroup> GroupHoldings(const std::vector<SlabHolding>& holdings)
{
  std::vector<HandleGroup> groups;
  for (std::size_t first = 0, last = 0; first < holdings.size(); first = last)
  {
    // One slab component: its distinct DIGs of the level, then of the next level.
    HandleGroup group;
    long long after = 0;
    for (last = first; last < holdings.size() && holdings[last].Root == holdings[first].Root;
         ++last)
    {
      if (holdings[last].Side == 0)
      {
        group.DIGs.push_back(holdings[last].DIG);
      }
      else
      {
        ++after;
      }
    }
    const long long here = (long long)group.DIGs.size();
    group.Handles = std::max(0LL, (here - 1) - std::max(0LL, after - 1));
    if (group.Handles > 0)
    {
      groups.push_back(std::move(group));
    }
  }
  return groups;
}

/// The handle groups of the level at distance `low`, whose slab `slab` unites; `next` is the
/// next level's distance when the slab holds it, else -1.
std::vector<HandleGroup> FindHandleGroups(const DistanceBuckets& buckets,
  const std::vector<int>& digOf, int low, int next, DisjointSets& slab)
{
  std::vector<SlabHolding> holdings;
  for (int d : { low, next })
  {
    for (std::size_t b = d < 0 ? 0 : buckets.Begin(d); d >= 0 && b < buckets.End(d); ++b)
    {
      const std::uint32_t v = buckets.Voxels[b];
      holdings.push_back({ slab.Find(v), d == low ? 0u : 1u, digOf[v] });
    }
  }
  std::sort(holdings.begin(), holdings.end());
  holdings.erase(std::unique(holdings.begin(), holdings.end()), holdings.end());
  return GroupHoldings(holdings);
}

/**
 * The paper's rule read on an exact level graph instead of the voxels. A slab whose distances
 * are whole layers is the union of those layers' nodes, and its 26-components are the
 * components of the subgraph of those nodes: two 26-adjacent voxels of different nodes share a
 * lattice point, which lies in a contact of the two (an edge; exactness means every contact
 * point was recorded), and two nodes of one layer never touch. A component's lowest voxel (the
 * root the voxel union-find gives) is the first voxel of its lowest node (the nodes are numbered
 * in order of their first voxels), and every node of a level layer is one DIG, so the holdings
 * are the same as on the voxels.
 */
class SlabGraph
{
public:
  SlabGraph(const LevelGraph& graph, int layers)
    : Graph(graph)
    , Sets(graph.Nodes.size())
  {
    // Nodes by layer, and edges by their lower node's layer, each in index order.
    auto group = [layers](std::size_t count, auto layerOf, std::vector<std::size_t>& start,
                   std::vector<int>& items) {
      start.assign(std::size_t(layers) + 1, 0);
      for (std::size_t i = 0; i < count; ++i)
      {
        ++start[std::size_t(layerOf(i)) + 1];
      }
      std::partial_sum(start.begin(), start.end(), start.begin());
      items.resize(count);
      std::vector<std::size_t> fill(start.begin(), start.end() - 1);
      for (std::size_t i = 0; i < count; ++i)
      {
        items[fill[std::size_t(layerOf(i))]++] = int(i);
      }
    };
    group(
      graph.Nodes.size(), [&graph](std::size_t i) { return graph.Nodes[i].Layer; }, this->NodeStart,
      this->NodesByLayer);
    group(
      graph.Edges.size(),
      [&graph](std::size_t e) { return graph.Nodes[std::size_t(graph.Edges[e].Lower)].Layer; },
      this->EdgeStart, this->EdgesByLayer);
  }

  /// The groups of the level whose layer is `levelLayer` and whose slab is layers levelLayer ..
  /// highLayer; `nextLayer` is the next level's layer when the slab holds it, else -1.
  std::vector<HandleGroup> Groups(
    const std::vector<int>& digOfNode, int levelLayer, int highLayer, int nextLayer)
  {
    const std::size_t firstNode = this->NodeStart[std::size_t(levelLayer)];
    const std::size_t lastNode = this->NodeStart[std::size_t(highLayer) + 1];
    for (std::size_t k = firstNode; k < lastNode; ++k)
    {
      this->Sets.Isolate(std::uint32_t(this->NodesByLayer[k]));
    }
    for (std::size_t k = this->EdgeStart[std::size_t(levelLayer)];
         k < this->EdgeStart[std::size_t(highLayer)]; ++k)
    {
      const LevelGraphEdge& e = this->Graph.Edges[std::size_t(this->EdgesByLayer[k])];
      if (this->Graph.Nodes[std::size_t(e.Upper)].Layer <= highLayer)
      {
        this->Sets.Unite(std::uint32_t(e.Lower), std::uint32_t(e.Upper));
      }
    }
    std::vector<SlabHolding> holdings;
    for (int layer : { levelLayer, nextLayer })
    {
      for (std::size_t k = layer < 0 ? 0 : this->NodeStart[std::size_t(layer)];
           layer >= 0 && k < this->NodeStart[std::size_t(layer) + 1]; ++k)
      {
        const int node = this->NodesByLayer[k];
        const std::uint32_t root = this->Sets.Find(std::uint32_t(node));
        holdings.push_back({ std::uint32_t(this->Graph.Nodes[std::size_t(root)].FirstVoxel),
          layer == levelLayer ? 0u : 1u, digOfNode[std::size_t(node)] });
      }
    }
    std::sort(holdings.begin(), holdings.end());
    return GroupHoldings(holdings);
  }

private:
  const LevelGraph& Graph;
  DisjointSets Sets; ///< of nodes: a set's root is its lowest node
  std::vector<std::size_t> NodeStart, EdgeStart;
  std::vector<int> NodesByLayer, EdgesByLayer;
};
} // namespace

DIG_POPCOUNT_CLONES
void DIGExtractor::UniteSlab(const Context& context, const std::uint32_t* first,
  const std::uint32_t* last, int low, int high, DisjointSets& slab)
{
  for (const std::uint32_t* b = first; b != last; ++b)
  {
    slab.Isolate(*b);
  }
  // The 13 earlier neighbors are cells 0 .. 12 of the block: its first five rows.
  const NeighborCells neighbors(context.Index);
  const std::vector<std::int64_t>& linear = *context.Linear;
  BlockPositions block;
  for (const std::uint32_t* b = first; b != last; ++b)
  {
    const std::uint32_t v = *b;
    neighbors.Read(linear[v], block, 5);
    // The slab's voxels come in list order, so one union per group of adjacent cells.
    JoinEarlierNeighbors(
      block,
      [&](std::int64_t u) {
        return u >= 0 && context.Distances[std::size_t(u)] >= low &&
          context.Distances[std::size_t(u)] <= high;
      },
      [&](std::int64_t u) { slab.Unite(std::uint32_t(u), v); });
  }
}

void DIGExtractor::ApplyPaperHandleRule(Context& context) const
{
  // Pairs of DIGs of level L joined within L .. L + 2 tau, counted at the farthest level where
  // the pair is still two DIGs. Each level's groups go to its own slot, numbered afterwards in
  // level order. On an exact level graph, a slab of whole layers is read on the graph (a few
  // nodes per level); the others on the voxels, the slabs in parallel, one union-find per
  // thread.
  DIGExtractResult& result = context.Result;
  const std::size_t n = context.Voxels.Size();
  const int K = int(context.Levels.size());
  const int tau = std::max(1, this->Tau);
  auto highOf = [&](int i) {
    return std::min(context.LargestDistance, context.Levels[std::size_t(i)].second + 2 * tau);
  };
  auto nextOf = [&](int i) {
    const int next = i + 1 < K ? context.Levels[std::size_t(i + 1)].second : -1;
    return next <= highOf(i) ? next : -1;
  };
  std::vector<std::vector<HandleGroup>> groups(static_cast<std::size_t>(K));
  std::vector<int> onVoxels;
  const std::vector<int>& layerOf = context.LayerOfDistance;
  std::unique_ptr<SlabGraph> slabGraph;
  if (result.Graph.Exact && !this->PaperRuleOnVoxels)
  {
    slabGraph = std::make_unique<SlabGraph>(result.Graph, 2 * K + 1);
  }
  for (int i = 0; i < K; ++i)
  {
    const int high = highOf(i);
    const bool wholeLayers = high == context.LargestDistance ||
      layerOf[std::size_t(high) + 1] != layerOf[std::size_t(high)];
    if (slabGraph && wholeLayers)
    {
      const int next = nextOf(i);
      groups[std::size_t(i)] = slabGraph->Groups(
        result.DIGOfNode, 2 * i + 1, layerOf[std::size_t(high)], next < 0 ? -1 : 2 * i + 3);
    }
    else
    {
      onVoxels.push_back(i);
    }
  }
  if (!onVoxels.empty())
  {
    std::vector<int> digOf;
    ResizeOnHugePages(digOf, n);
    vtkSMPTools::For(0, vtkIdType(n), [&](vtkIdType first, vtkIdType last) {
      for (vtkIdType v = first; v < last; ++v)
      {
        digOf[std::size_t(v)] = context.Layer[std::size_t(v)] % 2 == 1
          ? result.DIGOfNode[std::size_t(result.Graph.NodeOfVoxel[std::size_t(v)])]
          : -1;
      }
    });
    const DistanceBuckets buckets(context.Distances, context.LargestDistance);
    vtkSMPThreadLocal<SlabScratch> scratches;
    vtkSMPTools::For(0, vtkIdType(onVoxels.size()), 1, [&](vtkIdType begin, vtkIdType end) {
      SlabScratch& scratch = scratches.Local();
      DisjointSets& slab = scratch.Sets;
      if (slab.Size() != n)
      {
        slab.Reset(n);
      }
      for (vtkIdType k = begin; k < end; ++k)
      {
        const int i = onVoxels[std::size_t(k)];
        const int low = context.Levels[std::size_t(i)].second;
        SlabInListOrder(buckets, low, highOf(i), scratch);
        UniteSlab(context, scratch.Voxels.data(), scratch.Voxels.data() + scratch.Voxels.size(),
          low, highOf(i), slab);
        groups[std::size_t(i)] = FindHandleGroups(buckets, digOf, low, nextOf(i), slab);
      }
    });
  }
  for (int i = 0; i < K; ++i)
  {
    for (const HandleGroup& group : groups[std::size_t(i)])
    {
      const int pair = int(result.HandlePairDistances.size());
      result.HandlePairDistances.push_back(context.Levels[std::size_t(i)].second);
      for (int d : group.DIGs)
      {
        result.DIGs[std::size_t(d)].HandlePair = pair;
      }
      result.PaperHandles += group.Handles;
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
  Context context(voxels, nullptr, distances, result, none);
  this->AssignLayers(context);
  this->BuildLevelGraph(context);
  return result.LevelDistances.empty() ? -1 : result.Genus;
}

TopologyVerdict JudgeTopology(const TopologyEvidence& evidence)
{
  TopologyVerdict verdict;
  std::ostringstream note;
  const DIGExtractResult& digs = *evidence.DIGs;
  if (!digs.Graph.Exact)
  {
    verdict.Note = "the distances are not 26-path lengths (26-adjacent voxels differ by more "
                   "than one, as with GeodesicBFS Connectivity 6 or 18): the level graph's "
                   "pieces overlap and its genus rule does not apply";
    return verdict;
  }
  if (digs.LevelDistances.empty())
  {
    note << "no DIG level lies within the geodesic distances 0 .. " << evidence.LargestDistance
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
  if (digs.Genus < 0) // not expected on closed shells with an exact graph: never shown as a genus
  {
    note << "the level graph gives components - chi / 2 = " << digs.Genus
         << ", no genus, on a voxel set whose Betti numbers give genus " << evidence.Reached.Genus;
    verdict.Note = note.str();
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
  return this->Execute(voxels, nullptr, distances, result, hooks);
}

bool DIGExtractor::Execute(const VoxelSet& voxels, const VoxelIndex& index,
  const std::vector<std::int32_t>& distances, DIGExtractResult& result,
  const ProgressHooks& hooks) const
{
  return this->Execute(voxels, &index, distances, result, hooks);
}

bool DIGExtractor::Execute(const VoxelSet& voxels, const VoxelIndex* index,
  const std::vector<std::int32_t>& distances, DIGExtractResult& result,
  const ProgressHooks& hooks) const
{
  result = DIGExtractResult();
  if (voxels.Empty() || distances.size() != voxels.Size())
  {
    return true;
  }
  Context context(voxels, index, distances, result, hooks);
  this->AssignLayers(context);
  hooks.Progress(0.05);
  this->BuildLevelGraph(context);
  this->FindEvents(context);
  hooks.Progress(0.3);
  // The first handle loop's search is serial and needs only the level graph: with two threads
  // or more it runs on a thread of its own while the DIG curves take the others.
  const bool loops = this->ComputeHandleLoops && result.Genus > 0;
  std::vector<std::int64_t> firstCycle;
  SideTask drawFirstCycle(loops && vtkSMPTools::GetEstimatedNumberOfThreads() > 1, [&]() {
    firstCycle = HandleLoopFinder::DrawFirstCycle(context.Index, voxels.Keys, result.Graph);
  });
  if (hooks.Aborted() || !this->ExtractDIGs(context))
  {
    return false;
  }
  hooks.Progress(0.6);
  this->ApplyPaperHandleRule(context);
  hooks.Progress(0.7);
  const bool drawn = drawFirstCycle.Finish();
  if (hooks.Aborted())
  {
    return false;
  }
  if (loops)
  {
    HandleLoopFinder finder;
    ProgressHooks loopHooks{ [&hooks](double p) { hooks.Progress(0.7 + 0.3 * p); }, hooks.Abort };
    // Every distance its own layer: the levels are 1, 2, ..., the largest distance.
    const bool everyDistance = context.Levels.size() == std::size_t(context.LargestDistance) &&
      (context.Levels.empty() || context.Levels.front().second == 1);
    if (!finder.Find(context.Index, voxels.Keys, result.Graph, distances, result.Genus,
          everyDistance, result.HandleLoops, loopHooks, drawn ? &firstCycle : nullptr))
    {
      return false;
    }
  }
  hooks.Progress(1.0);
  return true;
}

} // namespace dig
