#!/usr/bin/env bash
# Builds the suite's own code with AddressSanitizer in a folder of its own and runs, under it,
# the tests that feed the code hostile input: the fuzz test (TestFuzzMeshes), the readers'
# broken files (TestMeshReaders) and the filters' bad input (TestRobustness).
#   Testing/RunWithAddressSanitizer.sh [build folder (default: ./build-asan)] [fuzz seconds (60)]
# ParaView's own libraries are not instrumented (Debian's packages): a bad access inside VTK
# shows as a crash, which dig's readers already contain (digMeshReader.h), not as a report.
# Leak checking is off: VTK's singletons live until exit. Takes 10-15 minutes the first time
# on a 2-core machine (configure and about 40 files to compile).
set -euo pipefail

source_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${1:-$source_dir/build-asan}"
seconds="${2:-60}"
flags="-fsanitize=address -fno-omit-frame-pointer"

cmake -S "$source_dir" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address" \
  -DCMAKE_MODULE_LINKER_FLAGS="-fsanitize=address"
cmake --build "$build_dir" --target TestFuzzMeshes TestMeshReaders TestRobustness dig

export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1:halt_on_error=1"
export VTK_SMP_BACKEND_IN_USE="${VTK_SMP_BACKEND_IN_USE:-STDThread}"
cd "$build_dir"
./bin/TestMeshReaders
# The death tests of TestRobustness limit the address space, which AddressSanitizer's shadow
# memory cannot live with; they run in the ordinary build.
./bin/TestRobustness --gtest_filter='-Memory.*'
./bin/TestFuzzMeshes --seconds "$seconds" --minimum-cases 1000
echo "RunWithAddressSanitizer: no AddressSanitizer report"
