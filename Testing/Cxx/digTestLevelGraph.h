// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digTestLevelGraph.h
 * @brief Test support: the level graph as dig::LevelGraphBuilder::Build first computed it (one
 * voxel at a time, its 26 neighbors looked up twice), and its events as SimplifyEvents first
 * did, kept as the references the builder must equal field for field.
 */
#ifndef digTestLevelGraph_h
#define digTestLevelGraph_h

#include "digLevelGraph.h"
#include "digVoxelSet.h"

#include <cstdint>
#include <string>
#include <vector>

namespace digtest
{

/// LevelGraphBuilder::Build's contract, by the reference algorithm.
void ReferenceLevelGraph(const dig::VoxelIndex& index, const std::vector<dig::VoxelKey>& keys,
  const std::vector<int>& layer, const std::vector<std::int32_t>& distances,
  dig::LevelGraph& graph);

/// LevelGraphBuilder::SimplifyEvents' contract, by the reference algorithm.
dig::LevelGraphEvents ReferenceLevelGraphEvents(const dig::LevelGraph& graph, int persistence);

/// Every field of `actual` equals `expected`'s (doubles to the bit); GoogleTest failures name
/// the first field that differs, with `where`. Returns whether all are equal.
bool ExpectSameLevelGraph(
  const dig::LevelGraph& expected, const dig::LevelGraph& actual, const std::string& where);

/// The same for events.
bool ExpectSameEvents(const dig::LevelGraphEvents& expected, const dig::LevelGraphEvents& actual,
  const std::string& where);

} // namespace digtest

#endif
