// SPDX-License-Identifier: BSD-3-Clause
#include "digTriangleSoup.h"

#include <cstring>

namespace dig
{

std::uint64_t Fingerprint(const TriangleSoup& soup)
{
  // FNV-1a over 64-bit words, with a shift to spread the high bits of each product.
  std::uint64_t hash = 0xcbf29ce484222325ull;
  auto mix = [&hash](std::uint64_t word) {
    hash ^= word;
    hash *= 0x100000001b3ull;
    hash ^= hash >> 29;
  };
  mix(soup.Points.size());
  mix(soup.Triangles.size());
  for (const Point3& p : soup.Points)
  {
    for (double c : p)
    {
      std::uint64_t bits;
      std::memcpy(&bits, &c, sizeof(bits));
      mix(bits);
    }
  }
  for (const auto& t : soup.Triangles)
  {
    for (std::int64_t id : t)
    {
      mix(std::uint64_t(id));
    }
  }
  return hash;
}

} // namespace dig
