// SPDX-License-Identifier: BSD-3-Clause
#include "digLevelGraph.h"

#include "digDisjointSets.h"
#include "digMemory.h"
#include "digNeighborCells.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <functional>
#include <numeric>
#include <queue>
#include <utility>

namespace dig
{
namespace
{
/// The 3x3x3 block around a voxel: cell b = (dx + 1) + 3 (dy + 1) + 9 (dz + 1), centre 13. The
/// cells before the centre in key order (z, then y, then x) are 0 .. 12; row r = b / 3 is the
/// three cells along x at one (dy, dz).
constexpr int BlockCentre = 13;
constexpr std::uint32_t EarlierCells = (1u << BlockCentre) - 1;
constexpr int EarlierMasks = 1 << BlockCentre;
constexpr int CornerCount = 8;
constexpr std::uint32_t CornerElements = (1u << CornerCount) - 1;

int BlockCell(int dx, int dy, int dz)
{
  return (dx + 1) + 3 * (dy + 1) + 9 * (dz + 1);
}

/// Corner c in {0, 1}^3 of a cube (offsets from its lower corner) as an index 0 .. 7.
int CornerIndex(const std::array<int, 3>& c)
{
  return c[0] + 2 * c[1] + 4 * c[2];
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
  /// Lattice points (as corner indices of the voxel, CornerIndex) of a vertex, of an edge's
  /// two ends, of a face's lowest corner.
  std::array<int, 2> Corners{};
};

/// What the passes look up per voxel, from the masks of its block. Elements are numbered
/// corners first (0 .. 7, element k being corner k), then edges, faces and the cube itself; a
/// voxel's contact vertices are numbered in the order of its corners.
struct BlockTables
{
  std::array<CubeElement, 27> Elements;
  /// By the earlier cells of the voxel's own node: the voxel's share of its node's Euler
  /// characteristic (each element counted by the node's first voxel that holds it).
  std::array<std::int8_t, EarlierMasks> Euler;
  /// By the earlier present cells: the elements that none of them holds, which the voxel is
  /// the first to hold.
  std::array<std::uint32_t, EarlierMasks> FirstHeld;
  /// By row and the row's three cells: the elements they hold.
  std::array<std::array<std::uint32_t, 8>, 9> HeldByRow;
  /// By a row's present cells and which of the list positions they take (from the row's rank
  /// on) hold the voxel's layer: the row's cells of the voxel's layer.
  std::array<std::array<std::uint8_t, 8>, 8> SameOfRow;
  /// Per edge or face: the corners its contact joins (an edge's two ends, a face's lowest).
  std::array<std::uint8_t, 27> CornersOf;
  /// Corner k of the voxel as a corner of block cell b (for the cells that hold it).
  std::array<std::array<std::uint8_t, 27>, CornerCount> HolderCorner;

  BlockTables();
  /// The elements held by some cell of `cells`.
  std::uint32_t Held(std::uint32_t cells) const
  {
    std::uint32_t held = 0;
    for (int r = 0; r < 9; ++r)
    {
      held |= this->HeldByRow[std::size_t(r)][(cells >> (3 * r)) & 7u];
    }
    return held;
  }
};

BlockTables::BlockTables()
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
              e.EarlierIncident |= b < BlockCentre ? (1u << b) : 0u;
            }
          }
        }
        // Lattice points: a corner offset is 0 (lower side) or 1 (upper side) per axis.
        for (int end = 0; end < 2; ++end)
        {
          std::array<int, 3> corner;
          for (int a = 0; a < 3; ++a)
          {
            corner[a] = e.Delta[a] > 0 ? 1 : e.Delta[a] < 0 ? 0 : end;
          }
          e.Corners[end] = CornerIndex(corner);
        }
        elements.push_back(e);
      }
    }
  }
  std::stable_sort(elements.begin(), elements.end(),
    [](const CubeElement& a, const CubeElement& b) { return a.Dimension < b.Dimension; });
  std::copy(elements.begin(), elements.end(), this->Elements.begin());

  for (std::uint32_t earlier = 0; earlier < EarlierMasks; ++earlier)
  {
    int euler = 0;
    std::uint32_t first = 0;
    for (std::size_t i = 0; i < this->Elements.size(); ++i)
    {
      const bool unheld = (earlier & this->Elements[i].EarlierIncident) == 0;
      euler += unheld ? this->Elements[i].Sign : 0;
      first |= unheld ? (1u << i) : 0u;
    }
    this->Euler[earlier] = std::int8_t(euler);
    this->FirstHeld[earlier] = first;
  }

  for (int r = 0; r < 9; ++r)
  {
    for (std::uint32_t cells = 0; cells < 8; ++cells)
    {
      std::uint32_t held = 0;
      for (std::size_t i = 0; i < this->Elements.size(); ++i)
      {
        held |= (this->Elements[i].Incident >> (3 * r)) & cells ? (1u << i) : 0u;
      }
      this->HeldByRow[std::size_t(r)][cells] = held;
    }
  }
  for (std::uint32_t present = 0; present < 8; ++present)
  {
    for (std::uint32_t equal = 0; equal < 8; ++equal)
    {
      std::uint32_t same = 0;
      for (std::uint32_t j = 0, rank = 0; j < 3; ++j)
      {
        if ((present >> j) & 1u)
        {
          same |= ((equal >> rank++) & 1u) << j;
        }
      }
      this->SameOfRow[present][equal] = std::uint8_t(same);
    }
  }
  for (std::size_t i = 0; i < this->Elements.size(); ++i)
  {
    const CubeElement& e = this->Elements[i];
    this->CornersOf[i] =
      std::uint8_t((1u << e.Corners[0]) | (e.Dimension == 1 ? 1u << e.Corners[1] : 0u));
  }
  for (int k = 0; k < CornerCount; ++k)
  {
    const std::array<int, 3> corner{ k & 1, (k >> 1) & 1, (k >> 2) & 1 };
    for (int b = 0; b < 27; ++b)
    {
      // Cell b lies at offset (b % 3 - 1, ...) from the voxel; the point is corner - offset of it.
      const std::array<int, 3> of{ corner[0] - (b % 3 - 1), corner[1] - (b / 3 % 3 - 1),
        corner[2] - (b / 9 - 1) };
      const bool holds =
        of[0] >= 0 && of[0] <= 1 && of[1] >= 0 && of[1] <= 1 && of[2] >= 0 && of[2] <= 1;
      this->HolderCorner[std::size_t(k)][std::size_t(b)] =
        std::uint8_t(holds ? CornerIndex(of) : 0);
    }
  }
}

const BlockTables& Tables()
{
  static const BlockTables tables;
  return tables;
}

/// A huge-page buffer whose resize leaves the values unwritten: the passes write every one, so
/// that each page is first touched by the thread that fills it (Design.md section 9).
template <typename T>
using Buffer = std::vector<T, UninitializedBufferAllocator<T>>;

/// The block of a voxel read row by row from the index: which cells are present and where each
/// present cell is in the list (a row's present cells have consecutive positions).
struct Block
{
  std::uint32_t Present = 0;
  std::array<std::int64_t, 9> RowRank{};

  std::int64_t Position(int b) const
  {
    const int r = b / 3;
    const std::uint32_t before = (this->Present >> (3 * r)) & ((1u << (b - 3 * r)) - 1);
    return this->RowRank[std::size_t(r)] + __builtin_popcount(before);
  }
};

/// A range of whole voxel planes that one task visits. Unions and sums that reach an earlier
/// slab's elements are kept here and applied after the parallel pass, in slab order.
struct Slab
{
  std::size_t First = 0, Last = 0; ///< voxels
  std::vector<std::pair<std::uint32_t, std::uint32_t>> VoxelUnions;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> VertexUnions;
  std::vector<std::pair<std::uint32_t, int>> VertexCells;
  bool Exact = true;
};

/**
 * LevelGraphBuilder::Build, pass by pass (each a method, run in this order):
 * 1. ScanBlocks: per voxel, the cells of its block that are present and those of its own layer
 *    (its node: 26-adjacent voxels of one layer are one node); the voxel joined with its
 *    earlier neighbors of its layer; its share of its node's Euler characteristic and the
 *    contact vertices it records (the corners it is the first to hold, held by another node).
 * 2. NumberNodes: nodes in the order of their first voxel, with their attributes and Euler
 *    characteristics; the contact vertices numbered in voxel order.
 * 3. RecordContacts: the contact edges and faces, which join vertices into contacts; points
 *    held by three nodes (the graph is then not exact).
 * 4. JoinContacts: one level graph edge per contact, in the order of its first vertex.
 * 5. SortEdges: edges by node pair; the contact points by point.
 * 6. CountCycles: the graph's components, cycle rank, Euler characteristic and node genera.
 * Passes 1 and 3 run in parallel over slabs of voxel planes, and the contact points over
 * planes; every result is that of one visit of the voxels in key order, whatever the number
 * of threads.
 */
class LevelGraphPasses
{
public:
  LevelGraphPasses(const VoxelIndex& index, const std::vector<VoxelKey>& keys,
    const std::vector<int>& layer, const std::vector<std::int32_t>& distances, LevelGraph& graph)
    : Index(index)
    , Keys(keys)
    , Layer(layer)
    , Distances(distances)
    , Graph(graph)
    , Linear(index.GetLinearPositions())
    , Count(keys.size())
    , PlaneSize(index.Dimensions[0] * index.Dimensions[1])
    , Voxels(keys.size())
  {
    for (int r = 0; r < 9; ++r)
    {
      this->RowOffset[std::size_t(r)] =
        (std::int64_t(r / 3 - 1) * index.Dimensions[1] + (r % 3 - 1)) * index.Dimensions[0] - 1;
    }
    for (int k = 0; k < CornerCount; ++k)
    {
      this->CornerOffset[std::size_t(k)] =
        (k & 1) + ((k >> 1) & 1) * index.Dimensions[0] + ((k >> 2) & 1) * this->PlaneSize;
    }
  }

  void Run()
  {
    this->Graph = LevelGraph();
    this->SplitIntoSlabs();
    this->ScanBlocks();
    this->NumberNodes();
    this->RecordContacts();
    this->JoinContacts();
    this->SortEdges();
    this->CountCycles();
  }

private:
  const VoxelIndex& Index;
  const std::vector<VoxelKey>& Keys;
  const std::vector<int>& Layer;
  const std::vector<std::int32_t>& Distances;
  LevelGraph& Graph;
  const std::vector<std::int64_t>& Linear;
  const std::size_t Count;
  const std::int64_t PlaneSize;
  std::array<std::int64_t, 9> RowOffset{}; ///< from a voxel to the cell before each block row
  std::array<std::int64_t, CornerCount> CornerOffset{}; ///< from a voxel to its corner points

  std::vector<Slab> Slabs;
  /// Per plane of the index box, and one past the last: its first voxel.
  std::vector<std::size_t> PlaneStart;
  DisjointSets Voxels;
  // Per voxel: the cells of its block in other nodes, the corners it records as contact
  // vertices, its share of its node's Euler characteristic, its first contact vertex (and the
  // number of vertices after the last voxel).
  Buffer<std::uint32_t> Other;
  Buffer<std::uint8_t> Corners;
  Buffer<std::int8_t> EulerShare;
  Buffer<std::uint32_t> FirstVertex;
  /// Per plane of lattice points, and one past the last: its first contact point.
  std::vector<std::size_t> PlaneFirstPoint;
  Buffer<std::int8_t> VertexCells; ///< per vertex: the signs of the cells it is the corner of
  DisjointSets Contact{ 0 };
  Buffer<int> EdgeOfVertex;
  std::vector<int> EdgeRank; ///< position of each edge after sorting

  std::size_t PlaneOf(std::size_t v) const
  {
    return std::size_t(std::int64_t(this->Keys[v] >> (2 * CoordinateBits)) + MinimumCoordinate -
      this->Index.Origin[2]);
  }
  std::size_t RowOf(std::size_t v) const
  {
    const VoxelKey mask = (VoxelKey(1) << CoordinateBits) - 1;
    return std::size_t(std::int64_t((this->Keys[v] >> CoordinateBits) & mask) + MinimumCoordinate -
      this->Index.Origin[1]);
  }

  Block ReadBlock(std::size_t v) const
  {
    Block block;
    for (int r = 0; r < 9; ++r)
    {
      const std::int64_t at = this->Linear[v] + this->RowOffset[std::size_t(r)];
      const std::uint32_t row = this->Index.Window3(at);
      block.Present |= row << (3 * r);
      block.RowRank[std::size_t(r)] =
        r == 4 ? std::int64_t(v) - std::int64_t(row & 1u) : this->Index.Rank(at);
    }
    return block;
  }
  /// The cells of `block` (voxel v's) in v's layer.
  std::uint32_t SameLayer(std::size_t v, const Block& block) const
  {
    const BlockTables& tables = Tables();
    const int own = this->Layer[v];
    std::uint32_t same = 0;
    for (int r = 0; r < 9; ++r)
    {
      // The three list positions from the row's rank on, compared without a branch per cell.
      const std::uint32_t row = (block.Present >> (3 * r)) & 7u;
      const std::size_t at = std::size_t(block.RowRank[std::size_t(r)]);
      std::uint32_t equal = 0;
      if (at + 2 < this->Count)
      {
        equal = std::uint32_t(this->Layer[at] == own) |
          (std::uint32_t(this->Layer[at + 1] == own) << 1) |
          (std::uint32_t(this->Layer[at + 2] == own) << 2);
      }
      else
      {
        for (std::size_t j = 0; at + j < this->Count && j < 3; ++j)
        {
          equal |= std::uint32_t(this->Layer[at + j] == own) << j;
        }
      }
      same |= std::uint32_t(tables.SameOfRow[row][equal]) << (3 * r);
    }
    return same;
  }
  /// The first voxel of a contact vertex, and the vertex as its corner.
  std::pair<std::size_t, int> RecorderOf(std::uint32_t vertex) const
  {
    const std::size_t v =
      std::size_t(std::upper_bound(this->FirstVertex.begin(),
                    this->FirstVertex.begin() + std::ptrdiff_t(this->Count), vertex) -
        this->FirstVertex.begin()) -
      1;
    std::uint32_t corners = this->Corners[v];
    for (std::uint32_t skip = vertex - this->FirstVertex[v]; skip > 0; --skip)
    {
      corners &= corners - 1;
    }
    return { v, __builtin_ctz(corners) };
  }

  template <typename Functor>
  static void ForEachSlab(std::vector<Slab>& slabs, Functor&& functor)
  {
    vtkSMPTools::For(0, vtkIdType(slabs.size()), 1, [&](vtkIdType first, vtkIdType last) {
      for (vtkIdType s = first; s < last; ++s)
      {
        functor(slabs[std::size_t(s)]);
      }
    });
  }

  void SplitIntoSlabs();
  void ScanBlocks();
  void ScanSlab(Slab& slab);
  void NumberNodes();
  void RecordContacts();
  void RecordSlabContacts(Slab& slab);
  void JoinContacts();
  void SortEdges();
  void SortContactPoints();
  void SortPlanePoints(std::size_t p, std::vector<std::size_t>& rowEnd);
  void CountCycles();
};

void LevelGraphPasses::SplitIntoSlabs()
{
  const std::size_t planes = std::size_t(this->Index.Dimensions[2]);
  this->PlaneStart.assign(planes + 1, this->Count);
  for (std::size_t v = 0; v < this->Count;)
  {
    const VoxelKey plane = this->Keys[v] >> (2 * CoordinateBits);
    this->PlaneStart[this->PlaneOf(v)] = v;
    v = std::size_t(std::partition_point(this->Keys.begin() + std::ptrdiff_t(v), this->Keys.end(),
                      [plane](VoxelKey key) { return (key >> (2 * CoordinateBits)) == plane; }) -
      this->Keys.begin());
  }
  for (std::size_t p = planes; p-- > 0;)
  {
    this->PlaneStart[p] = std::min(this->PlaneStart[p], this->PlaneStart[p + 1]);
  }
  // A few slabs per thread, of about equal voxel counts, for balance; one on one thread.
  const int threads = std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
  const std::size_t wanted = threads == 1 ? 1 : std::size_t(4 * threads);
  std::size_t first = 0;
  for (std::size_t s = 1; s <= wanted && first < this->Count; ++s)
  {
    const std::size_t target = this->Count * s / wanted;
    const std::size_t last =
      s == wanted ? this->Count : this->PlaneStart[this->PlaneOf(std::max(target, first))];
    if (last > first)
    {
      Slab slab;
      slab.First = first;
      slab.Last = last;
      this->Slabs.push_back(std::move(slab));
      first = last;
    }
  }
}

void LevelGraphPasses::ScanBlocks()
{
  this->Other.resize(this->Count);
  this->Corners.resize(this->Count);
  this->EulerShare.resize(this->Count);
  ForEachSlab(this->Slabs, [this](Slab& slab) { this->ScanSlab(slab); });
  for (const Slab& slab : this->Slabs)
  {
    for (const auto& pair : slab.VoxelUnions)
    {
      this->Voxels.Unite(pair.first, pair.second);
    }
  }
}

DIG_POPCOUNT_CLONES
void LevelGraphPasses::ScanSlab(Slab& slab)
{
  const BlockTables& tables = Tables();
  for (std::size_t v = slab.First; v < slab.Last; ++v)
  {
    const Block block = this->ReadBlock(v);
    const std::uint32_t same = this->SameLayer(v, block);
    // One union per group of 26-adjacent earlier cells of the voxel's layer.
    for (std::uint32_t cells = EarlierRepresentatives(same & EarlierCells); cells != 0;
         cells &= cells - 1)
    {
      const std::uint32_t u = std::uint32_t(block.Position(__builtin_ctz(cells)));
      if (u >= slab.First)
      {
        this->Voxels.Unite(u, std::uint32_t(v));
      }
      else
      {
        slab.VoxelUnions.push_back({ u, std::uint32_t(v) });
      }
    }
    const std::uint32_t other = block.Present & ~same;
    this->Other[v] = other;
    this->Corners[v] = std::uint8_t(other == 0
        ? 0u
        : tables.FirstHeld[block.Present & EarlierCells] & tables.Held(other) & CornerElements);
    this->EulerShare[v] = tables.Euler[same & EarlierCells];
  }
}

DIG_POPCOUNT_CLONES
void LevelGraphPasses::NumberNodes()
{
  LevelGraph& graph = this->Graph;
  ResizeOnHugePages(graph.NodeOfVoxel, this->Count);
  this->FirstVertex.resize(this->Count + 1);
  std::vector<std::size_t> planePoints(this->PlaneStart.size(), 0); // per plane of points
  std::uint32_t vertices = 0;
  std::size_t plane = 0;
  for (std::size_t v = 0; v < this->Count; ++v)
  {
    const std::uint32_t root = this->Voxels.Find(std::uint32_t(v));
    if (root == v)
    {
      graph.NodeOfVoxel[v] = int(graph.Nodes.size());
      LevelGraphNode node;
      node.Layer = this->Layer[v];
      node.Distance = node.LargestDistance = this->Distances[v];
      node.FirstVoxel = std::int64_t(v);
      graph.Nodes.push_back(node);
    }
    const int id = graph.NodeOfVoxel[root];
    graph.NodeOfVoxel[v] = id;
    LevelGraphNode& node = graph.Nodes[std::size_t(id)];
    const auto c = UnpackVoxel(this->Keys[v]);
    for (int a = 0; a < 3; ++a)
    {
      node.Centroid[a] += c[a];
    }
    ++node.Size;
    node.Distance = std::min(node.Distance, int(this->Distances[v]));
    node.LargestDistance = std::max(node.LargestDistance, int(this->Distances[v]));
    node.EulerCharacteristic += this->EulerShare[v];
    // A voxel's lower four corners lie in its plane, its upper four in the next.
    this->FirstVertex[v] = vertices;
    const std::uint32_t corners = this->Corners[v];
    vertices += std::uint32_t(__builtin_popcount(corners));
    while (this->PlaneStart[plane + 1] <= v)
    {
      ++plane;
    }
    planePoints[plane] += std::size_t(__builtin_popcount(corners & 0x0Fu));
    planePoints[plane + 1] += std::size_t(__builtin_popcount(corners & 0xF0u));
  }
  this->FirstVertex[this->Count] = vertices;
  for (auto& node : graph.Nodes)
  {
    for (int a = 0; a < 3; ++a)
    {
      node.Centroid[a] /= double(node.Size);
    }
  }
  this->PlaneFirstPoint.assign(planePoints.size() + 1, 0);
  std::partial_sum(planePoints.begin(), planePoints.end(), this->PlaneFirstPoint.begin() + 1);
}

void LevelGraphPasses::RecordContacts()
{
  const std::size_t vertices = this->FirstVertex[this->Count];
  this->VertexCells.resize(vertices); // zeroed by each slab
  this->Contact.Reset(vertices);
  ForEachSlab(this->Slabs, [this](Slab& slab) { this->RecordSlabContacts(slab); });
  for (const Slab& slab : this->Slabs)
  {
    for (const auto& pair : slab.VertexUnions)
    {
      this->Contact.Unite(pair.first, pair.second);
    }
    for (const auto& cell : slab.VertexCells)
    {
      this->VertexCells[cell.first] = std::int8_t(this->VertexCells[cell.first] + cell.second);
    }
    this->Graph.Exact = this->Graph.Exact && slab.Exact;
  }
}

DIG_POPCOUNT_CLONES
void LevelGraphPasses::RecordSlabContacts(Slab& slab)
{
  const BlockTables& tables = Tables();
  const auto& nodeOf = this->Graph.NodeOfVoxel;
  const std::uint32_t firstVertex = this->FirstVertex[slab.First];
  std::fill(this->VertexCells.begin() + std::ptrdiff_t(firstVertex),
    this->VertexCells.begin() + std::ptrdiff_t(this->FirstVertex[slab.Last]), std::int8_t(0));
  std::array<int, 27> nodeOfCell;
  std::array<std::int64_t, CornerCount> vertexOfCorner;
  for (std::size_t v = slab.First; v < slab.Last; ++v)
  {
    const std::uint32_t other = this->Other[v];
    if (other == 0)
    {
      continue;
    }
    const Block block = this->ReadBlock(v);
    // The elements the voxel is the first to hold, held by another node too.
    const std::uint32_t elements =
      tables.FirstHeld[block.Present & EarlierCells] & tables.Held(other);
    // A point held by three nodes: the other cells that hold an element lie in two nodes (one
    // node only in the common case).
    std::uint32_t ofFirstNode = 0;
    for (std::uint32_t cells = other; cells != 0; cells &= cells - 1)
    {
      const int b = __builtin_ctz(cells);
      nodeOfCell[std::size_t(b)] = nodeOf[std::size_t(block.Position(b))];
      ofFirstNode |=
        nodeOfCell[std::size_t(b)] == nodeOfCell[std::size_t(__builtin_ctz(other))] ? 1u << b : 0u;
    }
    for (std::uint32_t left = ofFirstNode == other ? 0u : elements; left != 0; left &= left - 1)
    {
      const std::uint32_t holders =
        other & tables.Elements[std::size_t(__builtin_ctz(left))].Incident;
      for (std::uint32_t more = holders & (holders - 1); more != 0; more &= more - 1)
      {
        slab.Exact = slab.Exact &&
          nodeOfCell[std::size_t(__builtin_ctz(more))] ==
            nodeOfCell[std::size_t(__builtin_ctz(holders))];
      }
    }
    // The vertices at the corners of the voxel's contact edges and faces: recorded by the first
    // voxel that holds the point (this one or an earlier), or none (-1) when that voxel did not
    // record it.
    const std::uint32_t cells = elements & ~CornerElements;
    std::uint32_t corners = 0;
    for (std::uint32_t left = cells; left != 0; left &= left - 1)
    {
      corners |= tables.CornersOf[std::size_t(__builtin_ctz(left))];
    }
    for (; corners != 0; corners &= corners - 1)
    {
      const int k = __builtin_ctz(corners);
      const int b = __builtin_ctz(block.Present & tables.Elements[std::size_t(k)].Incident);
      const std::size_t holder = std::size_t(block.Position(b));
      const int corner = tables.HolderCorner[std::size_t(k)][std::size_t(b)];
      const std::uint32_t recorded = this->Corners[holder];
      vertexOfCorner[std::size_t(k)] = (recorded >> corner) & 1u
        ? std::int64_t(this->FirstVertex[holder]) +
          __builtin_popcount(recorded & ((1u << corner) - 1))
        : -1;
    }
    for (std::uint32_t left = cells; left != 0; left &= left - 1)
    {
      const CubeElement& e = tables.Elements[std::size_t(__builtin_ctz(left))];
      const std::int64_t corner = vertexOfCorner[std::size_t(e.Corners[0])];
      const std::int64_t end =
        e.Dimension == 1 ? vertexOfCorner[std::size_t(e.Corners[1])] : corner;
      if (corner < 0 || end < 0)
      {
        slab.Exact = false; // a corner held by three nodes was recorded for another pair
        continue;
      }
      if (corner >= firstVertex && end >= firstVertex)
      {
        this->Contact.Unite(std::uint32_t(corner), std::uint32_t(end));
      }
      else
      {
        slab.VertexUnions.push_back({ std::uint32_t(corner), std::uint32_t(end) });
      }
      if (corner >= firstVertex)
      {
        this->VertexCells[std::size_t(corner)] =
          std::int8_t(this->VertexCells[std::size_t(corner)] + e.Sign);
      }
      else
      {
        slab.VertexCells.push_back({ std::uint32_t(corner), e.Sign });
      }
    }
  }
}

DIG_POPCOUNT_CLONES
void LevelGraphPasses::JoinContacts()
{
  LevelGraph& graph = this->Graph;
  const std::size_t count = this->FirstVertex[this->Count];
  this->EdgeOfVertex.resize(count);
  for (std::size_t i = 0; i < count; ++i)
  {
    const std::uint32_t root = this->Contact.Find(std::uint32_t(i));
    if (root == i)
    {
      // The pair is the first vertex's: its voxel's node and the node of the first voxel of
      // another node that holds the point.
      const auto [voxel, corner] = this->RecorderOf(std::uint32_t(i));
      const int b =
        __builtin_ctz(this->Other[voxel] & Tables().Elements[std::size_t(corner)].Incident);
      const std::int64_t otherVoxel = this->ReadBlock(voxel).Position(b);
      const int own = graph.NodeOfVoxel[voxel];
      const int other = graph.NodeOfVoxel[std::size_t(otherVoxel)];
      const bool below =
        graph.Nodes[std::size_t(own)].Layer < graph.Nodes[std::size_t(other)].Layer;
      LevelGraphEdge edge;
      edge.Lower = below ? own : other;
      edge.Upper = below ? other : own;
      edge.LowerVoxel = below ? std::int64_t(voxel) : otherVoxel;
      edge.UpperVoxel = below ? otherVoxel : std::int64_t(voxel);
      this->EdgeOfVertex[i] = int(graph.Edges.size());
      graph.Edges.push_back(edge);
    }
    const int edge = this->EdgeOfVertex[root];
    this->EdgeOfVertex[i] = edge;
    ++graph.Edges[std::size_t(edge)].Vertices;
    graph.Edges[std::size_t(edge)].EulerCharacteristic += 1 + this->VertexCells[i];
  }
}

void LevelGraphPasses::SortEdges()
{
  LevelGraph& graph = this->Graph;
  // Contacts appear in the order of their first vertex; sort by node pair, stably.
  std::vector<int> order(graph.Edges.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&graph](int a, int b) {
    const LevelGraphEdge& ea = graph.Edges[std::size_t(a)];
    const LevelGraphEdge& eb = graph.Edges[std::size_t(b)];
    return ea.Lower != eb.Lower ? ea.Lower < eb.Lower : ea.Upper < eb.Upper;
  });
  this->EdgeRank.resize(order.size());
  std::vector<LevelGraphEdge> sorted(order.size());
  for (std::size_t i = 0; i < order.size(); ++i)
  {
    this->EdgeRank[std::size_t(order[i])] = int(i);
    sorted[i] = graph.Edges[std::size_t(order[i])];
  }
  graph.Edges.swap(sorted);
  this->SortContactPoints();
}

void LevelGraphPasses::SortContactPoints()
{
  LevelGraph& graph = this->Graph;
  ResizeOnHugePages(graph.ContactPoints, this->FirstVertex[this->Count]);
  const std::size_t planes = this->PlaneFirstPoint.size() - 1;
  const std::size_t rows = std::size_t(this->Index.Dimensions[1]) + 1;
  vtkSMPTools::For(0, vtkIdType(planes), 8, [&](vtkIdType firstPlane, vtkIdType endPlane) {
    std::vector<std::size_t> rowEnd(rows + 1);
    for (std::size_t p = std::size_t(firstPlane); p < std::size_t(endPlane); ++p)
    {
      if (this->PlaneFirstPoint[p] != this->PlaneFirstPoint[p + 1])
      {
        this->SortPlanePoints(p, rowEnd);
      }
    }
  });
}

DIG_POPCOUNT_CLONES
void LevelGraphPasses::SortPlanePoints(std::size_t p, std::vector<std::size_t>& rowEnd)
{
  // The points of a plane were recorded by the voxels of that plane (lower corners) and of the
  // plane below (upper corners), those of a row of it by voxels of that row and the row below:
  // the plane's points are bucketed by rows, and each row sorted.
  const auto out = this->Graph.ContactPoints.begin() + std::ptrdiff_t(this->PlaneFirstPoint[p]);
  const std::size_t rows = rowEnd.size() - 1;
  const std::size_t lastPlane = this->PlaneStart.size() - 1;
  // The upper corners (4 .. 7) of the voxels of plane p - 1, the lower corners (0 .. 3) of
  // those of plane p.
  const std::size_t below = this->PlaneStart[std::max<std::size_t>(p, 1) - 1];
  const std::size_t middle = this->PlaneStart[std::min(p, lastPlane)];
  const std::size_t above = this->PlaneStart[std::min(p + 1, lastPlane)];
  auto forEachPoint = [&](auto&& visit) {
    for (std::size_t v = p == 0 ? middle : below; v < above; ++v)
    {
      const std::uint32_t all = this->Corners[v];
      for (std::uint32_t corners = all & (v < middle ? 0xF0u : 0x0Fu); corners != 0;
           corners &= corners - 1)
      {
        const int k = __builtin_ctz(corners);
        const std::uint32_t vertex =
          this->FirstVertex[v] + std::uint32_t(__builtin_popcount(all & ((1u << k) - 1)));
        visit(v, k, vertex, this->RowOf(v) + std::size_t((k >> 1) & 1));
      }
    }
  };
  std::fill(rowEnd.begin(), rowEnd.end(), 0);
  forEachPoint([&](std::size_t, int, std::uint32_t, std::size_t row) { ++rowEnd[row + 1]; });
  std::partial_sum(rowEnd.begin(), rowEnd.end(), rowEnd.begin());
  forEachPoint([&](std::size_t v, int k, std::uint32_t vertex, std::size_t row) {
    out[std::ptrdiff_t(rowEnd[row]++)] = { this->Linear[v] + this->CornerOffset[std::size_t(k)],
      std::int32_t(vertex) };
  });
  for (std::size_t row = 0, start = 0; row < rows; start = rowEnd[row++])
  {
    std::sort(out + std::ptrdiff_t(start), out + std::ptrdiff_t(rowEnd[row]));
  }
  for (auto it = out; it != out + std::ptrdiff_t(rowEnd[rows - 1]); ++it)
  {
    it->second =
      std::int32_t(this->EdgeRank[std::size_t(this->EdgeOfVertex[std::size_t(it->second)])]);
  }
}

void LevelGraphPasses::CountCycles()
{
  LevelGraph& graph = this->Graph;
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
} // namespace

void LevelGraphBuilder::Build(const VoxelIndex& index, const std::vector<VoxelKey>& keys,
  const std::vector<int>& layer, const std::vector<std::int32_t>& distances, LevelGraph& graph)
{
  LevelGraphPasses(index, keys, layer, distances, graph).Run();
}

namespace
{
/**
 * LevelGraphBuilder::SimplifyEvents, pass by pass:
 * 1. ComputeReach: per node, the largest distance of the nodes above it (monotone paths up).
 * 2. QueueLeafBranches: every leaf branch that starts at a split, by its life.
 * 3. PruneShortBranches: the shortest branch first, while it lives less than the persistence:
 *    removed unless the elder rule makes it the split's own; a removal may turn the split into
 *    part of a longer leaf branch, which is queued again.
 * 4. CountEvents: the branches left up and down each node, the split and merge events.
 */
class EventSimplifier
{
public:
  EventSimplifier(const LevelGraph& graph, LevelGraphEvents& events)
    : Graph(graph)
    , Events(events)
    , Count(graph.Nodes.size())
  {
    graph.Adjacency(this->Up, this->Down);
    events.Pruned.assign(this->Count, 0);
    this->UpCount.resize(this->Count);
    for (std::size_t i = 0; i < this->Count; ++i)
    {
      this->UpCount[i] = int(this->Up[i].size());
    }
  }

  void Run()
  {
    this->ComputeReach();
    this->QueueLeafBranches();
    this->PruneShortBranches();
    this->CountEvents();
  }

private:
  using Candidate = std::pair<int, int>; // (life, leaf)

  const LevelGraph& Graph;
  LevelGraphEvents& Events;
  const std::size_t Count;
  std::vector<std::vector<int>> Up, Down; ///< per node, its edges up and down
  std::vector<int> UpCount;               ///< per node, its edges up to nodes not pruned
  std::vector<int> Reach;
  std::priority_queue<Candidate, std::vector<Candidate>, std::greater<Candidate>> Queue;
  std::vector<int> Nodes; ///< the branch at hand

  const LevelGraphNode& Node(int i) const { return this->Graph.Nodes[std::size_t(i)]; }
  int Upper(int edge) const { return this->Graph.Edges[std::size_t(edge)].Upper; }
  int Lower(int edge) const { return this->Graph.Edges[std::size_t(edge)].Lower; }

  /// The leaf branch below `leaf` into Nodes (leaf first); returns the split it starts at, or
  /// -1 when the chain reaches a merge or a root instead.
  int LeafBranch(int leaf)
  {
    this->Nodes.assign(1, leaf);
    for (int current = leaf;;)
    {
      if (this->Down[std::size_t(current)].size() != 1)
      {
        return -1;
      }
      const int below = this->Lower(this->Down[std::size_t(current)][0]);
      if (this->UpCount[std::size_t(below)] >= 2)
      {
        return below;
      }
      this->Nodes.push_back(below);
      current = below;
    }
  }
  int Life(int leaf, int split) const
  {
    return this->Node(leaf).LargestDistance - this->Node(split).LargestDistance;
  }
  void Push(int leaf)
  {
    const int split = this->LeafBranch(leaf);
    if (split >= 0)
    {
      this->Queue.push({ this->Life(leaf, split), leaf });
    }
  }
  /// Elder rule: the branch reaching farthest (ties: the lowest node) is the split's own.
  bool IsElder(int split, int bottom) const
  {
    for (int e : this->Up[std::size_t(split)])
    {
      const int child = this->Upper(e);
      const int reach = this->Reach[std::size_t(child)];
      const int own = this->Reach[std::size_t(bottom)];
      if (child != bottom && !this->Events.Pruned[std::size_t(child)] &&
        (reach > own || (reach == own && child < bottom)))
      {
        return false;
      }
    }
    return true;
  }

  void ComputeReach();
  void QueueLeafBranches();
  void PruneShortBranches();
  void RemoveBranch(int split);
  void CountEvents();
};

void EventSimplifier::ComputeReach()
{
  // Layers downward, so that every node above is done first.
  std::vector<int> byLayer(this->Count);
  std::iota(byLayer.begin(), byLayer.end(), 0);
  std::sort(byLayer.begin(), byLayer.end(),
    [this](int a, int b) { return this->Node(a).Layer > this->Node(b).Layer; });
  this->Reach.resize(this->Count);
  for (int i : byLayer)
  {
    int& reach = this->Reach[std::size_t(i)];
    reach = this->Node(i).LargestDistance;
    for (int e : this->Up[std::size_t(i)])
    {
      reach = std::max(reach, this->Reach[std::size_t(this->Upper(e))]);
    }
  }
}

void EventSimplifier::QueueLeafBranches()
{
  for (std::size_t i = 0; i < this->Count; ++i)
  {
    if (this->UpCount[i] == 0)
    {
      this->Push(int(i));
    }
  }
}

void EventSimplifier::PruneShortBranches()
{
  while (!this->Queue.empty() && this->Queue.top().first < this->Events.Persistence)
  {
    const auto [life, leaf] = this->Queue.top();
    this->Queue.pop();
    if (this->Events.Pruned[std::size_t(leaf)])
    {
      continue;
    }
    const int split = this->LeafBranch(leaf);
    if (split < 0 || life != this->Life(leaf, split))
    {
      continue; // stale: the branch changed since it was queued (and was queued again)
    }
    if (!this->IsElder(split, this->Nodes.back()))
    {
      this->RemoveBranch(split);
    }
  }
}

void EventSimplifier::RemoveBranch(int split)
{
  for (int node : this->Nodes)
  {
    this->Events.Pruned[std::size_t(node)] = 1;
  }
  --this->UpCount[std::size_t(split)];
  // The split may now be part of its surviving branch: queue that branch's leaf again.
  int current = split;
  while (this->UpCount[std::size_t(current)] == 1)
  {
    int next = -1;
    for (int e : this->Up[std::size_t(current)])
    {
      const int child = this->Upper(e);
      next = this->Events.Pruned[std::size_t(child)] ? next : child;
    }
    if (next < 0 || this->Down[std::size_t(next)].size() != 1)
    {
      break;
    }
    current = next;
  }
  if (this->UpCount[std::size_t(current)] == 0)
  {
    this->Push(current);
  }
}

void EventSimplifier::CountEvents()
{
  LevelGraphEvents& events = this->Events;
  events.UpBranches = this->UpCount;
  events.DownBranches.assign(this->Count, 0);
  for (std::size_t i = 0; i < this->Count; ++i)
  {
    if (events.Pruned[i])
    {
      events.UpBranches[i] = 0;
      continue;
    }
    events.DownBranches[i] = int(this->Down[i].size());
    events.SplitEvents += std::max(0, events.UpBranches[i] - 1);
    events.MergeEvents += std::max(0, events.DownBranches[i] - 1);
  }
}
} // namespace

LevelGraphEvents LevelGraphBuilder::SimplifyEvents(const LevelGraph& graph, int persistence)
{
  LevelGraphEvents events;
  events.Persistence = std::max(0, persistence);
  EventSimplifier(graph, events).Run();
  return events;
}

int LevelGraph::EdgeBetween(
  const VoxelIndex& index, const std::vector<VoxelKey>& keys, std::int64_t a, std::int64_t b) const
{
  // A lattice point both closed cubes hold: on an axis where the voxels differ, the plane
  // between them (the upper corner side of a when b is above); where they agree, the lower side.
  const auto ca = UnpackVoxel(keys[std::size_t(a)]);
  const auto cb = UnpackVoxel(keys[std::size_t(b)]);
  const std::int64_t stride[3] = { 1, index.Dimensions[0],
    index.Dimensions[0] * index.Dimensions[1] };
  std::int64_t point = index.GetLinearPositions()[std::size_t(a)];
  for (int axis = 0; axis < 3; ++axis)
  {
    point += cb[axis] > ca[axis] ? stride[axis] : 0;
  }
  const auto it = std::lower_bound(this->ContactPoints.begin(), this->ContactPoints.end(),
    std::pair<std::int64_t, std::int32_t>{ point, -1 });
  return it != this->ContactPoints.end() && it->first == point ? it->second : -1;
}

std::vector<long long> LevelGraph::ComponentGenera() const
{
  std::vector<long long> euler(std::size_t(this->Components), 0);
  for (const auto& node : this->Nodes)
  {
    euler[std::size_t(node.Component)] += node.EulerCharacteristic;
  }
  for (const auto& edge : this->Edges)
  {
    euler[std::size_t(this->Nodes[std::size_t(edge.Lower)].Component)] -= edge.EulerCharacteristic;
  }
  std::vector<long long> genera(euler.size());
  for (std::size_t c = 0; c < euler.size(); ++c)
  {
    genera[c] = 1 - euler[c] / 2;
  }
  return genera;
}

void LevelGraph::Adjacency(
  std::vector<std::vector<int>>& up, std::vector<std::vector<int>>& down) const
{
  up.assign(this->Nodes.size(), {});
  down.assign(this->Nodes.size(), {});
  for (std::size_t e = 0; e < this->Edges.size(); ++e)
  {
    up[std::size_t(this->Edges[e].Lower)].push_back(int(e));
    down[std::size_t(this->Edges[e].Upper)].push_back(int(e));
  }
}

} // namespace dig
