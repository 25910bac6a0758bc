// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digVoxelOutput.h
 * @brief The two representations of a voxel set as VTK data that the filters making voxel sets
 * (vtkNaiveVoxelize, vtkObjectSurface) offer: the values of their OutputType.
 */
#ifndef digVoxelOutput_h
#define digVoxelOutput_h

namespace dig
{

/// How a filter hands on its voxel set. vtkNaiveVoxelize::IMAGE / VOXEL_LIST and
/// vtkObjectSurface::IMAGE / VOXEL_LIST are these values, and so are the plugin's "Image" and
/// "Voxel list" entries (Plugin/DIGFilters.xml); digVoxelDataIO.h reads and writes both.
enum VoxelOutputType
{
  ImageOutput = 0,    ///< dense vtkImageData, cells = voxels
  VoxelListOutput = 1 ///< sparse vtkPolyData, one point per voxel
};

/// "image" or "voxel list", as the filters' PrintSelf name an OutputType.
constexpr const char* VoxelOutputTypeName(int type)
{
  return type == VoxelListOutput ? "voxel list" : "image";
}

} // namespace dig

#endif
