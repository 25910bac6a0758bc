// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digMeshInput.h
 * @brief A vtkPolyData mesh as the algorithms' triangle soup: triangulation and scaling, the
 * bounds of its points, and the check of its cells' point ids.
 */
#ifndef digMeshInput_h
#define digMeshInput_h

#include "DIGFiltersModule.h"
#include "digTriangleSoup.h"

#include <vtkType.h>

#include <string>

class vtkCellArray;
class vtkPoints;
class vtkPolyData;

namespace dig
{

/// What BuildTriangleSoup found besides triangles.
struct SoupReport
{
  vtkIdType Polygons = 0;
  vtkIdType Strips = 0;
  vtkIdType Lines = 0;
  vtkIdType Vertices = 0;
  vtkIdType NonFinitePoints = 0;
  /// Not empty when a polygon or strip names a point the mesh does not have (or its cell array
  /// is inconsistent): the cell and the id. The soup is then left without triangles.
  std::string BadCell;
};

/// Bounds {xmin, xmax, ymin, ymax, zmin, zmax} of the finite points that the mesh's polygons
/// and strips use (what is voxelized: a point no polygon names, as OBJ files and clipped meshes
/// leave, does not size the lattice; ids out of range are left to CheckCellPointIds); returns
/// the number of points of the whole mesh with a NaN or infinite coordinate, left out. Without
/// such points the bounds are empty (min +inf, max -inf).
DIGFILTERS_EXPORT vtkIdType ComputeMeshBounds(vtkPolyData* mesh, double bounds[6]);

/// Empty when `cells` (null counts as none) is consistent and names points 0 .. numberOfPoints
/// - 1 only; otherwise the reason, naming the first bad cell as VTK numbers it (`firstCellId`
/// plus its place) and, when `kind` is given, its place among its kind ("cell 7 (polygon 3)
/// names point 12, but the mesh has 8 points (ids 0 .. 7)").
DIGFILTERS_EXPORT std::string CheckCellPointIds(
  vtkCellArray* cells, vtkIdType numberOfPoints, vtkIdType firstCellId, const char* kind);

/// Triangulates the polygons (ear clipping beyond triangles) and strips of `mesh` and scales
/// its points by `xi`. Triangle ids follow the order polygons then strips. Every point id is
/// checked first (report.BadCell).
DIGFILTERS_EXPORT void BuildTriangleSoup(
  vtkPolyData* mesh, double xi, TriangleSoup& soup, SoupReport& report);

} // namespace dig

#endif
