#!/usr/bin/env bash
# bench/gpu/run.sh [--local] [--kit DIR] [--out DIR] [--budget SECONDS]
# The prepared GPU check (bench/gpu/README.md): runs the kit of bench/gpu/prepare.sh on a machine
# with an NVIDIA GPU, in one command, and writes what it measured to OUT (default $OUT, else
# out/gpu-results):
#   gpu-results.md     the tables: environment, devices, tests, U-Net patches/s, stage times
#   gpu-results.jsonl  one JSON row per step (status, seconds, the step's own JSON output)
#   gpu-log.txt        every step's command and output
# The steps: `nvd-bench devices`; the engine, grid and network GPU tests (their CPU references
# inside); `nvd-bench unet` (Vulkan, fp32: Winograd and direct) and the libtorch bench if
# train/gpu/build.sh is there; `nvd-bench stages` on the demo cloud at 256^3 and 512^3. Each
# step has its own timeout inside the whole budget (default 540 s) and the results are
# rewritten after every step, so a hang or a crash loses that step only. Exits 1 when a step
# failed or timed out.
# --local: the same steps on this machine's Vulkan driver (lavapipe) with small sizes (64^3 and
# 96^3, a few patches, the quick tests), as the test suite runs it (tests/gpukit).
set -uo pipefail
die() { echo "run.sh: $*" >&2; exit 2; }

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
local_mode=0
kit="$repo/out/gpu-kit"
out="${OUT:-$repo/out/gpu-results}"
budget=540
while [ $# -gt 0 ]; do
  case "$1" in
    --local) local_mode=1; shift ;;
    --kit) [ $# -ge 2 ] || die "--kit needs a folder"; kit="$2"; shift 2 ;;
    --out) [ $# -ge 2 ] || die "--out needs a folder"; out="$2"; shift 2 ;;
    --budget) [[ "${2:-}" =~ ^[0-9]+$ ]] || die "--budget needs seconds"; budget="$2"; shift 2 ;;
    -h|--help) sed -n '2,18p' "$0"; exit 0 ;;
    *) die "unknown argument $1" ;;
  esac
done
[ -f "$kit/bin/nvd-bench" ] || die "no kit at $kit (bash bench/gpu/prepare.sh builds it)"
chmod +x "$kit"/bin/* 2> /dev/null  # a copy may have lost the modes
# The interpreter itself, not a version manager's shim (pyenv's adds 0.3 s to each of ~40 calls).
py=$(python3 -c 'import sys; print(sys.executable)' 2> /dev/null) || die "python3 is needed for the results file"
kit=$(cd "$kit" && pwd)
mkdir -p "$out" || die "cannot write $out"
out=$(cd "$out" && pwd)
cd "$repo" || die "no checkout at $repo"
work=$(mktemp -d "${TMPDIR:-/tmp}/nvd-gpu.XXXXXX") || die "no temporary folder"
trap 'rm -rf "$work"' EXIT
results="$repo/bench/gpu/results.py"
jsonl="$out/gpu-results.jsonl"
log="$out/gpu-log.txt"
: > "$jsonl"
: > "$log"
start=$(date +%s)
mode=$([ $local_mode = 1 ] && echo local || echo gpu)

# Lines about the machine and the Vulkan setup: the results file's first table.
env_note() {
  echo "env: $*" >> "$log"
  record --name env --status ok --note "$*"
}

# results.py add, rewriting gpu-results.md after the row.
record() { "$py" "$results" add "$jsonl" --md "$out/gpu-results.md" --mode "$mode" "$@"; }

# step NAME TIMEOUT CMD...: CMD under its timeout (cut to what is left of the budget), its
# stdout kept for the results, both streams in the log; never stops the run.
step() {
  local name=$1 limit=$2
  shift 2
  local left=$((budget - ($(date +%s) - start) - 10))
  if [ "$left" -lt 5 ]; then
    record --name "$name" --status skipped --note "the ${budget} s budget is spent"
    return
  fi
  [ "$limit" -le "$left" ] || limit=$left
  echo "== $name (timeout ${limit} s): $*" >> "$log"
  local t0 t1 rc status
  t0=$(date +%s.%N)
  timeout -k 5 "$limit" "$@" > "$work/stdout" 2> "$work/stderr"
  rc=$?
  t1=$(date +%s.%N)
  cat "$work/stdout" "$work/stderr" >> "$log"
  case $rc in
    0) status=ok ;;
    124|137) status=timeout ;;
    *) status=failed ;;
  esac
  echo "-- $name: $status (exit $rc)" >> "$log"
  record --name "$name" --status "$status" --rc "$rc" --seconds "$(awk -v a="$t0" -v b="$t1" 'BEGIN {printf "%.2f", b - a}')" \
    --stdout "$work/stdout" --stderr "$work/stderr"
}

skip() {
  echo "== $1: skipped: $2" >> "$log"
  record --name "$1" --status skipped --note "$2"
}

# ---- libraries and the Vulkan driver -------------------------------------------------------
# The ld cache, read once (a grep that stops early would fail a pipe under pipefail).
ld_cache=$({ command -v ldconfig > /dev/null && ldconfig -p || /sbin/ldconfig -p; } 2> /dev/null)
system_ld_path="${LD_LIBRARY_PATH:-}"
export LD_LIBRARY_PATH="$kit/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
env_note "mode $mode; $(uname -srm); $(ldd --version 2>&1 | head -1)"
env_note "kit: $(sed -n 2p "$kit/MANIFEST.txt" 2>/dev/null), $(du -sh "$kit" | cut -f1)"
if ! "$kit/bin/nvd-bench" --help > "$work/probe" 2>&1; then
  # Only when the system's libstdc++ is older than the build machine's: the newer one must
  # win otherwise, since the driver and the validation layer load it too.
  export LD_LIBRARY_PATH="$kit/lib:$kit/lib/compat${LD_LIBRARY_PATH#"$kit/lib"}"
  env_note "the system's libstdc++/libgcc_s do not load the kit ($(head -c 200 "$work/probe" | tr '\n' ' ')): using the kit's lib/compat"
fi
env_note "Vulkan loader: the kit's ($(grep -m1 '^libvulkan' "$kit/lib/SOURCES.txt" 2>/dev/null || echo lib/libvulkan.so.1)); the system's: $(grep -m1 -o 'libvulkan.so.1 .*=> .*' <<< "$ld_cache" || echo none)"
export VK_LAYER_PATH="$kit/layers"
env_note "validation layer: $kit/layers (NVD_VALIDATION=1 in the tests)"

# The NVIDIA ICD: its manifest where the loader looks, else one written for libGLX_nvidia.so.0.
nvidia_library() {
  local p d
  p=$(awk '/libGLX_nvidia\.so\.0 .*x86-64/ {print $NF; exit}' <<< "$ld_cache")
  [ -n "$p" ] && { echo "$p"; return; }
  for d in /usr/lib/x86_64-linux-gnu /usr/lib64 /usr/local/nvidia/lib64 /usr/local/nvidia/lib /usr/lib; do
    [ -e "$d/libGLX_nvidia.so.0" ] && { echo "$d/libGLX_nvidia.so.0"; return; }
  done
}
setup_nvidia_icd() {
  local d icd="" lib
  for d in /usr/share/vulkan/icd.d /etc/vulkan/icd.d /usr/local/share/vulkan/icd.d /usr/local/nvidia/share/vulkan/icd.d; do
    [ -f "$d/nvidia_icd.json" ] && { icd="$d/nvidia_icd.json"; break; }
  done
  lib=$(nvidia_library)
  # The driver's own libraries sit beside it, and a folder outside the ld cache is not searched.
  if [ -n "$lib" ] && ! grep -q "=> $lib\$" <<< "$ld_cache"; then
    export LD_LIBRARY_PATH="$LD_LIBRARY_PATH:$(dirname "$lib")"
  fi
  # libGLX_nvidia needs glvnd's libGLdispatch, which a bare image may lack: the kit has Debian's.
  if [ -n "$lib" ] && ldd "$lib" 2> /dev/null | grep -q 'libGLdispatch.so.0 => not found'; then
    export LD_LIBRARY_PATH="$LD_LIBRARY_PATH:$kit/lib/glvnd"
    env_note "libGLdispatch.so.0: not on this machine, the kit's (lib/glvnd)"
  fi
  [ -n "$lib" ] && env_note "$lib needs, not found: $(ldd "$lib" 2>&1 | awk '/not found/ {printf "%s ", $1}' | grep . || echo nothing)"
  if [ -n "$icd" ]; then
    env_note "NVIDIA ICD: $icd (library ${lib:-not found by name, as the manifest says})"
  elif [ -n "$lib" ]; then
    icd="$work/icd/nvidia_icd.json"
    mkdir -p "$work/icd"
    printf '{"file_format_version": "1.0.0", "ICD": {"library_path": "%s", "api_version": "1.3.0"}}\n' "$lib" > "$icd"
    env_note "NVIDIA ICD: no nvidia_icd.json installed; wrote $icd for $lib"
  else
    env_note "NVIDIA ICD: none found (no nvidia_icd.json, no libGLX_nvidia.so.0): the steps run on whatever the loader finds"
    return
  fi
  export VK_DRIVER_FILES="$icd" VK_ICD_FILENAMES="$icd"
}
if [ $local_mode = 1 ]; then
  env_note "Vulkan driver: this machine's (VK_DRIVER_FILES=${VK_DRIVER_FILES:-unset})"
else
  setup_nvidia_icd
  command -v nvidia-smi > /dev/null && env_note "nvidia-smi: $(nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader 2>&1 | head -1)"
fi
export NVD_SOURCE_DIR="$repo"  # the shipped-weights test's weights/, in this checkout

# ---- the steps ------------------------------------------------------------------------------
bench="$kit/bin/nvd-bench"
weights="$repo/weights/nvdnet.nvdw"
cloud="$kit/data/flange-points.ply"
step devices 60 "$bench" devices

# Local: the tests lavapipe runs in a few seconds each (the suite runs the rest).
quick='-*BeyondTheStorageBufferRange:*LargestSize257:*WholeGridMatchesCpuBackend:*MatchesCpuReferenceDepth4:*SplitsBatchesIntoChunks:*PairEqualsTheTwoSingleComputations:*LargeCloudsAreThinned'
for t in test_engine_core test_engine_memory_budget test_grid_udf test_grid_ccl test_grid_cells test_vkunet_ops \
         test_vkunet_winograd test_vkunet_network test_vkunet_shipped_weights; do
  if [ $local_mode = 1 ]; then
    step "$t" 60 "$kit/bin/$t" --gtest_filter="$quick"
  else
    step "$t" 120 "$kit/bin/$t"
  fi
done

# The U-Net: the shipped weights, the same synthetic patches for every runner; the CPU
# reference only checks the first few (max_abs_err_*_vs_cpu_ref). The libtorch bench (last)
# should time as many patches in batches as large.
if [ $local_mode = 1 ]; then
  unet_patches=4 unet_batch=4 unet_repeats=1 unet_checked=1
else
  unet_patches=512 unet_batch=16 unet_repeats=3 unet_checked=4
fi
step unet-vulkan $([ $local_mode = 1 ] && echo 60 || echo 150) "$bench" unet --weights "$weights" \
  --patches $unet_patches --batch $unet_batch --repeats $unet_repeats --reference-patches $unet_checked \
  --runners vulkan,vulkan_direct

# The GPU half of a reconstruction on the demo cloud: UDF, boundary (rule, network), cells.
if [ $local_mode = 1 ]; then
  step stages-64 60 "$bench" stages --input "$cloud" --weights "$weights" --resolution 64 --boundary analytic,nvd --rounds 2
  step stages-96 60 "$bench" stages --input "$cloud" --weights "$weights" --resolution 96 --boundary analytic,nvd --rounds 1
else
  step stages-256 150 "$bench" stages --input "$cloud" --weights "$weights" --resolution 256 --boundary analytic,nvd --rounds 2
  step stages-512 200 "$bench" stages --input "$cloud" --weights "$weights" --resolution 512 --boundary analytic,nvd --rounds 1
fi

# libtorch on the same GPU, last: its build may take what is left of the budget. Without the
# kit's libraries on the path, which are for nvd's binaries. Locally only when asked: a libtorch
# build would take the test suite's two cores for minutes.
if [ $local_mode = 1 ] && [ "${NVD_GPU_LOCAL_TORCH:-0}" != 1 ]; then
  skip unet-torch "local mode (NVD_GPU_LOCAL_TORCH=1 builds and runs it)"
elif [ -f "$repo/train/gpu/build.sh" ]; then
  step torch-build 240 env LD_LIBRARY_PATH="$system_ld_path" NVD_GPU_DEPS_ARCHIVE="$kit/deps.tar.xz" \
    bash "$repo/train/gpu/build.sh" "$work/torch"
  if [ -x "$work/torch/nvd-torch-unet-bench" ]; then
    step unet-torch 120 env LD_LIBRARY_PATH="$system_ld_path" "$work/torch/nvd-torch-unet-bench" --weights "$weights" \
      --device "$([ $local_mode = 1 ] && echo cpu || echo cuda)" --batch $unet_batch --json
  else
    skip unet-torch "train/gpu/build.sh made no nvd-torch-unet-bench"
  fi
else
  skip unet-torch "train/gpu/build.sh not present"
fi

env_note "whole run: $(($(date +%s) - start)) s"
echo "results: $out/gpu-results.md"
"$py" "$results" check "$jsonl"
