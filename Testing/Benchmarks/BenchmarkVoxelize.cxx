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
#include "digBenchmarkSupport.h"
#include "digVoxelizeIsolation.h"
#include "digVoxelizeReport.h"
#include "digVoxelizeRuns.h"

#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{
using namespace digbench;
using namespace digbench::voxelize;

void Usage()
{
  std::printf(
    "BenchmarkVoxelize [--quick] [--resolutions 128,256,512,1024]\n"
    "                  [--meshes sphere-100k,sphere-1M,torus-100k,torus-1M] [--threads 1,2]\n"
    "                  [--outputs image,list] [--runs 5] [--big-runs 3] [--alt-runs N] [--timeout "
    "SECONDS]\n"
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
        auto same = std::find_if(cases.begin(), cases.end(),
          [&](const CaseResult& k) { return k.Mesh == c.Mesh && k.Resolution == c.Resolution; });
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
          c.DIG[{ o, t }] = RunIsolated(options,
            [&]() { return RunDIG(mesh, resolution, c.Cells, o, t, runs, options, label); });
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
        c.VoxelModeller = RunIsolated(options,
          [&]() { return RunVoxelModeller(mesh, resolution, c.Cells, altRuns, options, label); });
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
          const std::string slabel =
            spec.Name + " " + std::to_string(resolution) + " Stencil " + std::to_string(t) + "T";
          c.Stencil[t] =
            RunIsolated(options, [&]() { return RunStencil(mesh, c.Cells, t, altRuns, slabel); });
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

  const std::string md = Markdown(cases, options);
  std::printf("\n%s", md.c_str());
  if (!options.Markdown.empty())
  {
    std::ofstream out(options.Markdown);
    out << "## BenchmarkVoxelize results\n\n" << md;
    if (!out)
    {
      std::fprintf(stderr, "BenchmarkVoxelize: cannot write %s\n", options.Markdown.c_str());
      return 1;
    }
    std::printf("\nMarkdown written to %s\n", options.Markdown.c_str());
  }
  return 0;
}
