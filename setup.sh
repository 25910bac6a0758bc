#!/usr/bin/env bash
# Set up a Debian 12 machine for the DIG suite, build it, and run it.
#   ./setup.sh demo   install what is missing, build, run the main job on Data/mug.vtp
#   ./setup.sh test   install what is missing, build, run the whole test suite (ctest); then
#                     build the VTK-only configuration (DIG_BUILD_PLUGIN OFF) against ParaView's
#                     bundled VTK as a VTK without ParaView, and run its tests
# Run as root (apt-get). Idempotent: installed packages are not fetched again.
# DIG_BUILD_DIR overrides the build folder (default: ./build); the VTK-only build goes next to
# it, in <build folder>-vtk.
set -euo pipefail

mode="${1:-demo}"
case "$mode" in
  demo|test) ;;
  *) echo "usage: $0 demo|test" >&2; exit 2 ;;
esac
source_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build_dir="${DIG_BUILD_DIR:-$source_dir/build}"

# ParaView 5.11's SDK and what find_package(ParaView) needs beyond paraview-dev's own
# dependencies (Documentation/Design.md section 11), the test tools (clang-format for
# TestFormatting), OpenVDB (the surface-voxelizer benchmark's nearest outside alternative),
# and Xvfb for the GUI test.
packages=(
  build-essential cmake ninja-build pkg-config
  paraview paraview-dev python3-paraview
  qtbase5-dev qttools5-dev libqt5svg5-dev libqt5opengl5-dev qtxmlpatterns5-dev-tools
  libutfcpp-dev libxt-dev libhdf5-dev libogg-dev libtheora-dev libtiff-dev libpng-dev
  libjpeg-dev zlib1g-dev liblzma-dev liblz4-dev libxml2-dev libnetcdf-dev libglew-dev
  libgl2ps-dev libgdal-dev libfreetype-dev libavcodec-dev libavformat-dev libswscale-dev
  libavutil-dev libeigen3-dev libexpat1-dev libboost-dev mpi-default-dev python3-mpi4py
  libdouble-conversion-dev libx11-dev libgl-dev libpython3-dev
  libgtest-dev ccache clang-format
  libopenvdb-dev
  xvfb xauth
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done
if [ "${#missing[@]}" -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "setup.sh: missing Debian packages (${missing[*]}); run as root to install them." >&2
    exit 1
  fi
  echo "setup.sh: installing ${#missing[@]} Debian packages: ${missing[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# ParaView's vtkSMPTools defaults to the sequential backend; OpenMPI refuses root without these.
export VTK_SMP_BACKEND_IN_USE="${VTK_SMP_BACKEND_IN_USE:-STDThread}"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

# ccache: the VTK-only build compiles the same sources against the same VTK headers as the main
# one, so its compilations are cache hits. The two build folders are siblings, and ccache rewrites
# absolute paths below CCACHE_BASEDIR to relative ones: their compile commands are then equal.
common_dir="$source_dir"
while [ "$common_dir" != / ] && [[ "$build_dir/" != "$common_dir/"* ]]; do
  common_dir="$(dirname "$common_dir")"
done
if [ "$common_dir" != / ]; then
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$common_dir}"
fi
launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)

# DIG_BUILD_PLUGIN ON: this build needs ParaView, and fails rather than build without the plugin.
cmake -S "$source_dir" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DDIG_BUILD_PLUGIN=ON \
  "${launcher[@]}"
cmake --build "$build_dir" --parallel "$(nproc)"

if [ "$mode" = demo ]; then
  output_dir="$source_dir/output"
  mkdir -p "$output_dir"
  "$build_dir/bin/dig" "$source_dir/Data/mug.vtp" --output "$output_dir"
else
  (cd "$build_dir" && ctest --output-on-failure --parallel 2 --label-exclude benchmark)

  # The VTK-only configuration (README "C++ with VTK only"): the VTK that ParaView's own package
  # found (lib/cmake/paraview-5.11/vtk) serves as a VTK without ParaView; its tests are the C++
  # tests, the plain-VTK Python test, and TestInstall with the example project.
  vtk_dir="$(sed -n 's/^VTK_DIR:[A-Z]*=//p' "$build_dir/CMakeCache.txt")"
  vtk_build_dir="$build_dir-vtk"
  echo "setup.sh: the VTK-only configuration against $vtk_dir, in $vtk_build_dir"
  cmake -S "$source_dir" -B "$vtk_build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DDIG_BUILD_PLUGIN=OFF -DVTK_DIR="$vtk_dir" "${launcher[@]}"
  cmake --build "$vtk_build_dir" --parallel "$(nproc)"
  (cd "$vtk_build_dir" && ctest --output-on-failure --parallel 2 --label-exclude benchmark)
fi
