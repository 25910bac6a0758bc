// SPDX-License-Identifier: BSD-3-Clause
// Benchmark (not a test): a label volume, from the image in memory to the DIGs and the genus:
// ObjectSurface (voxel list) -> GeodesicBFS -> DIGExtract, on 1 and 2 threads.
//
//   BenchmarkObjectSurface [--size 512] [--runs 3] [--threads 1,2] [--tau 5] [--image]
//                          [--object tori|lattice]
//
// The volume: size^3 uint8 labels, spacing 1, origin 0, label 1 the object measured:
// - tori (default): three fused solid tori in a row (genus 3), and label 2 a ball with a cavity
//   beside them (what a label volume also holds; it is read but not selected);
// - lattice: a 6 x 6 x 6 lattice of round rods of radius size / 50 along the three axes, a
//   porous solid with a large surface (about 2.6 M surface voxels at 512) whose genus is the
//   cycle rank of the rod graph, 3 m^2 (m - 1) - m^3 + 1 = 325 for m = 6. Each configuration runs
//   once cold (left out of the
// medians) and then `runs` times; printed: the median wall time of each stage and of the whole
// chain (min .. max), the CPU time of the process, the genus ObjectSurface and DIGExtract read,
// the surface and solid voxel counts, and memory: the peak resident set of the run above the
// resident set before it (VmHWM, reset before each run through /proc/self/clear_refs), which
// holds the input volume, the libraries and whatever the previous runs left cached, against the
// input's own size. ObjectSurface's own peak is measured the same way, alone. The load average
// is printed before and after: the machine may be shared.
#include "digBenchmarkSupport.h"
#include "digTestVolumes.h"
#include "vtkDIGExtract.h"
#include "vtkGeodesicBFS.h"
#include "vtkObjectSurface.h"

#include <vtkDataSet.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>
#include <vtkTable.h>
#include <vtkVariant.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using namespace digbench;

/// Process CPU time (all threads), seconds.
double CpuSeconds()
{
  return ProcessUsage::Now().Cpu;
}

std::string Summary(const std::vector<double>& values)
{
  char buffer[96];
  std::snprintf(buffer, sizeof(buffer), "%.3f s (%.3f .. %.3f)", Median(values),
    *std::min_element(values.begin(), values.end()),
    *std::max_element(values.begin(), values.end()));
  return buffer;
}

vtkSmartPointer<vtkImageData> MakeVolume(int n)
{
  digtest::LabelVolume volume(n, n, n);
  const double R = 0.13 * n, r = 0.05 * n, cy = 0.5 * n, cz = 0.3 * n;
  const double step = 1.6 * R; // rings overlap: the three fused tori have genus 3
  const double first = 0.5 * n - step;
  for (int z = 0; z < n; ++z)
  {
    if (std::abs(z - cz) > r + 1)
    {
      continue;
    }
    for (int y = 0; y < n; ++y)
    {
      for (int x = 0; x < n; ++x)
      {
        for (int t = 0; t < 3; ++t)
        {
          const double rho = std::hypot(x - (first + t * step), y - cy);
          if ((rho - R) * (rho - R) + (z - cz) * (z - cz) <= r * r)
          {
            volume.Set(x, y, z, 1);
            break;
          }
        }
      }
    }
  }
  const double b = 0.15 * n, bc[3] = { 0.5 * n, 0.5 * n, 0.72 * n };
  for (int z = int(bc[2] - b) - 1; z <= int(bc[2] + b) + 1; ++z)
  {
    for (int y = int(bc[1] - b) - 1; y <= int(bc[1] + b) + 1; ++y)
    {
      for (int x = int(bc[0] - b) - 1; x <= int(bc[0] + b) + 1; ++x)
      {
        const double d2 =
          (x - bc[0]) * (x - bc[0]) + (y - bc[1]) * (y - bc[1]) + (z - bc[2]) * (z - bc[2]);
        if (d2 <= b * b && d2 > 0.25 * b * b)
        {
          volume.Set(x, y, z, 2);
        }
      }
    }
  }
  return digtest::ToImage(volume, { { 1.0, 1.0, 1.0 } }, { { 0.0, 0.0, 0.0 } }, false, "Labels");
}

/// The rod lattice (see the file comment) and its genus.
vtkSmartPointer<vtkImageData> MakeLattice(int n, long long& genus)
{
  const int m = 6;
  const double r = std::max(2.5, n / 50.0);
  const double margin = r + 4.0;
  const double step = (n - 1 - 2 * margin) / (m - 1);
  digtest::LabelVolume volume(n, n, n);
  auto node = [&](int i) { return margin + i * step; };
  // Each rod along axis a through the lattice line (b, c) of the two other axes.
  for (int a = 0; a < 3; ++a)
  {
    for (int j = 0; j < m; ++j)
    {
      for (int k = 0; k < m; ++k)
      {
        const double cb = node(j), cc = node(k);
        for (int t = int(std::floor(node(0))); t <= int(std::ceil(node(m - 1))); ++t)
        {
          for (int u = int(cb - r) - 1; u <= int(cb + r) + 1; ++u)
          {
            for (int v = int(cc - r) - 1; v <= int(cc + r) + 1; ++v)
            {
              if ((u - cb) * (u - cb) + (v - cc) * (v - cc) <= r * r && t >= node(0) &&
                t <= node(m - 1))
              {
                int p[3];
                p[a] = t;
                p[(a + 1) % 3] = u;
                p[(a + 2) % 3] = v;
                volume.Set(p[0], p[1], p[2], 1);
              }
            }
          }
        }
      }
    }
  }
  genus = 3LL * m * m * (m - 1) - 1LL * m * m * m + 1;
  return digtest::ToImage(volume, { { 1.0, 1.0, 1.0 } }, { { 0.0, 0.0, 0.0 } }, false, "Labels");
}

struct RunResult
{
  double Surface = 0, BFS = 0, Extract = 0, Chain = 0, Cpu = 0, PeakMiB = 0, SurfacePeakMiB = 0;
  long long Voxels = 0, SolidVoxels = 0, SurfaceGenus = -2, SolidB1 = -2, DIGGenus = -2,
            Agrees = -1;
};

RunResult RunChain(vtkImageData* image, int tau, bool imageOutput)
{
  RunResult result;
  {
    // ObjectSurface alone, for its own peak.
    const double before = ResidentMiB();
    ResetPeak();
    vtkNew<vtkObjectSurface> surface;
    surface->SetInputData(image);
    surface->SetSelectionModeToLabel();
    surface->SetLabelValue(1);
    surface->SetOutputType(imageOutput ? vtkObjectSurface::IMAGE : vtkObjectSurface::VOXEL_LIST);
    surface->Update();
    result.SurfacePeakMiB = PeakMiB() - before;
  }
  const double before = ResidentMiB();
  ResetPeak();
  const double cpu0 = CpuSeconds();
  const auto t0 = Clock::now();
  vtkNew<vtkObjectSurface> surface;
  surface->SetInputData(image);
  surface->SetSelectionModeToLabel();
  surface->SetLabelValue(1);
  surface->SetOutputType(imageOutput ? vtkObjectSurface::IMAGE : vtkObjectSurface::VOXEL_LIST);
  vtkNew<vtkGeodesicBFS> bfs;
  bfs->SetInputConnection(surface->GetOutputPort(0));
  vtkNew<vtkDIGExtract> extract;
  extract->SetInputConnection(bfs->GetOutputPort());
  extract->SetTau(tau);
  surface->Update();
  const auto t1 = Clock::now();
  bfs->Update();
  const auto t2 = Clock::now();
  extract->Update();
  const auto t3 = Clock::now();
  result.Cpu = CpuSeconds() - cpu0;
  result.PeakMiB = PeakMiB() - before;
  result.Surface = Seconds(t0, t1);
  result.BFS = Seconds(t1, t2);
  result.Extract = Seconds(t2, t3);
  result.Chain = Seconds(t0, t3);
  vtkTable* table = surface->GetTopology();
  vtkTable* digs = extract->GetTopology();
  if (table->GetNumberOfRows() == 1 && digs->GetNumberOfRows() == 1)
  {
    result.Voxels = table->GetValueByName(0, "NumberOfVoxels").ToLongLong();
    result.SolidVoxels = table->GetValueByName(0, "SolidVoxels").ToLongLong();
    result.SurfaceGenus = table->GetValueByName(0, "Genus").ToLongLong();
    result.SolidB1 = table->GetValueByName(0, "SolidB1").ToLongLong();
    result.DIGGenus = digs->GetValueByName(0, "Genus").ToLongLong();
    result.Agrees = digs->GetValueByName(0, "Agrees").ToLongLong();
  }
  return result;
}

std::vector<int> ParseList(const std::string& text)
{
  std::vector<int> values;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
  {
    values.push_back(std::atoi(item.c_str()));
  }
  return values;
}
} // namespace

int main(int argc, char* argv[])
{
  int size = 512, runs = 3, tau = 5;
  bool imageOutput = false;
  std::string object = "tori";
  std::vector<int> threads = { 1, 2 };
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    auto next = [&]() { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
    if (arg == "--size")
      size = std::atoi(next().c_str());
    else if (arg == "--runs")
      runs = std::atoi(next().c_str());
    else if (arg == "--tau")
      tau = std::atoi(next().c_str());
    else if (arg == "--threads")
      threads = ParseList(next());
    else if (arg == "--image")
      imageOutput = true;
    else if (arg == "--object")
      object = next();
    else
    {
      std::fprintf(stderr,
        "usage: BenchmarkObjectSurface [--size N] [--runs R] [--threads 1,2] [--tau T] [--image]\n"
        "                              [--object tori|lattice]\n");
      return 2;
    }
  }
  if (size < 16 || runs < 1 || (object != "tori" && object != "lattice"))
  {
    std::fprintf(
      stderr, "BenchmarkObjectSurface: --size >= 16, --runs >= 1, --object tori or lattice\n");
    return 2;
  }
  long long genus = 3;
  const auto g0 = Clock::now();
  vtkSmartPointer<vtkImageData> image =
    object == "tori" ? MakeVolume(size) : MakeLattice(size, genus);
  std::printf(
    "BenchmarkObjectSurface: %d^3 uint8 label volume (%.0f MiB), label 1 %s (genus %lld), "
    "%s output, Tau %d, %d warm runs; load average %s\n",
    size, double(size) * size * size / 1048576.0,
    object == "tori" ? "three fused solid tori" : "a 6 x 6 x 6 rod lattice", genus,
    imageOutput ? "image" : "voxel list", tau, runs, LoadAverage().c_str());
  std::printf(
    "volume made in %.2f s; resident %.0f MiB\n", Seconds(g0, Clock::now()), ResidentMiB());
  vtkSMPTools::SetBackend("STDThread");
  bool ok = true;
  for (int n : threads)
  {
    vtkSMPTools::Initialize(n);
    std::vector<RunResult> results;
    for (int r = 0; r <= runs; ++r)
    {
      results.push_back(RunChain(image, tau, imageOutput));
    }
    const RunResult& cold = results.front();
    std::vector<double> surface, bfs, extract, chain, cpu, peak, surfacePeak;
    for (std::size_t r = 1; r < results.size(); ++r)
    {
      surface.push_back(results[r].Surface);
      bfs.push_back(results[r].BFS);
      extract.push_back(results[r].Extract);
      chain.push_back(results[r].Chain);
      cpu.push_back(results[r].Cpu);
    }
    for (const RunResult& r : results)
    {
      peak.push_back(r.PeakMiB);
      surfacePeak.push_back(r.SurfacePeakMiB);
    }
    const RunResult& last = results.back();
    std::printf(
      "threads %d (vtkSMPTools estimates %d):\n", n, vtkSMPTools::GetEstimatedNumberOfThreads());
    std::printf("  ObjectSurface %s, GeodesicBFS %s, DIGExtract %s\n", Summary(surface).c_str(),
      Summary(bfs).c_str(), Summary(extract).c_str());
    std::printf("  image to DIGs and genus: warm %s, cold %.3f s, CPU %.3f s\n",
      Summary(chain).c_str(), cold.Chain, Median(cpu));
    std::printf(
      "  surface %lld voxels, solid %lld voxels; genus: ObjectSurface %lld (SolidB1 %lld), "
      "DIGExtract %lld, Agrees %lld\n",
      last.Voxels, last.SolidVoxels, last.SurfaceGenus, last.SolidB1, last.DIGGenus, last.Agrees);
    std::printf("  peak above the resident set before the run: chain %.0f MiB (max over runs), "
                "ObjectSurface alone %.0f MiB; the input volume is %.0f MiB, %.1f bytes per "
                "surface voxel for the chain\n",
      *std::max_element(peak.begin(), peak.end()),
      *std::max_element(surfacePeak.begin(), surfacePeak.end()),
      double(size) * size * size / 1048576.0,
      *std::max_element(peak.begin(), peak.end()) * 1048576.0 /
        double(std::max<long long>(last.Voxels, 1)));
    ok = ok && last.SurfaceGenus == genus && last.SolidB1 == genus && last.DIGGenus == genus;
  }
  std::printf("load average after: %s\n", LoadAverage().c_str());
  if (!ok)
  {
    std::printf("BenchmarkObjectSurface: a genus is not %lld\n", genus);
    return 1;
  }
  return 0;
}
