// SPDX-License-Identifier: BSD-3-Clause
// Benchmark (not a test): dig::VoxelTopology on the inner boundary of a digital ball, a closed
// separating shell of about a million voxels at the default radius, each part timed once:
//
//   BenchmarkVoxelTopology [--radius 300]
//
// Prints the voxel count and the times of the VoxelIndex build, the Euler characteristic, B0,
// the complement's components (B2) and the whole Compute, with voxels per second. Exits 1 when
// the parts disagree with Compute or the shell is not one separating shell of genus 0 (the same
// checks as TestVoxelTopology's smaller SphereShellPartsAgreeWithCompute).
#include "digBenchmarkSupport.h"
#include "digTestTopology.h"
#include "digVoxelTopology.h"

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

int main(int argc, char* argv[])
{
  using namespace digbench;
  int radius = 300;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--radius" && i + 1 < argc)
    {
      radius = std::atoi(argv[++i]);
    }
    else
    {
      std::fprintf(stderr, "usage: BenchmarkVoxelTopology [--radius 300]\n");
      return 2;
    }
  }
  if (radius < 2)
  {
    std::fprintf(stderr, "BenchmarkVoxelTopology: --radius must be at least 2\n");
    return 2;
  }
  const dig::VoxelSet shell = digtest::BallShell(radius);

  const auto t0 = Clock::now();
  dig::VoxelIndex index;
  index.Build(shell.Keys, 1);
  const auto t1 = Clock::now();
  const long long chi = dig::VoxelTopology::EulerCharacteristic(shell.Keys, index);
  const auto t2 = Clock::now();
  const long long b0 = dig::VoxelTopology::CountComponents(shell.Keys, index);
  const auto t3 = Clock::now();
  const long long complement = dig::VoxelTopology::CountComplementComponents(shell.Keys, index);
  const auto t4 = Clock::now();
  const auto r = dig::VoxelTopology().Compute(shell.Keys, index);
  const auto t5 = Clock::now();

  const double n = double(shell.Size());
  std::cout << "sphere shell: " << shell.Size() << " voxels, box " << index.Dimensions[0] << "^3\n"
            << "  index build       " << Seconds(t0, t1) * 1e3 << " ms\n"
            << "  chi               " << Seconds(t1, t2) * 1e3 << " ms, "
            << n / Seconds(t1, t2) * 1e-6 << " M voxels/s\n"
            << "  B0                " << Seconds(t2, t3) * 1e3 << " ms, "
            << n / Seconds(t2, t3) * 1e-6 << " M voxels/s\n"
            << "  complement (B2)   " << Seconds(t3, t4) * 1e3 << " ms, "
            << n / Seconds(t3, t4) * 1e-6 << " M voxels/s\n"
            << "  Compute (all)     " << Seconds(t4, t5) * 1e3 << " ms, "
            << n / Seconds(t4, t5) * 1e-6 << " M voxels/s\n";

  const bool agree =
    chi == r.EulerCharacteristic && b0 == r.B0 && complement == r.ComplementComponents;
  const bool sphere = r.B0 == 1 && r.B2 == 1 && r.EulerCharacteristic == 2 && r.Genus == 0;
  if (!agree || !sphere)
  {
    std::fprintf(stderr,
      "BenchmarkVoxelTopology: wrong topology: chi %lld / %lld, B0 %lld / %lld, complement "
      "%lld / %lld, B2 %lld, genus %lld\n",
      chi, r.EulerCharacteristic, b0, r.B0, complement, r.ComplementComponents, r.B2, r.Genus);
    return 1;
  }
  return 0;
}
