// SPDX-License-Identifier: BSD-3-Clause
#include "digTriangleSoup.h"

#include "digFixedChunks.h"

#include <cstring>
#include <vector>

namespace dig
{

std::uint64_t Fingerprint(const TriangleSoup& soup)
{
  std::uint64_t hash = 0xcbf29ce484222325ull;
  MixHash(hash, soup.Points.size());
  MixHash(hash, soup.Triangles.size());
  MixHash(hash, HashWordStream(3 * soup.Points.size(), [&soup](std::size_t i) {
    std::uint64_t bits;
    std::memcpy(&bits, &soup.Points[i / 3][i % 3], sizeof(bits));
    return bits;
  }));
  MixHash(hash, HashWordStream(3 * soup.Triangles.size(), [&soup](std::size_t i) {
    return std::uint64_t(soup.Triangles[i / 3][i % 3]);
  }));
  return hash;
}

} // namespace dig
