#!/usr/bin/env bash
# Installs exactly the Debian 12 packages nvd needs, skipping what is already installed.
# Usage: scripts/setup.sh [base|bench|fuzz]   (base includes libtorch, so that `make test` builds
# and runs the trainer nvd-train and its tests; bench is base under its old name; fuzz adds
# clang and libFuzzer for `make fuzz`)
set -euo pipefail
profile="${1:-base}"

base_packages=(
  build-essential cmake ccache pkg-config
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers glslang-tools spirv-tools
  libeigen3-dev libglm-dev libgtest-dev nlohmann-json3-dev libcli11-dev libtbb-dev
  libocct-foundation-dev libocct-modeling-data-dev libocct-modeling-algorithms-dev
  libocct-data-exchange-dev occt-misc
  zlib1g-dev
  libcgal-dev
  python3
  pybind11-dev python3-dev python3-numpy
  libtorch-dev  # nvd-train and tests/train's trainer tests, which CI must run
)
bench_packages=()  # libtorch, which nvd-bench's torch comparison needs, is in base
fuzz_packages=(clang libclang-rt-14-dev)  # make fuzz: clang 14 with libFuzzer

wanted=("${base_packages[@]}")
if [ "$profile" = "bench" ]; then wanted+=(${bench_packages[@]+"${bench_packages[@]}"}); fi
if [ "$profile" = "fuzz" ]; then wanted+=("${fuzz_packages[@]}"); fi

missing=()
for p in "${wanted[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "setup: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
