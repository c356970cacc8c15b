#!/usr/bin/env bash
# `make bench`: the benchmark figures quoted in the issues' closing notes, one JSON object each,
# collected into bench/results/bench-<date>.jsonl with the machine's load noted (the project
# machine is 2 shared cores: read wall times next to the CPU-second fields).
set -euo pipefail
build="${1:-build}"
bench="$build/nvd-bench"
mkdir -p bench/results
out="bench/results/bench-$(date -u +%Y%m%dT%H%M%SZ).jsonl"
run() {
  echo "== nvd-bench $* (load: $(cut -d' ' -f1-3 /proc/loadavg))" >&2
  "$bench" "$@" | tee -a "$out"
}
run unet --json
run unet-layers --batch 4
run unet-conv --in 32 --out 32 --edge 32 --batch 4 --repeats 3
run unet-conv --in 32 --out 32 --edge 32 --batch 4 --repeats 3 --winograd
run loads
run udf --resolution 256
run cells --resolution 256
echo "results: $out" >&2
