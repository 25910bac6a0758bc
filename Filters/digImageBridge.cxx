// SPDX-License-Identifier: BSD-3-Clause
#include "digImageBridge.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolygon.h>
#include <vtkSignedCharArray.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>

namespace dig
{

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
  for (vtkIdType i = 0; i < numberOfPoints; ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      ++report.NonFinitePoints;
    }
    soup.Points[std::size_t(i)] = { { xi * p[0], xi * p[1], xi * p[2] } };
  }
  report.Lines = mesh->GetNumberOfLines();
  report.Vertices = mesh->GetNumberOfVerts();
  report.Polygons = mesh->GetNumberOfPolys();
  report.Strips = mesh->GetNumberOfStrips();

  vtkNew<vtkPolygon> polygon;
  vtkNew<vtkIdList> triangleIds;
  auto polys = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (polys->GoToFirstCell(); !polys->IsDoneWithTraversal(); polys->GoToNextCell())
  {
    vtkIdType size;
    const vtkIdType* ids;
    polys->GetCurrentCell(size, ids);
    if (size < 3)
    {
      continue;
    }
    if (size == 3)
    {
      soup.Triangles.push_back({ { ids[0], ids[1], ids[2] } });
      continue;
    }
    polygon->Initialize(int(size), ids, points);
    if (polygon->Triangulate(triangleIds) && triangleIds->GetNumberOfIds() >= 3)
    {
      // Triangulate() returns indices into the polygon's own point list.
      for (vtkIdType k = 0; k + 2 < triangleIds->GetNumberOfIds(); k += 3)
      {
        soup.Triangles.push_back({ { ids[triangleIds->GetId(k)], ids[triangleIds->GetId(k + 1)],
          ids[triangleIds->GetId(k + 2)] } });
      }
    }
    else
    {
      for (vtkIdType k = 1; k + 1 < size; ++k)
      {
        soup.Triangles.push_back({ { ids[0], ids[k], ids[k + 1] } });
      }
    }
  }
  auto strips = vtk::TakeSmartPointer(mesh->GetStrips()->NewIterator());
  for (strips->GoToFirstCell(); !strips->IsDoneWithTraversal(); strips->GoToNextCell())
  {
    vtkIdType size;
    const vtkIdType* ids;
    strips->GetCurrentCell(size, ids);
    for (vtkIdType k = 0; k + 2 < size; ++k)
    {
      soup.Triangles.push_back({ { ids[k], ids[k + 1], ids[k + 2] } });
    }
  }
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
} // namespace

void ScatterToCells(const std::vector<VoxelKey>& keys, const std::vector<std::int32_t>& values,
  std::int32_t fill, vtkImageData* image, vtkIntArray* array)
{
  const vtkIdType cells = image->GetNumberOfCells();
  array->SetNumberOfComponents(1);
  array->SetNumberOfValues(cells);
  int* out = array->GetPointer(0);
  vtkSMPTools::Fill(out, out + cells, fill);
  const CellLocator cellOf(image);
  for (std::size_t i = 0; i < keys.size(); ++i)
  {
    out[cellOf(keys[i])] = values[i];
  }
}

bool GatherFromCells(vtkImageData* image, const char* name, const std::vector<VoxelKey>& keys,
  std::vector<std::int32_t>& values)
{
  auto* array = vtkIntArray::SafeDownCast(image->GetCellData()->GetArray(name));
  if (!array || array->GetNumberOfTuples() != image->GetNumberOfCells())
  {
    return false;
  }
  const int* in = array->GetPointer(0);
  const CellLocator cellOf(image);
  values.resize(keys.size());
  for (std::size_t i = 0; i < keys.size(); ++i)
  {
    values[i] = in[cellOf(keys[i])];
  }
  return true;
}

void WriteVoxelArrays(const VoxelSet& voxels, vtkImageData* image)
{
  const vtkIdType cells = image->GetNumberOfCells();
  const CellLocator cellOf(image);

  vtkNew<vtkUnsignedCharArray> labels;
  labels->SetName(names::VoxelLabel);
  labels->SetNumberOfValues(cells);
  vtkNew<vtkIntArray> triangles;
  triangles->SetName(names::TriangleId);
  triangles->SetNumberOfValues(cells);
  vtkNew<vtkSignedCharArray> axes;
  axes->SetName(names::FunctionalAxis);
  axes->SetNumberOfValues(cells);
  std::uint8_t* label = labels->GetPointer(0);
  int* triangle = triangles->GetPointer(0);
  signed char* axis = axes->GetPointer(0);
  vtkSMPTools::Fill(label, label + cells, std::uint8_t(EmptyLabel));
  vtkSMPTools::Fill(triangle, triangle + cells, -1);
  vtkSMPTools::Fill(axis, axis + cells, static_cast<signed char>(-1));
  for (std::size_t i = 0; i < voxels.Size(); ++i)
  {
    const std::int64_t cell = cellOf(voxels.Keys[i]);
    label[cell] = voxels.Labels[i];
    triangle[cell] = voxels.TriangleIds[i];
    axis[cell] = static_cast<signed char>(voxels.Axes[i]);
  }
  vtkCellData* cd = image->GetCellData();
  cd->AddArray(labels);
  cd->SetActiveScalars(names::VoxelLabel);
  cd->AddArray(triangles);
  cd->AddArray(axes);
}

bool ReadVoxelSet(vtkImageData* image, VoxelSet& voxels, double& xi, std::string& error)
{
  voxels.Clear();
  xi = GetFieldValue(image, names::ScaleFactor, 0.0);
  if (!image)
  {
    error = "no input image";
    return false;
  }
  if (!(xi > 0.0))
  {
    error = "the image has no positive 'ScaleFactor' field value: it is not a voxel image of the "
            "DIG suite (NaiveVoxelize output)";
    return false;
  }
  auto* labels = vtkUnsignedCharArray::SafeDownCast(image->GetCellData()->GetArray(names::VoxelLabel));
  if (!labels || labels->GetNumberOfTuples() != image->GetNumberOfCells())
  {
    error = "the image has no uint8 cell array 'VoxelLabel' with one value per cell";
    return false;
  }
  auto* triangles = vtkIntArray::SafeDownCast(image->GetCellData()->GetArray(names::TriangleId));
  auto* axes = vtkSignedCharArray::SafeDownCast(image->GetCellData()->GetArray(names::FunctionalAxis));
  int extent[6];
  image->GetExtent(extent);
  const std::int64_t nx = extent[1] - extent[0];
  const std::int64_t ny = extent[3] - extent[2];
  const std::int64_t nz = extent[5] - extent[4];
  const std::uint8_t* label = labels->GetPointer(0);
  const int* triangle = triangles ? triangles->GetPointer(0) : nullptr;
  const signed char* axis = axes ? axes->GetPointer(0) : nullptr;
  std::int64_t cell = 0;
  for (std::int64_t k = 0; k < nz; ++k)
  {
    for (std::int64_t j = 0; j < ny; ++j)
    {
      for (std::int64_t i = 0; i < nx; ++i, ++cell)
      {
        if (label[cell] != EmptyLabel)
        {
          voxels.PushBack(PackVoxel(std::int32_t(extent[0] + i), std::int32_t(extent[2] + j),
                            std::int32_t(extent[4] + k)),
            label[cell], triangle ? triangle[cell] : -1,
            std::uint8_t(axis && axis[cell] >= 0 ? axis[cell] : 0));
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

} // namespace dig
