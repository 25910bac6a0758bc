// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digVoxelizeRuns.h
 * @brief BenchmarkVoxelize's measurements: the grid every method uses, and one configuration's
 * timed runs of the DIG chain, vtkVoxelModeller and vtkPolyDataToImageStencil (run in a child
 * process, digVoxelizeIsolation.h).
 */
#ifndef digVoxelizeRuns_h
#define digVoxelizeRuns_h

#include "digVoxelizeBenchmark.h"

#include <vtkPolyData.h>

#include <string>

namespace digbench::voxelize
{

/// The grid vtkNaiveVoxelize reports for `mesh` at `resolution` (RequestInformation only).
Grid ProbeGrid(vtkPolyData* mesh, int resolution);

/// NaiveVoxelize -> GracefulRepair (-> GeodesicBFS -> DIGExtract with --no-chain off), each
/// stage timed, `runs` times.
JobResult RunDIG(vtkPolyData* mesh, int resolution, const Grid& grid, int outputType, int threads,
  int runs, const Options& options, const std::string& label);

/// vtkVoxelModeller on the same grid, `runs` times, and the share of the DIG voxels it marks.
JobResult RunVoxelModeller(vtkPolyData* mesh, int resolution, const Grid& grid, int runs,
  const Options& options, const std::string& label);

#ifdef DIG_BENCHMARK_HAVE_STENCIL
/// vtkPolyDataToImageStencil on the same grid, `runs` times.
JobResult RunStencil(
  vtkPolyData* mesh, const Grid& grid, int threads, int runs, const std::string& label);
#endif

} // namespace digbench::voxelize

#endif
