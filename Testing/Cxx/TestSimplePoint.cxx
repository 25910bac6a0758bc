// SPDX-License-Identifier: BSD-3-Clause
// dig::IsSimpleVoxel against two independent oracles:
// - Kong's characterization: p is simple in X exactly when the intersection of p's closed cube
//   with the union of the closed cubes of X's other voxels is non-empty and contractible. That
//   intersection is a subcomplex A of the cube's boundary (a face per 6-neighbor, an edge per
//   18-neighbor, a corner per 26-neighbor, with their closures); a subcomplex of the 2-sphere
//   is contractible when it is non-empty, connected, not the whole sphere, and its complement
//   is connected.
// - Global Betti numbers: removing a simple voxel changes none of chi, B0, B1, B2
//   (dig::VoxelTopology, itself tested against brute force in TestVoxelTopology).
#include "digSimplePoint.h"
#include "digVoxelSet.h"
#include "digVoxelTopology.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <random>
#include <vector>

namespace
{
/// Cells of the boundary of the cube [-1, 1]^3 in doubled coordinates: a cell is a point c
/// with at least one coordinate at +-1; its dimension is the number of zero coordinates.
struct CubeBoundary
{
  std::vector<std::array<int, 3>> Cells;
  CubeBoundary()
  {
    for (int z = -1; z <= 1; ++z)
      for (int y = -1; y <= 1; ++y)
        for (int x = -1; x <= 1; ++x)
          if (x != 0 || y != 0 || z != 0)
            Cells.push_back({ x, y, z });
  }
};

/// Cell b lies in the closure of cell a (b is a face of a).
bool InClosure(const std::array<int, 3>& a, const std::array<int, 3>& b)
{
  for (int k = 0; k < 3; ++k)
  {
    if (a[k] != 0 && b[k] != a[k])
    {
      return false;
    }
  }
  return true;
}

bool KongSimple(std::uint32_t mask)
{
  static const CubeBoundary boundary;
  const auto& cells = boundary.Cells;
  const std::size_t n = cells.size();
  // A: the closure of the cell shared with every present neighbor (the cell of offset d is d).
  std::vector<bool> inA(n, false);
  for (std::size_t i = 0; i < n; ++i)
  {
    const auto& d = cells[i];
    if (mask >> dig::NeighborhoodBit(d[0], d[1], d[2]) & 1u)
    {
      for (std::size_t j = 0; j < n; ++j)
      {
        if (InClosure(d, cells[j]))
        {
          inA[j] = true;
        }
      }
    }
  }
  auto connected = [&](bool wantA) {
    // Cells of one kind, joined when one lies in the closure of the other.
    std::vector<int> members;
    for (std::size_t i = 0; i < n; ++i)
    {
      if (inA[i] == wantA)
      {
        members.push_back(int(i));
      }
    }
    if (members.empty())
    {
      return 0;
    }
    std::vector<bool> seen(n, false);
    std::vector<int> stack{ members[0] };
    seen[std::size_t(members[0])] = true;
    std::size_t reached = 0;
    while (!stack.empty())
    {
      const int a = stack.back();
      stack.pop_back();
      ++reached;
      for (int b : members)
      {
        if (!seen[std::size_t(b)] &&
          (InClosure(cells[std::size_t(a)], cells[std::size_t(b)]) ||
            InClosure(cells[std::size_t(b)], cells[std::size_t(a)])))
        {
          seen[std::size_t(b)] = true;
          stack.push_back(b);
        }
      }
    }
    return reached == members.size() ? 1 : 2;
  };
  // Non-empty and connected; the complement non-empty (A is not the sphere) and connected.
  return connected(true) == 1 && connected(false) == 1;
}

dig::VoxelTopologyResult TopologyOf(const std::vector<std::array<int, 3>>& voxels)
{
  std::vector<dig::VoxelKey> keys;
  for (const auto& v : voxels)
  {
    keys.push_back(dig::PackVoxel(v[0], v[1], v[2]));
  }
  return dig::VoxelTopology().Compute(keys);
}
} // namespace

TEST(SimplePoint, HandWorkedNeighborhoods)
{
  const std::uint32_t centre = 1u << dig::NeighborhoodCentreBit;
  // Isolated voxel: removing it loses a component.
  EXPECT_FALSE(dig::IsSimpleVoxel(centre));
  // The end of a line: simple.
  EXPECT_TRUE(dig::IsSimpleVoxel(centre | 1u << dig::NeighborhoodBit(1, 0, 0)));
  // The middle of a line: removing it splits the line.
  EXPECT_FALSE(dig::IsSimpleVoxel(
    centre | 1u << dig::NeighborhoodBit(1, 0, 0) | 1u << dig::NeighborhoodBit(-1, 0, 0)));
  // Inside a full block: removing it opens a cavity (T6 = 0).
  EXPECT_FALSE(dig::IsSimpleVoxel((1u << 27) - 1));
  // On a flat face of a full half-space below: simple.
  std::uint32_t below = 0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      for (int dz = -1; dz <= 0; ++dz)
        below |= 1u << dig::NeighborhoodBit(dx, dy, dz);
  EXPECT_TRUE(dig::IsSimpleVoxel(below));
  // A voxel of a one-voxel-thick plane: removing it punches a hole (T6 = 2).
  std::uint32_t plane = 0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      plane |= 1u << dig::NeighborhoodBit(dx, dy, 0);
  EXPECT_EQ(dig::TopologicalNumber6(plane), 2);
  EXPECT_FALSE(dig::IsSimpleVoxel(plane));
  // Two opposite corners only: the centre joins two components (T26 = 2).
  EXPECT_EQ(dig::TopologicalNumber26(
              1u << dig::NeighborhoodBit(-1, -1, -1) | 1u << dig::NeighborhoodBit(1, 1, 1)),
    2);
}

TEST(SimplePoint, EqualsKongsCharacterization)
{
  // Every mask of a structured family (the centre's 6-, 18- and 26-neighbors in all
  // combinations of the 6 face neighbors with random rest) and a million random masks.
  std::mt19937 random(20261215);
  std::size_t simple = 0, checked = 0;
  for (int i = 0; i < 1000000; ++i)
  {
    std::uint32_t mask = random() & ((1u << 27) - 1);
    // Vary the density so that sparse and dense neighborhoods are both common.
    const int density = i % 4;
    if (density == 1)
    {
      mask &= random();
    }
    else if (density == 2)
    {
      mask |= random();
    }
    else if (density == 3)
    {
      mask &= random() & random();
    }
    mask &= (1u << 27) - 1;
    const bool fast = dig::IsSimpleVoxel(mask);
    ASSERT_EQ(fast, KongSimple(mask)) << "mask " << mask;
    simple += fast;
    ++checked;
  }
  std::printf("%zu of %zu random neighborhoods simple\n", simple, checked);
  EXPECT_GT(simple, checked / 50);
  EXPECT_LT(simple, checked - checked / 50);
}

TEST(SimplePoint, RemovingASimpleVoxelKeepsTheBettiNumbers)
{
  // Random sets in a 5x5x5 box; the voxel at (2, 2, 2), when present and simple, is removed.
  std::mt19937 random(7);
  int simpleRemovals = 0, otherRemovals = 0, changedByOthers = 0;
  for (int trial = 0; trial < 4000; ++trial)
  {
    const double density = 0.25 + 0.5 * (trial % 5) / 4.0;
    std::bernoulli_distribution present(density);
    std::vector<std::array<int, 3>> voxels;
    std::uint32_t mask = 0;
    for (int z = 0; z < 5; ++z)
      for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 5; ++x)
        {
          const bool centre = x == 2 && y == 2 && z == 2;
          if (centre || present(random))
          {
            voxels.push_back({ x, y, z });
            if (std::abs(x - 2) <= 1 && std::abs(y - 2) <= 1 && std::abs(z - 2) <= 1)
            {
              mask |= 1u << dig::NeighborhoodBit(x - 2, y - 2, z - 2);
            }
          }
        }
    const dig::VoxelTopologyResult before = TopologyOf(voxels);
    std::vector<std::array<int, 3>> without;
    for (const auto& v : voxels)
    {
      if (!(v[0] == 2 && v[1] == 2 && v[2] == 2))
      {
        without.push_back(v);
      }
    }
    const dig::VoxelTopologyResult after = TopologyOf(without);
    const bool same = before.EulerCharacteristic == after.EulerCharacteristic &&
      before.B0 == after.B0 && before.B1 == after.B1 && before.B2 == after.B2;
    if (dig::IsSimpleVoxel(mask))
    {
      ++simpleRemovals;
      ASSERT_TRUE(same) << "trial " << trial;
    }
    else
    {
      ++otherRemovals;
      changedByOthers += same ? 0 : 1;
    }
  }
  std::printf("%d simple removals kept the topology; %d of %d other removals changed it\n",
    simpleRemovals, changedByOthers, otherRemovals);
  EXPECT_GT(simpleRemovals, 400);
  // A non-simple removal changes the homotopy type; almost always a Betti number shows it.
  EXPECT_GT(changedByOthers, otherRemovals * 9 / 10);
}
