// SPDX-License-Identifier: BSD-3-Clause
// Fuzz test of dig's mesh readers and the whole chain (issue 13): thousands of randomly
// corrupted files, made from the shipped meshes written in every format dig reads, by
// truncating, flipping bytes, putting hostile numbers (out-of-range ids, huge counts, NaN) in
// place of numbers, and repeating or dropping chunks. Each case is read with dig::ReadMesh and,
// when that succeeds, run through dig::Chain at a low resolution. The test asserts that no case
// crashes or hangs (a signal handler and a watchdog name the case and keep its file) and that
// each gives either a clear error or a result.
//
//   TestFuzzMeshes [--seed S] [--cases N] [--seconds T] [--keep DIR]
// Seeded: the same seed runs the same cases. It stops after N cases or T seconds, whichever
// comes first, but not before --minimum-cases ran; it fails when those take more than 4 T.
#include "digChain.h"
#include "digMeshReader.h"
#include "digMessages.h"
#include "digTestMeshes.h"

#include <vtkAlgorithm.h>
#include <vtkPolyData.h>
#include <vtkQuadricDecimation.h>
#include <vtkTable.h>
#include <vtkTriangleFilter.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <unistd.h>
#include <vector>

#if defined(__SANITIZE_ADDRESS__)
#define DIG_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define DIG_UNDER_ASAN 1
#endif
#endif

namespace
{
// What the signal handlers print: the case being run (plain buffers, no allocation there).
char CurrentCase[1024] = "no case yet";

void OnFatalSignal(int signal)
{
  const char* what = signal == SIGALRM ? "FAIL: HANG (watchdog) in " : "FAIL: CRASH (signal) in ";
  if (write(STDERR_FILENO, what, std::strlen(what)) < 0 ||
    write(STDERR_FILENO, CurrentCase, std::strlen(CurrentCase)) < 0 ||
    write(STDERR_FILENO, "\n", 1) < 0)
  {
    // nothing more can be done in a signal handler
  }
  std::signal(signal == SIGALRM ? SIGABRT : signal, SIG_DFL);
  std::raise(signal == SIGALRM ? SIGABRT : signal);
}

std::string Extension(const std::string& path)
{
  return path.substr(path.find_last_of('.'));
}

/// A file of the seed corpus.
struct Seed
{
  std::string Name; ///< e.g. "mug-binary.ply"
  std::string Extension;
  std::string Bytes;
};

/// Numbers that break readers: ids past the end or negative, counts that no file holds,
/// integer limits, NaN and infinity, and words where numbers belong.
const char* const HostileNumbers[] = { "-1", "0", "1", "3", "4", "7", "8", "20", "21", "255", "256",
  "65535", "65536", "2147483647", "2147483648", "-2147483648", "4294967295", "4294967296",
  "9223372036854775807", "99999999999999999999", "1e12", "-1e300", "1e308", "nan", "inf", "-inf",
  "0x10", "1.5", "-0", "", "abc", "3 3", "999999999" };

const std::uint32_t HostileWords[] = { 0u, 1u, 3u, 0x7FFFFFFFu, 0x80000000u, 0xFFFFFFFFu,
  0x7FC00000u /* NaN */, 0x7F800000u /* inf */, 0xFF800000u, 1000000u, 0x00010000u, 21u };

class Mutator
{
public:
  explicit Mutator(std::uint64_t seed)
    : Engine(seed)
  {
  }

  /// Applies 1 to 3 random corruptions to `bytes`; `description` says which.
  void Mutate(std::string& bytes, std::string& description)
  {
    const int count = 1 + int(this->Below(3));
    for (int m = 0; m < count; ++m)
    {
      switch (this->Below(10))
      {
        case 0:
        case 1:
          this->Truncate(bytes, description);
          break;
        case 2:
        case 3:
          this->FlipBytes(bytes, description);
          break;
        case 4:
        case 5:
        case 6:
          this->HostileNumber(bytes, description);
          break;
        case 7:
          this->HostileWord(bytes, description);
          break;
        case 8:
          this->RepeatChunk(bytes, description);
          break;
        default:
          this->DropChunk(bytes, description);
          break;
      }
    }
  }

  std::uint64_t Below(std::uint64_t n) { return n == 0 ? 0 : this->Engine() % n; }

private:
  void Truncate(std::string& bytes, std::string& description)
  {
    const std::size_t size = std::size_t(this->Below(bytes.size() + 1));
    description += " truncate@" + std::to_string(size);
    bytes.resize(size);
  }
  void FlipBytes(std::string& bytes, std::string& description)
  {
    if (bytes.empty())
    {
      return;
    }
    const int flips = 1 + int(this->Below(8));
    description += " flip" + std::to_string(flips);
    for (int f = 0; f < flips; ++f)
    {
      const std::size_t at = std::size_t(this->Below(bytes.size()));
      bytes[at] = char(this->Below(256));
      description += "@" + std::to_string(at);
    }
  }
  /// Replaces a run of digits (an integer or a number's part) with a hostile value.
  void HostileNumber(std::string& bytes, std::string& description)
  {
    std::vector<std::pair<std::size_t, std::size_t>> runs;
    for (std::size_t i = 0; i < bytes.size();)
    {
      const auto isNumber = [&](std::size_t k) {
        const char c = bytes[k];
        return (c >= '0' && c <= '9') || c == '-' || c == '.' || c == 'e' || c == '+';
      };
      if (bytes[i] >= '0' && bytes[i] <= '9')
      {
        std::size_t start = i;
        while (start > 0 && isNumber(start - 1))
        {
          --start;
        }
        std::size_t end = i;
        while (end < bytes.size() && isNumber(end))
        {
          ++end;
        }
        runs.emplace_back(start, end - start);
        i = end;
      }
      else
      {
        ++i;
      }
    }
    if (runs.empty())
    {
      return;
    }
    const auto run = runs[std::size_t(this->Below(runs.size()))];
    const char* value =
      HostileNumbers[this->Below(sizeof(HostileNumbers) / sizeof(*HostileNumbers))];
    description += " number@" + std::to_string(run.first) + "=" + value;
    bytes.replace(run.first, run.second, value);
  }
  /// Overwrites an aligned 4-byte word (binary counts, ids, coordinates).
  void HostileWord(std::string& bytes, std::string& description)
  {
    if (bytes.size() < 4)
    {
      return;
    }
    const std::size_t at = std::size_t(this->Below(bytes.size() / 4)) * 4;
    const std::uint32_t word =
      HostileWords[this->Below(sizeof(HostileWords) / sizeof(*HostileWords))];
    std::memcpy(&bytes[at], &word, 4);
    description += " word@" + std::to_string(at) + "=" + std::to_string(word);
  }
  void RepeatChunk(std::string& bytes, std::string& description)
  {
    if (bytes.empty())
    {
      return;
    }
    const std::size_t at = std::size_t(this->Below(bytes.size()));
    const std::size_t length = std::min<std::size_t>(1 + this->Below(64), bytes.size() - at);
    const std::size_t to = std::size_t(this->Below(bytes.size() + 1));
    description +=
      " repeat@" + std::to_string(at) + "+" + std::to_string(length) + "->" + std::to_string(to);
    bytes.insert(to, bytes.substr(at, length));
  }
  void DropChunk(std::string& bytes, std::string& description)
  {
    if (bytes.empty())
    {
      return;
    }
    const std::size_t at = std::size_t(this->Below(bytes.size()));
    const std::size_t length = std::min<std::size_t>(1 + this->Below(64), bytes.size() - at);
    description += " drop@" + std::to_string(at) + "+" + std::to_string(length);
    bytes.erase(at, length);
  }

  std::mt19937_64 Engine;
};

struct Tally
{
  int Cases = 0;
  int ReadErrors = 0;
  std::map<std::string, int> StageErrors;
  std::map<int, int> Verdicts; // ChainVerdict::Status
  std::set<std::string> SampleErrors;
};

std::string Option(int argc, char** argv, const char* name, const std::string& fallback)
{
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::strcmp(argv[i], name) == 0)
    {
      return argv[i + 1];
    }
  }
  return fallback;
}
} // namespace

int main(int argc, char** argv)
{
  const std::uint64_t seed = std::stoull(Option(argc, argv, "--seed", "20261215"));
  const int maximumCases = std::stoi(Option(argc, argv, "--cases", "6000"));
  const int minimumCases = std::stoi(Option(argc, argv, "--minimum-cases", "2000"));
  const double seconds = std::stod(Option(argc, argv, "--seconds", "45"));
  const std::string work =
    Option(argc, argv, "--keep", "/tmp/dig-fuzz-" + std::to_string(getpid()));
  std::system(("mkdir -p '" + work + "'").c_str());

  for (int signal : { SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGALRM })
  {
    std::signal(signal, OnFatalSignal);
  }
#ifndef DIG_UNDER_ASAN
  // A corrupted count must not take the machine's memory: 4 GiB of address space at most.
  const rlimit limit = { rlim_t(4) << 30, rlim_t(4) << 30 };
  setrlimit(RLIMIT_AS, &limit);
#endif
  dig::ScopedMessageCapture capture; // every VTK message is collected, none printed
  dig::MessageCollector* messages = capture.Collector();

  // The seed corpus: the shipped meshes (the mug decimated to about 2000 triangles, so that a
  // case takes milliseconds) in every format dig reads.
  std::vector<Seed> corpus;
  for (const char* name : { "icosahedron.vtp", "torus.stl", "mug.vtp" })
  {
    std::string error;
    vtkSmartPointer<vtkPolyData> mesh = dig::ReadMesh(digtest::DataPath(name), error);
    if (!mesh)
    {
      std::fprintf(stderr, "FAIL: cannot read the shipped %s: %s\n", name, error.c_str());
      return 1;
    }
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputData(mesh);
    vtkNew<vtkQuadricDecimation> decimate;
    decimate->SetInputConnection(triangles->GetOutputPort());
    decimate->SetTargetReduction(std::strcmp(name, "mug.vtp") == 0 ? 0.955 : 0.0);
    decimate->Update();
    const std::string stem = std::string(name).substr(0, std::string(name).find('.'));
    for (const std::string& path :
      digtest::WriteMeshFiles(decimate->GetOutput(), work + "/seed-" + stem))
    {
      if (std::getenv("DIG_FUZZ_ONLY") &&
        path.find(std::getenv("DIG_FUZZ_ONLY")) == std::string::npos)
      {
        continue;
      }
      corpus.push_back(
        { path.substr(path.find_last_of('/') + 1), Extension(path), digtest::ReadFileBytes(path) });
    }
  }

  Mutator mutator(seed);
  std::map<std::string, Tally> tallies; // by extension
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&]() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  // The time limit ends the run once the minimum is reached: a loaded machine takes longer for
  // the same cases, and fewer cases would test less. Only four times the limit without reaching
  // the minimum is a failure (a case that takes seconds is a defect of its own).
  int cases = 0, failures = 0;
  for (; cases < maximumCases && (elapsed() < seconds || cases < minimumCases) &&
       elapsed() < 4 * seconds;
       ++cases)
  {
    const Seed& source = corpus[std::size_t(mutator.Below(corpus.size()))];
    std::string bytes = source.Bytes;
    std::string description;
    mutator.Mutate(bytes, description);
    const std::string path = work + "/case" + source.Extension;
    digtest::WriteFileBytes(path, bytes);
    std::snprintf(CurrentCase, sizeof(CurrentCase),
      "case %d (seed %llu) from %s:%s; the file is %s", cases, (unsigned long long)seed,
      source.Name.c_str(), description.c_str(), path.c_str());
    Tally& tally = tallies[source.Extension];
    ++tally.Cases;
    alarm(30);

    std::string error;
    vtkSmartPointer<vtkPolyData> mesh = dig::ReadMesh(path, error);
    if (!mesh)
    {
      ++tally.ReadErrors;
      // A clear error: said, in one line, without VTK's file-and-line wrapping.
      if (error.empty() || error.find('\n') != std::string::npos ||
        error.find("ERROR: In") != std::string::npos)
      {
        std::fprintf(stderr, "FAIL: unclear read error in %s: '%s'\n", CurrentCase, error.c_str());
        ++failures;
      }
      if (tally.SampleErrors.size() < 4)
      {
        tally.SampleErrors.insert(error.substr(0, 160));
      }
      alarm(0);
      continue;
    }

    dig::ChainSettings settings;
    settings.Resolution = 8 + 4 * int(mutator.Below(3));
    settings.Tau = 1 + int(mutator.Below(4));
    settings.VoxelList = mutator.Below(2) == 1;
    settings.MemoryLimit = 256;
    dig::Chain chain(mesh, settings);
    bool completed = true;
    for (const dig::Chain::Stage& stage : chain.Stages())
    {
      const std::size_t before = messages->Errors.size();
      stage.Algorithm->Update();
      if (dig::Chain::Failed(stage) || messages->Errors.size() > before)
      {
        completed = false;
        ++tally.StageErrors[stage.Name];
        // A clear error: the failing stage said why, in its own name.
        const bool said = messages->Errors.size() > before &&
          messages->Errors[before].find(std::string(stage.Name).substr(0, 8)) == 0;
        if (!said)
        {
          std::fprintf(stderr, "FAIL: %s failed without a message of its own in %s (%s)\n",
            stage.Name, CurrentCase,
            messages->Errors.size() > before ? messages->Errors[before].c_str() : "no error");
          ++failures;
        }
        else if (tally.SampleErrors.size() < 4)
        {
          tally.SampleErrors.insert(messages->Errors[before].substr(0, 160));
        }
        if (std::getenv("DIG_FUZZ_VERBOSE"))
        {
          std::printf("%s: %s\n", CurrentCase,
            messages->Errors.size() > before ? messages->Errors[before].c_str() : "");
        }
        break;
      }
    }
    if (completed)
    {
      vtkTable* table = chain.Topology();
      const dig::ChainVerdict verdict = dig::JudgeChain(table, chain.Voxels());
      ++tally.Verdicts[int(verdict.Result)];
      if (table->GetNumberOfRows() != 1 ||
        (verdict.Result != dig::ChainVerdict::Verified && verdict.Reasons.empty()))
      {
        std::fprintf(stderr, "FAIL: a result without its table row or reason in %s\n", CurrentCase);
        ++failures;
      }
    }
    messages->Errors.clear();
    messages->Warnings.clear();
    alarm(0);
  }

  std::printf("seed %llu: %d cases in %.1f s (%.1f ms each)\n", (unsigned long long)seed, cases,
    elapsed(), 1000.0 * elapsed() / std::max(cases, 1));
  std::printf("%-6s %6s %11s %40s %9s %9s %9s\n", "format", "cases", "read error", "stage error",
    "verified", "disagrees", "unknown");
  for (const auto& entry : tallies)
  {
    const Tally& t = entry.second;
    std::ostringstream stages;
    for (const auto& stage : t.StageErrors)
    {
      stages << (stages.tellp() > 0 ? " " : "") << stage.first << ":" << stage.second;
    }
    auto verdicts = [&t](int status) {
      const auto found = t.Verdicts.find(status);
      return found == t.Verdicts.end() ? 0 : found->second;
    };
    std::printf("%-6s %6d %11d %40s %9d %9d %9d\n", entry.first.c_str(), t.Cases, t.ReadErrors,
      stages.str().c_str(), verdicts(dig::ChainVerdict::Verified),
      verdicts(dig::ChainVerdict::Disagrees), verdicts(dig::ChainVerdict::Unknown));
    for (const std::string& sample : t.SampleErrors)
    {
      std::printf("         e.g. %s\n", sample.c_str());
    }
  }
  if (cases < minimumCases)
  {
    std::fprintf(stderr, "FAIL: only %d cases in %.0f s (at least %d wanted)\n", cases, elapsed(),
      minimumCases);
    return 1;
  }
  if (failures > 0)
  {
    std::fprintf(stderr, "FAIL: %d cases without a clear error or a result\n", failures);
    return 1;
  }
  std::system(("rm -rf '" + work + "'").c_str());
  return 0;
}
