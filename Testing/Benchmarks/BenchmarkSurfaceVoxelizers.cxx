// SPDX-License-Identifier: BSD-3-Clause
// Benchmark (not a test): DIG's naive surface voxelization against the CPU surface voxelizers a
// user would otherwise pick, on the same meshes and the same lattice, in one run:
//
//   BenchmarkSurfaceVoxelizers [--quick] [--meshes sphere-100k,sphere-1M,torus-100k,torus-1M]
//       [--resolutions 256,512,1024] [--threads 1,2] [--runs 5] [--timeout S] [--no-openvdb]
//       [--markdown FILE]
//
// - DIG plain: dig::NaiveVoxelizer on the triangle soup (the algorithm, a sorted voxel list with
//   each voxel's triangle).
// - DIG filter: vtkNaiveVoxelize with the voxel-list output (a vtkPolyData, one point per voxel),
//   from the mesh to the output.
// - Conservative (CPU): the surface rule of the usual CPU fallback of GPU voxelizers, written
//   here from its published description (Schwarz and Seidel 2010, as cuda_voxelizer's CPU path
//   describes it; no code of theirs): for every triangle, every voxel of its bounding box gets
//   the triangle/box overlap test (the plane test, then the three projected edge tests with
//   per-triangle edge functions), and the voxels that pass are set in a dense bit grid, with an
//   atomic OR from the worker threads. It marks every voxel the triangle meets: a
//   26-separating shell, about 1.5-2 times the naive voxels.
// - OpenVDB (where Debian's libopenvdb-dev was found at configure time):
//   tools::meshToUnsignedDistanceField with a band of one voxel, the narrow band a user would
//   build for a surface; its own threads (TBB), limited to the run's thread count.
// Same lattice: xi = Resolution / longest bounding-box side, voxel centres at integer
// multiples of 1/xi (the suite's lattice, anchored at the world origin), for every method.
// Each configuration runs in a forked child (digBenchmarkSupport.h): one cold run, then the
// warm runs; the table shows warm medians, the ratios are of warm medians in this one run.
// The conservative rule's own two-thread ratio is what the machine gives a loop of the same
// kind (independent triangles into shared memory, nothing to merge): the yardstick for DIG's.
#include "digBenchmarkSupport.h"
#include "digMeshInput.h"
#include "digNaiveVoxelize.h"
#include "digTriangleSoup.h"
#include "digVoxelDataIO.h"
#include "digVoxelSet.h"
#include "vtkNaiveVoxelize.h"

#include <vtkPolyData.h>
#include <vtkSMPTools.h>

#ifdef DIG_BENCHMARK_HAVE_OPENVDB
#include <openvdb/openvdb.h>
#include <openvdb/tools/MeshToVolume.h>
#include <tbb/global_control.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using namespace digbench;

struct Options
{
  std::vector<std::string> Meshes{ "sphere-100k", "sphere-1M", "torus-100k", "torus-1M" };
  std::vector<int> Resolutions{ 256, 512, 1024 };
  std::vector<int> Threads{ 1, 2 };
  int Runs = 5;
  double Timeout = 600;
  bool OpenVDB = true;
  std::string Markdown;
};

/// One method at one thread count: the warm median, the cold run and the voxels it made.
struct Measurement
{
  bool Ok = false;
  std::string Error;
  double Warm = std::nan("");
  double Cold = std::nan("");
  long long Voxels = -1;
};

std::string Serialize(const Measurement& m)
{
  std::ostringstream s;
  s.precision(17);
  s << (m.Ok ? 1 : 0) << " " << m.Warm << " " << m.Cold << " " << m.Voxels << " " << m.Error;
  return s.str();
}

Measurement Deserialize(const std::string& text)
{
  Measurement m;
  std::istringstream in(text);
  int ok = 0;
  std::string warm, cold;
  in >> ok >> warm >> cold >> m.Voxels;
  m.Ok = ok == 1;
  m.Warm = std::strtod(warm.c_str(), nullptr);
  m.Cold = std::strtod(cold.c_str(), nullptr);
  std::getline(in, m.Error);
  return m;
}

/// Runs `once` (which returns the voxels it made) `runs` times in a child and measures it.
Measurement Measure(const Options& options, const std::function<long long()>& once)
{
  std::string failure;
  const std::string text = RunIsolated(
    options.Timeout,
    [&]() {
      Measurement m;
      std::vector<double> warm;
      try
      {
        for (int run = 0; run < options.Runs; ++run)
        {
          const Clock::time_point start = Clock::now();
          m.Voxels = once();
          const double t = Seconds(start, Clock::now());
          if (run == 0)
          {
            m.Cold = t;
          }
          else
          {
            warm.push_back(t);
          }
        }
        m.Warm = warm.empty() ? m.Cold : Median(warm);
        m.Ok = true;
      }
      catch (const std::exception& e)
      {
        m.Error = e.what();
      }
      return Serialize(m);
    },
    failure);
  if (!failure.empty())
  {
    Measurement m;
    m.Error = failure;
    return m;
  }
  return Deserialize(text);
}

/// The conservative CPU surface rule of the header, into a dense bit grid over `lo`..`hi`.
class ConservativeVoxelizer
{
public:
  ConservativeVoxelizer(const dig::TriangleSoup& soup, const std::array<std::int64_t, 3>& lo,
    const std::array<std::int64_t, 3>& hi)
    : Soup(soup)
    , Lo(lo)
  {
    for (int a = 0; a < 3; ++a)
    {
      this->Size[a] = hi[std::size_t(a)] - lo[std::size_t(a)] + 1;
    }
  }

  /// Voxelizes every triangle; returns the number of voxels set.
  long long Run()
  {
    const std::size_t words =
      std::size_t((this->Size[0] * this->Size[1] * this->Size[2] + 63) / 64);
    this->Bits.assign(words, 0); // a plain allocation, as the reference does
    vtkSMPTools::For(
      0, vtkIdType(this->Soup.Size()), 1024, [this](vtkIdType first, vtkIdType last) {
        for (vtkIdType t = first; t < last; ++t)
        {
          this->Triangle(std::size_t(t));
        }
      });
    long long count = 0;
    for (std::uint64_t w : this->Bits)
    {
      count += __builtin_popcountll(w);
    }
    return count;
  }

private:
  void Triangle(std::size_t t)
  {
    const auto& ids = this->Soup.Triangles[t];
    double v[3][3];
    for (int k = 0; k < 3; ++k)
    {
      for (int a = 0; a < 3; ++a)
      {
        // Voxel (i, j, k) is the unit box with minimum corner (i, j, k) - 1/2: move by 1/2 so
        // that it is the box [i, i + 1] x [j, j + 1] x [k, k + 1].
        v[k][a] = this->Soup.Points[std::size_t(ids[std::size_t(k)])][a] + 0.5;
      }
    }
    const double e[3][3] = { { v[1][0] - v[0][0], v[1][1] - v[0][1], v[1][2] - v[0][2] },
      { v[2][0] - v[1][0], v[2][1] - v[1][1], v[2][2] - v[1][2] },
      { v[0][0] - v[2][0], v[0][1] - v[2][1], v[0][2] - v[2][2] } };
    const double n[3] = { e[0][1] * e[1][2] - e[0][2] * e[1][1],
      e[0][2] * e[1][0] - e[0][0] * e[1][2], e[0][0] * e[1][1] - e[0][1] * e[1][0] };
    // The plane test: the box's critical corners against the plane.
    const double c[3] = { n[0] > 0 ? 1.0 : 0.0, n[1] > 0 ? 1.0 : 0.0, n[2] > 0 ? 1.0 : 0.0 };
    const double d1 = n[0] * (c[0] - v[0][0]) + n[1] * (c[1] - v[0][1]) + n[2] * (c[2] - v[0][2]);
    const double d2 =
      n[0] * ((1 - c[0]) - v[0][0]) + n[1] * ((1 - c[1]) - v[0][1]) + n[2] * ((1 - c[2]) - v[0][2]);
    // The projected edge functions on the planes xy (axes 0, 1), yz (1, 2) and zx (2, 0).
    double en[3][3][2], ed[3][3];
    for (int plane = 0; plane < 3; ++plane)
    {
      const int a = plane, b = (plane + 1) % 3, w = (plane + 2) % 3;
      const double sign = n[w] < 0 ? -1.0 : 1.0;
      for (int k = 0; k < 3; ++k)
      {
        const double na = -e[k][b] * sign, nb = e[k][a] * sign;
        en[plane][k][0] = na;
        en[plane][k][1] = nb;
        ed[plane][k] = -(na * v[k][a] + nb * v[k][b]) + std::max(0.0, na) + std::max(0.0, nb);
      }
    }
    std::int64_t lo[3], hi[3];
    for (int a = 0; a < 3; ++a)
    {
      const double mn = std::min(v[0][a], std::min(v[1][a], v[2][a]));
      const double mx = std::max(v[0][a], std::max(v[1][a], v[2][a]));
      lo[a] = std::max<std::int64_t>(this->Lo[std::size_t(a)], std::int64_t(std::floor(mn)) - 1);
      hi[a] = std::min<std::int64_t>(
        this->Lo[std::size_t(a)] + this->Size[a] - 1, std::int64_t(std::floor(mx)));
    }
    for (std::int64_t z = lo[2]; z <= hi[2]; ++z)
    {
      for (std::int64_t y = lo[1]; y <= hi[1]; ++y)
      {
        for (std::int64_t x = lo[0]; x <= hi[0]; ++x)
        {
          const double p[3] = { double(x), double(y), double(z) };
          const double np = n[0] * p[0] + n[1] * p[1] + n[2] * p[2];
          if ((np + d1) * (np + d2) > 0)
          {
            continue;
          }
          bool inside = true;
          for (int plane = 0; plane < 3 && inside; ++plane)
          {
            const int a = plane, b = (plane + 1) % 3;
            for (int k = 0; k < 3 && inside; ++k)
            {
              inside = en[plane][k][0] * p[a] + en[plane][k][1] * p[b] + ed[plane][k] >= 0;
            }
          }
          if (inside)
          {
            const std::uint64_t bit = std::uint64_t(
              ((z - this->Lo[2]) * this->Size[1] + (y - this->Lo[1])) * this->Size[0] +
              (x - this->Lo[0]));
            __atomic_fetch_or(
              &this->Bits[std::size_t(bit >> 6)], std::uint64_t(1) << (bit & 63), __ATOMIC_RELAXED);
          }
        }
      }
    }
  }

  const dig::TriangleSoup& Soup;
  std::array<std::int64_t, 3> Lo;
  std::int64_t Size[3] = { 0, 0, 0 };
  std::vector<std::uint64_t> Bits;
};

#ifdef DIG_BENCHMARK_HAVE_OPENVDB
/// OpenVDB's narrow band of one voxel around the mesh, on the suite's lattice.
long long RunOpenVDB(const dig::TriangleSoup& world, double xi)
{
  std::vector<openvdb::Vec3s> points;
  points.reserve(world.Points.size());
  for (const auto& p : world.Points)
  {
    points.emplace_back(float(p[0]), float(p[1]), float(p[2]));
  }
  std::vector<openvdb::Vec3I> triangles;
  triangles.reserve(world.Size());
  for (const auto& t : world.Triangles)
  {
    triangles.emplace_back(openvdb::Index32(t[0]), openvdb::Index32(t[1]), openvdb::Index32(t[2]));
  }
  const std::vector<openvdb::Vec4I> quads;
  // Voxel centres at integer multiples of 1/xi: OpenVDB's index space has them at integers.
  openvdb::math::Transform::Ptr transform =
    openvdb::math::Transform::createLinearTransform(1.0 / xi);
  openvdb::FloatGrid::Ptr grid = openvdb::tools::meshToUnsignedDistanceField<openvdb::FloatGrid>(
    *transform, points, triangles, quads, 1.0f);
  return static_cast<long long>(grid->activeVoxelCount());
}
#endif

struct Row
{
  std::string Mesh;
  int Resolution = 0;
  std::map<std::string, std::map<int, Measurement>> Methods; ///< method -> threads -> result
};

std::string Time(const Measurement& m)
{
  if (!m.Ok)
  {
    return "failed";
  }
  char buffer[64];
  std::snprintf(
    buffer, sizeof(buffer), m.Warm < 1 ? "%.0f ms" : "%.2f s", m.Warm < 1 ? 1e3 * m.Warm : m.Warm);
  return buffer;
}

std::string Ratio(const Measurement& slow, const Measurement& fast)
{
  if (!slow.Ok || !fast.Ok || !(fast.Warm > 0))
  {
    return "n/a";
  }
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.1fx", slow.Warm / fast.Warm);
  return buffer;
}

void Usage()
{
  std::fprintf(stderr,
    "BenchmarkSurfaceVoxelizers [--quick] [--meshes sphere-100k,...] [--resolutions 256,512,1024]\n"
    "    [--threads 1,2] [--runs 5] [--timeout S] [--no-openvdb] [--markdown FILE]\n");
}
} // namespace

int main(int argc, char* argv[])
{
  Options options;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    auto value = [&]() { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
    auto integers = [&](const std::string& text) {
      std::vector<int> list;
      for (const auto& part : Split(text))
      {
        list.push_back(std::atoi(part.c_str()));
      }
      return list;
    };
    if (arg == "--quick")
    {
      options.Meshes = { "sphere-100k", "torus-1M" };
      options.Resolutions = { 256, 512 };
      options.Runs = 3;
    }
    else if (arg == "--meshes")
      options.Meshes = Split(value());
    else if (arg == "--resolutions")
      options.Resolutions = integers(value());
    else if (arg == "--threads")
      options.Threads = integers(value());
    else if (arg == "--runs")
      options.Runs = std::max(2, std::atoi(value().c_str()));
    else if (arg == "--timeout")
      options.Timeout = std::atof(value().c_str());
    else if (arg == "--no-openvdb")
      options.OpenVDB = false;
    else if (arg == "--markdown")
      options.Markdown = value();
    else
    {
      Usage();
      return 2;
    }
  }
#ifndef DIG_BENCHMARK_HAVE_OPENVDB
  options.OpenVDB = false;
#else
  openvdb::initialize();
#endif
  // The parent stays sequential: no thread pool exists when a child is forked.
  vtkSMPTools::SetBackend("Sequential");
  const std::string loadAtStart = LoadAverage();
  std::printf("%s Load average %s.\n", MachineText().c_str(), loadAtStart.c_str());

  std::vector<Row> rows;
  for (const std::string& name : options.Meshes)
  {
    const MeshSpec spec = ParseMesh(name);
    vtkSmartPointer<vtkPolyData> mesh = MakeMesh(spec);
    double bounds[6];
    mesh->GetBounds(bounds);
    const double longest =
      std::max(bounds[1] - bounds[0], std::max(bounds[3] - bounds[2], bounds[5] - bounds[4]));
    dig::TriangleSoup world;
    dig::SoupReport report;
    dig::BuildTriangleSoup(mesh, 1.0, world, report);
    for (const int resolution : options.Resolutions)
    {
      Row row;
      row.Mesh = name;
      row.Resolution = resolution;
      const double xi = double(resolution) / longest;
      dig::TriangleSoup soup;
      dig::BuildTriangleSoup(mesh, xi, soup, report);
      std::array<std::int64_t, 3> lo, hi;
      const auto cells = dig::LatticeBoundsOfMesh(bounds, xi, 1);
      for (int a = 0; a < 3; ++a)
      {
        lo[std::size_t(a)] = cells[std::size_t(2 * a)];
        hi[std::size_t(a)] = cells[std::size_t(2 * a + 1)];
      }
      std::printf("%s at %d (%zu triangles):\n", name.c_str(), resolution, soup.Size());
      for (const int threads : options.Threads)
      {
        auto measure = [&](const char* method, const std::function<long long()>& once) {
          row.Methods[method][threads] = Measure(options, [&]() {
            UseThreads(threads);
            return once();
          });
          const Measurement& m = row.Methods[method][threads];
          std::printf("  %-22s %d thread%s: %10s (cold %.3f s), %lld voxels %s\n", method, threads,
            threads == 1 ? " " : "s", Time(m).c_str(), m.Cold, m.Voxels, m.Error.c_str());
          std::fflush(stdout);
        };
        measure("DIG plain", [&]() {
          dig::VoxelSet voxels;
          dig::NaiveVoxelizer().Execute(soup, voxels);
          return (long long)voxels.Size();
        });
        measure("DIG filter (list)", [&]() {
          vtkNew<vtkNaiveVoxelize> voxelize;
          voxelize->SetInputData(mesh);
          voxelize->SetResolution(resolution);
          voxelize->SetPadding(1);
          voxelize->SetOutputType(vtkNaiveVoxelize::VOXEL_LIST);
          voxelize->SetMemoryLimit(16384);
          voxelize->Update();
          return (long long)voxelize->GetOutput()->GetNumberOfPoints();
        });
        measure("Conservative (CPU)", [&]() {
          ConservativeVoxelizer conservative(soup, lo, hi);
          return conservative.Run();
        });
#ifdef DIG_BENCHMARK_HAVE_OPENVDB
        if (options.OpenVDB)
        {
          measure("OpenVDB", [&]() {
            tbb::global_control limit(
              tbb::global_control::max_allowed_parallelism, std::size_t(threads));
            return RunOpenVDB(world, xi);
          });
        }
#endif
      }
      rows.push_back(row);
    }
  }

  // The report: warm medians, and the ratios in this one run.
  std::ostringstream md;
  md << "Warm medians of " << options.Runs - 1 << " runs after a cold one, each configuration in a "
     << "forked child; " << MachineText() << " Load average at the start " << loadAtStart
     << ", at the end " << LoadAverage() << ".\n\n";
  const int t1 = options.Threads.front(), t2 = options.Threads.back();
  md << "| mesh | Resolution | DIG naive voxels | conservative voxels | DIG plain " << t1
     << " thr | DIG filter " << t1 << " thr | conservative " << t1
     << " thr | conservative / DIG plain | "
     << "conservative / DIG filter | DIG plain " << t2 << "/" << t1 << " thr | DIG filter " << t2
     << "/" << t1 << " thr | conservative " << t2 << "/" << t1 << " thr | conservative " << t2
     << " thr / DIG plain " << t2 << " thr";
  if (options.OpenVDB)
  {
    md << " | OpenVDB " << t1 << " thr | OpenVDB / DIG plain";
  }
  md << " |\n|";
  for (int c = 0; c < (options.OpenVDB ? 15 : 13); ++c) // one per column of the header
  {
    md << "---|";
  }
  md << "\n";
  for (const Row& row : rows)
  {
    auto at = [&row](const char* method, int threads) {
      const auto m = row.Methods.find(method);
      if (m == row.Methods.end() || !m->second.count(threads))
      {
        return Measurement();
      }
      return m->second.at(threads);
    };
    const Measurement plain1 = at("DIG plain", t1), plain2 = at("DIG plain", t2);
    const Measurement filter1 = at("DIG filter (list)", t1), filter2 = at("DIG filter (list)", t2);
    const Measurement cons1 = at("Conservative (CPU)", t1), cons2 = at("Conservative (CPU)", t2);
    md << "| " << row.Mesh << " | " << row.Resolution << " | " << plain1.Voxels << " | "
       << cons1.Voxels << " | " << Time(plain1) << " | " << Time(filter1) << " | " << Time(cons1)
       << " | " << Ratio(cons1, plain1) << " | " << Ratio(cons1, filter1) << " | "
       << Ratio(plain1, plain2) << " | " << Ratio(filter1, filter2) << " | " << Ratio(cons1, cons2)
       << " | " << Ratio(cons2, plain2);
    if (options.OpenVDB)
    {
      const Measurement vdb = at("OpenVDB", t1);
      md << " | " << Time(vdb) << " | " << Ratio(vdb, plain1);
    }
    md << " |\n";
  }
  std::printf("\n%s", md.str().c_str());
  if (!options.Markdown.empty())
  {
    std::ofstream(options.Markdown) << md.str();
  }
  return 0;
}
