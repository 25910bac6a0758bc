// SPDX-License-Identifier: BSD-3-Clause
/// @file digBenchmarkSupport.h
/// @brief What the benchmark programs share: wall and CPU clocks, the load average, medians.
#ifndef digBenchmarkSupport_h
#define digBenchmarkSupport_h

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

namespace digbench
{
using Clock = std::chrono::steady_clock;

inline double Seconds(Clock::time_point a, Clock::time_point b)
{
  return std::chrono::duration<double>(b - a).count();
}

/// CPU time of the process, all threads.
inline double CpuSeconds()
{
  return double(std::clock()) / CLOCKS_PER_SEC;
}

/// "1.00 0.75 0.50": the 1, 5 and 15 minute load averages (the machine may be shared).
inline std::string LoadAverage()
{
  double load[3] = { -1, -1, -1 };
#if defined(__linux__) || defined(__APPLE__)
  if (getloadavg(load, 3) != 3)
  {
    return "n/a";
  }
#endif
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.2f %.2f %.2f", load[0], load[1], load[2]);
  return buffer;
}

/// The median of a non-empty list.
inline double Median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}
} // namespace digbench

#endif
