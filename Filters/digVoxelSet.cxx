// SPDX-License-Identifier: BSD-3-Clause
#include "digVoxelSet.h"

#include "digFixedChunks.h"

#include <vtkSMPTools.h>

#include <algorithm>

namespace dig
{

void VoxelSet::Clear()
{
  this->Keys.clear();
  this->Labels.clear();
  this->TriangleIds.clear();
  this->Axes.clear();
}

void VoxelSet::Reserve(std::size_t n)
{
  ReserveOnHugePages(this->Keys, n);
  ReserveOnHugePages(this->Labels, n);
  ReserveOnHugePages(this->TriangleIds, n);
  ReserveOnHugePages(this->Axes, n);
}

void VoxelSet::Resize(std::size_t n)
{
  this->Reserve(n);
  this->Keys.resize(n);
  this->Labels.resize(n);
  this->TriangleIds.resize(n);
  this->Axes.resize(n);
}

bool VoxelSet::GetBounds(std::array<std::int32_t, 6>& bounds) const
{
  if (this->Keys.empty())
  {
    return false;
  }
  // z is the most significant part of the key, so the first and last keys bound z.
  const auto first = UnpackVoxel(this->Keys.front());
  const auto last = UnpackVoxel(this->Keys.back());
  bounds = { first[0], first[0], first[1], first[1], first[2], last[2] };
  for (VoxelKey key : this->Keys)
  {
    const auto c = UnpackVoxel(key);
    bounds[0] = std::min(bounds[0], c[0]);
    bounds[1] = std::max(bounds[1], c[0]);
    bounds[2] = std::min(bounds[2], c[1]);
    bounds[3] = std::max(bounds[3], c[1]);
  }
  return true;
}

std::size_t VoxelSet::CountLabel(std::uint8_t label) const
{
  return std::size_t(std::count(this->Labels.begin(), this->Labels.end(), label));
}

VoxelSet VoxelSet::NaiveVoxels() const
{
  VoxelSet result;
  result.Reserve(this->Size());
  for (std::size_t i = 0; i < this->Size(); ++i)
  {
    if (this->Labels[i] == NaiveLabel)
    {
      result.PushBack(this->Keys[i], this->Labels[i], this->TriangleIds[i], this->Axes[i]);
    }
  }
  return result;
}

void VoxelIndex::Build(const std::vector<VoxelKey>& keys, int margin)
{
  margin = std::max(margin, 1);
  this->Bits.clear();
  this->Ranks.clear();
  this->Positions.clear();
  if (keys.empty())
  {
    this->Origin = { 0, 0, 0 };
    this->Dimensions = { 1, 1, 1 };
    this->Bits.assign(1, 0);
    this->Ranks.assign(1, 0);
    return;
  }
  // Every pass runs on fixed chunks of keys or words, so the index is the same for any number
  // of threads. The keys are sorted, so their linear positions increase.
  const std::size_t n = keys.size();
  const std::size_t keyChunk = std::size_t(1) << 16;
  std::vector<std::array<std::int32_t, 6>> chunkBounds(FixedChunkCount(n, keyChunk));
  ForEachFixedChunk(n, keyChunk, [&](std::size_t c, std::size_t first, std::size_t last) {
    auto& b = chunkBounds[c];
    const auto c0 = UnpackVoxel(keys[first]);
    b = { c0[0], c0[0], c0[1], c0[1], c0[2], c0[2] };
    for (std::size_t i = first; i < last; ++i)
    {
      const auto p = UnpackVoxel(keys[i]);
      for (int a = 0; a < 3; ++a)
      {
        b[2 * a] = std::min(b[2 * a], p[a]);
        b[2 * a + 1] = std::max(b[2 * a + 1], p[a]);
      }
    }
  });
  std::array<std::int32_t, 6> bounds = chunkBounds.front();
  for (const auto& b : chunkBounds)
  {
    for (int a = 0; a < 3; ++a)
    {
      bounds[2 * a] = std::min(bounds[2 * a], b[2 * a]);
      bounds[2 * a + 1] = std::max(bounds[2 * a + 1], b[2 * a + 1]);
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    this->Origin[a] = bounds[2 * a] - margin;
    this->Dimensions[a] = std::int64_t(bounds[2 * a + 1]) - bounds[2 * a] + 1 + 2 * margin;
  }
  const std::int64_t cells = this->Dimensions[0] * this->Dimensions[1] * this->Dimensions[2];
  // One spare word, so that Window3 may read past the last cell.
  const std::size_t words = std::size_t((cells + 63) / 64) + 1;
  ResizeOnHugePages(this->Positions, n);
  vtkSMPTools::For(0, vtkIdType(n), [&](vtkIdType first, vtkIdType last) {
    for (std::size_t i = std::size_t(first); i < std::size_t(last); ++i)
    {
      const auto c = UnpackVoxel(keys[i]);
      this->Positions[i] = this->Linear(c[0], c[1], c[2]);
    }
  });
  // Every word and its rank written once, by fixed chunks of words: the positions increase, so
  // the members before a word are the first Ranks[w] positions, and those in it follow.
  this->Bits.resize(words);
  this->Ranks.resize(words);
  const std::size_t wordChunk = std::size_t(1) << 16;
  ForEachFixedChunk(words, wordChunk, [&](std::size_t, std::size_t first, std::size_t last) {
    std::size_t k = std::size_t(
      std::lower_bound(this->Positions.begin(), this->Positions.end(), std::int64_t(first) * 64) -
      this->Positions.begin());
    for (std::size_t w = first; w < last; ++w)
    {
      this->Ranks[w] = std::uint32_t(k);
      const std::int64_t end = std::int64_t(w + 1) * 64;
      std::uint64_t word = 0;
      for (; k < n && this->Positions[k] < end; ++k)
      {
        word |= std::uint64_t(1) << (this->Positions[k] & 63);
      }
      this->Bits[w] = word;
    }
  });
}

std::vector<std::int64_t> VoxelIndex::NeighborOffsets(int connectivity) const
{
  std::vector<std::int64_t> result;
  for (const auto& d : NeighborhoodOffsets(connectivity))
  {
    result.push_back(
      (std::int64_t(d[2]) * this->Dimensions[1] + d[1]) * this->Dimensions[0] + d[0]);
  }
  return result;
}

std::vector<std::array<int, 3>> NeighborhoodOffsets(int connectivity)
{
  std::vector<std::array<int, 3>> result;
  if (connectivity != 6 && connectivity != 18 && connectivity != 26)
  {
    return result;
  }
  for (int order = 1; order <= 3; ++order)
  {
    for (int dz = -1; dz <= 1; ++dz)
    {
      for (int dy = -1; dy <= 1; ++dy)
      {
        for (int dx = -1; dx <= 1; ++dx)
        {
          const int nonZero = (dx != 0) + (dy != 0) + (dz != 0);
          const int allowed = connectivity == 6 ? 1 : (connectivity == 18 ? 2 : 3);
          if (nonZero == order && order <= allowed)
          {
            result.push_back({ dx, dy, dz });
          }
        }
      }
    }
  }
  return result;
}

} // namespace dig
