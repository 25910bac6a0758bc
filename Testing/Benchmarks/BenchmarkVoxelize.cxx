// SPDX-License-Identifier: BSD-3-Clause
// Benchmark (not a test): the DIG voxelization (NaiveVoxelize + GracefulRepair) and the whole
// chain (+ GeodesicBFS + DIGExtract, Tau 5) against VTK's nearest voxelizers, vtkVoxelModeller
// and vtkPolyDataToImageStencil, on the same closed meshes, the same bounds and the same grid.
//
//   BenchmarkVoxelize [--quick] [--resolutions 128,256,512,1024]
//                     [--meshes sphere-100k,sphere-1M,torus-100k,torus-1M] [--threads 1,2]
//                     [--outputs image,list] [--runs 5] [--big-runs 3] [--alt-runs N]
//                     [--timeout SECONDS] [--memory-limit MiB] [--no-alternatives] [--no-dig]
//                     [--no-chain] [--no-fork] [--markdown FILE] [--save RAW] [--load RAW1,...]
//
// Also: time per stage (NaiveVoxelize, GracefulRepair, GeodesicBFS, DIGExtract with Tau 5),
// CPU time, page faults, voxel counts and the genus read by DIGExtract (a sanity check).
//
// A long benchmark can be split into invocations of a few minutes each (--save RAW), and one
// Markdown report written from them (--load RAW1,RAW2,... --markdown FILE); Testing/Benchmarks/
// RESULTS.md shows how the published table was produced.
//
// What is measured, and how (the Markdown output repeats these notes under its tables):
// - DIG output types: vtkNaiveVoxelize OutputType IMAGE (dense vtkImageData, the default) and
//   VOXEL_LIST (sparse vtkPolyData, one point per voxel), each through the whole chain.
// - Same grid. For each mesh and Resolution the grid is the one vtkNaiveVoxelize reports
//   (RequestInformation: whole extent, origin, spacing; every DIG run checks its output against
//   it). DIG voxel (i, j, k) is a cell whose centre is the world point (i, j, k) / xi. The
//   alternatives sample exactly those centres: vtkVoxelModeller with SampleDimensions = cells per
//   axis and ModelBounds from the first to the last cell centre; vtkPolyDataToImageStencil with
//   OutputOrigin = first cell centre, OutputSpacing = 1 / xi and the same index extent.
// - vtkVoxelModeller is configured as a careful user would: MaximumDistance of one voxel (it is
//   a fraction of the longest side of the model bounds; the default 1.0 makes every triangle
//   scan the whole grid) and its default, compact VTK_BIT output. It marks a sample when the
//   closest point of a triangle lies in the sample's voxel: a surface shell, thicker than the
//   naive one. It is single-threaded.
// - vtkPolyDataToImageStencil gives the SOLID (inside of the closed surface), as run-length
//   extents, not a dense image; its time does not include a conversion to an image. It is used
//   where the VTK in use has the ImagingStencil module; ParaView 5.11's VTK does not, and the
//   stencil columns then say n/a.
// - Threads: vtkSMPTools::SetBackend("STDThread") and Initialize(1 or 2) in each measuring
//   process (VTK_SMP_BACKEND_IN_USE is overridden; ParaView's VTK defaults to Sequential).
// - Isolation and memory: each configuration (mesh, Resolution, method, thread count) runs in
//   its own forked child process that inherits the generated mesh (the parent runs Sequential,
//   so no thread pool exists at fork). Before every run the child resets its peak resident set
//   (writes 5 to /proc/self/clear_refs) and reads VmHWM from /proc/self/status after it, so a
//   peak is that of a process that holds the input mesh and runs this configuration only; the
//   resident memory the child starts with (libraries + mesh) is printed as "base".
// - Cold = the first run in that child (first use of the code paths, thread pool creation,
//   malloc arenas); warm = median of the remaining runs. Big arrays are returned to the system
//   between runs (glibc maps them), so warm runs still fault in fresh pages.
// - Times are wall clock (steady_clock) around Update(); filters are created anew for every
//   run. The DIG stage times come from one pipeline run: Update() on each stage in turn.
// - --no-fork runs everything in this process (for profilers); peaks are then process-wide.
#include "digBenchmarkSupport.h"
#include "digTestMeshes.h"
#include "vtkDIGExtract.h"
#include "vtkGeodesicBFS.h"
#include "vtkGracefulRepair.h"
#include "vtkNaiveVoxelize.h"

#include <vtkBitArray.h>
#include <vtkCallbackCommand.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkImageStencilData.h>
#include <vtkInformation.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkTable.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVariant.h>
#include <vtkVersion.h>
#include <vtkVoxelModeller.h>
#ifdef DIG_BENCHMARK_HAVE_STENCIL
#include <vtkPolyDataToImageStencil.h>
#endif

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{
using namespace digbench;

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
  int BigRuns = 3;           ///< runs for grids of more than BigCells cells
  int AlternativeRuns = -1;  ///< -1: as many as the DIG runs
  double BigCells = 1.0e8;
  double Timeout = 0.0;      ///< seconds per child process, 0 = none
  double MemoryLimit = 0.0;  ///< vtkNaiveVoxelize MemoryLimit (MiB), 0 = the filter's default
  bool Alternatives = true;
  bool DIG = true;
  bool Chain = true;
  bool Fork = true;
  bool MeshesGiven = false;
  std::string Markdown;
  std::string Save;               ///< write this invocation's raw results here
  std::vector<std::string> Load;  ///< raw results of earlier invocations to report with
};

void Usage()
{
  std::printf(
    "BenchmarkVoxelize [--quick] [--resolutions 128,256,512,1024]\n"
    "                  [--meshes sphere-100k,sphere-1M,torus-100k,torus-1M] [--threads 1,2]\n"
    "                  [--outputs image,list] [--runs 5] [--big-runs 3] [--alt-runs N] [--timeout SECONDS]\n"
    "                  [--memory-limit MiB] [--no-alternatives] [--no-dig] [--no-chain]\n"
    "                  [--no-fork]\n"
    "                  [--markdown FILE] [--save RAW] [--load RAW1,RAW2,...]\n"
    "  --quick        Resolutions 128 and 256 only, 3 runs.\n"
    "  --outputs      vtkNaiveVoxelize OutputType: image (dense, default) and/or list (sparse).\n"
    "  --big-runs     runs for grids of more than 1e8 cells (default 3).\n"
    "  --alt-runs     runs of vtkVoxelModeller / vtkPolyDataToImageStencil (default: as DIG).\n"
    "  --timeout      kill a configuration's child process after this many seconds.\n"
    "  --memory-limit vtkNaiveVoxelize MemoryLimit in MiB (default: the filter's, 4096).\n"
    "  --save         write the raw results of this invocation to RAW.\n"
    "  --load         report the raw results of earlier invocations (before this one's, if\n"
    "                 --meshes is also given; otherwise nothing new runs): split a long\n"
    "                 benchmark into invocations and write one Markdown table.\n");
}

Options ParseOptions(int argc, char* argv[])
{
  Options options;
  std::vector<std::string> meshes{ "sphere-100k", "sphere-1M", "torus-100k", "torus-1M" };
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc)
      {
        throw std::invalid_argument(arg + " needs a value");
      }
      return argv[++i];
    };
    if (arg == "--quick")
    {
      options.Resolutions = { 128, 256 };
      options.Runs = 3;
    }
    else if (arg == "--resolutions")
    {
      options.Resolutions.clear();
      for (const auto& r : Split(value()))
      {
        options.Resolutions.push_back(std::atoi(r.c_str()));
      }
    }
    else if (arg == "--meshes")
    {
      meshes = Split(value());
      options.MeshesGiven = true;
    }
    else if (arg == "--threads")
    {
      options.Threads.clear();
      for (const auto& t : Split(value()))
      {
        options.Threads.push_back(std::max(1, std::atoi(t.c_str())));
      }
    }
    else if (arg == "--outputs")
    {
      options.Outputs.clear();
      for (const auto& o : Split(value()))
      {
        if (o == "image")
        {
          options.Outputs.push_back(vtkNaiveVoxelize::IMAGE);
        }
        else if (o == "list")
        {
          options.Outputs.push_back(vtkNaiveVoxelize::VOXEL_LIST);
        }
        else
        {
          throw std::invalid_argument("--outputs takes image and/or list, not " + o);
        }
      }
    }
    else if (arg == "--runs")
    {
      options.Runs = std::max(1, std::atoi(value().c_str()));
    }
    else if (arg == "--big-runs")
    {
      options.BigRuns = std::max(1, std::atoi(value().c_str()));
    }
    else if (arg == "--alt-runs")
    {
      options.AlternativeRuns = std::max(1, std::atoi(value().c_str()));
    }
    else if (arg == "--timeout")
    {
      options.Timeout = std::atof(value().c_str());
    }
    else if (arg == "--memory-limit")
    {
      options.MemoryLimit = std::atof(value().c_str());
    }
    else if (arg == "--no-alternatives")
    {
      options.Alternatives = false;
    }
    else if (arg == "--no-dig")
    {
      options.DIG = false;
    }
    else if (arg == "--no-chain")
    {
      options.Chain = false;
    }
    else if (arg == "--no-fork")
    {
      options.Fork = false;
    }
    else if (arg == "--markdown")
    {
      options.Markdown = value();
    }
    else if (arg == "--save")
    {
      options.Save = value();
    }
    else if (arg == "--load")
    {
      options.Load = Split(value());
    }
    else if (arg == "--help" || arg == "-h")
    {
      Usage();
      std::exit(0);
    }
    else
    {
      throw std::invalid_argument("unknown option " + arg + " (--help lists them)");
    }
  }
  if (options.Load.empty() || options.MeshesGiven)
  {
    for (const auto& m : meshes)
    {
      options.Meshes.push_back(ParseMesh(m));
    }
  }
  for (int r : options.Resolutions)
  {
    if (r < 4)
    {
      throw std::invalid_argument("resolutions must be at least 4");
    }
  }
  return options;
}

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

//------------------------------------------------------------------------------------------------
// One configuration's measurements, passed from the child process as text.
struct RunSample
{
  std::array<double, 5> Times{ { 0, 0, 0, 0, 0 } }; ///< naive, repair, bfs, extract, total
  double VoxelizePeakMiB = std::nan("");           ///< after naive + repair (DIG) or the run
  double PeakMiB = std::nan("");                   ///< after the whole run
  double CpuSeconds = std::nan("");                ///< process CPU time of the run (all threads)
  double VoxelizeCpuSeconds = std::nan("");        ///< the same for naive + repair (DIG)
  double MinorFaults = std::nan("");               ///< page faults served without I/O in the run
};

struct JobResult
{
  bool Ok = false;
  std::string Error;
  std::vector<RunSample> Runs;
  long long Voxels = -1;        ///< DIG: naive + Steiner; VM: occupied; stencil: solid
  long long NaiveVoxels = -1;   ///< DIG only
  double BaseMiB = std::nan(""); ///< resident size of the child before its first run
  double Agreement = -1;        ///< VM: fraction of the DIG voxels VM also marks
  std::string Note;             ///< DIG: genus read by DIGExtract / of the voxels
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

std::string Serialize(const JobResult& r)
{
  std::ostringstream s;
  s.precision(17);
  s << "ok " << (r.Ok ? 1 : 0) << "\n";
  s << "voxels " << r.Voxels << "\n";
  s << "naive " << r.NaiveVoxels << "\n";
  s << "base " << r.BaseMiB << "\n";
  s << "agreement " << r.Agreement << "\n";
  s << "threads " << r.Threads << "\n";
  for (const auto& run : r.Runs)
  {
    s << "run";
    for (double t : run.Times)
    {
      s << " " << t;
    }
    s << " " << run.VoxelizePeakMiB << " " << run.PeakMiB << " " << run.CpuSeconds << " "
      << run.MinorFaults << " " << run.VoxelizeCpuSeconds << "\n";
  }
  std::string error = r.Error;
  std::replace(error.begin(), error.end(), '\n', ' ');
  std::string note = r.Note;
  std::replace(note.begin(), note.end(), '\n', ' ');
  s << "note " << note << "\n";
  s << "error " << error << "\n";
  return s.str();
}

double ParseDouble(const std::string& text)
{
  // istream >> double refuses "nan" with some libraries: use strtod.
  return std::strtod(text.c_str(), nullptr);
}

JobResult Deserialize(const std::string& text)
{
  JobResult r;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
  {
    const std::size_t space = line.find(' ');
    const std::string key = line.substr(0, space);
    const std::string rest = space == std::string::npos ? "" : line.substr(space + 1);
    if (key == "ok")
    {
      r.Ok = rest == "1";
    }
    else if (key == "voxels")
    {
      r.Voxels = std::atoll(rest.c_str());
    }
    else if (key == "naive")
    {
      r.NaiveVoxels = std::atoll(rest.c_str());
    }
    else if (key == "base")
    {
      r.BaseMiB = ParseDouble(rest);
    }
    else if (key == "agreement")
    {
      r.Agreement = ParseDouble(rest);
    }
    else if (key == "threads")
    {
      r.Threads = std::atoi(rest.c_str());
    }
    else if (key == "run")
    {
      std::istringstream fields(rest);
      std::vector<std::string> f;
      std::string word;
      while (fields >> word)
      {
        f.push_back(word);
      }
      RunSample run;
      for (std::size_t i = 0; i < 5 && i < f.size(); ++i)
      {
        run.Times[i] = ParseDouble(f[i]);
      }
      if (f.size() >= 7)
      {
        run.VoxelizePeakMiB = ParseDouble(f[5]);
        run.PeakMiB = ParseDouble(f[6]);
      }
      if (f.size() >= 9)
      {
        run.CpuSeconds = ParseDouble(f[7]);
        run.MinorFaults = ParseDouble(f[8]);
      }
      if (f.size() >= 10)
      {
        run.VoxelizeCpuSeconds = ParseDouble(f[9]);
      }
      r.Runs.push_back(run);
    }
    else if (key == "note")
    {
      r.Note = rest;
    }
    else if (key == "error")
    {
      r.Error = rest;
    }
  }
  return r;
}

/// Runs `job` in a forked child (or in this process with --no-fork) and returns its result.
JobResult RunIsolated(const Options& options, const std::function<JobResult()>& job)
{
  if (!options.Fork)
  {
    return job();
  }
  std::string failure;
  const std::string text = digbench::RunIsolated(options.Timeout,
    [&job]() {
      try
      {
        return Serialize(job());
      }
      catch (const std::exception& e)
      {
        JobResult r;
        r.Error = std::string("exception: ") + e.what();
        return Serialize(r);
      }
    },
    failure);
  if (!failure.empty())
  {
    JobResult r;
    r.Error = failure;
    return r;
  }
  return Deserialize(text);
}


/// Collects the error and warning messages of the filters it watches.
class MessageCatcher
{
public:
  MessageCatcher()
  {
    this->Callback->SetClientData(&this->Text);
    this->Callback->SetCallback(
      [](vtkObject*, unsigned long event, void* clientData, void* callData) {
        auto* text = static_cast<std::string*>(clientData);
        if (callData)
        {
          // "ERROR: In file, line N\nvtkClass (0x...): message": keep the message.
          std::string message = static_cast<const char*>(callData);
          const std::size_t at = message.find("): ");
          if (at != std::string::npos)
          {
            message = message.substr(at + 3);
          }
          *text += event == vtkCommand::ErrorEvent ? "ERROR: " : "warning: ";
          *text += message;
          *text += " ";
        }
      });
  }
  void Watch(vtkObject* object)
  {
    object->AddObserver(vtkCommand::ErrorEvent, this->Callback);
    object->AddObserver(vtkCommand::WarningEvent, this->Callback);
  }
  bool HasError() const { return this->Text.find("ERROR") != std::string::npos; }
  const std::string& Messages() const { return this->Text; }

private:
  std::string Text;
  vtkNew<vtkCallbackCommand> Callback;
};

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

//------------------------------------------------------------------------------------------------
// The jobs.
JobResult RunDIG(vtkPolyData* mesh, int resolution, const Grid& grid, int outputType, int threads,
  int runs, const Options& options, const std::string& label)
{
  UseThreads(threads);
  JobResult result;
  result.Threads = vtkSMPTools::GetEstimatedNumberOfThreads();
  result.BaseMiB = ResidentMiB();
  for (int run = 0; run < runs; ++run)
  {
    ResetPeak();
    MessageCatcher messages;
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
      messages.Watch(o);
    }

    RunSample sample;
    const ProcessUsage u0 = ProcessUsage::Now();
    const auto t0 = Clock::now();
    naive->Update();
    const auto t1 = Clock::now();
    vtkDataObject* naiveOutput = naive->GetOutputDataObject(0);
    if (messages.HasError() || FieldCount(naiveOutput, "NumberOfVoxels") < 0)
    {
      result.Error = "NaiveVoxelize refused: " + messages.Messages();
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
    if (messages.HasError())
    {
      result.Error = messages.Messages();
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
  UseThreads(1); // vtkVoxelModeller does not use vtkSMPTools
  JobResult result;
  result.Threads = 1;
  result.BaseMiB = ResidentMiB();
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
    MessageCatcher messages;
    auto modeller = vtkSmartPointer<vtkVoxelModeller>::New();
    messages.Watch(modeller);
    modeller->SetInputData(mesh);
    modeller->SetSampleDimensions(grid.Cells(0), grid.Cells(1), grid.Cells(2));
    modeller->SetModelBounds(bounds);
    // MaximumDistance is a fraction of the longest side of the model bounds: one voxel.
    modeller->SetMaximumDistance(grid.Spacing[0] / longest);
    modeller->SetScalarTypeToBit();
    RunSample sample = TimeAlternative(modeller);
    if (messages.HasError())
    {
      result.Error = messages.Messages();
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
    vtkNew<vtkNaiveVoxelize> naive;
    naive->SetInputData(mesh);
    naive->SetResolution(resolution);
    naive->SetOutputType(vtkNaiveVoxelize::VOXEL_LIST);
    vtkNew<vtkGracefulRepair> repair;
    repair->SetInputConnection(naive->GetOutputPort());
    repair->SetSourceData(mesh);
    repair->Update();
    auto* list = vtkPolyData::SafeDownCast(repair->GetOutputDataObject(0));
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
  UseThreads(threads);
  JobResult result;
  result.Threads = vtkSMPTools::GetEstimatedNumberOfThreads();
  result.BaseMiB = ResidentMiB();
  for (int run = 0; run < runs; ++run)
  {
    ResetPeak();
    MessageCatcher messages;
    auto stencil = vtkSmartPointer<vtkPolyDataToImageStencil>::New();
    messages.Watch(stencil);
    stencil->SetInputData(mesh);
    stencil->SetOutputOrigin(grid.FirstCentre(0), grid.FirstCentre(1), grid.FirstCentre(2));
    stencil->SetOutputSpacing(grid.Spacing);
    stencil->SetOutputWholeExtent(grid.Extent[0], grid.Extent[1] - 1, grid.Extent[2],
      grid.Extent[3] - 1, grid.Extent[4], grid.Extent[5] - 1);
    RunSample sample = TimeAlternative(stencil);
    if (messages.HasError())
    {
      result.Error = messages.Messages();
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

//------------------------------------------------------------------------------------------------
// Reporting.
struct CaseResult
{
  std::string Mesh;
  long long Triangles = 0;
  int Resolution = 0;
  Grid Cells;
  std::map<std::pair<int, int>, JobResult> DIG; ///< by (OutputType, threads)
  JobResult VoxelModeller;
  std::map<int, JobResult> Stencil; ///< by threads
  double Load = std::nan("");         ///< 1-minute load average when the case started
};

/// Raw results: one block per case, each job as Serialize() writes it.
void SaveCases(const std::vector<CaseResult>& cases, const std::string& path)
{
  std::ofstream out(path);
  out.precision(17);
  for (const auto& c : cases)
  {
    out << "case " << c.Mesh << " " << c.Triangles << " " << c.Resolution << " " << c.Load;
    for (int a = 0; a < 6; ++a)
    {
      out << " " << c.Cells.Extent[a];
    }
    for (int a = 0; a < 3; ++a)
    {
      out << " " << c.Cells.Origin[a] << " " << c.Cells.Spacing[a];
    }
    out << "\n";
    auto job = [&out](const std::string& kind, const JobResult& r) {
      out << "job " << kind << "\n" << Serialize(r) << "endjob\n";
    };
    for (const auto& entry : c.DIG)
    {
      job("dig " + std::to_string(entry.first.first) + " " + std::to_string(entry.first.second),
        entry.second);
    }
    if (!c.VoxelModeller.Runs.empty() || !c.VoxelModeller.Error.empty())
    {
      job("vm", c.VoxelModeller);
    }
    for (const auto& entry : c.Stencil)
    {
      job("stencil " + std::to_string(entry.first), entry.second);
    }
  }
}

std::vector<CaseResult> LoadCases(const std::string& path)
{
  std::vector<CaseResult> cases;
  std::ifstream in(path);
  if (!in)
  {
    throw std::runtime_error("cannot read " + path);
  }
  std::string line;
  while (std::getline(in, line))
  {
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "case")
    {
      CaseResult c;
      std::string load;
      words >> c.Mesh >> c.Triangles >> c.Resolution >> load;
      c.Load = std::strtod(load.c_str(), nullptr);
      for (int a = 0; a < 6; ++a)
      {
        words >> c.Cells.Extent[a];
      }
      for (int a = 0; a < 3; ++a)
      {
        std::string o, sp;
        words >> o >> sp;
        c.Cells.Origin[a] = std::strtod(o.c_str(), nullptr);
        c.Cells.Spacing[a] = std::strtod(sp.c_str(), nullptr);
      }
      cases.push_back(c);
    }
    else if (key == "job" && !cases.empty())
    {
      std::string kind;
      words >> kind;
      std::string text, body;
      while (std::getline(in, body) && body != "endjob")
      {
        text += body + "\n";
      }
      const JobResult r = Deserialize(text);
      CaseResult& c = cases.back();
      if (kind == "dig")
      {
        int o = 0, t = 0;
        words >> o >> t;
        c.DIG[{ o, t }] = r;
      }
      else if (kind == "vm")
      {
        c.VoxelModeller = r;
      }
      else if (kind == "stencil")
      {
        int t = 0;
        words >> t;
        c.Stencil[t] = r;
      }
    }
  }
  return cases;
}

const char* OutputName(int outputType)
{
  return outputType == vtkNaiveVoxelize::VOXEL_LIST ? "list" : "image";
}

std::string Time(double t)
{
  if (std::isnan(t))
  {
    return "n/a";
  }
  char b[32];
  if (t < 0.1)
  {
    std::snprintf(b, sizeof(b), "%.4f", t);
  }
  else if (t < 10)
  {
    std::snprintf(b, sizeof(b), "%.3f", t);
  }
  else
  {
    std::snprintf(b, sizeof(b), "%.1f", t);
  }
  return b;
}

std::string Ratio(double other, double dig)
{
  if (std::isnan(other) || std::isnan(dig) || dig <= 0)
  {
    return "n/a";
  }
  char b[32];
  std::snprintf(b, sizeof(b), other / dig < 10 ? "%.2fx" : "%.1fx", other / dig);
  return b;
}

std::string MiB(double m)
{
  if (std::isnan(m))
  {
    return "n/a";
  }
  char b[32];
  std::snprintf(b, sizeof(b), "%.0f", m);
  return b;
}

std::string Count(long long n)
{
  if (n < 0)
  {
    return "n/a";
  }
  std::string digits = std::to_string(n);
  std::string out;
  for (std::size_t i = 0; i < digits.size(); ++i)
  {
    if (i > 0 && (digits.size() - i) % 3 == 0)
    {
      out += ',';
    }
    out += digits[i];
  }
  return out;
}

std::string Cells(double n)
{
  char b[32];
  std::snprintf(b, sizeof(b), n < 1e9 ? "%.3g M" : "%.0f M", n / 1e6);
  return b;
}

std::string Failure(const JobResult& r)
{
  std::string e = r.Error;
  // Results saved before the message catcher kept only the message: drop VTK's prefix.
  const std::size_t prefix = e.find("ERROR: In ");
  const std::size_t colon = prefix == std::string::npos ? prefix : e.find("): ", prefix);
  if (colon != std::string::npos)
  {
    e = e.substr(0, prefix) + e.substr(colon + 3);
  }
  if (e.size() > 200)
  {
    e = e.substr(0, 197) + "...";
  }
  std::replace(e.begin(), e.end(), '|', '/');
  return "failed: " + e;
}

/// Failure() in a few words: the MemoryLimit refusal gets its size only.
std::string ShortFailure(const JobResult& r)
{
  const std::size_t need = r.Error.find("would need ");
  const std::size_t of = need == std::string::npos ? need : r.Error.find(" of cell arrays", need);
  if (of != std::string::npos)
  {
    return "refused by MemoryLimit (needs " + r.Error.substr(need + 11, of - need - 11) + ")";
  }
  std::string e = Failure(r);
  return e.size() > 80 ? e.substr(0, 77) + "..." : e;
}

const JobResult* Find(const std::map<int, JobResult>& jobs, int threads)
{
  const auto it = jobs.find(threads);
  return it != jobs.end() && it->second.Ok ? &it->second : nullptr;
}

const JobResult* Find(const std::map<std::pair<int, int>, JobResult>& jobs, int output, int threads)
{
  const auto it = jobs.find({ output, threads });
  return it != jobs.end() && it->second.Ok ? &it->second : nullptr;
}

double Warm(const JobResult* r)
{
  return r ? r->Warm(4) : std::nan("");
}
double WarmVoxelize(const JobResult* r)
{
  return r ? r->WarmVoxelize() : std::nan("");
}
double Peak(const JobResult* r, bool voxelize)
{
  return r ? r->MaxPeak(voxelize) : std::nan("");
}



/// "warm (cold)" of the DIG voxelization (naive + repair).
std::string DigCell(const JobResult* d)
{
  return d ? Time(d->WarmVoxelize()) + " (" + Time(d->ColdVoxelize()) + ")" : std::string("n/a");
}

std::string VoxelizationTable(const std::vector<CaseResult>& cases, const Options& options)
{
  const int t1 = options.Threads.front();
  const int t2 = options.Threads.back();
  const auto& outputs = options.Outputs;
  std::ostringstream s;
  std::ostringstream align;
  s << "| Mesh | Triangles | Res | Grid (cells) | DIG voxels (naive + Steiner) |";
  align << "|---|---:|---:|---|---:|";
  for (int o : outputs)
  {
    for (int t : options.Threads)
    {
      s << " DIG " << OutputName(o) << " " << t << "T s |";
      align << "---:|";
    }
  }
  std::string outs;
  for (int o : outputs)
  {
    outs += (outs.empty() ? "" : " / ") + std::string(OutputName(o));
  }
  s << " VoxelModeller s | VM voxels | VM / DIG " << t1 << "T (" << outs << ") |";
  align << "---:|---:|---:|";
  for (int t : options.Threads)
  {
    s << " Stencil " << t << "T s |";
    align << "---:|";
  }
  s << " Stencil solid voxels |";
  align << "---:|";
  for (int t : options.Threads)
  {
    s << " Stencil / DIG " << t << "T (" << outs << ") |";
    align << "---:|";
  }
  s << " Peak MiB: DIG " << t2 << "T (" << outs << ") / VM / Stencil " << t2 << "T |\n";
  align << "---:|\n";
  s << align.str();
  for (const auto& c : cases)
  {
    s << "| " << c.Mesh << " | " << Count(c.Triangles) << " | " << c.Resolution << " | "
      << c.Cells.Text() << " (" << Cells(c.Cells.NumberOfCells()) << ") | ";
    const JobResult* any = nullptr;
    std::string firstFailure;
    for (const auto& entry : c.DIG)
    {
      if (entry.second.Ok && !any)
      {
        any = &entry.second;
      }
      if (!entry.second.Ok && firstFailure.empty())
      {
        firstFailure = std::string(OutputName(entry.first.first)) + ": " + ShortFailure(entry.second);
      }
    }
    if (any)
    {
      s << Count(any->Voxels) << " (" << Count(any->NaiveVoxels) << " + "
        << Count(any->Voxels - any->NaiveVoxels) << ")";
      if (!firstFailure.empty())
      {
        s << "; " << firstFailure;
      }
      s << " | ";
    }
    else
    {
      s << (firstFailure.empty() ? std::string("not run") : firstFailure) << " | ";
    }
    for (int o : outputs)
    {
      for (int t : options.Threads)
      {
        s << DigCell(Find(c.DIG, o, t)) << " | ";
      }
    }
    const JobResult* vm = c.VoxelModeller.Ok ? &c.VoxelModeller : nullptr;
    if (vm)
    {
      s << Time(vm->Warm(4)) << " (" << Time(vm->Cold(4)) << ") | " << Count(vm->Voxels);
      if (vm->Agreement >= 0)
      {
        char b[48];
        std::snprintf(b, sizeof(b), " (has %.1f%% of DIG's)", 100.0 * vm->Agreement);
        s << b;
      }
      s << " | ";
      std::string ratios, cpu;
      for (int o : outputs)
      {
        const JobResult* d = Find(c.DIG, o, t1);
        ratios += (ratios.empty() ? "" : " / ") + Ratio(vm->Warm(4), WarmVoxelize(d));
        cpu += (cpu.empty() ? "" : " / ") +
          Ratio(vm->WarmVoxelizeCpu(), d ? d->WarmVoxelizeCpu() : std::nan(""));
      }
      s << ratios << " (CPU " << cpu << ") | ";
    }
    else
    {
      s << (c.VoxelModeller.Error.empty() ? std::string("not run") : Failure(c.VoxelModeller))
        << " | n/a | n/a | ";
    }
    for (int t : options.Threads)
    {
      const JobResult* st = Find(c.Stencil, t);
      s << (st ? Time(st->Warm(4)) + " (" + Time(st->Cold(4)) + ")" : std::string("n/a")) << " | ";
    }
    const JobResult* st1 = Find(c.Stencil, t1);
    const JobResult* st2 = Find(c.Stencil, t2);
    s << (st1 ? Count(st1->Voxels) : st2 ? Count(st2->Voxels) : std::string("n/a")) << " | ";
    for (int t : options.Threads)
    {
      std::string ratios, cpu;
      const JobResult* st = Find(c.Stencil, t);
      for (int o : outputs)
      {
        const JobResult* d = Find(c.DIG, o, t);
        ratios += (ratios.empty() ? "" : " / ") + Ratio(Warm(st), WarmVoxelize(d));
        cpu += (cpu.empty() ? "" : " / ") +
          Ratio(st ? st->WarmVoxelizeCpu() : std::nan(""), d ? d->WarmVoxelizeCpu() : std::nan(""));
      }
      s << ratios << " (CPU " << cpu << ") | ";
    }
    std::string peaks;
    for (int o : outputs)
    {
      peaks += (peaks.empty() ? "" : " / ") + MiB(Peak(Find(c.DIG, o, t2), true));
    }
    s << "(" << peaks << ") / " << MiB(Peak(vm, false)) << " / " << MiB(Peak(st2, false))
      << " |\n";
  }
  return s.str();
}

std::string ChainTable(const std::vector<CaseResult>& cases, const Options& options)
{
  std::ostringstream s;
  s << "| Mesh | Res | Output | Threads | NaiveVoxelize s | GracefulRepair s | GeodesicBFS s | "
       "DIGExtract (Tau 5) s | Chain warm s | Chain cold s | Chain CPU s | Page faults (MiB) | "
       "Peak MiB (base) | Result |\n";
  s << "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
  for (const auto& c : cases)
  {
    for (int o : options.Outputs)
    {
      for (int t : options.Threads)
      {
        const auto it = c.DIG.find({ o, t });
        if (it == c.DIG.end())
        {
          continue;
        }
        const JobResult& d = it->second;
        s << "| " << c.Mesh << " | " << c.Resolution << " | " << OutputName(o) << " | " << t
          << " | ";
        if (!d.Ok)
        {
          s << "n/a | n/a | n/a | n/a | n/a | n/a | n/a | n/a | n/a | " << ShortFailure(d) << " |\n";
          continue;
        }
        s << Time(d.Warm(0)) << " | " << Time(d.Warm(1)) << " | " << Time(d.Warm(2)) << " | "
          << Time(d.Warm(3)) << " | **" << Time(d.Warm(4)) << "** | " << Time(d.Cold(4))
          << " | " << Time(d.WarmUsage(true)) << " | "
          << MiB(d.WarmUsage(false) * double(sysconf(_SC_PAGE_SIZE)) / 1048576.0) << " | "
          << MiB(d.MaxPeak(false)) << " (" << MiB(d.BaseMiB) << ") | " << d.Note << " |\n";
      }
    }
  }
  return s.str();
}

std::string TargetsText(const std::vector<CaseResult>& cases, const Options& options)
{
  std::ostringstream s;
  const int t1 = options.Threads.front();
  const int t2 = options.Threads.back();
  for (int o : options.Outputs)
  {
    int vmChecked = 0, vmPassed = 0, stChecked = 0, stPassed = 0;
    std::ostringstream vmFails, stFails, vmMissing;
    for (const auto& c : cases)
    {
      const JobResult* d1 = Find(c.DIG, o, t1);
      if (c.VoxelModeller.Ok && d1)
      {
        ++vmChecked;
        const double r = c.VoxelModeller.Warm(4) / d1->WarmVoxelize();
        if (r >= 10.0)
        {
          ++vmPassed;
        }
        else
        {
          vmFails << " " << c.Mesh << "@" << c.Resolution << " (" << Ratio(r, 1.0) << ")";
        }
      }
      else
      {
        vmMissing << " " << c.Mesh << "@" << c.Resolution;
      }
      for (int t : options.Threads)
      {
        const JobResult* st = Find(c.Stencil, t);
        const JobResult* d = Find(c.DIG, o, t);
        if (st && d)
        {
          ++stChecked;
          const double r = st->Warm(4) / d->WarmVoxelize();
          if (r > 1.0)
          {
            ++stPassed;
          }
          else
          {
            stFails << " " << c.Mesh << "@" << c.Resolution << "/" << t << "T (" << Ratio(r, 1.0)
                    << ")";
          }
        }
      }
    }
    s << "- " << OutputName(o) << " output: NaiveVoxelize + GracefulRepair at least 10x faster "
      << "than vtkVoxelModeller (" << t1 << " thread, warm medians): " << vmPassed << " of "
      << vmChecked << " cases"
      << (vmPassed == vmChecked ? " - met" : " - NOT met:" + vmFails.str())
      << (vmMissing.str().empty() ? "" : "; not measured (a method failed or did not run):" +
            vmMissing.str())
      << "\n";
    s << "- " << OutputName(o) << " output: faster than vtkPolyDataToImageStencil (same thread "
      << "count, warm medians): ";
    if (stChecked == 0)
    {
      s << "not measured\n";
    }
    else
    {
      s << stPassed << " of " << stChecked << " comparisons"
        << (stPassed == stChecked ? " - met" : " - NOT met:" + stFails.str()) << "\n";
    }
  }
  const CaseResult* big = nullptr;
  for (const auto& c : cases)
  {
    if (c.Mesh == "torus-1M" && c.Resolution == 1024)
    {
      big = &c;
    }
  }
  for (int o : options.Outputs)
  {
    s << "- " << OutputName(o) << " output: whole chain, torus-1M at Resolution 1024, " << t2
      << " threads: ";
    const JobResult* d = big ? Find(big->DIG, o, t2) : nullptr;
    if (!d)
    {
      s << (big ? "failed" : "not in this run") << "\n";
      continue;
    }
    const double warm = d->Warm(4), cold = d->Cold(4), peak = d->MaxPeak(false);
    s << "warm " << Time(warm) << " s, cold " << Time(cold) << " s, CPU " << Time(d->WarmUsage(true))
      << " s (target < 10 s: "
      << (std::max(warm, cold) < 10.0 ? "met" : warm < 10.0 ? "met warm, not cold" : "NOT met")
      << "); peak " << MiB(peak) << " MiB (target < 8 GiB = 8192 MiB: "
      << (peak < 8192.0 ? "met" : "NOT met") << ")\n";
  }
  return s.str();
}

std::string RunRange(const std::vector<CaseResult>& cases, int kind)
{
  std::size_t lo = 0, hi = 0;
  auto add = [&](const JobResult& r) {
    if (r.Runs.empty())
    {
      return;
    }
    lo = lo == 0 ? r.Runs.size() : std::min(lo, r.Runs.size());
    hi = std::max(hi, r.Runs.size());
  };
  for (const auto& c : cases)
  {
    if (kind == 0)
    {
      for (const auto& e : c.DIG)
      {
        add(e.second);
      }
    }
    else if (kind == 1)
    {
      add(c.VoxelModeller);
    }
    else
    {
      for (const auto& e : c.Stencil)
      {
        add(e.second);
      }
    }
  }
  if (hi == 0)
  {
    return "none";
  }
  return lo == hi ? std::to_string(lo) : std::to_string(lo) + "-" + std::to_string(hi);
}

std::string NotesText(const std::vector<CaseResult>& cases)
{
  double loadLo = std::nan(""), loadHi = std::nan("");
  for (const auto& c : cases)
  {
    if (!std::isnan(c.Load))
    {
      loadLo = std::isnan(loadLo) ? c.Load : std::min(loadLo, c.Load);
      loadHi = std::isnan(loadHi) ? c.Load : std::max(loadHi, c.Load);
    }
  }
  char load[96];
  std::snprintf(load, sizeof(load), "%.1f to %.1f", loadLo, loadHi);
  std::ostringstream s;
  s << "Notes:\n"
    << "- Times in seconds: warm = median of the runs after the first in one process, cold (in "
       "parentheses) = the first run in a fresh process. DIG voxelization = NaiveVoxelize + "
       "GracefulRepair of the same pipeline run. Ratios are of warm wall times, with the ratio "
       "of warm CPU times (all threads of the process, so the work done; less sensitive to the "
       "load of a shared machine) in parentheses. Runs per configuration: DIG "
    << RunRange(cases, 0) << ", vtkVoxelModeller " << RunRange(cases, 1)
    << ", vtkPolyDataToImageStencil " << RunRange(cases, 2)
    << " (fewer for the big grids). The machine is shared: the 1-minute load average when a "
       "case started ranged from "
    << load << " on its 2 cores.\n"
    << "- DIG image / list: vtkNaiveVoxelize OutputType IMAGE (dense vtkImageData, the default) "
       "or VOXEL_LIST (sparse vtkPolyData, one point per voxel); the downstream filters keep it.\n"
    << "- Same grid: the alternatives sample the centres of the NaiveVoxelize image's cells "
       "(its extent, origin and spacing). \"has x% of DIG's\": share of the DIG voxels that "
       "vtkVoxelModeller also marks (an untimed check that the grids coincide).\n"
    << "- vtkVoxelModeller: MaximumDistance = one voxel, VTK_BIT output, single-threaded: one "
       "job serves both thread counts. It marks the voxels whose centre's closest surface point "
       "lies in the voxel: a shell thicker than the naive one.\n"
    << "- vtkPolyDataToImageStencil gives the SOLID inside the closed surface, as run-length "
       "extents (no dense image, none built); only where the VTK in use has the ImagingStencil "
       "module (ParaView 5.11's has not: n/a).\n"
    << "- Peak MiB: VmHWM of a forked child that holds the input mesh and runs only that "
       "configuration, reset before each run (max over runs); base = the child's resident size "
       "before its first run (libraries + mesh). DIG's voxelization peak is read after "
       "GracefulRepair, the chain's after DIGExtract (all four outputs alive, as in a pipeline).\n"
    << "- Chain CPU s: process CPU time (all threads) of a warm run; wall time well above it "
       "means waiting (the machine is shared). Page faults: minor faults of a warm run, in MiB "
       "of 4 KiB pages, i.e. memory touched for the first time (slow on these machines: "
       "DESIGN.md section 7).\n"
    << "- Result: genus read by DIGExtract from the level graph / genus of the voxel set "
       "(VoxelTopology), and the number of levels and DIGs.\n";
  return s.str();
}

} // namespace

int main(int argc, char* argv[])
{
  Options options;
  try
  {
    options = ParseOptions(argc, argv);
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "BenchmarkVoxelize: %s\n", e.what());
    Usage();
    return 2;
  }
  const std::string loadAtStart = LoadAverage();
  if (options.Fork)
  {
    // No thread pool may exist when the children are forked: the parent stays sequential.
    vtkSMPTools::SetBackend("Sequential");
  }
#ifndef DIG_BENCHMARK_HAVE_STENCIL
  std::printf("vtkPolyDataToImageStencil: this VTK has no ImagingStencil module; "
              "its columns say n/a.\n");
#endif
  if (!ResetPeak())
  {
    std::printf("warning: /proc/self/clear_refs is not writable: peaks are process-wide.\n");
  }
  std::printf("%s Load average %s.\n", MachineText().c_str(), loadAtStart.c_str());
  const char* env = std::getenv("VTK_SMP_BACKEND_IN_USE");
  std::printf("VTK_SMP_BACKEND_IN_USE=%s (overridden: each measuring process sets STDThread)\n\n",
    env ? env : "(unset)");

  std::vector<CaseResult> cases;
  for (const std::string& path : options.Load)
  {
    try
    {
      for (const CaseResult& c : LoadCases(path))
      {
        // The same case from several invocations (say, DIG and alternatives apart): merge.
        auto same = std::find_if(cases.begin(), cases.end(), [&](const CaseResult& k) {
          return k.Mesh == c.Mesh && k.Resolution == c.Resolution;
        });
        if (same == cases.end())
        {
          cases.push_back(c);
          continue;
        }
        for (const auto& e : c.DIG)
        {
          same->DIG[e.first] = e.second;
        }
        for (const auto& e : c.Stencil)
        {
          same->Stencil[e.first] = e.second;
        }
        if (!c.VoxelModeller.Runs.empty() || !c.VoxelModeller.Error.empty())
        {
          same->VoxelModeller = c.VoxelModeller;
        }
        same->Load = std::max(same->Load, c.Load);
      }
    }
    catch (const std::exception& e)
    {
      std::fprintf(stderr, "BenchmarkVoxelize: %s\n", e.what());
      return 1;
    }
  }
  const std::size_t firstNew = cases.size();
  for (const MeshSpec& spec : options.Meshes)
  {
    const auto g0 = Clock::now();
    vtkSmartPointer<vtkPolyData> mesh = MakeMesh(spec);
    if (mesh->NeedToBuildCells())
    {
      mesh->BuildCells(); // outside the timings (vtkVoxelModeller's GetCell needs them)
    }
    double bounds[6];
    mesh->GetBounds(bounds); // computed once, outside the timings
    std::printf("== %s: %lld triangles, %lld points (generated in %.2f s), parent RSS %.0f MiB\n",
      spec.Name.c_str(), static_cast<long long>(mesh->GetNumberOfPolys()),
      static_cast<long long>(mesh->GetNumberOfPoints()), Seconds(g0, Clock::now()), ResidentMiB());
    for (int resolution : options.Resolutions)
    {
      CaseResult c;
      c.Mesh = spec.Name;
      c.Triangles = mesh->GetNumberOfPolys();
      c.Resolution = resolution;
      c.Cells = ProbeGrid(mesh, resolution);
      c.Load = std::strtod(LoadAverage().c_str(), nullptr);
      const bool isBig = c.Cells.NumberOfCells() > options.BigCells;
      const int runs = isBig ? options.BigRuns : options.Runs;
      const int altRuns = options.AlternativeRuns > 0 ? options.AlternativeRuns : runs;
      std::printf("-- %s Resolution %d: grid %s = %s cells, %d runs (load %s)\n", spec.Name.c_str(),
        resolution, c.Cells.Text().c_str(), Cells(c.Cells.NumberOfCells()).c_str(), runs,
        LoadAverage().c_str());
      for (int o : options.DIG ? options.Outputs : std::vector<int>())
      {
        for (int t : options.Threads)
        {
          const std::string label = spec.Name + " " + std::to_string(resolution) + " DIG " +
            OutputName(o) + " " + std::to_string(t) + "T";
          c.DIG[{ o, t }] = RunIsolated(options, [&]() {
            return RunDIG(mesh, resolution, c.Cells, o, t, runs, options, label);
          });
          const JobResult& d = c.DIG[{ o, t }];
          if (d.Ok)
          {
            std::printf("   DIG %s %dT (%d threads seen): voxels %s (naive %s); warm naive %s "
                        "repair %s bfs %s extract %s chain %s s, cold chain %s s; peak %s MiB "
                        "(voxelize %s, base %s); %s\n",
              OutputName(o), t, d.Threads, Count(d.Voxels).c_str(), Count(d.NaiveVoxels).c_str(),
              Time(d.Warm(0)).c_str(), Time(d.Warm(1)).c_str(), Time(d.Warm(2)).c_str(),
              Time(d.Warm(3)).c_str(), Time(d.Warm(4)).c_str(), Time(d.Cold(4)).c_str(),
              MiB(d.MaxPeak(false)).c_str(), MiB(d.MaxPeak(true)).c_str(), MiB(d.BaseMiB).c_str(),
              d.Note.c_str());
          }
          else
          {
            std::printf("   DIG %s %dT: %s\n", OutputName(o), t, d.Error.c_str());
          }
        }
      }
      if (options.Alternatives)
      {
        const std::string label = spec.Name + " " + std::to_string(resolution) + " VoxelModeller";
        c.VoxelModeller = RunIsolated(options, [&]() {
          return RunVoxelModeller(mesh, resolution, c.Cells, altRuns, options, label);
        });
        const JobResult& vm = c.VoxelModeller;
        if (vm.Ok)
        {
          std::printf("   vtkVoxelModeller: %s voxels (%.1f%% of DIG's among them, negative: not "
                      "checked); warm %s s, cold %s s; peak %s MiB (base %s)\n",
            Count(vm.Voxels).c_str(), 100.0 * vm.Agreement, Time(vm.Warm(4)).c_str(),
            Time(vm.Cold(4)).c_str(), MiB(vm.MaxPeak(false)).c_str(), MiB(vm.BaseMiB).c_str());
        }
        else
        {
          std::printf("   vtkVoxelModeller: %s\n", vm.Error.c_str());
        }
#ifdef DIG_BENCHMARK_HAVE_STENCIL
        for (int t : options.Threads)
        {
          const std::string slabel = spec.Name + " " + std::to_string(resolution) + " Stencil " +
            std::to_string(t) + "T";
          c.Stencil[t] = RunIsolated(
            options, [&]() { return RunStencil(mesh, c.Cells, t, altRuns, slabel); });
          const JobResult& st = c.Stencil[t];
          if (st.Ok)
          {
            std::printf("   vtkPolyDataToImageStencil %dT: %s solid voxels; warm %s s, cold %s s; "
                        "peak %s MiB (base %s)\n",
              t, Count(st.Voxels).c_str(), Time(st.Warm(4)).c_str(), Time(st.Cold(4)).c_str(),
              MiB(st.MaxPeak(false)).c_str(), MiB(st.BaseMiB).c_str());
          }
          else
          {
            std::printf("   vtkPolyDataToImageStencil %dT: %s\n", t, st.Error.c_str());
          }
        }
#endif
      }
      cases.push_back(c);
      if (!options.Save.empty())
      {
        // After every case, so that a killed invocation keeps what it measured.
        SaveCases(std::vector<CaseResult>(cases.begin() + std::ptrdiff_t(firstNew), cases.end()),
          options.Save);
      }
    }
  }

  // Report order: spheres before tori, then triangles, then Resolution.
  std::stable_sort(cases.begin(), cases.end(), [](const CaseResult& a, const CaseResult& b) {
    const std::string ka = a.Mesh.substr(0, a.Mesh.find('-'));
    const std::string kb = b.Mesh.substr(0, b.Mesh.find('-'));
    if (ka != kb)
    {
      return ka < kb;
    }
    if (a.Triangles != b.Triangles)
    {
      return a.Triangles < b.Triangles;
    }
    return a.Resolution < b.Resolution;
  });
  std::ostringstream md;
  md << "### Voxelization: DIG (NaiveVoxelize + GracefulRepair) against VTK, same grid\n\n"
     << VoxelizationTable(cases, options) << "\n";
  if (options.Chain)
  {
    md << "### Whole chain (NaiveVoxelize -> GracefulRepair -> GeodesicBFS -> DIGExtract), warm "
          "medians per stage\n\n"
       << ChainTable(cases, options) << "\n";
  }
  md << "### Targets\n\n" << TargetsText(cases, options) << "\n" << NotesText(cases) << "\n"
     << MachineText() << "\n";
  std::printf("\n%s", md.str().c_str());
  if (!options.Markdown.empty())
  {
    std::ofstream out(options.Markdown);
    out << "## BenchmarkVoxelize results\n\n" << md.str();
    if (!out)
    {
      std::fprintf(stderr, "BenchmarkVoxelize: cannot write %s\n", options.Markdown.c_str());
      return 1;
    }
    std::printf("\nMarkdown written to %s\n", options.Markdown.c_str());
  }
  return 0;
}
