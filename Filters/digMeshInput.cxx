// SPDX-License-Identifier: BSD-3-Clause
#include "digMeshInput.h"

#include "digPointCoordinates.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolygon.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <vector>

namespace dig
{
namespace
{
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

vtkIdType ComputeMeshBounds(vtkPolyData* mesh, double bounds[6])
{
  for (int a = 0; a < 3; ++a)
  {
    bounds[2 * a] = std::numeric_limits<double>::infinity();
    bounds[2 * a + 1] = -std::numeric_limits<double>::infinity();
  }
  vtkPoints* points = mesh ? mesh->GetPoints() : nullptr;
  const vtkIdType n = points ? points->GetNumberOfPoints() : 0;
  if (n == 0)
  {
    return 0;
  }
  std::vector<std::uint8_t> used(std::size_t(n), 0);
  for (vtkCellArray* cells : { mesh->GetPolys(), mesh->GetStrips() })
  {
    if (!cells || cells->GetNumberOfConnectivityIds() == 0)
    {
      continue;
    }
    WithCellStorage(cells, [&](const auto* connectivity, const auto*) {
      const vtkIdType ids = cells->GetNumberOfConnectivityIds();
      for (vtkIdType k = 0; k < ids; ++k)
      {
        const vtkIdType id = vtkIdType(connectivity[k]);
        if (id >= 0 && id < n)
        {
          used[std::size_t(id)] = 1;
        }
      }
    });
  }
  vtkIdType nonFinite = 0;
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
      if (!used[std::size_t(i)])
      {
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
        message << " names point " << ids[k] << ", but the mesh has " << numberOfPoints
                << " points";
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
        soup.Triangles.push_back(
          { { std::int64_t(ids[0]), std::int64_t(ids[1]), std::int64_t(ids[2]) } });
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
          soup.Triangles.push_back(
            { { std::int64_t(ids[0]), std::int64_t(ids[k]), std::int64_t(ids[k + 1]) } });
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
        soup.Triangles.push_back(
          { { std::int64_t(ids[k]), std::int64_t(ids[k + 1]), std::int64_t(ids[k + 2]) } });
      }
    }
  });
}

} // namespace dig
