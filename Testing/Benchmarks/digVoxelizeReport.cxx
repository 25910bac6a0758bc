// SPDX-License-Identifier: BSD-3-Clause
#include "digVoxelizeReport.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <utility>

namespace digbench::voxelize
{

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

namespace
{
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
        firstFailure =
          std::string(OutputName(entry.first.first)) + ": " + ShortFailure(entry.second);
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
    s << "(" << peaks << ") / " << MiB(Peak(vm, false)) << " / " << MiB(Peak(st2, false)) << " |\n";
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
          s << "n/a | n/a | n/a | n/a | n/a | n/a | n/a | n/a | n/a | " << ShortFailure(d)
            << " |\n";
          continue;
        }
        s << Time(d.Warm(0)) << " | " << Time(d.Warm(1)) << " | " << Time(d.Warm(2)) << " | "
          << Time(d.Warm(3)) << " | **" << Time(d.Warm(4)) << "** | " << Time(d.Cold(4)) << " | "
          << Time(d.WarmUsage(true)) << " | "
          << MiB(d.WarmUsage(false) * double(sysconf(_SC_PAGE_SIZE)) / 1048576.0) << " | "
          << MiB(d.MaxPeak(false)) << " (" << MiB(d.BaseMiB) << ") | " << d.Note << " |\n";
      }
    }
  }
  return s.str();
}

/// The last case of `mesh` at `resolution`, or null.
const CaseResult* FindCase(
  const std::vector<CaseResult>& cases, const std::string& mesh, int resolution)
{
  const CaseResult* found = nullptr;
  for (const auto& c : cases)
  {
    found = c.Mesh == mesh && c.Resolution == resolution ? &c : found;
  }
  return found;
}

/// The chain's analysis against its voxelization, per case and thread count: GeodesicBFS +
/// DIGExtract no slower than NaiveVoxelize + GracefulRepair, GeodesicBFS at 20 M voxels/s or
/// more, DIGExtract's time per voxel growing less than 1.3x from a Resolution to its double, and
/// the whole chain on torus-1M at 2048 (voxel list, the last thread count) under 10 s and 4 GiB.
std::string AnalysisTargetsText(const std::vector<CaseResult>& cases, const Options& options)
{
  std::ostringstream s;
  for (int o : options.Outputs)
  {
    for (int t : options.Threads)
    {
      std::ostringstream analysis, bfs, linear;
      int analysisMet = 0, analysisChecked = 0, bfsMet = 0, bfsChecked = 0, linearMet = 0,
          linearChecked = 0;
      for (const auto& c : cases)
      {
        const JobResult* d = Find(c.DIG, o, t);
        if (!options.Chain || !d || !d->Ok || d->Voxels <= 0 || !(d->Warm(3) > 0.0))
        {
          continue; // no chain in this run (--no-chain), or it failed
        }
        const std::string where = " " + c.Mesh + "@" + std::to_string(c.Resolution);
        const double analysed = d->Warm(2) + d->Warm(3), voxelized = d->Warm(0) + d->Warm(1);
        ++analysisChecked;
        analysisMet += analysed <= voxelized ? 1 : 0;
        analysis << where << " " << Time(analysed) << " vs " << Time(voxelized)
                 << (analysed <= voxelized ? "" : " (NOT met)") << ";";
        const double rate = double(d->Voxels) / d->Warm(2) / 1e6;
        ++bfsChecked;
        bfsMet += rate >= 20.0 ? 1 : 0;
        bfs << where << " " << Time(rate) << (rate >= 20.0 ? "" : " (NOT met)") << ";";
        const CaseResult* twice = FindCase(cases, c.Mesh, 2 * c.Resolution);
        const JobResult* e = twice ? Find(twice->DIG, o, t) : nullptr;
        if (e && e->Ok && e->Voxels > 0)
        {
          const double change = (e->Warm(3) / double(e->Voxels)) / (d->Warm(3) / double(d->Voxels));
          // Growth is what the target guards against; a cost per voxel that falls says the
          // smaller grid's fixed costs dominate.
          ++linearChecked;
          linearMet += change < 1.3 ? 1 : 0;
          linear << where << "->" << twice->Resolution << " " << Ratio(change, 1.0)
                 << (change < 1.3 ? (change < 1.0 / 1.3 ? " (falls: fixed costs)" : "")
                                  : " (NOT met)")
                 << ";";
        }
      }
      if (analysisChecked == 0)
      {
        continue;
      }
      const std::string head = std::string("- ") + OutputName(o) + " output, " + std::to_string(t) +
        (t == 1 ? " thread" : " threads") + ": ";
      s << head
        << "GeodesicBFS + DIGExtract <= NaiveVoxelize + GracefulRepair (warm s): " << analysisMet
        << " of " << analysisChecked << " cases -" << analysis.str() << "\n";
      s << head << "GeodesicBFS >= 20 M voxels/s in the chain (M/s): " << bfsMet << " of "
        << bfsChecked << " cases -" << bfs.str() << "\n";
      s << head << "DIGExtract time per voxel grows < 1.3x from a Resolution to its double: ";
      if (linearChecked == 0)
      {
        s << "not measured (no Resolution and its double in this run)\n";
      }
      else
      {
        s << linearMet << " of " << linearChecked << " -" << linear.str() << "\n";
      }
    }
  }
  if (!options.Chain)
  {
    return s.str();
  }
  const int t2 = options.Threads.back();
  s << "- voxel list output: whole chain, torus-1M at Resolution 2048, " << t2 << " threads: ";
  const CaseResult* huge = FindCase(cases, "torus-1M", 2048);
  const JobResult* d = huge ? Find(huge->DIG, vtkNaiveVoxelize::VOXEL_LIST, t2) : nullptr;
  if (!d || !d->Ok)
  {
    s << (d ? "failed" : "not in this run") << "\n";
    return s.str();
  }
  const double warm = d->Warm(4), peak = d->MaxPeak(false);
  s << d->Voxels << " voxels, warm " << Time(warm)
    << " s (target < 10 s: " << (warm < 10.0 ? "met" : "NOT met") << "); peak " << MiB(peak)
    << " MiB (target < 4 GiB = 4096 MiB: " << (peak < 4096.0 ? "met" : "NOT met") << ")\n";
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
      << vmChecked << " cases" << (vmPassed == vmChecked ? " - met" : " - NOT met:" + vmFails.str())
      << (vmMissing.str().empty()
             ? ""
             : "; not measured (a method failed or did not run):" + vmMissing.str())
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
  const CaseResult* big = FindCase(cases, "torus-1M", 1024);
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
    s << "warm " << Time(warm) << " s, cold " << Time(cold) << " s, CPU "
      << Time(d->WarmUsage(true)) << " s (target < 10 s: "
      << (std::max(warm, cold) < 10.0 ? "met"
             : warm < 10.0            ? "met warm, not cold"
                                      : "NOT met")
      << "); peak " << MiB(peak)
      << " MiB (target < 8 GiB = 8192 MiB: " << (peak < 8192.0 ? "met" : "NOT met") << ")\n";
  }
  s << AnalysisTargetsText(cases, options);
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
       "Documentation/Design.md section 9).\n"
    << "- Result: genus read by DIGExtract from the level graph / genus of the voxel set "
       "(VoxelTopology), and the number of levels and DIGs.\n";
  return s.str();
}
} // namespace

std::string Markdown(std::vector<CaseResult> cases, const Options& options)
{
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
  md << "### Targets\n\n"
     << TargetsText(cases, options) << "\n"
     << NotesText(cases) << "\n"
     << MachineText() << "\n";
  return md.str();
}

} // namespace digbench::voxelize
