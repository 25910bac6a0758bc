// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digObjectSurface.h
 * @brief The surface voxels of an object given as a volume (a segmentation, a thresholded scan,
 * a simulation mask), as a voxel set of the suite, and the topology of the solid object itself.
 *
 * The object O is the set of voxels of a scalar volume that a selection accepts: a threshold
 * range (Lower <= value <= Upper) or one label value. Its surface S is the set of object voxels
 * that are 6-adjacent to the background (a voxel outside the volume is background). For a
 * half-space with normal (a, b, c), |a| the largest, S is the naive plane of that normal, the
 * model the rest of the suite works in; every surface voxel gets VoxelLabel 1, TriangleId -1
 * (there is no mesh) and as FunctionalAxis the axis of the largest component of the mask's
 * gradient (3-D Sobel weights over the 26 neighbors; ties to the lowest axis; a zero gradient,
 * as on a one-voxel sheet, falls back to the axis with the most background face neighbors).
 *
 * Adjacency. The solid is read, like every voxel set of the suite (digVoxelTopology.h), as the
 * union of its closed unit cubes: 26-adjacency for the object, 6-adjacency for the background.
 * The surface is measured the same way (it is what GeodesicBFS and DIGExtract walk with
 * 26-paths), so that both sides of the relation below use one pair. SolidB0 counts
 * 26-components, SolidB2 the bounded 6-components of the background (cavities) and
 * SolidB1 = SolidB0 + SolidB2 - chi the tunnels; two balls that touch at one cube corner are one
 * component.
 *
 * The relation the tests check. When the boundary of a solid M in R^3 is a union of closed
 * surfaces, every boundary surface separates space, so there is one boundary surface per
 * component of M and per cavity, and chi(boundary) = 2 chi(M); with chi of a genus-g surface
 * 2 - 2g that gives: surface components B0(S) = B0(O) + B2(O), total genus of the surface
 * B1(S) / 2 = B1(O) (the tunnels), and chi(S) = 2 chi(O). ClassifyShell checks it on the counts:
 * - IsSeparating (of the surface row) is 1 when S is a union of closed shells
 *   (B0(S) = B2(S), B1(S) even), one per component and cavity of the solid
 *   (B0(S) = B0(O) + B2(O)), and chi(S) = 2 chi(O). Then the surface's genus B1(S) / 2 equals
 *   SolidB1 (the two conditions and chi = 2 B0 - 2 genus give it) and Genus is given; otherwise
 *   Genus is -1 and GenusNote says which condition failed. The solid's own numbers are exact in
 *   every case.
 * - ThinVoxels: surface voxels with no interior voxel (an object voxel whose 6 neighbors are all
 *   object voxels) among their 26 neighbors, where the object is under 3 voxels thick (a sheet,
 *   a handle one voxel thick, a sharp edge, a bump). Thin parts make the surface voxels fail to
 *   be a separating shell where they change its topology (a one-voxel sheet has no inside; a
 *   handle one voxel thick adds one loop to the surface, not two), and then the relation fails;
 *   where they do not (a fin, a bump, the sharp ridges nearest-neighbor resampling leaves) the
 *   counts still match and GenusNote names the thin voxels.
 * - Parts that touch through a face, an edge or a corner, or a neck too narrow to hold an
 *   interior voxel, leave one surface component around two interiors: B2(S) > B0(S).
 * The complement of S is always the background plus the interior of O (an interior voxel is
 * never 6-adjacent to the background), so B2(S) = B2(O) + the 6-components of the interior.
 *
 * Lattice. The voxel set lives on the suite's lattice (digVoxelDataIO.h): voxel (i, j, k) is
 * centred at (i, j, k) h, h the (resampled) spacing, scale factor 1 / h, the lattice anchored at
 * the world origin. A volume whose voxel centres are not on that lattice is translated onto it,
 * not interpolated: the translation is the shift of its first voxel centre c0 to the nearest
 * lattice point, Translation = h round(c0 / h) - c0, at most h / 2 on each axis, the same for
 * every voxel (a world point p of the input is the point p + Translation of the output).
 *
 * Resampling. Volumes whose spacing differs from the target spacing h on some axis (CT:
 * 0.62 x 0.62 x 1.33 mm) are resampled onto a grid of spacing h (TargetSpacing, or the smallest
 * spacing of the volume when 0) from the first voxel centre on: nearest neighbor for labels,
 * trilinear interpolation and then the threshold for a threshold range. When the volume has
 * values both below and above the range (labels 0, 1, 3 and the range [0.5, 1.5]), blending two
 * values outside the range can land inside it: label 1 would appear wherever 0 meets 3, a shell
 * of false voxels around label 3. Then the selection itself (1 in the range, 0 outside) is
 * interpolated and a voxel is the object's where it reaches 1/2. The resampled grid is never
 * stored: each layer is sampled when it is needed.
 *
 * Cost. One pass over the grid's z-layers, in parallel over slabs of layers (vtkSMPTools), with
 * bit masks of a few layers per thread; the surface voxels, the runs of the object and of the
 * surface along x (at most one per surface voxel) and the union-finds over them are what grows.
 * So beyond the input the memory follows the object's surface, not the grid; the Euler
 * characteristics are population counts of those bit masks.
 *
 * @sa vtkObjectSurface
 */
#ifndef digObjectSurface_h
#define digObjectSurface_h

#include "DIGFiltersModule.h"
#include "digProgressHooks.h"
#include "digVoxelSet.h"
#include "digVoxelTopology.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>

namespace dig
{

/// Which voxels of a volume make the object.
struct ObjectSelection
{
  enum Modes
  {
    Threshold = 0, ///< Lower <= value <= Upper (NaN is background); trilinear resampling
    Label = 1      ///< value == LabelValue; nearest-neighbor resampling
  };
  int Mode = Threshold;
  double Lower = 0.5;
  double Upper = std::numeric_limits<double>::max();
  double LabelValue = 1.0;

  bool Contains(double value) const
  {
    return this->Mode == Label ? value == this->LabelValue
                               : (value >= this->Lower && value <= this->Upper);
  }
};

/// A one-component scalar volume: one value per sample point (voxel centre), x fastest, then y,
/// then z (VTK's point or cell order), with the geometry of the samples.
struct ScalarVolume
{
  enum ValueTypes
  {
    Int8,
    UInt8,
    Int16,
    UInt16,
    Int32,
    UInt32,
    Int64,
    UInt64,
    Float32,
    Float64
  };
  int Type = UInt8;
  const void* Values = nullptr;
  std::array<std::int64_t, 3> Dimensions{ { 0, 0, 0 } };
  std::array<double, 3> Spacing{ { 1.0, 1.0, 1.0 } };
  std::array<double, 3> FirstCentre{ { 0.0, 0.0, 0.0 } }; ///< world position of sample (0, 0, 0)
};

/// The grid the object is digitized on: spacing h on every axis, on the suite's lattice.
struct ObjectGrid
{
  std::array<std::int64_t, 3> InputDimensions{ { 0, 0, 0 } };
  std::array<double, 3> InputSpacing{ { 1.0, 1.0, 1.0 } };
  double Spacing = 0.0; ///< h; the voxel set's ScaleFactor is 1 / h
  std::array<bool, 3> ResampledAxes{ { false, false, false } };
  std::array<std::int64_t, 3> Dimensions{ { 0, 0, 0 } };  ///< voxels per axis on the grid
  std::array<std::int32_t, 3> FirstVoxel{ { 0, 0, 0 } };  ///< lattice coordinates of grid voxel 0
  std::array<double, 3> Translation{ { 0.0, 0.0, 0.0 } }; ///< world shift onto the lattice
  /// How a resampled voxel takes its value (set by ObjectSurfaceExtractor::Execute).
  enum Interpolations
  {
    NearestNeighbor = 0,    ///< labels
    TrilinearValues = 1,    ///< a threshold range: the values, then the range
    TrilinearSelection = 2, ///< values on both sides of the range: the selection, then >= 1/2
  };
  int Interpolation = NearestNeighbor;

  bool Resampled() const
  {
    return this->ResampledAxes[0] || this->ResampledAxes[1] || this->ResampledAxes[2];
  }
  /// Lattice cell bounds {xmin, xmax, ymin, ymax, zmin, zmax} (inclusive) of the grid.
  std::array<std::int64_t, 6> CellBounds() const;
  double NumberOfCells() const;
  /// What was done, for the user: the resampling (or none) and the translation.
  std::string Describe() const;
};

/**
 * The grid of a volume of `dimensions` samples of `spacing`, first sample centre at
 * `firstCentre`, for the target spacing `targetSpacing` (0: the smallest of `spacing`). Axes
 * whose spacing equals the target within a relative 1e-6 are not resampled. False, with the
 * reason in `error`, for an empty volume, a spacing or target that is not positive and finite,
 * or a grid beyond the lattice's coordinate range.
 */
DIGFILTERS_EXPORT bool PlanObjectGrid(const std::array<std::int64_t, 3>& dimensions,
  const std::array<double, 3>& spacing, const std::array<double, 3>& firstCentre,
  double targetSpacing, ObjectGrid& grid, std::string& error);

struct ObjectSurfaceResult
{
  ObjectGrid Grid;
  /// The surface voxels in key order: label 1, triangle id -1, the functional axis.
  VoxelSet Surface;
  /// The surface voxel set: counts as VoxelTopology gives them; IsSeparating, Genus and
  /// GenusNote by ClassifyShell.
  VoxelTopologyResult SurfaceTopology;
  /// The solid: NumberOfVoxels (object voxels), EulerCharacteristic, B0, B1, B2,
  /// ComplementComponents; IsSeparating = it has a cavity; Genus -1 (read B1, the tunnels).
  VoxelTopologyResult SolidTopology;
  std::size_t ThinVoxels = 0;
};

class DIGFILTERS_EXPORT ObjectSurfaceExtractor
{
public:
  ObjectSelection Selection;
  double TargetSpacing = 0.0; ///< 0: the smallest spacing of the volume

  /// Digitizes the object of `volume` on its grid (PlanObjectGrid) and measures it. False when
  /// aborted (`error` empty) or on bad input (`error` says why).
  bool Execute(const ScalarVolume& volume, ObjectSurfaceResult& result, std::string& error,
    const ProgressHooks& hooks = {}) const;

  /// The surface's IsSeparating (closed shells, B0(S) = B0(O) + B2(O), chi(S) = 2 chi(O)),
  /// Genus and GenusNote from the counts of `result` (see the file comment).
  static void ClassifyShell(ObjectSurfaceResult& result);
};

} // namespace dig

#endif
