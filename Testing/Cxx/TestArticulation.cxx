// SPDX-License-Identifier: BSD-3-Clause
// Split and merge events simplified by persistence (LevelGraphBuilder::SimplifyEvents): exact
// counts on hand-made level graphs, then on a sphere, a torus, the mug and a two-armed body from
// several seeds, against a voxel-level oracle: the persistence of the superlevel sets of the
// distance on the voxels' 26-graph, which knows nothing of level graphs.
#include "digDisjointSets.h"
#include "digHandleShapes.h"
#include "digLevelGraph.h"
#include "digNames.h"
#include "digTestChain.h"
#include "digTestMeshes.h"
#include "digVoxelDataIO.h"
#include "digVoxelSet.h"
#include "vtkDIGExtract.h"

#include <vtkDataArray.h>
#include <vtkPointData.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <numeric>

namespace
{
/// A level graph from (layer, smallest distance, largest distance) per node and edges.
dig::LevelGraph MakeGraph(
  const std::vector<std::array<int, 3>>& nodes, const std::vector<std::pair<int, int>>& edges)
{
  dig::LevelGraph graph;
  for (const auto& n : nodes)
  {
    dig::LevelGraphNode node;
    node.Layer = n[0];
    node.Distance = n[1];
    node.LargestDistance = n[2];
    graph.Nodes.push_back(node);
  }
  for (const auto& e : edges)
  {
    dig::LevelGraphEdge edge;
    edge.Lower = e.first;
    edge.Upper = e.second;
    graph.Edges.push_back(edge);
  }
  return graph;
}

/// Number of superlevel-set components of d (26-adjacency on the voxels) whose persistence
/// (birth at their largest distance, death where they join an older one, elder rule) is at
/// least `persistence`, the oldest of each voxel component counted as immortal.
long long PersistentMaxima(
  const dig::VoxelSet& set, const std::vector<std::int32_t>& distances, int persistence)
{
  const std::size_t n = set.Size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(),
    [&](std::size_t a, std::size_t b) { return distances[a] > distances[b]; });
  dig::VoxelIndex index;
  index.Build(set.Keys);
  const auto offsets = index.NeighborOffsets(26);
  const auto& linear = index.GetLinearPositions();
  dig::DisjointSets sets(n);
  std::vector<int> birth(n, 0); // per root: the largest distance of its component
  std::vector<std::uint8_t> added(n, 0);
  long long persistent = 0;
  for (std::size_t v : order)
  {
    added[v] = 1;
    birth[v] = distances[v];
    for (std::int64_t offset : offsets)
    {
      const std::int64_t u = index.FindLinear(linear[v] + offset);
      if (u < 0 || !added[std::size_t(u)])
      {
        continue;
      }
      std::uint32_t a = sets.Find(std::uint32_t(u)), b = sets.Find(std::uint32_t(v));
      if (a == b)
      {
        continue;
      }
      // The younger (lower birth; ties: the later root) dies here, at v's distance.
      const bool aOlder = birth[a] > birth[b] || (birth[a] == birth[b] && a < b);
      const std::uint32_t younger = aOlder ? b : a, older = aOlder ? a : b;
      persistent += birth[younger] - distances[v] >= persistence ? 1 : 0;
      const int kept = birth[older];
      sets.Unite(a, b);
      birth[sets.Find(a)] = kept;
    }
  }
  long long components = 0;
  for (std::size_t v = 0; v < n; ++v)
  {
    components += sets.IsRoot(std::uint32_t(v)) ? 1 : 0;
  }
  return persistent + components;
}
} // namespace

TEST(ArticulationEvents, ShortLeafBranchIsRemovedLongOneStays)
{
  // 0 - 1 - 2 splits into 3 (up to distance 10) and 4 (distance 3 only).
  const auto graph = MakeGraph({ { 0, 0, 0 }, { 1, 1, 1 }, { 2, 2, 2 }, { 3, 3, 10 }, { 3, 3, 3 } },
    { { 0, 1 }, { 1, 2 }, { 2, 3 }, { 2, 4 } });
  auto events = dig::LevelGraphBuilder::SimplifyEvents(graph, 0);
  EXPECT_EQ(events.SplitEvents, 1);
  EXPECT_EQ(events.MergeEvents, 0);
  events = dig::LevelGraphBuilder::SimplifyEvents(graph, 1); // the short branch lives 3 - 2 = 1
  EXPECT_EQ(events.SplitEvents, 1);
  events = dig::LevelGraphBuilder::SimplifyEvents(graph, 2);
  EXPECT_EQ(events.SplitEvents, 0);
  EXPECT_EQ(events.Pruned, (std::vector<std::uint8_t>{ 0, 0, 0, 0, 1 }));
  // The elder branch is never removed, however short the persistence makes every branch.
  events = dig::LevelGraphBuilder::SimplifyEvents(graph, 100);
  EXPECT_EQ(events.SplitEvents, 0);
  EXPECT_EQ(events.Pruned, (std::vector<std::uint8_t>{ 0, 0, 0, 0, 1 }));
}

TEST(ArticulationEvents, RemovalCascadesDownATree)
{
  // Split at node 1 (distance 2) into A (node 2, to 20) and B (node 3, distance 3), which
  // splits into B1 (node 4, to 4) and B2 (node 5, to 5).
  const auto graph =
    MakeGraph({ { 0, 0, 0 }, { 1, 2, 2 }, { 2, 3, 20 }, { 2, 3, 3 }, { 3, 4, 4 }, { 3, 4, 5 } },
      { { 0, 1 }, { 1, 2 }, { 1, 3 }, { 3, 4 }, { 3, 5 } });
  EXPECT_EQ(dig::LevelGraphBuilder::SimplifyEvents(graph, 0).SplitEvents, 2);
  // B1 lives 4 - 3 = 1: gone at 2; then B (with B2) lives 5 - 2 = 3: stays at 2 and 3.
  EXPECT_EQ(dig::LevelGraphBuilder::SimplifyEvents(graph, 2).SplitEvents, 1);
  EXPECT_EQ(dig::LevelGraphBuilder::SimplifyEvents(graph, 3).SplitEvents, 1);
  const auto events = dig::LevelGraphBuilder::SimplifyEvents(graph, 4);
  EXPECT_EQ(events.SplitEvents, 0);
  EXPECT_EQ(events.Pruned, (std::vector<std::uint8_t>{ 0, 0, 0, 1, 1, 1 }));
}

TEST(ArticulationEvents, CyclesAreNeverRemoved)
{
  // A split at 1 whose branches meet again at 4 (a handle), and a double edge 5 = 6 (a handle
  // whose ends fall in the same pair of layers), then a leaf.
  const auto graph = MakeGraph({ { 0, 0, 0 }, { 1, 1, 1 }, { 2, 2, 2 }, { 2, 2, 2 }, { 3, 3, 3 },
                                 { 4, 4, 4 }, { 5, 5, 5 }, { 6, 6, 6 } },
    { { 0, 1 }, { 1, 2 }, { 1, 3 }, { 2, 4 }, { 3, 4 }, { 4, 5 }, { 5, 6 }, { 5, 6 }, { 6, 7 } });
  const auto events = dig::LevelGraphBuilder::SimplifyEvents(graph, 1000);
  EXPECT_EQ(events.SplitEvents, 2);
  EXPECT_EQ(events.MergeEvents, 2);
  EXPECT_EQ(std::count(events.Pruned.begin(), events.Pruned.end(), 1), 0);
}

TEST(ArticulationEvents, SphereTorusMugAndTwoArmedBodyFromSeveralSeeds)
{
  struct Case
  {
    digtest::HandleShape Shape;
    long long ExpectedSplitsOnBody; ///< -1: no count by construction, only the oracle
  };
  digtest::HandleShape sphere, mug;
  sphere.Name = "sphere";
  sphere.Mesh = digtest::MakeSphere();
  mug.Name = "mug.vtp";
  mug.Mesh = digtest::MakeMug();
  mug.Genus = 1;
  const std::vector<digtest::HandleShape> shapes = { sphere, digtest::MakeImplicitTorus(), mug,
    digtest::MakeTwoArmedBody() };
  std::printf("%-10s %-16s %3s | %6s %6s | %s\n", "shape", "seed", "tau", "splits", "merges",
    "persistent maxima (voxel oracle), articulation distances");
  for (const auto& shape : shapes)
  {
    const auto voxels = digtest::Repaired(shape.Mesh, 96);
    for (const auto& seed : digtest::SeedVoxels(voxels, shape.SeedPoints, 9, 17))
    {
      for (int tau : { 1, 2, 5 })
      {
        const digtest::ChainRun run = digtest::Extract(
          voxels, seed, tau, {}, [](vtkDIGExtract* extract) { extract->ComputeHandleLoopsOff(); });
        const std::string where =
          shape.Name + " seed " + digtest::Format(seed) + " tau " + std::to_string(tau);
        const long long splits = run.Value("SplitEvents"), merges = run.Value("MergeEvents");
        ASSERT_EQ(run.Value("EventPersistence"), 2 * tau) << where;
        // A distance from one seed has its only minimum there: every merge closes a cycle.
        EXPECT_EQ(merges, shape.Genus) << where;
        EXPECT_EQ(merges, run.Value("LevelGraphCycleRank")) << where;
        // The articulation points: one per event node, with the counts of the table.
        vtkPolyData* points = run.Articulation;
        double sumSplits = 0, sumMerges = 0;
        for (vtkIdType p = 0; p < points->GetNumberOfPoints(); ++p)
        {
          sumSplits += points->GetPointData()->GetArray("Splits")->GetTuple1(p);
          sumMerges += points->GetPointData()->GetArray("Merges")->GetTuple1(p);
        }
        EXPECT_EQ(sumSplits, double(splits)) << where;
        EXPECT_EQ(sumMerges, double(merges)) << where;
        long long maxima = -1;
        if (tau == 1)
        {
          // Every distance its own layer: the level graph's leaf branches are the superlevel
          // components, so splits = merges + persistent maxima - 1 exactly.
          const digtest::ImageVoxelSet set = digtest::ReadVoxels(run.Distances);
          std::vector<std::int32_t> distances;
          ASSERT_TRUE(dig::GatherVoxelValues(
            run.Distances, dig::names::GeodesicDistance, set.Set.Keys, distances));
          maxima = PersistentMaxima(set.Set, distances, 2 * tau);
          EXPECT_EQ(splits, merges + maxima - 1) << where;
        }
        if (shape.Name == "sphere" && tau >= 2)
        {
          // One maximum, opposite the seed; at Tau 1 (persistence 2) a voxel-scale second
          // maximum can survive, and the oracle above counts it too.
          EXPECT_EQ(splits, 0) << where;
        }
        if (shape.Name == "two-armed")
        {
          // From the top or the bottom of the body the two arms are two long branches off the
          // body's own (2 splits at every Tau); from an arm's tip everything is one branch
          // down to the other arm's tip (none); from elsewhere on the body at least the arms
          // (the body's far side may be shorter than the persistence).
          const double xi = dig::GetFieldValue(run.Distances, dig::names::ScaleFactor, 0);
          const bool onArm = std::abs(seed[0] / xi) > 1.0;
          const bool atPole = std::abs(seed[2] / xi) > 0.8 && std::abs(seed[0] / xi) < 0.1;
          if (onArm || atPole)
          {
            EXPECT_EQ(splits, onArm ? 0 : 2) << where;
          }
          else
          {
            EXPECT_GE(splits, 1) << where;
          }
        }
        std::printf("%-10s %-16s %3d | %6lld %6lld | %lld, %s\n", shape.Name.c_str(),
          digtest::Format(seed).c_str(), tau, splits, merges, maxima,
          run.Text("ArticulationDistances").c_str());
      }
    }
  }
}
