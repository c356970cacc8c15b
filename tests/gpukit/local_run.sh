#!/usr/bin/env bash
# GpuKit.LocalRun: the GPU kit collected from this build (bench/gpu/prepare.sh) and its whole
# check run here on lavapipe (bench/gpu/run.sh --local); run.sh exits non-zero when a step
# failed, timed out or has no row in the results.
set -euo pipefail
build="${1:?usage: local_run.sh BUILD_DIR}"
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
kit="$build/gpu-kit-local"
results="$build/gpu-kit-local-results"
bash "$repo/bench/gpu/prepare.sh" "$build" --kit "$kit"
status=0
bash "$repo/bench/gpu/run.sh" --local --kit "$kit" --out "$results" --budget 200 || status=$?
cat "$results/gpu-results.md"
exit "$status"
