#!/usr/bin/env bash
# What a user feeds nvd, side by side: each part's 10k-point cloud with its true normals, the
# same points without normals (.xyz), and bare clouds with Gaussian noise of 0.5 % and 1 % of the
# diagonal (the paper's noise). Every input runs through plain `nvd reconstruct` (the default
# boundary; the bare clouds in their own bounding-box frame, as a user's file), is scored by
# `nvd eval --json` against the part's ground truth, and the normals nvd estimates are scored
# against the true ones (`nvd normals --score`).
#
#   bash bench/raw_inputs.sh [BUILD_DIR]
#
# Parts: synthetic test parts `nvd gen --seed 110000 --count 5` and the 8 mechanical occt-misc
# parts of bench/results/network.md. Knobs (environment): NVD_RAW_TAG (the run's name, default
# "current"), NVD_RAW_BINARY (another nvd to run, e.g. a copy built before a change; nvd gt,
# eval and normals always come from BUILD_DIR), NVD_RAW_INPUTS ("normals bare noise05 noise1"),
# NVD_RAW_SEED (110000), NVD_RAW_COUNT (5; 0: no synthetic parts), NVD_RAW_OCCT ("occ/Axis_of_bearing.brep ..."),
# NVD_RAW_ARGS (extra reconstruct arguments), NVD_RAW_WORK (BUILD_DIR/raw_inputs).
# Output: WORK/<tag>/scores_<set>_<input>.json, WORK/<tag>/normals.tsv, and the tables of
# bench/raw_inputs_report.py on stdout.
set -euo pipefail

BUILD_DIR=${1:-build}
REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
[[ "$BUILD_DIR" = /* ]] || BUILD_DIR="$PWD/$BUILD_DIR"
NVD="$BUILD_DIR/nvd"
RUN_NVD=${NVD_RAW_BINARY:-$NVD}
TAG=${NVD_RAW_TAG:-current}
INPUTS=${NVD_RAW_INPUTS:-"normals bare noise05 noise1"}
SEED=${NVD_RAW_SEED:-110000}
COUNT=${NVD_RAW_COUNT:-5}
OCCT=${NVD_RAW_OCCT:-"occ/Axis_of_bearing.brep occ/Pump_Nut.brep step/screw.step occ/mal_ecrou.brep occ/mal_tige.brep occ/mal_vis.brep occ/wedge_ok.brep occ/fuse.brep"}
EXTRA=${NVD_RAW_ARGS:-}
WORK=${NVD_RAW_WORK:-"$BUILD_DIR/raw_inputs"}
OCCT_DIR=/usr/share/opencascade/data
die() { echo "raw_inputs.sh: error: $*" >&2; exit 1; }
[[ -x "$NVD" ]] || die "$NVD not found: build first (make build)"
[[ -x "$RUN_NVD" ]] || die "$RUN_NVD not found"
mkdir -p "$WORK"/{cad,logs,bin} "$WORK/$TAG"
# Copies of the binaries taken now, so a rebuild during the run neither breaks nor mixes it.
cp -p "$NVD" "$WORK/bin/nvd.$TAG.tools" && NVD="$WORK/bin/nvd.$TAG.tools"
cp -p "$RUN_NVD" "$WORK/bin/nvd.$TAG" && RUN_NVD="$WORK/bin/nvd.$TAG"

# ground_truth SET PART CAD: the layout, points.ply with true normals, and the noisy clouds;
# every cloud also as .xyz without normals. Cached.
ground_truth() {
  local set=$1 part=$2 cad=$3 noise dir
  for noise in 0 0.005 0.01; do
    dir="$WORK/gt/$noise/$set/$part"
    if [[ ! -s "$dir/points.xyz" ]]; then
      "$NVD" gt "$cad" -o "$dir" --points 10000 --noise "$noise" > "$WORK/logs/gt_${noise}_${set}_$part.log" 2>&1 ||
        { echo "$set $part: nvd gt failed (logs/gt_${noise}_${set}_$part.log)" >&2; return 1; }
      python3 "$REPO/bench/strip_normals.py" "$dir/points.ply" "$dir/points.xyz"
    fi
  done
}

input_of() {  # INPUT SET PART -> the file reconstruct gets
  case $1 in
    normals) echo "$WORK/gt/0/$2/$3/points.ply" ;;
    bare) echo "$WORK/gt/0/$2/$3/points.xyz" ;;
    noise05) echo "$WORK/gt/0.005/$2/$3/points.xyz" ;;
    noise1) echo "$WORK/gt/0.01/$2/$3/points.xyz" ;;
    *) die "unknown input '$1' (known: normals bare noise05 noise1)" ;;
  esac
}

parts=()
if ((COUNT > 0)); then  # NVD_RAW_COUNT=0: occt-misc parts only
  "$NVD" gen --seed "$SEED" --count "$COUNT" -o "$WORK/cad/synth" > "$WORK/logs/gen.log" 2>&1 || die "nvd gen failed"
fi
for ((s = SEED; s < SEED + COUNT; ++s)); do ground_truth synth "$s" "$WORK/cad/synth/$s.step" && parts+=("synth/$s"); done
for p in $OCCT; do
  name=$(basename "${p%.*}")
  ground_truth occt "$name" "$OCCT_DIR/$p" && parts+=("occt/$name")
done

# The estimated normals against the true ones, clean and noisy (the noisy points.ply keeps the
# sample's true normals).
: > "$WORK/$TAG/normals.tsv"
for sp in "${parts[@]}"; do
  for noise in 0 0.005 0.01; do
    line=$("$NVD" normals "$WORK/gt/$noise/$sp/points.ply" --score 2>/dev/null | tail -n 1)
    printf '%s\t%s\t%s\n' "$sp" "$noise" "$line" >> "$WORK/$TAG/normals.tsv"
  done
done

for input in $INPUTS; do
  : > "$WORK/$TAG/times_$input.tsv"
  for sp in "${parts[@]}"; do
    out="$WORK/$TAG/pred/$input/$sp"
    rm -rf "$out"
    mkdir -p "$(dirname "$out")"
    t0=$(date +%s.%N)
    # shellcheck disable=SC2086
    if ! "$RUN_NVD" reconstruct "$(input_of "$input" "${sp%%/*}" "${sp#*/}")" -o "$out" --no-preview --quiet $EXTRA \
      > "$WORK/logs/${TAG}_${input}_${sp//\//_}.log" 2>&1; then
      echo "$TAG $input $sp: reconstruct failed (logs/${TAG}_${input}_${sp//\//_}.log)" >&2
    fi
    printf '%s\t%s\t%s\n' "$input" "$sp" "$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')" \
      >> "$WORK/$TAG/times_$input.tsv"
  done
  for set in synth occt; do
    [[ -d "$WORK/$TAG/pred/$input/$set" ]] || continue
    "$NVD" eval "$WORK/$TAG/pred/$input/$set" "$WORK/gt/0/$set" --json > "$WORK/$TAG/scores_${set}_$input.json" \
      2> "$WORK/logs/eval_${TAG}_${set}_$input.log" || echo "$TAG $input $set: nvd eval failed" >&2
  done
done
python3 "$REPO/bench/raw_inputs_report.py" "$WORK" "$TAG"
