// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digVoxelizeBenchmark.h
 * @brief BenchmarkVoxelize's options, its grid and its results (one configuration's runs, one
 * case's jobs), shared by its runs (digVoxelizeRuns.h), its process isolation and raw results
 * (digVoxelizeIsolation.h) and its Markdown report (digVoxelizeReport.h).
 */
#ifndef digVoxelizeBenchmark_h
#define digVoxelizeBenchmark_h

#include "digBenchmarkSupport.h"
#include "vtkNaiveVoxelize.h"

#include <array>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace digbench::voxelize
{

//------------------------------------------------------------------------------------------------
// Options.
struct Options
{
  std::vector<int> Resolutions{ 128, 256, 512, 1024 };
  std::vector<MeshSpec> Meshes;
  std::vector<int> Threads{ 1, 2 };
  /// vtkNaiveVoxelize OutputType values to run: IMAGE (dense, the default) and VOXEL_LIST.
  std::vector<int> Outputs{ vtkNaiveVoxelize::IMAGE, vtkNaiveVoxelize::VOXEL_LIST };
  int Runs = 5;
  int BigRuns = 3;          ///< runs for grids of more than BigCells cells
  int AlternativeRuns = -1; ///< -1: as many as the DIG runs
  double BigCells = 1.0e8;
  double Timeout = 0.0;     ///< seconds per child process, 0 = none
  double MemoryLimit = 0.0; ///< vtkNaiveVoxelize MemoryLimit (MiB), 0 = the filter's default
  bool Alternatives = true;
  bool DIG = true;
  bool Chain = true;
  bool Fork = true;
  bool MeshesGiven = false;
  std::string Markdown;
  std::string Save;              ///< write this invocation's raw results here
  std::vector<std::string> Load; ///< raw results of earlier invocations to report with
};

//------------------------------------------------------------------------------------------------
// The grid every method uses.
struct Grid
{
  int Extent[6] = { 0, -1, 0, -1, 0, -1 }; ///< point extent of the DIG image (cells + 1)
  double Origin[3] = { 0, 0, 0 };
  double Spacing[3] = { 1, 1, 1 };

  int Cells(int axis) const { return this->Extent[2 * axis + 1] - this->Extent[2 * axis]; }
  double NumberOfCells() const { return double(Cells(0)) * Cells(1) * Cells(2); }
  /// World centre of the first (lowest) cell on `axis`.
  double FirstCentre(int axis) const
  {
    return this->Origin[axis] + this->Spacing[axis] * (this->Extent[2 * axis] + 0.5);
  }
  double LastCentre(int axis) const
  {
    return this->Origin[axis] + this->Spacing[axis] * (this->Extent[2 * axis + 1] - 0.5);
  }
  std::string Text() const
  {
    std::ostringstream s;
    s << Cells(0) << "x" << Cells(1) << "x" << Cells(2);
    return s.str();
  }
};

//------------------------------------------------------------------------------------------------
// One configuration's measurements, passed from the child process as text.
struct RunSample
{
  std::array<double, 5> Times{ { 0, 0, 0, 0, 0 } }; ///< naive, repair, bfs, extract, total
  double VoxelizePeakMiB = std::nan("");            ///< after naive + repair (DIG) or the run
  double PeakMiB = std::nan("");                    ///< after the whole run
  double CpuSeconds = std::nan("");                 ///< process CPU time of the run (all threads)
  double VoxelizeCpuSeconds = std::nan("");         ///< the same for naive + repair (DIG)
  double MinorFaults = std::nan("");                ///< page faults served without I/O in the run
};

struct JobResult
{
  bool Ok = false;
  std::string Error;
  std::vector<RunSample> Runs;
  long long Voxels = -1;         ///< DIG: naive + Steiner; VM: occupied; stencil: solid
  long long NaiveVoxels = -1;    ///< DIG only
  double BaseMiB = std::nan(""); ///< resident size of the child before its first run
  double Agreement = -1;         ///< VM: fraction of the DIG voxels VM also marks
  std::string Note;              ///< DIG: genus read by DIGExtract / of the voxels
  int Threads = 0;

  /// Warm median of a time column (runs after the first); the cold run when there is one run.
  double Warm(int column) const
  {
    std::vector<double> v;
    for (std::size_t i = 1; i < this->Runs.size(); ++i)
    {
      v.push_back(this->Runs[i].Times[std::size_t(column)]);
    }
    return v.empty() ? this->Cold(column) : Median(v);
  }
  double Cold(int column) const
  {
    return this->Runs.empty() ? std::nan("") : this->Runs[0].Times[std::size_t(column)];
  }
  /// Warm median of the CPU seconds of naive + repair (DIG) or of the run (alternatives).
  double WarmVoxelizeCpu() const
  {
    std::vector<double> v;
    for (std::size_t i = this->Runs.size() > 1 ? 1 : 0; i < this->Runs.size(); ++i)
    {
      v.push_back(this->Runs[i].VoxelizeCpuSeconds);
    }
    return Median(v);
  }
  /// Warm median of the CPU seconds or minor faults of a run.
  double WarmUsage(bool cpu) const
  {
    std::vector<double> v;
    for (std::size_t i = this->Runs.size() > 1 ? 1 : 0; i < this->Runs.size(); ++i)
    {
      v.push_back(cpu ? this->Runs[i].CpuSeconds : this->Runs[i].MinorFaults);
    }
    return Median(v);
  }
  /// Warm median of naive + repair, per run.
  double WarmVoxelize() const
  {
    std::vector<double> v;
    for (std::size_t i = 1; i < this->Runs.size(); ++i)
    {
      v.push_back(this->Runs[i].Times[0] + this->Runs[i].Times[1]);
    }
    return v.empty() ? this->ColdVoxelize() : Median(v);
  }
  double ColdVoxelize() const
  {
    return this->Runs.empty() ? std::nan("") : this->Runs[0].Times[0] + this->Runs[0].Times[1];
  }
  double MaxPeak(bool voxelize) const
  {
    double peak = std::nan("");
    for (const auto& r : this->Runs)
    {
      const double p = voxelize ? r.VoxelizePeakMiB : r.PeakMiB;
      if (!std::isnan(p) && (std::isnan(peak) || p > peak))
      {
        peak = p;
      }
    }
    return peak;
  }
};

/// One case (a mesh at a Resolution): its grid and its jobs.
struct CaseResult
{
  std::string Mesh;
  long long Triangles = 0;
  int Resolution = 0;
  Grid Cells;
  std::map<std::pair<int, int>, JobResult> DIG; ///< by (OutputType, threads)
  JobResult VoxelModeller;
  std::map<int, JobResult> Stencil; ///< by threads
  double Load = std::nan("");       ///< 1-minute load average when the case started
};

} // namespace digbench::voxelize

#endif
