// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digTestTopology.h
 * @brief Test support: brute-force topology of a voxel set, written independently of
 * dig::VoxelTopology (distinct cube elements in doubled coordinates, BFS over std::set, dense
 * BFS of the padded complement). Meant for small sets.
 */
#ifndef digTestTopology_h
#define digTestTopology_h

#include "digVoxelSet.h"

#include <array>
#include <vector>

namespace digtest
{

using LatticePoint = std::array<int, 3>;

struct ElementCounts
{
  long long Vertices = 0, Edges = 0, Faces = 0, Cubes = 0;
  long long Euler() const { return this->Vertices - this->Edges + this->Faces - this->Cubes; }
};

/// Distinct cube elements in doubled coordinates: element 2p + d, d in {-1, 0, 1}^3; its
/// dimension is the number of even coordinates.
ElementCounts BruteForceElements(const std::vector<LatticePoint>& points);
/// 26-components (or 6- or 18-components).
long long BruteForceComponents(const std::vector<LatticePoint>& points, int connectivity = 26);
/// 6-components of the complement in the bounding box padded by one cell, on a dense grid.
long long BruteForceComplementComponents(const std::vector<LatticePoint>& points);

/// All of it, and B1 = B0 + B2 - chi.
struct BruteForceTopologyResult
{
  long long EulerCharacteristic = 0, B0 = 0, B1 = 0, B2 = 0, ComplementComponents = 0;
};
BruteForceTopologyResult BruteForceTopology(const std::vector<LatticePoint>& points);
/// The points of a voxel set's keys.
std::vector<LatticePoint> PointsOf(const dig::VoxelSet& voxels);

/// The inner boundary of the digital ball of `radius` about the origin (the voxels inside with a
/// 6-neighbor outside): a closed separating shell of genus 0, in key order (naive voxels).
dig::VoxelSet BallShell(int radius);

} // namespace digtest

#endif
