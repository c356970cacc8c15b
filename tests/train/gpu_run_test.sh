#!/usr/bin/env bash
# train/gpu/ end to end on the CPU (ctest train_gpu_run), so the GPU run cannot rot between GPU
# machines: the trainer-only project configures against this libtorch, pack_data.sh packs a
# tiny corpus, run.sh --local unpacks, trains, exports, evaluates and times it with this
# build's binaries, and a second run.sh resumes the run. Compiling the trainer-only project
# takes minutes on two cores, so only its configuration is checked here.
# usage: gpu_run_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1 root=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAILED: $*"; exit 1; }

"$root/train/gpu/build.sh" "$tmp/gpu-build" --configure-only > "$tmp/configure.log" 2>&1 ||
  { cat "$tmp/configure.log"; fail "train/gpu/CMakeLists.txt does not configure"; }

"$root/train/gpu/pack_data.sh" "$build" "$tmp/data" --val-count 1 --train-count 2 --patches-per-part 4 --jobs 2
[[ -s $tmp/data/deps.tar.xz && -s $tmp/data/val.nvdz && -s $tmp/data/train.nvdz ]] || fail "pack_data.sh wrote no packs"

"$root/train/gpu/run.sh" --local --bin "$build" --data "$tmp/data" --work "$tmp/work" --out "$tmp/out"
for file in nvdnet-gpu.nvdw nvdnet-gpu-parity/inputs.npy nvdnet-gpu-parity/probabilities.npy train.csv val.csv \
            fit.log evaluate.txt bench.jsonl run.log; do
  [[ -s $tmp/out/$file ]] || fail "run.sh left no $file"
done
# The unpacked parts are the packed ones (same build, so the features must be bit-identical).
"$build/nvd-unpack" --pack "$tmp/data/val.nvdz" --pack "$tmp/data/train.nvdz" --out "$tmp/again" --jobs 2 \
  --require-identical | grep -q "identical to the packed parts' in 3 of 3" || fail "unpacked parts differ"
# The exported file reads back: nvd's CPU reference agrees with libtorch on the parity patches,
# and nvd-train evaluate and the timing tool loaded it.
"$build/nvd-parity" --weights "$tmp/out/nvdnet-gpu.nvdw" --parity "$tmp/out/nvdnet-gpu-parity" || fail "parity"
grep -q "net P" "$tmp/out/evaluate.txt" || fail "evaluate.txt holds no figures"
grep -q '"mode":"fp32".*"architecture":"in=4 base=4 depth=4 out=1"' "$tmp/out/bench.jsonl" ||
  fail "nvd-torch-unet-bench did not time the exported width-4 network: $(cat "$tmp/out/bench.jsonl")"
steps=$(tail -n 1 "$tmp/out/train.csv" | cut -d, -f1)
[[ $steps -ge 1 ]] || fail "no training step logged"

# A second invocation resumes the run from its checkpoint and trains on.
"$root/train/gpu/run.sh" --local --minutes 0.1 --bin "$build" --data "$tmp/data" --work "$tmp/work" --out "$tmp/out2"
grep -q "resuming .* at step $steps" "$tmp/out2/fit.log" || fail "the second run.sh did not resume at step $steps"
[[ $(tail -n 1 "$tmp/out2/train.csv" | cut -d, -f1) -gt $steps ]] || fail "the resumed run took no step"
echo "train/gpu: packed, unpacked, trained $steps steps, exported, evaluated, timed and resumed on the CPU"
