// SPDX-License-Identifier: BSD-3-Clause
/// @file digDisjointSets.h
/// @brief The union-find the suite's component counts share.
#ifndef digDisjointSets_h
#define digDisjointSets_h

#include "digMemory.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace dig
{

/// Union-find whose root is always the lowest index of its set (larger roots link to smaller),
/// so scanning in order meets every root before the rest of its set.
class DisjointSets
{
public:
  explicit DisjointSets(std::size_t n) { this->Reset(n); }
  /// n singletons 0 .. n - 1.
  void Reset(std::size_t n)
  {
    this->Parents.resize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
      this->Parents[i] = std::uint32_t(i);
    }
  }
  /// A new singleton; returns its index.
  std::uint32_t Add()
  {
    const std::uint32_t node = std::uint32_t(this->Parents.size());
    this->Parents.push_back(node);
    return node;
  }
  /// Makes x a singleton again (for reusing one structure over subsets; x must not be the
  /// parent of an element still in use).
  void Isolate(std::uint32_t x) { this->Parents[x] = x; }
  std::size_t Size() const { return this->Parents.size(); }
  std::uint32_t Find(std::uint32_t x)
  {
    while (this->Parents[x] != x)
    {
      this->Parents[x] = this->Parents[this->Parents[x]]; // path halving
      x = this->Parents[x];
    }
    return x;
  }
  /// Joins the sets of a and b; true when they were different sets.
  bool Unite(std::uint32_t a, std::uint32_t b)
  {
    a = this->Find(a);
    b = this->Find(b);
    if (a == b)
    {
      return false;
    }
    this->Parents[std::max(a, b)] = std::min(a, b);
    return true;
  }
  bool IsRoot(std::uint32_t x) const { return this->Parents[x] == x; }

private:
  std::vector<std::uint32_t, BufferAllocator<std::uint32_t>> Parents; // sized by the voxels
};

} // namespace dig

#endif
