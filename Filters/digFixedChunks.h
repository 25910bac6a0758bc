// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digFixedChunks.h
 * @brief A parallel loop over fixed chunks of a range, for results that must not depend on the
 * number of threads.
 *
 * The chunks [c * size, min(count, (c + 1) * size)) are cut from the range alone; vtkSMPTools
 * only decides which thread runs which chunk. A pass that writes one result per chunk (a count,
 * a hash, a bounding box), combined afterwards in chunk order, therefore gives the same answer
 * on any number of threads (Documentation/Design.md section 9). A VTK-side internal, like
 * digCollectVoxels.h: only sources include it.
 */
#ifndef digFixedChunks_h
#define digFixedChunks_h

#include <vtkSMPTools.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace dig
{

/// The number of chunks of `size` elements that cover `count` elements.
inline std::size_t FixedChunkCount(std::size_t count, std::size_t size)
{
  return (count + size - 1) / size;
}

/// Calls `body(chunk, first, last)` for every chunk of `size` elements of 0 .. count, in
/// parallel.
template <typename Body>
void ForEachFixedChunk(std::size_t count, std::size_t size, const Body& body)
{
  vtkSMPTools::For(0, vtkIdType(FixedChunkCount(count, size)), [&](vtkIdType begin, vtkIdType end) {
    for (std::size_t c = std::size_t(begin); c < std::size_t(end); ++c)
    {
      body(c, c * size, std::min(count, (c + 1) * size));
    }
  });
}

/// Where each chunk's selected elements start in a compaction: entry c is the number of i in
/// the chunks before c with `selected(i)`, the last entry the total. Counted in parallel per
/// chunk, so the compacted order is the index order on any number of threads.
template <typename Selected>
std::vector<std::size_t> FixedChunkOffsets(
  std::size_t count, std::size_t size, const Selected& selected)
{
  std::vector<std::size_t> start(FixedChunkCount(count, size) + 1, 0);
  ForEachFixedChunk(count, size, [&](std::size_t c, std::size_t first, std::size_t last) {
    std::size_t selectedCount = 0;
    for (std::size_t i = first; i < last; ++i)
    {
      selectedCount += selected(i) ? 1 : 0;
    }
    start[c + 1] = selectedCount;
  });
  for (std::size_t c = 1; c < start.size(); ++c)
  {
    start[c] += start[c - 1];
  }
  return start;
}

/// FNV-1a over 64-bit words, with a shift to spread the high bits of each product.
inline void MixHash(std::uint64_t& hash, std::uint64_t word)
{
  hash ^= word;
  hash *= 0x100000001b3ull;
  hash ^= hash >> 29;
}

/// The hash of words [first, last) of a stream read by `word(i)`, in four interleaved lanes
/// (word i feeds lane i % 4), so that four multiplications are in flight instead of one.
template <typename Word>
std::uint64_t HashWords(std::size_t first, std::size_t last, const Word& word)
{
  std::uint64_t lanes[4] = { 0xcbf29ce484222325ull, 0x84222325cbf29ce4ull, 0x9e3779b97f4a7c15ull,
    0xbf58476d1ce4e5b9ull };
  std::size_t i = first;
  for (; i + 4 <= last; i += 4)
  {
    for (int lane = 0; lane < 4; ++lane)
    {
      MixHash(lanes[lane], word(i + std::size_t(lane)));
    }
  }
  for (; i < last; ++i)
  {
    MixHash(lanes[i % 4], word(i));
  }
  std::uint64_t hash = lanes[0];
  for (int lane = 1; lane < 4; ++lane)
  {
    MixHash(hash, lanes[lane]);
  }
  return hash;
}

/// A 64-bit hash of a stream of `count` words read by `word(i)`, from the hashes of fixed
/// chunks combined in order: the same value for any number of threads. For fingerprints of
/// data (equal data, equal hash), not against adversaries.
template <typename Word>
std::uint64_t HashWordStream(std::size_t count, const Word& word)
{
  constexpr std::size_t chunk = std::size_t(1) << 16;
  std::vector<std::uint64_t> chunkHash(FixedChunkCount(count, chunk));
  ForEachFixedChunk(count, chunk, [&](std::size_t c, std::size_t first, std::size_t last) {
    chunkHash[c] = HashWords(first, last, word);
  });
  std::uint64_t hash = 0xcbf29ce484222325ull;
  MixHash(hash, count);
  for (std::uint64_t h : chunkHash)
  {
    MixHash(hash, h);
  }
  return hash;
}

} // namespace dig

#endif
