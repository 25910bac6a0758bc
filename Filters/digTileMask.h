// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digTileMask.h
 * @brief A sparse voxel bit mask: 8 x 8 x 8 tiles in an open-addressing hash table.
 *
 * Memory follows the tiles that hold voxels (64 bytes each), not the bounding box, so a thin
 * surface spread over a large lattice costs what its voxels cost. A tile stores one 64-bit word
 * per z-layer, bit x + 8 y, so a row of 8 voxels along x is one byte and a 3-voxel window is a
 * shift. Tiles never move once created (their index is stable), and every tile can cache the
 * indices of its 26 neighbors for the 3x3x3 look-ups of the hot loops.
 */
#ifndef digTileMask_h
#define digTileMask_h

#include "digMemory.h"

#include <array>
#include <cstdint>
#include <vector>

namespace dig
{

class TileMask
{
public:
  static constexpr int Shift = 3;
  static constexpr int Size = 1 << Shift; // voxels per tile edge
  static constexpr std::int32_t Absent = -1;
  static constexpr std::size_t InitialSlots = 1024; // hash slots of the first tile
  using Layers = std::array<std::uint64_t, Size>;

  /// Index of the tile with tile coordinates t, or Absent.
  std::int32_t Find(const std::array<std::int32_t, 3>& t) const
  {
    if (this->Slots.empty())
    {
      return Absent;
    }
    const std::uint64_t key = PackTile(t);
    for (std::size_t s = Hash(key) & this->SlotMask;; s = (s + 1) & this->SlotMask)
    {
      const std::int32_t index = this->Slots[s];
      if (index == Absent || this->Keys[std::size_t(index)] == key)
      {
        return index;
      }
    }
  }

  /// Room for `tiles` tiles without growing: the per-tile vectors on huge pages (growing them
  /// tile by tile copies them into fresh memory again and again).
  void Reserve(std::size_t tiles)
  {
    ReserveOnHugePages(this->Keys, tiles);
    ReserveOnHugePages(this->Coordinates, tiles);
    ReserveOnHugePages(this->Bits, tiles);
    std::size_t capacity = this->Slots.empty() ? InitialSlots : this->Slots.size();
    while (capacity < 2 * (tiles + 1))
    {
      capacity *= 2;
    }
    if (capacity > this->Slots.size())
    {
      this->Rehash(capacity);
    }
  }

  /// Index of the tile t, created empty when absent.
  std::int32_t Insert(const std::array<std::int32_t, 3>& t)
  {
    if (2 * (this->Keys.size() + 1) > this->Slots.size())
    {
      this->Rehash(this->Slots.empty() ? InitialSlots : 2 * this->Slots.size());
    }
    const std::uint64_t key = PackTile(t);
    for (std::size_t s = Hash(key) & this->SlotMask;; s = (s + 1) & this->SlotMask)
    {
      const std::int32_t index = this->Slots[s];
      if (index == Absent)
      {
        const std::int32_t created = std::int32_t(this->Keys.size());
        this->Slots[s] = created;
        this->Keys.push_back(key);
        this->Coordinates.push_back(t);
        this->Bits.push_back(Layers{});
        return created;
      }
      if (this->Keys[std::size_t(index)] == key)
      {
        return index;
      }
    }
  }

  static std::array<std::int32_t, 3> TileOf(std::int32_t x, std::int32_t y, std::int32_t z)
  {
    return { { x >> Shift, y >> Shift, z >> Shift } };
  }

  bool Contains(std::int32_t x, std::int32_t y, std::int32_t z) const
  {
    const std::int32_t tile = this->Find(TileOf(x, y, z));
    return tile != Absent && TestBit(this->Bits[std::size_t(tile)], x & 7, y & 7, z & 7);
  }
  void Set(std::int32_t x, std::int32_t y, std::int32_t z)
  {
    const std::int32_t tile = this->Insert(TileOf(x, y, z));
    this->Bits[std::size_t(tile)][std::size_t(z & 7)] |= std::uint64_t(1)
      << ((x & 7) + 8 * (y & 7));
  }
  void Clear(std::int32_t x, std::int32_t y, std::int32_t z)
  {
    const std::int32_t tile = this->Find(TileOf(x, y, z));
    if (tile != Absent)
    {
      this->Bits[std::size_t(tile)][std::size_t(z & 7)] &=
        ~(std::uint64_t(1) << ((x & 7) + 8 * (y & 7)));
    }
  }

  static bool TestBit(const Layers& layers, int x, int y, int z)
  {
    return (layers[std::size_t(z)] >> (x + 8 * y)) & 1u;
  }

  std::size_t NumberOfTiles() const { return this->Keys.size(); }
  const std::array<std::int32_t, 3>& TileCoordinates(std::int32_t tile) const
  {
    return this->Coordinates[std::size_t(tile)];
  }
  Layers& TileBits(std::int32_t tile) { return this->Bits[std::size_t(tile)]; }
  const Layers& TileBits(std::int32_t tile) const { return this->Bits[std::size_t(tile)]; }

  /// Fills the neighbor cache of every tile that exists now (tiles created later have none
  /// until this is called again): Neighbor(tile, d) for d in {-1, 0, 1}^3.
  void CacheNeighbors()
  {
    ResizeOnHugePages(this->Neighbors, this->Keys.size());
    for (std::size_t tile = 0; tile < this->Keys.size(); ++tile)
    {
      const auto& c = this->Coordinates[tile];
      for (int k = 0; k < 27; ++k)
      {
        this->Neighbors[tile][std::size_t(k)] =
          this->Find({ { c[0] + k % 3 - 1, c[1] + (k / 3) % 3 - 1, c[2] + k / 9 - 1 } });
      }
    }
  }
  /// The cached neighbor of `tile` at tile offset (dx, dy, dz), or Absent.
  std::int32_t Neighbor(std::int32_t tile, int dx, int dy, int dz) const
  {
    return this->Neighbors[std::size_t(tile)][std::size_t((dx + 1) + 3 * (dy + 1) + 9 * (dz + 1))];
  }
  bool HasNeighborCache(std::int32_t tile) const
  {
    return std::size_t(tile) < this->Neighbors.size();
  }

  /**
   * The 27-bit neighborhood of voxel (x, y, z) (bit layout of digSimplePoint.h), from the
   * cached neighbors of `tile`, the voxel's own tile.
   */
  std::uint32_t Neighborhood(
    std::int32_t tile, std::int32_t x, std::int32_t y, std::int32_t z) const
  {
    return this->NeighborhoodIn(this->Bits, tile, x, y, z);
  }
  /// The same over other bits laid out by this mask's tiles: `bits[tile]` for every tile index
  /// (a second set that lives on the same tiles).
  template <typename TileBitsVector>
  std::uint32_t NeighborhoodIn(const TileBitsVector& bits, std::int32_t tile, std::int32_t x,
    std::int32_t y, std::int32_t z) const
  {
    const int lx = x & 7, ly = y & 7, lz = z & 7;
    std::uint32_t mask = 0;
    for (int dz = -1; dz <= 1; ++dz)
    {
      const int tz = (lz + dz) < 0 ? -1 : ((lz + dz) > 7 ? 1 : 0);
      const int rz = (lz + dz) & 7;
      for (int dy = -1; dy <= 1; ++dy)
      {
        const int ty = (ly + dy) < 0 ? -1 : ((ly + dy) > 7 ? 1 : 0);
        const int ry = (ly + dy) & 7;
        const unsigned row = this->RowIn(bits, tile, 0, ty, tz, ry, rz);
        unsigned three;
        if (lx >= 1 && lx <= 6)
        {
          three = (row >> (lx - 1)) & 7u;
        }
        else if (lx == 0)
        {
          three = ((row & 3u) << 1) | ((this->RowIn(bits, tile, -1, ty, tz, ry, rz) >> 7) & 1u);
        }
        else
        {
          three = ((row >> 6) & 3u) | ((this->RowIn(bits, tile, 1, ty, tz, ry, rz) & 1u) << 2);
        }
        mask |= three << (3 * (dy + 1) + 9 * (dz + 1));
      }
    }
    return mask;
  }

  /// Row ry of layer rz of the neighbor (tx, ty, tz) of `tile` (0 when that tile is absent).
  unsigned Row3(std::int32_t tile, int tx, int ty, int tz, int ry, int rz) const
  {
    return this->RowIn(this->Bits, tile, tx, ty, tz, ry, rz);
  }
  template <typename TileBitsVector>
  unsigned RowIn(
    const TileBitsVector& bits, std::int32_t tile, int tx, int ty, int tz, int ry, int rz) const
  {
    const std::int32_t n = this->Neighbor(tile, tx, ty, tz);
    return n == Absent ? 0u : unsigned((bits[std::size_t(n)][std::size_t(rz)] >> (8 * ry)) & 0xFFu);
  }

private:
  static std::uint64_t PackTile(const std::array<std::int32_t, 3>& t)
  {
    constexpr std::uint64_t mask = (std::uint64_t(1) << 21) - 1;
    return (std::uint64_t(std::uint32_t(t[0])) & mask) |
      ((std::uint64_t(std::uint32_t(t[1])) & mask) << 21) |
      ((std::uint64_t(std::uint32_t(t[2])) & mask) << 42);
  }
  static std::size_t Hash(std::uint64_t key)
  {
    key ^= key >> 31;
    key *= 0x9E3779B97F4A7C15ull;
    key ^= key >> 29;
    return std::size_t(key);
  }
  void Rehash(std::size_t capacity)
  {
    this->Slots.assign(capacity, Absent);
    this->SlotMask = capacity - 1;
    for (std::size_t index = 0; index < this->Keys.size(); ++index)
    {
      std::size_t s = Hash(this->Keys[index]) & this->SlotMask;
      while (this->Slots[s] != Absent)
      {
        s = (s + 1) & this->SlotMask;
      }
      this->Slots[s] = std::int32_t(index);
    }
  }

  std::vector<std::int32_t> Slots;
  std::size_t SlotMask = 0;
  std::vector<std::uint64_t> Keys;
  std::vector<std::array<std::int32_t, 3>> Coordinates;
  std::vector<Layers> Bits;
  std::vector<std::array<std::int32_t, 27>> Neighbors;
};

} // namespace dig

#endif
