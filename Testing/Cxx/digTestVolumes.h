// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digTestVolumes.h
 * @brief Test support: label volumes of known topology (solid torus, genus-3 plate, ball with a
 * cavity, balls that touch, a one-voxel sheet, a one-voxel handle), the shipped Data/ volume,
 * and brute-force oracles for ObjectSurface written independently of it (std::set lookups).
 */
#ifndef digTestVolumes_h
#define digTestVolumes_h

#include "digTestTopology.h"

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace digtest
{

/// A uint8 label volume, x fastest; 0 is background.
struct LabelVolume
{
  std::array<int, 3> Dimensions{ { 0, 0, 0 } };
  std::vector<std::uint8_t> Values;

  LabelVolume() = default;
  LabelVolume(int nx, int ny, int nz);
  bool Inside(int x, int y, int z) const;
  std::uint8_t Get(int x, int y, int z) const;       ///< 0 outside the volume
  void Set(int x, int y, int z, std::uint8_t label); ///< ignored outside the volume
  /// Sets `label` on every voxel whose index point (x, y, z) satisfies `inside`.
  void Paint(const std::function<bool(double x, double y, double z)>& inside, std::uint8_t label);
  /// The index points with `label`.
  std::vector<LatticePoint> Points(std::uint8_t label) const;
};

// Solids of known topology (label 1), in index coordinates, a margin of background around.
/// Solid torus, major radius R, minor radius r, axis z.
LabelVolume SolidTorus(double R, double r);
/// A plate with three round holes through it: genus 3.
LabelVolume Genus3Plate();
/// A ball of radius R with a concentric ball of radius rInner removed: one cavity.
LabelVolume BallWithCavity(double R, double rInner);
/// Two balls of radius r, the second's centre displaced from the first's by `offset` voxels.
LabelVolume TwoBalls(double r, const std::array<int, 3>& offset);
/// A square sheet one voxel thick.
LabelVolume Sheet(int side);
/// A thick box with a handle one voxel thick (a bent rod of face-adjacent voxels) on top.
LabelVolume BoxWithThinHandle();

/// The shipped volume Data/labels.vti (MakeDataVolumes): 96 x 64 x 32 uint8 point values
/// "Labels" at spacing 0.62 x 0.62 x 1.33 (CT-like), origin off the lattice: label 1 two fused
/// solid tori (genus 2), label 2 a ball with a cavity, label 3 a ball with a handle one voxel
/// thick (a segmentation defect). Deterministic.
vtkSmartPointer<vtkImageData> MakeLabelsVolume();
constexpr const char* LabelsVolumeFile = "labels.vti";

/// `volume` as an image: point data (samples at the points) or cell data (at the cell
/// centres), array `name`, with the given spacing and origin.
vtkSmartPointer<vtkImageData> ToImage(const LabelVolume& volume,
  const std::array<double, 3>& spacing, const std::array<double, 3>& origin, bool cellData = false,
  const char* name = "Labels");

/// Brute force: the voxels of `object` with a 6-neighbor outside it (sorted).
std::vector<LatticePoint> BruteForceSurface(const std::vector<LatticePoint>& object);
/// Brute force: surface voxels none of whose 26 neighbors is an interior voxel (an object voxel
/// whose 6 neighbors are in the object).
std::size_t BruteForceThinVoxels(const std::vector<LatticePoint>& object);
/// Brute force: 2 x 2 squares with two diagonal voxels of one kind and two of the other, and
/// 2 x 2 x 2 blocks with exactly two opposite-corner voxels of one kind: the configurations
/// where the object's boundary is not a surface (it is well-composed when there are none).
std::size_t BruteForceCriticalConfigurations(const std::vector<LatticePoint>& object);

/// `bytes` as a gzip member whose deflate data are stored blocks (uncompressed, so that its
/// length is known by hand: 18 bytes of header and trailer, 5 per block of up to 65535 bytes).
std::string StoredGzip(const std::string& bytes);

} // namespace digtest

#endif
