#!/usr/bin/env bash
# bench/gpu/prepare.sh [BUILD_DIR] [--kit DIR]: collects the GPU kit that bench/gpu/run.sh runs
# on a machine with a GPU but without nvd's dependencies (bench/gpu/README.md). It builds
# nothing: `cmake --build BUILD_DIR --target nvd-gpu-kit` builds the binaries and calls this.
# The kit (default out/gpu-kit, an ignored folder of the checkout):
#   bin/   nvd-bench-kit (as nvd-bench: no libtorch, no OpenCASCADE) and the GPU test binaries
#   lib/   the shared libraries they need past glibc (TBB, the Vulkan loader), and the Khronos
#          validation layer; lib/compat/ this machine's libstdc++ and libgcc_s, used there
#          only when the system's are too old; lib/glvnd/ libGLdispatch, for an NVIDIA driver
#          without it
#   layers/ the validation layer's manifest, pointing at lib/
#   data/  the demo cloud: 10k points of samples/flange-110004.step (`nvd gt`, as make demo)
# Then prints its size, which must fit the device tool's 64 MiB (with the checkout), and the
# device-tool call that runs it.
set -euo pipefail
die() { echo "prepare.sh: $*" >&2; exit 1; }

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=""
kit="$repo/out/gpu-kit"
while [ $# -gt 0 ]; do
  case "$1" in
    --kit) [ $# -ge 2 ] || die "--kit needs a folder"; kit="$2"; shift 2 ;;
    -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
    -*) die "unknown option $1" ;;
    *) [ -z "$build" ] || die "one BUILD_DIR only"; build="$1"; shift ;;
  esac
done
build=$(cd "${build:-$repo/build}" 2>/dev/null && pwd) || die "no build folder ${build:-$repo/build}"
mkdir -p "$kit"
kit=$(cd "$kit" && pwd)

# The binaries: nvd-bench-kit and the GPU tests of engine/, grid/, vkunet/ (CPU references in
# the same binaries). tests/net's tests never touch the GPU, so they stay here.
tests=(engine/test_engine_core engine/test_engine_memory_budget grid/test_grid_udf grid/test_grid_ccl
       grid/test_grid_cells vkunet/test_vkunet_ops vkunet/test_vkunet_winograd vkunet/test_vkunet_network
       vkunet/test_vkunet_shipped_weights)
bins=("$build/nvd-bench-kit")
for t in "${tests[@]}"; do bins+=("$build/tests/$t"); done
for b in "${bins[@]}"; do [ -x "$b" ] || die "$b is not built: cmake --build $build --target nvd-gpu-kit"; done
[ -x "$build/nvd" ] || die "$build/nvd is not built (it samples the demo cloud): cmake --build $build --target nvd"

rm -rf "$kit/bin" "$kit/lib" "$kit/layers"
mkdir -p "$kit/bin" "$kit/lib/compat" "$kit/lib/glvnd" "$kit/layers" "$kit/data"
cp "$build/nvd-bench-kit" "$kit/bin/nvd-bench"
for t in "${tests[@]}"; do cp "$build/tests/$t" "$kit/bin/"; done
strip --strip-unneeded "$kit"/bin/*

# Shared libraries past glibc: into lib/. libstdc++/libgcc_s: into lib/compat/, which run.sh
# adds only if a binary fails to load without it (a newer system copy must win, since the
# NVIDIA driver and the layer load it too).
system_lib='^(linux-vdso|libc|libm|libdl|libpthread|librt|ld-linux-x86-64)\.so'
compat_lib='^(libstdc\+\+|libgcc_s)\.so'
layer_so=/usr/lib/x86_64-linux-gnu/libVkLayer_khronos_validation.so
layer_json=/usr/share/vulkan/explicit_layer.d/VkLayer_khronos_validation.json
[ -f "$layer_so" ] && [ -f "$layer_json" ] || die "no Khronos validation layer here (Debian: vulkan-validationlayers)"
for f in "$kit"/bin/* "$layer_so"; do
  ldd "$f" | awk '/=>/ {print $1, $3}'
done | sort -u | while read -r name path; do
  [ -f "$path" ] || die "$name: not found for the kit"
  if [[ "$name" =~ $system_lib ]]; then continue; fi
  if [[ "$name" =~ $compat_lib ]]; then cp -L "$path" "$kit/lib/compat/$name"; else cp -L "$path" "$kit/lib/$name"; fi
  echo "$name from $(readlink -f "$path")" >> "$kit/lib/SOURCES.txt"
done
[ -f "$kit/lib/libvulkan.so.1" ] || die "the binaries do not load libvulkan.so.1: ldd found no Vulkan loader"
cp "$layer_so" "$kit/lib/"
# The NVIDIA Vulkan driver (libGLX_nvidia) links glvnd's dispatcher; run.sh uses this copy only
# where the machine has none.
glvnd=/usr/lib/x86_64-linux-gnu/libGLdispatch.so.0
[ -f "$glvnd" ] || die "no $glvnd here (Debian: libglvnd0)"
cp -L "$glvnd" "$kit/lib/glvnd/"
echo "libGLdispatch.so.0 from $(readlink -f "$glvnd")" >> "$kit/lib/SOURCES.txt"
echo "libVkLayer_khronos_validation.so from $(readlink -f "$layer_so")" >> "$kit/lib/SOURCES.txt"
# The manifest names the library relative to itself, so the kit works wherever it is unpacked.
python3 - "$layer_json" "$kit/layers/VkLayer_khronos_validation.json" <<'PY'
import json, sys
manifest = json.load(open(sys.argv[1]))
manifest["layer"]["library_path"] = "../lib/libVkLayer_khronos_validation.so"
json.dump(manifest, open(sys.argv[2], "w"), indent=1)
PY

# The demo cloud, as make demo samples it (scripts/demo.sh); kept while the sample is older.
cloud="$kit/data/flange-points.ply"
if [ ! -s "$cloud" ] || [ "$repo/samples/flange-110004.step" -nt "$cloud" ]; then
  rm -rf "$kit/data/gt"
  "$build/nvd" gt "$repo/samples/flange-110004.step" -o "$kit/data/gt" --points 10000 > "$kit/data/gt.log" 2>&1 ||
    { cat "$kit/data/gt.log" >&2; die "nvd gt failed on the sample"; }
  cp "$kit/data/gt/points.ply" "$cloud"
  rm -rf "$kit/data/gt" "$kit/data/gt.log"
fi
# Eigen, CLI11 and zlib for the libtorch bench's build there (train/gpu/build.sh), which a
# machine with only PyTorch lacks.
bash "$repo/train/gpu/pack_deps.sh" "$kit/deps.tar.xz"

{
  echo "nvd GPU kit, prepared $(date -u +%Y-%m-%dT%H:%M:%SZ) on $(uname -srm)"
  echo "source: $(git -C "$repo" rev-parse --short HEAD 2>/dev/null || echo unknown)$(git -C "$repo" diff --quiet 2>/dev/null || echo ' (with local changes)')"
  echo "build: $build"
  echo "glibc here: $(ldd --version | head -1)"
  echo "files:"
  (cd "$kit" && find . -type f ! -name MANIFEST.txt | sort | while read -r f; do printf '  %10d %s\n' "$(stat -c %s "$f")" "$f"; done)
} > "$kit/MANIFEST.txt"

kit_bytes=$(du -sb "$kit" | cut -f1)
# What the device tool sends besides: the checkout's tracked and untracked-not-ignored files.
tree_bytes=$(cd "$repo" && git ls-files -co --exclude-standard -z | xargs -0 stat -c %s 2>/dev/null | awk '{s += $1} END {print s + 0}')
mib() { awk -v b="$1" 'BEGIN {printf "%.1f MiB", b / 1048576}'; }
echo "kit: $kit, $(mib "$kit_bytes") (binaries $(mib "$(du -sb "$kit/bin" | cut -f1)"), libraries $(mib "$(du -sb "$kit/lib" | cut -f1)"))"
echo "with the checkout's $(mib "$tree_bytes"): $(mib $((kit_bytes + tree_bytes))) of the device tool's 64 MiB"
[ $((kit_bytes + tree_bytes)) -le $((64 * 1048576)) ] || die "over 64 MiB: the device tool would refuse it"
rel=${kit#"$repo"/}
if [ "$rel" = "$kit" ]; then
  echo "note: $kit is outside the checkout; the device tool carries only paths inside it"
else
  git -C "$repo" check-ignore -q "$rel" || echo "note: $rel is not ignored by git; carry needs an ignored path"
  echo "device tool: run with carry [\"$rel\"], timeout_s 600 and the command"
  echo "  bash bench/gpu/run.sh --kit $rel --out \"\$OUT\""
fi
