#!/usr/bin/env bash
# Limits as a user meets them: a device memory budget (NVD_DEVICE_MEMORY_BUDGET) or a host
# memory limit (NVD_HOST_MEMORY_LIMIT) that a grid would exceed gives one `nvd: error:` line
# naming the limit, exit 1, quickly, and no output; under the limit the same commands work.
#   bash limits_test.sh NVD_EXECUTABLE SOURCE_DIR
source "$(dirname "$0")/../cli/harness.sh" "$@"
export NVD_VALIDATION=1 LP_NUM_THREADS=2
unset NVD_DEVICE_MEMORY_BUDGET NVD_HOST_MEMORY_LIMIT

# expect_error NAME PATTERN MAX_SECONDS OUTPUT ENV... -- ARGS...: exit 1 within MAX_SECONDS,
# exactly one stderr line "nvd: error: ..." matching PATTERN, and OUTPUT not written.
expect_error() {
  local name=$1 pattern=$2 max=$3 output=$4
  shift 4
  local envs=()
  while [[ $1 != -- ]]; do envs+=("$1"); shift; done
  shift
  local t0=$SECONDS
  env "${envs[@]}" "$NVD" "$@" > "$WORK/$name.stdout" 2> "$WORK/$name.stderr"
  local rc=$? took=$((SECONDS - t0))
  if [[ $rc -ne 1 ]]; then bad "$name: exit code $rc, expected 1 ($(head -c 300 "$WORK/$name.stderr"))"; return; fi
  if [[ $(grep -c . "$WORK/$name.stderr") -ne 1 ]] || ! grep -qE "^nvd: error: .*($pattern)" "$WORK/$name.stderr"; then
    bad "$name: expected one error line matching '$pattern', got: $(cat "$WORK/$name.stderr")"
    return
  fi
  if [[ $took -gt $max ]]; then bad "$name: took ${took} s, more than $max s"; return; fi
  if compgen -G "$output*" > /dev/null; then bad "$name: left $(ls -d "$output"*) behind"; return; fi
  ok "$name in ${took} s ($(cat "$WORK/$name.stderr"))"
}

"$NVD" gt "$SRC/samples/flange-110004.step" -o "$WORK/gt" --points 2000 --resolution 32 > /dev/null ||
  { echo "FAILED: nvd gt"; exit 1; }
CLOUD=$WORK/gt/points.ply

# 1. Device memory budget: the 256^3 UDF alone is 256 MiB.
expect_error reconstruct_budget "the 256\^3 UDF needs 256 MiB.*over the 64 MiB budget \(NVD_DEVICE_MEMORY_BUDGET\); use a lower --resolution" \
  60 "$WORK/rec-budget" NVD_DEVICE_MEMORY_BUDGET=64M -- reconstruct "$CLOUD" --resolution 256 -o "$WORK/rec-budget" --quiet
expect_error udf_budget "the 256\^3 UDF needs 256 MiB.*over the 200 MiB budget \(NVD_DEVICE_MEMORY_BUDGET\)" \
  60 "$WORK/udf-budget.npy" NVD_DEVICE_MEMORY_BUDGET=200M -- udf "$CLOUD" --resolution 256 -o "$WORK/udf-budget.npy"
expect_error bad_budget "NVD_DEVICE_MEMORY_BUDGET='lots' is not a memory size" \
  60 "$WORK/udf-bad.npy" NVD_DEVICE_MEMORY_BUDGET=lots -- udf "$CLOUD" --resolution 32 -o "$WORK/udf-bad.npy"
# Under the budget the same input works (64^3 UDF: 4 MiB).
if NVD_DEVICE_MEMORY_BUDGET=64M "$NVD" udf "$CLOUD" --resolution 64 -o "$WORK/udf64.npy" > /dev/null 2> "$WORK/udf64.stderr" &&
  [[ $(stat -c %s "$WORK/udf64.npy") -gt $((64 * 64 * 64 * 16)) ]]; then
  ok "64^3 UDF under a 64 MiB budget"
else
  bad "64^3 UDF under a 64 MiB budget: $(cat "$WORK/udf64.stderr")"
fi

# 2. Host memory: the 512^3 UDF is 2 GiB on the host (twice that with a CPU device), refused
# before anything is allocated.
expect_error udf_host "host memory: the 512\^3 UDF needs [0-9.]+ GiB.*over the 1.0 GiB available \(NVD_HOST_MEMORY_LIMIT\); use a lower --resolution" \
  60 "$WORK/udf-host.npy" NVD_HOST_MEMORY_LIMIT=1G -- udf "$CLOUD" --resolution 512 -o "$WORK/udf-host.npy"
# (A device whose binding range is below the 512^3 label grid refuses reconstruct first.)
expect_error reconstruct_host "host memory: the 512\^3 UDF needs|bind the whole 512\^3 grid" \
  60 "$WORK/rec-host" NVD_HOST_MEMORY_LIMIT=1G -- reconstruct "$CLOUD" --resolution 512 -o "$WORK/rec-host" --quiet

# 3. The whole-grid stages (hole filling, components) bind the R^3 grid at once, 32-bit values
# as texels and byte masks as storage buffers: a resolution past the device's largest (the
# max-R column of `nvd devices`; 512 on lavapipe) is refused before the UDF, naming it.
max_r=$("$NVD" devices 2>/dev/null | awk 'NR == 2 { for (i = 2; i <= NF; i++) if ($i == "MiB") print $(i + 1) }')
if ! [[ $max_r =~ ^[0-9]+$ ]]; then
  # A table this test cannot read is a failure: skipping would hide the check whenever
  # `nvd devices` changes its layout.
  bad "reconstruct_binding: no max-R number in \`nvd devices\`'s first device row (got '$max_r'): $("$NVD" devices 2>&1 | head -3)"
elif [[ $max_r -lt 1024 ]]; then
  over=$((max_r + 1))
  expect_error reconstruct_binding "resolution $over: hole filling and the cells bind the whole $over\^3 grid \([0-9]+ voxels\).*use --resolution $max_r or lower" \
    5 "$WORK/rec-binding" -- reconstruct "$CLOUD" --resolution "$over" -o "$WORK/rec-binding" --quiet
else
  echo "skip: the device runs every resolution up to 1024"
fi

echo "$passed passed, $failed failed"
[[ $failed -eq 0 ]]
