// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digBenchmarkSupport.h
 * @brief What the benchmark programs share: wall and CPU time, peak memory of a process,
 * process isolation (a forked child per configuration), the generated meshes, and the machine.
 */
#ifndef digBenchmarkSupport_h
#define digBenchmarkSupport_h

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <chrono>
#include <functional>
#include <string>
#include <vector>

namespace digbench
{

using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point a, Clock::time_point b);
/// The median, or NaN for no values.
double Median(std::vector<double> values);

/// A field of /proc/self/status in MiB (VmHWM, VmRSS, ...), NaN when absent.
double StatusMiB(const char* field);
double PeakMiB();
double ResidentMiB();
/// Resets VmHWM to the current resident size; false when the kernel refuses.
bool ResetPeak();
/// CPU time of the process (all threads) and its minor page faults so far.
struct ProcessUsage
{
  double Cpu = 0.0;
  double MinorFaults = 0.0;
  static ProcessUsage Now();
};

/// The generated benchmark meshes: "sphere-100k", "torus-1M", ... (about that many triangles).
struct MeshSpec
{
  std::string Name;
  bool Torus = false;
  long long Triangles = 0; ///< requested
};
MeshSpec ParseMesh(const std::string& name);
vtkSmartPointer<vtkPolyData> MakeMesh(const MeshSpec& spec);
/// The comma-separated parts of `text`.
std::vector<std::string> Split(const std::string& text);

/**
 * Runs `job` in a forked child (killed after `timeout` seconds when positive) and returns the
 * text it returned; on a crash, a signal or a time-out the text is empty and `failure` says
 * what happened. The child inherits everything (the generated mesh) and exits without teardown.
 */
std::string RunIsolated(
  double timeout, const std::function<std::string()>& job, std::string& failure);

/// vtkSMPTools on the STDThread backend with `threads` threads.
void UseThreads(int threads);

/// The first line of `path` that starts with `prefix`, after its colon ("unknown" if none).
std::string ReadFirstLine(const std::string& path, const std::string& prefix);
/// "1.23 0.98 0.75" from /proc/loadavg.
std::string LoadAverage();
/// One sentence: cores, CPU model, RAM, date, VTK version, SMP backend.
std::string MachineText();

} // namespace digbench

#endif
