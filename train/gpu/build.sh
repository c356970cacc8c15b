#!/usr/bin/env bash
# train/gpu/build.sh BUILD_DIR [--configure-only] [-- CMAKE_ARGS...]: configures and builds
# the trainer-only project of train/gpu/CMakeLists.txt (nvd-train, nvd-unpack, nvd-torch-unet-bench) into
# BUILD_DIR, against the PyTorch of `python3` when it has one (torch.utils.cmake_prefix_path:
# a CUDA machine's), else against the system libtorch (Debian's libtorch-dev). Eigen, CLI11 and
# zlib come from the system, else from deps.tar.xz (train/gpu/pack_data.sh writes it; default
# out/gpu-train/deps.tar.xz, NVD_GPU_DEPS_ARCHIVE names another), unpacked into BUILD_DIR/deps.
set -euo pipefail
# Arguments after -- go to cmake (e.g. -DCMAKE_DISABLE_FIND_PACKAGE_TBB=ON to build as on a
# machine without TBB).
usage() { echo "usage: train/gpu/build.sh BUILD_DIR [--configure-only] [-- CMAKE_ARGS...]" >&2; exit 2; }
[[ $# -ge 1 ]] || usage
build=$1
shift
configure_only=0
if [[ $# -ge 1 && $1 == --configure-only ]]; then configure_only=1; shift; fi
extra=()
if [[ $# -ge 1 ]]; then [[ $1 == -- ]] || usage; shift; extra=("$@"); fi
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
archive=${NVD_GPU_DEPS_ARCHIVE:-$root/out/gpu-train/deps.tar.xz}
deps=$build/deps
if [[ -f $archive && ! -d $deps ]]; then
  mkdir -p "$deps.tmp"
  tar -xJf "$archive" -C "$deps.tmp"
  mv "$deps.tmp" "$deps"
fi

args=(-S "$root/train/gpu" -B "$build" -DCMAKE_BUILD_TYPE=Release -DNVD_GPU_DEPS="$deps")
if prefix=$(python3 -c 'import torch; print(torch.utils.cmake_prefix_path)' 2>/dev/null); then
  echo "train/gpu/build.sh: PyTorch $(python3 -c 'import torch; print(torch.__version__)') at $prefix"
  args+=(-DCMAKE_PREFIX_PATH="$prefix")
else
  echo "train/gpu/build.sh: python3 has no torch, using the system libtorch"
fi
# PyTorch's CMake files look for the CUDA toolkit through nvcc; CUDA installs often leave it
# off PATH.
if ! command -v nvcc > /dev/null && [[ -x /usr/local/cuda/bin/nvcc ]]; then
  export PATH=/usr/local/cuda/bin:$PATH
fi
start=$(date +%s)
cmake "${args[@]}" "${extra[@]}"
[[ $configure_only -eq 1 ]] && exit 0
jobs=$(nproc 2>/dev/null || echo 2)
cmake --build "$build" -j "$jobs"
echo "train/gpu/build.sh: built in $(( $(date +%s) - start )) s with $jobs jobs: $build/nvd-train, $build/nvd-unpack, $build/nvd-torch-unet-bench"
