// SPDX-License-Identifier: BSD-3-Clause
#include "digTriangleSoup.h"

#include "digFixedChunks.h"

#include <cstring>
#include <vector>

namespace dig
{

namespace
{
/// FNV-1a over 64-bit words, with a shift to spread the high bits of each product.
inline void Mix(std::uint64_t& hash, std::uint64_t word)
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
      Mix(lanes[lane], word(i + std::size_t(lane)));
    }
  }
  for (; i < last; ++i)
  {
    Mix(lanes[i % 4], word(i));
  }
  std::uint64_t hash = lanes[0];
  for (int lane = 1; lane < 4; ++lane)
  {
    Mix(hash, lanes[lane]);
  }
  return hash;
}

/// The hash of a stream of `count` words, from the hashes of fixed chunks combined in order:
/// the same value for any number of threads.
template <typename Word>
std::uint64_t HashStream(std::size_t count, const Word& word)
{
  constexpr std::size_t chunk = std::size_t(1) << 16;
  std::vector<std::uint64_t> chunkHash(FixedChunkCount(count, chunk));
  ForEachFixedChunk(count, chunk, [&](std::size_t c, std::size_t first, std::size_t last) {
    chunkHash[c] = HashWords(first, last, word);
  });
  std::uint64_t hash = 0xcbf29ce484222325ull;
  Mix(hash, count);
  for (std::uint64_t h : chunkHash)
  {
    Mix(hash, h);
  }
  return hash;
}
} // namespace

std::uint64_t Fingerprint(const TriangleSoup& soup)
{
  std::uint64_t hash = 0xcbf29ce484222325ull;
  Mix(hash, soup.Points.size());
  Mix(hash, soup.Triangles.size());
  Mix(hash, HashStream(3 * soup.Points.size(), [&soup](std::size_t i) {
    std::uint64_t bits;
    std::memcpy(&bits, &soup.Points[i / 3][i % 3], sizeof(bits));
    return bits;
  }));
  Mix(hash, HashStream(3 * soup.Triangles.size(), [&soup](std::size_t i) {
    return std::uint64_t(soup.Triangles[i / 3][i % 3]);
  }));
  return hash;
}

} // namespace dig
