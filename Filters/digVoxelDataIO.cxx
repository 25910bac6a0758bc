// SPDX-License-Identifier: BSD-3-Clause
#include "digVoxelDataIO.h"

#include "digFixedChunks.h"
#include "digMemory.h"
#include "digNames.h"
#include "digPointCoordinates.h"

#include <vtkAbstractArray.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDataSetAttributes.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkSignedCharArray.h>
#include <vtkStringArray.h>
#include <vtkTypeInt32Array.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <sstream>

namespace dig
{

std::array<std::int64_t, 6> LatticeBoundsOfMesh(const double worldBounds[6], double xi, int padding)
{
  // Clamped to +-2^62 before the conversion (a coordinate beyond int64 has no value), so that
  // a huge mesh reads as far out of the lattice's range, with its sign.
  static constexpr double limit = 4611686018427387904.0;
  auto lattice = [xi](double world) {
    return std::int64_t(std::clamp(std::floor(xi * world + 0.5), -limit, limit));
  };
  std::array<std::int64_t, 6> cells;
  for (int a = 0; a < 3; ++a)
  {
    cells[2 * a] = lattice(worldBounds[2 * a]) - padding;
    cells[2 * a + 1] = lattice(worldBounds[2 * a + 1]) + padding;
  }
  return cells;
}

std::array<int, 6> PointExtentOfCells(const std::array<std::int64_t, 6>& cellBounds)
{
  return { { int(cellBounds[0]), int(cellBounds[1] + 1), int(cellBounds[2]), int(cellBounds[3] + 1),
    int(cellBounds[4]), int(cellBounds[5] + 1) } };
}

double NumberOfCells(const std::array<std::int64_t, 6>& cellBounds)
{
  double cells = 1.0;
  for (int a = 0; a < 3; ++a)
  {
    cells *= double(cellBounds[2 * a + 1] - cellBounds[2 * a] + 1);
  }
  return cells;
}

void SetUpLatticeImage(
  vtkImageData* image, const std::array<std::int64_t, 6>& cellBounds, double xi)
{
  const std::array<int, 6> extent = PointExtentOfCells(cellBounds);
  image->SetExtent(const_cast<int*>(extent.data()));
  image->SetSpacing(1.0 / xi, 1.0 / xi, 1.0 / xi);
  image->SetOrigin(-0.5 / xi, -0.5 / xi, -0.5 / xi);
  SetFieldValue(image, names::ScaleFactor, xi);
}

namespace
{
/// Maps lattice voxels to the cell ids of an image set up by SetUpLatticeImage.
struct CellLocator
{
  int Extent[6];
  std::int64_t Nx, Ny;
  explicit CellLocator(vtkImageData* image)
  {
    image->GetExtent(this->Extent);
    this->Nx = this->Extent[1] - this->Extent[0];
    this->Ny = this->Extent[3] - this->Extent[2];
  }
  std::int64_t operator()(VoxelKey key) const
  {
    const auto c = UnpackVoxel(key);
    return (std::int64_t(c[2] - this->Extent[4]) * this->Ny + (c[1] - this->Extent[2])) * this->Nx +
      (c[0] - this->Extent[0]);
  }
};

/// Sets values [0, count) to `value`, in parallel. Not vtkSMPTools::Fill: this VTK's copies
/// element by element, through the value's reference, and took 14 ms for 40 M bytes where
/// std::fill (a memset for bytes) takes 1.2 ms (1 thread, warm memory); a dense image has three
/// byte arrays of a byte per cell.
template <typename Value>
void FillValues(Value* values, vtkIdType count, Value value)
{
  vtkSMPTools::For(0, count,
    [&](vtkIdType first, vtkIdType last) { std::fill(values + first, values + last, value); });
}

/// Gives `array` `values` uninitialized values in an AllocateBuffer buffer (huge pages when big:
/// these arrays are sized by the grid or the voxels) that the array owns and frees.
template <typename ArrayType>
typename ArrayType::ValueType* AllocateValues(ArrayType* array, vtkIdType values)
{
  using Value = typename ArrayType::ValueType;
  auto* buffer = static_cast<Value*>(
    AllocateBuffer(std::size_t(std::max<vtkIdType>(values, 0)) * sizeof(Value)));
  array->SetArray(buffer, values, 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
  return buffer;
}

/// The lattice key of every point of a voxel list; false when a point is off the lattice range
/// or, with `onLattice`, farther than a quarter voxel from a lattice point (the suite's float
/// centres are within a few hundredths; a shifted list would be snapped to other voxels).
bool ListKeys(vtkPolyData* list, double xi, std::vector<VoxelKey>& keys, bool* onLattice = nullptr)
{
  const vtkIdType n = list->GetNumberOfPoints();
  ResizeOnHugePages(keys, std::size_t(n));
  if (n == 0)
  {
    return true;
  }
  std::atomic<bool> fits(true), near(true);
  auto convert = [&](const auto* xyz) {
    vtkSMPTools::For(0, n, [&](vtkIdType first, vtkIdType last) {
      bool allFit = true, allNear = true;
      for (vtkIdType i = first; i < last; ++i)
      {
        std::int32_t c[3];
        for (int a = 0; a < 3; ++a)
        {
          const double scaled = double(xyz[3 * i + a]) * xi;
          const double lattice = std::floor(scaled + 0.5);
          const bool fit = CoordinateFits(lattice);
          allFit = allFit && fit;
          allNear = allNear && std::fabs(scaled - lattice) <= 0.25;
          c[a] = fit ? std::int32_t(lattice) : 0;
        }
        keys[std::size_t(i)] = PackVoxel(c[0], c[1], c[2]);
      }
      if (!allFit)
      {
        fits = false;
      }
      if (!allNear)
      {
        near = false;
      }
    });
  };
  // The suite writes float points.
  WithCoordinates(list->GetPoints(), convert);
  if (onLattice)
  {
    *onLattice = near;
  }
  return fits;
}

/// Where the voxel of each key sits in the arrays of `data`: its cell in an image, its point in
/// a voxel list. -1 when absent.
VoxelTuples LocateVoxels(vtkDataSet* data, const std::vector<VoxelKey>& keys)
{
  VoxelTuples where(keys.size(), -1);
  if (auto* image = vtkImageData::SafeDownCast(data))
  {
    const CellLocator cellOf(image);
    for (std::size_t i = 0; i < keys.size(); ++i)
    {
      where[i] = cellOf(keys[i]);
    }
    return where;
  }
  auto* list = vtkPolyData::SafeDownCast(data);
  std::vector<VoxelKey> listed;
  if (!list || !ListKeys(list, GetFieldValue(list, names::ScaleFactor, 0.0), listed))
  {
    return where;
  }
  if (listed == keys)
  {
    for (std::size_t i = 0; i < keys.size(); ++i)
    {
      where[i] = std::int64_t(i); // the suite's lists: same voxels, same order
    }
    return where;
  }
  std::vector<std::int64_t> order(listed.size());
  for (std::size_t i = 0; i < order.size(); ++i)
  {
    order[i] = std::int64_t(i);
  }
  std::sort(order.begin(), order.end(), [&listed](std::int64_t a, std::int64_t b) {
    return listed[std::size_t(a)] < listed[std::size_t(b)];
  });
  for (std::size_t i = 0; i < keys.size(); ++i)
  {
    auto it = std::lower_bound(order.begin(), order.end(), keys[i],
      [&listed](std::int64_t a, VoxelKey key) { return listed[std::size_t(a)] < key; });
    if (it != order.end() && listed[std::size_t(*it)] == keys[i])
    {
      where[i] = *it;
    }
  }
  return where;
}
} // namespace

vtkDataSetAttributes* VoxelAttributes(vtkDataSet* data)
{
  if (vtkImageData::SafeDownCast(data))
  {
    return data->GetCellData();
  }
  if (vtkPolyData::SafeDownCast(data))
  {
    return data->GetPointData();
  }
  return nullptr;
}

bool IsVoxelList(vtkDataObject* data)
{
  return vtkPolyData::SafeDownCast(data) != nullptr;
}

void ScatterVoxelValues(const VoxelTuples& tuples, const std::vector<std::int32_t>& values,
  std::int32_t fill, vtkDataSet* output, vtkIntArray* array)
{
  const vtkIdType count =
    IsVoxelList(output) ? output->GetNumberOfPoints() : output->GetNumberOfCells();
  array->SetNumberOfComponents(1);
  int* out = AllocateValues(array, count);
  if (vtkIdType(tuples.size()) < count) // some tuples are no voxel (tuples are distinct)
  {
    FillValues(out, count, fill);
  }
  vtkSMPTools::For(0, vtkIdType(tuples.size()), [&](vtkIdType first, vtkIdType last) {
    for (vtkIdType i = first; i < last; ++i)
    {
      if (tuples[std::size_t(i)] >= 0)
      {
        out[tuples[std::size_t(i)]] = values[std::size_t(i)];
      }
    }
  });
}

void ScatterVoxelValues(const std::vector<VoxelKey>& keys, const std::vector<std::int32_t>& values,
  std::int32_t fill, vtkDataSet* output, vtkIntArray* array)
{
  VoxelTuples where = LocateVoxels(output, keys);
  ScatterVoxelValues(where, values, fill, output, array);
}

bool GatherVoxelValues(
  vtkDataSet* data, const char* name, const VoxelTuples& tuples, std::vector<std::int32_t>& values)
{
  vtkDataSetAttributes* attributes = VoxelAttributes(data);
  auto* array = attributes ? vtkIntArray::SafeDownCast(attributes->GetArray(name)) : nullptr;
  const vtkIdType count = IsVoxelList(data) ? data->GetNumberOfPoints() : data->GetNumberOfCells();
  if (!array || array->GetNumberOfTuples() != count || array->GetNumberOfComponents() != 1)
  {
    return false;
  }
  const int* in = array->GetPointer(0);
  ResizeOnHugePages(values, tuples.size());
  vtkSMPTools::For(0, vtkIdType(tuples.size()), [&](vtkIdType first, vtkIdType last) {
    for (vtkIdType i = first; i < last; ++i)
    {
      const std::int64_t at = tuples[std::size_t(i)];
      values[std::size_t(i)] = at >= 0 ? in[at] : -1;
    }
  });
  return true;
}

bool GatherVoxelValues(vtkDataSet* data, const char* name, const std::vector<VoxelKey>& keys,
  std::vector<std::int32_t>& values)
{
  return GatherVoxelValues(data, name, LocateVoxels(data, keys), values);
}

void WriteVoxelArrays(const VoxelSet& voxels, vtkDataSet* output, double xi)
{
  auto* list = vtkPolyData::SafeDownCast(output);
  auto* image = vtkImageData::SafeDownCast(output);
  const vtkIdType tuples = list ? vtkIdType(voxels.Size()) : image->GetNumberOfCells();

  vtkNew<vtkUnsignedCharArray> labels;
  labels->SetName(names::VoxelLabel);
  std::uint8_t* label = AllocateValues(labels.Get(), tuples);
  vtkNew<vtkIntArray> triangles;
  triangles->SetName(names::TriangleId);
  int* triangle = AllocateValues(triangles.Get(), tuples);
  vtkNew<vtkSignedCharArray> axes;
  axes->SetName(names::FunctionalAxis);
  signed char* axis = AllocateValues(axes.Get(), tuples);
  if (list)
  {
    vtkNew<vtkFloatArray> coordinates;
    coordinates->SetNumberOfComponents(3);
    float* xyz = AllocateValues(coordinates.Get(), 3 * tuples);
    vtkNew<vtkPoints> points;
    points->SetData(coordinates);
    // One vertex cell per point, in 32-bit storage (half the memory) while ids fit.
    using Id = vtkTypeInt32;
    if (double(tuples) >= MaximumVoxelListSize)
    {
      vtkGenericWarningMacro("WriteVoxelArrays: more than 2^31 voxels are not supported.");
      return;
    }
    vtkNew<vtkTypeInt32Array> offsets, connectivity;
    Id* offset = AllocateValues(offsets.Get(), tuples + 1);
    Id* ids = AllocateValues(connectivity.Get(), tuples);
    vtkSMPTools::For(0, tuples, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType i = begin; i < end; ++i)
      {
        const auto c = UnpackVoxel(voxels.Keys[std::size_t(i)]);
        xyz[3 * i] = float(c[0] / xi);
        xyz[3 * i + 1] = float(c[1] / xi);
        xyz[3 * i + 2] = float(c[2] / xi);
        offset[i] = Id(i);
        ids[i] = Id(i);
        label[i] = voxels.Labels[std::size_t(i)];
        triangle[i] = voxels.TriangleIds[std::size_t(i)];
        axis[i] = static_cast<signed char>(voxels.Axes[std::size_t(i)]);
      }
    });
    offset[tuples] = Id(tuples);
    vtkNew<vtkCellArray> verts;
    verts->SetData(offsets, connectivity);
    list->SetPoints(points);
    list->SetVerts(verts);
    SetFieldValue(list, names::ScaleFactor, xi);
  }
  else
  {
    // Empty cells are blanked (VTK's hidden-cell ghost flag): ParaView's Surface representation
    // then draws the voxels as cubes, as in the paper's figures, with no Threshold.
    vtkNew<vtkUnsignedCharArray> ghosts;
    ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
    std::uint8_t* ghost = AllocateValues(ghosts.Get(), tuples);
    FillValues(label, tuples, std::uint8_t(EmptyLabel));
    FillValues(triangle, tuples, -1);
    FillValues(axis, tuples, static_cast<signed char>(-1));
    FillValues(ghost, tuples, std::uint8_t(vtkDataSetAttributes::HIDDENCELL));
    const CellLocator cellOf(image);
    // The keys are distinct, so every cell is written by one voxel at most.
    vtkSMPTools::For(0, vtkIdType(voxels.Size()), [&](vtkIdType first, vtkIdType last) {
      for (std::size_t i = std::size_t(first); i < std::size_t(last); ++i)
      {
        const std::int64_t cell = cellOf(voxels.Keys[i]);
        label[cell] = voxels.Labels[i];
        triangle[cell] = voxels.TriangleIds[i];
        axis[cell] = static_cast<signed char>(voxels.Axes[i]);
        ghost[cell] = 0;
      }
    });
    image->GetCellData()->AddArray(ghosts);
  }
  vtkDataSetAttributes* attributes = VoxelAttributes(output);
  attributes->AddArray(labels);
  attributes->SetActiveScalars(names::VoxelLabel);
  attributes->AddArray(triangles);
  attributes->AddArray(axes);
}

namespace
{
/// The voxel arrays of a voxel set of the suite, one value per voxel tuple; TriangleId and
/// FunctionalAxis are optional (null: -1 and 0).
struct VoxelArrayPointers
{
  const std::uint8_t* Label = nullptr;
  const int* Triangle = nullptr;
  const signed char* Axis = nullptr;

  void Push(VoxelSet& voxels, VoxelKey key, std::int64_t at) const
  {
    voxels.PushBack(key, this->Label[at], this->TriangleAt(at), this->AxisAt(at));
  }
  /// Writes entry `i` of a set already sized.
  void Set(VoxelSet& voxels, std::size_t i, VoxelKey key, std::int64_t at) const
  {
    voxels.Keys[i] = key;
    voxels.Labels[i] = this->Label[at];
    voxels.TriangleIds[i] = this->TriangleAt(at);
    voxels.Axes[i] = this->AxisAt(at);
  }
  std::int32_t TriangleAt(std::int64_t at) const
  {
    return this->Triangle ? this->Triangle[at] : -1;
  }
  std::uint8_t AxisAt(std::int64_t at) const
  {
    return std::uint8_t(this->Axis && this->Axis[at] >= 0 ? this->Axis[at] : 0);
  }
};

/// The arrays of `data` (an image or a voxel list), or the reason they are not there.
bool FindVoxelArrays(
  vtkDataSet* data, bool isList, vtkIdType tuples, VoxelArrayPointers& arrays, std::string& error)
{
  vtkDataSetAttributes* attributes = VoxelAttributes(data);
  auto* labels = vtkUnsignedCharArray::SafeDownCast(attributes->GetArray(names::VoxelLabel));
  // One component: a 3-component array of as many tuples was read flat (B0 982 for a torus).
  if (!labels || labels->GetNumberOfTuples() != tuples || labels->GetNumberOfComponents() != 1)
  {
    error = std::string(isList ? "the voxel list has no uint8 point array '"
                               : "the image has no uint8 cell array '") +
      names::VoxelLabel + (isList ? "' with one value per point" : "' with one value per cell");
    return false;
  }
  auto* triangles = vtkIntArray::SafeDownCast(attributes->GetArray(names::TriangleId));
  auto* axes = vtkSignedCharArray::SafeDownCast(attributes->GetArray(names::FunctionalAxis));
  arrays.Label = labels->GetPointer(0);
  auto single = [tuples](vtkDataArray* array) {
    return array && array->GetNumberOfTuples() == tuples && array->GetNumberOfComponents() == 1;
  };
  arrays.Triangle = single(triangles) ? triangles->GetPointer(0) : nullptr;
  arrays.Axis = single(axes) ? axes->GetPointer(0) : nullptr;
  return true;
}

/// ReadListVoxels for keys in order (the suite's own lists), in parallel: a point is kept when
/// it is not empty and no earlier point of the same key was kept.
void ReadSortedListVoxels(const std::vector<VoxelKey>& keys, const VoxelArrayPointers& arrays,
  VoxelSet& voxels, VoxelTuples* tuples)
{
  const std::int64_t n = std::int64_t(keys.size());
  auto kept = [&](std::int64_t at) {
    if (arrays.Label[at] == EmptyLabel)
    {
      return false;
    }
    for (std::int64_t before = at - 1;
         before >= 0 && keys[std::size_t(before)] == keys[std::size_t(at)]; --before)
    {
      if (arrays.Label[before] != EmptyLabel)
      {
        return false;
      }
    }
    return true;
  };
  // Fixed chunks, so that the output positions do not depend on the thread count.
  const std::size_t chunk = std::size_t(1) << 16;
  const std::vector<std::size_t> start = FixedChunkOffsets(
    std::size_t(n), chunk, [&](std::size_t at) { return kept(std::int64_t(at)); });
  const std::size_t size = start.back();
  voxels.Resize(size);
  if (tuples)
  {
    tuples->resize(size);
  }
  ForEachFixedChunk(std::size_t(n), chunk, [&](std::size_t c, std::size_t first, std::size_t last) {
    std::size_t out = start[c];
    for (std::size_t at = first; at < last; ++at)
    {
      if (kept(std::int64_t(at)))
      {
        if (tuples)
        {
          (*tuples)[out] = std::int64_t(at);
        }
        arrays.Set(voxels, out++, keys[at], std::int64_t(at));
      }
    }
  });
}

/// The non-empty points of a voxel list in key order, the first of repeated keys kept.
bool ReadListVoxels(vtkPolyData* list, double xi, const VoxelArrayPointers& arrays,
  VoxelSet& voxels, VoxelTuples* tuples, std::string& error)
{
  std::vector<VoxelKey> keys;
  bool onLattice = true;
  if (!ListKeys(list, xi, keys, &onLattice))
  {
    error = "a point of the voxel list lies outside the supported lattice range";
    return false;
  }
  if (!onLattice)
  {
    error = "a point of the voxel list lies more than a quarter voxel from the lattice of its "
            "ScaleFactor: not a voxel list of the DIG suite (points at voxel centres i / xi)";
    return false;
  }
  if (std::is_sorted(keys.begin(), keys.end())) // the suite's own lists
  {
    ReadSortedListVoxels(keys, arrays, voxels, tuples);
    return true;
  }
  voxels.Reserve(keys.size());
  auto pushUnlessEmptyOrRepeated = [&](std::int64_t at) {
    const VoxelKey key = keys[std::size_t(at)];
    if (arrays.Label[at] != EmptyLabel && (voxels.Keys.empty() || voxels.Keys.back() != key))
    {
      arrays.Push(voxels, key, at);
      if (tuples)
      {
        tuples->push_back(at);
      }
    }
  };
  std::vector<std::int64_t> order(keys.size());
  for (std::size_t i = 0; i < order.size(); ++i)
  {
    order[i] = std::int64_t(i);
  }
  std::stable_sort(order.begin(), order.end(), [&keys](std::int64_t a, std::int64_t b) {
    return keys[std::size_t(a)] < keys[std::size_t(b)];
  });
  for (std::int64_t at : order)
  {
    pushUnlessEmptyOrRepeated(at);
  }
  return true;
}

/// The non-empty cells of a voxel image, in cell order (which is key order).
void ReadImageVoxels(
  vtkImageData* image, const VoxelArrayPointers& arrays, VoxelSet& voxels, VoxelTuples* tuples)
{
  int extent[6];
  image->GetExtent(extent);
  const std::int64_t nx = extent[1] - extent[0];
  const std::int64_t ny = extent[3] - extent[2];
  const std::int64_t nz = extent[5] - extent[4];
  const std::uint8_t* label = arrays.Label;
  std::int64_t cell = 0;
  for (std::int64_t k = 0; k < nz; ++k)
  {
    for (std::int64_t j = 0; j < ny; ++j)
    {
      for (std::int64_t i = 0; i < nx; ++i, ++cell)
      {
        // A surface leaves most cells empty: skip eight empty labels with one compare.
        std::uint64_t eight;
        if (i + 8 <= nx && (std::memcpy(&eight, label + cell, 8), eight == 0))
        {
          i += 7;
          cell += 7;
          continue;
        }
        if (label[cell] != EmptyLabel)
        {
          arrays.Push(voxels,
            PackVoxel(std::int32_t(extent[0] + i), std::int32_t(extent[2] + j),
              std::int32_t(extent[4] + k)),
            cell);
          if (tuples)
          {
            tuples->push_back(cell);
          }
        }
      }
    }
  }
}
} // namespace

bool ReadVoxelSet(
  vtkDataSet* data, VoxelSet& voxels, double& xi, std::string& error, VoxelTuples* tuples)
{
  voxels.Clear();
  if (tuples)
  {
    tuples->clear();
  }
  xi = GetFieldValue(data, names::ScaleFactor, 0.0);
  if (!data)
  {
    error = "no input";
    return false;
  }
  auto* image = vtkImageData::SafeDownCast(data);
  auto* list = vtkPolyData::SafeDownCast(data);
  if (!image && !list)
  {
    error = std::string("the input is a ") + data->GetClassName() +
      ", not a voxel image (vtkImageData) or voxel list (vtkPolyData) of the DIG suite";
    return false;
  }
  if (!(xi > 0.0))
  {
    error = std::string("the input has no positive '") + names::ScaleFactor +
      "' field value: it is not a voxel set of the DIG suite (NaiveVoxelize output)";
    return false;
  }
  VoxelArrayPointers arrays;
  if (!FindVoxelArrays(data, list != nullptr,
        list ? list->GetNumberOfPoints() : image->GetNumberOfCells(), arrays, error))
  {
    return false;
  }
  if (list)
  {
    return ReadListVoxels(list, xi, arrays, voxels, tuples, error);
  }
  int extent[6];
  image->GetExtent(extent);
  // Cells extent[2a] .. extent[2a + 1] - 1 are voxels: their coordinates must pack into keys.
  for (int a = 0; a < 3; ++a)
  {
    if (extent[2 * a + 1] > extent[2 * a] &&
      (!CoordinateFits(extent[2 * a]) || !CoordinateFits(double(extent[2 * a + 1]) - 1.0)))
    {
      std::ostringstream message;
      message << "the image's cells span lattice coordinates " << extent[2 * a] << " .. "
              << extent[2 * a + 1] - 1 << " on axis " << a << ", beyond the supported range ["
              << MinimumCoordinate << ", " << MaximumCoordinate << "]";
      error = message.str();
      return false;
    }
  }
  ReadImageVoxels(image, arrays, voxels, tuples);
  return true;
}

void SetFieldValue(vtkDataObject* data, const char* name, double value)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  data->GetFieldData()->AddArray(array);
}

void SetMeshTopologyFields(vtkDataObject* data, const MeshTopologyResult& mesh)
{
  SetFieldCount(data, names::MeshEulerCharacteristic, vtkIdType(mesh.EulerCharacteristic));
  SetFieldCount(data, names::MeshComponents, vtkIdType(mesh.Components));
  SetFieldCount(data, names::MeshIsClosed, mesh.IsClosed ? 1 : 0);
  SetFieldCount(data, names::MeshIsManifold, mesh.IsManifold ? 1 : 0);
  SetFieldCount(data, names::MeshGenus, vtkIdType(mesh.Genus));
  SetFieldString(data, names::MeshTopologyNote, mesh.Note);
}

bool GetMeshTopologyFields(vtkDataObject* data, MeshTopologyResult& mesh)
{
  vtkIdType chi, components, closed, manifold, genus;
  if (!GetFieldCount(data, names::MeshEulerCharacteristic, chi) ||
    !GetFieldCount(data, names::MeshComponents, components) ||
    !GetFieldCount(data, names::MeshIsClosed, closed) ||
    !GetFieldCount(data, names::MeshIsManifold, manifold) ||
    !GetFieldCount(data, names::MeshGenus, genus))
  {
    return false;
  }
  mesh = MeshTopologyResult();
  mesh.EulerCharacteristic = chi;
  mesh.Components = components;
  mesh.IsClosed = closed != 0;
  mesh.IsManifold = manifold != 0;
  mesh.Genus = genus;
  mesh.IsOrientable = genus >= 0;
  mesh.Note = GetFieldString(data, names::MeshTopologyNote);
  return true;
}

void SetFieldString(vtkDataObject* data, const char* name, const std::string& value)
{
  vtkNew<vtkStringArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  data->GetFieldData()->AddArray(array);
}

std::string GetFieldString(vtkDataObject* data, const char* name, const std::string& fallback)
{
  auto* array = data && data->GetFieldData()
    ? vtkStringArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(name))
    : nullptr;
  return array && array->GetNumberOfValues() > 0 ? array->GetValue(0) : fallback;
}

void SetFieldCount(vtkDataObject* data, const char* name, vtkIdType value)
{
  vtkNew<vtkIdTypeArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  data->GetFieldData()->AddArray(array);
}

double GetFieldValue(vtkDataObject* data, const char* name, double fallback)
{
  if (!data || !data->GetFieldData())
  {
    return fallback;
  }
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  if (!array || array->GetNumberOfTuples() < 1)
  {
    return fallback;
  }
  return array->GetTuple1(0);
}

bool GetFieldCount(vtkDataObject* data, const char* name, vtkIdType& value)
{
  auto* array = data && data->GetFieldData()
    ? vtkIdTypeArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(name))
    : nullptr;
  if (!array || array->GetNumberOfTuples() != 1)
  {
    return false;
  }
  value = array->GetValue(0);
  return true;
}

} // namespace dig
