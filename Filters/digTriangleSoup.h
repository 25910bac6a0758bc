// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digTriangleSoup.h
 * @brief Triangles in scaled space, the input of every voxelization of the suite.
 *
 * The soup is built from a mesh by dig::BuildTriangleSoup (digMeshInput.h) or filled directly;
 * its voxels are collected by dig::CollectVoxels (digCollectVoxels.h).
 */
#ifndef digTriangleSoup_h
#define digTriangleSoup_h

#include "DIGFiltersModule.h"
#include "digMemory.h"
#include "digTriangleRaster.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace dig
{

/// A triangle mesh already multiplied by the scale factor xi (one voxel = one unit).
struct TriangleSoup
{
  // Mesh-sized (36 MB for a million triangles): huge-page buffers, like the grids'.
  std::vector<Point3, BufferAllocator<Point3>> Points;
  std::vector<std::array<std::int64_t, 3>, BufferAllocator<std::array<std::int64_t, 3>>> Triangles;

  std::size_t Size() const { return this->Triangles.size(); }
  CanonicalTriangle Triangle(std::size_t t) const
  {
    const auto& ids = this->Triangles[t];
    return CanonicalTriangle(this->Points[ids[0]], this->Points[ids[1]], this->Points[ids[2]]);
  }
};

/// A 64-bit fingerprint of the soup's scaled points and triangles: equal soups (the same mesh
/// at the same scale factor) give equal fingerprints, so a voxel set can name the mesh it came
/// from without being re-voxelized to check it.
DIGFILTERS_EXPORT std::uint64_t Fingerprint(const TriangleSoup& soup);

} // namespace dig

#endif
