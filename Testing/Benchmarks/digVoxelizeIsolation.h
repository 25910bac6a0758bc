// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digVoxelizeIsolation.h
 * @brief BenchmarkVoxelize's process isolation (each configuration in a forked child, its
 * result passed back as text) and its raw results (the same text in a file, so that a long
 * benchmark can be split into invocations and reported at once).
 */
#ifndef digVoxelizeIsolation_h
#define digVoxelizeIsolation_h

#include "digVoxelizeBenchmark.h"

#include <functional>
#include <string>
#include <vector>

namespace digbench::voxelize
{

std::string Serialize(const JobResult& r);
JobResult Deserialize(const std::string& text);

/// Runs `job` in a forked child (or in this process with --no-fork) and returns its result.
JobResult RunIsolated(const Options& options, const std::function<JobResult()>& job);

/// Raw results: one block per case, each job as Serialize() writes it.
void SaveCases(const std::vector<CaseResult>& cases, const std::string& path);
std::vector<CaseResult> LoadCases(const std::string& path);

} // namespace digbench::voxelize

#endif
