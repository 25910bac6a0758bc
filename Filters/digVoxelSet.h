// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digVoxelSet.h
 * @brief The compact voxel list every DIG algorithm works on, and a bit-mask index over it.
 *
 * Voxels live on the integer lattice of scaled space (Documentation/Design.md section 2): voxel (x,
 * y, z) is the closed unit cube centred at (x, y, z). A VoxelSet keeps them as a sorted list of
 * packed keys plus per-voxel attributes (struct of arrays). The key order is z-major, then y, then
 * x, which is the cell order of vtkImageData, so building an image or a bit mask from the list is
 * a single forward pass.
 *
 * VoxelIndex answers "is (x, y, z) in the set, and at which position of the list" in O(1) with
 * one bit per cell of the bounding box plus one 32-bit prefix count per 64 cells, instead of a
 * dense int32 grid (Documentation/Design.md section 9: first-touch memory is the bottleneck here).
 */
#ifndef digVoxelSet_h
#define digVoxelSet_h

#include "DIGFiltersModule.h"
#include "digMemory.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

/// Hot loops that call VoxelIndex::FindLinear get a clone built for the POPCNT instruction,
/// chosen at run time (the package targets baseline x86-64, where popcount is a library call).
#if defined(__GNUC__) && !defined(__clang__) && (defined(__x86_64__) || defined(__i386__))
#define DIG_POPCOUNT_CLONES __attribute__((target_clones("popcnt", "default")))
#else
#define DIG_POPCOUNT_CLONES
#endif

namespace dig
{

using VoxelKey = std::uint64_t;

/// Lattice coordinates must lie in [MinimumCoordinate, MaximumCoordinate] to pack into a key.
constexpr int CoordinateBits = 21;
constexpr std::int32_t MinimumCoordinate = -(1 << (CoordinateBits - 1));
constexpr std::int32_t MaximumCoordinate = (1 << (CoordinateBits - 1)) - 1;

/// Voxel labels, as stored in the `VoxelLabel` cell array.
enum VoxelLabelValue : std::uint8_t
{
  EmptyLabel = 0,
  NaiveLabel = 1,
  SteinerLabel = 2,        ///< a jump's Steiner voxel (the paper's, Lemma 2)
  TopologySteinerLabel = 3 ///< a voxel the topology repair keeps (digTopologyRepair.h)
};

inline VoxelKey PackVoxel(std::int32_t x, std::int32_t y, std::int32_t z)
{
  const VoxelKey mask = (VoxelKey(1) << CoordinateBits) - 1;
  return ((VoxelKey(z - MinimumCoordinate) & mask) << (2 * CoordinateBits)) |
    ((VoxelKey(y - MinimumCoordinate) & mask) << CoordinateBits) |
    (VoxelKey(x - MinimumCoordinate) & mask);
}

inline std::array<std::int32_t, 3> UnpackVoxel(VoxelKey key)
{
  const VoxelKey mask = (VoxelKey(1) << CoordinateBits) - 1;
  return { std::int32_t(key & mask) + MinimumCoordinate,
    std::int32_t((key >> CoordinateBits) & mask) + MinimumCoordinate,
    std::int32_t((key >> (2 * CoordinateBits)) & mask) + MinimumCoordinate };
}

inline bool CoordinateFits(double c)
{
  return c >= MinimumCoordinate && c <= MaximumCoordinate;
}

/// Bits bit, bit + 1 and bit + 2 of a bit array (as bits 0, 1, 2) in one look-up and no branch;
/// the array must have a spare word after the last one in use.
inline unsigned ThreeBitsAt(const std::uint64_t* words, std::int64_t bit)
{
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
  // The two bytes holding the three bits, read unaligned: half the instructions of the words.
  std::uint16_t pair;
  std::memcpy(&pair, reinterpret_cast<const unsigned char*>(words) + (bit >> 3), 2);
  return (unsigned(pair) >> (bit & 7)) & 7u;
#else
  const std::size_t w = std::size_t(bit >> 6);
  const unsigned b = unsigned(bit & 63);
  // Two shifts instead of << (64 - b): a shift by 64 is undefined when b is 0.
  return unsigned(((words[w] >> b) | ((words[w + 1] << 1) << (63 - b))) & 7u);
#endif
}

/**
 * A set of voxels with their attributes, sorted by key, keys unique.
 * TriangleIds holds, per voxel, the lowest id of the triangles that produced it with that label;
 * Axes the functional axis (0, 1, 2) of that triangle.
 */
class DIGFILTERS_EXPORT VoxelSet
{
public:
  std::vector<VoxelKey> Keys;
  std::vector<std::uint8_t> Labels;
  std::vector<std::int32_t> TriangleIds;
  std::vector<std::uint8_t> Axes;

  std::size_t Size() const { return this->Keys.size(); }
  bool Empty() const { return this->Keys.empty(); }
  void Clear();
  void Reserve(std::size_t n);
  void PushBack(VoxelKey key, std::uint8_t label, std::int32_t triangleId, std::uint8_t axis)
  {
    this->Keys.push_back(key);
    this->Labels.push_back(label);
    this->TriangleIds.push_back(triangleId);
    this->Axes.push_back(axis);
  }
  /// n entries (zeros) on huge pages, for a pass that writes them all.
  void Resize(std::size_t n);

  /// Inclusive bounding box of the voxel coordinates: {xmin, xmax, ymin, ymax, zmin, zmax}.
  /// Returns false for an empty set.
  bool GetBounds(std::array<std::int32_t, 6>& bounds) const;

  /// Number of voxels with the given label.
  std::size_t CountLabel(std::uint8_t label) const;

  /// The voxels labelled NaiveLabel, with their attributes, in key order.
  VoxelSet NaiveVoxels() const;
};

/**
 * Bit-mask membership and rank over the bounding box of a VoxelSet, grown by a margin so that
 * every 26-neighbor of a member has a valid linear position (no bounds checks in hot loops).
 */
class DIGFILTERS_EXPORT VoxelIndex
{
public:
  /// Builds the index of `keys` (sorted, unique). `margin` >= 1 cells are added on every side.
  void Build(const std::vector<VoxelKey>& keys, int margin = 1);

  /// Linear position of (x, y, z) in the box; the point must be inside the box.
  std::int64_t Linear(std::int32_t x, std::int32_t y, std::int32_t z) const
  {
    return (std::int64_t(z - this->Origin[2]) * this->Dimensions[1] + (y - this->Origin[1])) *
      this->Dimensions[0] +
      (x - this->Origin[0]);
  }
  bool InBox(std::int32_t x, std::int32_t y, std::int32_t z) const
  {
    return x >= this->Origin[0] && y >= this->Origin[1] && z >= this->Origin[2] &&
      x < this->Origin[0] + this->Dimensions[0] && y < this->Origin[1] + this->Dimensions[1] &&
      z < this->Origin[2] + this->Dimensions[2];
  }
  bool ContainsLinear(std::int64_t linear) const
  {
    return (this->Bits[std::size_t(linear >> 6)] >> (linear & 63)) & 1u;
  }
  /// Position of the voxel in the VoxelSet's list, or -1 when absent.
  std::int64_t FindLinear(std::int64_t linear) const
  {
    const std::uint64_t word = this->Bits[std::size_t(linear >> 6)];
    const std::uint64_t bit = std::uint64_t(1) << (linear & 63);
    if (!(word & bit))
    {
      return -1;
    }
    return std::int64_t(this->Ranks[std::size_t(linear >> 6)]) +
      __builtin_popcountll(word & (bit - 1));
  }
  /// Presence of the cells linear, linear + 1, linear + 2 (bits 0, 1, 2: three neighbors along
  /// x) in one look-up and no branch (Bits has a spare last word, so reads may pass the box).
  unsigned Window3(std::int64_t linear) const { return ThreeBitsAt(this->Bits.data(), linear); }
  /// How many members precede the cell `linear`: its list position when it is a member. The
  /// present cells of a Window3 take consecutive list positions from Rank(linear) on.
  std::int64_t Rank(std::int64_t linear) const
  {
    const std::size_t w = std::size_t(linear >> 6);
    return std::int64_t(this->Ranks[w]) +
      __builtin_popcountll(this->Bits[w] & ((std::uint64_t(1) << (linear & 63)) - 1));
  }
  /// Asks the processor to bring the words that Window3 and Rank read at `linear` into cache.
  /// A search whose queue is in search order, not memory order, calls it for the voxel
  /// SearchPrefetchDistance places ahead of the one it expands.
  void Prefetch(std::int64_t linear) const
  {
    __builtin_prefetch(this->Bits.data() + (linear >> 6));
    __builtin_prefetch(this->Ranks.data() + (linear >> 6));
  }
  /// Position of (x, y, z) in the list, or -1 when absent or outside the box.
  std::int64_t Find(std::int32_t x, std::int32_t y, std::int32_t z) const
  {
    return this->InBox(x, y, z) ? this->FindLinear(this->Linear(x, y, z)) : -1;
  }
  /// Linear position of every list entry, in list order.
  const std::vector<std::int64_t>& GetLinearPositions() const { return this->Positions; }
  /// The linear offsets of the 26 (or 18, 6) neighbors, in a fixed order.
  std::vector<std::int64_t> NeighborOffsets(int connectivity) const;

  std::array<std::int32_t, 3> Origin{ { 0, 0, 0 } };
  std::array<std::int64_t, 3> Dimensions{ { 0, 0, 0 } };

private:
  // Box-sized: huge-page buffers (digMemory.h), which fault in many times faster.
  // Build writes every word once (no zeroing first).
  std::vector<std::uint64_t, UninitializedBufferAllocator<std::uint64_t>> Bits;
  std::vector<std::uint32_t, UninitializedBufferAllocator<std::uint32_t>> Ranks;
  std::vector<std::int64_t> Positions;
};

/// How far ahead in its queue a search prefetches (VoxelIndex::Prefetch): 8 and 16 measured
/// alike, and GeodesicBFS and DrawCycle (digHandleLoops.cxx) ran about a tenth faster with it at
/// Resolution 1024, whose index does not fit in cache.
constexpr std::size_t SearchPrefetchDistance = 8;

/// The lattice offsets of the 6-, 18- or 26-neighborhood (faces first, then edges, then
/// corners), or an empty list for any other connectivity.
DIGFILTERS_EXPORT std::vector<std::array<int, 3>> NeighborhoodOffsets(int connectivity);

} // namespace dig

#endif
