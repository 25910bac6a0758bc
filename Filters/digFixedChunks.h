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

} // namespace dig

#endif
