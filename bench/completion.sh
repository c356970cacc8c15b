#!/usr/bin/env bash
# The completion (fit/complete_model.h) measured on its own: every part is reconstructed with
# the ground-truth boundary (its labels.npy, the fitting stage's oracle) twice, with
# `--no-completion` and without, by the same binary, and both are scored by `nvd eval --json`
# against the part's ground truth. Also the default boundary, when NVD_COMPLETION_DEFAULT=1.
#
#   bash bench/completion.sh [BUILD_DIR]
#
# Parts: synthetic test parts `nvd gen --seed 110000 --count 12` and the occt-misc mechanical
# parts of bench/raw_inputs.sh. Knobs (environment): NVD_COMPLETION_WORK (BUILD_DIR/completion),
# NVD_COMPLETION_COUNT (12), NVD_COMPLETION_OCCT (the parts; "" for none), NVD_COMPLETION_R (256),
# NVD_COMPLETION_INPUTS ("normals": points.ply with true normals; "bare": the same points as
# .xyz; "noise1": bare, with Gaussian noise of 1 % of the diagonal; "noise05": the same at
# 0.5 %), NVD_COMPLETION_DEFAULT (0;
# 1: also the default boundary; "only": the default boundary alone), NVD_COMPLETION_BEFORE (an
# older nvd, e.g. one built before a change: its runs are the "before" variants, with no
# completion flag), NVD_COMPLETION_SKIP_OFF (1: no --no-completion runs). Ground truth per primitive
# (nvd gt's default). Output: WORK/<variant>/<input>/<part>/ and the tables of
# bench/completion_report.py on stdout. A run that finds a part's model.json and scores keeps them:
# delete WORK/<variant> (or use a new WORK) after changing the binary.
set -euo pipefail

BUILD_DIR=${1:-build}
REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
[[ "$BUILD_DIR" = /* ]] || BUILD_DIR="$PWD/$BUILD_DIR"
NVD="$BUILD_DIR/nvd"
WORK=${NVD_COMPLETION_WORK:-"$BUILD_DIR/completion"}
COUNT=${NVD_COMPLETION_COUNT:-12}
R=${NVD_COMPLETION_R:-256}
INPUTS=${NVD_COMPLETION_INPUTS:-"normals bare"}
OCCT=${NVD_COMPLETION_OCCT-"occ/mal_ecrou.brep occ/mal_tige.brep occ/mal_vis.brep occ/wedge_ok.brep occ/fuse.brep step/screw.step occ/Axis_of_bearing.brep occ/Pump_Nut.brep"}
die() { echo "completion.sh: error: $*" >&2; exit 1; }
[[ -x "$NVD" ]] || die "$NVD not found: build first (make build)"
mkdir -p "$WORK"/{cad,gt,logs,noisy,noisy05}
cp -p "$NVD" "$WORK/nvd" && NVD="$WORK/nvd"
BEFORE=""
if [[ -n ${NVD_COMPLETION_BEFORE:-} ]]; then
  [[ -x $NVD_COMPLETION_BEFORE ]] || die "$NVD_COMPLETION_BEFORE not found"
  cp -p "$NVD_COMPLETION_BEFORE" "$WORK/nvd.before" && BEFORE="$WORK/nvd.before"
fi

parts=()
if (( COUNT > 0 )); then
  "$NVD" gen --seed 110000 --count "$COUNT" -o "$WORK/cad" --no-step > /dev/null
  for ((s = 110000; s < 110000 + COUNT; ++s)); do parts+=("$s=$WORK/cad/$s.brep"); done
fi
for f in $OCCT; do p=$(basename "$f"); parts+=("${p%.*}=/usr/share/opencascade/data/$f"); done

for entry in "${parts[@]}"; do
  part=${entry%%=*} cad=${entry#*=} gt="$WORK/gt/$part"
  if [[ ! -s "$gt/labels.npy" ]]; then
    "$NVD" gt "$cad" -o "$gt" --points 10000 --labels --resolution "$R" > "$WORK/logs/gt_$part.log" 2>&1 ||
      { echo "$part: nvd gt failed (logs/gt_$part.log)" >&2; continue; }
  fi
  [[ -s "$gt/points.xyz" ]] || python3 "$REPO/bench/strip_normals.py" "$gt/points.ply" "$gt/points.xyz"
  noisy="$WORK/noisy/$part" noisy05="$WORK/noisy05/$part"
  for entry_noise in "noise1:$noisy:0.01" "noise05:$noisy05:0.005"; do
    IFS=: read -r name dir sigma <<< "$entry_noise"
    if [[ " $INPUTS " == *" $name "* && ! -s "$dir/points.xyz" ]]; then
      "$NVD" gt "$cad" -o "$dir" --points 10000 --noise "$sigma" > "$WORK/logs/${name}_$part.log" 2>&1 &&
        python3 "$REPO/bench/strip_normals.py" "$dir/points.ply" "$dir/points.xyz"
    fi
  done
  for input in $INPUTS; do
    case $input in
      normals) cloud="$gt/points.ply" ;;
      bare) cloud="$gt/points.xyz" ;;
      noise1) cloud="$noisy/points.xyz" ;;
      noise05) cloud="$noisy05/points.xyz" ;;
      *) die "unknown input $input" ;;
    esac
    gt_variants="gt_off:--boundary $gt/labels.npy --no-completion|gt_on:--boundary $gt/labels.npy"
    default_variants="default_off:--no-completion|default_on:"
    if [[ -n $BEFORE ]]; then
      gt_variants="gt_before:--boundary $gt/labels.npy|$gt_variants"
      default_variants="default_before:|$default_variants"
    fi
    if [[ ${NVD_COMPLETION_SKIP_OFF:-0} == 1 ]]; then
      gt_variants=${gt_variants/gt_off:--boundary $gt\/labels.npy --no-completion|/}
      default_variants=${default_variants/default_off:--no-completion|/}
    fi
    case ${NVD_COMPLETION_DEFAULT:-0} in
      1) variants="$gt_variants|$default_variants" ;;
      only) variants="$default_variants" ;;
      *) variants="$gt_variants" ;;
    esac
    IFS='|' read -ra list <<< "$variants"
    for v in "${list[@]}"; do
      name=${v%%:*} args=${v#*:} out="$WORK/$name/$input/$part" run="$NVD"
      [[ $name == *_before ]] && run="$BEFORE"
      [[ -s "$out.eval.json" && -s "$out/model.json" ]] && continue  # done by an earlier run of this script
      mkdir -p "$(dirname "$out")"
      # shellcheck disable=SC2086
      if "$run" reconstruct "$cloud" -o "$out" --resolution "$R" --no-preview --quiet $args > "$WORK/logs/${name}_${input}_$part.log" 2>&1; then
        "$NVD" eval "$out" "$gt" --json > "$out.eval.json" 2> /dev/null || rm -f "$out.eval.json"
      else
        echo "$part $name $input: reconstruct failed (logs/${name}_${input}_$part.log)" >&2
      fi
    done
  done
done
python3 "$REPO/bench/completion_report.py" "$WORK"
