// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digVoxelizeReport.h
 * @brief BenchmarkVoxelize's report: its numbers as text, and the Markdown tables (the
 * voxelization against VTK's voxelizers, the whole chain per stage, the targets, the notes).
 */
#ifndef digVoxelizeReport_h
#define digVoxelizeReport_h

#include "digVoxelizeBenchmark.h"

#include <string>
#include <vector>

namespace digbench::voxelize
{

const char* OutputName(int outputType);
/// Seconds, with 4, 3 or 1 decimals by size; "n/a" for NaN.
std::string Time(double t);
std::string MiB(double m);
/// With thousands separators; "n/a" when negative.
std::string Count(long long n);
/// Millions of cells.
std::string Cells(double n);

/// The Markdown report of `cases` (in report order: spheres before tori, then triangles, then
/// Resolution), ending with the machine.
std::string Markdown(std::vector<CaseResult> cases, const Options& options);

} // namespace digbench::voxelize

#endif
