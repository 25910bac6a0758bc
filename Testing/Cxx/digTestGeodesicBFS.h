// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digTestGeodesicBFS.h
 * @brief Test support for the GeodesicBFS tests: a brute-force BFS that shares nothing with the
 * code under test, the voxels of an image read straight from its arrays, and the checks of a
 * vtkGeodesicBFS output against them.
 */
#ifndef digTestGeodesicBFS_h
#define digTestGeodesicBFS_h

#include <vtkImageData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

class vtkGeodesicBFS;
class vtkIntArray;

namespace digtest
{
class MessageCapture;

using Coord = std::array<int, 3>;
using DistanceMap = std::map<Coord, int>;

// ---------------------------------------------------------------------------------------------
// The reference: a textbook BFS over a std::set of lattice coordinates. Its neighborhood is
// written out here (not dig::NeighborhoodOffsets) so that it shares nothing with the code under
// test.

/// The 6-, 18- or 26-neighbors of `c`.
std::vector<Coord> Neighbors(const Coord& c, int connectivity);

/// Distances from `seeds` over `domain` (the seeds outside it are ignored); the voxels beyond
/// `cutOff` (when non-negative) are not reached.
DistanceMap ReferenceBFS(const std::set<Coord>& domain, const std::vector<Coord>& seeds,
  int connectivity, int cutOff = -1);

int Chebyshev(int du, int dv);

// ---------------------------------------------------------------------------------------------
// The voxels of an image, read straight from its VoxelLabel array and extent (not through
// dig::ReadVoxelSet): lattice voxel (i, j, k) is cell (i, j, k) of the structured extent.
struct ImageVoxels
{
  std::vector<Coord> Coords;        ///< in cell order
  std::vector<vtkIdType> Cells;     ///< cell id of each
  std::vector<std::uint8_t> Labels; ///< VoxelLabel of each
  std::map<Coord, vtkIdType> CellOf;

  std::set<Coord> Domain(bool naiveOnly) const;
};

ImageVoxels ReadImageVoxels(vtkImageData* image);

/// A voxel image and what the tests check its outputs against: its voxels read straight from its
/// arrays, the domain of all of them and its scale factor.
struct VoxelImage
{
  explicit VoxelImage(vtkSmartPointer<vtkImageData> image);

  vtkSmartPointer<vtkImageData> Image;
  ImageVoxels Voxels;     ///< ReadImageVoxels(Image)
  std::set<Coord> Domain; ///< every voxel: Voxels.Domain(false)
  double Xi;              ///< the ScaleFactor field value
};

vtkIntArray* DistanceArray(vtkImageData* image);

/// NaiveVoxelize (Resolution) -> GracefulRepair, or NaiveVoxelize alone.
vtkSmartPointer<vtkImageData> Voxelize(vtkPolyData* mesh, int resolution, bool repair = true);

/// Runs vtkGeodesicBFS on `image` after `configure`; errors and warnings go to `capture`.
vtkSmartPointer<vtkImageData> RunBFS(vtkImageData* image,
  const std::function<void(vtkGeodesicBFS*)>& configure = {}, MessageCapture* capture = nullptr);

/// Checks GeodesicDistance of `output` against the reference distances on `voxels` (-1 where
/// the reference did not reach or the voxel is outside `domain`), and the field data.
void ExpectMatchesReference(vtkImageData* output, const ImageVoxels& voxels,
  const std::set<Coord>& domain, const DistanceMap& reference, const std::string& what);

/// The BFS invariants (Documentation/Design.md section 6) on an output, checked on the voxels
/// alone.
void ExpectBFSInvariants(vtkImageData* output, const ImageVoxels& voxels,
  const std::set<Coord>& domain, int connectivity, bool complete, const std::string& what);

/// The SeedVoxels field array of an output.
std::vector<Coord> SeedVoxelsOf(vtkImageData* output);

/// The voxel the filter must pick for a world seed: nearest centre (scaled space), ties to the
/// first in cell order; brute force over every domain voxel.
Coord NearestVoxelBruteForce(const ImageVoxels& voxels, const std::set<Coord>& domain,
  const double world[3], double xi, double* distanceOut = nullptr);

/// One vertex cell per point.
vtkSmartPointer<vtkPolyData> PointCloud(const std::vector<std::array<double, 3>>& points);

} // namespace digtest

#endif
