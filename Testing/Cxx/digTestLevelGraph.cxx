// SPDX-License-Identifier: BSD-3-Clause
#include "digTestLevelGraph.h"

#include "digDisjointSets.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <functional>
#include <queue>

namespace digtest
{
namespace
{
/// The 3x3x3 block around a voxel: cell b = (dx + 1) + 3 (dy + 1) + 9 (dz + 1), centre 13.
constexpr int BlockCentre = 13;

int BlockCell(int dx, int dy, int dz)
{
  return (dx + 1) + 3 * (dy + 1) + 9 * (dz + 1);
}

/// Is block cell b before the centre in key order (z, then y, then x)?
bool IsEarlier(int b)
{
  return b < BlockCentre;
}

/// One of the 27 elements of a voxel's closed cube (its corners, edges, faces and itself), in
/// doubled coordinates 2 c + Delta with Delta in {-1, 0, 1}^3; the element's dimension is the
/// number of zero components.
struct CubeElement
{
  std::array<int, 3> Delta{};
  int Sign = 1;               ///< (-1)^dimension
  std::uint32_t Incident = 0; ///< block cells whose cubes hold the element (centre included)
  std::uint32_t EarlierIncident = 0;
  int Dimension = 0;
  /// Lattice points (as corner offsets in {0, 1}^3 from the voxel's lower corner) of a vertex,
  /// of an edge's two ends, of a face's lowest corner.
  std::array<std::array<int, 3>, 2> Corners{};
};

std::vector<CubeElement> MakeCubeElements()
{
  std::vector<CubeElement> elements;
  for (int dz = -1; dz <= 1; ++dz)
  {
    for (int dy = -1; dy <= 1; ++dy)
    {
      for (int dx = -1; dx <= 1; ++dx)
      {
        CubeElement e;
        e.Delta = { dx, dy, dz };
        e.Dimension = (dx == 0) + (dy == 0) + (dz == 0);
        e.Sign = e.Dimension % 2 == 0 ? 1 : -1;
        // Cubes holding it: along an axis where Delta is +-1, the voxel and its neighbor on
        // that side; where Delta is 0, the voxel's own coordinate.
        for (int oz = std::min(0, dz); oz <= std::max(0, dz); ++oz)
        {
          for (int oy = std::min(0, dy); oy <= std::max(0, dy); ++oy)
          {
            for (int ox = std::min(0, dx); ox <= std::max(0, dx); ++ox)
            {
              const int b = BlockCell(ox, oy, oz);
              e.Incident |= 1u << b;
              e.EarlierIncident |= IsEarlier(b) ? (1u << b) : 0u;
            }
          }
        }
        // Lattice points: a corner offset is 0 (lower side) or 1 (upper side) per axis.
        for (int end = 0; end < 2; ++end)
        {
          for (int a = 0; a < 3; ++a)
          {
            const int d = e.Delta[a];
            e.Corners[end][a] = d > 0 ? 1 : d < 0 ? 0 : end;
          }
        }
        elements.push_back(e);
      }
    }
  }
  // Corners first: the contact pass records a corner before the edges and faces that use it.
  std::stable_sort(elements.begin(), elements.end(),
    [](const CubeElement& a, const CubeElement& b) { return a.Dimension < b.Dimension; });
  return elements;
}

const std::vector<CubeElement>& CubeElements()
{
  static const std::vector<CubeElement> elements = MakeCubeElements();
  return elements;
}

/// A lattice point where two nodes touch: the nodes and a touching voxel pair.
struct ContactVertex
{
  int Lower, Upper;
  std::int64_t LowerVoxel, UpperVoxel;
};

/// Per lattice point of the two point planes a voxel plane touches (its cubes' lower and upper
/// faces), the id of its contact vertex: voxels are visited in key order, so an element's
/// corners are always in the last two planes, and each is recorded (by the first voxel that
/// holds it) before any later element uses it.
class PlaneWindow
{
public:
  explicit PlaneWindow(std::int64_t planeSize)
    : PlaneSize(planeSize)
    , Ids(std::size_t(2 * planeSize), -1)
  {
  }
  std::int32_t& At(std::int64_t point)
  {
    const std::int64_t plane = point / this->PlaneSize;
    const int slot = int(plane & 1);
    if (this->Plane[slot] != plane)
    {
      for (std::int64_t written : this->Written[slot])
      {
        this->Ids[std::size_t(written)] = -1;
      }
      this->Written[slot].clear();
      this->Plane[slot] = plane;
    }
    const std::int64_t at = slot * this->PlaneSize + point % this->PlaneSize;
    if (this->Ids[std::size_t(at)] < 0)
    {
      this->Written[slot].push_back(at);
    }
    return this->Ids[std::size_t(at)];
  }

private:
  std::int64_t PlaneSize;
  std::vector<std::int32_t> Ids;
  std::int64_t Plane[2] = { -1, -1 };
  std::vector<std::int64_t> Written[2];
};
} // namespace

void ReferenceLevelGraph(const dig::VoxelIndex& index, const std::vector<dig::VoxelKey>& keys,
  const std::vector<int>& layer, const std::vector<std::int32_t>& distances, dig::LevelGraph& graph)
{
  using namespace dig;
  graph = LevelGraph();
  const std::size_t n = keys.size();
  const std::vector<std::int64_t>& linear = index.GetLinearPositions();
  std::array<std::int64_t, 27> blockOffset{};
  for (int dz = -1; dz <= 1; ++dz)
  {
    for (int dy = -1; dy <= 1; ++dy)
    {
      for (int dx = -1; dx <= 1; ++dx)
      {
        blockOffset[std::size_t(BlockCell(dx, dy, dz))] =
          (std::int64_t(dz) * index.Dimensions[1] + dy) * index.Dimensions[0] + dx;
      }
    }
  }

  // Nodes: 26-components of each layer.
  DisjointSets sets(n);
  for (std::size_t v = 0; v < n; ++v)
  {
    for (int b = 0; b < BlockCentre; ++b)
    {
      const std::int64_t u = index.FindLinear(linear[v] + blockOffset[std::size_t(b)]);
      if (u >= 0 && layer[std::size_t(u)] == layer[v])
      {
        sets.Unite(std::uint32_t(u), std::uint32_t(v));
      }
    }
  }
  graph.NodeOfVoxel.assign(n, -1);
  for (std::size_t v = 0; v < n; ++v)
  {
    const std::uint32_t root = sets.Find(std::uint32_t(v));
    if (graph.NodeOfVoxel[root] < 0)
    {
      graph.NodeOfVoxel[root] = int(graph.Nodes.size());
      LevelGraphNode node;
      node.Layer = layer[v];
      node.Distance = node.LargestDistance = distances[v];
      node.FirstVoxel = std::int64_t(v);
      graph.Nodes.push_back(node);
    }
    const int id = graph.NodeOfVoxel[root];
    graph.NodeOfVoxel[v] = id;
    LevelGraphNode& node = graph.Nodes[std::size_t(id)];
    const auto c = UnpackVoxel(keys[v]);
    for (int a = 0; a < 3; ++a)
    {
      node.Centroid[a] += c[a];
    }
    ++node.Size;
    node.Distance = std::min(node.Distance, int(distances[v]));
    node.LargestDistance = std::max(node.LargestDistance, int(distances[v]));
  }
  for (auto& node : graph.Nodes)
  {
    for (int a = 0; a < 3; ++a)
    {
      node.Centroid[a] /= double(node.Size);
    }
  }

  // Euler characteristics of the nodes, and the contact elements. Each element of a cube is
  // counted for a node by the node's first voxel (key order) that holds it, and recorded as a
  // contact element by the first voxel of all that hold it.
  const auto& elements = CubeElements();
  std::vector<ContactVertex> vertices;
  std::vector<std::int64_t> vertexPoints;
  DisjointSets contact(0);
  std::vector<std::pair<std::int32_t, int>>
    contactCells; // (a corner's vertex, sign) of edges, faces
  PlaneWindow window(index.Dimensions[0] * index.Dimensions[1]);
  const std::int64_t dx = 1, dy = index.Dimensions[0],
                     dz = index.Dimensions[0] * index.Dimensions[1];
  auto pointOf = [&](std::int64_t lowerCorner, const std::array<int, 3>& corner) {
    return lowerCorner + corner[0] * dx + corner[1] * dy + corner[2] * dz;
  };
  for (std::size_t v = 0; v < n; ++v)
  {
    const int own = graph.NodeOfVoxel[v];
    std::uint32_t present = 1u << BlockCentre, same = 1u << BlockCentre;
    std::array<std::int64_t, 27> cell{};
    cell[BlockCentre] = std::int64_t(v);
    for (int b = 0; b < 27; ++b)
    {
      if (b == BlockCentre)
      {
        continue;
      }
      const std::int64_t u = index.FindLinear(linear[v] + blockOffset[std::size_t(b)]);
      if (u >= 0)
      {
        cell[std::size_t(b)] = u;
        present |= 1u << b;
        same |= graph.NodeOfVoxel[std::size_t(u)] == own ? (1u << b) : 0u;
      }
    }
    long long euler = 0;
    for (const CubeElement& e : elements)
    {
      euler += (same & e.EarlierIncident) == 0 ? e.Sign : 0;
    }
    graph.Nodes[std::size_t(own)].EulerCharacteristic += euler;
    if (present == same)
    {
      continue;
    }
    // The voxel's lower corner as a lattice point (linear position in the index box).
    const std::int64_t lowerCorner = linear[v];
    for (const CubeElement& e : elements)
    {
      const std::uint32_t holders = present & e.Incident;
      if ((holders & ~same) == 0 || (present & e.EarlierIncident) != 0)
      {
        continue; // one node only, or recorded by an earlier voxel
      }
      int other = -1;
      std::int64_t otherVoxel = -1;
      for (std::uint32_t bits = holders & ~same; bits != 0; bits &= bits - 1)
      {
        const int b = __builtin_ctz(bits);
        const int node = graph.NodeOfVoxel[std::size_t(cell[std::size_t(b)])];
        if (other < 0)
        {
          other = node;
          otherVoxel = cell[std::size_t(b)];
        }
        else if (node != other)
        {
          graph.Exact = false;
        }
      }
      if (e.Dimension == 0)
      {
        const bool below =
          graph.Nodes[std::size_t(own)].Layer < graph.Nodes[std::size_t(other)].Layer;
        const std::int64_t point = pointOf(lowerCorner, e.Corners[0]);
        window.At(point) = std::int32_t(contact.Add());
        vertexPoints.push_back(point);
        vertices.push_back({ below ? own : other, below ? other : own,
          below ? std::int64_t(v) : otherVoxel, below ? otherVoxel : std::int64_t(v) });
        continue;
      }
      // An edge or a face: its corners are contact vertices recorded already (each is held by
      // every cube that holds the element, and so recorded by this voxel or an earlier one).
      const std::int32_t corner = window.At(pointOf(lowerCorner, e.Corners[0]));
      const std::int32_t end =
        e.Dimension == 1 ? window.At(pointOf(lowerCorner, e.Corners[1])) : corner;
      if (corner < 0 || end < 0)
      {
        graph.Exact = false; // a corner held by three nodes was recorded for another pair
        continue;
      }
      contact.Unite(std::uint32_t(corner), std::uint32_t(end));
      contactCells.push_back({ corner, e.Sign });
    }
  }

  // Contacts: components of the contact complexes, joined through their edges (a face's corners
  // are joined by its edges, which are contact edges too).
  std::vector<int> edgeOf(vertices.size(), -1);
  for (std::size_t i = 0; i < vertices.size(); ++i)
  {
    const std::uint32_t root = contact.Find(std::uint32_t(i));
    if (edgeOf[root] < 0)
    {
      edgeOf[root] = int(graph.Edges.size());
      LevelGraphEdge edge;
      edge.Lower = vertices[i].Lower;
      edge.Upper = vertices[i].Upper;
      edge.LowerVoxel = vertices[i].LowerVoxel;
      edge.UpperVoxel = vertices[i].UpperVoxel;
      graph.Edges.push_back(edge);
    }
    edgeOf[i] = edgeOf[root];
    ++graph.Edges[std::size_t(edgeOf[i])].Vertices;
    ++graph.Edges[std::size_t(edgeOf[i])].EulerCharacteristic;
  }
  for (const auto& cellOf : contactCells)
  {
    graph.Edges[std::size_t(edgeOf[std::size_t(cellOf.first)])].EulerCharacteristic +=
      cellOf.second;
  }
  // Components appear in the order of their first lattice point; sort by node pair, stably.
  std::vector<int> order(graph.Edges.size());
  for (std::size_t i = 0; i < order.size(); ++i)
  {
    order[i] = int(i);
  }
  std::stable_sort(order.begin(), order.end(), [&graph](int a, int b) {
    const LevelGraphEdge& ea = graph.Edges[std::size_t(a)];
    const LevelGraphEdge& eb = graph.Edges[std::size_t(b)];
    return ea.Lower != eb.Lower ? ea.Lower < eb.Lower : ea.Upper < eb.Upper;
  });
  std::vector<int> rank(order.size());
  std::vector<LevelGraphEdge> sorted(order.size());
  for (std::size_t i = 0; i < order.size(); ++i)
  {
    rank[std::size_t(order[i])] = int(i);
    sorted[i] = graph.Edges[std::size_t(order[i])];
  }
  graph.Edges.swap(sorted);
  graph.ContactPoints.resize(vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i)
  {
    graph.ContactPoints[i] = { vertexPoints[i], std::int32_t(rank[std::size_t(edgeOf[i])]) };
  }
  std::sort(graph.ContactPoints.begin(), graph.ContactPoints.end());

  // Cycle rank, Euler characteristic and the nodes' own genus.
  DisjointSets components(graph.Nodes.size());
  long long unions = 0;
  graph.EulerCharacteristic = 0;
  std::vector<double> contactTerm(graph.Nodes.size(), 0.0);
  for (const auto& node : graph.Nodes)
  {
    graph.EulerCharacteristic += node.EulerCharacteristic;
  }
  for (const auto& edge : graph.Edges)
  {
    unions += components.Unite(std::uint32_t(edge.Lower), std::uint32_t(edge.Upper)) ? 1 : 0;
    graph.EulerCharacteristic -= edge.EulerCharacteristic;
    const double term = 1.0 - 0.5 * double(edge.EulerCharacteristic);
    contactTerm[std::size_t(edge.Lower)] += term;
    contactTerm[std::size_t(edge.Upper)] += term;
  }
  graph.Components = (long long)graph.Nodes.size() - unions;
  graph.CycleRank =
    (long long)graph.Edges.size() - (long long)graph.Nodes.size() + graph.Components;
  std::vector<int> componentOfRoot(graph.Nodes.size(), -1);
  int nextComponent = 0;
  for (std::size_t i = 0; i < graph.Nodes.size(); ++i)
  {
    LevelGraphNode& node = graph.Nodes[i];
    const std::uint32_t root = components.Find(std::uint32_t(i));
    if (componentOfRoot[root] < 0)
    {
      componentOfRoot[root] = nextComponent++;
    }
    node.Component = componentOfRoot[root];
    node.Genus = 0.5 * (2.0 - double(node.EulerCharacteristic) - contactTerm[i]);
  }
}

dig::LevelGraphEvents ReferenceLevelGraphEvents(const dig::LevelGraph& graph, int persistence)
{
  dig::LevelGraphEvents events;
  events.Persistence = std::max(0, persistence);
  const std::size_t count = graph.Nodes.size();
  std::vector<std::vector<int>> up, down;
  graph.Adjacency(up, down);
  events.Pruned.assign(count, 0);
  std::vector<int> upCount(count);
  for (std::size_t i = 0; i < count; ++i)
  {
    upCount[i] = int(up[i].size());
  }
  // Reach: the largest distance of the nodes above a node (monotone paths up), layers downward.
  std::vector<int> byLayer(count);
  for (std::size_t i = 0; i < count; ++i)
  {
    byLayer[i] = int(i);
  }
  std::sort(byLayer.begin(), byLayer.end(), [&graph](int a, int b) {
    return graph.Nodes[std::size_t(a)].Layer > graph.Nodes[std::size_t(b)].Layer;
  });
  std::vector<int> reach(count);
  for (int i : byLayer)
  {
    reach[std::size_t(i)] = graph.Nodes[std::size_t(i)].LargestDistance;
    for (int e : up[std::size_t(i)])
    {
      reach[std::size_t(i)] =
        std::max(reach[std::size_t(i)], reach[std::size_t(graph.Edges[std::size_t(e)].Upper)]);
    }
  }
  // The leaf branch below `leaf`: its nodes (leaf first) and the split it starts at, or -1
  // when the chain reaches a merge or a root instead.
  auto branch = [&](int leaf, std::vector<int>& nodes) {
    nodes.assign(1, leaf);
    for (int current = leaf;;)
    {
      if (down[std::size_t(current)].size() != 1)
      {
        return -1;
      }
      const int below = graph.Edges[std::size_t(down[std::size_t(current)][0])].Lower;
      if (upCount[std::size_t(below)] >= 2)
      {
        return below;
      }
      nodes.push_back(below);
      current = below;
    }
  };
  using Candidate = std::pair<int, int>; // (life, leaf)
  std::priority_queue<Candidate, std::vector<Candidate>, std::greater<Candidate>> queue;
  std::vector<int> nodes;
  auto push = [&](int leaf) {
    const int split = branch(leaf, nodes);
    if (split >= 0)
    {
      queue.push({ graph.Nodes[std::size_t(leaf)].LargestDistance -
          graph.Nodes[std::size_t(split)].LargestDistance,
        leaf });
    }
  };
  for (std::size_t i = 0; i < count; ++i)
  {
    if (upCount[i] == 0)
    {
      push(int(i));
    }
  }
  while (!queue.empty() && queue.top().first < events.Persistence)
  {
    const auto [life, leaf] = queue.top();
    queue.pop();
    if (events.Pruned[std::size_t(leaf)])
    {
      continue;
    }
    const int split = branch(leaf, nodes);
    if (split < 0 ||
      life !=
        graph.Nodes[std::size_t(leaf)].LargestDistance -
          graph.Nodes[std::size_t(split)].LargestDistance)
    {
      continue; // stale: the branch changed since it was queued (and was queued again)
    }
    // Elder rule: the branch reaching farthest (ties: the lowest node) is the split's own.
    const int bottom = nodes.back();
    bool elder = true;
    for (int e : up[std::size_t(split)])
    {
      const int child = graph.Edges[std::size_t(e)].Upper;
      if (child != bottom && !events.Pruned[std::size_t(child)] &&
        (reach[std::size_t(child)] > reach[std::size_t(bottom)] ||
          (reach[std::size_t(child)] == reach[std::size_t(bottom)] && child < bottom)))
      {
        elder = false;
      }
    }
    if (elder)
    {
      continue;
    }
    for (int node : nodes)
    {
      events.Pruned[std::size_t(node)] = 1;
    }
    --upCount[std::size_t(split)];
    // The split may now be part of its surviving branch: queue that branch's leaf again.
    int current = split;
    while (upCount[std::size_t(current)] == 1)
    {
      int next = -1;
      for (int e : up[std::size_t(current)])
      {
        const int child = graph.Edges[std::size_t(e)].Upper;
        next = events.Pruned[std::size_t(child)] ? next : child;
      }
      if (next < 0 || down[std::size_t(next)].size() != 1)
      {
        break;
      }
      current = next;
    }
    if (upCount[std::size_t(current)] == 0)
    {
      push(current);
    }
  }
  events.UpBranches = upCount;
  events.DownBranches.assign(count, 0);
  for (std::size_t i = 0; i < count; ++i)
  {
    if (events.Pruned[i])
    {
      events.UpBranches[i] = 0;
      continue;
    }
    events.DownBranches[i] = int(down[i].size());
    events.SplitEvents += std::max(0, events.UpBranches[i] - 1);
    events.MergeEvents += std::max(0, events.DownBranches[i] - 1);
  }
  return events;
}

namespace
{
bool SameBits(double a, double b)
{
  return std::memcmp(&a, &b, sizeof(double)) == 0;
}
} // namespace

bool ExpectSameLevelGraph(
  const dig::LevelGraph& expected, const dig::LevelGraph& actual, const std::string& where)
{
  bool same = true;
  auto check = [&](bool equal, const std::string& field) {
    if (!equal && same)
    {
      ADD_FAILURE() << where << ": " << field << " differs";
    }
    same = same && equal;
  };
  check(expected.NodeOfVoxel == actual.NodeOfVoxel, "NodeOfVoxel");
  check(expected.Nodes.size() == actual.Nodes.size(), "the number of nodes");
  for (std::size_t i = 0; same && i < expected.Nodes.size(); ++i)
  {
    const dig::LevelGraphNode& e = expected.Nodes[i];
    const dig::LevelGraphNode& a = actual.Nodes[i];
    const std::string node = "node " + std::to_string(i) + " ";
    check(e.Layer == a.Layer, node + "Layer");
    check(e.Distance == a.Distance, node + "Distance");
    check(e.LargestDistance == a.LargestDistance, node + "LargestDistance");
    check(e.Size == a.Size, node + "Size");
    for (int axis = 0; axis < 3; ++axis)
    {
      check(SameBits(e.Centroid[axis], a.Centroid[axis]), node + "Centroid");
    }
    check(e.FirstVoxel == a.FirstVoxel, node + "FirstVoxel");
    check(e.EulerCharacteristic == a.EulerCharacteristic, node + "EulerCharacteristic");
    check(SameBits(e.Genus, a.Genus), node + "Genus");
    check(e.Component == a.Component, node + "Component");
  }
  check(expected.Edges.size() == actual.Edges.size(), "the number of edges");
  for (std::size_t i = 0; same && i < expected.Edges.size(); ++i)
  {
    const dig::LevelGraphEdge& e = expected.Edges[i];
    const dig::LevelGraphEdge& a = actual.Edges[i];
    const std::string edge = "edge " + std::to_string(i) + " ";
    check(e.Lower == a.Lower && e.Upper == a.Upper, edge + "Lower, Upper");
    check(e.EulerCharacteristic == a.EulerCharacteristic, edge + "EulerCharacteristic");
    check(e.Vertices == a.Vertices, edge + "Vertices");
    check(e.LowerVoxel == a.LowerVoxel && e.UpperVoxel == a.UpperVoxel, edge + "voxels");
  }
  check(expected.ContactPoints == actual.ContactPoints, "ContactPoints");
  check(expected.Components == actual.Components, "Components");
  check(expected.CycleRank == actual.CycleRank, "CycleRank");
  check(expected.EulerCharacteristic == actual.EulerCharacteristic, "EulerCharacteristic");
  check(expected.Exact == actual.Exact, "Exact");
  return same;
}

bool ExpectSameEvents(const dig::LevelGraphEvents& expected, const dig::LevelGraphEvents& actual,
  const std::string& where)
{
  const bool same = expected.Persistence == actual.Persistence &&
    expected.Pruned == actual.Pruned && expected.UpBranches == actual.UpBranches &&
    expected.DownBranches == actual.DownBranches && expected.SplitEvents == actual.SplitEvents &&
    expected.MergeEvents == actual.MergeEvents;
  EXPECT_TRUE(same) << where << ": the events differ";
  return same;
}

} // namespace digtest
