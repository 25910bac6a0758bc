// SPDX-License-Identifier: BSD-3-Clause
#include "digObjectSurface.h"

#include "digDisjointSets.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <vector>

namespace dig
{

std::array<std::int64_t, 6> ObjectGrid::CellBounds() const
{
  std::array<std::int64_t, 6> bounds;
  for (int a = 0; a < 3; ++a)
  {
    bounds[2 * a] = this->FirstVoxel[a];
    bounds[2 * a + 1] = std::int64_t(this->FirstVoxel[a]) + this->Dimensions[a] - 1;
  }
  return bounds;
}

double ObjectGrid::NumberOfCells() const
{
  return double(this->Dimensions[0]) * double(this->Dimensions[1]) * double(this->Dimensions[2]);
}

std::string ObjectGrid::Describe() const
{
  std::ostringstream text;
  auto triple = [&text](const auto& v) { text << v[0] << " x " << v[1] << " x " << v[2]; };
  if (this->Resampled())
  {
    text << "resampled ";
    triple(this->InputDimensions);
    text << " voxels of spacing ";
    triple(this->InputSpacing);
    text << " to ";
    triple(this->Dimensions);
    text << " of spacing " << this->Spacing;
    switch (this->Interpolation)
    {
      case TrilinearValues:
        text << " (trilinear interpolation, then the threshold)";
        break;
      case TrilinearSelection:
        text << " (trilinear interpolation of the selection, then >= 1/2: the volume has values "
                "both below and above the threshold range, which blended would fall inside it)";
        break;
      default:
        text << " (nearest neighbor)";
    }
  }
  else
  {
    text << "no resampling: ";
    triple(this->Dimensions);
    text << " voxels of spacing " << this->Spacing;
  }
  text << "; translated by (" << this->Translation[0] << ", " << this->Translation[1] << ", "
       << this->Translation[2] << ") onto the lattice";
  return text.str();
}

bool PlanObjectGrid(const std::array<std::int64_t, 3>& dimensions,
  const std::array<double, 3>& spacing, const std::array<double, 3>& firstCentre,
  double targetSpacing, ObjectGrid& grid, std::string& error)
{
  grid = ObjectGrid();
  grid.InputDimensions = dimensions;
  grid.InputSpacing = spacing;
  for (int a = 0; a < 3; ++a)
  {
    if (dimensions[a] < 1)
    {
      error = "the volume has no voxels";
      return false;
    }
    if (!(spacing[a] > 0.0) || !std::isfinite(spacing[a]))
    {
      std::ostringstream text;
      text << "the volume's spacing must be positive and finite on every axis (got " << spacing[0]
           << ", " << spacing[1] << ", " << spacing[2] << ")";
      error = text.str();
      return false;
    }
    if (!std::isfinite(firstCentre[a]))
    {
      error = "the volume's origin is not finite";
      return false;
    }
  }
  if (!(targetSpacing >= 0.0) || !std::isfinite(targetSpacing))
  {
    error = "TargetSpacing must be 0 (the smallest spacing) or positive and finite";
    return false;
  }
  const double h =
    targetSpacing > 0.0 ? targetSpacing : std::min(spacing[0], std::min(spacing[1], spacing[2]));
  grid.Spacing = h;
  for (int a = 0; a < 3; ++a)
  {
    grid.ResampledAxes[a] = std::abs(spacing[a] - h) > 1e-6 * h;
    // Samples from the first voxel centre on, up to the last one: floor((n - 1) s / h) + 1, with
    // a little slack so that an exact multiple is not lost to rounding.
    const double samples = grid.ResampledAxes[a]
      ? std::floor(double(dimensions[a] - 1) * spacing[a] / h + 1e-9) + 1.0
      : double(dimensions[a]);
    const double first = std::floor(firstCentre[a] / h + 0.5);
    if (!(samples < 2147483647.0) || !CoordinateFits(first) ||
      !CoordinateFits(first + samples - 1.0))
    {
      std::ostringstream text;
      text << "at spacing " << h << " the volume spans lattice coordinates [" << first << ", "
           << first + samples - 1.0 << "] on axis " << a << ", beyond the supported range ["
           << MinimumCoordinate << ", " << MaximumCoordinate
           << "] (the lattice is anchored at the world origin: a far origin or a tiny spacing)";
      error = text.str();
      return false;
    }
    grid.Dimensions[a] = std::int64_t(samples);
    grid.FirstVoxel[a] = std::int32_t(first);
    grid.Translation[a] = first * h - firstCentre[a];
  }
  return true;
}

namespace
{

using Word = std::uint64_t;

/// The bit masks of one z-layer of the grid: (Ny + 2) rows of WordsPerRow words; voxel (x, y)
/// is bit x + 1 of row y + 1, so the margin bits and rows, which stay 0, are the background
/// around the volume and shifts by one voxel need no bounds checks.
struct LayerShape
{
  std::int64_t Nx = 0, Ny = 0, WordsPerRow = 0, Rows = 0, Words = 0;
  LayerShape(std::int64_t nx, std::int64_t ny)
    : Nx(nx)
    , Ny(ny)
    , WordsPerRow((nx + 2 + 63) / 64)
    , Rows(ny + 2)
    , Words(((nx + 2 + 63) / 64) * (ny + 2))
  {
  }
};

/// Word i of the row shifted so that each bit holds its x + 1 neighbor (the row's words are
/// followed by at least one more word or the end of the row is margin).
inline Word NextBits(const Word* row, std::int64_t i, std::int64_t words)
{
  return (row[i] >> 1) | (i + 1 < words ? row[i + 1] << 63 : 0);
}
/// Word i of the row shifted so that each bit holds its x - 1 neighbor.
inline Word PreviousBits(const Word* row, std::int64_t i)
{
  return (row[i] << 1) | (i > 0 ? row[i - 1] >> 63 : 0);
}

inline long long CountBits(Word w)
{
  return __builtin_popcountll(w);
}

/// Population count of row | (row >> 1): the positions between x - 1 and x (x = 0 .. Nx) where
/// either neighbor is set, i.e. the present elements at the half-integer x positions.
inline long long CountPairs(const Word* row, std::int64_t words)
{
  long long count = 0;
  for (std::int64_t i = 0; i < words; ++i)
  {
    count += CountBits(row[i] | NextBits(row, i, words));
  }
  return count;
}

/**
 * The Euler characteristic of a union of closed cubes, layer by layer. An element of the cubical
 * complex (vertex, edge, face, cube) is present when any of the 1, 2, 4 or 8 voxels around it is;
 * sorting the elements by whether they sit at a voxel or between two voxels on each axis, every
 * kind is a population count of ORs of neighboring rows and layers. Elements inside layer z
 * (cubes, faces normal to x or y, edges along z) are counted by InLayer; elements between
 * layers z and z + 1 (faces normal to z, edges along x or y, vertices) by BetweenLayers.
 */
DIG_POPCOUNT_CLONES
long long InLayerEuler(const Word* layer, const LayerShape& shape, Word* scratch)
{
  const std::int64_t w = shape.WordsPerRow;
  long long euler = 0;
  for (std::int64_t r = 0; r < shape.Rows; ++r)
  {
    const Word* row = layer + r * w;
    for (std::int64_t i = 0; i < w; ++i)
    {
      euler -= CountBits(row[i]); // cubes
    }
    euler += CountPairs(row, w); // faces normal to x
    if (r + 1 < shape.Rows)
    {
      const Word* next = row + w;
      for (std::int64_t i = 0; i < w; ++i)
      {
        scratch[i] = row[i] | next[i];
        euler += CountBits(scratch[i]); // faces normal to y
      }
      euler -= CountPairs(scratch, w); // edges along z
    }
  }
  return euler;
}

/// `below` or `above` may be null (the empty layers outside the volume).
DIG_POPCOUNT_CLONES
long long BetweenLayersEuler(
  const Word* below, const Word* above, const LayerShape& shape, Word* scratch)
{
  const std::int64_t w = shape.WordsPerRow;
  // scratch: the OR of the two layers, row by row, then the OR of two such rows.
  Word* merged = scratch;
  Word* pair = scratch + shape.Words;
  for (std::int64_t i = 0; i < shape.Words; ++i)
  {
    merged[i] = (below ? below[i] : 0) | (above ? above[i] : 0);
  }
  long long euler = 0;
  for (std::int64_t r = 0; r < shape.Rows; ++r)
  {
    const Word* row = merged + r * w;
    for (std::int64_t i = 0; i < w; ++i)
    {
      euler += CountBits(row[i]); // faces normal to z
    }
    euler -= CountPairs(row, w); // edges along y
    if (r + 1 < shape.Rows)
    {
      for (std::int64_t i = 0; i < w; ++i)
      {
        pair[i] = row[i] | row[i + w];
        euler -= CountBits(pair[i]); // edges along x
      }
      euler += CountPairs(pair, w); // vertices
    }
  }
  return euler;
}

/// The runs of set voxels of each row of a layer, along x, in row order.
struct RunLayer
{
  std::vector<std::int32_t> Start;
  std::vector<std::int32_t> End;       ///< inclusive
  std::vector<std::uint32_t> RowBegin; ///< rows + 1 entries

  void Clear()
  {
    this->Start.clear();
    this->End.clear();
    this->RowBegin.clear();
  }
  std::uint32_t Size() const { return std::uint32_t(this->Start.size()); }
};

/// Appends the runs of the rows 1 .. Ny of `layer` to `runs` (voxel x coordinates).
void AppendRuns(const Word* layer, const LayerShape& shape, RunLayer& runs)
{
  const std::int64_t w = shape.WordsPerRow;
  runs.Clear();
  for (std::int64_t r = 1; r <= shape.Ny; ++r)
  {
    runs.RowBegin.push_back(runs.Size());
    const Word* row = layer + r * w;
    Word carry = 0;
    bool inRun = false;
    for (std::int64_t i = 0; i < w; ++i)
    {
      // Bits where the row changes from the bit before: alternately run starts and one past ends.
      Word changes = row[i] ^ ((row[i] << 1) | carry);
      carry = row[i] >> 63;
      while (changes)
      {
        const std::int32_t bit = std::int32_t(i * 64 + __builtin_ctzll(changes));
        changes &= changes - 1;
        if (!inRun)
        {
          runs.Start.push_back(bit - 1);
        }
        else
        {
          runs.End.push_back(bit - 2);
        }
        inRun = !inRun;
      }
    }
    // The margin bit after the row ends every run.
  }
  runs.RowBegin.push_back(runs.Size());
}

/**
 * Components of runs, one z-layer at a time: runs of neighboring rows (row y - 1 of the same
 * layer; rows y - 1 .. y + 1 (26-adjacency) or row y (6-adjacency) of the layer below) that
 * touch are joined. Only two layers are held: each finished layer is renumbered by set, so
 * memory follows the largest layer's runs. Components = runs - successful unions.
 */
class LayeredRunComponents
{
public:
  explicit LayeredRunComponents(int connectivity)
    : Reach(connectivity == 26 ? 1 : 0)
  {
  }

  void AddLayer(const RunLayer& layer)
  {
    const std::uint32_t rows = std::uint32_t(layer.RowBegin.size() - 1);
    this->Sets.Reset(this->OpenSets);
    this->Nodes.resize(layer.Size());
    for (std::uint32_t i = 0; i < layer.Size(); ++i)
    {
      this->Nodes[i] = this->Sets.Add();
    }
    for (std::uint32_t y = 0; y < rows; ++y)
    {
      if (y > 0)
      {
        this->Join(layer, layer.RowBegin[y - 1], layer.RowBegin[y], this->Nodes, layer,
          layer.RowBegin[y], layer.RowBegin[y + 1]);
      }
      if (this->HasBelow)
      {
        const std::int64_t lo = this->Reach ? std::int64_t(y) - 1 : y;
        const std::int64_t hi = this->Reach ? std::int64_t(y) + 1 : y;
        for (std::int64_t yy = std::max<std::int64_t>(lo, 0);
             yy <= std::min<std::int64_t>(hi, std::int64_t(this->Below.RowBegin.size()) - 2); ++yy)
        {
          this->Join(this->Below, this->Below.RowBegin[std::size_t(yy)],
            this->Below.RowBegin[std::size_t(yy + 1)], this->BelowIds, layer, layer.RowBegin[y],
            layer.RowBegin[y + 1]);
        }
      }
    }
    this->Runs += layer.Size();
    // Renumber this layer's runs by set: nodes 0 .. OpenSets - 1 of the next layer.
    const std::uint32_t unset = std::numeric_limits<std::uint32_t>::max();
    this->CompactIds.assign(this->Sets.Size(), unset);
    this->BelowIds.resize(layer.Size());
    this->OpenSets = 0;
    for (std::uint32_t i = 0; i < layer.Size(); ++i)
    {
      std::uint32_t& id = this->CompactIds[this->Sets.Find(this->Nodes[i])];
      if (id == unset)
      {
        id = this->OpenSets++;
      }
      this->BelowIds[i] = id;
    }
    this->Below = layer;
    this->HasBelow = true;
  }

  long long Components() const { return this->Runs - this->Unions; }

private:
  /// Joins the runs a .. aEnd of one row (nodes aNodes) with the runs b .. bEnd of another
  /// (nodes Nodes) that touch: a merge of two sorted interval lists. Runs of one row are at
  /// least one voxel apart, so advancing the one that ends first never skips a contact.
  void Join(const RunLayer& first, std::uint32_t a, std::uint32_t aEnd,
    const std::vector<std::uint32_t>& aNodes, const RunLayer& second, std::uint32_t b,
    std::uint32_t bEnd)
  {
    while (a < aEnd && b < bEnd)
    {
      if (first.Start[a] <= second.End[b] + this->Reach &&
        second.Start[b] <= first.End[a] + this->Reach)
      {
        this->Unions += this->Sets.Unite(aNodes[a], this->Nodes[b]);
      }
      if (first.End[a] < second.End[b])
      {
        ++a;
      }
      else
      {
        ++b;
      }
    }
  }

  const std::int32_t Reach;
  DisjointSets Sets{ 0 };
  std::vector<std::uint32_t> Nodes;    // this layer's runs
  std::vector<std::uint32_t> BelowIds; // set id of each run of the layer below
  std::vector<std::uint32_t> CompactIds;
  RunLayer Below;
  bool HasBelow = false;
  std::uint32_t OpenSets = 0;
  long long Runs = 0;
  long long Unions = 0;
};

/// The background runs of a padded layer (x in -1 .. Nx, rows -1 .. Ny): the gaps between the
/// set's runs, and whole rows on the padding (`set` null: the padding layers).
void ComplementRuns(const RunLayer* set, std::int64_t nx, std::int64_t ny, RunLayer& background)
{
  background.Clear();
  auto fullRow = [&]() {
    background.RowBegin.push_back(background.Size());
    background.Start.push_back(-1);
    background.End.push_back(std::int32_t(nx));
  };
  fullRow();
  for (std::int64_t y = 0; y < ny; ++y)
  {
    if (!set)
    {
      fullRow();
      continue;
    }
    background.RowBegin.push_back(background.Size());
    std::int32_t cursor = -1;
    for (std::uint32_t i = set->RowBegin[std::size_t(y)]; i < set->RowBegin[std::size_t(y + 1)];
         ++i)
    {
      background.Start.push_back(cursor);
      background.End.push_back(set->Start[i] - 1);
      cursor = set->End[i] + 1;
    }
    background.Start.push_back(cursor);
    background.End.push_back(std::int32_t(nx));
  }
  fullRow();
  background.RowBegin.push_back(background.Size());
}

/// B0 (26-components), complement components (6, in the padded box), B2 and B1 of a set given
/// by its runs per layer and its Euler characteristic.
VoxelTopologyResult TopologyOfRuns(const std::vector<RunLayer>& layers, std::int64_t nx,
  std::int64_t ny, long long euler, std::size_t voxels)
{
  VoxelTopologyResult result;
  result.NumberOfVoxels = voxels;
  result.EulerCharacteristic = euler;
  LayeredRunComponents set(26);
  LayeredRunComponents background(6);
  RunLayer gaps;
  ComplementRuns(nullptr, nx, ny, gaps);
  background.AddLayer(gaps);
  for (const RunLayer& layer : layers)
  {
    set.AddLayer(layer);
    ComplementRuns(&layer, nx, ny, gaps);
    background.AddLayer(gaps);
  }
  ComplementRuns(nullptr, nx, ny, gaps);
  background.AddLayer(gaps);
  result.B0 = set.Components();
  result.ComplementComponents = background.Components();
  result.B2 = result.ComplementComponents - 1;
  result.B1 = result.B0 + result.B2 - result.EulerCharacteristic;
  result.IsSeparating = result.B2 >= 1;
  return result;
}

/// Where a grid coordinate samples the input along one axis: the nearest sample (Lower, weight
/// 0) or the two samples around it and the weight of the upper one.
struct AxisSampling
{
  std::vector<std::int64_t> Lower, Upper;
  std::vector<double> Weight;

  void Build(
    std::int64_t samples, std::int64_t inputSamples, double ratio, bool resampled, bool linear)
  {
    this->Lower.resize(std::size_t(samples));
    this->Upper.resize(std::size_t(samples));
    this->Weight.assign(std::size_t(samples), 0.0);
    for (std::int64_t m = 0; m < samples; ++m)
    {
      const double t = resampled ? double(m) * ratio : double(m);
      std::int64_t lower =
        resampled ? std::int64_t(linear ? std::floor(t) : std::floor(t + 0.5)) : m;
      lower = std::min(std::max<std::int64_t>(lower, 0), inputSamples - 1);
      this->Lower[std::size_t(m)] = lower;
      this->Upper[std::size_t(m)] = std::min(lower + 1, inputSamples - 1);
      if (resampled && linear)
      {
        this->Weight[std::size_t(m)] = std::min(std::max(t - double(lower), 0.0), 1.0);
      }
    }
  }
};

/// Fills the bits of grid layer z from the volume: the voxels whose (resampled) value the
/// selection accepts.
template <typename T>
void SampleLayer(const T* values, const std::array<std::int64_t, 3>& dims, const ObjectGrid& grid,
  const LayerShape& shape, const std::array<AxisSampling, 3>& axes,
  const ObjectSelection& selection, std::int64_t z, Word* layer, std::vector<double>& rowValues)
{
  const std::int64_t nx = shape.Nx;
  const std::int64_t w = shape.WordsPerRow;
  const std::size_t zi = std::size_t(z);
  const bool nearest = grid.Interpolation == ObjectGrid::NearestNeighbor || !grid.Resampled();
  const bool blendSelection = grid.Interpolation == ObjectGrid::TrilinearSelection;
  std::fill(layer, layer + shape.Words, Word(0));
  auto inputRow = [&](std::int64_t iy, std::int64_t iz) {
    return values + (iz * dims[1] + iy) * dims[0];
  };
  for (std::int64_t y = 0; y < shape.Ny; ++y)
  {
    const std::size_t yi = std::size_t(y);
    Word* row = layer + (y + 1) * w;
    auto setBits = [&](auto accepts) {
      for (std::int64_t i = 0; i < w; ++i)
      {
        // Word i holds voxels x = 64 i - 1 .. 64 i + 62.
        const std::int64_t first = std::max<std::int64_t>(64 * i - 1, 0);
        const std::int64_t last = std::min<std::int64_t>(64 * i + 62, nx - 1);
        Word bits = 0;
        for (std::int64_t x = first; x <= last; ++x)
        {
          bits |= Word(accepts(x)) << (x + 1 - 64 * i);
        }
        row[i] = bits;
      }
    };
    if (nearest)
    {
      const T* in = inputRow(axes[1].Lower[yi], axes[2].Lower[zi]);
      if (!grid.ResampledAxes[0])
      {
        setBits([&](std::int64_t x) { return selection.Contains(double(in[x])); });
      }
      else
      {
        const std::int64_t* ix = axes[0].Lower.data();
        setBits([&](std::int64_t x) { return selection.Contains(double(in[ix[x]])); });
      }
      continue;
    }
    // Trilinear: blend the four input rows around (y, z), then along x.
    const double wy = axes[1].Weight[yi], wz = axes[2].Weight[zi];
    const T* r00 = inputRow(axes[1].Lower[yi], axes[2].Lower[zi]);
    const T* r10 = inputRow(axes[1].Upper[yi], axes[2].Lower[zi]);
    const T* r01 = inputRow(axes[1].Lower[yi], axes[2].Upper[zi]);
    const T* r11 = inputRow(axes[1].Upper[yi], axes[2].Upper[zi]);
    const double w00 = (1 - wy) * (1 - wz), w10 = wy * (1 - wz), w01 = (1 - wy) * wz, w11 = wy * wz;
    auto value = [&](const T* in, std::int64_t ix) {
      return blendSelection ? (selection.Contains(double(in[ix])) ? 1.0 : 0.0) : double(in[ix]);
    };
    auto blended = [&](std::int64_t ix) {
      return w00 * value(r00, ix) + w10 * value(r10, ix) + w01 * value(r01, ix) +
        w11 * value(r11, ix);
    };
    rowValues.resize(std::size_t(nx));
    for (std::int64_t x = 0; x < nx; ++x)
    {
      const std::size_t xi = std::size_t(x);
      const double wx = axes[0].Weight[xi];
      const double lower = blended(axes[0].Lower[xi]);
      rowValues[xi] = wx == 0.0 ? lower : (1 - wx) * lower + wx * blended(axes[0].Upper[xi]);
    }
    if (blendSelection)
    {
      setBits([&](std::int64_t x) { return rowValues[std::size_t(x)] >= 0.5; });
    }
    else
    {
      setBits([&](std::int64_t x) { return selection.Contains(rowValues[std::size_t(x)]); });
    }
  }
}

/// The interior of layer z: object voxels whose 6 neighbors are object voxels.
void InteriorLayer(
  const Word* below, const Word* layer, const Word* above, const LayerShape& shape, Word* interior)
{
  const std::int64_t w = shape.WordsPerRow;
  std::fill(interior, interior + shape.Words, Word(0));
  for (std::int64_t r = 1; r <= shape.Ny; ++r)
  {
    const Word* row = layer + r * w;
    for (std::int64_t i = 0; i < w; ++i)
    {
      interior[r * w + i] = row[i] & PreviousBits(row, i) & NextBits(row, i, w) & row[i - w] &
        row[i + w] & below[r * w + i] & above[r * w + i];
    }
  }
}

/// `out` = the 26-dilation of the middle layer of `layers` (three consecutive layers).
void Dilate26(const Word* below, const Word* layer, const Word* above, const LayerShape& shape,
  Word* merged, Word* out)
{
  const std::int64_t w = shape.WordsPerRow;
  for (std::int64_t i = 0; i < shape.Words; ++i)
  {
    merged[i] = below[i] | layer[i] | above[i];
  }
  std::fill(out, out + shape.Words, Word(0));
  for (std::int64_t r = 1; r <= shape.Ny; ++r)
  {
    Word* row = out + r * w;
    for (std::int64_t i = 0; i < w; ++i)
    {
      row[i] = merged[(r - 1) * w + i] | merged[r * w + i] | merged[(r + 1) * w + i];
    }
    // Along x, from a copy of the row's words (the shifts read the neighboring words).
    Word carry = 0;
    for (std::int64_t i = 0; i < w; ++i)
    {
      const Word word = row[i];
      const Word next = i + 1 < w ? row[i + 1] : 0;
      row[i] = word | (word << 1) | carry | (word >> 1) | (next << 63);
      carry = word >> 63;
    }
  }
}

/// The functional axis of surface voxel (x, y) of the middle layer: the largest component of
/// the mask's 3-D Sobel gradient; ties to the lowest axis; a zero gradient falls back to the axis
/// with the most background face neighbors.
std::uint8_t SurfaceAxis(
  const Word* const layers[3], const LayerShape& shape, std::int64_t x, std::int64_t y)
{
  // Per 3-bit row pattern (bits x - 1, x, x + 1): the difference and the (1, 2, 1) smoothing.
  static constexpr int difference[8] = { 0, -1, 0, -1, 1, 0, 1, 0 };
  static constexpr int smooth[8] = { 0, 1, 2, 3, 1, 2, 3, 4 };
  const std::int64_t w = shape.WordsPerRow;
  int g[3] = { 0, 0, 0 };
  unsigned centre[3][3];
  for (int dz = -1; dz <= 1; ++dz)
  {
    for (int dy = -1; dy <= 1; ++dy)
    {
      const unsigned bits = ThreeBitsAt(layers[dz + 1] + (y + 1 + dy) * w, x);
      centre[dz + 1][dy + 1] = bits;
      const int weightY = 2 - std::abs(dy), weightZ = 2 - std::abs(dz);
      g[0] += difference[bits] * weightY * weightZ;
      g[1] += dy * smooth[bits] * weightZ;
      g[2] += dz * smooth[bits] * weightY;
    }
  }
  int best = 0;
  for (int a = 1; a < 3; ++a)
  {
    if (std::abs(g[a]) > std::abs(g[best]))
    {
      best = a;
    }
  }
  if (g[best] != 0)
  {
    return std::uint8_t(best);
  }
  const unsigned middle = centre[1][1];
  const int background[3] = { 2 - int(middle & 1u) - int((middle >> 2) & 1u),
    2 - int((centre[1][0] >> 1) & 1u) - int((centre[1][2] >> 1) & 1u),
    2 - int((centre[0][1] >> 1) & 1u) - int((centre[2][1] >> 1) & 1u) };
  best = 0;
  for (int a = 1; a < 3; ++a)
  {
    if (background[a] > background[best])
    {
      best = a;
    }
  }
  return std::uint8_t(best);
}

/// What one slab of layers produced.
struct SlabOutput
{
  std::vector<VoxelKey> Keys;
  std::vector<std::uint8_t> Axes;
  long long ObjectEuler = 0, SurfaceEuler = 0;
  std::size_t ObjectVoxels = 0, ThinVoxels = 0;
};

/// The per-slab work: sampling, interior, surface, thin voxels, Euler terms, runs and the
/// surface voxels of layers z0 .. z1 - 1.
template <typename T>
DIG_POPCOUNT_CLONES void ProcessSlab(const ScalarVolume& volume, const ObjectGrid& grid,
  const std::array<AxisSampling, 3>& axes, const ObjectSelection& selection, std::int64_t z0,
  std::int64_t z1, std::vector<RunLayer>& objectRuns, std::vector<RunLayer>& surfaceRuns,
  SlabOutput& out)
{
  const T* values = static_cast<const T*>(volume.Values);
  const std::int64_t nz = grid.Dimensions[2];
  const LayerShape shape(grid.Dimensions[0], grid.Dimensions[1]);
  const std::int64_t words = shape.Words;
  const std::int64_t w = shape.WordsPerRow;
  // A spare word after each buffer for ThreeBitsAt.
  auto buffer = [&]() { return std::vector<Word>(std::size_t(words + 1), 0); };
  // Rolling object layers z - 2 .. z + 2 and interior layers z - 1 .. z + 1, by z mod 5 and 3.
  std::vector<std::vector<Word>> object(5), interior(3);
  for (auto& b : object)
  {
    b = buffer();
  }
  for (auto& b : interior)
  {
    b = buffer();
  }
  const std::vector<Word> empty = buffer();
  std::vector<Word> surface = buffer(), surfaceBelow = buffer(), dilated = buffer();
  std::vector<Word> scratch(std::size_t(2 * words + 1), 0);
  std::vector<double> rowValues;
  auto objectLayer = [&](std::int64_t z) -> const Word* {
    return z < 0 || z >= nz ? empty.data() : object[std::size_t((z + 5) % 5)].data();
  };
  auto interiorLayer = [&](std::int64_t z) -> Word* {
    return interior[std::size_t((z + 3) % 3)].data();
  };
  auto sample = [&](std::int64_t z) {
    if (z >= 0 && z < nz)
    {
      SampleLayer(values, volume.Dimensions, grid, shape, axes, selection, z,
        object[std::size_t((z + 5) % 5)].data(), rowValues);
    }
  };
  auto computeInterior = [&](std::int64_t z) {
    Word* target = interiorLayer(z);
    if (z < 0 || z >= nz)
    {
      std::fill(target, target + words, Word(0));
      return;
    }
    InteriorLayer(objectLayer(z - 1), objectLayer(z), objectLayer(z + 1), shape, target);
  };
  auto surfaceOf = [&](std::int64_t z, Word* target) {
    const Word* o = objectLayer(z);
    const Word* in = interiorLayer(z);
    for (std::int64_t i = 0; i < words; ++i)
    {
      target[i] = o[i] & ~in[i];
    }
  };

  for (std::int64_t z = z0 - 2; z <= std::min(z0 + 1, nz - 1); ++z)
  {
    sample(z);
  }
  computeInterior(z0 - 1);
  computeInterior(z0);
  // The surface layer below z0, for the Euler terms between z0 - 1 and z0.
  if (z0 > 0)
  {
    surfaceOf(z0 - 1, surfaceBelow.data());
  }
  else
  {
    std::fill(surfaceBelow.begin(), surfaceBelow.end(), Word(0));
  }
  for (std::int64_t z = z0; z < z1; ++z)
  {
    sample(z + 2);
    computeInterior(z + 1);
    surfaceOf(z, surface.data());
    Dilate26(interiorLayer(z - 1), interiorLayer(z), interiorLayer(z + 1), shape, scratch.data(),
      dilated.data());
    const Word* o = objectLayer(z);
    for (std::int64_t i = 0; i < words; ++i)
    {
      out.ThinVoxels += std::size_t(CountBits(surface[i] & ~dilated[i]));
      out.ObjectVoxels += std::size_t(CountBits(o[i]));
    }
    out.ObjectEuler += InLayerEuler(o, shape, scratch.data()) +
      BetweenLayersEuler(z > 0 ? objectLayer(z - 1) : nullptr, o, shape, scratch.data());
    out.SurfaceEuler += InLayerEuler(surface.data(), shape, scratch.data()) +
      BetweenLayersEuler(
        z > 0 ? surfaceBelow.data() : nullptr, surface.data(), shape, scratch.data());
    if (z == nz - 1)
    {
      out.ObjectEuler += BetweenLayersEuler(o, nullptr, shape, scratch.data());
      out.SurfaceEuler += BetweenLayersEuler(surface.data(), nullptr, shape, scratch.data());
    }
    AppendRuns(o, shape, objectRuns[std::size_t(z)]);
    AppendRuns(surface.data(), shape, surfaceRuns[std::size_t(z)]);

    const Word* neighborhood[3] = { objectLayer(z - 1), o, objectLayer(z + 1) };
    for (std::int64_t y = 0; y < shape.Ny; ++y)
    {
      const Word* row = surface.data() + (y + 1) * w;
      for (std::int64_t i = 0; i < w; ++i)
      {
        Word bits = row[i];
        while (bits)
        {
          const std::int64_t x = i * 64 + __builtin_ctzll(bits) - 1;
          bits &= bits - 1;
          out.Keys.push_back(PackVoxel(grid.FirstVoxel[0] + std::int32_t(x),
            grid.FirstVoxel[1] + std::int32_t(y), grid.FirstVoxel[2] + std::int32_t(z)));
          out.Axes.push_back(SurfaceAxis(neighborhood, shape, x, y));
        }
      }
    }
    std::swap(surface, surfaceBelow);
  }
}

template <typename Function>
bool DispatchType(int type, Function&& function)
{
  switch (type)
  {
    case ScalarVolume::Int8:
      function(std::int8_t());
      return true;
    case ScalarVolume::UInt8:
      function(std::uint8_t());
      return true;
    case ScalarVolume::Int16:
      function(std::int16_t());
      return true;
    case ScalarVolume::UInt16:
      function(std::uint16_t());
      return true;
    case ScalarVolume::Int32:
      function(std::int32_t());
      return true;
    case ScalarVolume::UInt32:
      function(std::uint32_t());
      return true;
    case ScalarVolume::Int64:
      function(std::int64_t());
      return true;
    case ScalarVolume::UInt64:
      function(std::uint64_t());
      return true;
    case ScalarVolume::Float32:
      function(float());
      return true;
    case ScalarVolume::Float64:
      function(double());
      return true;
    default:
      return false;
  }
}

/// True when some value of `volume` is below the selection's range and some above it (NaN is
/// neither), so that blending two values outside the range can give one inside it.
bool HasValuesOnBothSides(const ScalarVolume& volume, const ObjectSelection& selection)
{
  const std::int64_t count = volume.Dimensions[0] * volume.Dimensions[1] * volume.Dimensions[2];
  std::atomic<bool> below{ false }, above{ false };
  DispatchType(volume.Type, [&](auto zero) {
    using T = decltype(zero);
    const T* values = static_cast<const T*>(volume.Values);
    if (selection.Lower <= double(std::numeric_limits<T>::lowest()) ||
      selection.Upper >= double(std::numeric_limits<T>::max()))
    {
      return; // no value of the type lies beyond the range on that side (the default range)
    }
    vtkSMPTools::For(0, count, std::int64_t(1) << 20, [&](std::int64_t first, std::int64_t last) {
      if (below.load(std::memory_order_relaxed) && above.load(std::memory_order_relaxed))
      {
        return; // known already
      }
      bool anyBelow = false, anyAbove = false;
      for (std::int64_t i = first; i < last; ++i)
      {
        const double v = double(values[i]);
        anyBelow = anyBelow || v < selection.Lower;
        anyAbove = anyAbove || v > selection.Upper;
      }
      if (anyBelow)
      {
        below.store(true, std::memory_order_relaxed);
      }
      if (anyAbove)
      {
        above.store(true, std::memory_order_relaxed);
      }
    });
  });
  return below.load() && above.load();
}
} // namespace

void ObjectSurfaceExtractor::ClassifyShell(ObjectSurfaceResult& result)
{
  VoxelTopologyResult& surface = result.SurfaceTopology;
  const VoxelTopologyResult& solid = result.SolidTopology;
  surface.Genus = -1;
  surface.IsSeparating = false;
  if (surface.NumberOfVoxels == 0)
  {
    surface.GenusNote = "the object is empty: no voxel of the volume is selected";
    return;
  }
  const bool closedShells = surface.B0 == surface.B2 && surface.B1 >= 0 && surface.B1 % 2 == 0;
  const bool componentsMatch = surface.B0 == solid.B0 + solid.B2;
  const bool eulerMatches = surface.EulerCharacteristic == 2 * solid.EulerCharacteristic;
  const bool relationHolds = closedShells && componentsMatch && eulerMatches;
  std::ostringstream note;
  std::ostringstream thin;
  if (result.ThinVoxels > 0)
  {
    thin << result.ThinVoxels
         << " surface voxels have no interior voxel among their 26 neighbors (the object is under "
            "3 voxels thick there: a sheet, a thin handle, a sharp edge or a bump)";
  }
  if (relationHolds)
  {
    surface.IsSeparating = true;
    surface.Genus = surface.B1 / 2;
    note << (surface.B0 == 1 ? "one closed shell" : std::to_string(surface.B0) + " closed shells")
         << ", one per component and cavity of the solid: chi(surface) = 2 chi(solid), genus = "
            "SolidB1";
    if (result.ThinVoxels > 0)
    {
      note << "; " << thin.str() << ", where the shell's topology is the solid's all the same";
    }
  }
  else
  {
    if (result.ThinVoxels > 0)
    {
      note << thin.str() << ": the surface voxels are no separating shell there";
    }
    else if (!closedShells)
    {
      note << "the surface voxels are not a union of closed shells: parts of the object touch "
              "through a face, an edge or a corner, or meet in a neck too narrow to hold an "
              "interior voxel";
    }
    else
    {
      note << "the surface's closed shells do not bound the solid";
    }
    note << " (surface B0 " << surface.B0 << ", B1 " << surface.B1 << ", B2 " << surface.B2
         << ", chi " << surface.EulerCharacteristic << "; solid B0 + B2 " << solid.B0 + solid.B2
         << ", 2 chi " << 2 * solid.EulerCharacteristic
         << "); genus unknown: SolidB1 counts the solid's tunnels";
  }
  surface.GenusNote = note.str();
}

bool ObjectSurfaceExtractor::Execute(const ScalarVolume& volume, ObjectSurfaceResult& result,
  std::string& error, const ProgressHooks& hooks) const
{
  result = ObjectSurfaceResult();
  error.clear();
  if (!volume.Values)
  {
    error = "the volume has no values";
    return false;
  }
  if (!PlanObjectGrid(volume.Dimensions, volume.Spacing, volume.FirstCentre, this->TargetSpacing,
        result.Grid, error))
  {
    return false;
  }
  ObjectGrid& grid = result.Grid;
  if (double(grid.Dimensions[0]) * double(grid.Dimensions[1]) >= 4.0e9)
  {
    error = "a layer of the grid holds more than 4e9 voxels (its runs are counted in 32 bits)";
    return false;
  }
  const bool linear = this->Selection.Mode == ObjectSelection::Threshold;
  grid.Interpolation = !linear ? ObjectGrid::NearestNeighbor
    : grid.Resampled() && HasValuesOnBothSides(volume, this->Selection)
    ? ObjectGrid::TrilinearSelection
    : ObjectGrid::TrilinearValues;
  std::array<AxisSampling, 3> axes;
  for (int a = 0; a < 3; ++a)
  {
    axes[a].Build(grid.Dimensions[a], volume.Dimensions[a], grid.Spacing / volume.Spacing[a],
      grid.ResampledAxes[a], linear);
  }
  const std::int64_t nz = grid.Dimensions[2];
  std::vector<RunLayer> objectRuns(static_cast<std::size_t>(nz)),
    surfaceRuns(static_cast<std::size_t>(nz));

  // Slabs of layers, several per thread for balance and frequent progress, but long enough
  // that the two layers each slab samples again on either side cost little; processed in
  // waves of one slab per thread, so that progress and abort are handled on the calling thread.
  const std::int64_t threads = std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
  const std::int64_t slabLayers =
    std::min<std::int64_t>(std::max<std::int64_t>((nz + 8 * threads - 1) / (8 * threads), 16), 128);
  const std::int64_t slabs = (nz + slabLayers - 1) / slabLayers;
  std::vector<SlabOutput> outputs(static_cast<std::size_t>(slabs));
  const std::int64_t wave = threads;
  bool aborted = false;
  const bool known = DispatchType(volume.Type, [&](auto zero) {
    using T = decltype(zero);
    for (std::int64_t first = 0; first < slabs && !aborted; first += wave)
    {
      const std::int64_t last = std::min(first + wave, slabs);
      vtkSMPTools::For(first, last, 1, [&](std::int64_t begin, std::int64_t end) {
        for (std::int64_t s = begin; s < end; ++s)
        {
          const std::int64_t z0 = s * slabLayers, z1 = std::min(z0 + slabLayers, nz);
          ProcessSlab<T>(volume, grid, axes, this->Selection, z0, z1, objectRuns, surfaceRuns,
            outputs[std::size_t(s)]);
        }
      });
      hooks.Progress(0.8 * double(last) / double(slabs));
      aborted = hooks.Aborted();
    }
  });
  if (!known)
  {
    error = "the volume's value type is not supported";
    return false;
  }
  if (aborted)
  {
    return false;
  }

  std::size_t surfaceVoxels = 0;
  long long objectEuler = 0, surfaceEuler = 0;
  std::size_t objectVoxels = 0;
  for (const SlabOutput& out : outputs)
  {
    surfaceVoxels += out.Keys.size();
    objectEuler += out.ObjectEuler;
    surfaceEuler += out.SurfaceEuler;
    objectVoxels += out.ObjectVoxels;
    result.ThinVoxels += out.ThinVoxels;
  }
  VoxelSet& surface = result.Surface;
  surface.Keys.reserve(surfaceVoxels);
  surface.Axes.reserve(surfaceVoxels);
  for (SlabOutput& out : outputs)
  {
    surface.Keys.insert(surface.Keys.end(), out.Keys.begin(), out.Keys.end());
    surface.Axes.insert(surface.Axes.end(), out.Axes.begin(), out.Axes.end());
    out = SlabOutput();
  }
  surface.Labels.assign(surfaceVoxels, NaiveLabel);
  surface.TriangleIds.assign(surfaceVoxels, -1);
  if (hooks.Aborted())
  {
    return false;
  }

  const std::int64_t nx = grid.Dimensions[0], ny = grid.Dimensions[1];
  result.SolidTopology = TopologyOfRuns(objectRuns, nx, ny, objectEuler, objectVoxels);
  objectRuns = std::vector<RunLayer>();
  hooks.Progress(0.9);
  result.SurfaceTopology = TopologyOfRuns(surfaceRuns, nx, ny, surfaceEuler, surfaceVoxels);
  result.SolidTopology.GenusNote = "a solid: SolidB1 counts its tunnels";
  ClassifyShell(result);
  hooks.Progress(1.0);
  return true;
}

} // namespace dig
