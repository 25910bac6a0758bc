// SPDX-License-Identifier: BSD-3-Clause
#include "digVoxelizeIsolation.h"

#include <algorithm>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace digbench::voxelize
{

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

namespace
{
double ParseDouble(const std::string& text)
{
  // istream >> double refuses "nan" with some libraries: use strtod.
  return std::strtod(text.c_str(), nullptr);
}
} // namespace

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

JobResult RunIsolated(const Options& options, const std::function<JobResult()>& job)
{
  if (!options.Fork)
  {
    return job();
  }
  std::string failure;
  const std::string text = digbench::RunIsolated(
    options.Timeout,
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

} // namespace digbench::voxelize
