// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digDIGCurves.h
 * @brief The DIG of one level-set component: a subset of B(S, xi, s, L) that is a simple 26-path
 * whose piecewise projection on the functional planes is 0-minimal (DIG paper, Lemmas 1 and 2,
 * Theorem 2).
 *
 * Lemma 1, as measured (IsSimple). The walk is cut into pieces: maximal runs of voxels on one
 * functional plane (FunctionalAxis). In its piece, voxel q's neighbors are the nearest walk
 * voxels before and after it with another pixel of that plane (a tandem, two walk voxels on
 * one pixel, is one pixel of the projected path, as in the paper); q is *simple* when those two
 * pixels are 0-adjacent: q' could be removed from the projected 0-path. The ends of a piece (a
 * neighbor on another plane) and of an open walk are not simple. The paper's pieces are per
 * triangle; runs on one plane are stricter (on a fine mesh most runs cross triangle edges).
 * A DIG is 0-minimal when no voxel is simple.
 *
 * Construction, for a component C of B (26-connected, all voxels at distance L):
 *
 * - C goes around (B1(C) >= 1, i.e. chi(C) <= 0): the shortest closed 26-path in C that goes
 *   around once. A ball of C around C's first voxel, grown until its outer shell
 *   {v : d_C(a, v) = r + 1} falls into two or more 26-components with the rest of C connected,
 *   cuts C: the edges from the ball into one shell component are a cocycle, and a closed path
 *   that crosses them an odd number of times is not null-homologous in C. The shortest such
 *   path is a breadth-first search in the double cover of C's 26-graph (the sheet flips on those
 *   edges), from each ball voxel next to that component back to its copy. Being shortest, it is
 *   simple and has no chord (a chord would split it into two closed paths, one of them odd and
 *   shorter): every DIG voxel has exactly two DIG neighbors. It is built on C's naive voxels
 *   first when they go around by themselves, as the paper builds the DIG from N(S), and on all
 *   of C otherwise. A ring too small for any ball to cut (up to 40 voxels, e.g. the 8 voxels
 *   around a voxel of a plane) is searched exhaustively: the shortest chordless cycle that is
 *   not a sum of triangle boundaries of the 26-graph (mod-2 elimination).
 *
 * - Lemma 2, on every simple voxel q between walk neighbors p and r: a Steiner voxel u of C in
 *   tandem with p (u and p face neighbors along p's functional axis, one pixel of F(p)), or
 *   with r, that touches both p and r takes q's place; where it also touches the voxel before p
 *   (after r), it takes p's (r's) place too: the paper's replacement of a voxel pair by one
 *   Steiner voxel. u is a voxel of C, so at the DIG's distance (Theorem 2's containment in B).
 *   SteinerReplacements counts these. Where no tandem exists, another voxel of C touching p and
 *   r takes q's place when that leaves fewer simple voxels near it; and what is still simple on
 *   a closed path is re-routed: the shortest other way through C between the walk voxels four
 *   steps before and after it, within Chebyshev distance 5, that keeps the path simple and
 *   chordless and leaves no simple voxel near the change. Every change keeps the path in C.
 *
 * - C does not go around (B1 = 0: a cap at a maximum, an arc on an open part, and the first
 *   level around a seed that sits on a jump, whose tandem Steiner voxels cap the ring's hole):
 *   a shortest 26-path between two voxels of C far apart (from any voxel the farthest, and from
 *   that the farthest), with Lemma 2 inside.
 *
 * - C branches (B1 >= 2: a saddle level, or a thick level set with a hole): one closed path as
 *   above through the first ball cut, then more through cuts around the voxels farthest from the
 *   paths so far, as long as each new path shares fewer than half its voxels with the earlier
 *   ones, at most B1 paths, and shortest paths joining those that do not meet. Each is simple
 *   and chordless on its own; where two meet, the common voxels have more than two DIG
 *   neighbors.
 *
 * What stays simple (SimplePixels) is where no subset of B can do better. The smallest case
 * found is a jump across an edge shared by two triangles of one functional plane: each
 * triangle's graceful set repairs its own jumps, and this one belongs to neither, so no Steiner
 * voxel bridges it (TestDIGCurves: the seam of a (1,1,1) square at level 1).
 */
#ifndef digDIGCurves_h
#define digDIGCurves_h

#include "DIGFiltersModule.h"
#include "digVoxelSet.h"

#include <array>
#include <cstdint>
#include <vector>

namespace dig
{

/// The DIG drawn in one component of a level set.
struct DIGPaths
{
  std::vector<std::vector<std::int64_t>> Walks; ///< list positions in walking order
  std::vector<std::uint8_t> WalkClosed;         ///< per walk: the last voxel joins the first
  std::size_t SteinerReplacements = 0;
  std::vector<std::int64_t> Replacements; ///< the Steiner voxels Lemma 2 put in
  std::size_t SimplePixels = 0;           ///< simple voxels left, over all walks
  std::vector<std::int64_t> Simple;       ///< those voxels
};

class DIGFILTERS_EXPORT DIGCurveBuilder
{
public:
  /// `index`, `keys`, `labels`, `axes` describe the whole voxel set; `component` (list positions)
  /// is one 26-component of a level set, with Euler characteristic `euler` (of its cubes).
  DIGCurveBuilder(const VoxelIndex& index, const std::vector<VoxelKey>& keys,
    const std::vector<std::uint8_t>& labels, const std::vector<std::uint8_t>& axes);

  DIGPaths Build(const std::vector<std::int64_t>& component, long long euler) const;

  /// Lemma 1: is the voxel at position i of the walk (list positions) simple? A tandem (walk
  /// neighbors on one pixel of F(q)) counts as one pixel.
  bool IsSimple(const std::vector<std::int64_t>& walk, std::size_t i, bool closed) const;

  /// The simple voxels of a walk (closed: every voxel; open: the interior ones).
  std::vector<std::int64_t> SimpleVoxels(const std::vector<std::int64_t>& walk, bool closed) const;

private:
  /// One Build call's state and its passes.
  class Drawing;
  /// The voxel's pixel on the coordinate plane orthogonal to `axis`.
  std::array<int, 2> Pixel(std::int64_t voxel, int axis) const;
  const VoxelIndex& Index;
  const std::vector<VoxelKey>& Keys;
  const std::vector<std::uint8_t>& Labels;
  const std::vector<std::uint8_t>& Axes;
};

} // namespace dig

#endif
