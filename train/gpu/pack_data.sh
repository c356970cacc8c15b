#!/usr/bin/env bash
# train/gpu/pack_data.sh BUILD_DIR OUT_DIR [options]: everything a CUDA machine without
# OpenCASCADE, Vulkan and TBB needs besides the git tree, in OUT_DIR (carry that one folder):
#   deps.tar.xz  the headers of Eigen and CLI11 and zlib's headers and static library, from this
#                machine, for when that one lacks them (train/gpu/build.sh unpacks it);
#   val.nvdz     the validation parts (seeds 100000..., 8 patches each: the fixed set of
#                weights/README.md), as a training pack (train/patch_pack.h);
#   train.nvdz   train parts from --train-first on, as many as fit in what --max-mib leaves.
# BUILD_DIR is a full nvd build holding nvd-pack. Resumable: packs that exist are appended to.
# Options: --max-mib M (60: all three files together), --val-count N (80),
#          --train-first S (0), --train-count N (99999: until full), --patches-per-part P (32),
#          --jobs J (2).
set -euo pipefail
usage() { echo "usage: train/gpu/pack_data.sh BUILD_DIR OUT_DIR [--max-mib M] [--val-count N] [--train-first S] [--train-count N] [--patches-per-part P] [--jobs J]" >&2; exit 2; }
[[ $# -ge 2 ]] || usage
build=$1 out=$2
shift 2
max_mib=60 val_count=80 train_first=0 train_count=99999 per_part=32 jobs=2
while [[ $# -gt 0 ]]; do
  [[ $# -ge 2 ]] || usage
  case $1 in
    --max-mib) max_mib=$2 ;;
    --val-count) val_count=$2 ;;
    --train-first) train_first=$2 ;;
    --train-count) train_count=$2 ;;
    --patches-per-part) per_part=$2 ;;
    --jobs) jobs=$2 ;;
    *) usage ;;
  esac
  shift 2
done
[[ -x $build/nvd-pack ]] || { echo "train/gpu/pack_data.sh: $build/nvd-pack not found (build the nvd-pack target)" >&2; exit 1; }
mkdir -p "$out"
mib() { awk -v b="$(stat -c %s "$1")" 'BEGIN { printf "%.3f", b / 1048576 }'; }

bash "$(dirname "${BASH_SOURCE[0]}")/pack_deps.sh" "$out/deps.tar.xz"
echo "deps.tar.xz: $(mib "$out/deps.tar.xz") MiB"

"$build/nvd-pack" --out "$out/val.nvdz" --split val --first 100000 --count "$val_count" --patches-per-part 8 \
  --jobs "$jobs" --max-mib "$max_mib" | tail -n 1
left=$(awk -v m="$max_mib" -v a="$(stat -c %s "$out/deps.tar.xz")" -v b="$(stat -c %s "$out/val.nvdz")" \
  'BEGIN { printf "%.4f", m - (a + b) / 1048576 }')
awk -v l="$left" 'BEGIN { exit !(l > 0.1) }' || { echo "train/gpu/pack_data.sh: --max-mib $max_mib leaves no room for train parts" >&2; exit 1; }
"$build/nvd-pack" --out "$out/train.nvdz" --split train --first "$train_first" --count "$train_count" \
  --patches-per-part "$per_part" --jobs "$jobs" --max-mib "$left" | tail -n 1
total=$(du -cb "$out/deps.tar.xz" "$out/val.nvdz" "$out/train.nvdz" | tail -n 1 | cut -f1)
echo "train/gpu/pack_data.sh: $out holds $(awk -v b="$total" 'BEGIN { printf "%.2f", b / 1048576 }') MiB (limit $max_mib)"
