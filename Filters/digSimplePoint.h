// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digSimplePoint.h
 * @brief Simple voxels of a voxel set (26-adjacency for the set, 6 for its complement), on a
 * 27-bit neighborhood mask.
 *
 * A voxel p of X is simple when removing it (or, for p outside X, adding it) changes no
 * topology: not the components of X, not those of its complement, not the tunnels. Bertrand and
 * Malandain's local characterization decides it from the 3x3x3 block around p alone:
 *   T26(p, X) = number of 26-components of X in the 26-neighborhood of p (p excluded),
 *   T6(p, X^c) = number of 6-components of the complement in the 18-neighborhood of p (p
 *                excluded) that contain a 6-neighbor of p;
 * p is simple if and only if T26 = 1 and T6 = 1. Removing only simple voxels, one at a time,
 * is a homotopic thinning: the union of closed cubes keeps its homotopy type, and so do its
 * Betti numbers and those of its complement.
 *
 * Mask layout: bit (dx + 1) + 3 (dy + 1) + 9 (dz + 1) for the voxel at offset (dx, dy, dz),
 * so the centre is bit 13 (its value is ignored).
 */
#ifndef digSimplePoint_h
#define digSimplePoint_h

#include <array>
#include <cstdint>

namespace dig
{

constexpr int NeighborhoodCentreBit = 13;

/// The bit of offset (dx, dy, dz), each in {-1, 0, 1}.
constexpr int NeighborhoodBit(int dx, int dy, int dz)
{
  return (dx + 1) + 3 * (dy + 1) + 9 * (dz + 1);
}

namespace detail
{
struct SimplePointTables
{
  std::array<std::uint32_t, 27> Adjacent26{}; ///< per bit: its 26-neighbors in the block
  std::array<std::uint32_t, 27> Adjacent6{};  ///< per bit: its 6-neighbors in the block
  std::uint32_t Neighborhood18 = 0;           ///< the 18-neighbors of the centre
  std::uint32_t Faces6 = 0;                   ///< the 6-neighbors of the centre
  std::uint32_t All26 = 0;                    ///< every bit but the centre

  SimplePointTables()
  {
    for (int a = 0; a < 27; ++a)
    {
      const int ax = a % 3, ay = (a / 3) % 3, az = a / 9;
      const int order = (ax != 1) + (ay != 1) + (az != 1);
      if (a != NeighborhoodCentreBit)
      {
        this->All26 |= 1u << a;
        this->Neighborhood18 |= order <= 2 ? 1u << a : 0u;
        this->Faces6 |= order == 1 ? 1u << a : 0u;
      }
      for (int b = 0; b < 27; ++b)
      {
        const int bx = b % 3, by = (b / 3) % 3, bz = b / 9;
        const int dx = ax > bx ? ax - bx : bx - ax;
        const int dy = ay > by ? ay - by : by - ay;
        const int dz = az > bz ? az - bz : bz - az;
        if (a == b || dx > 1 || dy > 1 || dz > 1)
        {
          continue;
        }
        this->Adjacent26[a] |= 1u << b;
        this->Adjacent6[a] |= (dx + dy + dz == 1) ? 1u << b : 0u;
      }
    }
  }
};

inline const SimplePointTables& GetSimplePointTables()
{
  static const SimplePointTables tables;
  return tables;
}

/// Number of components of `set` (connected through `adjacent`) that meet `touching`; stops
/// counting at 2.
inline int CountComponentsUpToTwo(
  std::uint32_t set, const std::array<std::uint32_t, 27>& adjacent, std::uint32_t touching)
{
  int count = 0;
  while ((set & touching) != 0)
  {
    if (++count == 2)
    {
      return 2;
    }
    std::uint32_t component = set & touching & (0u - (set & touching)); // lowest such bit
    std::uint32_t frontier = component;
    while (frontier != 0)
    {
      const int k = __builtin_ctz(frontier);
      frontier &= frontier - 1;
      const std::uint32_t added = adjacent[std::size_t(k)] & set & ~component;
      component |= added;
      frontier |= added;
    }
    set &= ~component;
  }
  return count;
}
} // namespace detail

/// T26(p, X) of the header, counted up to 2, for the 27-bit mask of X around p.
inline int TopologicalNumber26(std::uint32_t neighborhood)
{
  const detail::SimplePointTables& t = detail::GetSimplePointTables();
  return detail::CountComponentsUpToTwo(neighborhood & t.All26, t.Adjacent26, t.All26);
}

/// T6(p, X^c) of the header, counted up to 2, for the 27-bit mask of X around p.
inline int TopologicalNumber6(std::uint32_t neighborhood)
{
  const detail::SimplePointTables& t = detail::GetSimplePointTables();
  return detail::CountComponentsUpToTwo(~neighborhood & t.Neighborhood18, t.Adjacent6, t.Faces6);
}

/// Is the centre of the 27-bit mask of X simple (26/6)? Its own bit is ignored.
inline bool IsSimpleVoxel(std::uint32_t neighborhood)
{
  return TopologicalNumber26(neighborhood) == 1 && TopologicalNumber6(neighborhood) == 1;
}

} // namespace dig

#endif
