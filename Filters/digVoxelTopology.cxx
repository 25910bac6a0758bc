// SPDX-License-Identifier: BSD-3-Clause
#include "digVoxelTopology.h"

#include "digDisjointSets.h"
#include "digFixedChunks.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace dig
{
namespace
{

/// The 26-neighbors that come before a voxel in key order: x-1, the y-1 row of its own layer,
/// and the whole z-1 layer. Bit k of a neighborhood mask stands for EarlierOffsets()[k]. The
/// nearest come first so that x-1, the previous entry of the list, is the usual representative
/// (see NeighborhoodTable) and needs no rank look-up.
constexpr int EarlierCount = 13;
constexpr int MaskCount = 1 << EarlierCount;

std::array<std::array<int, 3>, EarlierCount> EarlierOffsets()
{
  std::array<std::array<int, 3>, EarlierCount> offsets{};
  int k = 0;
  for (int dz = 0; dz >= -1; --dz)
  {
    for (int dy = (dz == 0 ? 0 : 1); dy >= -1; --dy)
    {
      for (int dx = -1; dx <= 1; ++dx)
      {
        const bool earlier = dz < 0 || dy < 0 || dx < 0;
        if (earlier)
        {
          offsets[k++] = { dx, dy, dz };
        }
      }
    }
  }
  return offsets;
}

/// EarlierOffsets() as linear offsets in the box of `index`.
std::array<std::int64_t, EarlierCount> EarlierLinearOffsets(const VoxelIndex& index)
{
  const auto offsets = EarlierOffsets();
  std::array<std::int64_t, EarlierCount> linear;
  for (int k = 0; k < EarlierCount; ++k)
  {
    linear[k] =
      (std::int64_t(offsets[k][2]) * index.Dimensions[1] + offsets[k][1]) * index.Dimensions[0] +
      offsets[k][0];
  }
  return linear;
}

/// What a voxel contributes, as a function of which earlier neighbors are present.
struct NeighborhoodTable
{
  /// Signed count of the cube elements the voxel owns: (-1)^dim over the corners, edges, faces
  /// and the cube itself that no earlier present voxel shares.
  std::array<std::int8_t, MaskCount> Euler;
  /// One neighbor (lowest bit) per group of present earlier neighbors that are 26-adjacent to
  /// each other: such neighbors were joined when the later of them was scanned, so joining the
  /// voxel to one of each group is enough.
  std::array<std::uint16_t, MaskCount> Representatives;
};

NeighborhoodTable BuildNeighborhoodTable()
{
  const auto offsets = EarlierOffsets();
  auto bitOf = [&](int dx, int dy, int dz) {
    for (int k = 0; k < EarlierCount; ++k)
    {
      if (offsets[k][0] == dx && offsets[k][1] == dy && offsets[k][2] == dz)
      {
        return k;
      }
    }
    return -1;
  };

  // For each element of the cube (offset d in doubled coordinates from its centre), the earlier
  // neighbors that share it: the voxels e != 0 with e_a in {0, d_a} on every axis.
  std::array<std::uint16_t, 27> sharers{};
  std::array<int, 27> sign{};
  for (int dz = -1, element = 0; dz <= 1; ++dz)
  {
    for (int dy = -1; dy <= 1; ++dy)
    {
      for (int dx = -1; dx <= 1; ++dx, ++element)
      {
        const int dimension = (dx == 0) + (dy == 0) + (dz == 0);
        sign[element] = (dimension % 2 == 0) ? 1 : -1;
        std::uint16_t mask = 0;
        for (int ez = std::min(0, dz); ez <= std::max(0, dz); ++ez)
        {
          for (int ey = std::min(0, dy); ey <= std::max(0, dy); ++ey)
          {
            for (int ex = std::min(0, dx); ex <= std::max(0, dx); ++ex)
            {
              const int k = bitOf(ex, ey, ez);
              if (k >= 0)
              {
                mask |= std::uint16_t(1u << k);
              }
            }
          }
        }
        sharers[element] = mask;
      }
    }
  }

  std::array<std::uint16_t, EarlierCount> adjacent{};
  for (int a = 0; a < EarlierCount; ++a)
  {
    for (int b = 0; b < EarlierCount; ++b)
    {
      const bool touching = a != b && std::abs(offsets[a][0] - offsets[b][0]) <= 1 &&
        std::abs(offsets[a][1] - offsets[b][1]) <= 1 &&
        std::abs(offsets[a][2] - offsets[b][2]) <= 1;
      if (touching)
      {
        adjacent[a] |= std::uint16_t(1u << b);
      }
    }
  }

  NeighborhoodTable table;
  for (int mask = 0; mask < MaskCount; ++mask)
  {
    int euler = 0;
    for (int element = 0; element < 27; ++element)
    {
      if ((sharers[element] & mask) == 0)
      {
        euler += sign[element];
      }
    }
    table.Euler[mask] = std::int8_t(euler);

    std::uint16_t representatives = 0;
    std::uint16_t unvisited = std::uint16_t(mask);
    while (unvisited)
    {
      const int seed = __builtin_ctz(unvisited);
      representatives |= std::uint16_t(1u << seed);
      // Flood the group of `seed` among the present neighbors.
      std::uint16_t group = std::uint16_t(1u << seed);
      std::uint16_t frontier = group;
      while (frontier)
      {
        const int k = __builtin_ctz(frontier);
        frontier &= std::uint16_t(frontier - 1);
        const std::uint16_t added = std::uint16_t(adjacent[k] & mask & ~group);
        group |= added;
        frontier |= added;
      }
      unvisited &= std::uint16_t(~group);
    }
    table.Representatives[mask] = representatives;
  }
  return table;
}

const NeighborhoodTable& GetNeighborhoodTable()
{
  static const NeighborhoodTable table = BuildNeighborhoodTable();
  return table;
}

void CheckIndexable(std::size_t count, const char* what)
{
  if (count >= std::numeric_limits<std::uint32_t>::max())
  {
    throw std::length_error(std::string("dig::VoxelTopology: too many ") + what);
  }
}

/// Joins every voxel to its earlier neighbors in one union-find over the whole list: needed
/// when the caller wants a component id per voxel.
class ListComponents
{
public:
  explicit ListComponents(std::size_t n)
    : Sets(n)
  {
  }
  void StartVoxel(std::size_t, VoxelKey) {}
  void Join(std::size_t voxel, std::size_t earlier)
  {
    this->Sets.Unite(std::uint32_t(voxel), std::uint32_t(earlier));
  }
  DisjointSets Sets;
};

/// The same joins, with a union-find that holds only two z-layers: the earlier neighbors of a
/// voxel lie in its own layer or the one below, so each finished layer is renumbered by set and
/// the rest forgotten. Memory follows the largest layer rather than the list, which avoids
/// faulting in a list-sized array (Documentation/Design.md section 9). Components = voxels -
/// unions.
class LayeredComponents
{
public:
  void StartVoxel(std::size_t voxel, VoxelKey key)
  {
    const VoxelKey z = key >> (2 * CoordinateBits);
    if (voxel == 0 || z != this->LayerZ)
    {
      this->EndLayer(voxel);
      this->LayerZ = z;
    }
    this->Sets.Add();
  }
  void Join(std::size_t voxel, std::size_t earlier)
  {
    this->Unions += this->Sets.Unite(this->NodeOf(voxel), this->NodeOf(earlier));
  }
  /// Number of components of the first `count` voxels once all of them were visited.
  long long Components(std::size_t count) const { return (long long)count - this->Unions; }

private:
  std::uint32_t NodeOf(std::size_t voxel) const
  {
    return voxel >= this->LayerFirst ? this->OpenSets + std::uint32_t(voxel - this->LayerFirst)
                                     : this->BelowIds[voxel - this->BelowFirst];
  }
  /// Renumbers the sets of the layer that ends before `next`; they become nodes
  /// 0 .. OpenSets - 1 of the next layer's union-find.
  void EndLayer(std::size_t next)
  {
    const std::uint32_t unset = std::numeric_limits<std::uint32_t>::max();
    this->CompactIds.assign(this->Sets.Size(), unset);
    this->BelowIds.resize(next - this->LayerFirst);
    std::uint32_t sets = 0;
    for (std::size_t v = this->LayerFirst; v < next; ++v)
    {
      std::uint32_t& id = this->CompactIds[this->Sets.Find(this->NodeOf(v))];
      if (id == unset)
      {
        id = sets++;
      }
      this->BelowIds[v - this->LayerFirst] = id;
    }
    this->BelowFirst = this->LayerFirst;
    this->LayerFirst = next;
    this->OpenSets = sets;
    this->Sets.Reset(sets);
  }

  DisjointSets Sets{ 0 };
  std::vector<std::uint32_t> BelowIds;   // set id of each voxel of the layer below
  std::vector<std::uint32_t> CompactIds; // scratch for the renumbering
  std::size_t BelowFirst = 0;
  std::size_t LayerFirst = 0;
  std::uint32_t OpenSets = 0;
  VoxelKey LayerZ = 0;
  long long Unions = 0;
};

/// Counts nothing: for chi alone.
struct NoComponents
{
  void StartVoxel(std::size_t, VoxelKey) {}
  void Join(std::size_t, std::size_t) {}
};

/// One pass over the list for chi and the 26-components: each voxel's earlier-neighbor mask is
/// built once and serves both.
template <typename Components>
DIG_POPCOUNT_CLONES long long ScanNeighborhoods(
  const std::vector<VoxelKey>& keys, const VoxelIndex& index, Components& components)
{
  constexpr bool joining = !std::is_same<Components, NoComponents>::value;
  const NeighborhoodTable& table = GetNeighborhoodTable();
  static_assert(EarlierCount == 13, "bit 0 is x-1, the previous entry of the list");
  const auto linearOffsets = EarlierLinearOffsets(index);
  const std::vector<std::int64_t>& positions = index.GetLinearPositions();
  long long euler = 0;
  const std::size_t n = keys.size();
  for (std::size_t i = 0; i < n; ++i)
  {
    const std::int64_t linear = positions[i];
    unsigned mask = 0;
    for (int k = 0; k < EarlierCount; ++k)
    {
      mask |= unsigned(index.ContainsLinear(linear + linearOffsets[k])) << k;
    }
    euler += table.Euler[mask];
    if (joining)
    {
      components.StartVoxel(i, keys[i]);
      unsigned representatives = table.Representatives[mask];
      while (representatives)
      {
        const int k = __builtin_ctz(representatives);
        representatives &= representatives - 1;
        components.Join(
          i, k == 0 ? i - 1 : std::size_t(index.FindLinear(linear + linearOffsets[k])));
      }
    }
  }
  return euler;
}

/// The 6-components of the complement inside the index box, from the empty runs of its x-rows:
/// the cells of a row between the set's voxels. Runs only meet runs of the same layer (row y-1)
/// and of the layer below (row y), so two layers are kept, and the union-find holds only the sets
/// still open below plus this layer's runs: memory follows one layer, not the box. Components are
/// counted as runs minus successful unions, so sets that close off need no bookkeeping.
class ComplementRuns
{
public:
  explicit ComplementRuns(const VoxelIndex& index)
    : Positions(index.GetLinearPositions().data())
    , RowLength(index.Dimensions[0])
    , Rows(index.Dimensions[1])
    , Layers(index.Dimensions[2])
  {
  }

  /// The components; `numberOfVoxels` is the size of the index's list.
  long long Count(std::size_t numberOfVoxels)
  {
    std::size_t voxel = 0;
    std::int64_t rowLinear = 0;
    for (std::int64_t z = 0; z < this->Layers; ++z)
    {
      this->Layer.Clear();
      this->Sets.Reset(this->OpenSets);
      for (std::int64_t y = 0; y < this->Rows; ++y, rowLinear += this->RowLength)
      {
        const std::uint32_t begin = this->Layer.Size();
        this->Layer.RowBegin.push_back(begin);
        voxel = this->AddRowRuns(voxel, numberOfVoxels, rowLinear);
        const std::uint32_t end = this->Layer.Size();
        if (y > 0)
        {
          this->JoinRows(this->Layer, this->Layer.RowBegin[std::size_t(y - 1)], begin, begin, end);
        }
        if (z > 0)
        {
          this->JoinRows(this->Below, this->Below.RowBegin[std::size_t(y)],
            this->Below.RowBegin[std::size_t(y + 1)], begin, end);
        }
      }
      this->Layer.RowBegin.push_back(this->Layer.Size());
      this->RunCount += std::int64_t(this->Layer.Size());
      this->EndLayer();
    }
    return this->RunCount - this->Unions;
  }

private:
  /// The empty runs of one z-layer.
  struct RunLayer
  {
    std::vector<std::int32_t> Start;
    std::vector<std::int32_t> End;       // inclusive
    std::vector<std::uint32_t> Node;     // union-find node while building, set id afterwards
    std::vector<std::uint32_t> RowBegin; // rows + 1 entries
    std::uint32_t Size() const { return std::uint32_t(this->Start.size()); }
    void Clear()
    {
      this->Start.clear();
      this->End.clear();
      this->Node.clear();
      this->RowBegin.clear();
    }
  };

  /// Adds the empty runs of the row that starts at `rowLinear`, reading the voxels from
  /// `voxel` on; returns the first voxel after the row.
  std::size_t AddRowRuns(std::size_t voxel, std::size_t numberOfVoxels, std::int64_t rowLinear)
  {
    const std::int64_t* positions = this->Positions;
    const std::int64_t rowLength = this->RowLength;
    std::int32_t cursor = 0;
    const std::int64_t rowEnd = rowLinear + rowLength;
    for (; voxel < numberOfVoxels && positions[voxel] < rowEnd; ++voxel)
    {
      const std::int32_t x = std::int32_t(positions[voxel] - rowLinear);
      if (x > cursor)
      {
        this->AddRun(cursor, x - 1);
      }
      cursor = x + 1;
    }
    if (cursor < rowLength)
    {
      this->AddRun(cursor, std::int32_t(rowLength - 1));
    }
    return voxel;
  }

  void AddRun(std::int32_t start, std::int32_t end)
  {
    this->Layer.Start.push_back(start);
    this->Layer.End.push_back(end);
    this->Layer.Node.push_back(this->Sets.Add());
  }

  /// Joins the runs a..aEnd of `first` and b..bEnd of this layer where they share an x: a merge
  /// of two sorted interval lists.
  void JoinRows(
    const RunLayer& first, std::uint32_t a, std::uint32_t aEnd, std::uint32_t b, std::uint32_t bEnd)
  {
    // Plain pointers and a local count: the unions write memory the compiler cannot tell from
    // the runs' vectors.
    const std::int32_t *firstStart = first.Start.data(), *firstEnd = first.End.data();
    const std::uint32_t* firstNode = first.Node.data();
    const std::int32_t *start = this->Layer.Start.data(), *end = this->Layer.End.data();
    const std::uint32_t* node = this->Layer.Node.data();
    long long unions = 0;
    while (a < aEnd && b < bEnd)
    {
      if (firstStart[a] <= end[b] && start[b] <= firstEnd[a])
      {
        unions += this->Sets.Unite(firstNode[a], node[b]);
      }
      if (firstEnd[a] < end[b])
      {
        ++a;
      }
      else
      {
        ++b;
      }
    }
    this->Unions += unions;
  }

  /// Renumbers this layer's runs by set, 0 .. OpenSets - 1, and makes it the layer below.
  void EndLayer()
  {
    const std::uint32_t unset = std::numeric_limits<std::uint32_t>::max();
    this->CompactIds.assign(this->Sets.Size(), unset);
    this->OpenSets = 0;
    for (std::uint32_t& node : this->Layer.Node)
    {
      std::uint32_t& id = this->CompactIds[this->Sets.Find(node)];
      if (id == unset)
      {
        id = this->OpenSets++;
      }
      node = id;
    }
    std::swap(this->Below, this->Layer);
  }

  const std::int64_t* Positions;
  const std::int64_t RowLength, Rows, Layers;
  RunLayer Below;
  RunLayer Layer;
  DisjointSets Sets{ 0 };
  std::vector<std::uint32_t> CompactIds;
  std::uint32_t OpenSets = 0; // sets of the layer below, numbered 0 .. OpenSets - 1
  long long RunCount = 0;
  long long Unions = 0;
};

bool IsStrictlySorted(const std::vector<VoxelKey>& keys)
{
  return std::adjacent_find(
           keys.begin(), keys.end(), [](VoxelKey a, VoxelKey b) { return a >= b; }) == keys.end();
}

} // namespace

long long VoxelTopology::EulerCharacteristic(
  const std::vector<VoxelKey>& keys, const VoxelIndex& index)
{
  NoComponents none;
  return ScanNeighborhoods(keys, index, none);
}

DIG_POPCOUNT_CLONES
long long VoxelTopology::EulerCharacteristicOfSubset(const VoxelIndex& index,
  const std::vector<std::uint8_t>& member, const std::vector<std::int64_t>& subset)
{
  const NeighborhoodTable& table = GetNeighborhoodTable();
  const auto linearOffsets = EarlierLinearOffsets(index);
  const std::vector<std::int64_t>& positions = index.GetLinearPositions();
  long long euler = 0;
  for (std::int64_t i : subset)
  {
    const std::int64_t linear = positions[std::size_t(i)];
    unsigned mask = 0;
    for (int k = 0; k < EarlierCount; ++k)
    {
      const std::int64_t neighbor = index.FindLinear(linear + linearOffsets[k]);
      mask |= unsigned(neighbor >= 0 && member[std::size_t(neighbor)]) << k;
    }
    euler += table.Euler[mask];
  }
  return euler;
}

DIG_POPCOUNT_CLONES
long long VoxelTopology::CountComponents(const std::vector<VoxelKey>& keys, const VoxelIndex& index,
  std::vector<std::int32_t>* componentIds)
{
  CheckIndexable(keys.size(), "voxels");
  if (!componentIds)
  {
    LayeredComponents components;
    ScanNeighborhoods(keys, index, components);
    return components.Components(keys.size());
  }
  ListComponents components(keys.size());
  ScanNeighborhoods(keys, index, components);
  // Roots are the lowest index of their set, so each is met before the rest of its component.
  componentIds->assign(keys.size(), -1);
  std::int32_t next = 0;
  for (std::size_t i = 0; i < keys.size(); ++i)
  {
    (*componentIds)[i] = components.Sets.IsRoot(std::uint32_t(i))
      ? next++
      : (*componentIds)[components.Sets.Find(std::uint32_t(i))];
  }
  return next;
}

long long VoxelTopology::CountComplementComponents(
  const std::vector<VoxelKey>& keys, const VoxelIndex& index)
{
  return ComplementRuns(index).Count(keys.size());
}

void VoxelTopology::ClassifyGenus(VoxelTopologyResult& result)
{
  result.Genus = -1;
  if (result.B0 == 0)
  {
    result.GenusNote = "empty voxel set";
  }
  else if (result.B2 != result.B0)
  {
    result.GenusNote = "B2 != B0: not a set of closed shells";
  }
  else if (result.B1 < 0 || result.B1 % 2 != 0)
  {
    result.GenusNote = "B1 odd: not a set of closed orientable shells";
  }
  else
  {
    result.Genus = result.B1 / 2;
    result.GenusNote =
      result.B0 == 1 ? "closed shell" : "sum over " + std::to_string(result.B0) + " closed shells";
  }
}

DIG_POPCOUNT_CLONES
VoxelTopologyResult VoxelTopology::Compute(
  const std::vector<VoxelKey>& keys, const VoxelIndex& index) const
{
  VoxelTopologyResult result;
  result.NumberOfVoxels = keys.size();
  if (!keys.empty())
  {
    CheckIndexable(keys.size(), "voxels");
    // chi and B0 (one scan of the voxels) and the complement's components (a sweep of the box)
    // are independent: on two threads they run side by side. An exception (std::bad_alloc) is
    // carried out of the worker thread and thrown here.
    std::exception_ptr failure[2];
    vtkSMPTools::For(0, 2, 1, [&](vtkIdType first, vtkIdType last) {
      for (vtkIdType task = first; task < last; ++task)
      {
        try
        {
          if (task == 0)
          {
            LayeredComponents components;
            result.EulerCharacteristic = ScanNeighborhoods(keys, index, components);
            result.B0 = components.Components(keys.size());
          }
          else
          {
            result.ComplementComponents = CountComplementComponents(keys, index);
          }
        }
        catch (...)
        {
          failure[task] = std::current_exception();
        }
      }
    });
    for (const std::exception_ptr& f : failure)
    {
      if (f)
      {
        std::rethrow_exception(f);
      }
    }
  }
  result.B2 = result.ComplementComponents - 1;
  result.B1 = result.B0 + result.B2 - result.EulerCharacteristic;
  result.IsSeparating = result.B2 >= 1;
  ClassifyGenus(result);
  return result;
}

VoxelTopologyResult VoxelTopology::Compute(const std::vector<VoxelKey>& keys) const
{
  if (!IsStrictlySorted(keys))
  {
    std::vector<VoxelKey> sorted(keys);
    std::sort(sorted.begin(), sorted.end());
    sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
    return this->Compute(sorted);
  }
  VoxelIndex index;
  index.Build(keys, 1);
  return this->Compute(keys, index);
}

VoxelTopologyResult VoxelTopology::Compute(const VoxelSet& voxels) const
{
  return this->Compute(voxels.Keys);
}

namespace
{
/// Remember's memo: the last RememberedResults results, oldest replaced first.
struct RememberedTopology
{
  std::uint64_t Fingerprint = 0;
  std::size_t Count = 0;
  VoxelTopologyResult Result;
  bool Used = false;
};
std::mutex RememberedLock;
std::array<RememberedTopology, VoxelTopology::RememberedResults> Remembered;
std::size_t NextRemembered = 0;

std::uint64_t KeysFingerprint(const std::vector<VoxelKey>& keys)
{
  return HashWordStream(keys.size(), [&keys](std::size_t i) { return keys[i]; });
}

/// The remembered entry of the keys with this fingerprint and count, or null; call it under
/// RememberedLock.
RememberedTopology* FindRemembered(std::uint64_t fingerprint, std::size_t count)
{
  for (RememberedTopology& entry : Remembered)
  {
    if (entry.Used && entry.Fingerprint == fingerprint && entry.Count == count)
    {
      return &entry;
    }
  }
  return nullptr;
}
} // namespace

void VoxelTopology::Remember(const std::vector<VoxelKey>& keys, const VoxelTopologyResult& result)
{
  const std::uint64_t fingerprint = KeysFingerprint(keys);
  const std::lock_guard<std::mutex> lock(RememberedLock);
  if (RememberedTopology* entry = FindRemembered(fingerprint, keys.size()))
  {
    entry->Result = result;
    return;
  }
  Remembered[NextRemembered] = { fingerprint, keys.size(), result, true };
  NextRemembered = (NextRemembered + 1) % Remembered.size();
}

bool VoxelTopology::Recall(const std::vector<VoxelKey>& keys, VoxelTopologyResult& result)
{
  const std::uint64_t fingerprint = KeysFingerprint(keys);
  const std::lock_guard<std::mutex> lock(RememberedLock);
  const RememberedTopology* entry = FindRemembered(fingerprint, keys.size());
  if (entry)
  {
    result = entry->Result;
  }
  return entry != nullptr;
}

} // namespace dig
