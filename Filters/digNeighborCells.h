// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digNeighborCells.h
 * @brief The list positions of a voxel's 26 neighbors in 9 look-ups instead of 26.
 *
 * The 3 x 3 x 3 block around a voxel is read as 9 rows along x, row r = 3 (dz + 1) + (dy + 1)
 * from the cell (x - 1, y + dy, z + dz): one VoxelIndex::Window3 per row says which of its
 * three cells are present, and the present cells of a row take consecutive list positions from
 * one VoxelIndex::Rank on (none for an empty row). Cell c = 9 (dz + 1) + 3 (dy + 1) + (dx + 1)
 * of the block is cell c % 3 of row c / 3; cells 0 .. 12 are the ones before the voxel in list
 * order, 13 is the voxel itself.
 *
 * Callers that depend on the order in which neighbors are met (a breadth-first search's
 * parents) walk the cells in NeighborOrder, the order of VoxelIndex::NeighborOffsets(26).
 * Hot loops should live in functions built with DIG_POPCOUNT_CLONES (digVoxelSet.h): Rank
 * counts bits.
 */
#ifndef digNeighborCells_h
#define digNeighborCells_h

#include "digVoxelSet.h"

#include <array>
#include <cstdint>

namespace dig
{

/// The list positions of the 27 cells of a voxel's block (-1 where absent).
using BlockPositions = std::array<std::int64_t, 27>;

namespace detail
{
constexpr int Distance1D(int a, int b)
{
  return a > b ? a - b : b - a;
}
/// EarlierRepresentatives for every set of earlier cells, computed at compile time.
constexpr std::array<std::uint16_t, 8192> MakeEarlierRepresentativeTable()
{
  std::array<std::uint16_t, 13> adjacent{};
  for (int a = 0; a < 13; ++a)
  {
    for (int b = 0; b < 13; ++b)
    {
      if (a != b && Distance1D(a % 3, b % 3) <= 1 && Distance1D(a / 3 % 3, b / 3 % 3) <= 1 &&
        Distance1D(a / 9, b / 9) <= 1)
      {
        adjacent[std::size_t(a)] = std::uint16_t(adjacent[std::size_t(a)] | (1u << b));
      }
    }
  }
  std::array<std::uint16_t, 8192> table{};
  for (unsigned cells = 0; cells < 8192; ++cells)
  {
    unsigned representatives = 0, unvisited = cells;
    while (unvisited != 0)
    {
      // The lowest unvisited cell stands for its group, flooded through adjacent cells.
      const unsigned seed = unvisited & (~unvisited + 1u);
      unsigned group = seed, frontier = seed;
      while (frontier != 0)
      {
        int k = 0;
        while (((frontier >> k) & 1u) == 0)
        {
          ++k;
        }
        frontier &= frontier - 1u;
        const unsigned added = adjacent[std::size_t(k)] & cells & ~group;
        group |= added;
        frontier |= added;
      }
      representatives |= seed;
      unvisited &= ~group;
    }
    table[cells] = std::uint16_t(representatives);
  }
  return table;
}
inline constexpr std::array<std::uint16_t, 8192> EarlierRepresentativeTable =
  MakeEarlierRepresentativeTable();
} // namespace detail

/// A scan of the list that joins every voxel to its earlier neighbors (block cells 0 .. 12,
/// bit c of `cells` for cell c) needs one union per group of them that are 26-adjacent to one
/// another: two adjacent ones were joined already, when the later of them was scanned. The
/// lowest cell of each group. Cell 4, right below the voxel, touches all the others, so a voxel
/// of a surface takes one or two unions instead of one per neighbor.
inline unsigned EarlierRepresentatives(unsigned cells)
{
  return detail::EarlierRepresentativeTable[cells & 8191u];
}

/// Calls join(u) with the list position u of one cell per such group among the earlier cells
/// of `block` (cells 0 .. 12, as NeighborCells::Read sets them with 5 rows) that accepts(u)
/// takes: the unions a scan in list order makes for one voxel. accepts sees every cell, -1 for
/// an absent one, and must refuse that.
template <typename Accepts, typename Join>
void JoinEarlierNeighbors(const BlockPositions& block, const Accepts& accepts, const Join& join)
{
  unsigned cells = 0;
  for (unsigned cell = 0; cell < 13; ++cell)
  {
    cells |= unsigned(accepts(block[cell])) << cell;
  }
  for (unsigned c = EarlierRepresentatives(cells); c != 0; c &= c - 1)
  {
    join(block[std::size_t(__builtin_ctz(c))]);
  }
}

class NeighborCells
{
public:
  explicit NeighborCells(const VoxelIndex& index)
    : Index(index)
  {
    for (int r = 0; r < 9; ++r)
    {
      this->RowStart[std::size_t(r)] =
        (std::int64_t(r / 3 - 1) * index.Dimensions[1] + (r % 3 - 1)) * index.Dimensions[0] - 1;
    }
  }

  /// The cells of rows 0 .. rows - 1 of the block around the voxel at linear position `linear`
  /// (rows 5: cells 0 .. 14, which hold the 13 earlier neighbors); the other cells are not set.
  void Read(std::int64_t linear, BlockPositions& cells, int rows = 9) const
  {
    for (int r = 0; r < rows; ++r)
    {
      const std::int64_t at = linear + this->RowStart[std::size_t(r)];
      const unsigned window = this->Index.Window3(at);
      std::int64_t* row = cells.data() + 3 * r;
      if (window == 0)
      {
        row[0] = row[1] = row[2] = -1;
        continue;
      }
      const std::int64_t first = this->Index.Rank(at);
      const std::int64_t second = first + (window & 1u);
      row[0] = (window & 1u) ? first : -1;
      row[1] = (window & 2u) ? second : -1;
      row[2] = (window & 4u) ? second + ((window >> 1) & 1u) : -1;
    }
  }

  /// Asks for the index words that reading the block around `linear` takes (VoxelIndex::Prefetch
  /// per row), so that a search can ask for a voxel's block some voxels before it reads it.
  void Prefetch(std::int64_t linear) const
  {
    for (int r = 0; r < 9; ++r)
    {
      this->Index.Prefetch(linear + this->RowStart[std::size_t(r)]);
    }
  }
  /// The linear position of cell `cell` of the block around the voxel at `linear`.
  std::int64_t CellLinear(std::int64_t linear, std::size_t cell) const
  {
    return linear + this->RowStart[cell / 3] + std::int64_t(cell % 3);
  }

  /// As Read (all rows), with the cells whose list position p is flagged in `flags` (bit p % 64
  /// of word p / 64, with a spare word after the last one in use) read as absent.
  void ReadUnflagged(std::int64_t linear, const std::uint64_t* flags, BlockPositions& cells) const
  {
    for (int r = 0; r < 9; ++r)
    {
      const std::int64_t at = linear + this->RowStart[std::size_t(r)];
      const unsigned window = this->Index.Window3(at);
      std::int64_t* row = cells.data() + 3 * r;
      row[0] = row[1] = row[2] = -1;
      if (window == 0)
      {
        continue;
      }
      const std::int64_t first = this->Index.Rank(at);
      const unsigned flagged = ThreeBitsAt(flags, first);
      // The j-th present cell of the row has list position first + j.
      unsigned j = 0;
      for (unsigned k = 0; k < 3; ++k)
      {
        if (window & (1u << k))
        {
          row[k] = (flagged & (1u << j)) ? -1 : first + j;
          ++j;
        }
      }
    }
  }

  /// The 26 neighbor cells in VoxelIndex::NeighborOffsets(26) order: faces, edges, corners,
  /// each in z, y, x order.
  static constexpr std::array<std::uint8_t, 26> NeighborOrder = { { 4, 10, 12, 14, 16, 22, 1, 3, 5,
    7, 9, 11, 15, 17, 19, 21, 23, 25, 0, 2, 6, 8, 18, 20, 24, 26 } };

private:
  const VoxelIndex& Index;
  std::array<std::int64_t, 9> RowStart{};
};

} // namespace dig

#endif
