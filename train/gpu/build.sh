#!/usr/bin/env bash
# train/gpu/build.sh BUILD_DIR [--configure-only]: configures and builds the trainer-only
# project of train/gpu/CMakeLists.txt (nvd-train, nvd-unpack, nvd-torch-unet-bench) into
# BUILD_DIR, against the PyTorch of `python3` when it has one (torch.utils.cmake_prefix_path:
# a CUDA machine's), else against the system libtorch (Debian's libtorch-dev). Eigen, CLI11 and
# zlib come from the system, else from out/gpu-train/deps (unpacked from deps.tar.xz, which
# train/gpu/pack_data.sh writes; NVD_GPU_DEPS names another folder).
set -euo pipefail
usage() { echo "usage: train/gpu/build.sh BUILD_DIR [--configure-only]" >&2; exit 2; }
[[ $# -ge 1 && $# -le 2 ]] || usage
build=$1
configure_only=0
if [[ $# -eq 2 ]]; then [[ $2 == --configure-only ]] || usage; configure_only=1; fi
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
deps=${NVD_GPU_DEPS:-$root/out/gpu-train/deps}
if [[ ! -d $deps && -f $(dirname "$deps")/deps.tar.xz ]]; then
  mkdir -p "$deps"
  tar -xJf "$(dirname "$deps")/deps.tar.xz" -C "$deps"
fi

args=(-S "$root/train/gpu" -B "$build" -DCMAKE_BUILD_TYPE=Release -DNVD_GPU_DEPS="$deps")
if prefix=$(python3 -c 'import torch; print(torch.utils.cmake_prefix_path)' 2>/dev/null); then
  echo "train/gpu/build.sh: PyTorch $(python3 -c 'import torch; print(torch.__version__)') at $prefix"
  args+=(-DCMAKE_PREFIX_PATH="$prefix")
else
  echo "train/gpu/build.sh: python3 has no torch, using the system libtorch"
fi
start=$(date +%s)
cmake "${args[@]}"
[[ $configure_only -eq 1 ]] && exit 0
jobs=$(nproc 2>/dev/null || echo 2)
cmake --build "$build" -j "$jobs"
echo "train/gpu/build.sh: built in $(( $(date +%s) - start )) s with $jobs jobs: $build/nvd-train, $build/nvd-unpack, $build/nvd-torch-unet-bench"
