// SPDX-License-Identifier: BSD-3-Clause
#include "digVoxelizeRuns.h"

#include "digTestChain.h"
#include "digTestErrors.h"
#include "vtkDIGExtract.h"
#include "vtkGeodesicBFS.h"
#include "vtkGracefulRepair.h"
#include "vtkNaiveVoxelize.h"

#include <vtkBitArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkImageStencilData.h>
#include <vtkInformation.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkTable.h>
#include <vtkVariant.h>
#include <vtkVoxelModeller.h>
#ifdef DIG_BENCHMARK_HAVE_STENCIL
#include <vtkPolyDataToImageStencil.h>
#endif

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace digbench::voxelize
{

Grid ProbeGrid(vtkPolyData* mesh, int resolution)
{
  vtkNew<vtkNaiveVoxelize> probe;
  probe->SetInputData(mesh);
  probe->SetResolution(resolution);
  probe->SetMemoryLimit(1.0e9); // the probe allocates nothing; the real runs use the default
  probe->UpdateInformation();
  vtkInformation* info = probe->GetOutputInformation(0);
  Grid grid;
  info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), grid.Extent);
  info->Get(vtkDataObject::ORIGIN(), grid.Origin);
  info->Get(vtkDataObject::SPACING(), grid.Spacing);
  return grid;
}

namespace
{
bool SameGrid(vtkImageData* image, const Grid& grid, std::string& why)
{
  int extent[6];
  double origin[3], spacing[3];
  image->GetExtent(extent);
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  for (int a = 0; a < 6; ++a)
  {
    if (extent[a] != grid.Extent[a])
    {
      why = "the NaiveVoxelize output's extent differs from the probed grid";
      return false;
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    if (origin[a] != grid.Origin[a] || spacing[a] != grid.Spacing[a])
    {
      why = "the NaiveVoxelize output's origin or spacing differs from the probed grid";
      return false;
    }
  }
  return true;
}

/// The messages of `capture` in one line: "ERROR: " or "warning: " and each message without
/// VTK's file-and-line prefix, each followed by a space.
std::string OneLine(const digtest::MessageCapture* capture)
{
  std::string text;
  for (const digtest::MessageCapture::Message& m : capture->Messages)
  {
    // "ERROR: In file, line N\nvtkClass (0x...): message": keep the message.
    std::string message = m.Text;
    const std::size_t at = message.find("): ");
    if (at != std::string::npos)
    {
      message = message.substr(at + 3);
    }
    text += m.IsError ? "ERROR: " : "warning: ";
    text += message;
    text += " ";
  }
  return text;
}

bool HasError(const digtest::MessageCapture* capture)
{
  return OneLine(capture).find("ERROR") != std::string::npos;
}

long long FieldCount(vtkDataObject* data, const char* name)
{
  vtkDataArray* a = data && data->GetFieldData() ? data->GetFieldData()->GetArray(name) : nullptr;
  return a && a->GetNumberOfTuples() > 0 ? static_cast<long long>(a->GetTuple1(0)) : -1;
}

double FieldValue(vtkDataObject* data, const char* name)
{
  vtkDataArray* a = data && data->GetFieldData() ? data->GetFieldData()->GetArray(name) : nullptr;
  return a && a->GetNumberOfTuples() > 0 ? a->GetTuple1(0) : std::nan("");
}

std::string Cell(vtkTable* table, const char* column)
{
  if (!table || table->GetNumberOfRows() < 1 || !table->GetColumnByName(column))
  {
    return "?";
  }
  return table->GetValueByName(0, column).ToString();
}

void Progress(const std::string& what, int run, int runs, const RunSample& sample)
{
  std::printf("    %-40s run %d/%d: %.3f s (cpu %.3f s, %.0f minor faults = %.0f MiB)\n",
    what.c_str(), run + 1, runs, sample.Times[4], sample.CpuSeconds, sample.MinorFaults,
    sample.MinorFaults * double(sysconf(_SC_PAGE_SIZE)) / 1048576.0);
  std::fflush(stdout);
}
/// A job's result before its runs: the threads it uses and the memory its process starts with.
JobResult StartJob(int threads)
{
  UseThreads(threads);
  JobResult result;
  result.Threads = vtkSMPTools::GetEstimatedNumberOfThreads();
  result.BaseMiB = ResidentMiB();
  return result;
}
} // namespace

//------------------------------------------------------------------------------------------------
// The jobs.
JobResult RunDIG(vtkPolyData* mesh, int resolution, const Grid& grid, int outputType, int threads,
  int runs, const Options& options, const std::string& label)
{
  JobResult result = StartJob(threads);
  for (int run = 0; run < runs; ++run)
  {
    ResetPeak();
    vtkNew<digtest::MessageCapture> messages;
    auto naive = vtkSmartPointer<vtkNaiveVoxelize>::New();
    naive->SetInputData(mesh);
    naive->SetResolution(resolution);
    naive->SetOutputType(outputType);
    if (options.MemoryLimit > 0)
    {
      naive->SetMemoryLimit(options.MemoryLimit);
    }
    auto repair = vtkSmartPointer<vtkGracefulRepair>::New();
    repair->SetInputConnection(naive->GetOutputPort());
    repair->SetSourceData(mesh);
    auto bfs = vtkSmartPointer<vtkGeodesicBFS>::New();
    bfs->SetInputConnection(repair->GetOutputPort());
    auto extract = vtkSmartPointer<vtkDIGExtract>::New();
    extract->SetInputConnection(bfs->GetOutputPort());
    extract->SetTau(5);
    for (vtkObject* o : { static_cast<vtkObject*>(naive), static_cast<vtkObject*>(repair),
           static_cast<vtkObject*>(bfs), static_cast<vtkObject*>(extract) })
    {
      messages->Watch(o);
    }

    RunSample sample;
    const ProcessUsage u0 = ProcessUsage::Now();
    const auto t0 = Clock::now();
    naive->Update();
    const auto t1 = Clock::now();
    vtkDataObject* naiveOutput = naive->GetOutputDataObject(0);
    if (HasError(messages) || FieldCount(naiveOutput, "NumberOfVoxels") < 0)
    {
      result.Error = "NaiveVoxelize refused: " + OneLine(messages);
      return result;
    }
    std::string why;
    if (auto* image = vtkImageData::SafeDownCast(naiveOutput))
    {
      if (!SameGrid(image, grid, why))
      {
        result.Error = why;
        return result;
      }
    }
    else if (std::fabs(FieldValue(naiveOutput, "ScaleFactor") * grid.Spacing[0] - 1.0) > 1e-12)
    {
      result.Error = "the voxel list's ScaleFactor is not the probed grid's";
      return result;
    }
    repair->Update();
    const auto t2 = Clock::now();
    sample.VoxelizeCpuSeconds = ProcessUsage::Now().Cpu - u0.Cpu;
    sample.VoxelizePeakMiB = PeakMiB();
    if (!options.Chain)
    {
      sample.Times = { { Seconds(t0, t1), Seconds(t1, t2), 0.0, 0.0, Seconds(t0, t2) } };
      sample.PeakMiB = sample.VoxelizePeakMiB;
    }
    else
    {
      bfs->Update();
      const auto t3 = Clock::now();
      extract->Update();
      const auto t4 = Clock::now();
      sample.PeakMiB = PeakMiB();
      sample.Times = { { Seconds(t0, t1), Seconds(t1, t2), Seconds(t2, t3), Seconds(t3, t4),
        Seconds(t0, t4) } };
    }
    const ProcessUsage u1 = ProcessUsage::Now();
    sample.CpuSeconds = u1.Cpu - u0.Cpu;
    sample.MinorFaults = u1.MinorFaults - u0.MinorFaults;
    if (std::isnan(sample.VoxelizeCpuSeconds)) // the alternatives: the whole run
    {
      sample.VoxelizeCpuSeconds = sample.CpuSeconds;
    }
    if (HasError(messages))
    {
      result.Error = OneLine(messages);
      return result;
    }
    if (run == 0)
    {
      result.Voxels = FieldCount(repair->GetOutputDataObject(0), "NumberOfVoxels");
      result.NaiveVoxels = FieldCount(naiveOutput, "NumberOfVoxels");
      if (options.Chain)
      {
        vtkTable* topology = extract->GetTopology();
        result.Note = "genus " + Cell(topology, "Genus") + " / voxel genus " +
          Cell(topology, "VoxelGenus") + ", " + Cell(topology, "NumberOfLevels") + " levels, " +
          Cell(topology, "NumberOfDIGs") + " DIGs";
      }
    }
    result.Runs.push_back(sample);
    Progress(label, run, runs, sample);
  }
  result.Ok = true;
  return result;
}

/// Occupied samples of a vtkVoxelModeller output (any scalar type).
long long CountOccupied(vtkImageData* image)
{
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars)
  {
    return -1;
  }
  const vtkIdType n = scalars->GetNumberOfTuples();
  long long count = 0;
  if (auto* bits = vtkBitArray::SafeDownCast(scalars))
  {
    const unsigned char* bytes = bits->GetPointer(0);
    const vtkIdType full = n / 8;
    for (vtkIdType i = 0; i < full; ++i)
    {
      count += __builtin_popcount(bytes[i]);
    }
    for (vtkIdType i = full * 8; i < n; ++i)
    {
      count += bits->GetValue(i) ? 1 : 0;
    }
    return count;
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    count += scalars->GetComponent(i, 0) != 0.0 ? 1 : 0;
  }
  return count;
}

/// One timed Update() of an alternative filter: its whole run is the voxelization.
RunSample TimeAlternative(vtkAlgorithm* alternative)
{
  RunSample sample;
  const ProcessUsage u0 = ProcessUsage::Now();
  const auto t0 = Clock::now();
  alternative->Update();
  const auto t1 = Clock::now();
  const ProcessUsage u1 = ProcessUsage::Now();
  sample.CpuSeconds = sample.VoxelizeCpuSeconds = u1.Cpu - u0.Cpu;
  sample.MinorFaults = u1.MinorFaults - u0.MinorFaults;
  sample.PeakMiB = sample.VoxelizePeakMiB = PeakMiB();
  sample.Times = { { Seconds(t0, t1), 0.0, 0.0, 0.0, Seconds(t0, t1) } };
  return sample;
}

JobResult RunVoxelModeller(vtkPolyData* mesh, int resolution, const Grid& grid, int runs,
  const Options& options, const std::string& label)
{
  JobResult result = StartJob(1); // vtkVoxelModeller does not use vtkSMPTools
  double bounds[6];
  double longest = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    bounds[2 * a] = grid.FirstCentre(a);
    bounds[2 * a + 1] = grid.LastCentre(a);
    longest = std::max(longest, bounds[2 * a + 1] - bounds[2 * a]);
  }
  vtkSmartPointer<vtkImageData> last;
  for (int run = 0; run < runs; ++run)
  {
    ResetPeak();
    vtkNew<digtest::MessageCapture> messages;
    auto modeller = vtkSmartPointer<vtkVoxelModeller>::New();
    messages->Watch(modeller);
    modeller->SetInputData(mesh);
    modeller->SetSampleDimensions(grid.Cells(0), grid.Cells(1), grid.Cells(2));
    modeller->SetModelBounds(bounds);
    // MaximumDistance is a fraction of the longest side of the model bounds: one voxel.
    modeller->SetMaximumDistance(grid.Spacing[0] / longest);
    modeller->SetScalarTypeToBit();
    RunSample sample = TimeAlternative(modeller);
    if (HasError(messages))
    {
      result.Error = OneLine(messages);
      return result;
    }
    if (run == 0)
    {
      vtkImageData* out = modeller->GetOutput();
      double spacing[3], origin[3];
      out->GetSpacing(spacing);
      out->GetOrigin(origin);
      for (int a = 0; a < 3; ++a)
      {
        if (std::fabs(spacing[a] - grid.Spacing[a]) > 1e-9 * grid.Spacing[a] ||
          std::fabs(origin[a] - grid.FirstCentre(a)) > 1e-6 * grid.Spacing[a])
        {
          result.Error = "vtkVoxelModeller's samples are not the DIG voxel centres";
          return result;
        }
      }
      result.Voxels = CountOccupied(out);
    }
    if (run + 1 == runs)
    {
      last = modeller->GetOutput();
    }
    result.Runs.push_back(sample);
    Progress(label, run, runs, sample);
  }
  // Untimed check that both sample the same grid: the share of DIG voxels (naive + Steiner)
  // that vtkVoxelModeller also marks. A half-voxel shift would drop it far below 1.
  // The DIG voxels come as a voxel list (any grid size); point (i, j, k) / xi is sample
  // (i - first cell, ...) of vtkVoxelModeller.
  if (last)
  {
    digtest::ChainSettings voxelList;
    voxelList.Last = digtest::ChainStage::GracefulRepair;
    voxelList.Resolution = resolution;
    voxelList.OutputType = vtkNaiveVoxelize::VOXEL_LIST;
    const digtest::ChainRun run = digtest::RunChain(mesh, voxelList);
    auto* list = vtkPolyData::SafeDownCast(run.Voxels);
    auto* bits = vtkBitArray::SafeDownCast(last->GetPointData()->GetScalars());
    if (list && bits && list->GetNumberOfPoints() > 0)
    {
      const double xi = 1.0 / grid.Spacing[0];
      const long long nx = grid.Cells(0), ny = grid.Cells(1), nz = grid.Cells(2);
      long long both = 0;
      for (vtkIdType p = 0; p < list->GetNumberOfPoints(); ++p)
      {
        double x[3];
        list->GetPoint(p, x);
        long long ijk[3];
        bool inside = true;
        for (int a = 0; a < 3; ++a)
        {
          ijk[a] = static_cast<long long>(std::floor(x[a] * xi + 0.5)) - grid.Extent[2 * a];
          inside = inside && ijk[a] >= 0 && ijk[a] < (a == 0 ? nx : a == 1 ? ny : nz);
        }
        if (inside && bits->GetValue(vtkIdType((ijk[2] * ny + ijk[1]) * nx + ijk[0])))
        {
          ++both;
        }
      }
      result.Agreement = double(both) / double(list->GetNumberOfPoints());
    }
  }
  result.Ok = true;
  return result;
}

#ifdef DIG_BENCHMARK_HAVE_STENCIL
JobResult RunStencil(
  vtkPolyData* mesh, const Grid& grid, int threads, int runs, const std::string& label)
{
  JobResult result = StartJob(threads);
  for (int run = 0; run < runs; ++run)
  {
    ResetPeak();
    vtkNew<digtest::MessageCapture> messages;
    auto stencil = vtkSmartPointer<vtkPolyDataToImageStencil>::New();
    messages->Watch(stencil);
    stencil->SetInputData(mesh);
    stencil->SetOutputOrigin(grid.FirstCentre(0), grid.FirstCentre(1), grid.FirstCentre(2));
    stencil->SetOutputSpacing(grid.Spacing);
    stencil->SetOutputWholeExtent(grid.Extent[0], grid.Extent[1] - 1, grid.Extent[2],
      grid.Extent[3] - 1, grid.Extent[4], grid.Extent[5] - 1);
    RunSample sample = TimeAlternative(stencil);
    if (HasError(messages))
    {
      result.Error = OneLine(messages);
      return result;
    }
    if (run == 0)
    {
      vtkImageStencilData* data = stencil->GetOutput();
      int extent[6];
      data->GetExtent(extent);
      long long count = 0;
      for (int z = extent[4]; z <= extent[5]; ++z)
      {
        for (int y = extent[2]; y <= extent[3]; ++y)
        {
          int iter = 0, r1 = 0, r2 = 0;
          while (data->GetNextExtent(r1, r2, extent[0], extent[1], y, z, iter))
          {
            count += r2 - r1 + 1;
          }
        }
      }
      result.Voxels = count;
    }
    result.Runs.push_back(sample);
    Progress(label, run, runs, sample);
  }
  result.Ok = true;
  return result;
}
#endif

} // namespace digbench::voxelize
