// SPDX-License-Identifier: BSD-3-Clause
#include "digMeshTopology.h"

#include "digDisjointSets.h"
#include "digTriangleSoup.h"
#include "digVoxelTopology.h"

#include <algorithm>
#include <array>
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

/// Welded id of every point that a triangle uses (Unset for the others): open addressing on
/// the coordinates' bit patterns.
std::vector<std::uint32_t> WeldPoints(const TriangleSoup& soup, std::uint32_t& count)
{
  const std::size_t n = soup.Points.size();
  std::vector<std::uint8_t> used(n, 0);
  for (const auto& t : soup.Triangles)
  {
    for (std::int64_t id : t)
    {
      used[std::size_t(id)] = 1;
    }
  }
  std::size_t capacity = 16;
  while (capacity < 2 * n)
  {
    capacity *= 2;
  }
  std::vector<std::uint32_t> slots(capacity, Unset); // point index of the slot's first point
  std::vector<std::uint32_t> welded(n, Unset);
  count = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    if (!used[i])
    {
      continue;
    }
    const Point3& p = soup.Points[i];
    const std::array<std::uint64_t, 3> key{ { Bits(p[0]), Bits(p[1]), Bits(p[2]) } };
    std::uint64_t hash = key[0] * 0x9E3779B97F4A7C15ull;
    hash = (hash ^ (hash >> 29) ^ key[1]) * 0xBF58476D1CE4E5B9ull;
    hash = (hash ^ (hash >> 31) ^ key[2]) * 0x94D049BB133111EBull;
    hash ^= hash >> 32;
    for (std::size_t s = hash & (capacity - 1);; s = (s + 1) & (capacity - 1))
    {
      if (slots[s] == Unset)
      {
        slots[s] = std::uint32_t(i);
        welded[i] = count++;
        break;
      }
      const Point3& q = soup.Points[slots[s]];
      if (Bits(q[0]) == key[0] && Bits(q[1]) == key[1] && Bits(q[2]) == key[2])
      {
        welded[i] = welded[slots[s]];
        break;
      }
    }
  }
  return welded;
}

/// One use of an edge by a face: the edge's other (higher) vertex, the face, and whether the
/// face runs from the lower vertex to the higher.
struct EdgeUse
{
  std::uint32_t High;
  std::uint32_t Face;
  std::uint8_t Corner; ///< position (0..2) of the lower vertex in the face
  bool Forward;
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
  const std::vector<std::uint32_t> welded = WeldPoints(soup, vertexCount);

  // Faces with three distinct welded vertices.
  std::vector<std::array<std::uint32_t, 3>> faces;
  std::vector<std::uint32_t> triangleOfFace;
  faces.reserve(soup.Triangles.size());
  triangleOfFace.reserve(soup.Triangles.size());
  for (const auto& t : soup.Triangles)
  {
    const std::array<std::uint32_t, 3> f{ { welded[std::size_t(t[0])], welded[std::size_t(t[1])],
      welded[std::size_t(t[2])] } };
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2])
    {
      ++result.DegenerateFaces;
      continue;
    }
    triangleOfFace.push_back(std::uint32_t(&t - soup.Triangles.data()));
    faces.push_back(f);
  }
  result.Faces = (long long)faces.size();
  // Only the vertices of non-degenerate faces count.
  std::vector<std::uint8_t> usedVertex(vertexCount, 0);
  for (const auto& f : faces)
  {
    usedVertex[f[0]] = usedVertex[f[1]] = usedVertex[f[2]] = 1;
  }
  result.Vertices = std::count(usedVertex.begin(), usedVertex.end(), std::uint8_t(1));

  // Edge uses grouped by their lower vertex (a counting sort), then by the higher one.
  std::vector<std::uint32_t> start(std::size_t(vertexCount) + 1, 0);
  for (const auto& f : faces)
  {
    for (int k = 0; k < 3; ++k)
    {
      ++start[std::min(f[k], f[(k + 1) % 3]) + 1];
    }
  }
  for (std::size_t v = 0; v < vertexCount; ++v)
  {
    start[v + 1] += start[v];
  }
  std::vector<EdgeUse> uses(start.back());
  {
    std::vector<std::uint32_t> next(start.begin(), start.end() - 1);
    for (std::uint32_t face = 0; face < faces.size(); ++face)
    {
      const auto& f = faces[face];
      for (int k = 0; k < 3; ++k)
      {
        const std::uint32_t from = f[k], to = f[(k + 1) % 3];
        const bool forward = from < to;
        const std::uint32_t low = forward ? from : to;
        uses[next[low]++] =
          EdgeUse{ forward ? to : from, face, std::uint8_t(forward ? k : (k + 1) % 3), forward };
      }
    }
  }

  // Corners (face, vertex) of one fan are joined through the two-face edges at the vertex;
  // faces through every edge (components); face orientations through the two-face edges.
  DisjointSets corners(3 * faces.size());
  DisjointSets components(faces.size());
  // Orientation parity of every face relative to its set's root: union-find with parity.
  std::vector<std::uint32_t> parent(faces.size());
  std::vector<std::uint8_t> parity(faces.size(), 0);
  for (std::uint32_t f = 0; f < faces.size(); ++f)
  {
    parent[f] = f;
  }
  auto findParity = [&](std::uint32_t f, std::uint8_t& p) {
    std::uint32_t root = f;
    p = 0;
    while (parent[root] != root)
    {
      p ^= parity[root];
      root = parent[root];
    }
    // Path compression: every face on the path points at the root with its own parity.
    std::uint8_t remaining = p;
    while (parent[f] != f)
    {
      const std::uint32_t up = parent[f];
      const std::uint8_t own = parity[f];
      parent[f] = root;
      parity[f] = remaining;
      remaining ^= own;
      f = up;
    }
    return root;
  };
  bool orientable = true, oriented = true;
  auto cornerOf = [&faces](std::uint32_t face, std::uint32_t vertex) {
    const auto& f = faces[face];
    return 3 * face + (f[0] == vertex ? 0u : (f[1] == vertex ? 1u : 2u));
  };
  for (std::uint32_t low = 0; low < vertexCount; ++low)
  {
    EdgeUse* begin = uses.data() + start[low];
    EdgeUse* end = uses.data() + start[low + 1];
    std::sort(begin, end, [](const EdgeUse& a, const EdgeUse& b) {
      return a.High != b.High ? a.High < b.High : a.Face < b.Face;
    });
    for (EdgeUse* e = begin; e != end;)
    {
      EdgeUse* last = e;
      while (last != end && last->High == e->High)
      {
        ++last;
      }
      const long long count = last - e;
      ++result.Edges;
      if (count == 1)
      {
        ++result.BoundaryEdges;
      }
      else if (count > 2)
      {
        ++result.NonManifoldEdges;
      }
      else
      {
        const EdgeUse& a = e[0];
        const EdgeUse& b = e[1];
        corners.Unite(cornerOf(a.Face, low), cornerOf(b.Face, low));
        corners.Unite(cornerOf(a.Face, a.High), cornerOf(b.Face, a.High));
        // Consistent orientations traverse the edge in opposite directions.
        const std::uint8_t flip = a.Forward == b.Forward ? 1 : 0;
        oriented = oriented && flip == 0;
        std::uint8_t pa, pb;
        const std::uint32_t ra = findParity(a.Face, pa), rb = findParity(b.Face, pb);
        if (ra == rb)
        {
          orientable = orientable && ((pa ^ pb) == flip);
        }
        else
        {
          parent[std::max(ra, rb)] = std::min(ra, rb);
          parity[std::max(ra, rb)] = std::uint8_t(pa ^ pb ^ flip);
        }
      }
      e = last;
    }
  }

  // Fans per vertex: corner sets whose root is the corner itself.
  std::vector<std::uint32_t> fans(vertexCount, 0);
  for (std::uint32_t c = 0; c < corners.Size(); ++c)
  {
    if (corners.IsRoot(c))
    {
      ++fans[faces[c / 3][c % 3]];
    }
  }
  for (std::uint32_t v = 0; v < vertexCount; ++v)
  {
    result.NonManifoldVertices += fans[v] > 1 ? 1 : 0;
  }

  // Components join faces through shared vertices as well (a vertex where fans meet).
  {
    std::vector<std::uint32_t> firstFace(vertexCount, Unset);
    for (std::uint32_t f = 0; f < faces.size(); ++f)
    {
      for (std::uint32_t v : faces[f])
      {
        if (firstFace[v] == Unset)
        {
          firstFace[v] = f;
        }
        else
        {
          components.Unite(firstFace[v], f);
        }
      }
    }
  }

  // Per component: V, E, F for its genus.
  std::vector<std::uint32_t> componentOfFace(faces.size());
  std::vector<std::uint32_t> componentIndex(faces.size(), Unset);
  for (std::uint32_t f = 0; f < faces.size(); ++f)
  {
    std::uint32_t& index = componentIndex[components.Find(f)];
    if (index == Unset)
    {
      index = std::uint32_t(result.Components++);
    }
    componentOfFace[f] = index;
  }
  if (componentOfTriangle)
  {
    componentOfTriangle->assign(soup.Triangles.size(), -1);
    for (std::uint32_t f = 0; f < faces.size(); ++f)
    {
      (*componentOfTriangle)[triangleOfFace[f]] = std::int32_t(componentOfFace[f]);
    }
  }
  std::vector<long long> componentChi(std::size_t(result.Components), 0);
  std::vector<std::uint32_t> componentOfVertex(vertexCount, Unset);
  for (std::uint32_t f = 0; f < faces.size(); ++f)
  {
    componentChi[componentOfFace[f]] += 1;
    for (std::uint32_t v : faces[f])
    {
      if (componentOfVertex[v] == Unset)
      {
        componentOfVertex[v] = componentOfFace[f];
        componentChi[componentOfFace[f]] += 1;
      }
    }
  }
  for (std::uint32_t low = 0; low < vertexCount; ++low)
  {
    for (std::uint32_t u = start[low]; u < start[low + 1]; ++u)
    {
      if (u == start[low] || uses[u].High != uses[u - 1].High)
      {
        componentChi[componentOfFace[uses[u].Face]] -= 1;
      }
    }
  }

  result.EulerCharacteristic = result.Vertices - result.Edges + result.Faces;
  result.IsClosed = result.Faces > 0 && result.BoundaryEdges == 0;
  result.IsManifold = result.NonManifoldEdges == 0 && result.NonManifoldVertices == 0;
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
    for (long long chi : componentChi)
    {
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
      differences << (differences.tellp() > 0 ? ", " : "") << name << " " << got << " where the mesh gives "
                  << expected;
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
