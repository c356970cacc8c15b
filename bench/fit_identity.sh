#!/usr/bin/env bash
# Byte identity of the Fit half across a refactoring (issue 28): a fixed set of parts is
# reconstructed, once to record and then after every step to compare, and every output file
# must be byte-identical to the record (model.json after dropping its wall-clock fields, as
# tests/cli/determinism_test.sh does).
#
# The fixed set: the shipped flange, five synthetic parts (seeds 110000-110004) and three
# occt-misc parts (Pump_Nut, mal_vis, Axis_of_bearing), at R = 128 and 256, each with the
# analytic boundary and with its ground-truth Voronoi labels. The inputs (nvd gt) are made
# once, when recording, and kept in the record: a comparison reruns `nvd reconstruct` only.
#
#   bench/fit_identity.sh record  NVD RECORD [RESOLUTIONS]   (default RESOLUTIONS "128 256")
#   bench/fit_identity.sh compare NVD RECORD [RESOLUTIONS]   (exit 1 when any file differs)
#
# NVD_IDENTITY_JOBS (default 1) runs that many reconstructions at once; the outputs do not
# depend on it (they do not depend on the thread count either). They do depend on the solid
# stage's wall-clock budgets (fit/brep/build_solid.h: a failed or poor first try is retried with
# whole faces only when it took under max_retry_seconds; OCC's booleans and UnifySameDomain
# stop at time limits), so on a loaded machine a run can differ from the record for that
# reason alone: a differing run is run again (NVD_IDENTITY_RERUNS times, default 1) and counts
# as identical when a rerun is.
set -euo pipefail
mode=${1:?record or compare}
nvd=$(realpath "${2:?nvd executable}")
record=${3:?record folder}
resolutions=${4:-128 256}
jobs=${NVD_IDENTITY_JOBS:-1}
reruns=${NVD_IDENTITY_RERUNS:-1}
src=$(cd "$(dirname "$0")/.." && pwd)
occt=${NVD_OCCT_DIR:-/usr/share/opencascade/data/occ}
occt_parts=(Pump_Nut mal_vis Axis_of_bearing)
boundaries=(analytic gt)
export LP_NUM_THREADS=${LP_NUM_THREADS:-2}
unset NVD_WRITE_OWNER_GRID

die() { echo "fit_identity: $*" >&2; exit 1; }
[[ $mode == record || $mode == compare ]] || die "mode must be record or compare, not $mode"
[[ -x $nvd ]] || die "$nvd is not executable"

# model.json without the timing fields, keys sorted.
normalize() { python3 "$src/scripts/model_json_untimed.py" "$1"; }

# The part files of the fixed set, by name.
declare -A part_file
inputs() {
  mkdir -p "$record/parts"
  if [[ ! -f "$record/parts/110004.step" ]]; then
    "$nvd" gen --seed 110000 --count 5 -o "$record/parts" > /dev/null
  fi
  part_file[flange]=$src/samples/flange-110004.step
  for seed in 110000 110001 110002 110003 110004; do part_file[$seed]=$record/parts/$seed.step; done
  for p in "${occt_parts[@]}"; do part_file[$p]=$occt/$p.brep; done
}

# Ground truth (points, labels at R) of every part, made when recording.
ground_truth() {
  local name R
  for R in $resolutions; do
    for name in "${!part_file[@]}"; do
      local gt=$record/gt/$R/$name
      [[ -f $gt/labels.npy ]] && continue
      mkdir -p "$(dirname "$gt")"
      "$nvd" gt "${part_file[$name]}" -o "$gt" --points 10000 --labels --resolution "$R" > "$gt.log" 2>&1 ||
        die "nvd gt $name at R=$R failed: $(tail -1 "$gt.log")"
    done
  done
}

# reconstruct OUT R NAME BOUNDARY
reconstruct() {
  local out=$1 R=$2 name=$3 boundary=$4 gt=$record/gt/$2/$3
  local flag=analytic
  [[ $boundary == gt ]] && flag=$gt/labels.npy
  rm -rf "$out"
  mkdir -p "$(dirname "$out")"
  "$nvd" reconstruct "$gt/points.ply" -o "$out" --boundary "$flag" --resolution "$R" --no-preview --quiet \
    > /dev/null 2> "$out.stderr" || echo "exit status $?" >> "$out.stderr"
}

# same A B: prints the files that differ (or exist on one side only); empty when identical.
same() {
  local a=$1 b=$2 f n diffs=""
  [[ -d $a && -d $b ]] || { echo " (no output folder)"; return; }
  for f in $(cd "$a" && ls -A) $(cd "$b" && ls -A); do
    [[ -e $a/$f && -e $b/$f ]] || diffs="$diffs $f(one-sided)"
  done
  for f in "$a"/*; do
    n=$(basename "$f")
    [[ -e $b/$n ]] || continue
    if [[ $n == model.json ]]; then
      normalize "$f" > "$b.a.json" 2> /dev/null
      normalize "$b/$n" > "$b.b.json" 2> /dev/null
      cmp -s "$b.a.json" "$b.b.json" || diffs="$diffs $n"
      rm -f "$b.a.json" "$b.b.json"
    else cmp -s "$f" "$b/$n" || diffs="$diffs $n"; fi
  done
  echo "$diffs" | tr ' ' '\n' | sort -u | tr '\n' ' ' | sed 's/^ *//;s/ *$//'
}

inputs
[[ $mode == record ]] && ground_truth
runs=()
for R in $resolutions; do
  for name in flange 110000 110001 110002 110003 110004 "${occt_parts[@]}"; do
    [[ -f $record/gt/$R/$name/points.ply ]] || die "no recorded ground truth for $name at R=$R (record first)"
    for boundary in "${boundaries[@]}"; do runs+=("$R $name $boundary"); done
  done
done

target=$record/out
[[ $mode == compare ]] && target=$(mktemp -d "${TMPDIR:-/tmp}/fit-identity.XXXXXX")
export -f reconstruct
export record nvd
printf '%s\n' "${runs[@]}" |
  xargs -P "$jobs" -L 1 bash -c 'reconstruct "'"$target"'/$0-$1-$2" "$0" "$1" "$2"'

if [[ $mode == record ]]; then
  echo "recorded ${#runs[@]} reconstructions under $target"
  exit 0
fi
bad=0
for run in "${runs[@]}"; do
  read -r R name boundary <<< "$run"
  out=$target/$R-$name-$boundary
  d=$(same "$record/out/$R-$name-$boundary" "$out")
  try=0 first=$d
  while [[ -n $d && $try -lt $reruns ]]; do
    try=$((try + 1))
    mv "$out" "$out.differed-$try"
    reconstruct "$out" "$R" "$name" "$boundary"
    d=$(same "$record/out/$R-$name-$boundary" "$out")
  done
  if [[ -n $d ]]; then echo "DIFFERS R=$R $name $boundary: $d"; bad=$((bad + 1))
  elif [[ -n $first ]]; then echo "identical R=$R $name $boundary (on rerun $try; the first run differed in: $first)"
  else echo "identical R=$R $name $boundary"; fi
done
echo "${#runs[@]} reconstructions, $bad differ (outputs under $target)"
[[ $bad -eq 0 ]] && rm -rf "$target"
[[ $bad -eq 0 ]]
