// SPDX-License-Identifier: BSD-3-Clause
#include "digImageBridge.h"

#include "digMemory.h"
#include "digParallel.h"

#include <vtkPointData.h>
#include <vtkDataSetAttributes.h>
#include <algorithm>
#include <vtkAlgorithm.h>
#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkTypeInt32Array.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolygon.h>
#include <vtkSignedCharArray.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkDemandDrivenPipeline.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <system_error>

namespace dig
{
namespace
{
/// Calls `use(xyz)` with the points' coordinates as one contiguous array: the array itself when
/// it holds floats or doubles (no virtual call per coordinate), a copy otherwise.
template <typename Use>
void WithCoordinates(vtkPoints* points, Use&& use)
{
  vtkDataArray* data = points->GetData();
  if (auto* floats = vtkFloatArray::FastDownCast(data))
  {
    use(floats->GetPointer(0));
  }
  else if (auto* doubles = vtkDoubleArray::FastDownCast(data))
  {
    use(doubles->GetPointer(0));
  }
  else
  {
    const vtkIdType n = points->GetNumberOfPoints();
    std::vector<double> xyz(std::size_t(3 * n));
    for (vtkIdType i = 0; i < n; ++i)
    {
      points->GetPoint(i, &xyz[std::size_t(3 * i)]);
    }
    use(static_cast<const double*>(xyz.data()));
  }
}

/// Calls `use(connectivity, offsets)` with the cell array's own storage (32- or 64-bit ids).
template <typename Use>
void WithCellStorage(vtkCellArray* cells, Use&& use)
{
  if (cells->IsStorage64Bit())
  {
    use(static_cast<const vtkTypeInt64*>(cells->GetConnectivityArray64()->GetPointer(0)),
      static_cast<const vtkTypeInt64*>(cells->GetOffsetsArray64()->GetPointer(0)));
  }
  else
  {
    use(static_cast<const vtkTypeInt32*>(cells->GetConnectivityArray32()->GetPointer(0)),
      static_cast<const vtkTypeInt32*>(cells->GetOffsetsArray32()->GetPointer(0)));
  }
}
} // namespace

vtkIdType ComputePointBounds(vtkPoints* points, double bounds[6])
{
  for (int a = 0; a < 3; ++a)
  {
    bounds[2 * a] = std::numeric_limits<double>::infinity();
    bounds[2 * a + 1] = -std::numeric_limits<double>::infinity();
  }
  vtkIdType nonFinite = 0;
  const vtkIdType n = points ? points->GetNumberOfPoints() : 0;
  if (n == 0)
  {
    return 0;
  }
  WithCoordinates(points, [&](const auto* xyz) {
    double lo[3] = { bounds[0], bounds[2], bounds[4] }, hi[3] = { bounds[1], bounds[3], bounds[5] };
    for (vtkIdType i = 0; i < n; ++i)
    {
      const double p[3] = { double(xyz[3 * i]), double(xyz[3 * i + 1]), double(xyz[3 * i + 2]) };
      if (!(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])))
      {
        ++nonFinite;
        continue;
      }
      for (int a = 0; a < 3; ++a)
      {
        lo[a] = std::min(lo[a], p[a]);
        hi[a] = std::max(hi[a], p[a]);
      }
    }
    for (int a = 0; a < 3; ++a)
    {
      bounds[2 * a] = lo[a];
      bounds[2 * a + 1] = hi[a];
    }
  });
  return nonFinite;
}

std::string CheckCellPointIds(
  vtkCellArray* cells, vtkIdType numberOfPoints, vtkIdType firstCellId, const char* kind)
{
  if (!cells)
  {
    return std::string();
  }
  if (!cells->IsValid())
  {
    return std::string("the ") + (kind ? std::string(kind) + " " : std::string()) +
      "cell array is inconsistent (its offsets do not run from 0 up to the size of its "
      "connectivity)";
  }
  // One scan of the connectivity finds whether any id is bad; only then is the cell looked for.
  bool allValid = true;
  WithCellStorage(cells, [&](const auto* connectivity, const auto* offsets) {
    const vtkIdType size = vtkIdType(offsets[cells->GetNumberOfCells()]);
    for (vtkIdType k = 0; k < size; ++k)
    {
      allValid = allValid && connectivity[k] >= 0 && vtkIdType(connectivity[k]) < numberOfPoints;
    }
  });
  if (allValid)
  {
    return std::string();
  }
  vtkIdType cell = 0;
  auto it = vtk::TakeSmartPointer(cells->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++cell)
  {
    vtkIdType size;
    const vtkIdType* ids;
    it->GetCurrentCell(size, ids);
    for (vtkIdType k = 0; k < size; ++k)
    {
      if (ids[k] < 0 || ids[k] >= numberOfPoints)
      {
        std::ostringstream message;
        message << "cell " << firstCellId + cell;
        if (kind)
        {
          message << " (" << kind << " " << cell << ")";
        }
        message << " names point " << ids[k] << ", but the mesh has " << numberOfPoints << " points";
        if (numberOfPoints > 0)
        {
          message << " (ids 0 .. " << numberOfPoints - 1 << ")";
        }
        return message.str();
      }
    }
  }
  return std::string();
}

void BuildTriangleSoup(vtkPolyData* mesh, double xi, TriangleSoup& soup, SoupReport& report)
{
  soup = TriangleSoup();
  report = SoupReport();
  if (!mesh || !mesh->GetPoints())
  {
    return;
  }
  const vtkIdType numberOfPoints = mesh->GetNumberOfPoints();
  soup.Points.resize(std::size_t(numberOfPoints));
  vtkPoints* points = mesh->GetPoints();
  WithCoordinates(points, [&](const auto* xyz) {
    for (vtkIdType i = 0; i < numberOfPoints; ++i)
    {
      const double p[3] = { double(xyz[3 * i]), double(xyz[3 * i + 1]), double(xyz[3 * i + 2]) };
      report.NonFinitePoints +=
        std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]) ? 0 : 1;
      soup.Points[std::size_t(i)] = { { xi * p[0], xi * p[1], xi * p[2] } };
    }
  });
  report.Lines = mesh->GetNumberOfLines();
  report.Vertices = mesh->GetNumberOfVerts();
  report.Polygons = mesh->GetNumberOfPolys();
  report.Strips = mesh->GetNumberOfStrips();

  // Ids past the point list would read other memory (or crash) in every algorithm that follows.
  // VTK numbers cells vertices first, then lines, polygons, strips.
  const vtkIdType firstPolygon = report.Vertices + report.Lines;
  report.BadCell = CheckCellPointIds(mesh->GetPolys(), numberOfPoints, firstPolygon, "polygon");
  if (report.BadCell.empty())
  {
    report.BadCell = CheckCellPointIds(
      mesh->GetStrips(), numberOfPoints, firstPolygon + report.Polygons, "triangle strip");
  }
  if (!report.BadCell.empty())
  {
    return;
  }

  // A polygon of n points gives n - 2 triangles, a strip of n points too.
  vtkCellArray* polys = mesh->GetPolys();
  vtkCellArray* strips = mesh->GetStrips();
  soup.Triangles.reserve(std::size_t(std::max<vtkIdType>(0,
    polys->GetNumberOfConnectivityIds() - 2 * polys->GetNumberOfCells() +
      strips->GetNumberOfConnectivityIds() - 2 * strips->GetNumberOfCells())));
  vtkNew<vtkPolygon> polygon;
  vtkNew<vtkIdList> triangleIds;
  std::vector<vtkIdType> polygonIds;
  WithCellStorage(polys, [&](const auto* connectivity, const auto* offsets) {
    for (vtkIdType cell = 0; cell < polys->GetNumberOfCells(); ++cell)
    {
      const auto* ids = connectivity + offsets[cell];
      const vtkIdType size = vtkIdType(offsets[cell + 1] - offsets[cell]);
      if (size < 3)
      {
        continue;
      }
      if (size == 3)
      {
        soup.Triangles.push_back({ { std::int64_t(ids[0]), std::int64_t(ids[1]), std::int64_t(ids[2]) } });
        continue;
      }
      polygonIds.assign(ids, ids + size);
      polygon->Initialize(int(size), polygonIds.data(), points);
      if (polygon->Triangulate(triangleIds) && triangleIds->GetNumberOfIds() >= 3)
      {
        // Triangulate() returns indices into the polygon's own point list.
        for (vtkIdType k = 0; k + 2 < triangleIds->GetNumberOfIds(); k += 3)
        {
          soup.Triangles.push_back({ { polygonIds[std::size_t(triangleIds->GetId(k))],
            polygonIds[std::size_t(triangleIds->GetId(k + 1))],
            polygonIds[std::size_t(triangleIds->GetId(k + 2))] } });
        }
      }
      else
      {
        for (vtkIdType k = 1; k + 1 < size; ++k)
        {
          soup.Triangles.push_back({ { std::int64_t(ids[0]), std::int64_t(ids[k]), std::int64_t(ids[k + 1]) } });
        }
      }
    }
  });
  WithCellStorage(strips, [&](const auto* connectivity, const auto* offsets) {
    for (vtkIdType cell = 0; cell < strips->GetNumberOfCells(); ++cell)
    {
      const auto* ids = connectivity + offsets[cell];
      const vtkIdType size = vtkIdType(offsets[cell + 1] - offsets[cell]);
      for (vtkIdType k = 0; k + 2 < size; ++k)
      {
        soup.Triangles.push_back({ { std::int64_t(ids[k]), std::int64_t(ids[k + 1]), std::int64_t(ids[k + 2]) } });
      }
    }
  });
}

std::array<std::int64_t, 6> LatticeBoundsOfMesh(const double worldBounds[6], double xi, int padding)
{
  std::array<std::int64_t, 6> cells;
  for (int a = 0; a < 3; ++a)
  {
    cells[2 * a] = std::int64_t(std::floor(xi * worldBounds[2 * a] + 0.5)) - padding;
    cells[2 * a + 1] = std::int64_t(std::floor(xi * worldBounds[2 * a + 1] + 0.5)) + padding;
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

void SetUpLatticeImage(vtkImageData* image, const std::array<std::int64_t, 6>& cellBounds, double xi)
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

/// Gives `array` `values` uninitialized values in an AllocateBuffer buffer (huge pages when big:
/// these arrays are sized by the grid or the voxels) that the array owns and frees.
template <typename ArrayType>
typename ArrayType::ValueType* AllocateValues(ArrayType* array, vtkIdType values)
{
  using Value = typename ArrayType::ValueType;
  auto* buffer = static_cast<Value*>(AllocateBuffer(std::size_t(std::max<vtkIdType>(values, 0)) * sizeof(Value)));
  array->SetArray(buffer, values, 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
  return buffer;
}

/// The lattice key of every point of a voxel list; false when a point is off the lattice range.
bool ListKeys(vtkPolyData* list, double xi, std::vector<VoxelKey>& keys)
{
  const vtkIdType n = list->GetNumberOfPoints();
  keys.resize(std::size_t(n));
  if (n == 0)
  {
    return true;
  }
  bool fits = true;
  auto convert = [&](const auto* xyz) {
    for (vtkIdType i = 0; i < n && fits; ++i)
    {
      std::int32_t c[3];
      for (int a = 0; a < 3; ++a)
      {
        const double lattice = std::floor(double(xyz[3 * i + a]) * xi + 0.5);
        fits = fits && CoordinateFits(lattice);
        c[a] = fits ? std::int32_t(lattice) : 0;
      }
      keys[std::size_t(i)] = PackVoxel(c[0], c[1], c[2]);
    }
  };
  // The suite writes float points.
  WithCoordinates(list->GetPoints(), convert);
  return fits;
}

/// Where the voxel of each key sits in the arrays of `data`: its cell in an image, its point in
/// a voxel list. -1 when absent.
std::vector<std::int64_t> LocateVoxels(vtkDataSet* data, const std::vector<VoxelKey>& keys)
{
  std::vector<std::int64_t> where(keys.size(), -1);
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

void EnsureVoxelOutput(vtkInformation* outInfo, bool voxelList)
{
  vtkDataObject* current = outInfo->Get(vtkDataObject::DATA_OBJECT());
  const bool matches = voxelList ? vtkPolyData::SafeDownCast(current) != nullptr
                                 : vtkImageData::SafeDownCast(current) != nullptr;
  if (!matches)
  {
    vtkSmartPointer<vtkDataObject> created;
    if (voxelList)
    {
      created = vtkSmartPointer<vtkPolyData>::New();
    }
    else
    {
      created = vtkSmartPointer<vtkImageData>::New();
    }
    outInfo->Set(vtkDataObject::DATA_OBJECT(), created);
  }
}

void ScatterVoxelValues(const std::vector<VoxelKey>& keys, const std::vector<std::int32_t>& values,
  std::int32_t fill, vtkDataSet* output, vtkIntArray* array)
{
  const vtkIdType tuples = IsVoxelList(output) ? output->GetNumberOfPoints() : output->GetNumberOfCells();
  array->SetNumberOfComponents(1);
  int* out = AllocateValues(array, tuples);
  vtkSMPTools::Fill(out, out + tuples, fill);
  const std::vector<std::int64_t> where = LocateVoxels(output, keys);
  for (std::size_t i = 0; i < keys.size(); ++i)
  {
    if (where[i] >= 0)
    {
      out[where[i]] = values[i];
    }
  }
}

bool GatherVoxelValues(vtkDataSet* data, const char* name, const std::vector<VoxelKey>& keys,
  std::vector<std::int32_t>& values)
{
  vtkDataSetAttributes* attributes = VoxelAttributes(data);
  auto* array = attributes ? vtkIntArray::SafeDownCast(attributes->GetArray(name)) : nullptr;
  const vtkIdType tuples = IsVoxelList(data) ? data->GetNumberOfPoints() : data->GetNumberOfCells();
  if (!array || array->GetNumberOfTuples() != tuples)
  {
    return false;
  }
  const int* in = array->GetPointer(0);
  const std::vector<std::int64_t> where = LocateVoxels(data, keys);
  values.resize(keys.size());
  for (std::size_t i = 0; i < keys.size(); ++i)
  {
    values[i] = where[i] >= 0 ? in[where[i]] : -1;
  }
  return true;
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
    vtkSMPTools::Fill(label, label + tuples, std::uint8_t(EmptyLabel));
    vtkSMPTools::Fill(triangle, triangle + tuples, -1);
    vtkSMPTools::Fill(axis, axis + tuples, static_cast<signed char>(-1));
    vtkSMPTools::Fill(ghost, ghost + tuples, std::uint8_t(vtkDataSetAttributes::HIDDENCELL));
    const CellLocator cellOf(image);
    for (std::size_t i = 0; i < voxels.Size(); ++i)
    {
      const std::int64_t cell = cellOf(voxels.Keys[i]);
      label[cell] = voxels.Labels[i];
      triangle[cell] = voxels.TriangleIds[i];
      axis[cell] = static_cast<signed char>(voxels.Axes[i]);
      ghost[cell] = 0;
    }
    image->GetCellData()->AddArray(ghosts);
  }
  vtkDataSetAttributes* attributes = VoxelAttributes(output);
  attributes->AddArray(labels);
  attributes->SetActiveScalars(names::VoxelLabel);
  attributes->AddArray(triangles);
  attributes->AddArray(axes);
}

bool ReadVoxelSet(vtkDataSet* data, VoxelSet& voxels, double& xi, std::string& error)
{
  voxels.Clear();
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
    error = "the input has no positive 'ScaleFactor' field value: it is not a voxel set of the "
            "DIG suite (NaiveVoxelize output)";
    return false;
  }
  vtkDataSetAttributes* attributes = VoxelAttributes(data);
  const vtkIdType tuples = list ? list->GetNumberOfPoints() : image->GetNumberOfCells();
  auto* labels = vtkUnsignedCharArray::SafeDownCast(attributes->GetArray(names::VoxelLabel));
  if (!labels || labels->GetNumberOfTuples() != tuples)
  {
    error = list ? "the voxel list has no uint8 point array 'VoxelLabel' with one value per point"
                 : "the image has no uint8 cell array 'VoxelLabel' with one value per cell";
    return false;
  }
  auto* triangles = vtkIntArray::SafeDownCast(attributes->GetArray(names::TriangleId));
  auto* axes = vtkSignedCharArray::SafeDownCast(attributes->GetArray(names::FunctionalAxis));
  const std::uint8_t* label = labels->GetPointer(0);
  const int* triangle =
    triangles && triangles->GetNumberOfTuples() == tuples ? triangles->GetPointer(0) : nullptr;
  const signed char* axis = axes && axes->GetNumberOfTuples() == tuples ? axes->GetPointer(0) : nullptr;
  auto push = [&](VoxelKey key, std::int64_t at) {
    voxels.PushBack(key, label[at], triangle ? triangle[at] : -1,
      std::uint8_t(axis && axis[at] >= 0 ? axis[at] : 0));
  };
  if (list)
  {
    std::vector<VoxelKey> keys;
    if (!ListKeys(list, xi, keys))
    {
      error = "a point of the voxel list lies outside the supported lattice range";
      return false;
    }
    voxels.Reserve(keys.size());
    auto pushUnlessEmptyOrRepeated = [&](std::int64_t at) {
      const VoxelKey key = keys[std::size_t(at)];
      if (label[at] != EmptyLabel && (voxels.Keys.empty() || voxels.Keys.back() != key))
      {
        push(key, at);
      }
    };
    if (std::is_sorted(keys.begin(), keys.end())) // the suite's own lists
    {
      for (std::size_t at = 0; at < keys.size(); ++at)
      {
        pushUnlessEmptyOrRepeated(std::int64_t(at));
      }
      return true;
    }
    std::vector<std::int64_t> order(keys.size());
    for (std::size_t i = 0; i < order.size(); ++i)
    {
      order[i] = std::int64_t(i);
    }
    std::stable_sort(order.begin(), order.end(),
      [&keys](std::int64_t a, std::int64_t b) { return keys[std::size_t(a)] < keys[std::size_t(b)]; });
    for (std::int64_t at : order)
    {
      pushUnlessEmptyOrRepeated(at);
    }
    return true;
  }
  int extent[6];
  image->GetExtent(extent);
  const std::int64_t nx = extent[1] - extent[0];
  const std::int64_t ny = extent[3] - extent[2];
  const std::int64_t nz = extent[5] - extent[4];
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
          push(PackVoxel(std::int32_t(extent[0] + i), std::int32_t(extent[2] + j),
                 std::int32_t(extent[4] + k)),
            cell);
        }
      }
    }
  }
  return true;
}

namespace
{
template <typename ArrayType, typename Value>
void SetColumnValue(vtkTable* table, const std::string& name, Value value)
{
  auto* column = ArrayType::SafeDownCast(table->GetColumnByName(name.c_str()));
  if (!column)
  {
    vtkNew<ArrayType> created;
    created->SetName(name.c_str());
    created->SetNumberOfValues(std::max<vtkIdType>(1, table->GetNumberOfRows()));
    table->AddColumn(created);
    column = created;
  }
  column->SetValue(0, value);
}
} // namespace

void AppendTopologyRow(vtkTable* table, const VoxelTopologyResult& result, const std::string& genusName)
{
  SetColumnValue<vtkIdTypeArray>(table, "NumberOfVoxels", vtkIdType(result.NumberOfVoxels));
  SetColumnValue<vtkIdTypeArray>(table, "EulerCharacteristic", vtkIdType(result.EulerCharacteristic));
  SetColumnValue<vtkIdTypeArray>(table, "B0", vtkIdType(result.B0));
  SetColumnValue<vtkIdTypeArray>(table, "B1", vtkIdType(result.B1));
  SetColumnValue<vtkIdTypeArray>(table, "B2", vtkIdType(result.B2));
  SetColumnValue<vtkIdTypeArray>(table, genusName, vtkIdType(result.Genus));
  SetColumnValue<vtkStringArray>(table, genusName + "Note", vtkStdString(result.GenusNote));
  SetColumnValue<vtkIntArray>(table, "IsSeparating", result.IsSeparating ? 1 : 0);
  SetColumnValue<vtkIdTypeArray>(
    table, "ComplementComponents", vtkIdType(result.ComplementComponents));
}

void AppendMeshTopologyColumns(
  vtkTable* table, const MeshTopologyResult& mesh, const VoxelTopologyResult& voxels)
{
  SetColumnValue<vtkIdTypeArray>(table, names::MeshEulerCharacteristic, vtkIdType(mesh.EulerCharacteristic));
  SetColumnValue<vtkIdTypeArray>(table, names::MeshComponents, vtkIdType(mesh.Components));
  SetColumnValue<vtkIntArray>(table, names::MeshIsClosed, mesh.IsClosed ? 1 : 0);
  SetColumnValue<vtkIntArray>(table, names::MeshIsManifold, mesh.IsManifold ? 1 : 0);
  SetColumnValue<vtkIdTypeArray>(table, names::MeshGenus, vtkIdType(mesh.Genus));
  SetColumnValue<vtkStringArray>(table, names::MeshTopologyNote, vtkStdString(mesh.Note));
  const TopologyComparison comparison = MeshTopology::Compare(mesh, voxels);
  SetColumnValue<vtkIntArray>(table, names::TopologyPreserved, comparison.Preserved);
  SetColumnValue<vtkStringArray>(table, names::TopologyPreservedNote, vtkStdString(comparison.Note));
}

ProgressHooks FilterProgress(vtkAlgorithm* filter, double begin, double end)
{
  ProgressHooks hooks;
  hooks.Report = [filter, begin, end](double p) { filter->UpdateProgress(begin + (end - begin) * p); };
  hooks.Abort = [filter]() { return filter->CheckAbort(); };
  return hooks;
}

std::string FailedStageOf(vtkDataObject* data)
{
  auto* stage = data && data->GetFieldData()
    ? vtkStringArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(names::FailedStage))
    : nullptr;
  return stage && stage->GetNumberOfValues() > 0 ? stage->GetValue(0) : std::string();
}

namespace
{
bool IsEmptyOutput(vtkDataObject* data)
{
  if (auto* table = vtkTable::SafeDownCast(data))
  {
    return table->GetNumberOfRows() == 0;
  }
  auto* set = vtkDataSet::SafeDownCast(data);
  return !set || (set->GetNumberOfPoints() == 0 && set->GetNumberOfCells() == 0);
}

void MarkFailed(vtkInformationVector* outputVector, const std::string& stage, bool empty)
{
  for (int i = 0; i < outputVector->GetNumberOfInformationObjects(); ++i)
  {
    vtkDataObject* output = outputVector->GetInformationObject(i)->Get(vtkDataObject::DATA_OBJECT());
    if (!output)
    {
      continue;
    }
    if (empty)
    {
      output->Initialize();
    }
    vtkNew<vtkStringArray> marker;
    marker->SetName(names::FailedStage);
    marker->InsertNextValue(stage);
    output->GetFieldData()->AddArray(marker);
  }
}
} // namespace

vtkTypeBool GuardedProcessRequest(vtkAlgorithm* filter, const char* stage, vtkInformation* request,
  vtkInformationVector** inputVector, vtkInformationVector* outputVector,
  const std::function<vtkTypeBool()>& process)
{
  const bool data = request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()) != 0;
  if (data)
  {
    for (int port = 0; port < filter->GetNumberOfInputPorts(); ++port)
    {
      for (int i = 0; i < inputVector[port]->GetNumberOfInformationObjects(); ++i)
      {
        const std::string failed =
          FailedStageOf(inputVector[port]->GetInformationObject(i)->Get(vtkDataObject::DATA_OBJECT()));
        if (!failed.empty())
        {
          MarkFailed(outputVector, failed, true);
          return 1;
        }
      }
    }
  }
  std::string failure;
  try
  {
    const vtkTypeBool result = process();
    if (data && !IsQuietEmptyRank())
    {
      bool empty = true;
      for (int i = 0; i < outputVector->GetNumberOfInformationObjects() && empty; ++i)
      {
        empty = IsEmptyOutput(outputVector->GetInformationObject(i)->Get(vtkDataObject::DATA_OBJECT()));
      }
      if (empty)
      {
        MarkFailed(outputVector, stage, false);
      }
    }
    return result;
  }
  catch (const std::bad_alloc&)
  {
    failure = "out of memory: the system could not give this execution the memory it needs "
              "(a finer lattice, or voxels spread over a huge box, need more). Lower the "
              "Resolution (or ScaleFactor), or MemoryLimit so that NaiveVoxelize refuses such "
              "sizes before it starts";
  }
  catch (const std::system_error& exception)
  {
    failure = std::string("the system refused a resource (") + exception.what() +
      "): memory or threads are short";
  }
  catch (const std::exception& exception)
  {
    failure = std::string("internal error: ") + exception.what();
  }
  vtkErrorWithObjectMacro(filter, << stage << ": " << failure << ".");
  MarkFailed(outputVector, stage, true);
  return 1;
}

void RequestWholeInput(vtkInformation* info)
{
  if (!info)
  {
    return;
  }
  if (info->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    int extent[6];
    info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
    info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent, 6);
  }
  info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
  info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
  info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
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
