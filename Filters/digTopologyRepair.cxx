// SPDX-License-Identifier: BSD-3-Clause
#include "digTopologyRepair.h"

#include "digCollectVoxels.h"
#include "digDisjointSets.h"
#include "digMeshTopology.h"
#include "digRegionLocator.h"
#include "digSimplePoint.h"
#include "digTileMask.h"

#include <vtkSMPThreadLocal.h>
#include <vtkSMPTools.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <queue>

namespace dig
{
namespace
{

constexpr std::uint8_t NoClass = 255;
/// A seam point has voxels of two orientation classes within this L-infinity distance; the
/// zone is every voxel within ZoneMargin of a seam point.
constexpr int SeamReach = 2;
constexpr int ZoneMargin = 3;

/// Priority of filled and pinch voxels: above every band distance (removed first).
constexpr std::uint8_t FilledPriority = 255;

/// Band distance in 1/256 voxel: the voxel entry's label slot, so that the merge keeps each
/// voxel's nearest triangle (lowest label wins).
std::uint8_t QuantizedDistance(double d)
{
  return std::uint8_t(std::min(254.0, std::floor(d * 256.0)));
}

/// A small open-addressing map from packed tile keys to class masks, for the zone's dilation.
class TileClassMap
{
public:
  void Or(const std::array<std::int32_t, 3>& t, std::uint8_t classes)
  {
    if (2 * (this->Count + 1) > this->Keys.size())
    {
      this->Grow();
    }
    const std::uint64_t key = Pack(t);
    std::size_t s = Hash(key) & (this->Keys.size() - 1);
    while (this->Keys[s] != Empty && this->Keys[s] != key)
    {
      s = (s + 1) & (this->Keys.size() - 1);
    }
    if (this->Keys[s] == Empty)
    {
      this->Keys[s] = key;
      this->Tiles[s] = t;
      ++this->Count;
    }
    this->Classes[s] |= classes;
  }
  template <typename Visitor>
  void ForEach(Visitor&& visit) const
  {
    for (std::size_t s = 0; s < this->Keys.size(); ++s)
    {
      if (this->Keys[s] != Empty)
      {
        visit(this->Tiles[s], this->Classes[s]);
      }
    }
  }

private:
  static constexpr std::uint64_t Empty = std::numeric_limits<std::uint64_t>::max();
  static std::uint64_t Pack(const std::array<std::int32_t, 3>& t)
  {
    constexpr std::uint64_t mask = (std::uint64_t(1) << 21) - 1;
    return (std::uint64_t(std::uint32_t(t[0])) & mask) |
      ((std::uint64_t(std::uint32_t(t[1])) & mask) << 21) |
      ((std::uint64_t(std::uint32_t(t[2])) & mask) << 42);
  }
  static std::size_t Hash(std::uint64_t key)
  {
    key ^= key >> 33;
    key *= 0xFF51AFD7ED558CCDull;
    key ^= key >> 33;
    return std::size_t(key);
  }
  void Grow()
  {
    std::vector<std::uint64_t> keys(std::max<std::size_t>(1024, 2 * this->Keys.size()), Empty);
    std::vector<std::array<std::int32_t, 3>> tiles(keys.size());
    std::vector<std::uint8_t> classes(keys.size(), 0);
    for (std::size_t s = 0; s < this->Keys.size(); ++s)
    {
      if (this->Keys[s] == Empty)
      {
        continue;
      }
      std::size_t t = Hash(this->Keys[s]) & (keys.size() - 1);
      while (keys[t] != Empty)
      {
        t = (t + 1) & (keys.size() - 1);
      }
      keys[t] = this->Keys[s];
      tiles[t] = this->Tiles[s];
      classes[t] = this->Classes[s];
    }
    this->Keys.swap(keys);
    this->Tiles.swap(tiles);
    this->Classes.swap(classes);
  }

  std::vector<std::uint64_t> Keys;
  std::vector<std::array<std::int32_t, 3>> Tiles;
  std::vector<std::uint8_t> Classes;
  std::size_t Count = 0;
};

/// Open-addressing map from voxel keys to candidate positions, for the thinning's look-ups.
class CandidateMap
{
public:
  explicit CandidateMap(std::size_t expected)
  {
    std::size_t capacity = 1024;
    while (capacity < 2 * expected)
    {
      capacity *= 2;
    }
    this->Keys.assign(capacity, Empty);
    this->Values.assign(capacity, -1);
  }
  void Insert(VoxelKey key, std::int64_t value)
  {
    std::size_t s = Hash(key) & (this->Keys.size() - 1);
    while (this->Keys[s] != Empty && this->Keys[s] != key)
    {
      s = (s + 1) & (this->Keys.size() - 1);
    }
    this->Keys[s] = key;
    this->Values[s] = value;
  }
  std::int64_t Find(VoxelKey key) const
  {
    for (std::size_t s = Hash(key) & (this->Keys.size() - 1);;
         s = (s + 1) & (this->Keys.size() - 1))
    {
      if (this->Keys[s] == key)
      {
        return this->Values[s];
      }
      if (this->Keys[s] == Empty)
      {
        return -1;
      }
    }
  }

private:
  static constexpr VoxelKey Empty = std::numeric_limits<VoxelKey>::max();
  static std::size_t Hash(VoxelKey key)
  {
    key ^= key >> 31;
    key *= 0x9E3779B97F4A7C15ull;
    key ^= key >> 29;
    return std::size_t(key);
  }
  std::vector<VoxelKey> Keys;
  std::vector<std::int64_t> Values;
};

/// One voxel the thinning may remove.
struct Candidate
{
  VoxelKey Key;
  std::int32_t Tile;
  std::int32_t TriangleId; ///< -1 for filled and pinch voxels until the end
  std::uint8_t Priority;   ///< quantized distance, or FilledPriority
  bool Present;
  bool Queued;
};

/**
 * The rows of a tile padded by one voxel on every side: Padded[pz][py] holds bits px = 0..9
 * for local x = -1..8, at local y = py - 1 and z = pz - 1.
 */
struct PaddedTile
{
  std::uint16_t Rows[10][10];

  void Load(const TileMask& mask, std::int32_t tile)
  {
    // The 27 tiles around, resolved once (null where absent).
    const TileMask::Layers* around[27];
    for (int k = 0; k < 27; ++k)
    {
      const std::int32_t n = mask.Neighbor(tile, k % 3 - 1, (k / 3) % 3 - 1, k / 9 - 1);
      around[k] = n == TileMask::Absent ? nullptr : &mask.TileBits(n);
    }
    auto row = [&around](int tx, int ty, int tz, int ry, int rz) {
      const TileMask::Layers* t = around[(tx + 1) + 3 * (ty + 1) + 9 * (tz + 1)];
      return t ? unsigned(((*t)[std::size_t(rz)] >> (8 * ry)) & 0xFFu) : 0u;
    };
    for (int pz = 0; pz < 10; ++pz)
    {
      const int tz = pz == 0 ? -1 : (pz == 9 ? 1 : 0);
      const int rz = (pz + 7) & 7; // local z of the row in its own tile
      for (int py = 0; py < 10; ++py)
      {
        const int ty = py == 0 ? -1 : (py == 9 ? 1 : 0);
        const int ry = (py + 7) & 7;
        this->Rows[pz][py] = std::uint16_t(((row(-1, ty, tz, ry, rz) >> 7) & 1u) |
          (row(0, ty, tz, ry, rz) << 1) | ((row(1, ty, tz, ry, rz) & 1u) << 9));
      }
    }
  }
};

/// The empty voxels of the tile in no empty 2 x 2 x 2 block (slivers), as a tile bit mask.
TileMask::Layers SliverMask(const PaddedTile& p)
{
  // Empty[pz][py] bit px: the block with padded minimum corner (px, py, pz) is empty.
  std::uint16_t empty[9][9];
  for (int pz = 0; pz < 9; ++pz)
  {
    for (int py = 0; py < 9; ++py)
    {
      const unsigned o =
        unsigned(p.Rows[pz][py] | p.Rows[pz][py + 1] | p.Rows[pz + 1][py] | p.Rows[pz + 1][py + 1]);
      empty[pz][py] = std::uint16_t(~(o | (o >> 1)) & 0x1FFu);
    }
  }
  TileMask::Layers slivers{};
  for (int pz = 1; pz <= 8; ++pz)
  {
    for (int py = 1; py <= 8; ++py)
    {
      const unsigned blocks =
        unsigned(empty[pz - 1][py - 1] | empty[pz - 1][py] | empty[pz][py - 1] | empty[pz][py]);
      const unsigned covered = blocks | (blocks << 1); // the block at px - 1 covers px too
      const unsigned uncovered = ~(unsigned(p.Rows[pz][py]) | covered) & 0x1FEu; // px = 1..8
      slivers[std::size_t(pz - 1)] |= std::uint64_t(uncovered >> 1) << (8 * (py - 1));
    }
  }
  return slivers;
}

/**
 * The voxels of `tile` within L-infinity distance `radius` (1..4) of the voxels that
 * `bitsOf(tileIndex)` (a pointer to a tile's layers, or null) holds, over the tile and its 26
 * neighbors: rows padded by `radius` on every side, dilated along x, y and z in turn.
 */
template <typename BitsOf>
TileMask::Layers DilateAround(const TileMask& mask, std::int32_t tile, int radius, BitsOf&& bitsOf)
{
  const TileMask::Layers* around[27];
  for (int k = 0; k < 27; ++k)
  {
    const std::int32_t n = mask.Neighbor(tile, k % 3 - 1, (k / 3) % 3 - 1, k / 9 - 1);
    around[k] = n == TileMask::Absent ? nullptr : bitsOf(n);
  }
  const int size = 8 + 2 * radius;
  const unsigned low = (1u << radius) - 1u;
  std::uint32_t rows[16][16];
  for (int pz = 0; pz < size; ++pz)
  {
    const int lz = pz - radius, tz = lz < 0 ? -1 : (lz > 7 ? 1 : 0), rz = lz & 7;
    for (int py = 0; py < size; ++py)
    {
      const int ly = py - radius, ty = ly < 0 ? -1 : (ly > 7 ? 1 : 0), ry = ly & 7;
      auto row = [&](int tx) {
        const TileMask::Layers* t = around[(tx + 1) + 3 * (ty + 1) + 9 * (tz + 1)];
        return t ? std::uint32_t(((*t)[std::size_t(rz)] >> (8 * ry)) & 0xFFu) : 0u;
      };
      std::uint32_t r =
        ((row(-1) >> (8 - radius)) & low) | (row(0) << radius) | ((row(1) & low) << (8 + radius));
      std::uint32_t d = r;
      for (int k = 1; k <= radius; ++k)
      {
        d |= (r << k) | (r >> k);
      }
      rows[pz][py] = d;
    }
  }
  // Along y for every padded layer, then along z: each output row is an OR of 2 r + 1 rows.
  std::uint32_t alongY[16][8];
  for (int pz = 0; pz < size; ++pz)
  {
    for (int y = 0; y < 8; ++y)
    {
      std::uint32_t d = 0;
      for (int py = y; py <= y + 2 * radius; ++py)
      {
        d |= rows[pz][py];
      }
      alongY[pz][y] = d;
    }
  }
  TileMask::Layers result{};
  for (int z = 0; z < 8; ++z)
  {
    for (int y = 0; y < 8; ++y)
    {
      std::uint32_t d = 0;
      for (int pz = z; pz <= z + 2 * radius; ++pz)
      {
        d |= alongY[pz][y];
      }
      result[std::size_t(z)] |= std::uint64_t((d >> radius) & 0xFFu) << (8 * y);
    }
  }
  return result;
}

/// Bit-parallel 6-dilation of a tile mask inside the tile (word = z layer, bit = x + 8 y).
TileMask::Layers Dilate6InTile(const TileMask::Layers& f)
{
  constexpr std::uint64_t x0 = 0x0101010101010101ull, x7 = 0x8080808080808080ull;
  TileMask::Layers g;
  for (int z = 0; z < 8; ++z)
  {
    const std::uint64_t w = f[std::size_t(z)];
    std::uint64_t d = w | ((w << 1) & ~x0) | ((w >> 1) & ~x7) | (w << 8) | (w >> 8);
    d |= z > 0 ? f[std::size_t(z - 1)] : 0;
    d |= z < 7 ? f[std::size_t(z + 1)] : 0;
    g[std::size_t(z)] = d;
  }
  return g;
}

/**
 * The part of `free` 6-connected to `seed` inside one tile (word = z layer, bit = x + 8 y):
 * occluded fills along x and y inside every word (three shift-and-mask steps each way, as
 * bitboard engines fill), then along z across the words, repeated until nothing grows.
 */
TileMask::Layers FillInTile(TileMask::Layers seed, const TileMask::Layers& free)
{
  constexpr std::uint64_t notX0 = ~0x0101010101010101ull, notX7 = ~0x8080808080808080ull;
  for (;;)
  {
    bool grew = false;
    for (int z = 0; z < 8; ++z)
    {
      const std::uint64_t f = free[std::size_t(z)];
      std::uint64_t g = seed[std::size_t(z)];
      const std::uint64_t before = g;
      for (int pass = 0; pass < 2; ++pass)
      {
        std::uint64_t e = g, pe = f & notX0; // +x
        e |= pe & (e << 1);
        pe &= pe << 1;
        e |= pe & (e << 2);
        pe &= pe << 2;
        e |= pe & (e << 4);
        std::uint64_t w = e, pw = f & notX7; // -x
        w |= pw & (w >> 1);
        pw &= pw >> 1;
        w |= pw & (w >> 2);
        pw &= pw >> 2;
        w |= pw & (w >> 4);
        std::uint64_t n = w, pn = f; // +y
        n |= pn & (n << 8);
        pn &= pn << 8;
        n |= pn & (n << 16);
        pn &= pn << 16;
        n |= pn & (n << 32);
        std::uint64_t o = n, po = f; // -y
        o |= po & (o >> 8);
        po &= po >> 8;
        o |= po & (o >> 16);
        po &= po >> 16;
        o |= po & (o >> 32);
        g = o;
      }
      seed[std::size_t(z)] = g;
      grew = grew || g != before;
    }
    for (int z = 1; z < 8; ++z)
    {
      const std::uint64_t g =
        seed[std::size_t(z)] | (seed[std::size_t(z - 1)] & free[std::size_t(z)]);
      grew = grew || g != seed[std::size_t(z)];
      seed[std::size_t(z)] = g;
    }
    for (int z = 6; z >= 0; --z)
    {
      const std::uint64_t g =
        seed[std::size_t(z)] | (seed[std::size_t(z + 1)] & free[std::size_t(z)]);
      grew = grew || g != seed[std::size_t(z)];
      seed[std::size_t(z)] = g;
    }
    if (!grew)
    {
      return seed;
    }
  }
}

/// The 6-components of `set` inside one tile, as masks.
std::vector<TileMask::Layers> ComponentsInTile(TileMask::Layers rest)
{
  std::vector<TileMask::Layers> components;
  for (int z = 0; z < 8; ++z)
  {
    while (rest[std::size_t(z)] != 0)
    {
      TileMask::Layers seed{};
      seed[std::size_t(z)] = rest[std::size_t(z)] & (0 - rest[std::size_t(z)]);
      const TileMask::Layers component = FillInTile(seed, rest);
      for (int k = 0; k < 8; ++k)
      {
        rest[std::size_t(k)] &= ~component[std::size_t(k)];
      }
      components.push_back(component);
    }
  }
  return components;
}

/**
 * The 64 voxels of a tile face as bits: the face orthogonal to `axis` at local coordinate 7
 * (`upper`) or 0, bit a + 8 b for the face's two other coordinates in axis order. A tile's
 * upper face and its neighbor's lower face put the voxels that touch on the same bit.
 */
std::uint64_t FaceBits(const TileMask::Layers& mask, int axis, bool upper)
{
  const int at = upper ? 7 : 0;
  if (axis == 2)
  {
    return mask[std::size_t(at)];
  }
  std::uint64_t face = 0;
  for (int z = 0; z < 8; ++z)
  {
    const std::uint64_t w = mask[std::size_t(z)];
    // axis 0: bit y of the byte is voxel (at, y, z); axis 1: row `at`, bit x.
    const std::uint64_t bits = axis == 0
      ? (((w >> at) & 0x0101010101010101ull) * 0x0102040810204080ull) >> 56
      : (w >> (8 * at)) & 0xFFu;
    face |= bits << (8 * z);
  }
  return face;
}

bool Any(const TileMask::Layers& mask)
{
  std::uint64_t any = 0;
  for (std::uint64_t word : mask)
  {
    any |= word;
  }
  return any != 0;
}

/**
 * Blocks of the padded tile (minimum corner px, py, pz in 0..8, i.e. every block that holds a
 * voxel of the tile) whose only voxels are two opposite corners: calls visit(x, y, z) with the
 * local coordinates of the empty voxel to fill, the block's lowest-key empty voxel.
 */
template <typename Visitor>
void ForEachCornerPinch(const PaddedTile& p, Visitor&& visit)
{
  for (int pz = 0; pz <= 8; ++pz)
  {
    for (int py = 0; py <= 8; ++py)
    {
      // Corner (i, j, k) of the block at px is bit px + i of row r[j][k] (y + j, z + k).
      const unsigned r00 = p.Rows[pz][py], r10 = p.Rows[pz][py + 1];
      const unsigned r01 = p.Rows[pz + 1][py], r11 = p.Rows[pz + 1][py + 1];
      const unsigned s00 = r00 >> 1, s10 = r10 >> 1, s01 = r01 >> 1, s11 = r11 >> 1;
      // The four pairs of opposite corners; each term is bit px of "only that pair present".
      const unsigned a = r00 & ~s00 & ~r10 & ~s10 & ~r01 & ~s01 & ~r11 & s11; // 000, 111
      const unsigned b = ~r00 & s00 & ~r10 & ~s10 & ~r01 & ~s01 & r11 & ~s11; // 100, 011
      const unsigned c = ~r00 & ~s00 & r10 & ~s10 & ~r01 & s01 & ~r11 & ~s11; // 010, 101
      const unsigned d = ~r00 & ~s00 & ~r10 & s10 & r01 & ~s01 & ~r11 & ~s11; // 110, 001
      unsigned pinches = (a | b | c | d) & 0x1FFu;
      while (pinches)
      {
        const int px = __builtin_ctz(pinches);
        pinches &= pinches - 1;
        // Lowest key first: z, then y, then x. For pair 000-111 that is corner 100; for the
        // other three, corner 000.
        const int dx = (a >> px) & 1u ? 1 : 0;
        visit(px - 1 + dx, py - 1, pz - 1);
      }
    }
  }
}

/// A 6-component of the empty voxels of the zone (the complement, cut at the zone's border).
struct ComplementPart
{
  bool Open = false;  ///< it has an empty 6-neighbor outside the zone
  bool Thick = false; ///< it holds an empty 2 x 2 x 2 block (a voxel that is no sliver)
  std::size_t Size = 0;
  std::array<std::int32_t, 3> Representative{ { 0, 0, 0 } }; ///< its first voxel in zone order
  int Region = -1; ///< the region of space it lies in (closed meshes; -1: not told apart)
};

/// The 6-components of the empty voxels of one zone tile, and the parts they belong to.
struct TileComponents
{
  std::vector<TileMask::Layers> Masks;
  std::vector<std::uint8_t> OpenInside; ///< it touches an empty voxel of the tile outside the zone
  std::vector<std::uint32_t> Nodes;     ///< union-find node of each component
};

/// The state of one repair: the voxel set being repaired (surface, band and added voxels) as a
/// tile mask, the zone, and the voxels the thinning may remove.
class Repair
{
public:
  Repair(const TriangleSoup& soup, const VoxelSet& surface, double bandRadius,
    TopologyRepairStatistics& statistics)
    : Soup(soup)
    , Surface(surface)
    , BandRadius(bandRadius)
    , Statistics(statistics)
    , Classes(TopologyRepairer::OrientationClasses(soup))
  {
  }

  /// Steps 1-4 of the header; false when aborted.
  bool Run(VoxelSet& added, const ProgressHooks& hooks)
  {
    this->LoadSurface();
    if (!this->BuildZone())
    {
      hooks.Progress(1.0);
      return true; // one class everywhere: nothing to repair
    }
    hooks.Progress(0.1);
    if (hooks.Aborted() || !this->CollectBand(hooks) || !this->RepairComplement(hooks))
    {
      return false;
    }
    hooks.Progress(0.5);
    if (!this->Thin(hooks))
    {
      return false;
    }
    hooks.Progress(0.9);
    this->Output(added);
    hooks.Progress(1.0);
    return true;
  }

private:
  std::int32_t ZoneIndex(std::int32_t tile) const
  {
    return tile == TileMask::Absent || std::size_t(tile) >= this->ZoneOfTile.size()
      ? -1
      : this->ZoneOfTile[std::size_t(tile)];
  }

  /// The surface voxels into the mask, with a bit mask per class and the classes present
  /// per tile. The tiles come first, so that the per-tile vectors are sized once.
  void LoadSurface()
  {
    // A surface puts some 40 voxels in a tile it crosses (41 for Data/torus.stl at 256 and
    // 1024): room for a sixteenth of the voxels as tiles rarely grows, and keeps the hash table
    // (written in full when sized) near the size it needs.
    this->Occupied.Reserve(this->Surface.Size() / 16 + 1);
    for (const VoxelKey key : this->Surface.Keys)
    {
      const auto c = UnpackVoxel(key);
      this->Occupied.Set(c[0], c[1], c[2]);
    }
    ResizeOnHugePages(this->TileClasses, this->Occupied.NumberOfTiles());
    ResizeOnHugePages(this->ClassBits, this->Occupied.NumberOfTiles());
    std::array<std::int32_t, 3> lastTile{ { 0, 0, 0 } };
    std::int32_t tile = TileMask::Absent;
    for (std::size_t i = 0; i < this->Surface.Size(); ++i)
    {
      const std::int32_t t = this->Surface.TriangleIds[i];
      if (t < 0 || std::size_t(t) >= this->Classes.size() ||
        this->Classes[std::size_t(t)] == NoClass)
      {
        continue;
      }
      const auto c = UnpackVoxel(this->Surface.Keys[i]);
      const auto tileCoordinates = TileMask::TileOf(c[0], c[1], c[2]);
      if (tile == TileMask::Absent || tileCoordinates != lastTile)
      {
        tile = this->Occupied.Find(tileCoordinates); // a run of keys shares a tile's row
        lastTile = tileCoordinates;
      }
      const std::uint8_t k = this->Classes[std::size_t(t)];
      this->TileClasses[std::size_t(tile)] |= std::uint8_t(1u << k);
      this->ClassBits[std::size_t(tile)][k][std::size_t(c[2] & 7)] |= std::uint64_t(1)
        << ((c[0] & 7) + 8 * (c[1] & 7));
    }
  }

  /**
   * Step 1: the zone, voxel by voxel: the voxels within ZoneMargin of a point that has voxels
   * of two classes within SeamReach. Found in the tiles whose 3 x 3 x 3 tile neighborhood
   * holds two classes (no other tile can have zone voxels); those tiles are created in the
   * mask and every tile's neighbors are cached. False for an empty zone.
   */
  DIG_POPCOUNT_CLONES bool BuildZone()
  {
    TileClassMap dilated;
    for (std::size_t tile = 0; tile < this->TileClasses.size(); ++tile)
    {
      if (this->TileClasses[tile] == 0)
      {
        continue;
      }
      const auto& t = this->Occupied.TileCoordinates(std::int32_t(tile));
      for (int k = 0; k < 27; ++k)
      {
        dilated.Or({ { t[0] + k % 3 - 1, t[1] + (k / 3) % 3 - 1, t[2] + k / 9 - 1 } },
          this->TileClasses[tile]);
      }
    }
    std::vector<std::array<std::int32_t, 3>> near;
    std::vector<std::uint8_t> nearClasses;
    dilated.ForEach([&](const std::array<std::int32_t, 3>& t, std::uint8_t mask) {
      if (__builtin_popcount(mask) >= 2)
      {
        near.push_back(t);
      }
    });
    std::sort(near.begin(), near.end()); // deterministic tile creation order
    std::vector<std::int32_t> nearTiles;
    for (const auto& t : near)
    {
      nearTiles.push_back(this->Occupied.Insert(t));
    }
    this->Occupied.CacheNeighbors();
    // The tiles created just now hold no surface voxel: no class bits (ClassBits not grown).
    this->TileClasses.resize(this->Occupied.NumberOfTiles(), 0);
    const std::size_t surfaceTiles = this->ClassBits.size();

    // Seam points: two classes within SeamReach. Then the zone: within ZoneMargin of one.
    std::vector<TileMask::Layers> seam(this->Occupied.NumberOfTiles(), TileMask::Layers{});
    vtkSMPTools::For(0, vtkIdType(nearTiles.size()), 16, [&](vtkIdType first, vtkIdType last) {
      for (vtkIdType i = first; i < last; ++i)
      {
        const std::int32_t tile = nearTiles[std::size_t(i)];
        std::uint8_t present = 0;
        for (int k = 0; k < 27; ++k)
        {
          const std::int32_t n =
            this->Occupied.Neighbor(tile, k % 3 - 1, (k / 3) % 3 - 1, k / 9 - 1);
          present |= n == TileMask::Absent ? 0 : this->TileClasses[std::size_t(n)];
        }
        TileMask::Layers once{}, twice{};
        for (int c = 0; c < 6; ++c)
        {
          if (!(present >> c & 1u))
          {
            continue;
          }
          const TileMask::Layers reach =
            DilateAround(this->Occupied, tile, SeamReach, [this, c, surfaceTiles](std::int32_t n) {
              return std::size_t(n) < surfaceTiles
                ? &this->ClassBits[std::size_t(n)][std::size_t(c)]
                : nullptr;
            });
          for (int z = 0; z < 8; ++z)
          {
            twice[std::size_t(z)] |= once[std::size_t(z)] & reach[std::size_t(z)];
            once[std::size_t(z)] |= reach[std::size_t(z)];
          }
        }
        seam[std::size_t(tile)] = twice;
      }
    });
    std::vector<TileMask::Layers> zoneBits(nearTiles.size());
    vtkSMPTools::For(0, vtkIdType(nearTiles.size()), 16, [&](vtkIdType first, vtkIdType last) {
      for (vtkIdType i = first; i < last; ++i)
      {
        zoneBits[std::size_t(i)] = DilateAround(this->Occupied, nearTiles[std::size_t(i)],
          ZoneMargin, [&seam](std::int32_t n) { return &seam[std::size_t(n)]; });
      }
    });
    this->ZoneOfTile.assign(this->Occupied.NumberOfTiles(), -1);
    for (std::size_t i = 0; i < nearTiles.size(); ++i)
    {
      if (Any(zoneBits[i]))
      {
        this->ZoneOfTile[std::size_t(nearTiles[i])] = std::int32_t(this->ZoneTiles.size());
        this->ZoneTiles.push_back(nearTiles[i]);
        this->ZoneBits.push_back(zoneBits[i]);
        for (std::uint64_t word : zoneBits[i])
        {
          this->Statistics.ZoneVoxels += std::size_t(__builtin_popcountll(word));
        }
      }
    }
    this->Statistics.ZoneTiles = this->ZoneTiles.size();
    this->ClassBits = std::vector<std::array<TileMask::Layers, 6>>();
    return !this->ZoneTiles.empty();
  }

  /// Is voxel v of zone tile `zone` (a zone index) in the zone?
  bool InZone(std::int32_t zone, const std::array<std::int64_t, 3>& v) const
  {
    return TileMask::TestBit(
      this->ZoneBits[std::size_t(zone)], int(v[0] & 7), int(v[1] & 7), int(v[2] & 7));
  }

  /// Step 2: the zone voxels within BandRadius of a triangle, each with its nearest triangle.
  bool CollectBand(const ProgressHooks& hooks)
  {
    VoxelSet band;
    const bool done = CollectVoxels(
      this->Soup,
      [this](std::int32_t id, const CanonicalTriangle& triangle, VoxelSink& sink) {
        this->EmitBand(id, triangle, sink);
      },
      hooks, band, 0, nullptr, nullptr, 0.1, 0.3);
    if (!done)
    {
      return false;
    }
    this->Statistics.BandVoxels = band.Size();
    this->Candidates.reserve(band.Size() + band.Size() / 8);
    for (std::size_t i = 0; i < band.Size(); ++i)
    {
      const auto c = UnpackVoxel(band.Keys[i]);
      this->Occupied.Set(c[0], c[1], c[2]);
      this->Candidates.push_back(
        Candidate{ band.Keys[i], this->Occupied.Find(TileMask::TileOf(c[0], c[1], c[2])),
          band.TriangleIds[i], band.Labels[i], true, false });
    }
    return true;
  }

  /// The band voxels of one triangle: the columns of its functional plane, tile by tile, the
  /// voxels of each column within BandRadius of the triangle's plane, then the exact distance.
  void EmitBand(std::int32_t id, const CanonicalTriangle& triangle, VoxelSink& sink) const
  {
    const double r = this->BandRadius;
    std::array<std::int64_t, 3> lo, hi;
    for (int a = 0; a < 3; ++a)
    {
      const auto range = triangle.Range(a);
      lo[std::size_t(a)] = CeilToInteger(range[0] - r);
      hi[std::size_t(a)] = FloorToInteger(range[1] + r);
    }
    const int w = triangle.FunctionalAxis;
    const std::array<int, 2> plane = PlaneAxes(w);
    const std::size_t au = std::size_t(plane[0]), av = std::size_t(plane[1]), aw = std::size_t(w);
    // The plane w = h(u, v) = P0_w + gu (u - P0_u) + gv (v - P0_v), with |gu|, |gv| <= 1; a
    // voxel within r of the plane lies within r |n| / |n_w| of it along w.
    const Point3& n = triangle.Normal;
    const double gu = -n[au] / n[aw], gv = -n[av] / n[aw];
    const double thickness = r * std::sqrt(1.0 + gu * gu + gv * gv);
    const Point3& p0 = triangle.P[0];
    auto height = [&](
                    double u, double v) { return p0[aw] + gu * (u - p0[au]) + gv * (v - p0[av]); };
    // The w voxels that can be within r of the plane over the columns [u0, u1] x [v0, v1].
    auto columnRange = [&](std::int64_t u0, std::int64_t u1, std::int64_t v0, std::int64_t v1) {
      const double middle = height(0.5 * double(u0 + u1), 0.5 * double(v0 + v1));
      const double spread =
        0.5 * (std::fabs(gu) * double(u1 - u0) + std::fabs(gv) * double(v1 - v0)) + thickness;
      return std::array<std::int64_t, 2>{ { std::max(lo[aw], CeilToInteger(middle - spread)),
        std::min(hi[aw], FloorToInteger(middle + spread)) } };
    };
    const std::uint8_t axis = std::uint8_t(w);
    for (std::int64_t tu = lo[au] >> TileMask::Shift; tu <= (hi[au] >> TileMask::Shift); ++tu)
    {
      const std::int64_t u0 = std::max(lo[au], tu * TileMask::Size);
      const std::int64_t u1 = std::min(hi[au], tu * TileMask::Size + 7);
      for (std::int64_t tv = lo[av] >> TileMask::Shift; tv <= (hi[av] >> TileMask::Shift); ++tv)
      {
        const std::int64_t v0 = std::max(lo[av], tv * TileMask::Size);
        const std::int64_t v1 = std::min(hi[av], tv * TileMask::Size + 7);
        const auto tileRange = columnRange(u0, u1, v0, v1);
        for (std::int64_t tw = tileRange[0] >> TileMask::Shift;
             tw <= (tileRange[1] >> TileMask::Shift); ++tw)
        {
          std::array<std::int32_t, 3> tileCoordinates;
          tileCoordinates[au] = std::int32_t(tu);
          tileCoordinates[av] = std::int32_t(tv);
          tileCoordinates[aw] = std::int32_t(tw);
          const std::int32_t tile = this->Occupied.Find(tileCoordinates);
          const std::int32_t zone = this->ZoneIndex(tile);
          if (zone < 0)
          {
            continue;
          }
          const TileMask::Layers& bits = this->Occupied.TileBits(tile);
          for (std::int64_t u = u0; u <= u1; ++u)
          {
            for (std::int64_t v = v0; v <= v1; ++v)
            {
              const auto range = columnRange(u, u, v, v);
              const std::int64_t c0 = std::max(range[0], tw * TileMask::Size);
              const std::int64_t c1 = std::min(range[1], tw * TileMask::Size + 7);
              for (std::int64_t h = c0; h <= c1; ++h)
              {
                std::array<std::int64_t, 3> voxel;
                voxel[au] = u;
                voxel[av] = v;
                voxel[aw] = h;
                if (TileMask::TestBit(
                      bits, int(voxel[0] & 7), int(voxel[1] & 7), int(voxel[2] & 7)) ||
                  !this->InZone(zone, voxel))
                {
                  continue; // a surface voxel, or outside the zone
                }
                // Within r <= 1/2 of the triangle: the voxel's cube meets it too.
                const double distance = DistanceToTriangle(
                  triangle.P, { { double(voxel[0]), double(voxel[1]), double(voxel[2]) } });
                if (distance <= r)
                {
                  sink.Emit(voxel, id, QuantizedDistance(distance), axis);
                }
              }
            }
          }
        }
      }
    }
  }

  /// Adds an empty zone voxel as a voxel the thinning may remove again; false when it is not
  /// empty or not in the zone.
  bool Fill(const std::array<std::int32_t, 3>& v)
  {
    const std::int32_t tile = this->Occupied.Find(TileMask::TileOf(v[0], v[1], v[2]));
    const std::int32_t zone = this->ZoneIndex(tile);
    if (zone < 0 || !this->InZone(zone, { { v[0], v[1], v[2] } }) ||
      this->Occupied.Contains(v[0], v[1], v[2]))
    {
      return false;
    }
    this->Occupied.Set(v[0], v[1], v[2]);
    this->Candidates.push_back(
      Candidate{ PackVoxel(v[0], v[1], v[2]), tile, -1, FilledPriority, true, false });
    return true;
  }

  /// Fills `voxels` in key order (so that the result does not depend on how they were found);
  /// returns how many were empty zone voxels.
  std::size_t FillAll(std::vector<std::array<std::int32_t, 3>>& voxels)
  {
    std::sort(voxels.begin(), voxels.end(),
      [](const std::array<std::int32_t, 3>& a, const std::array<std::int32_t, 3>& b) {
        return PackVoxel(a[0], a[1], a[2]) < PackVoxel(b[0], b[1], b[2]);
      });
    std::size_t filled = 0;
    for (const auto& v : voxels)
    {
      filled += this->Fill(v) ? 1 : 0;
    }
    return filled;
  }

  /// Step 3: corner pinches, slivers and pockets of the complement, until none is left.
  bool RepairComplement(const ProgressHooks& hooks)
  {
    for (;;)
    {
      if (hooks.Aborted())
      {
        return false;
      }
      std::vector<std::array<std::int32_t, 3>> pinches;
      std::vector<std::array<std::int32_t, 3>> fills = this->ComplementFills(pinches);
      const std::size_t pinched = this->FillAll(pinches);
      this->Statistics.PinchVoxels += pinched;
      const std::size_t filled = this->FillAll(fills);
      this->Statistics.FilledVoxels += filled;
      if (pinched + filled == 0)
      {
        return true;
      }
    }
  }

  /**
   * The empty zone voxels to fill now: every voxel of a part that is a pocket (a part without
   * an empty 2 x 2 x 2 block whose region has another part to keep), and the slivers (voxels
   * in no empty 2 x 2 x 2 block) of the parts that are open or thick. A region of space that
   * lies wholly in the zone keeps its largest part even when that part is thin.
   *
   * Parts are found tile by tile: the components inside each tile by bit-parallel flood fills,
   * joined across tile faces by a union-find. `pinches` receives, from the same state, the
   * voxels that open the corner pinches.
   */
  DIG_POPCOUNT_CLONES std::vector<std::array<std::int32_t, 3>> ComplementFills(
    std::vector<std::array<std::int32_t, 3>>& pinches)
  {
    const std::size_t tiles = this->ZoneTiles.size();
    std::vector<TileMask::Layers> slivers(tiles);
    std::vector<TileComponents> components(tiles);
    std::vector<std::vector<std::array<std::int32_t, 3>>> tilePinches(tiles);
    vtkSMPTools::For(0, vtkIdType(tiles), 32, [&](vtkIdType first, vtkIdType last) {
      PaddedTile padded;
      for (vtkIdType i = first; i < last; ++i)
      {
        const std::int32_t tile = this->ZoneTiles[std::size_t(i)];
        padded.Load(this->Occupied, tile);
        slivers[std::size_t(i)] = SliverMask(padded);
        const auto& t = this->Occupied.TileCoordinates(tile);
        ForEachCornerPinch(padded, [&](int lx, int ly, int lz) {
          tilePinches[std::size_t(i)].push_back({ { t[0] * TileMask::Size + lx,
            t[1] * TileMask::Size + ly, t[2] * TileMask::Size + lz } });
        });
        TileMask::Layers empty;
        const TileMask::Layers& bits = this->Occupied.TileBits(tile);
        const TileMask::Layers& zone = this->ZoneBits[std::size_t(i)];
        TileMask::Layers outside; // empty voxels of the tile outside the zone
        for (int k = 0; k < 8; ++k)
        {
          empty[std::size_t(k)] = ~bits[std::size_t(k)] & zone[std::size_t(k)];
          outside[std::size_t(k)] = ~bits[std::size_t(k)] & ~zone[std::size_t(k)];
        }
        TileComponents& c = components[std::size_t(i)];
        c.Masks = ComponentsInTile(empty);
        for (const TileMask::Layers& mask : c.Masks)
        {
          const TileMask::Layers grown = Dilate6InTile(mask);
          std::uint64_t touches = 0;
          for (int k = 0; k < 8; ++k)
          {
            touches |= grown[std::size_t(k)] & outside[std::size_t(k)];
          }
          c.OpenInside.push_back(touches != 0 ? 1 : 0);
        }
      }
    });
    std::uint32_t nodes = 0;
    for (auto& c : components)
    {
      c.Nodes.resize(c.Masks.size());
      for (auto& node : c.Nodes)
      {
        node = nodes++;
      }
    }
    DisjointSets sets(nodes);
    std::vector<std::uint8_t> open(nodes, 0);
    // Across the six faces of every zone tile: join with a zone neighbor's components where
    // their face voxels touch, and mark the component open where an empty voxel outside the
    // zone touches it (in the tile, or across a face).
    for (std::size_t i = 0; i < tiles; ++i)
    {
      const std::int32_t tile = this->ZoneTiles[i];
      const TileComponents& here = components[i];
      for (std::size_t k = 0; k < here.Masks.size(); ++k)
      {
        open[here.Nodes[k]] |= here.OpenInside[k];
      }
      for (int axis = 0; axis < 3; ++axis)
      {
        for (const bool upper : { false, true })
        {
          int offset[3] = { 0, 0, 0 };
          offset[axis] = upper ? 1 : -1;
          const std::int32_t neighbor =
            this->Occupied.Neighbor(tile, offset[0], offset[1], offset[2]);
          const std::int32_t neighborZone = this->ZoneIndex(neighbor);
          std::uint64_t outsideEmpty = ~std::uint64_t(0);
          if (neighbor != TileMask::Absent)
          {
            outsideEmpty = ~FaceBits(this->Occupied.TileBits(neighbor), axis, !upper);
            if (neighborZone >= 0)
            {
              outsideEmpty &= ~FaceBits(this->ZoneBits[std::size_t(neighborZone)], axis, !upper);
            }
          }
          for (std::size_t k = 0; k < here.Masks.size(); ++k)
          {
            const std::uint64_t face = FaceBits(here.Masks[k], axis, upper);
            if (face == 0)
            {
              continue;
            }
            open[here.Nodes[k]] |= (face & outsideEmpty) != 0 ? 1 : 0;
            if (neighborZone < 0 || !upper)
            {
              continue; // zone neighbors are joined from their lower side
            }
            const TileComponents& there = components[std::size_t(neighborZone)];
            for (std::size_t m = 0; m < there.Masks.size(); ++m)
            {
              if ((face & FaceBits(there.Masks[m], axis, false)) != 0)
              {
                sets.Unite(here.Nodes[k], there.Nodes[m]);
              }
            }
          }
        }
      }
    }
    // The parts: union-find roots, numbered in zone order.
    std::vector<std::int32_t> partOfRoot(nodes, -1);
    std::vector<ComplementPart> parts;
    std::vector<std::vector<std::int32_t>> partOf(tiles);
    for (std::size_t i = 0; i < tiles; ++i)
    {
      const auto& t = this->Occupied.TileCoordinates(this->ZoneTiles[i]);
      for (std::size_t k = 0; k < components[i].Masks.size(); ++k)
      {
        const TileMask::Layers& mask = components[i].Masks[k];
        const std::uint32_t node = components[i].Nodes[k];
        std::int32_t& part = partOfRoot[sets.Find(node)];
        if (part < 0)
        {
          part = std::int32_t(parts.size());
          ComplementPart created;
          for (int z = 0; z < 8; ++z)
          {
            if (mask[std::size_t(z)] != 0)
            {
              const int bit = __builtin_ctzll(mask[std::size_t(z)]);
              created.Representative = { { t[0] * 8 + (bit & 7), t[1] * 8 + (bit >> 3),
                t[2] * 8 + z } };
              break;
            }
          }
          parts.push_back(created);
        }
        ComplementPart& p = parts[std::size_t(part)];
        p.Open = p.Open || open[node];
        TileMask::Layers thick;
        std::size_t size = 0;
        for (int z = 0; z < 8; ++z)
        {
          thick[std::size_t(z)] = mask[std::size_t(z)] & ~slivers[i][std::size_t(z)];
          size += std::size_t(__builtin_popcountll(mask[std::size_t(z)]));
        }
        p.Thick = p.Thick || Any(thick);
        p.Size += size;
        partOf[i].push_back(part);
      }
    }
    for (const auto& list : tilePinches)
    {
      pinches.insert(pinches.end(), list.begin(), list.end());
    }
    this->AssignRegions(parts);

    // Per region: does it have an open part, and which closed part is its best.
    std::map<int, bool> regionIsOpen;
    std::map<int, std::size_t> best;
    for (std::size_t p = 0; p < parts.size(); ++p)
    {
      const ComplementPart& part = parts[p];
      if (part.Open)
      {
        regionIsOpen[part.Region] = true;
        continue;
      }
      const int region = part.Region < 0 ? -int(p) - 2 : part.Region; // untold: its own region
      auto it = best.find(region);
      if (it == best.end() ||
        std::make_pair(part.Thick, part.Size) >
          std::make_pair(parts[it->second].Thick, parts[it->second].Size))
      {
        best[region] = p;
      }
    }
    std::vector<std::array<std::int32_t, 3>> fills;
    for (std::size_t i = 0; i < tiles; ++i)
    {
      const auto& t = this->Occupied.TileCoordinates(this->ZoneTiles[i]);
      TileMask::Layers fill{};
      for (std::size_t k = 0; k < components[i].Masks.size(); ++k)
      {
        const std::size_t p = std::size_t(partOf[i][k]);
        const ComplementPart& part = parts[p];
        const int region = part.Region < 0 ? -int(p) - 2 : part.Region;
        const bool opened = part.Open || part.Thick; // its slivers go, the rest stays
        const bool kept = opened || (!regionIsOpen[part.Region] && best[region] == p);
        for (int z = 0; z < 8; ++z)
        {
          const std::uint64_t mask = components[i].Masks[k][std::size_t(z)];
          fill[std::size_t(z)] |= !kept ? mask : (opened ? mask & slivers[i][std::size_t(z)] : 0);
        }
      }
      for (int z = 0; z < 8; ++z)
      {
        for (std::uint64_t bits = fill[std::size_t(z)]; bits; bits &= bits - 1)
        {
          const int bit = __builtin_ctzll(bits);
          fills.push_back({ { t[0] * 8 + (bit & 7), t[1] * 8 + (bit >> 3), t[2] * 8 + z } });
        }
      }
    }
    return fills;
  }

  /// The region of every part (by its representative voxel), when the mesh is closed: parts
  /// are only told apart by region where regions mean something. Nothing to do without a
  /// closed part.
  void AssignRegions(std::vector<ComplementPart>& parts)
  {
    const bool anyClosed =
      std::any_of(parts.begin(), parts.end(), [](const ComplementPart& p) { return !p.Open; });
    if (!anyClosed)
    {
      return;
    }
    if (!this->Locator)
    {
      const MeshTopologyResult mesh = MeshTopology::Compute(this->Soup, &this->Shells);
      this->ClosedMesh = mesh.HasGenus();
      this->Locator.reset(new RegionLocator(this->Soup, this->Shells));
    }
    if (!this->ClosedMesh)
    {
      return;
    }
    for (ComplementPart& part : parts)
    {
      const auto& v = part.Representative;
      const auto shells =
        this->Locator->EnclosingShells({ { double(v[0]), double(v[1]), double(v[2]) } });
      part.Region = this->RegionIds.emplace(shells, int(this->RegionIds.size())).first->second;
    }
  }

  /// Step 4: homotopic thinning, farthest first.
  bool Thin(const ProgressHooks& hooks)
  {
    CandidateMap positions(this->Candidates.size());
    for (std::size_t i = 0; i < this->Candidates.size(); ++i)
    {
      positions.Insert(this->Candidates[i].Key, std::int64_t(i));
    }
    std::vector<Candidate>& candidates = this->Candidates;
    auto later = [&candidates](std::int64_t a, std::int64_t b) {
      const Candidate& ca = candidates[std::size_t(a)];
      const Candidate& cb = candidates[std::size_t(b)];
      // std::priority_queue pops the largest: the farthest, then the lowest key.
      return ca.Priority != cb.Priority ? ca.Priority < cb.Priority : ca.Key > cb.Key;
    };
    std::priority_queue<std::int64_t, std::vector<std::int64_t>, decltype(later)> queue(later);
    for (std::size_t i = 0; i < candidates.size(); ++i)
    {
      candidates[i].Queued = true;
      queue.push(std::int64_t(i));
    }
    // The candidates that are present and not queued, on the mask's tiles: a removal finds the
    // neighbors to check again with one neighborhood look-up.
    std::vector<TileMask::Layers> waiting(this->Occupied.NumberOfTiles(), TileMask::Layers{});
    auto setWaiting = [&waiting](const Candidate& c, bool on) {
      const auto v = UnpackVoxel(c.Key);
      std::uint64_t& word = waiting[std::size_t(c.Tile)][std::size_t(v[2] & 7)];
      const std::uint64_t bit = std::uint64_t(1) << ((v[0] & 7) + 8 * (v[1] & 7));
      word = on ? (word | bit) : (word & ~bit);
    };
    std::size_t pops = 0;
    while (!queue.empty())
    {
      if (++pops % 65536 == 0 && hooks.Aborted())
      {
        return false;
      }
      const std::int64_t i = queue.top();
      queue.pop();
      Candidate& candidate = candidates[std::size_t(i)];
      candidate.Queued = false;
      const auto c = UnpackVoxel(candidate.Key);
      if (!IsSimpleVoxel(this->Occupied.Neighborhood(candidate.Tile, c[0], c[1], c[2])))
      {
        setWaiting(candidate, true);
        continue;
      }
      candidate.Present = false;
      this->Occupied.Clear(c[0], c[1], c[2]);
      // Its neighbors' neighborhoods changed: check the waiting candidates among them again.
      std::uint32_t again =
        this->Occupied.NeighborhoodIn(waiting, candidate.Tile, c[0], c[1], c[2]);
      again &= ~(1u << NeighborhoodCentreBit);
      while (again)
      {
        const int bit = __builtin_ctz(again);
        again &= again - 1;
        const std::int64_t j = positions.Find(
          PackVoxel(c[0] + bit % 3 - 1, c[1] + (bit / 3) % 3 - 1, c[2] + bit / 9 - 1));
        Candidate& neighbor = candidates[std::size_t(j)];
        neighbor.Queued = true;
        setWaiting(neighbor, false);
        queue.push(j);
      }
    }
    this->Positions.reset(new CandidateMap(std::move(positions)));
    return true;
  }

  /// The voxels that stay, in key order; filled and pinch voxels take a neighbor's triangle.
  void Output(VoxelSet& added) const
  {
    std::vector<std::int64_t> kept;
    for (std::size_t i = 0; i < this->Candidates.size(); ++i)
    {
      if (this->Candidates[i].Present)
      {
        kept.push_back(std::int64_t(i));
      }
    }
    std::sort(kept.begin(), kept.end(), [this](std::int64_t a, std::int64_t b) {
      return this->Candidates[std::size_t(a)].Key < this->Candidates[std::size_t(b)].Key;
    });
    const auto offsets = NeighborhoodOffsets(26);
    added.Reserve(kept.size());
    for (std::int64_t i : kept)
    {
      const Candidate& candidate = this->Candidates[std::size_t(i)];
      std::int32_t triangle = candidate.TriangleId;
      const auto c = UnpackVoxel(candidate.Key);
      for (std::size_t k = 0; triangle < 0 && k < offsets.size(); ++k)
      {
        const auto& d = offsets[k];
        triangle = this->TriangleAt(PackVoxel(c[0] + d[0], c[1] + d[1], c[2] + d[2]));
      }
      const std::uint8_t axis = triangle >= 0 && this->Classes[std::size_t(triangle)] != NoClass
        ? std::uint8_t(this->Classes[std::size_t(triangle)] / 2)
        : 0;
      added.PushBack(candidate.Key, TopologySteinerLabel, triangle, axis);
    }
    this->Statistics.TopologyVoxels = added.Size();
  }

  /// The triangle of a surface or band voxel, -1 for any other.
  std::int32_t TriangleAt(VoxelKey key) const
  {
    const auto it = std::lower_bound(this->Surface.Keys.begin(), this->Surface.Keys.end(), key);
    if (it != this->Surface.Keys.end() && *it == key)
    {
      return this->Surface.TriangleIds[std::size_t(it - this->Surface.Keys.begin())];
    }
    const std::int64_t j = this->Positions->Find(key);
    return j >= 0 ? this->Candidates[std::size_t(j)].TriangleId : -1;
  }

  const TriangleSoup& Soup;
  const VoxelSet& Surface;
  const double BandRadius;
  TopologyRepairStatistics& Statistics;
  const std::vector<std::uint8_t> Classes;
  TileMask Occupied;
  std::vector<std::uint8_t> TileClasses;
  std::vector<std::array<TileMask::Layers, 6>> ClassBits; ///< per tile: its voxels by class
  std::vector<std::int32_t> ZoneOfTile;   ///< per tile: its zone index, -1 outside the zone
  std::vector<std::int32_t> ZoneTiles;    ///< per zone index: the tile
  std::vector<TileMask::Layers> ZoneBits; ///< per zone index: the tile's zone voxels
  std::vector<Candidate> Candidates;
  std::unique_ptr<CandidateMap> Positions;
  std::vector<std::int32_t> Shells;
  bool ClosedMesh = false;
  std::unique_ptr<RegionLocator> Locator;
  std::map<std::vector<std::int32_t>, int> RegionIds;
};

} // namespace

std::vector<std::uint8_t> TopologyRepairer::OrientationClasses(const TriangleSoup& soup)
{
  std::vector<std::uint8_t> classes(soup.Size(), NoClass);
  vtkSMPTools::For(0, vtkIdType(soup.Size()), [&](vtkIdType first, vtkIdType last) {
    for (vtkIdType t = first; t < last; ++t)
    {
      const CanonicalTriangle triangle = soup.Triangle(std::size_t(t));
      if (triangle.Degenerate)
      {
        continue;
      }
      // The outward normal from the mesh's own vertex order.
      const auto& ids = soup.Triangles[std::size_t(t)];
      const Point3& a = soup.Points[std::size_t(ids[0])];
      const Point3& b = soup.Points[std::size_t(ids[1])];
      const Point3& c = soup.Points[std::size_t(ids[2])];
      const int w = triangle.FunctionalAxis;
      const int u = (w + 1) % 3, v = (w + 2) % 3;
      const double normal = (b[u] - a[u]) * (c[v] - a[v]) - (b[v] - a[v]) * (c[u] - a[u]);
      classes[std::size_t(t)] = std::uint8_t(2 * w + (normal > 0.0 ? 1 : 0));
    }
  });
  return classes;
}

bool TopologyRepairer::Execute(const TriangleSoup& soup, const VoxelSet& surface, VoxelSet& added,
  TopologyRepairStatistics& statistics, const ProgressHooks& hooks) const
{
  statistics = TopologyRepairStatistics();
  added.Clear();
  if (surface.Empty())
  {
    return true;
  }
  Repair repair(soup, surface, this->BandRadius, statistics);
  return repair.Run(added, hooks);
}

} // namespace dig
