#!/usr/bin/env bash
# train/gpu/run.sh [options]: the one command of a GPU training run (docs/training.md, "On a
# CUDA machine"). Builds the trainer-only project (train/gpu/build.sh), unpacks the packs of
# train/gpu/pack_data.sh (validation first; the train parts go on unpacking on the spare cores
# while the fit runs, which rescans train/ every epoch), trains the paper's width-16 network for
# --minutes, exports the best network as .nvdw with its parity folder, evaluates it on the
# validation patches and times it (nvd-torch-unet-bench); the results go to --out.
# Run it again to train on: the build, the unpacked files and the run folder are kept under
# --work and the fit resumes from its checkpoint.
#
#   --minutes N       training minutes of this invocation (6)
#   --budget N        minutes the whole command may take (9: a device command gets 10); the fit
#                     is cut to what the budget leaves after building and unpacking, less one
#                     minute for the export
#   --out DIR         results ($OUT)
#   --data DIR        the packs (out/gpu-train)    --work DIR   build, data, run (out/gpu-work)
#   --bin DIR         use nvd-train, nvd-unpack and nvd-torch-unet-bench from DIR, no build
#   --width W (16) --batch B (16) --lr L (1e-4) --device D (cuda) --threads T (cores/4, at least 2)
#   --val-every N (500) --checkpoint-every N (500) --start-files N (64: train files unpacked
#                     before the fit starts)
#   --local           the two-minute CPU mode of the test suite: width 4, batch 2, 0.4 minutes,
#                     device cpu, 2 threads, validation and checkpoints every 20 steps
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
usage() { echo "usage: train/gpu/run.sh [--minutes N] [--budget N] [--out DIR] [--data DIR] [--work DIR] [--bin DIR] [--width W] [--batch B] [--lr L] [--device D] [--threads T] [--val-every N] [--checkpoint-every N] [--start-files N] [--local]" >&2; exit 2; }
cores=$(nproc 2>/dev/null || echo 2)
minutes=6 budget=9 out=${OUT:-} data=$root/out/gpu-train work="" bin=""
# The fit's CPU side only assembles batches (a few ms a step on 4 threads); the other cores
# unpack the train parts meanwhile.
width=16 batch=16 lr=1e-4 device=cuda threads=$(( cores >= 8 ? cores / 4 : 2 )) val_every=500 checkpoint_every=500
start_files=64 local_mode=0
while [[ $# -gt 0 ]]; do
  case $1 in
    --local) local_mode=1; width=4 batch=2 minutes=0.4 device=cpu threads=2 val_every=20 checkpoint_every=20
             start_files=1; shift; continue ;;
  esac
  [[ $# -ge 2 ]] || usage
  case $1 in
    --minutes) minutes=$2 ;; --budget) budget=$2 ;; --out) out=$2 ;; --data) data=$2 ;; --work) work=$2 ;;
    --bin) bin=$2 ;; --width) width=$2 ;; --batch) batch=$2 ;; --lr) lr=$2 ;; --device) device=$2 ;;
    --threads) threads=$2 ;; --val-every) val_every=$2 ;; --checkpoint-every) checkpoint_every=$2 ;;
    --start-files) start_files=$2 ;;
    *) usage ;;
  esac
  shift 2
done
fail() { echo "train/gpu/run.sh: error: $*" >&2; exit 1; }
[[ -n $out ]] || fail "no --out folder and \$OUT is not set"
work=${work:-$root/out/gpu-work}
for pack in val.nvdz train.nvdz; do
  [[ -f $data/$pack ]] || fail "$data/$pack not found (train/gpu/pack_data.sh writes it)"
done
mkdir -p "$out" "$work"
exec > >(tee -a "$out/run.log") 2>&1
tee_pid=$!
start=$(date +%s)
elapsed() { echo $(( $(date +%s) - start )); }
echo "train/gpu/run.sh $(date -u +%FT%TZ): width $width, batch $batch, lr $lr, $minutes minutes on $device, $cores cores"

if [[ -z $bin ]]; then
  bin=$work/build
  # The whole build log comes back with the results when the build fails.
  NVD_GPU_DEPS_ARCHIVE=$data/deps.tar.xz "$root/train/gpu/build.sh" "$bin" > "$work/build.log" 2>&1 ||
    { cp "$work/build.log" "$out/"; tail -n 30 "$work/build.log"; fail "the build failed ($out/build.log)"; }
  echo "build: $(elapsed) s"
fi
for tool in nvd-train nvd-unpack nvd-torch-unet-bench; do
  [[ -x $bin/$tool ]] || fail "$bin/$tool not found"
done

"$bin/nvd-unpack" --pack "$data/val.nvdz" --out "$work/data" --split val --jobs "$cores"
unpack_jobs=$(( cores > threads + 1 ? cores - threads : 1 ))
"$bin/nvd-unpack" --pack "$data/train.nvdz" --out "$work/data" --split train --jobs "$unpack_jobs" &
unpacker=$!
# The first epoch is the files there when the fit starts: wait for a few, or for all.
while kill -0 "$unpacker" 2>/dev/null &&
      [[ $(find "$work/data/train" -name '*.nvdp' | wc -l) -lt $start_files ]]; do sleep 1; done
if ! kill -0 "$unpacker" 2>/dev/null; then wait "$unpacker" || fail "nvd-unpack failed"; unpacker=""; fi
echo "unpacked: $(find "$work/data/train" -name '*.nvdp' | wc -l) train files so far, $(elapsed) s"

fit_minutes=$(awk -v m="$minutes" -v b="$budget" -v e="$(elapsed)" \
  'BEGIN { f = b - e / 60 - 1; if (f > m) f = m; if (f < 0.05) f = 0.05; printf "%.4f", f }')
echo "fit: $fit_minutes minutes"
set +e
"$bin/nvd-train" fit --data "$work/data" --run "$work/run" --width "$width" --batch "$batch" --lr "$lr" \
  --device "$device" --threads "$threads" --val-every "$val_every" --checkpoint-every "$checkpoint_every" \
  --hours "$(awk -v f="$fit_minutes" 'BEGIN { printf "%.6f", f / 60 }')" --seed 1 | tee -a "$work/fit.log"
fit_status=${PIPESTATUS[0]}
set -e
[[ $fit_status -eq 0 || $fit_status -eq 130 || $fit_status -eq 143 ]] || fail "nvd-train fit failed ($fit_status)"
if [[ -n $unpacker ]]; then
  if kill -0 "$unpacker" 2>/dev/null; then
    kill "$unpacker" 2>/dev/null || true
    echo "the train split was still unpacking: stopped (the next run.sh goes on with it)"
  fi
  wait "$unpacker" 2>/dev/null || true
fi

which=best
[[ -f $work/run/best.pt ]] || which=last
"$bin/nvd-train" export --run "$work/run" --which "$which" --out "$out/nvdnet-gpu.nvdw" --parity "$out/nvdnet-gpu-parity"
"$bin/nvd-train" evaluate --weights "$out/nvdnet-gpu.nvdw" --data "$work/data/val" --device "$device" --batch "$batch" \
  --threads "$threads" | tee "$out/evaluate.txt"
bench_args=(--seconds 2 --batch "$batch")
[[ $local_mode -eq 1 ]] && bench_args=(--seconds 0.2 --modes fp32 --batch 2)
"$bin/nvd-torch-unet-bench" --weights "$out/nvdnet-gpu.nvdw" --device "$device" --json "${bench_args[@]}" > "$out/bench.jsonl"
cat "$out/bench.jsonl"
cp "$work/run/train.csv" "$work/run/val.csv" "$work/fit.log" "$out/"
echo "train/gpu/run.sh: done in $(elapsed) s; $out holds nvdnet-gpu.nvdw ($which), nvdnet-gpu-parity/, train.csv, val.csv, fit.log, evaluate.txt, bench.jsonl, run.log"
exec > /dev/null 2>&1
wait "$tee_pid" || true  # run.log is complete when the command returns
