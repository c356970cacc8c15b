#!/usr/bin/env bash
# The paper's comparison (Tables 1 and 3) reproduced on our data: every method that writes
# the evaluation layout is run on the same point clouds and scored by `nvd eval --json`.
#
#   bash bench/compare.sh [BUILD_DIR]          (make compare runs it with BUILD_DIR=build)
#
# Methods (NVD_COMPARE_METHODS picks and orders them; default: all of these):
#   gt-resampled    the metric's own ceiling: the ground truth scored against an independent
#                   resampling of itself (`nvd gt CAD -o DIR --seed S`, no points, no labels)
#   nvd-gt          `nvd reconstruct --boundary <gt dir>/labels.npy`: the ground-truth Voronoi
#                   boundary at resolution R, i.e. the ceiling of the fitting and topology stages
#   nvd-analytic    `nvd reconstruct --boundary analytic --resolution R`
#   nvd             `nvd reconstruct --boundary nvd --weights W --resolution R`, the network
#                   boundary: skipped with a note until a weight file exists (NVD_COMPARE_WEIGHTS,
#                   default the first weights/*.nvdw of the repository)
#   nvd-tta         the same with --tta (the authors' 4-pass flip test-time augmentation)
#   nvd-both        `nvd reconstruct --boundary both --weights W --resolution R`: both boundaries'
#                   cells fitted, the closer-fitting model kept (the default of nvd reconstruct)
#   ransac-default  CGAL Efficient RANSAC with CGAL's defaults (BUILD_DIR/nvd-ransac)
#   ransac-tuned    the same with the paper's tuned parameter set
# nvd-* methods are skipped with a note when `nvd --help` lists no `reconstruct`.
# Inputs, all through `nvd gt CAD -o DIR --points N [--noise s] [--labels --resolution R]`:
#   synth        synthetic test parts, `nvd gen --seed 110000 --count 10` (their .step files)
#   synth_noise  the same parts with Gaussian noise sigma = 1% of the bbox diagonal
#   occt         Debian occt-misc parts under /usr/share/opencascade/data whose faces are all
#                analytic: every part is first run through a plain `nvd gt` (the gt-resampled
#                folder, cheap), and one whose gt.json lists a non-analytic surface (B-spline,
#                ...) or that nvd gt rejects is skipped and listed before any labels are computed
# Labels (labels.npy, nearest.npy at R) are computed only when nvd-gt is among the methods
# (~20-50 s per part at R=256); synth_noise links synth's, which are the same (same CAD file,
# same ground truth; the noise is on points.ply only).
# Output: three tables (scores; per-stage times of the nvd methods; the worst five parts per
# set and nvd method) on stdout and in bench/results/compare.md; raw scores, logs and layouts
# under BUILD_DIR/compare/. Ground truth (with labels) and the resampled ground truth are
# cached there: delete them to regenerate. Predictions are recomputed on every run.
#
# Knobs (environment): NVD_COMPARE_METHODS (see above), NVD_COMPARE_RESOLUTION (256),
# NVD_COMPARE_JOBS (1: parts run one after the other; N runs N method runs at once, which only
# pays on a machine with cores to spare: reconstruct's UDF already uses 2 threads on lavapipe),
# NVD_COMPARE_WEIGHTS, NVD_COMPARE_RESAMPLE_SEED (1; nvd gt's default seed is 0),
# NVD_COMPARE_SEED (110000), NVD_COMPARE_COUNT (10), NVD_COMPARE_POINTS (10000),
# NVD_COMPARE_NOISE (0.01), NVD_COMPARE_RANSAC_SEED (1), NVD_COMPARE_OCCT_DIR
# (/usr/share/opencascade/data), NVD_COMPARE_OCCT_PARTS ("all", or a list, see below),
# NVD_COMPARE_SETS ("synth synth_noise occt"), NVD_COMPARE_SYNTH_FORMAT (step, or brep),
# NVD_COMPARE_WORK (BUILD_DIR/compare), NVD_COMPARE_RESULT (bench/results/compare.md).
# The tables are rendered by bench/compare_report.py from NVD_COMPARE_WORK alone, so
# `python3 bench/compare_report.py WORK RESULT.md` re-renders a finished run.
set -euo pipefail

BUILD_DIR=${1:-build}
REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
[[ "$BUILD_DIR" = /* ]] || BUILD_DIR="$PWD/$BUILD_DIR"
NVD="$BUILD_DIR/nvd"
RANSAC="$BUILD_DIR/nvd-ransac"
ALL_METHODS="gt-resampled nvd-gt nvd-analytic nvd nvd-tta nvd-both ransac-default ransac-tuned"
WANTED_METHODS=${NVD_COMPARE_METHODS:-$ALL_METHODS}
RESOLUTION=${NVD_COMPARE_RESOLUTION:-256}
JOBS=${NVD_COMPARE_JOBS:-1}
RESAMPLE_SEED=${NVD_COMPARE_RESAMPLE_SEED:-1}
FIRST_SEED=${NVD_COMPARE_SEED:-110000}
COUNT=${NVD_COMPARE_COUNT:-10}
POINTS=${NVD_COMPARE_POINTS:-10000}
NOISE=${NVD_COMPARE_NOISE:-0.01}
RANSAC_SEED=${NVD_COMPARE_RANSAC_SEED:-1}
# nvd gen writes <seed>.step and <seed>.brep; the ground truth is read from this one.
SYNTH_FORMAT=${NVD_COMPARE_SYNTH_FORMAT:-step}
OCCT_DIR=${NVD_COMPARE_OCCT_DIR:-/usr/share/opencascade/data}
SETS=${NVD_COMPARE_SETS:-"synth synth_noise occt"}
WORK=${NVD_COMPARE_WORK:-"$BUILD_DIR/compare"}
[[ "$WORK" = /* ]] || WORK="$PWD/$WORK"
# occt-misc parts: "all" runs nvd gt on every occ/*.brep and step/*.step and keeps the parts
# whose gt.json lists only analytic surfaces (22 of 39 in occt-misc 7.6.3; the scan costs
# ~3 min on 2 cores, and the verdicts are cached in $WORK/gt/occt_skipped). A list of paths
# relative to NVD_COMPARE_OCCT_DIR (e.g. "occ/Room.brep step/screw.step") runs just those.
OCCT_PARTS=${NVD_COMPARE_OCCT_PARTS:-all}
RESULT=${NVD_COMPARE_RESULT:-"$REPO/bench/results/compare.md"}
REPORT="$REPO/bench/compare_report.py"

die() { echo "compare.sh: error: $*" >&2; exit 1; }

[[ -x "$NVD" ]] || die "$NVD not found: build the nvd CLI first (make build)"
[[ "$RESOLUTION" =~ ^[0-9]+$ && "$RESOLUTION" -ge 16 ]] || die "NVD_COMPARE_RESOLUTION must be an integer >= 16"
[[ "$JOBS" =~ ^[0-9]+$ && "$JOBS" -ge 1 ]] || die "NVD_COMPARE_JOBS must be a positive integer"
command -v python3 >/dev/null || die "python3 is needed to render the tables"
[[ -f "$REPORT" ]] || die "$REPORT not found"
# The run uses copies of the binaries taken now, so that a rebuild during an hours-long run
# neither breaks a part (a binary being relinked cannot be executed) nor mixes two versions.
NVD_BUILT=$(date -u -r "$NVD" '+%Y-%m-%d %H:%M UTC' 2>/dev/null || echo unknown)
mkdir -p "$WORK/bin"
snapshot() {  # BINARY -> $WORK/bin/NAME (printed)
  local to="$WORK/bin/$(basename "$1")"
  cp -p "$1" "$to.tmp.$$" && mv -f "$to.tmp.$$" "$to" || die "could not copy $1 to $WORK/bin"
  echo "$to"
}
NVD=$(snapshot "$NVD")
[[ -x "$RANSAC" ]] && RANSAC=$(snapshot "$RANSAC")
NVD_HELP=$("$NVD" --help 2>&1 || true)
NEEDED="gt eval"
[[ " $SETS " == *" synth"* ]] && NEEDED="gen $NEEDED"
for sub in $NEEDED; do
  grep -qE "^ +$sub( |$)" <<<"$NVD_HELP" || die "'nvd $sub' is missing from $NVD (the cad/synth/eval modules must be built)"
done
grep -qE "^ +reconstruct( |$)" <<<"$NVD_HELP" && HAVE_RECONSTRUCT=1 || HAVE_RECONSTRUCT=0
if [[ -z "${NVD_COMPARE_WEIGHTS+x}" ]]; then
  WEIGHTS=$(ls "$REPO"/weights/*.nvdw 2>/dev/null | head -n 1 || true)
else
  WEIGHTS=$NVD_COMPARE_WEIGHTS
fi

# The methods that run, in the order asked; the others get a line in method_notes.txt.
mkdir -p "$WORK"/{cad,gt,resampled,pred,scores,logs}
METHOD_NOTES="$WORK/method_notes.txt"
: > "$METHOD_NOTES"
METHODS=""
for method in $WANTED_METHODS; do
  [[ " $ALL_METHODS " == *" $method "* ]] || die "unknown method '$method' in NVD_COMPARE_METHODS (known: $ALL_METHODS)"
  case $method in
    nvd*)
      if ((!HAVE_RECONSTRUCT)); then
        echo "$method: skipped, \`nvd --help\` lists no \`reconstruct\` sub-command" >> "$METHOD_NOTES"
        continue
      fi
      if [[ ($method == nvd || $method == nvd-tta || $method == nvd-both) && ! -s "$WEIGHTS" ]]; then
        echo "$method (network boundary): skipped, no weight file yet (NVD_COMPARE_WEIGHTS, or a weights/*.nvdw in the repository)" >> "$METHOD_NOTES"
        continue
      fi ;;
    ransac-*)
      if [[ ! -x "$RANSAC" ]]; then
        echo "$method: skipped, $RANSAC not found (configure with -DNVD_WITH_CGAL=ON, needs libcgal-dev)" >> "$METHOD_NOTES"
        continue
      fi ;;
  esac
  METHODS="$METHODS $method"
done
METHODS=${METHODS# }
[[ -n "$METHODS" ]] || die "no method to run: $(tr '\n' ';' < "$METHOD_NOTES")"
[[ " $METHODS " == *" nvd-gt "* ]] && NEED_LABELS=1 || NEED_LABELS=0

COMMANDS="$WORK/commands.txt"
TIMES="$WORK/times.tsv"
PHASES="$WORK/phases.tsv"
: > "$COMMANDS"
: > "$TIMES"
: > "$PHASES"
note_command() { echo "$*" >> "$COMMANDS"; }
short() { sed "s|$WORK/bin/||g; s|$WORK|\$WORK|g; s|$BUILD_DIR|\$BUILD|g; s|$REPO/|\$REPO/|g" <<<"$*"; }
now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$(now)" -v d="${2:-1}" 'BEGIN { printf "%.*f", d, b - a }'; }  # T0 [DIGITS]

# --- inputs -------------------------------------------------------------------------------
labels_resolution() {  # DIR: the R of DIR/labels.npy ((R,R,R) in its header), empty if none
  [[ -s "$1/labels.npy" ]] || return 0
  head -c 256 "$1/labels.npy" | tr -d '\000' | grep -aoE "'shape': \(([0-9]+), \1, \1\)" | grep -oE '[0-9]+' | head -n 1 || true
}
has_labels() { [[ "$(labels_resolution "$1")" == "$RESOLUTION" ]]; }

# gt_part SET NAME CAD_FILE LABELS_FROM [--noise s]: ground truth + points.ply (+ labels at
# $RESOLUTION when NEED_LABELS), cached. LABELS_FROM, when not empty and holding labels at
# $RESOLUTION, is a ground-truth folder of the same CAD file whose labels are linked instead of
# recomputed. Returns 1 when nvd gt fails (the part is then left out and listed).
gt_part() {
  local set=$1 name=$2 cad=$3 from=$4; shift 4
  local dir="$WORK/gt/$set/$name"
  if [[ -s "$dir/gt.json" && -s "$dir/points.ply" ]] && { ((!NEED_LABELS)) || has_labels "$dir"; }; then return 0; fi
  rm -rf "$dir"
  local label_args=()
  if ((NEED_LABELS)); then
    if [[ -n "$from" ]] && has_labels "$from"; then :; else from=""; label_args=(--labels --resolution "$RESOLUTION"); fi
  else
    from=""
  fi
  if ! "$NVD" gt "$cad" -o "$dir" --points "$POINTS" "${label_args[@]}" "$@" > "$WORK/logs/gt_${set}_$name.log" 2>&1; then
    rm -rf "$dir"
    return 1
  fi
  if [[ -n "$from" ]]; then
    for f in labels.npy nearest.npy; do
      [[ -e "$from/$f" ]] && { ln -f "$from/$f" "$dir/$f" 2>/dev/null || cp "$from/$f" "$dir/$f"; }
    done
    echo "labels.npy, nearest.npy linked from $from" >> "$WORK/logs/gt_${set}_$name.log"
  fi
}

# resampled CADSET NAME CAD_FILE: the ground truth again with another seed, for gt-resampled
# (and, for occt, the cheap analyticity scan), cached. Returns 1 when nvd gt fails.
resampled() {
  local dir="$WORK/resampled/$1/$2"
  [[ -s "$dir/gt.json" && -s "$dir/surfaces.ply" ]] && return 0
  rm -rf "$dir"
  if ! "$NVD" gt "$3" -o "$dir" --seed "$RESAMPLE_SEED" > "$WORK/logs/resampled_$1_$2.log" 2>&1; then
    rm -rf "$dir"
    return 1
  fi
}

non_analytic() {  # prints the non-analytic surface kinds of a gt.json, empty when all analytic
  python3 - "$1" <<'EOF'
import json, sys
gt = json.load(open(sys.argv[1]))
kinds = sorted({s.get("kind", "?") for s in gt["surfaces"]
                if s["type"] not in ("plane", "cylinder", "cone", "sphere", "torus")})
print(",".join(kinds))
EOF
}

SKIPPED="$WORK/skipped.txt"
: > "$SKIPPED"
start_all=$(now)
LOAD_AT_START=$(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo unknown)
LABEL_ARGS_TEXT=""
((NEED_LABELS)) && LABEL_ARGS_TEXT=" --labels --resolution $RESOLUTION"

start_gt=$(now)
if [[ " $SETS " == *" synth "* || " $SETS " == *" synth_noise "* ]]; then
  note_command "nvd gen --seed $FIRST_SEED --count $COUNT -o \$WORK/cad/synth"
  last_seed=$((FIRST_SEED + COUNT - 1))
  if [[ ! -s "$WORK/cad/synth/$last_seed.$SYNTH_FORMAT" ]]; then
    "$NVD" gen --seed "$FIRST_SEED" --count "$COUNT" -o "$WORK/cad/synth" > "$WORK/logs/gen.log" 2>&1 ||
      die "nvd gen failed, see $WORK/logs/gen.log"
  fi
  for ((seed = FIRST_SEED; seed <= last_seed; ++seed)); do
    cad="$WORK/cad/synth/$seed.$SYNTH_FORMAT"
    [[ -s "$cad" ]] || { echo "synth $seed: nvd gen wrote no $seed.$SYNTH_FORMAT" >> "$SKIPPED"; continue; }
    if [[ " $SETS " == *" synth "* ]]; then
      gt_part synth "$seed" "$cad" "" || echo "synth $seed: nvd gt failed (logs/gt_synth_$seed.log)" >> "$SKIPPED"
    fi
    if [[ " $SETS " == *" synth_noise "* ]]; then
      gt_part synth_noise "$seed" "$cad" "$WORK/gt/synth/$seed" --noise "$NOISE" ||
        echo "synth_noise $seed: nvd gt failed (logs/gt_synth_noise_$seed.log)" >> "$SKIPPED"
    fi
  done
  note_command "nvd gt \$WORK/cad/synth/<seed>.$SYNTH_FORMAT -o \$WORK/gt/synth/<seed> --points $POINTS$LABEL_ARGS_TEXT"
  if ((NEED_LABELS)) && [[ " $SETS " == *" synth "* ]]; then
    note_command "nvd gt \$WORK/cad/synth/<seed>.$SYNTH_FORMAT -o \$WORK/gt/synth_noise/<seed> --points $POINTS --noise $NOISE   (labels.npy, nearest.npy linked from \$WORK/gt/synth/<seed>: the same ground truth)"
  else
    note_command "nvd gt \$WORK/cad/synth/<seed>.$SYNTH_FORMAT -o \$WORK/gt/synth_noise/<seed> --points $POINTS --noise $NOISE$LABEL_ARGS_TEXT"
  fi
fi

if [[ " $SETS " == *" occt "* ]]; then
  [[ -d "$OCCT_DIR" ]] || die "$OCCT_DIR not found: install Debian's occt-misc (or set NVD_COMPARE_OCCT_DIR)"
  if [[ "$OCCT_PARTS" == all ]]; then
    shopt -s nullglob
    occt_files=("$OCCT_DIR"/occ/*.brep "$OCCT_DIR"/step/*.step "$OCCT_DIR"/step/*.stp)
    shopt -u nullglob
  else
    occt_files=()
    for part in $OCCT_PARTS; do occt_files+=("$OCCT_DIR/$part"); done
  fi
  for cad in "${occt_files[@]}"; do
    name=$(basename "${cad%.*}")
    [[ -f "$cad" ]] || { echo "occt $name: $cad not found" >> "$SKIPPED"; continue; }
    verdict="$WORK/gt/occt_skipped/$name"
    if [[ -s "$verdict" ]]; then cat "$verdict" >> "$SKIPPED"; continue; fi
    if [[ ! -s "$WORK/gt/occt/$name/gt.json" ]]; then  # scan first: labels only for analytic parts
      if ! resampled occt "$name" "$cad"; then
        log="$WORK/logs/resampled_occt_$name.log"
        mkdir -p "$WORK/gt/occt_skipped"
        echo "occt $name: nvd gt failed: $(grep -m1 'error' "$log" || tail -n 1 "$log")" | tee "$verdict" >> "$SKIPPED"
        continue
      fi
      kinds=$(non_analytic "$WORK/resampled/occt/$name/gt.json")
      if [[ -n "$kinds" ]]; then
        rm -rf "$WORK/resampled/occt/$name"
        mkdir -p "$WORK/gt/occt_skipped"
        echo "occt $name: non-analytic surfaces ($kinds)" | tee "$verdict" >> "$SKIPPED"
        continue
      fi
    fi
    if ! gt_part occt "$name" "$cad" ""; then
      log="$WORK/logs/gt_occt_$name.log"
      mkdir -p "$WORK/gt/occt_skipped"
      echo "occt $name: nvd gt failed: $(grep -m1 'error' "$log" || tail -n 1 "$log")" | tee "$verdict" >> "$SKIPPED"
      continue
    fi
  done
  if [[ "$OCCT_PARTS" == all ]]; then
    note_command "nvd gt $OCCT_DIR/{occ/*.brep,step/*.step} -o \$WORK/gt/occt/<name> --points $POINTS$LABEL_ARGS_TEXT   (parts whose gt.json lists a non-analytic surface are dropped)"
  else
    note_command "nvd gt $OCCT_DIR/<part> -o \$WORK/gt/occt/<name> --points $POINTS$LABEL_ARGS_TEXT   for <part> in: $(echo $OCCT_PARTS)   (parts whose gt.json lists a non-analytic surface are dropped)"
  fi
fi
printf 'ground truth\t%s\n' "$(elapsed "$start_gt")" >> "$PHASES"

# --- methods ------------------------------------------------------------------------------
cad_set() { case $1 in synth | synth_noise) echo synth ;; *) echo "$1" ;; esac; }
pred_dir() {  # METHOD SET: the folder of that method's predictions on SET
  if [[ $1 == gt-resampled ]]; then echo "$WORK/resampled/$(cad_set "$2")"; else echo "$WORK/pred/$1/$2"; fi
}
gt_source() {  # GT_DIR: the CAD file its gt.json was made from
  python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["source"])' "$1/gt.json"
}

method_command() {  # method gt_dir output cad -> the command line, one word per line
  case $1 in
    gt-resampled) printf '%s\n' "$NVD" gt "$4" -o "$3" --seed "$RESAMPLE_SEED" ;;
    nvd-gt) printf '%s\n' "$NVD" reconstruct "$2/points.ply" -o "$3" --boundary "$2/labels.npy" ;;
    nvd-analytic) printf '%s\n' "$NVD" reconstruct "$2/points.ply" -o "$3" --boundary analytic --resolution "$RESOLUTION" ;;
    nvd) printf '%s\n' "$NVD" reconstruct "$2/points.ply" -o "$3" --boundary nvd --weights "$WEIGHTS" --resolution "$RESOLUTION" ;;
    nvd-tta) printf '%s\n' "$NVD" reconstruct "$2/points.ply" -o "$3" --boundary nvd --weights "$WEIGHTS" --tta --resolution "$RESOLUTION" ;;
    nvd-both) printf '%s\n' "$NVD" reconstruct "$2/points.ply" -o "$3" --boundary both --weights "$WEIGHTS" --resolution "$RESOLUTION" ;;
    ransac-default) printf '%s\n' "$RANSAC" "$2/points.ply" -o "$3" --params default --seed "$RANSAC_SEED" -q ;;
    ransac-tuned) printf '%s\n' "$RANSAC" "$2/points.ply" -o "$3" --params tuned --seed "$RANSAC_SEED" -q ;;
  esac
}

for method in $METHODS; do
  if [[ $method == gt-resampled ]]; then
    out_template="\$WORK/resampled/<synth|occt>/<part>"
  else
    out_template="\$WORK/pred/$method/<set>/<part>"
  fi
  mapfile -t template < <(method_command "$method" "\$WORK/gt/<set>/<part>" "$out_template" "<the part's CAD file>")
  note_command "$(short "${template[*]}")"
done
[[ " $METHODS " == *" gt-resampled "* ]] && note_command "   (gt-resampled is cached like the ground truth; its s/part is the cost of nvd gt without points or labels)"

# run_method METHOD SET PART: one run, its wall time and status appended to times.tsv (one
# short line per write, so parallel runs do not interleave). Never fails: a failing run is
# recorded as failed and its output removed (scored as an empty prediction, and listed).
run_method() {
  local method=$1 set=$2 part=$3 out status t0 cmd
  out="$(pred_dir "$method" "$set")/$part"
  rm -rf "$out"
  mkdir -p "$(dirname "$out")"
  mapfile -t cmd < <(method_command "$method" "$WORK/gt/$set/$part" "$out" "")
  t0=$(now)
  if "${cmd[@]}" > "$WORK/logs/${method}_${set}_$part.log" 2>&1; then status=ok; else status=failed; fi
  printf '%s\t%s\t%s\t%s\t%s\n' "$method" "$set" "$part" "$(elapsed "$t0" 3)" "$status" >> "$TIMES"
  [[ $status == ok ]] || rm -rf "$out"
  return 0
}

# gt-resampled first, one part after the other (cheap, cached, and synth_noise shares synth's).
if [[ " $METHODS " == *" gt-resampled "* ]]; then
  for set in $SETS; do
    for part_dir in "$WORK/gt/$set"/*/; do
      [[ -s "$part_dir/gt.json" ]] || continue
      part=$(basename "$part_dir")
      cs=$(cad_set "$set")
      if [[ -s "$WORK/resampled/$cs/$part/gt.json" && -s "$WORK/resampled/$cs/$part/surfaces.ply" ]]; then
        printf '%s\t%s\t%s\t%s\t%s\n' gt-resampled "$set" "$part" - cached >> "$TIMES"
        continue
      fi
      t0=$(now)
      cad=$(gt_source "$part_dir" 2>/dev/null) || cad="$part_dir/unknown-cad-file"
      if resampled "$cs" "$part" "$cad"; then status=ok; else status=failed; fi
      printf '%s\t%s\t%s\t%s\t%s\n' gt-resampled "$set" "$part" "$(elapsed "$t0" 3)" "$status" >> "$TIMES"
    done
  done
fi

start_methods=$(now)
running=0
for set in $SETS; do
  [[ -d "$WORK/gt/$set" ]] || continue
  for part_dir in "$WORK/gt/$set"/*/; do
    [[ -s "$part_dir/gt.json" ]] || continue
    part=$(basename "$part_dir")
    for method in $METHODS; do
      [[ $method == gt-resampled ]] && continue
      if ((JOBS == 1)); then
        run_method "$method" "$set" "$part"
      else
        run_method "$method" "$set" "$part" &
        if ((++running >= JOBS)); then wait -n || true; ((running--)) || true; fi
      fi
    done
  done
done
wait
printf 'methods\t%s\n' "$(elapsed "$start_methods")" >> "$PHASES"

# --- scores -------------------------------------------------------------------------------
start_eval=$(now)
note_command "nvd eval \$WORK/pred/<method>/<set> \$WORK/gt/<set> --json > \$WORK/scores/<method>_<set>.json   (gt-resampled: \$WORK/resampled/<synth|occt>)"
for set in $SETS; do
  [[ -d "$WORK/gt/$set" ]] && compgen -G "$WORK/gt/$set/*/gt.json" > /dev/null || continue
  for method in $METHODS; do
    pred=$(pred_dir "$method" "$set")
    mkdir -p "$pred"
    if ! "$NVD" eval "$pred" "$WORK/gt/$set" --json > "$WORK/scores/${method}_$set.json" \
      2> "$WORK/logs/eval_${method}_$set.log"; then
      rm -f "$WORK/scores/${method}_$set.json"
      echo "$method on $set: nvd eval failed, see logs/eval_${method}_$set.log" >> "$METHOD_NOTES"
    fi
  done
done
printf 'evaluation\t%s\n' "$(elapsed "$start_eval")" >> "$PHASES"
total_seconds=$(elapsed "$start_all")

# --- tables -------------------------------------------------------------------------------
CPU_MODEL=$(grep -m1 "model name" /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//' || echo unknown)
DIRTY=0
[[ -n "$(git -C "$REPO" status --porcelain --untracked-files=no 2>/dev/null | head -n 1)" ]] && DIRTY=1
python3 - "$WORK/run.json" "$SETS" "$METHODS" "$(nproc)" "$CPU_MODEL" \
  "$(git -C "$REPO" rev-parse --short HEAD 2>/dev/null || echo unknown)" "$DIRTY" "$total_seconds" \
  "$POINTS" "$NOISE" "$RANSAC_SEED" "$LOAD_AT_START" "$RESOLUTION" "$JOBS" "$RESAMPLE_SEED" \
  "$NVD_BUILT" <<'EOF'
import json, sys
keys = ["sets", "methods", "nproc", "cpu", "rev", "dirty", "total_seconds", "points", "noise",
        "ransac_seed", "load_average", "resolution", "jobs", "resample_seed", "nvd_built"]
run = dict(zip(keys, sys.argv[2:]))
run["sets"], run["methods"] = run["sets"].split(), run["methods"].split()
run["dirty"] = run["dirty"] == "1"
run["total_seconds"] = float(run["total_seconds"])
run["resolution"], run["jobs"] = int(run["resolution"]), int(run["jobs"])
json.dump(run, open(sys.argv[1], "w"), indent=1)
EOF
mkdir -p "$(dirname "$RESULT")"
python3 "$REPORT" "$WORK" "$RESULT"
