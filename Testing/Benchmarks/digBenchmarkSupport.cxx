// SPDX-License-Identifier: BSD-3-Clause
#include "digBenchmarkSupport.h"

#include "digTestMeshes.h"

#include <vtkSMPTools.h>
#include <vtkVersion.h>

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace digbench
{

double Seconds(Clock::time_point a, Clock::time_point b)
{
  return std::chrono::duration<double>(b - a).count();
}

double Median(std::vector<double> values)
{
  if (values.empty())
  {
    return std::nan("");
  }
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

double StatusMiB(const char* field)
{
  std::ifstream status("/proc/self/status");
  std::string line;
  const std::size_t n = std::strlen(field);
  while (std::getline(status, line))
  {
    if (line.compare(0, n, field) == 0 && line.size() > n && line[n] == ':')
    {
      return std::atof(line.c_str() + n + 1) / 1024.0; // kB
    }
  }
  return std::nan("");
}
ProcessUsage ProcessUsage::Now()
{
  {
    ProcessUsage u;
    timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    u.Cpu = double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
    rusage r;
    getrusage(RUSAGE_SELF, &r);
    u.MinorFaults = double(r.ru_minflt);
    return u;
  }
}

double PeakMiB()
{
  return StatusMiB("VmHWM");
}
double ResidentMiB()
{
  return StatusMiB("VmRSS");
}
bool ResetPeak()
{
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5" << std::flush;
  return bool(clear);
}

std::string ReadFirstLine(const std::string& path, const std::string& prefix)
{
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
  {
    if (line.compare(0, prefix.size(), prefix) == 0)
    {
      const std::size_t colon = line.find(':');
      return colon == std::string::npos ? line : line.substr(colon + 2);
    }
  }
  return "unknown";
}

MeshSpec ParseMesh(const std::string& name)
{
  MeshSpec spec;
  spec.Name = name;
  const std::size_t dash = name.find('-');
  if (dash == std::string::npos)
  {
    throw std::invalid_argument("mesh names look like sphere-100k or torus-1M: " + name);
  }
  const std::string kind = name.substr(0, dash);
  if (kind != "sphere" && kind != "torus")
  {
    throw std::invalid_argument("mesh kind must be sphere or torus: " + name);
  }
  spec.Torus = kind == "torus";
  std::string count = name.substr(dash + 1);
  double scale = 1.0;
  if (!count.empty() && (count.back() == 'k' || count.back() == 'K'))
  {
    scale = 1e3;
    count.pop_back();
  }
  else if (!count.empty() && (count.back() == 'm' || count.back() == 'M'))
  {
    scale = 1e6;
    count.pop_back();
  }
  spec.Triangles = static_cast<long long>(std::atof(count.c_str()) * scale);
  if (spec.Triangles < 100)
  {
    throw std::invalid_argument("too few triangles in " + name);
  }
  return spec;
}

vtkSmartPointer<vtkPolyData> MakeMesh(const MeshSpec& spec)
{
  if (spec.Torus)
  {
    // 2 nu nv triangles with nv = nu / 2: nu^2 triangles. R = 1, r = 0.4.
    const int nu = std::max(8, int(std::lround(std::sqrt(double(spec.Triangles)))));
    return digtest::MakeTorus(1.0, 0.4, nu, std::max(4, nu / 2));
  }
  return digtest::MakeSphere(int(spec.Triangles));
}

std::vector<std::string> Split(const std::string& text)
{
  std::vector<std::string> parts;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, ','))
  {
    if (!part.empty())
    {
      parts.push_back(part);
    }
  }
  return parts;
}

std::string RunIsolated(
  double timeout, const std::function<std::string()>& job, std::string& failure)
{
  failure.clear();
  int fds[2];
  if (pipe(fds) != 0)
  {
    failure = "pipe() failed";
    return std::string();
  }
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid < 0)
  {
    close(fds[0]);
    close(fds[1]);
    failure = "fork() failed";
    return std::string();
  }
  if (pid == 0)
  {
    close(fds[0]);
    if (timeout > 0)
    {
      alarm(unsigned(std::ceil(timeout)));
    }
    const std::string text = job();
    const char* p = text.data();
    std::size_t left = text.size();
    while (left > 0)
    {
      const ssize_t n = write(fds[1], p, left);
      if (n <= 0)
      {
        break;
      }
      p += n;
      left -= std::size_t(n);
    }
    close(fds[1]);
    std::fflush(stdout);
    std::fflush(stderr);
    _exit(0); // no VTK teardown in the child
  }
  close(fds[1]);
  std::string text;
  char buffer[4096];
  for (;;)
  {
    const ssize_t n = read(fds[0], buffer, sizeof(buffer));
    if (n <= 0)
    {
      break;
    }
    text.append(buffer, std::size_t(n));
  }
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (WIFSIGNALED(status))
  {
    const int sig = WTERMSIG(status);
    std::ostringstream why;
    if (sig == SIGALRM)
    {
      why << "timed out (more than " << timeout << " s)";
    }
    else if (sig == SIGKILL)
    {
      why << "killed (SIGKILL: out of memory?)";
    }
    else
    {
      why << "child died of signal " << sig << " (" << strsignal(sig) << ")";
    }
    failure = why.str();
    return std::string();
  }
  return text;
}

void UseThreads(int threads)
{
  vtkSMPTools::SetBackend("STDThread");
  vtkSMPTools::Initialize(threads);
}

std::string LoadAverage()
{
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

std::string MachineText()
{
  char date[64];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof(date), "%Y-%m-%d %H:%M %Z", std::localtime(&now));
  std::ostringstream s;
  s << "Machine: " << sysconf(_SC_NPROCESSORS_ONLN) << " cores (nproc), CPU "
    << ReadFirstLine("/proc/cpuinfo", "model name") << ", "
    << std::lround(double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE)) / 1048576.0)
    << " MiB RAM; " << date << "; VTK " << vtkVersion::GetVTKVersion()
    << ", vtkSMPTools backend STDThread.";
  return s.str();
}

} // namespace digbench
