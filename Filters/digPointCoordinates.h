// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digPointCoordinates.h
 * @brief Fast reading of a vtkPoints' coordinates, shared by the mesh and the voxel-list input.
 *
 * Not installed: a helper of the module's own sources.
 */
#ifndef digPointCoordinates_h
#define digPointCoordinates_h

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkPoints.h>

#include <cstddef>
#include <vector>

namespace dig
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

} // namespace dig

#endif
