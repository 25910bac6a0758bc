// SPDX-License-Identifier: BSD-3-Clause
// dig as a user runs it, on hostile input: every case gets a documented exit status and a clear
// message on stderr, never a crash, a silent wrong answer or lost data (issue 13). Each case
// runs the dig given as the first argument in a child process (with a time limit, and an
// address-space limit where a defect would eat the machine's memory).
#include "digTestMeshes.h"
#include "digTestVolumes.h"

#include <vtkAppendFilter.h>
#include <vtkAppendPolyData.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataWriter.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace
{
std::string DigPath;
std::string WorkDir;

bool Exists(const std::string& path)
{
  struct stat info;
  return stat(path.c_str(), &info) == 0;
}

std::string Folder(const std::string& name)
{
  const std::string dir = WorkDir + "/" + name;
  std::system(("rm -rf '" + dir + "' && mkdir -p '" + dir + "'").c_str());
  return dir;
}

struct DigRun
{
  int ExitCode = -1; ///< -1 when killed by a signal
  int Signal = 0;
  bool TimedOut = false;
  double Seconds = 0;
  std::string Out, Err;
};

std::ostream& operator<<(std::ostream& os, const DigRun& run)
{
  return os << "exit " << run.ExitCode << " signal " << run.Signal
            << (run.TimedOut ? " (timed out)" : "") << "\n--- stdout\n"
            << run.Out << "--- stderr\n"
            << run.Err;
}

struct Limits
{
  double Seconds = 60;
  rlim_t AddressSpace = 0; ///< bytes; 0: none
  rlim_t FileSize = 0;     ///< bytes; 0: none (SIGXFSZ is ignored, so writes fail with EFBIG)
};

DigRun RunDig(const std::vector<std::string>& args, const Limits& limits = Limits())
{
  static int counter = 0;
  const std::string out = WorkDir + "/run" + std::to_string(++counter) + ".out";
  const std::string err = WorkDir + "/run" + std::to_string(counter) + ".err";
  const auto start = std::chrono::steady_clock::now();
  const pid_t child = fork();
  if (child == 0)
  {
    const int o = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(o, STDOUT_FILENO);
    dup2(e, STDERR_FILENO);
    if (limits.AddressSpace)
    {
      const rlimit as = { limits.AddressSpace, limits.AddressSpace };
      setrlimit(RLIMIT_AS, &as);
    }
    if (limits.FileSize)
    {
      const rlimit fs = { limits.FileSize, limits.FileSize };
      setrlimit(RLIMIT_FSIZE, &fs);
      signal(SIGXFSZ, SIG_IGN); // kept across exec: a write past the limit fails with EFBIG
    }
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(DigPath.c_str()));
    for (const std::string& a : args)
    {
      argv.push_back(const_cast<char*>(a.c_str()));
    }
    argv.push_back(nullptr);
    execv(DigPath.c_str(), argv.data());
    _exit(127);
  }
  DigRun run;
  int status = 0;
  for (;;)
  {
    const pid_t done = waitpid(child, &status, WNOHANG);
    if (done == child)
    {
      break;
    }
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
      limits.Seconds)
    {
      run.TimedOut = true;
      kill(child, SIGKILL);
      waitpid(child, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  run.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (WIFEXITED(status))
  {
    run.ExitCode = WEXITSTATUS(status);
  }
  else if (WIFSIGNALED(status))
  {
    run.Signal = WTERMSIG(status);
  }
  run.Out = digtest::ReadFileBytes(out);
  run.Err = digtest::ReadFileBytes(err);
  return run;
}

/// The number of lines of `text` that match `pattern`.
int CountLines(const std::string& text, const std::string& pattern)
{
  const std::regex re(pattern);
  std::istringstream lines(text);
  std::string line;
  int count = 0;
  while (std::getline(lines, line))
  {
    count += std::regex_search(line, re) ? 1 : 0;
  }
  return count;
}

#define EXPECT_HAS(text, piece)                                                                    \
  EXPECT_NE((text).find(piece), std::string::npos) << "no '" << (piece) << "' in:\n" << (text)

std::string Mug()
{
  return digtest::DataPath("mug.vtp");
}

std::string WritePolyData(vtkPolyData* mesh, const std::string& name)
{
  const std::string path = WorkDir + "/" + name;
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(mesh);
  writer->SetFileName(path.c_str());
  writer->SetDataModeToBinary();
  writer->Write();
  return path;
}

/// A closed mesh with one triangle taken out: open, one boundary loop.
vtkSmartPointer<vtkPolyData> OpenSphere()
{
  vtkSmartPointer<vtkPolyData> sphere = digtest::MakeSphere(2000);
  vtkNew<vtkCellArray> polys;
  bool first = true;
  digtest::ForEachCell(sphere->GetPolys(), [&](vtkIdType n, const vtkIdType* ids) {
    if (!first)
    {
      polys->InsertNextCell(n, ids);
    }
    first = false;
  });
  return digtest::MakePolyData(sphere->GetPoints(), polys);
}

const char* const Tetrahedron = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                                "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
} // namespace

// --- What the exit status says about the topology --------------------------------------------

TEST(DigExitStatus, VerifiedTopologyExitsZero)
{
  const std::string dir = Folder("verified");
  const DigRun run = RunDig({ Mug(), "--resolution", "48", "--output", dir });
  EXPECT_EQ(run.ExitCode, 0) << run;
  EXPECT_HAS(run.Out, "Topology verified");
  EXPECT_EQ(CountLines(run.Err, "error|warning|topology"), 0) << run;
  // The mug has genus 1: handleloops.vtp holds one closed polyline (first point repeated).
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((dir + "/handleloops.vtp").c_str());
  reader->Update();
  vtkPolyData* loops = reader->GetOutput();
  ASSERT_EQ(loops->GetNumberOfLines(), 1) << run;
  ASSERT_NE(loops->GetCellData()->GetArray("HandleId"), nullptr);
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  loops->GetLines()->InitTraversal();
  ASSERT_TRUE(loops->GetLines()->GetNextCell(n, ids));
  ASSERT_GE(n, 4);
  EXPECT_EQ(ids[0], ids[n - 1]);
}

TEST(DigExitStatus, AutomaticResolutionIsVerifiedAndPrintsItsTrials)
{
  // The mug at the smallest Resolution that keeps its topology, with the trail printed.
  const DigRun run = RunDig({ Mug(), "--resolution", "auto", "--output", Folder("automatic") });
  EXPECT_EQ(run.ExitCode, 0) << run;
  EXPECT_HAS(run.Out, "Resolution chosen ");
  EXPECT_HAS(run.Out, "(+ keeps the topology)");
  EXPECT_HAS(run.Out, "the mesh's topology kept: 1");
  EXPECT_HAS(run.Out, "Topology verified");
  // --maximum-resolution bounds the search only.
  const DigRun misuse =
    RunDig({ Mug(), "--maximum-resolution", "64", "--output", Folder("automatic") });
  EXPECT_EQ(misuse.ExitCode, 2) << misuse;
  EXPECT_HAS(misuse.Err, "--maximum-resolution bounds --resolution auto only");
  // No Resolution up to the limit: an error naming what the largest trial gave.
  const DigRun tooSmall = RunDig({ Mug(), "--resolution", "auto", "--maximum-resolution", "16",
    "--output", Folder("automatic") });
  EXPECT_EQ(tooSmall.ExitCode, 1) << tooSmall;
  EXPECT_HAS(tooSmall.Err, "--resolution auto: no resolution from 16 to 16");
  EXPECT_HAS(tooSmall.Err, "where the mesh gives 2");
  EXPECT_HAS(tooSmall.Err, "--maximum-resolution is 16");
}

TEST(DigExitStatus, OpenMeshIsUnknownWithTheReason)
{
  const std::string mesh = WritePolyData(OpenSphere(), "open-sphere.vtp");
  const DigRun run = RunDig({ mesh, "--resolution", "32", "--output", Folder("open") });
  EXPECT_EQ(run.ExitCode, 4) << run;
  EXPECT_HAS(run.Err, "dig: topology unknown: the mesh has no genus");
  EXPECT_HAS(run.Err, "dig: warning: the mesh has no genus");
  EXPECT_HAS(run.Out, "Topology NOT verified: unknown");
}

TEST(DigExitStatus, NonManifoldMeshIsUnknown)
{
  // Two tetrahedra that share one vertex: closed, but not a manifold at that vertex.
  const std::string path = WorkDir + "/bowtie.obj";
  digtest::WriteFileBytes(path,
    std::string(Tetrahedron) +
      "v -1 0 0\nv 0 -1 0\nv 0 0 -1\n"
      "f 1 6 5\nf 1 5 7\nf 1 7 6\nf 5 6 7\n");
  const DigRun run = RunDig({ path, "--resolution", "32", "--output", Folder("bowtie") });
  EXPECT_EQ(run.ExitCode, 4) << run;
  EXPECT_HAS(run.Err, "dig: topology unknown: the mesh has no genus");
}

TEST(DigExitStatus, TooCoarseAResolutionDisagreesWithTheMesh)
{
  // At 4 voxels the mug's handle closes up: the voxel set is not a genus-1 shell.
  const DigRun run = RunDig({ Mug(), "--resolution", "4", "--output", Folder("coarse") });
  EXPECT_EQ(run.ExitCode, 3) << run;
  EXPECT_HAS(run.Err, "dig: topology disagrees: the voxel set does not have the mesh's topology");
  EXPECT_HAS(run.Err, "the mesh has genus 1");
}

TEST(DigExitStatus, NoLevelIsUnknown)
{
  const DigRun run =
    RunDig({ Mug(), "--resolution", "64", "--tau", "100000", "--output", Folder("nolevel") });
  EXPECT_EQ(run.ExitCode, 4) << run;
  EXPECT_HAS(run.Err, "dig: topology unknown: no level lies within the geodesic distances");
  EXPECT_HAS(run.Err, "--tau");
}

TEST(DigExitStatus, EveryPieceIsAnalysed)
{
  // A sphere and a torus side by side: GeodesicBFS seeds the piece without the given seed too,
  // so the genus is the sum over both pieces and is verified against the voxels and the mesh.
  vtkNew<vtkAppendPolyData> both;
  both->AddInputData(digtest::MakeSphere(2000));
  vtkSmartPointer<vtkPolyData> torus = digtest::MakeTorus();
  vtkNew<vtkPoints> moved;
  for (vtkIdType i = 0; i < torus->GetNumberOfPoints(); ++i)
  {
    double p[3];
    torus->GetPoint(i, p);
    moved->InsertNextPoint(p[0] + 4.0, p[1], p[2]);
  }
  torus->SetPoints(moved);
  both->AddInputData(torus);
  both->Update();
  const std::string mesh = WritePolyData(both->GetOutput(), "sphere-and-torus.vtp");
  const DigRun run = RunDig({ mesh, "--resolution", "64", "--output", Folder("pieces") });
  EXPECT_EQ(run.ExitCode, 0) << run;
  EXPECT_EQ(CountLines(run.Out, "^  AnalysedComponents +2$"), 1) << run;
  EXPECT_EQ(CountLines(run.Out, "^  GenusByComponent +0,1$"), 1) << run;
  EXPECT_EQ(CountLines(run.Out, "^  Genus +1$"), 1) << run;
  EXPECT_EQ(CountLines(run.Out, "^Topology verified$"), 1) << run;
}

// --- Reading ---------------------------------------------------------------------------------

TEST(DigReading, FaceIndicesPastTheVerticesAreErrors)
{
  struct Case
  {
    const char* Name;
    std::string Text;
    const char* Message;
  };
  const Case cases[] = {
    // assimp's invalid/malformed.obj, in spirit: ids past the end, 0, a relative id.
    { "malformed.obj",
      "v -0.5 -0.5 0.5\nv -0.5 -0.5 -0.5\nv -0.5 0.5 -0.5\nv -0.5 0.5 0.5\n"
      "v 0.5 -0.5 0.5\nv 0.5 -0.5 -0.5\nv 0.5 0.5 -0.5\nv 0.5 0.5 0.5\n"
      "f 4 12 2 1\nf 2 6 5 1\nf -1 7 6 2\nf 8 7 3 4\nf 5 8 8 1\n",
      "line 9: a face names vertex 12, but the file has 8 vertices" },
    { "next.obj", std::string(Tetrahedron) + "f 2 3 5\n",
      "a face names vertex 5, but the file has 4 vertices" },
    { "huge.obj", std::string(Tetrahedron) + "f 2 3 4000000000\n",
      "names vertex 4000000000, but the file has 4 vertices" },
    { "zero.obj", std::string(Tetrahedron) + "f 0 1 2\n", "OBJ numbers vertices from 1" },
    { "oob.ply",
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 99999999\n",
      "face 3, property 'vertex_indices': it names vertex 99999999, but the file has 4 vertices" },
    // assimp's PLY/issue623.ply, in spirit: a list property in the vertex element.
    { "issue623.ply",
      "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
      "property float z\nproperty list uchar uint vertex_indices\nend_header\n"
      "7.9 1.4 -0.9\n7.9 -2.3 -0.9\n",
      "vertex 0, property 'vertex_indices': a list count must be an integer, got '7.9'" },
    { "oob.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 4\n",
      "face 3 names vertex 4, but the file has 4 vertices (0 .. 3)" },
    // assimp's invalid/OutOfMemory.off, in spirit: a count no file of this size can hold.
    { "outofmemory.off", "OFF\n353535235358 6 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
      "(the header declares 353535235358 vertices and 6 faces, more than the" },
  };
  for (const Case& c : cases)
  {
    const std::string path = WorkDir + "/" + c.Name;
    digtest::WriteFileBytes(path, c.Text);
    const DigRun run =
      RunDig({ path, "--resolution", "16", "--output", Folder("bad-ids") }, { 30, 4ull << 30 });
    EXPECT_EQ(run.ExitCode, 1) << c.Name << "\n" << run;
    EXPECT_HAS(run.Err, std::string("dig: error: cannot read ") + path + ": ");
    EXPECT_HAS(run.Err, c.Message);
    EXPECT_EQ(CountLines(run.Err, "error"), 1) << run;
  }
}

TEST(DigReading, TruncatedBinarySTLIsAnError)
{
  const std::string whole = digtest::ReadFileBytes(digtest::DataPath("torus.stl"));
  const std::string path = WorkDir + "/truncated.stl";
  digtest::WriteFileBytes(path, whole.substr(0, whole.size() - 30));
  const DigRun run = RunDig({ path, "--output", Folder("truncated") });
  EXPECT_EQ(run.ExitCode, 1) << run;
  EXPECT_HAS(run.Err, "truncated binary STL: the header declares");
  EXPECT_HAS(run.Err, "but the file has " + std::to_string(whole.size() - 30));
}

TEST(DigReading, ExtensionsInAnyCase)
{
  const std::string path = WorkDir + "/TORUS.STL";
  digtest::WriteFileBytes(path, digtest::ReadFileBytes(digtest::DataPath("torus.stl")));
  const DigRun run = RunDig({ path, "--resolution", "48", "--output", Folder("upper") });
  EXPECT_EQ(run.ExitCode, 0) << run;
  EXPECT_HAS(run.Out, "Topology verified");
}

TEST(DigReading, UnknownExtensionNamesTheAcceptedOnes)
{
  const std::string path = WorkDir + "/mesh.xyz";
  digtest::WriteFileBytes(path, "0 0 0\n");
  const DigRun run = RunDig({ path });
  EXPECT_EQ(run.ExitCode, 2) << run;
  EXPECT_HAS(run.Err, "unknown extension '.xyz'");
  EXPECT_HAS(run.Err, ".vtp, .vtk, .vtu, .stl, .obj, .ply, .off");
}

TEST(DigReading, OffVtkAndVtuFilesAreRead)
{
  // A cube as OFF (quads), the mug as legacy VTK, a block of hexahedra as .vtu (its surface).
  const std::string off = WorkDir + "/cube.off";
  digtest::WriteFileBytes(off,
    "OFF\n# a unit cube\n8 6 12\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
    "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n");
  const std::string vtk = WorkDir + "/mug.vtk";
  {
    vtkNew<vtkPolyDataWriter> writer;
    writer->SetInputData(digtest::MakeMug());
    writer->SetFileName(vtk.c_str());
    writer->SetFileTypeToBinary();
    writer->Write();
  }
  const std::string vtu = WorkDir + "/block.vtu";
  {
    vtkNew<vtkImageData> block;
    block->SetDimensions(4, 3, 3);
    vtkNew<vtkAppendFilter> grid;
    grid->AddInputData(block);
    grid->Update();
    vtkNew<vtkXMLUnstructuredGridWriter> writer;
    writer->SetInputData(grid->GetOutput());
    writer->SetFileName(vtu.c_str());
    writer->SetDataModeToBinary();
    writer->Write();
  }
  for (const std::string& path : { off, vtk, vtu })
  {
    const DigRun run = RunDig({ path, "--resolution", "48", "--output", Folder("formats") });
    EXPECT_EQ(run.ExitCode, 0) << path << "\n" << run;
    EXPECT_HAS(run.Out, "Topology verified");
  }
}

TEST(DigReading, FilesThatCrashOrHangVTKsReadersAreErrors)
{
  // Found by TestFuzzMeshes (Testing/Data/Hostile, corrupted copies of Data/icosahedron.vtp):
  // VTK 9.2's readers segfault on the first two and loop on the next two (pvpython as well).
  const std::pair<const char*, const char*> files[] = {
    { "huge-strip-count.vtp", "VTK's reader crashed on it" },
    { "bogus-version.vtk", "VTK's reader crashed on it" },
    { "endless-information.vtk", "VTK's reader did not finish within 1 s of processor time" },
    { "endless.vtu", "VTK's reader did not finish within 1 s of processor time" },
    // 4e9 connectivity ids for one triangle: the reader fails without a message of its own
    // (the executive's is a dump of its request, not shown).
    { "huge-polygon-count.vtk", "VTK's reader failed on it without saying why" },
    // Random bytes after NRRD's magic line: VTK's NRRD reader loops on its header.
    { "random-after-magic.nrrd",
      "VTK's reader did not finish within 5 s of processor time (it loops on a corrupt file)" },
  };
  for (const auto& file : files)
  {
    const std::string path = std::string(DIG_HOSTILE_DIR) + "/" + file.first;
    const DigRun run = RunDig({ path, "--output", Folder("hostile") }, { 30, 0, 0 });
    EXPECT_EQ(run.ExitCode, 1) << file.first << "\n" << run;
    EXPECT_HAS(run.Err, "dig: error: cannot read " + path + ": " + file.second);
    EXPECT_LT(run.Seconds, 20.0) << run;
  }
}

TEST(DigReading, VolumesDeclaringTooBigAGridOrCutShortAreErrors)
{
  // VTK's MetaImage reader aborts dig on the first (it cannot allocate the grid) and reads the
  // second, whose last voxel is not in the file, from memory that never came from it.
  const std::string huge = WorkDir + "/huge.mha", cut = WorkDir + "/cut.mha";
  std::ofstream(huge) << "ObjectType = Image\nNDims = 3\nDimSize = 100000 100000 100000\n"
                         "ElementType = MET_UCHAR\nElementDataFile = LOCAL\n";
  std::ofstream(cut) << "ObjectType = Image\nNDims = 3\nDimSize = 4 4 4\n"
                        "ElementType = MET_UCHAR\nElementDataFile = LOCAL\n"
                     << std::string(63, '\1');
  // A compressed one: its gzip stream cut after 40 of the 64 bytes (10 bytes of gzip header
  // and 5 of stored-block header before them). (VTK's NRRD reader takes a short first axis,
  // 8 here, for components: hence 16 x 2 x 2.)
  const std::string cutGzip = WorkDir + "/cut-gzip.nrrd";
  std::ofstream(cutGzip, std::ios::binary)
    << "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 16 2 2\nencoding: gzip\n\n"
    << digtest::StoredGzip(std::string(64, '\1')).substr(0, 15 + 40);
  // Five dimensions: VTK's MetaImage reader aborts dig reading it ("free(): invalid pointer").
  const std::string fiveDimensions = WorkDir + "/five-dimensions.mha";
  std::ofstream(fiveDimensions) << "ObjectType = Image\nNDims = 5\nDimSize = 2 2 2 2 2\n"
                                   "ElementType = MET_UCHAR\nElementDataFile = LOCAL\n"
                                << std::string(32, '\1');
  const std::pair<std::string, std::string> cases[] = {
    { fiveDimensions,
      "its NDims ('5') is not 1, 2 or 3, the dimensions VTK's MetaImage reader reads" },
    { huge,
      "its header declares 100000 x 100000 x 100000 points (1 x unsigned char per point), 909.5 "
      "TiB to read, more than --memory-limit (4.0 GiB)" },
    { cut,
      "the file is truncated: the 4 x 4 x 4 points (1 x unsigned char per point) take 64 bytes "
      "from byte 93 on, and it ends at byte 156" },
    { cutGzip,
      "the file is truncated: the 16 x 2 x 2 points (1 x unsigned char per point) take 64 bytes, "
      "and its compressed data hold 40 of them" },
  };
  for (const auto& [path, reason] : cases)
  {
    const DigRun run = RunDig({ path, "--output", Folder("volumes") });
    EXPECT_EQ(run.ExitCode, 1) << run;
    EXPECT_HAS(run.Err, "dig: error: cannot read " + path + ": " + reason);
  }
  // A NIfTI-1 header with a datatype VTK's reader does not know (1234): it segfaults in its
  // information pass on most runs, and says so on the others. Either way an error, not a crash.
  std::string header(352, '\0');
  auto put = [&header](
               std::size_t at, auto value) { std::memcpy(&header[at], &value, sizeof(value)); };
  put(0, std::int32_t(348));
  for (std::size_t axis = 0; axis < 4; ++axis)
  {
    put(40 + 2 * axis, std::int16_t(axis == 0 ? 3 : 4)); // dim
    put(76 + 4 * axis, 1.0f);                            // pixdim
  }
  put(70, std::int16_t(1234)); // datatype
  put(72, std::int16_t(8));    // bitpix
  put(108, 352.0f);            // vox_offset
  header.replace(344, 4, std::string("n+1\0", 4));
  const std::string badType = WorkDir + "/unknown-datatype.nii";
  std::ofstream(badType, std::ios::binary) << header << std::string(64, '\1');
  for (int attempt = 0; attempt < 3; ++attempt)
  {
    const DigRun run = RunDig({ badType, "--output", Folder("volumes") });
    EXPECT_EQ(run.ExitCode, 1) << run;
    EXPECT_HAS(run.Err, "dig: error: cannot read " + badType + ": ");
  }
  // The same header with a known datatype (uint8) and a negative vox_offset: VTK's reader says
  // it cannot read the file and still leaves an image of zeros, which dig read as an empty
  // object ("ObjectSurface selected no voxel"). Its error is the reading's.
  put(70, std::int16_t(2)); // datatype uint8
  put(108, -100.0f);        // vox_offset
  const std::string negativeOffset = WorkDir + "/negative-offset.nii";
  std::ofstream(negativeOffset, std::ios::binary) << header << std::string(64, '\1');
  const DigRun run = RunDig({ negativeOffset, "--output", Folder("volumes") });
  EXPECT_EQ(run.ExitCode, 1) << run;
  EXPECT_HAS(run.Err, "dig: error: cannot read " + negativeOffset + ": Error in NIFTI file");
  EXPECT_EQ(run.Err.find("ObjectSurface"), std::string::npos) << run;
}

TEST(DigReading, MissingFileIsAnError)
{
  const DigRun run = RunDig({ WorkDir + "/no-such-mesh.stl" });
  EXPECT_EQ(run.ExitCode, 1) << run;
  EXPECT_HAS(run.Err, "cannot open it (No such file or directory)");
}

// --- Options ---------------------------------------------------------------------------------

TEST(DigOptions, BadValuesAreUsageErrorsNamingTheOptionAndItsRange)
{
  struct Case
  {
    std::vector<std::string> Args;
    const char* Message;
  };
  const Case cases[] = {
    { { "--resolution", "0" }, "--resolution must be in 1 .. 65536 (got 0)" },
    { { "--resolution", "-5" }, "--resolution must be in 1 .. 65536 (got -5)" },
    { { "--resolution", "abc" }, "--resolution takes an integer in 1 .. 65536 (got 'abc')" },
    { { "--resolution", "1e3" }, "--resolution takes an integer in 1 .. 65536 (got '1e3')" },
    { { "--resolution", "48x" }, "--resolution takes an integer in 1 .. 65536 (got '48x')" },
    { { "--resolution", "99999999999999999999" }, "--resolution must be in 1 .. 65536" },
    { { "--tau", "0" }, "--tau must be in 1 .. 1000000 (got 0)" },
    { { "--tau", "5.5" }, "--tau takes an integer" },
    { { "--padding", "65" }, "--padding must be in 0 .. 64 (got 65)" },
    { { "--scale-factor", "nan" },
      "--scale-factor takes a finite number in 1e-12 .. 1e+12 (got 'nan')" },
    { { "--scale-factor", "inf" }, "--scale-factor takes a finite number" },
    { { "--scale-factor", "0" }, "--scale-factor must be in 1e-12 .. 1e+12 (got 0)" },
    { { "--scale-factor", "2e12" }, "--scale-factor must be in 1e-12 .. 1e+12 (got 2e12)" },
    { { "--memory-limit", "0" }, "--memory-limit must be in 1 .. 1e+09 (got 0)" },
    { { "--seed", "1,2,3,4" }, "--seed takes exactly three numbers x,y,z (got '1,2,3,4')" },
    { { "--seed", "1,2" }, "--seed takes exactly three numbers" },
    { { "--seed", "1,2,x" }, "--seed takes three numbers x,y,z (got '1,2,x')" },
    { { "--seed", "nan,0,0" }, "--seed has a NaN or infinite coordinate (got 'nan,0,0')" },
    { { "--resolution", "48", "--scale-factor", "3" },
      "--resolution and --scale-factor exclude each other" },
    { { "--tau", "3", "--tau", "4" }, "--tau is given twice" },
    { { "--output", "" }, "--output needs a folder (got an empty name)" },
    { { "--output", "--timings" }, "--output needs a folder (got the option --timings)" },
    { { "--resolution" }, "--resolution needs a value" },
    { { "--frobnicate" }, "unknown option --frobnicate" },
    { { "second.stl" }, "one mesh at a time" },
  };
  for (const Case& c : cases)
  {
    const std::string dir = Folder("options");
    std::vector<std::string> args{ Mug() };
    if (c.Args.front() != "--output")
    {
      args.push_back("--output");
      args.push_back(dir);
    }
    args.insert(args.end(), c.Args.begin(), c.Args.end());
    const DigRun run = RunDig(args);
    EXPECT_EQ(run.ExitCode, 2) << c.Message << "\n" << run;
    EXPECT_HAS(run.Err, c.Message);
    EXPECT_FALSE(Exists(dir + "/voxels.vti")) << c.Message; // nothing ran
  }
}

TEST(DigOptions, UsageDocumentsTheExitStatus)
{
  const DigRun run = RunDig({ "--help" });
  EXPECT_EQ(run.ExitCode, 0) << run;
  EXPECT_HAS(run.Out, "Exit status: 0 topology verified; 1 error");
  EXPECT_HAS(run.Out, "2 usage error; 3 topology disagrees; 4 topology unknown");
  EXPECT_HAS(run.Out, "--memory-limit");
}

// --- Writing ---------------------------------------------------------------------------------

TEST(DigWriting, MissingOutputFolderIsAnErrorBeforeAnyWork)
{
  const DigRun run = RunDig({ Mug(), "--output", WorkDir + "/no/such/dir" });
  EXPECT_EQ(run.ExitCode, 1) << run;
  EXPECT_HAS(run.Err, "the output folder " + WorkDir + "/no/such/dir does not exist");
  EXPECT_EQ(run.Out.find("Wrote"), std::string::npos) << run;
  EXPECT_EQ(run.Err.find("NaiveVoxelize"), std::string::npos) << run; // nothing ran
}

TEST(DigWriting, AFailedWriteLeavesTheEarlierOutputsIntact)
{
  const std::string dir = Folder("full");
  ASSERT_EQ(RunDig({ Mug(), "--resolution", "48", "--output", dir }).ExitCode, 0);
  const std::string voxels = digtest::ReadFileBytes(dir + "/voxels.vti");
  const std::string digs = digtest::ReadFileBytes(dir + "/digs.vtp");
  const std::string graph = digtest::ReadFileBytes(dir + "/levelgraph.vtp");
  const std::string loops = digtest::ReadFileBytes(dir + "/handleloops.vtp");
  ASSERT_GT(voxels.size(), 1000u);
  // A "disk" that takes 40 KB per file: the larger run's voxels.vti does not fit.
  Limits full;
  full.FileSize = 40000;
  const DigRun run = RunDig({ Mug(), "--resolution", "96", "--output", dir }, full);
  EXPECT_EQ(run.ExitCode, 1) << run;
  EXPECT_HAS(run.Err, "dig: error: cannot write " + dir + "/voxels.vti");
  EXPECT_HAS(run.Err, "the folder is left as it was");
  EXPECT_EQ(run.Out.find("Wrote"), std::string::npos) << run;
  EXPECT_EQ(digtest::ReadFileBytes(dir + "/voxels.vti"), voxels);
  EXPECT_EQ(digtest::ReadFileBytes(dir + "/digs.vtp"), digs);
  EXPECT_EQ(digtest::ReadFileBytes(dir + "/levelgraph.vtp"), graph);
  EXPECT_EQ(digtest::ReadFileBytes(dir + "/handleloops.vtp"), loops);
  // No temporary file stays behind.
  int files = 0;
  if (FILE* ls = popen(("ls -A '" + dir + "'").c_str(), "r"))
  {
    char name[512];
    while (std::fgets(name, sizeof(name), ls))
    {
      ++files;
    }
    pclose(ls);
  }
  EXPECT_EQ(files, 4);
}

TEST(DigWriting, OneRepresentationReplacesTheOther)
{
  const std::string dir = Folder("representation");
  ASSERT_EQ(RunDig({ Mug(), "--resolution", "48", "--output", dir }).ExitCode, 0);
  ASSERT_TRUE(Exists(dir + "/voxels.vti"));
  const DigRun list = RunDig({ Mug(), "--resolution", "48", "--voxel-list", "--output", dir });
  EXPECT_EQ(list.ExitCode, 0) << list;
  EXPECT_TRUE(Exists(dir + "/voxels.vtp"));
  EXPECT_FALSE(Exists(dir + "/voxels.vti")) << "a stale voxels.vti of the earlier run";
  const DigRun image = RunDig({ Mug(), "--resolution", "48", "--output", dir });
  EXPECT_EQ(image.ExitCode, 0) << image;
  EXPECT_TRUE(Exists(dir + "/voxels.vti"));
  EXPECT_FALSE(Exists(dir + "/voxels.vtp")) << "a stale voxels.vtp of the earlier run";
}

TEST(DigWriting, WritingHasAProgressLineAndATiming)
{
  const DigRun run =
    RunDig({ Mug(), "--resolution", "48", "--timings", "--output", Folder("timed") });
  EXPECT_EQ(run.ExitCode, 0) << run;
  EXPECT_EQ(CountLines(run.Err, "^dig: write +0% +[0-9]+\\.[0-9][0-9] s$"), 1) << run;
  EXPECT_EQ(CountLines(run.Err, "^dig: write +100% +[0-9]+\\.[0-9][0-9] s$"), 1) << run;
  EXPECT_EQ(CountLines(run.Out, "^  write +[0-9]+\\.[0-9]+ s$"), 1) << run;
}

// --- Messages and memory ---------------------------------------------------------------------

TEST(DigMessages, TheChainStopsAtTheFirstErrorAndSaysItOnce)
{
  // Lines only: NaiveVoxelize has nothing to voxelize. No later stage may add its own error.
  const std::string path = WorkDir + "/lines.obj";
  digtest::WriteFileBytes(path, "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\n");
  const DigRun run = RunDig({ path, "--output", Folder("lines") });
  EXPECT_EQ(run.ExitCode, 1) << run;
  EXPECT_EQ(CountLines(run.Err, "error"), 1) << run;
  EXPECT_HAS(run.Err, "dig: error: NaiveVoxelize: the input has no polygons");
  EXPECT_EQ(run.Err.find("not a voxel set"), std::string::npos) << run;
  EXPECT_EQ(run.Err.find("GracefulRepair"), std::string::npos) << run;
  EXPECT_EQ(run.Err.find("ERR|"), std::string::npos) << run; // VTK's logger stays quiet
}

TEST(DigMessages, HugeVoxelListsAreRefusedUpFrontInDigTerms)
{
  // One triangle across 65536 voxels (about 2e9 of them), and the mug at 4096 (tens of
  // millions): refused before any voxel is made, in seconds, with dig's option names.
  const std::string triangle = WorkDir + "/triangle.obj";
  digtest::WriteFileBytes(triangle, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  for (const std::vector<std::string>& args :
    { std::vector<std::string>{ triangle, "--resolution", "65536", "--voxel-list" },
      std::vector<std::string>{ Mug(), "--resolution", "4096", "--voxel-list" },
      std::vector<std::string>{ Mug(), "--resolution", "32", "--memory-limit", "1" } })
  {
    std::vector<std::string> all = args;
    all.push_back("--output");
    all.push_back(Folder("huge"));
    const DigRun run = RunDig(all, { 20, 6ull << 30 });
    EXPECT_EQ(run.ExitCode, 1) << args[2] << "\n" << run;
    EXPECT_LT(run.Seconds, 15.0) << run;
    EXPECT_HAS(run.Err, "dig: error: NaiveVoxelize: the ");
    EXPECT_HAS(run.Err, "would need about");
    EXPECT_HAS(run.Err, "more than --memory-limit");
    EXPECT_EQ(run.Err.find("MemoryLimit"), std::string::npos) << run;
    EXPECT_EQ(CountLines(run.Err, "error"), 1) << run;
  }
}

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  if (argc < 3)
  {
    std::fprintf(stderr, "usage: TestDigApplication <dig> <work folder>\n");
    return 2;
  }
  DigPath = argv[1];
  WorkDir = argv[2];
  std::system(("mkdir -p '" + WorkDir + "'").c_str());
  return RUN_ALL_TESTS();
}
