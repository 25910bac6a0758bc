// SPDX-License-Identifier: BSD-3-Clause
#include "digMeshTopology.h"

#include "digDisjointSets.h"
#include "digFixedChunks.h"
#include "digTriangleSoup.h"
#include "digVoxelTopology.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>
#include <vector>

namespace dig
{
namespace
{

constexpr std::uint32_t Unset = std::numeric_limits<std::uint32_t>::max();

std::uint64_t Bits(double c)
{
  c = c == 0.0 ? 0.0 : c; // -0.0 welds with 0.0
  std::uint64_t bits;
  std::memcpy(&bits, &c, sizeof(bits));
  return bits;
}

/// Mesh-sized scratch (a million triangles take tens of MB): huge-page buffers (digMemory.h),
/// which on virtual machines fault in many times faster than the default heap's pages.
template <typename T>
using MeshBuffer = std::vector<T, BufferAllocator<T>>;

/// Points per chunk of the parallel passes over points and vertices.
constexpr std::size_t PointChunk = 1 << 14;

bool SameBits(const Point3& p, const std::array<std::uint64_t, 3>& key)
{
  return Bits(p[0]) == key[0] && Bits(p[1]) == key[1] && Bits(p[2]) == key[2];
}

/// Welded id of every point: points with bit-identical coordinates share one, and the ids are
/// 0 .. count - 1. Points that no triangle uses get ids too (they have no faces, so they are
/// not counted as vertices). In parallel: each point claims a slot of an open-addressing table
/// on its coordinates' bit patterns with a compare-and-swap, or finds the equal point that
/// claimed it; the claiming points (one per class) are then numbered in index order. Which
/// point of a class claims its slot depends on the threads, and so does the numbering; no
/// result of Compute depends on the numbering.
MeshBuffer<std::uint32_t> WeldPoints(const TriangleSoup& soup, std::uint32_t& count)
{
  const std::size_t n = soup.Points.size();
  std::size_t capacity = 16;
  while (capacity < 2 * n)
  {
    capacity *= 2;
  }
  // 1 + the index of the slot's claiming point; 0 for a free slot (zero-initialised).
  MeshBuffer<std::atomic<std::uint32_t>> slots(capacity);
  MeshBuffer<std::uint32_t> claimer(n); // the point that claimed each point's slot
  ForEachFixedChunk(n, PointChunk, [&](std::size_t, std::size_t first, std::size_t last) {
    for (std::size_t i = first; i < last; ++i)
    {
      const Point3& p = soup.Points[i];
      const std::array<std::uint64_t, 3> key{ { Bits(p[0]), Bits(p[1]), Bits(p[2]) } };
      std::uint64_t hash = key[0] * 0x9E3779B97F4A7C15ull;
      hash = (hash ^ (hash >> 29) ^ key[1]) * 0xBF58476D1CE4E5B9ull;
      hash = (hash ^ (hash >> 31) ^ key[2]) * 0x94D049BB133111EBull;
      hash ^= hash >> 32;
      for (std::size_t s = hash & (capacity - 1);; s = (s + 1) & (capacity - 1))
      {
        std::uint32_t claimed = slots[s].load(std::memory_order_acquire);
        if (claimed == 0 &&
          slots[s].compare_exchange_strong(
            claimed, std::uint32_t(i + 1), std::memory_order_acq_rel))
        {
          claimer[i] = std::uint32_t(i);
          break;
        }
        // The slot is taken (claimed now holds by whom): the same point, or probe on.
        if (SameBits(soup.Points[claimed - 1], key))
        {
          claimer[i] = claimed - 1;
          break;
        }
      }
    }
  });

  // Claiming points numbered in index order.
  const std::vector<std::size_t> chunkStart =
    FixedChunkOffsets(n, PointChunk, [&](std::size_t i) { return claimer[i] == i; });
  count = std::uint32_t(chunkStart.back());
  MeshBuffer<std::uint32_t> welded(n);
  ForEachFixedChunk(n, PointChunk, [&](std::size_t chunk, std::size_t first, std::size_t last) {
    std::uint32_t id = std::uint32_t(chunkStart[chunk]);
    for (std::size_t i = first; i < last; ++i)
    {
      if (claimer[i] == i)
      {
        welded[i] = id++;
      }
    }
  });
  ForEachFixedChunk(n, PointChunk, [&](std::size_t, std::size_t first, std::size_t last) {
    for (std::size_t i = first; i < last; ++i)
    {
      if (claimer[i] != i)
      {
        welded[i] = welded[claimer[i]]; // a claiming point's id, set by the pass before
      }
    }
  });
  return welded;
}

/// A face at a vertex v: its other two vertices in the face's order (v, Next, Previous). The
/// face itself is not kept (a third less memory to fill): only the orientation search needs
/// it, and it lists the corners' faces apart, in the same order (faceOfCorner in Compute).
struct Corner
{
  std::uint32_t Next;
  std::uint32_t Previous;
};

/// True when the star is one closed fan of consistently oriented faces: walking from a face to
/// the one whose Previous is its Next visits every face once and comes back, with one
/// candidate at every step. Then every neighbor is the Next of one face and the Previous of
/// another (its edge has two faces, traversed both ways), and the star has one fan. This is the
/// star of almost every vertex of a valid mesh, checked here without sorting.
bool IsOrientedClosedFan(const Corner* corners, std::uint32_t degree)
{
  if (degree < 3 || degree > 32) // larger stars take the sorting path
  {
    return false;
  }
  std::uint32_t corner = 0;
  for (std::uint32_t step = 0; step < degree; ++step)
  {
    const std::uint32_t next = corners[corner].Next;
    std::uint32_t found = degree, candidates = 0;
    for (std::uint32_t c = 0; c < degree; ++c)
    {
      const bool match = corners[c].Previous == next;
      candidates += match ? 1 : 0;
      found = match ? c : found;
    }
    // One candidate, and back at the first face exactly at the last step.
    if (candidates != 1 || (found == 0) != (step + 1 == degree))
    {
      return false;
    }
    corner = found;
  }
  return true;
}

/// What one vertex's star tells: its edges to higher vertices, its fans, the orientation
/// constraints of its two-face edges. Scratch buffers are kept between vertices.
class StarScan
{
public:
  /// Neighbor uses of the star: (neighbor << 32) | (corner << 1) | (1 when the face runs from
  /// v to the neighbor), sorted, so that the uses of one edge are adjacent.
  void Sort(const Corner* corners, std::uint32_t degree)
  {
    this->Uses.resize(2 * std::size_t(degree));
    for (std::uint32_t c = 0; c < degree; ++c)
    {
      this->Uses[2 * c] = (std::uint64_t(corners[c].Next) << 32) | (std::uint64_t(c) << 1) | 1u;
      this->Uses[2 * c + 1] = (std::uint64_t(corners[c].Previous) << 32) | (std::uint64_t(c) << 1);
    }
    if (this->Uses.size() <= 24)
    {
      // Insertion sort: a typical star has six faces.
      for (std::size_t i = 1; i < this->Uses.size(); ++i)
      {
        const std::uint64_t value = this->Uses[i];
        std::size_t j = i;
        for (; j > 0 && this->Uses[j - 1] > value; --j)
        {
          this->Uses[j] = this->Uses[j - 1];
        }
        this->Uses[j] = value;
      }
    }
    else
    {
      std::sort(this->Uses.begin(), this->Uses.end());
    }
  }

  /// Calls edge(neighbor, first use, use count) once per edge of the star.
  template <typename EdgeFunction>
  void ForEachEdge(EdgeFunction&& edge) const
  {
    for (std::size_t u = 0; u < this->Uses.size();)
    {
      std::size_t last = u + 1;
      while (last < this->Uses.size() && (this->Uses[last] >> 32) == (this->Uses[u] >> 32))
      {
        ++last;
      }
      edge(std::uint32_t(this->Uses[u] >> 32), u, last - u);
      u = last;
    }
  }

  static std::uint32_t CornerOf(std::uint64_t use) { return std::uint32_t(use & 0xFFFFFFFFu) >> 1; }
  static bool RunsOut(std::uint64_t use) { return (use & 1u) != 0; }

  /// Fans of the star: its faces joined through its two-face edges.
  std::uint32_t CountFans(std::uint32_t degree)
  {
    this->Fans.Reset(degree);
    std::uint32_t fans = degree;
    this->ForEachEdge([&](std::uint32_t, std::size_t first, std::size_t count) {
      if (count == 2 &&
        this->Fans.Unite(CornerOf(this->Uses[first]), CornerOf(this->Uses[first + 1])))
      {
        --fans;
      }
    });
    return fans;
  }

  std::vector<std::uint64_t> Uses;

private:
  DisjointSets Fans{ 0 };
};

/// Union-find of faces with the parity of each face's orientation relative to its root.
class OrientationSets
{
public:
  explicit OrientationSets(std::size_t n)
    : Parent(n)
    , Parity(n, 0)
  {
    for (std::size_t f = 0; f < n; ++f)
    {
      this->Parent[f] = std::uint32_t(f);
    }
  }

  /// Records that faces a and b are oriented alike (flip 0) or oppositely (flip 1); false when
  /// that contradicts what is known.
  bool Relate(std::uint32_t a, std::uint32_t b, std::uint8_t flip)
  {
    std::uint8_t pa, pb;
    const std::uint32_t ra = this->Find(a, pa), rb = this->Find(b, pb);
    if (ra == rb)
    {
      return (pa ^ pb) == flip;
    }
    this->Parent[std::max(ra, rb)] = std::min(ra, rb);
    this->Parity[std::max(ra, rb)] = std::uint8_t(pa ^ pb ^ flip);
    return true;
  }

private:
  std::uint32_t Find(std::uint32_t f, std::uint8_t& parity)
  {
    std::uint32_t root = f;
    parity = 0;
    while (this->Parent[root] != root)
    {
      parity ^= this->Parity[root];
      root = this->Parent[root];
    }
    // Path compression: every face on the path points at the root with its own parity.
    std::uint8_t remaining = parity;
    while (this->Parent[f] != f)
    {
      const std::uint32_t up = this->Parent[f];
      const std::uint8_t own = this->Parity[f];
      this->Parent[f] = root;
      this->Parity[f] = remaining;
      remaining ^= own;
      f = up;
    }
    return root;
  }

  MeshBuffer<std::uint32_t> Parent;
  MeshBuffer<std::uint8_t> Parity;
};

/// Union-find that threads may unite in at the same time: larger roots link to smaller ones
/// with a compare-and-swap, so, as in DisjointSets, a set's root is its lowest index, and the
/// parent of an element is never above it (no cycle whatever the interleaving).
class ConcurrentDisjointSets
{
public:
  explicit ConcurrentDisjointSets(std::size_t n)
    : Parents(n)
  {
    ForEachFixedChunk(n, PointChunk, [this](std::size_t, std::size_t first, std::size_t last) {
      for (std::size_t i = first; i < last; ++i)
      {
        this->Parents[i].store(std::uint32_t(i), std::memory_order_relaxed);
      }
    });
  }
  std::uint32_t Find(std::uint32_t x)
  {
    for (;;)
    {
      std::uint32_t parent = this->Parents[x].load(std::memory_order_relaxed);
      if (parent == x)
      {
        return x;
      }
      const std::uint32_t grandparent = this->Parents[parent].load(std::memory_order_relaxed);
      if (grandparent != parent) // path halving; another thread may have moved it on already
      {
        this->Parents[x].compare_exchange_weak(parent, grandparent, std::memory_order_relaxed);
      }
      x = grandparent;
    }
  }
  void Unite(std::uint32_t a, std::uint32_t b)
  {
    for (;;)
    {
      a = this->Find(a);
      b = this->Find(b);
      if (a == b)
      {
        return;
      }
      if (a < b)
      {
        std::swap(a, b);
      }
      std::uint32_t root = a; // fails when a stopped being a root meanwhile: find again
      if (this->Parents[a].compare_exchange_strong(root, b, std::memory_order_relaxed))
      {
        return;
      }
    }
  }

private:
  MeshBuffer<std::atomic<std::uint32_t>> Parents;
};

} // namespace

MeshTopologyResult MeshTopology::Compute(
  const TriangleSoup& soup, std::vector<std::int32_t>* componentOfTriangle)
{
  MeshTopologyResult result;
  if (soup.Points.size() >= Unset || 3 * soup.Triangles.size() >= Unset)
  {
    result.Note = "mesh too large for the topology count";
    if (componentOfTriangle)
    {
      componentOfTriangle->assign(soup.Triangles.size(), -1);
    }
    return result;
  }
  std::uint32_t vertexCount = 0;
  const MeshBuffer<std::uint32_t> welded = WeldPoints(soup, vertexCount);

  // Every triangle's welded vertices, indexed like the soup; a degenerate one (a repeated
  // welded vertex) is marked and takes no part in the rest. Every vertex's star (its corners)
  // is grouped by a counting sort: sequential, and a few ms per million faces.
  const std::size_t triangleCount = soup.Triangles.size();
  MeshBuffer<std::array<std::uint32_t, 3>> faces;
  faces.reserve(triangleCount);
  MeshBuffer<std::uint32_t> starStart(std::size_t(vertexCount) + 1, 0);
  for (const auto& t : soup.Triangles)
  {
    const std::array<std::uint32_t, 3> f{ { welded[std::size_t(t[0])], welded[std::size_t(t[1])],
      welded[std::size_t(t[2])] } };
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2])
    {
      ++result.DegenerateFaces;
      faces.push_back({ { Unset, Unset, Unset } });
      continue;
    }
    faces.push_back(f);
    ++starStart[f[0] + 1];
    ++starStart[f[1] + 1];
    ++starStart[f[2] + 1];
  }
  auto isFace = [&faces](std::size_t t) { return faces[t][0] != Unset; };
  result.Faces = (long long)triangleCount - result.DegenerateFaces;
  for (std::size_t v = 0; v < vertexCount; ++v)
  {
    result.Vertices += starStart[v + 1] > 0 ? 1 : 0; // only vertices of non-degenerate faces
    starStart[v + 1] += starStart[v];
  }
  // Calls corner(slot, next, previous, face) for every corner, slot being its place in its
  // vertex's star; the same order on every call.
  auto forEachCornerSlot = [&](auto&& corner) {
    MeshBuffer<std::uint32_t> next(starStart.begin(), starStart.end() - 1);
    for (std::uint32_t face = 0; face < triangleCount; ++face)
    {
      if (!isFace(face))
      {
        continue;
      }
      const auto& f = faces[face];
      corner(next[f[0]]++, f[1], f[2], face);
      corner(next[f[1]]++, f[2], f[0], face);
      corner(next[f[2]]++, f[0], f[1], face);
    }
  };
  MeshBuffer<Corner> corners(starStart.back());
  forEachCornerSlot(
    [&corners](std::uint32_t slot, std::uint32_t next, std::uint32_t previous, std::uint32_t) {
      corners[slot] = Corner{ next, previous };
    });

  // One parallel pass over the stars: edges (counted at their lower vertex), fans, components
  // (vertices joined through edges) and whether every two-face edge is traversed both ways.
  // Each chunk of vertices counts apart; the counts are summed after.
  struct StarCounts
  {
    long long Edges = 0;
    long long BoundaryEdges = 0;
    long long NonManifoldEdges = 0;
    long long NonManifoldVertices = 0;
    bool Oriented = true;
  };
  std::vector<StarCounts> chunkCounts(FixedChunkCount(vertexCount, PointChunk));
  ConcurrentDisjointSets vertexSets(vertexCount);
  MeshBuffer<std::uint32_t> higherEdges(vertexCount, 0); // edges counted at each vertex
  ForEachFixedChunk(vertexCount, PointChunk,
    [&](std::size_t chunk, std::size_t firstVertex, std::size_t lastVertex) {
      StarCounts& counts = chunkCounts[chunk];
      StarScan star;
      for (std::uint32_t v = std::uint32_t(firstVertex); v < lastVertex; ++v)
      {
        const std::uint32_t degree = starStart[v + 1] - starStart[v];
        if (degree == 0)
        {
          continue;
        }
        const Corner* starCorners = corners.data() + starStart[v];
        if (IsOrientedClosedFan(starCorners, degree))
        {
          for (std::uint32_t c = 0; c < degree; ++c)
          {
            const std::uint32_t neighbor = starCorners[c].Next;
            if (neighbor > v)
            {
              ++higherEdges[v];
              vertexSets.Unite(v, neighbor);
            }
          }
          counts.Edges += higherEdges[v];
          continue;
        }
        star.Sort(starCorners, degree);
        star.ForEachEdge([&](std::uint32_t neighbor, std::size_t first, std::size_t count) {
          if (count == 2)
          {
            counts.Oriented = counts.Oriented &&
              StarScan::RunsOut(star.Uses[first]) != StarScan::RunsOut(star.Uses[first + 1]);
          }
          if (neighbor < v)
          {
            return;
          }
          ++counts.Edges;
          ++higherEdges[v];
          counts.BoundaryEdges += count == 1 ? 1 : 0;
          counts.NonManifoldEdges += count > 2 ? 1 : 0;
          vertexSets.Unite(v, neighbor);
        });
        counts.NonManifoldVertices += star.CountFans(degree) > 1 ? 1 : 0;
      }
    });
  bool oriented = true;
  for (const StarCounts& counts : chunkCounts)
  {
    result.Edges += counts.Edges;
    result.BoundaryEdges += counts.BoundaryEdges;
    result.NonManifoldEdges += counts.NonManifoldEdges;
    result.NonManifoldVertices += counts.NonManifoldVertices;
    oriented = oriented && counts.Oriented;
  }
  result.IsManifold = result.NonManifoldEdges == 0 && result.NonManifoldVertices == 0;

  // Orientability, when the faces are not oriented already: faces related through the
  // two-face edges, alike when they traverse the edge both ways.
  bool orientable = true;
  if (result.IsManifold && !oriented)
  {
    MeshBuffer<std::uint32_t> faceOfCorner(corners.size());
    forEachCornerSlot([&faceOfCorner](std::uint32_t slot, std::uint32_t, std::uint32_t,
                        std::uint32_t face) { faceOfCorner[slot] = face; });
    OrientationSets orientations(triangleCount);
    StarScan star;
    for (std::uint32_t v = 0; v < vertexCount && orientable; ++v)
    {
      const Corner* starCorners = corners.data() + starStart[v];
      const std::uint32_t* starFaces = faceOfCorner.data() + starStart[v];
      star.Sort(starCorners, starStart[v + 1] - starStart[v]);
      star.ForEachEdge([&](std::uint32_t neighbor, std::size_t first, std::size_t count) {
        if (count != 2 || neighbor < v)
        {
          return;
        }
        const std::uint64_t a = star.Uses[first], b = star.Uses[first + 1];
        const std::uint8_t flip = StarScan::RunsOut(a) == StarScan::RunsOut(b) ? 1 : 0;
        orientable = orientations.Relate(
                       starFaces[StarScan::CornerOf(a)], starFaces[StarScan::CornerOf(b)], flip) &&
          orientable;
      });
    }
  }

  // Components, numbered in order of their first face when the caller asks for each face's
  // (then a pass over the faces), else in order of their first vertex. Per component
  // V - E + F for its genus, summed over its vertices as 3 chi: each vertex brings 3, less 3
  // per edge counted at it, plus its degree (every face is in three stars).
  MeshBuffer<std::uint32_t> componentOfRoot(vertexCount, Unset);
  std::vector<long long> componentTripleChi;
  auto componentOf = [&](std::uint32_t v) {
    std::uint32_t& index = componentOfRoot[vertexSets.Find(v)];
    if (index == Unset)
    {
      index = std::uint32_t(componentTripleChi.size());
      componentTripleChi.push_back(0);
    }
    return index;
  };
  if (componentOfTriangle)
  {
    componentOfTriangle->assign(triangleCount, -1);
    for (std::size_t t = 0; t < triangleCount; ++t)
    {
      if (isFace(t))
      {
        (*componentOfTriangle)[t] = std::int32_t(componentOf(faces[t][0]));
      }
    }
  }
  for (std::uint32_t v = 0; v < vertexCount; ++v)
  {
    const std::uint32_t degree = starStart[v + 1] - starStart[v];
    if (degree > 0)
    {
      componentTripleChi[componentOf(v)] += 3 - 3 * (long long)higherEdges[v] + degree;
    }
  }
  result.Components = (long long)componentTripleChi.size();

  result.EulerCharacteristic = result.Vertices - result.Edges + result.Faces;
  result.IsClosed = result.Faces > 0 && result.BoundaryEdges == 0;
  result.IsOrientable = result.IsManifold && orientable;
  result.IsOriented = result.IsOrientable && oriented;

  std::ostringstream note;
  if (result.Faces == 0)
  {
    note << "the mesh has no faces";
  }
  else if (!result.IsManifold)
  {
    note << "the mesh is not manifold: " << result.NonManifoldEdges
         << " edges shared by three or more faces, " << result.NonManifoldVertices
         << " vertices where separate fans meet";
  }
  else if (!result.IsClosed)
  {
    note << "the mesh is open: " << result.BoundaryEdges << " boundary edges";
  }
  else if (!result.IsOrientable)
  {
    note << "the mesh is not orientable";
  }
  else
  {
    long long genus = 0;
    bool even = true;
    for (long long tripleChi : componentTripleChi)
    {
      const long long chi = tripleChi / 3; // whole: a component's degrees sum to 3 F
      even = even && (2 - chi) % 2 == 0 && chi <= 2;
      genus += (2 - chi) / 2;
    }
    if (even)
    {
      result.Genus = genus;
      note << "closed orientable mesh, " << result.Components << " component"
           << (result.Components == 1 ? "" : "s");
      if (!result.IsOriented)
      {
        note << " (faces not consistently oriented)";
      }
    }
    else
    {
      note << "a component has an impossible Euler characteristic";
    }
  }
  if (result.DegenerateFaces > 0)
  {
    note << "; " << result.DegenerateFaces << " faces with a repeated vertex left out";
  }
  result.Note = note.str();
  return result;
}

TopologyComparison MeshTopology::Compare(
  const MeshTopologyResult& mesh, const VoxelTopologyResult& voxels)
{
  TopologyComparison comparison;
  if (!mesh.HasGenus())
  {
    comparison.Preserved = -1;
    comparison.Note = "unknown: " + mesh.Note;
    return comparison;
  }
  std::ostringstream differences;
  auto check = [&differences](const char* name, long long got, long long expected) {
    if (got != expected)
    {
      differences << (differences.tellp() > 0 ? ", " : "") << name << " " << got
                  << " where the mesh gives " << expected;
    }
  };
  check("B0", voxels.B0, mesh.ExpectedB0());
  check("B1", voxels.B1, mesh.ExpectedB1());
  check("B2", voxels.B2, mesh.ExpectedB2());
  check("chi", voxels.EulerCharacteristic, mesh.ExpectedEulerCharacteristic());
  comparison.Preserved = differences.tellp() > 0 ? 0 : 1;
  comparison.Note = comparison.Preserved ? "voxel set has the mesh's topology" : differences.str();
  return comparison;
}

} // namespace dig
