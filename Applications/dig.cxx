// SPDX-License-Identifier: BSD-3-Clause
// dig <mesh> [--resolution N | --resolution auto [--maximum-resolution M] | --scale-factor XI]
//     [--padding P] [--tau T] [--seed x,y,z] [--memory-limit MIB] [--voxel-list] [--timings]
//     [--output DIR]
// dig <volume> [--threshold LO,HI | --label V] [--target-spacing H] [--array NAME]
//     [--padding P] [--tau T] [--seed x,y,z] [--memory-limit MIB] [--voxel-list] [--timings]
//     [--output DIR]
// dig --help (or -h)
// Runs the whole chain NaiveVoxelize -> GracefulRepair -> GeodesicBFS -> DIGExtract on a mesh
// file (.vtp .vtk .vtu .stl .obj .ply .off, any case), or ObjectSurface -> GeodesicBFS ->
// DIGExtract on a volume (.vti .mha .mhd .nrrd .nhdr .nii .nii.gz; digVolumeInput.h), writes
// the outputs and prints the topology table. Each option once:
//   --resolution N        voxels along the longest bounding-box side (default 128); "auto": the
//                         smallest that keeps the mesh's topology, up to --maximum-resolution M
//                         (default 1024)
//   --scale-factor XI     voxels per world unit instead of a resolution
//   --padding P           empty voxels around the surface (default 2)
//   --tau T               spacing of the DIG levels, in voxels (default 5)
//   --seed x,y,z          the geodesic seed, a world point (default: the first voxel)
//   --memory-limit MIB    refuse an input whose voxels would need more memory (default 4096)
//   --voxel-list          voxels.vtp (one point per voxel) instead of the image voxels.vti
//   --timings             each stage's seconds on stdout
//   --output DIR          the folder of voxels.vti, digs.vtp, levelgraph.vtp, handleloops.vtp
//                         (default .)
//   --threshold LO,HI     volumes: the object is the values in [LO, HI] (default >= 0.5)
//   --label V             volumes: the object is the values equal to V
//   --target-spacing H    volumes: resample to this voxel size (default the smallest spacing)
//   --array NAME          volumes: the array to read (default the active scalars)
// The ranges of the numbers are the filters' own (vtkNaiveVoxelize, vtkDIGExtract).
//
// Exit status (scripts read the topology's worth from it):
//   0  the topology was verified: the DIGs' genus agrees with the voxel set's Betti numbers,
//      which are the mesh's own
//   1  an error: the mesh could not be read or is invalid, a stage failed (no memory, bad
//      input), or an output could not be written (the earlier outputs are then left as they were)
//   2  a usage error: an unknown option, a value that is not a number or is out of range
//   3  the topology disagrees: two independent readings differ (the reason is on stderr)
//   4  the topology is unknown: it could not be checked (open or non-manifold mesh, no level
//      at this tau; the reason is on stderr)
// Errors and warnings go to stderr, each once; the chain stops at the first error.
#include "digChain.h"
#include "digMeshReader.h"
#include "digMessages.h"
#include "digNames.h"
#include "digVolumeInput.h"

#include "vtkDIGExtract.h"
#include "vtkNaiveVoxelize.h"

#include <vtkAbstractArray.h>
#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkDataSet.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>
#include <vtkTable.h>
#include <vtkVariant.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLWriter.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <iostream>
#include <memory>
#include <set>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace
{
const char* const UsageText =
  "usage: dig <mesh> [--resolution N | --resolution auto [--maximum-resolution M] |\n"
  "           --scale-factor XI] [--padding P] [--tau T] [--seed x,y,z] [--memory-limit MIB]\n"
  "           [--voxel-list] [--timings] [--output DIR]\n"
  "       dig <volume> [--threshold LO,HI | --label V] [--target-spacing H] [--array NAME]\n"
  "           [--tau T] [--seed x,y,z] [--memory-limit MIB] [--voxel-list] [--timings]\n"
  "           [--output DIR]\n"
  "Reads the mesh (.vtp .vtk .vtu .stl .obj .ply .off, in any case; a .vtu or a legacy .vtk\n"
  "unstructured grid gives its boundary surface), voxelizes it (naive model, default resolution\n"
  "128; auto: the smallest at which the repaired voxels keep the mesh's topology, searched up\n"
  "to M, default 1024), adds the Steiner voxels of the graceful repair (jump and topology\n"
  "voxels), measures geodesic distance from the\n"
  "seed (world point; default: the first voxel), extracts the DIGs every T voxels (default 5),\n"
  "writes voxels.vti (voxels.vtp with --voxel-list, the sparse representation for large\n"
  "resolutions), digs.vtp, levelgraph.vtp and handleloops.vtp (one closed path per handle) to\n"
  "DIR (default: .; it must exist) and prints the\n"
  "topology read from the DIGs beside the voxel set's Betti numbers. The outputs are written\n"
  "under temporary names and renamed only when all are complete, so DIR never mixes two runs.\n"
  "--memory-limit (MiB, default 4096) refuses, before it starts, a mesh whose voxels would need\n"
  "more memory in the whole chain, and a volume whose arrays would need more to be read.\n"
  "Progress goes to stderr (one line rewritten in place on a terminal), with errors and\n"
  "warnings; the chain stops at the first error.\n"
  "Exit status: 0 topology verified; 1 error (unreadable or invalid mesh, a failed stage, a\n"
  "failed write); 2 usage error; 3 topology disagrees; 4 topology unknown (open or\n"
  "non-manifold mesh, no level at this tau). For 3 and 4 the reason is on stderr.\n";

struct UsageError
{
  std::string Message;
};

struct Options
{
  std::string Input;
  std::string OutputDir = ".";
  dig::ChainSettings Chain;
  bool Timings = false;
  bool Help = false;
};

std::string Quoted(const std::string& text)
{
  return "'" + text + "'";
}

long long ParseInteger(
  const std::string& option, const std::string& text, long long minimum, long long maximum)
{
  long long value = 0;
  const char* end = text.data() + text.size();
  const auto result = std::from_chars(text.data(), end, value);
  if (text.empty() || result.ptr != end || result.ec == std::errc::invalid_argument)
  {
    throw UsageError{ option + " takes an integer in " + std::to_string(minimum) + " .. " +
      std::to_string(maximum) + " (got " + Quoted(text) + ")" };
  }
  if (result.ec == std::errc::result_out_of_range || value < minimum || value > maximum)
  {
    throw UsageError{ option + " must be in " + std::to_string(minimum) + " .. " +
      std::to_string(maximum) + " (got " + text + ")" };
  }
  return value;
}

bool ParseFinite(const std::string& text, double& value)
{
  const char* end = text.data() + text.size();
  const auto result = std::from_chars(text.data(), end, value);
  return !text.empty() && result.ptr == end && result.ec == std::errc() && std::isfinite(value);
}

std::string FormatNumber(double value)
{
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%g", value);
  return buffer;
}

double ParseReal(const std::string& option, const std::string& text, double minimum, double maximum)
{
  double value = 0.0;
  if (!ParseFinite(text, value))
  {
    throw UsageError{ option + " takes a finite number in " + FormatNumber(minimum) + " .. " +
      FormatNumber(maximum) + " (got " + Quoted(text) + ")" };
  }
  if (value < minimum || value > maximum)
  {
    throw UsageError{ option + " must be in " + FormatNumber(minimum) + " .. " +
      FormatNumber(maximum) + " (got " + text + ")" };
  }
  return value;
}

std::array<double, 3> ParseSeed(const std::string& text)
{
  std::vector<std::string> parts(1);
  for (char c : text)
  {
    if (c == ',')
    {
      parts.emplace_back();
    }
    else
    {
      parts.back() += c;
    }
  }
  if (parts.size() != 3)
  {
    throw UsageError{ "--seed takes exactly three numbers x,y,z (got " + Quoted(text) + ")" };
  }
  std::array<double, 3> seed;
  for (std::size_t a = 0; a < 3; ++a)
  {
    double value;
    const char* end = parts[a].data() + parts[a].size();
    const auto result = std::from_chars(parts[a].data(), end, value);
    if (parts[a].empty() || result.ptr != end || result.ec != std::errc())
    {
      throw UsageError{ "--seed takes three numbers x,y,z (got " + Quoted(text) + ")" };
    }
    if (!std::isfinite(value))
    {
      throw UsageError{ "--seed has a NaN or infinite coordinate (got " + Quoted(text) +
        "): give a point on the surface" };
    }
    seed[a] = value;
  }
  return seed;
}

/// One command-line word `arg` (an option, with `value()` reading the next word, or the input).
/// The ranges are the filters' own.
void ParseArgument(const std::string& arg, const std::function<std::string()>& value,
  vtkNaiveVoxelize* voxelize, vtkDIGExtract* extract, Options& options)
{
  if (arg == "--resolution")
  {
    const std::string text = value();
    if (text == "auto")
    {
      options.Chain.AutomaticResolution = true;
    }
    else
    {
      options.Chain.Resolution = int(ParseInteger(
        arg, text, voxelize->GetResolutionMinValue(), voxelize->GetResolutionMaxValue()));
    }
  }
  else if (arg == "--maximum-resolution")
  {
    options.Chain.MaximumResolution = int(ParseInteger(arg, value(),
      voxelize->GetMaximumResolutionMinValue(), voxelize->GetMaximumResolutionMaxValue()));
  }
  else if (arg == "--scale-factor")
  {
    options.Chain.ScaleFactor = ParseReal(
      arg, value(), voxelize->GetScaleFactorMinValue(), voxelize->GetScaleFactorMaxValue());
  }
  else if (arg == "--padding")
  {
    options.Chain.Padding = int(
      ParseInteger(arg, value(), voxelize->GetPaddingMinValue(), voxelize->GetPaddingMaxValue()));
  }
  else if (arg == "--tau")
  {
    options.Chain.Tau =
      int(ParseInteger(arg, value(), extract->GetTauMinValue(), extract->GetTauMaxValue()));
  }
  else if (arg == "--memory-limit")
  {
    options.Chain.MemoryLimit = ParseReal(
      arg, value(), voxelize->GetMemoryLimitMinValue(), voxelize->GetMemoryLimitMaxValue());
  }
  else if (arg == "--seed")
  {
    options.Chain.Seed = ParseSeed(value());
    options.Chain.HasSeed = true;
  }
  else if (arg == "--voxel-list")
  {
    options.Chain.VoxelList = true;
  }
  else if (arg == "--timings")
  {
    options.Timings = true;
  }
  else if (arg == "--output")
  {
    options.OutputDir = value();
    if (options.OutputDir.empty() || options.OutputDir.rfind("--", 0) == 0)
    {
      throw UsageError{ "--output needs a folder (got " +
        (options.OutputDir.empty() ? std::string("an empty name")
                                   : "the option " + options.OutputDir) +
        ")" };
    }
  }
  else if (digvolume::IsVolumeOption(arg))
  {
    std::string error;
    if (!digvolume::ParseVolumeOption(arg, value(), options.Chain.Volume, error))
    {
      throw UsageError{ error };
    }
  }
  else if (arg.size() > 1 && arg[0] == '-')
  {
    throw UsageError{ "unknown option " + arg };
  }
  else if (!options.Input.empty())
  {
    throw UsageError{ "one mesh at a time (got " + options.Input + " and " + arg + ")" };
  }
  else
  {
    options.Input = arg;
  }
}

/// The options that exclude each other, or that do not fit the kind of input.
void CheckOptionCombinations(const Options& options, const std::set<std::string>& seen)
{
  if (seen.count("--resolution") && seen.count("--scale-factor"))
  {
    throw UsageError{ "--resolution and --scale-factor exclude each other: give one" };
  }
  if (seen.count("--maximum-resolution") && !options.Chain.AutomaticResolution)
  {
    throw UsageError{ "--maximum-resolution bounds --resolution auto only" };
  }
  if (options.Input.empty())
  {
    throw UsageError{ "no mesh given" };
  }
  const bool volume = digvolume::IsVolumeFile(options.Input);
  for (const char* option : { "--threshold", "--label", "--target-spacing", "--array" })
  {
    if (seen.count(option) && !volume)
    {
      throw UsageError{ std::string(option) + " selects the object of a volume; " + options.Input +
        " is a mesh" };
    }
  }
  if (volume)
  {
    for (const char* option : { "--resolution", "--scale-factor", "--maximum-resolution" })
    {
      if (seen.count(option))
      {
        throw UsageError{ std::string(option) +
          " sizes a mesh's lattice; a volume's is its own "
          "(--target-spacing resamples it)" };
      }
    }
  }
  if (!volume && !dig::IsMeshExtension(options.Input))
  {
    const std::size_t dot = options.Input.find_last_of('.');
    const std::size_t slash = options.Input.find_last_of('/');
    const bool hasExtension =
      dot != std::string::npos && (slash == std::string::npos || dot > slash);
    throw UsageError{ "cannot read " + options.Input + ": " +
      (hasExtension ? "unknown extension '" + options.Input.substr(dot) + "'"
                    : std::string("no extension")) +
      " (accepted, in any case: " + dig::AcceptedMeshExtensions() +
      ", and the volumes .vti .mha .mhd .nrrd .nhdr .nii .nii.gz)" };
  }
}

Options ParseOptions(int argc, char* argv[])
{
  Options options;
  vtkNew<vtkNaiveVoxelize> voxelize; // the ranges are the filters' own
  vtkNew<vtkDIGExtract> extract;
  std::set<std::string> seen;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h")
    {
      options.Help = true;
      return options;
    }
    if (arg.size() > 1 && arg[0] == '-')
    {
      if (!seen.insert(arg).second)
      {
        throw UsageError{ arg + " is given twice" };
      }
    }
    auto value = [&]() -> std::string {
      if (i + 1 >= argc)
      {
        throw UsageError{ arg + " needs a value" };
      }
      return argv[++i];
    };
    ParseArgument(arg, value, voxelize, extract, options);
  }
  CheckOptionCombinations(options, seen);
  return options;
}

/// The filters' messages speak of their properties; dig's users set options.
std::string InDigTerms(std::string message)
{
  const std::pair<const char*, const char*> terms[] = { { "SizingMode Automatic",
                                                          "--resolution auto" },
    { "MaximumResolution", "--maximum-resolution" }, { "MemoryLimit", "--memory-limit" },
    { "ScaleFactor", "--scale-factor" }, { "Resolution", "--resolution" },
    { "Padding", "--padding" }, { "Tau", "--tau" }, { "(OutputType)", "(--voxel-list)" },
    { "SeedTolerance", "the seed tolerance" } };
  auto isWord = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (const auto& term : terms)
  {
    const std::string from = term.first;
    std::size_t at = 0;
    while ((at = message.find(from, at)) != std::string::npos)
    {
      const bool wordStart = at == 0 || !isWord(message[at - 1]) || !isWord(from.front());
      const bool wordEnd = at + from.size() >= message.size() ||
        !isWord(message[at + from.size()]) || !isWord(from.back());
      if (wordStart && wordEnd)
      {
        message.replace(at, from.size(), term.second);
        at += std::strlen(term.second);
      }
      else
      {
        at += from.size();
      }
    }
  }
  return message;
}

// Progress of the stage being updated, on stderr so that it never mixes with the table on
// stdout. On a terminal one line per stage is rewritten in place ('\r'); otherwise (a log, a
// pipe) a few plain lines per stage: its start, each quarter reached and its end.
struct ProgressLine
{
  bool Terminal = isatty(STDERR_FILENO) != 0;
  const char* Stage = "";
  std::chrono::steady_clock::time_point Start;
  int Shown = -1; // last percent written (terminal) or last quarter written (plain lines)
  double Base = 0.0, Span = 1.0; // a part of the stage reports progress (writing: one file)

  double Elapsed() const
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - this->Start).count();
  }
  void Write(const char* state, bool last) const
  {
    std::fprintf(stderr, this->Terminal ? "\r%-22s %4s %8.2f s%s" : "dig: %-22s %4s %8.2f s%s",
      this->Stage, state, this->Elapsed(), last || !this->Terminal ? "\n" : "");
    std::fflush(stderr);
  }
  void Write(int percent, bool last) const
  {
    const std::string state = std::to_string(percent) + "%";
    this->Write(state.c_str(), last);
  }
  void Begin(const char* stage)
  {
    this->Stage = stage;
    this->Start = std::chrono::steady_clock::now();
    this->Shown = 0;
    this->Base = 0.0;
    this->Span = 1.0;
    this->Write(0, false);
  }
  void Update(double progress)
  {
    progress = this->Base + this->Span * progress;
    const int percent = std::min(99, std::max(0, int(progress * 100.0))); // 100 is End's
    const int shown = this->Terminal ? percent : percent / 25;
    if (shown > this->Shown)
    {
      this->Shown = shown;
      this->Write(percent, false);
    }
  }
  void End() const { this->Write(100, true); }
  void Fail() const { this->Write("fail", true); }
};

void OnProgress(vtkObject*, unsigned long, void* clientData, void* callData)
{
  static_cast<ProgressLine*>(clientData)->Update(*static_cast<double*>(callData));
}

void PrintRow(vtkTable* table)
{
  for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
  {
    vtkAbstractArray* column = table->GetColumn(c);
    std::printf("  %-22s %s\n", column->GetName(), column->GetVariantValue(0).ToString().c_str());
  }
}

/// Prints the messages of a stage that arrived since `first`, each once; returns the errors'
/// count.
std::size_t ReportMessages(
  const dig::MessageCollector* messages, std::size_t firstError, std::size_t firstWarning)
{
  std::set<std::string> said;
  for (std::size_t i = firstWarning; i < messages->Warnings.size(); ++i)
  {
    if (said.insert(messages->Warnings[i]).second)
    {
      std::fprintf(stderr, "dig: warning: %s\n", InDigTerms(messages->Warnings[i]).c_str());
    }
  }
  for (std::size_t i = firstError; i < messages->Errors.size(); ++i)
  {
    if (said.insert(messages->Errors[i]).second)
    {
      std::fprintf(stderr, "dig: error: %s\n", InDigTerms(messages->Errors[i]).c_str());
    }
  }
  return messages->Errors.size() - firstError;
}

/// One output file: written under a temporary name beside its final one.
struct OutputFile
{
  std::string Name;
  vtkSmartPointer<vtkXMLWriter> Writer;
  std::string Path, Temporary;
};

bool IsDirectory(const std::string& path)
{
  struct stat info;
  return stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode);
}

/// Writes every output under a temporary name in `dir`, then renames them all; on any failure
/// removes the temporary files and leaves the folder as it was. A file of the other voxel
/// representation (voxels.vti beside a new voxels.vtp, or the reverse) is removed after.
bool WriteOutputs(std::vector<OutputFile>& files, const std::string& dir, const std::string& stale,
  ProgressLine& progress, std::string& error)
{
  const std::string pid = std::to_string(getpid());
  auto removeTemporaries = [&files]() {
    for (const OutputFile& file : files)
    {
      std::remove(file.Temporary.c_str());
    }
  };
  for (std::size_t i = 0; i < files.size(); ++i)
  {
    OutputFile& file = files[i];
    file.Path = dir + "/" + file.Name;
    file.Temporary = dir + "/." + file.Name + ".dig-" + pid + ".tmp";
    progress.Base = double(i) / double(files.size());
    progress.Span = 1.0 / double(files.size());
    // Inline binary: Debian 12's expat makes VTK 9.2 unable to read appended-mode files back.
    file.Writer->SetDataModeToBinary();
    // LZ4: several times faster than the default zlib on the large voxel lists, read by every
    // VTK and ParaView since 8.1.
    file.Writer->SetCompressorTypeToLZ4();
    file.Writer->SetFileName(file.Temporary.c_str());
    errno = 0;
    const int written = file.Writer->Write();
    struct stat info;
    if (!written || file.Writer->GetErrorCode() != 0 || stat(file.Temporary.c_str(), &info) != 0 ||
      info.st_size == 0)
    {
      error = "cannot write " + file.Path +
        (errno ? std::string(": ") + std::strerror(errno) : "") +
        (file.Writer->GetErrorCode() == vtkErrorCode::OutOfDiskSpaceError ? " (disk full)" : "") +
        "; the folder is left as it was";
      removeTemporaries();
      return false;
    }
  }
  for (const OutputFile& file : files)
  {
    if (std::rename(file.Temporary.c_str(), file.Path.c_str()) != 0)
    {
      error = "cannot rename " + file.Temporary + " to " + file.Path + ": " + std::strerror(errno);
      removeTemporaries();
      return false;
    }
  }
  const std::string stalePath = dir + "/" + stale;
  struct stat info;
  if (stat(stalePath.c_str(), &info) == 0 && std::remove(stalePath.c_str()) != 0)
  {
    error = "cannot remove " + stalePath + " of an earlier run: " + std::strerror(errno);
    return false;
  }
  return true;
}

/// What every stage of a run reports through: VTK's messages (each said once, in dig's terms,
/// between the progress lines), the progress line, and each stage's seconds.
struct RunReport
{
  dig::ScopedMessageCapture Capture;
  dig::MessageCollector* Messages = Capture.Collector();
  ProgressLine Line;
  vtkNew<vtkCallbackCommand> Progress;
  std::vector<std::pair<const char*, double>> Seconds;

  RunReport()
  {
    this->Progress->SetCallback(OnProgress);
    this->Progress->SetClientData(&this->Line);
  }
  void Watch(vtkObject* algorithm)
  {
    algorithm->AddObserver(vtkCommand::ProgressEvent, this->Progress);
  }
};

/// The mesh, or the reader of the volume, that the chain starts from.
struct ChainInput
{
  vtkSmartPointer<vtkAlgorithm> VolumeReader;
  vtkSmartPointer<vtkPolyData> Mesh;
};

/// Reads the input file (stage "read"); false, with the error said, when it cannot be read. A
/// volume whose arrays would need more than `memoryLimitMiB` is refused before it is read.
bool ReadChainInput(
  const std::string& path, double memoryLimitMiB, RunReport& report, ChainInput& input)
{
  report.Line.Begin("read");
  std::string readError;
  std::vector<std::string> readWarnings;
  const bool volume = digvolume::IsVolumeFile(path);
  if (volume)
  {
    // VTK's volume readers crash or loop on some corrupt headers (a NIfTI datatype they do not
    // know, random bytes after "NRRD0004"): the header is read and checked first in a guarded
    // child, and only a file that passes is read here.
    readError = dig::RunGuardedInChild(
      [&]() {
        auto probe = digvolume::MakeVolumeReader(path);
        return digvolume::CheckVolumeBeforeReading(path, probe, memoryLimitMiB);
      },
      5.0);
    input.VolumeReader = digvolume::MakeVolumeReader(path);
    report.Watch(input.VolumeReader);
    if (readError.empty())
    {
      readError = digvolume::CheckCompressedVolumeData(path, input.VolumeReader);
    }
    if (readError.empty())
    {
      const std::size_t errorsBefore = report.Messages->Errors.size();
      try
      {
        input.VolumeReader->Update();
      }
      catch (const std::exception& failure) // VTK's NRRD reader throws on negative sizes
      {
        readError = std::string("VTK's reader failed on it (") + failure.what() + ")";
      }
      // A reader that reports an error may still leave an image (the NIfTI reader, on a
      // negative vox_offset, a grid of zeros): it is no image of the file.
      auto* image = vtkImageData::SafeDownCast(input.VolumeReader->GetOutputDataObject(0));
      if (readError.empty() && report.Messages->Errors.size() > errorsBefore)
      {
        readError = InDigTerms(report.Messages->Errors[errorsBefore]);
      }
      else if (readError.empty() && (!image || image->GetNumberOfPoints() == 0))
      {
        readError = "no image in the file";
      }
    }
  }
  else
  {
    input.Mesh = dig::ReadMesh(path, readError, &readWarnings);
  }
  report.Seconds.emplace_back("read", report.Line.Elapsed());
  if (volume ? !readError.empty() : !input.Mesh)
  {
    report.Line.Fail();
    std::fprintf(stderr, "dig: error: cannot read %s: %s\n", path.c_str(), readError.c_str());
    return false;
  }
  report.Line.End();
  for (const std::string& warning : readWarnings)
  {
    std::fprintf(stderr, "dig: warning: %s: %s\n", path.c_str(), warning.c_str());
  }
  return true;
}

/// Updates the stages in order; false at the first that fails, its errors said.
bool RunStages(const dig::Chain& chain, RunReport& report)
{
  const dig::MessageCollector* messages = report.Messages;
  for (const dig::Chain::Stage& stage : chain.Stages())
  {
    report.Watch(stage.Algorithm);
    const std::size_t errors = messages->Errors.size(), warnings = messages->Warnings.size();
    report.Line.Begin(stage.Name);
    stage.Algorithm->Update();
    report.Seconds.emplace_back(stage.Name, report.Line.Elapsed());
    const bool failed = dig::Chain::Failed(stage) || messages->Errors.size() > errors;
    if (failed)
    {
      report.Line.Fail();
    }
    else
    {
      report.Line.End();
    }
    if (ReportMessages(messages, errors, warnings) == 0 && failed)
    {
      std::fprintf(stderr, "dig: error: %s stopped without a result\n", stage.Name);
    }
    if (failed)
    {
      return false;
    }
  }
  return true;
}

/// The files dig writes: the voxels (image or voxel list), the DIGs, the level graph and the
/// handle loops.
std::vector<OutputFile> ChainOutputFiles(const dig::Chain& chain, bool voxelList, RunReport& report)
{
  std::vector<OutputFile> files(4);
  files[0].Name = voxelList ? "voxels.vtp" : "voxels.vti";
  if (voxelList)
  {
    files[0].Writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
  }
  else
  {
    files[0].Writer = vtkSmartPointer<vtkXMLImageDataWriter>::New();
  }
  files[0].Writer->SetInputDataObject(chain.Voxels());
  files[1].Name = "digs.vtp";
  files[1].Writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
  files[1].Writer->SetInputDataObject(chain.DIGs());
  files[2].Name = "levelgraph.vtp";
  files[2].Writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
  files[2].Writer->SetInputDataObject(chain.LevelGraph());
  files[3].Name = "handleloops.vtp";
  files[3].Writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
  files[3].Writer->SetInputDataObject(chain.HandleLoops());
  for (OutputFile& file : files)
  {
    report.Watch(file.Writer);
  }
  return files;
}

/// Writes the files (stage "write"); false, with the error said, when one could not be.
bool WriteChainOutputs(
  std::vector<OutputFile>& files, const std::string& dir, bool voxelList, RunReport& report)
{
  report.Line.Begin("write");
  std::string writeError;
  const bool wrote =
    WriteOutputs(files, dir, voxelList ? "voxels.vti" : "voxels.vtp", report.Line, writeError);
  report.Seconds.emplace_back("write", report.Line.Elapsed());
  if (wrote)
  {
    report.Line.End();
  }
  else
  {
    report.Line.Fail();
    std::fprintf(stderr, "dig: error: %s\n", writeError.c_str());
  }
  return wrote;
}

/// On stdout: what was read and made (the lattice, the voxels, the chosen resolution, the
/// seed), then the first topology table and the DIGs' one.
void PrintSummary(const Options& options, const ChainInput& input, const dig::Chain& chain)
{
  vtkDataSet* voxels = chain.Voxels();
  vtkFieldData* fd = voxels->GetFieldData();
  auto field = [fd](const char* name) {
    vtkAbstractArray* a = fd->GetAbstractArray(name);
    return a ? a->GetVariantValue(0).ToString() : std::string("?");
  };
  if (chain.IsVolume())
  {
    digvolume::PrintVolumeSummary(
      stdout, options.Input, input.VolumeReader, chain.ObjectSurface(), chain.SelectionNote());
  }
  else
  {
    std::printf("dig: %s\n", options.Input.c_str());
    std::printf("  scale factor %s, %s triangles (%s degenerate)",
      field(dig::names::ScaleFactor).c_str(), field("NumberOfTriangles").c_str(),
      field("NumberOfDegenerateTriangles").c_str());
    if (auto* image = vtkImageData::SafeDownCast(voxels))
    {
      std::printf(", grid %d x %d x %d", image->GetDimensions()[0] - 1,
        image->GetDimensions()[1] - 1, image->GetDimensions()[2] - 1);
    }
    std::printf("\n");
    std::printf("  voxels %s, of which Steiner %s (jump repair %s, topology repair %s); the "
                "mesh's topology kept: %s (%s)\n",
      field("NumberOfVoxels").c_str(), field("NumberOfSteinerVoxels").c_str(),
      field("NumberOfJumpSteinerVoxels").c_str(), field("NumberOfTopologySteinerVoxels").c_str(),
      field(dig::names::TopologyPreserved).c_str(),
      field(dig::names::TopologyPreservedNote).c_str());
  }
  if (options.Chain.AutomaticResolution)
  {
    std::printf("  Resolution chosen %s (the bound from the mesh alone: %s); trials:",
      field("ChosenResolution").c_str(), field("SufficientResolution").c_str());
    if (vtkDataArray* trail = fd->GetArray("ResolutionTrail"))
    {
      for (vtkIdType t = 0; t < trail->GetNumberOfTuples(); ++t)
      {
        std::printf(
          " %d%s", int(trail->GetComponent(t, 0)), trail->GetComponent(t, 1) == 1 ? "+" : "-");
      }
    }
    std::printf(" (+ keeps the topology)\n");
  }
  vtkDataArray* seeds = fd->GetArray(dig::names::SeedVoxels);
  if (seeds && seeds->GetNumberOfTuples() > 0 && seeds->GetNumberOfComponents() == 3)
  {
    std::printf("  seed voxel (%g, %g, %g), largest geodesic distance %s, tau %d\n",
      seeds->GetComponent(0, 0), seeds->GetComponent(0, 1), seeds->GetComponent(0, 2),
      field(dig::names::LargestGeodesicDistance).c_str(), options.Chain.Tau);
  }
  if (chain.IsVolume())
  {
    std::printf("The object's surface voxels beside the solid object (ObjectSurface):\n");
    PrintRow(chain.FirstTopology());
    std::printf("Topology read from the DIGs (and the surface voxels' Betti numbers):\n");
  }
  else
  {
    std::printf("Naive voxel set N(S) alone:\n");
    PrintRow(chain.FirstTopology());
    std::printf("Topology read from the DIGs (and the repaired voxel set's Betti numbers):\n");
  }
  PrintRow(chain.Topology());
}

/// The verdict on stdout, its reasons on stderr; returns the exit status it stands for.
int ReportVerdict(const dig::ChainVerdict& verdict)
{
  switch (verdict.Result)
  {
    case dig::ChainVerdict::Verified:
      std::printf("Topology verified\n");
      break;
    case dig::ChainVerdict::Disagrees:
      std::printf("Topology NOT verified: the readings disagree (exit status 3)\n");
      break;
    case dig::ChainVerdict::Unknown:
      std::printf("Topology NOT verified: unknown (exit status 4)\n");
      break;
  }
  for (const std::string& reason : verdict.Reasons)
  {
    std::fprintf(stderr, "dig: topology %s: %s\n",
      verdict.Result == dig::ChainVerdict::Disagrees ? "disagrees" : "unknown",
      InDigTerms(reason).c_str());
  }
  return int(verdict.Result);
}
} // namespace

int main(int argc, char* argv[])
{
  Options options;
  try
  {
    options = ParseOptions(argc, argv);
  }
  catch (const UsageError& usage)
  {
    std::fprintf(stderr, "dig: %s\nRun 'dig --help' for the options.\n", usage.Message.c_str());
    return 2;
  }
  if (options.Help)
  {
    std::fputs(UsageText, stdout);
    std::fputs(digvolume::VolumeUsage(), stdout);
    return 0;
  }
  // ParaView's VTK starts on the sequential backend: dig runs its stages on all cores unless
  // VTK_SMP_BACKEND_IN_USE names a backend.
  if (!std::getenv("VTK_SMP_BACKEND_IN_USE"))
  {
    vtkSMPTools::SetBackend("STDThread");
  }
  if (!IsDirectory(options.OutputDir))
  {
    std::fprintf(stderr, "dig: error: the output folder %s does not exist (or is not a folder)\n",
      options.OutputDir.c_str());
    return 1;
  }

  RunReport report;
  ChainInput input;
  if (!ReadChainInput(options.Input, options.Chain.MemoryLimit, report, input))
  {
    return 1;
  }
  // A volume goes through ObjectSurface instead of NaiveVoxelize and GracefulRepair.
  const std::unique_ptr<dig::Chain> chain(input.VolumeReader
      ? new dig::Chain(input.VolumeReader.Get(), options.Chain)
      : new dig::Chain(input.Mesh, options.Chain));
  if (!RunStages(*chain, report))
  {
    return 1;
  }
  const dig::ChainVerdict verdict = chain->Verdict();
  for (const std::string& warning : verdict.Warnings)
  {
    std::fprintf(stderr, "dig: warning: %s\n", warning.c_str());
  }

  const bool voxelList = options.Chain.VoxelList;
  std::vector<OutputFile> files = ChainOutputFiles(*chain, voxelList, report);
  const bool wrote = WriteChainOutputs(files, options.OutputDir, voxelList, report);
  if (options.Timings)
  {
    for (const auto& stage : report.Seconds)
    {
      std::printf("  %-22s %8.3f s\n", stage.first, stage.second);
    }
  }
  PrintSummary(options, input, *chain);
  if (!wrote)
  {
    return 1;
  }
  std::printf("Wrote %s, %s, %s, %s\n", files[0].Path.c_str(), files[1].Path.c_str(),
    files[2].Path.c_str(), files[3].Path.c_str());
  return ReportVerdict(verdict);
}
