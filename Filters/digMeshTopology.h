// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digMeshTopology.h
 * @brief The topology of the input mesh itself: what the voxel set should have.
 *
 * Computed on the triangle soup (the polygons already triangulated, which keeps V - E + F):
 * - Points with bit-identical scaled coordinates are welded (an STL file repeats every point
 *   once per triangle); only points that some triangle uses count as vertices.
 * - A triangle whose welded vertices are not three distinct points is combinatorially
 *   degenerate: it is counted apart and takes no part in the rest. A zero-area triangle with
 *   three distinct vertices (collinear points) is a face like any other.
 * - Edges are the distinct welded vertex pairs of the faces. An edge used by one face is a
 *   boundary edge, by three or more a non-manifold edge. A vertex is non-manifold when its faces
 *   form more than one fan (faces joined through the two-face edges at the vertex).
 * - Components: faces joined through shared vertices. For a closed (no boundary edge), manifold
 *   (no non-manifold edge or vertex), orientable mesh, every component is a closed surface of
 *   genus (2 - chi_c) / 2, and Genus is their sum.
 *
 * A closed, manifold, orientable mesh embedded in R^3 (no self-intersections; that is not
 * checked here) bounds Components + 1 regions, and a voxel set with its topology has
 * B0 = B2 = Components, B1 = 2 Genus, chi = 2 Components - 2 Genus (Expected*).
 */
#ifndef digMeshTopology_h
#define digMeshTopology_h

#include "DIGFiltersModule.h"

#include <cstdint>
#include <string>
#include <vector>

namespace dig
{

struct TriangleSoup;
struct VoxelTopologyResult;

struct MeshTopologyResult
{
  long long Vertices = 0; ///< welded points used by the faces
  long long Edges = 0;
  long long Faces = 0;               ///< triangles with three distinct welded vertices
  long long DegenerateFaces = 0;     ///< triangles with a repeated welded vertex (not in Faces)
  long long EulerCharacteristic = 0; ///< Vertices - Edges + Faces
  long long Components = 0;
  long long BoundaryEdges = 0;
  long long NonManifoldEdges = 0;
  long long NonManifoldVertices = 0;
  bool IsClosed = false;     ///< no boundary edge (and at least one face)
  bool IsManifold = false;   ///< no non-manifold edge or vertex
  bool IsOrientable = false; ///< the faces of every component can be oriented consistently
  bool IsOriented = false;   ///< they are: every two-face edge is used once in each direction
  /// Sum of the components' genera when the mesh is closed, manifold and orientable; -1
  /// otherwise, with the reason in Note.
  long long Genus = -1;
  std::string Note;

  /// The genus (and so the voxel topology to expect) is defined.
  bool HasGenus() const { return this->Genus >= 0; }
  long long ExpectedB0() const { return this->Components; }
  long long ExpectedB1() const { return 2 * this->Genus; }
  long long ExpectedB2() const { return this->Components; }
  long long ExpectedEulerCharacteristic() const { return this->EulerCharacteristic; }
};

/// What comparing a voxel set's topology with its mesh's gives.
struct TopologyComparison
{
  /// 1: the voxel set has the mesh's B0, B1, B2 and chi; 0: it does not; -1: unknown (the mesh
  /// has no genus: open, non-manifold, non-orientable or empty).
  int Preserved = -1;
  std::string Note; ///< the numbers that differ, or why it is unknown
};

class DIGFILTERS_EXPORT MeshTopology
{
public:
  /// When `componentOfTriangle` is given it receives, per soup triangle, its component
  /// (0 .. Components - 1, in order of each component's first triangle), -1 for degenerate ones.
  static MeshTopologyResult Compute(
    const TriangleSoup& soup, std::vector<std::int32_t>* componentOfTriangle = nullptr);

  /// Compares the topology of a voxel set made from the mesh with the mesh's own.
  static TopologyComparison Compare(
    const MeshTopologyResult& mesh, const VoxelTopologyResult& voxels);
};

} // namespace dig

#endif
