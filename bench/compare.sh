#!/usr/bin/env bash
# The paper's comparison (Tables 1 and 3) reproduced on our data: every method that writes
# the evaluation layout is run on the same point clouds and scored by `nvd eval --json`.
#
#   bash bench/compare.sh [BUILD_DIR]          (make compare runs it with BUILD_DIR=build)
#
# Methods: CGAL Efficient RANSAC with CGAL's defaults and with the paper's tuned set
# (BUILD_DIR/nvd-ransac), and nvd itself once `nvd reconstruct INPUT -o DIR` exists (found
# with `nvd --help`). Inputs, all through `nvd gt CAD -o DIR --points N [--noise s]`:
#   synth        synthetic test parts, `nvd gen --seed 110000 --count 10` (their .step files)
#   synth_noise  the same parts with Gaussian noise sigma = 1% of the bbox diagonal
#   occt         Debian occt-misc parts under /usr/share/opencascade/data whose faces are all
#                analytic: every part is run through nvd gt, and one whose gt.json lists a
#                non-analytic surface (B-spline, ...) or that nvd gt rejects is skipped and listed
# Output: the table on stdout and in bench/results/compare.md; raw scores, logs and layouts
# under BUILD_DIR/compare/. Ground truth is cached there: delete it to regenerate.
#
# Knobs (environment): NVD_COMPARE_SEED (110000), NVD_COMPARE_COUNT (10), NVD_COMPARE_POINTS
# (10000), NVD_COMPARE_NOISE (0.01), NVD_COMPARE_RANSAC_SEED (1), NVD_COMPARE_OCCT_DIR
# (/usr/share/opencascade/data), NVD_COMPARE_OCCT_PARTS ("all", or a list, see below),
# NVD_COMPARE_SETS ("synth synth_noise occt"), NVD_COMPARE_SYNTH_FORMAT (step, or brep),
# NVD_COMPARE_WORK (BUILD_DIR/compare), NVD_COMPARE_RESULT (bench/results/compare.md).
set -euo pipefail

BUILD_DIR=${1:-build}
REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
[[ "$BUILD_DIR" = /* ]] || BUILD_DIR="$PWD/$BUILD_DIR"
NVD="$BUILD_DIR/nvd"
RANSAC="$BUILD_DIR/nvd-ransac"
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
# occt-misc parts: "all" runs nvd gt on every occ/*.brep and step/*.step and keeps the parts
# whose gt.json lists only analytic surfaces (22 of 39 in occt-misc 7.6.3; the scan costs
# ~3 min on 2 cores, and the verdicts are cached in $WORK/gt/occt_skipped). A list of paths
# relative to NVD_COMPARE_OCCT_DIR (e.g. "occ/Room.brep step/screw.step") runs just those.
OCCT_PARTS=${NVD_COMPARE_OCCT_PARTS:-all}
RESULT=${NVD_COMPARE_RESULT:-"$REPO/bench/results/compare.md"}

die() { echo "compare.sh: error: $*" >&2; exit 1; }

[[ -x "$NVD" ]] || die "$NVD not found: build the nvd CLI first (make build)"
NVD_HELP=$("$NVD" --help 2>&1 || true)
NEEDED="gt eval"
[[ " $SETS " == *" synth"* ]] && NEEDED="gen $NEEDED"
for sub in $NEEDED; do
  grep -qE "^ +$sub( |$)" <<<"$NVD_HELP" || die "'nvd $sub' is missing from $NVD (the cad/synth/eval modules must be built)"
done
[[ -x "$RANSAC" ]] || die "$RANSAC not found: configure with -DNVD_WITH_CGAL=ON (needs libcgal-dev) and build nvd-ransac"
command -v python3 >/dev/null || die "python3 is needed to render the table"

METHODS="ransac-default ransac-tuned"
if grep -qE "^ +reconstruct( |$)" <<<"$NVD_HELP"; then
  METHODS="$METHODS nvd"
  HAVE_NVD_RECONSTRUCT=1
else
  HAVE_NVD_RECONSTRUCT=0
fi

mkdir -p "$WORK"/{cad,gt,pred,scores,logs}
COMMANDS="$WORK/commands.txt"
TIMES="$WORK/times.tsv"
: > "$COMMANDS"
: > "$TIMES"
note_command() { echo "$*" >> "$COMMANDS"; }
short() { sed "s|$WORK|\$WORK|g; s|$BUILD_DIR|\$BUILD|g" <<<"$*"; }

# --- inputs -------------------------------------------------------------------------------
# gt_part SET NAME CAD_FILE [--noise s]: ground truth + points.ply, cached. Returns 1 when
# nvd gt fails (the part is then left out and listed).
gt_part() {
  local set=$1 name=$2 cad=$3; shift 3
  local dir="$WORK/gt/$set/$name"
  if [[ -s "$dir/gt.json" && -s "$dir/points.ply" ]]; then return 0; fi
  rm -rf "$dir"
  if ! "$NVD" gt "$cad" -o "$dir" --points "$POINTS" "$@" > "$WORK/logs/gt_${set}_$name.log" 2>&1; then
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
start_all=$(date +%s.%N)
LOAD_AT_START=$(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo unknown)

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
      gt_part synth "$seed" "$cad" || echo "synth $seed: nvd gt failed (logs/gt_synth_$seed.log)" >> "$SKIPPED"
    fi
    if [[ " $SETS " == *" synth_noise "* ]]; then
      gt_part synth_noise "$seed" "$cad" --noise "$NOISE" ||
        echo "synth_noise $seed: nvd gt failed (logs/gt_synth_noise_$seed.log)" >> "$SKIPPED"
    fi
  done
  note_command "nvd gt \$WORK/cad/synth/<seed>.$SYNTH_FORMAT -o \$WORK/gt/synth/<seed> --points $POINTS"
  note_command "nvd gt \$WORK/cad/synth/<seed>.$SYNTH_FORMAT -o \$WORK/gt/synth_noise/<seed> --points $POINTS --noise $NOISE"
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
    if ! gt_part occt "$name" "$cad"; then
      log="$WORK/logs/gt_occt_$name.log"
      mkdir -p "$WORK/gt/occt_skipped"
      echo "occt $name: nvd gt failed: $(grep -m1 'error' "$log" || tail -n 1 "$log")" | tee "$verdict" >> "$SKIPPED"
      continue
    fi
    kinds=$(non_analytic "$WORK/gt/occt/$name/gt.json")
    if [[ -n "$kinds" ]]; then
      rm -rf "$WORK/gt/occt/$name"
      mkdir -p "$WORK/gt/occt_skipped"
      echo "occt $name: non-analytic surfaces ($kinds)" | tee "$verdict" >> "$SKIPPED"
    fi
  done
  if [[ "$OCCT_PARTS" == all ]]; then
    note_command "nvd gt $OCCT_DIR/{occ/*.brep,step/*.step} -o \$WORK/gt/occt/<name> --points $POINTS   (parts whose gt.json lists a non-analytic surface are dropped)"
  else
    note_command "nvd gt $OCCT_DIR/<part> -o \$WORK/gt/occt/<name> --points $POINTS   for <part> in: $(echo $OCCT_PARTS)   (parts whose gt.json lists a non-analytic surface are dropped)"
  fi
fi

# --- methods ------------------------------------------------------------------------------
method_command() {  # method input output -> the command line, one word per line
  case $1 in
    ransac-default) printf '%s\n' "$RANSAC" "$2" -o "$3" --params default --seed "$RANSAC_SEED" -q ;;
    ransac-tuned) printf '%s\n' "$RANSAC" "$2" -o "$3" --params tuned --seed "$RANSAC_SEED" -q ;;
    nvd) printf '%s\n' "$NVD" reconstruct "$2" -o "$3" ;;
  esac
}

for method in $METHODS; do
  mapfile -t template < <(method_command "$method" "\$WORK/gt/<set>/<part>/points.ply" "\$WORK/pred/$method/<set>/<part>")
  note_command "$(short "${template[*]}")"
done

for set in $SETS; do
  [[ -d "$WORK/gt/$set" ]] || continue
  for part_dir in "$WORK/gt/$set"/*/; do
    part=$(basename "$part_dir")
    for method in $METHODS; do
      out="$WORK/pred/$method/$set/$part"
      rm -rf "$out"
      mapfile -t cmd < <(method_command "$method" "$part_dir/points.ply" "$out")
      t0=$(date +%s.%N)
      if "${cmd[@]}" > "$WORK/logs/${method}_${set}_$part.log" 2>&1; then status=ok; else status=failed; fi
      t1=$(date +%s.%N)
      printf '%s\t%s\t%s\t%s\t%s\n' "$method" "$set" "$part" "$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f", b - a }')" "$status" >> "$TIMES"
      [[ $status == ok ]] || rm -rf "$out"   # scored as an empty prediction, and listed
    done
  done
done

# --- scores -------------------------------------------------------------------------------
note_command "nvd eval \$WORK/pred/<method>/<set> \$WORK/gt/<set> --json > \$WORK/scores/<method>_<set>.json"
for set in $SETS; do
  [[ -d "$WORK/gt/$set" ]] && compgen -G "$WORK/gt/$set/*/gt.json" > /dev/null || continue
  for method in $METHODS; do
    mkdir -p "$WORK/pred/$method/$set"
    "$NVD" eval "$WORK/pred/$method/$set" "$WORK/gt/$set" --json > "$WORK/scores/${method}_$set.json" \
      2> "$WORK/logs/eval_${method}_$set.log" || die "nvd eval failed for $method/$set, see $WORK/logs/eval_${method}_$set.log"
  done
done
total_seconds=$(awk -v a="$start_all" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')

# --- table --------------------------------------------------------------------------------
mkdir -p "$(dirname "$RESULT")"
CPU_MODEL=$(grep -m1 "model name" /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//' || echo unknown)
python3 - "$WORK" "$RESULT" "$SETS" "$METHODS" "$HAVE_NVD_RECONSTRUCT" "$(nproc)" "$CPU_MODEL" \
  "$(git -C "$REPO" rev-parse --short HEAD 2>/dev/null || echo unknown)" "$total_seconds" \
  "$POINTS" "$NOISE" "$RANSAC_SEED" "$LOAD_AT_START" <<'EOF'
import datetime, json, os, sys
(work, result_path, sets, methods, have_nvd, nproc, cpu, rev, total_seconds,
 points, noise, ransac_seed, load_average) = sys.argv[1:]
sets, methods = sets.split(), methods.split()
set_titles = {"synth": "synthetic test parts", "synth_noise": f"synthetic, noise {noise}",
              "occt": "occt-misc analytic parts"}

times = {}
for line in open(os.path.join(work, "times.tsv")):
    m, s, p, t, status = line.rstrip("\n").split("\t")
    times[(m, s, p)] = (float(t), status)

def load(method, s):
    path = os.path.join(work, "scores", f"{method}_{s}.json")
    return json.load(open(path)) if os.path.exists(path) else None

NP = "n/p"
def fmt(v, digits=4):
    return "-" if v is None else f"{v:.{digits}f}"

def row_values(score, method, s):
    shapes, mean = score["shapes"], score["mean"]
    predicted = {c: sum(sh.get(f"n_pred_{c}") or 0 for sh in shapes) for c in "vcs"}
    def cat(key, c):
        return NP if predicted[c] == 0 else fmt(mean.get(f"{key}_{c}"))
    part_times = [times[(method, s, sh["name"])][0] for sh in shapes if (method, s, sh["name"]) in times]
    failed = [sh["name"] for sh in shapes if times.get((method, s, sh["name"]), (0, "ok"))[1] != "ok"]
    cols = {
        "cd": [cat("cd", c) for c in "vcs"],
        "f1": [cat("f1", c) for c in "vcs"],
        "p": [cat("p", c) for c in "vcs"],
        "r": [cat("r", c) for c in "vcs"],
        "fe": NP if predicted["c"] == 0 or predicted["s"] == 0 else fmt(mean.get("fe_f1")),
        "ev": NP if predicted["c"] == 0 or predicted["v"] == 0 else fmt(mean.get("ev_f1")),
        "count": [NP if predicted[c] == 0 else f"{mean.get(f'n_good_{c}') or 0:.1f}/{mean.get(f'n_pred_{c}') or 0:.1f}"
                  for c in "vcs"],
        "gt": "/".join(f"{mean.get(f'n_gt_{c}') or 0:.1f}" for c in "vcs"),
        "time": fmt(sum(part_times) / len(part_times), 2) if part_times else "-",
        "parts": str(len(shapes)) + (f" ({empty} empty)" if (empty := sum(1 for sh in shapes if not sh.get("n_pred_s"))) else ""),
        "failed": failed,
    }
    return cols

header = ["set", "method", "parts", "CD V", "CD C", "CD S", "F1 V", "F1 C", "F1 S", "P V", "P C", "P S",
          "R V", "R C", "R S", "FE", "EV", "# V good/total", "# C good/total", "# S good/total",
          "GT # V/C/S", "s/part"]
rows, per_part, failures = [], [], []
for s in sets:
    for method in methods:
        score = load(method, s)
        if score is None:
            continue
        v = row_values(score, method, s)
        rows.append([set_titles.get(s, s), method, v["parts"], *v["cd"], *v["f1"], *v["p"], *v["r"],
                     v["fe"], v["ev"], *v["count"], v["gt"], v["time"]])
        failures += [f"{method} {s} {p}" for p in v["failed"]]
        for sh in score["shapes"]:
            t = times.get((method, s, sh["name"]), (None, "?"))
            per_part.append([s, sh["name"], method, fmt(sh.get("cd_s")), fmt(sh.get("f1_s")),
                             f"{sh.get('n_good_s', 0)}/{sh.get('n_pred_s', 0)}", str(sh.get("n_gt_s", 0)),
                             fmt(t[0], 2) if t[0] is not None else "-", t[1]])

def markdown(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    out += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(out)

def plain(header, rows):
    widths = [max(len(str(x)) for x in col) for col in zip(header, *rows)]
    line = lambda r: "  ".join(str(x).rjust(w) if i > 1 else str(x).ljust(w) for i, (x, w) in enumerate(zip(r, widths)))
    return "\n".join([line(header), line(["-" * w for w in widths])] + [line(r) for r in rows])

commands = open(os.path.join(work, "commands.txt")).read().rstrip()
skipped = open(os.path.join(work, "skipped.txt")).read().rstrip()
now = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
legend = (f"`{NP}`: the method predicts no primitive of that category (RANSAC has no curves, vertices "
          "or topology; `nvd eval` still scores such a category as CD 1, F1 0). \"(k empty)\" after the part "
          "count: k parts got no surface at all, and each enters the means with CD S = 1, F1 S = 0 (the "
          "reference evaluation's convention). CD is the sum of the two "
          "one-way mean distances on pooled samples (lower is better); F1/P/R are averaged over the "
          "thresholds 0.005..0.1; good = predicted primitives matched with cost < 0.01; counts are means "
          "per part. Canonical frame (bbox diagonal 1.6). s/part = wall time of the method's process "
          "per part (reading, normal handling, detection, writing).")
notes = [
    "RANSAC surfaces are each shape's assigned input points projected onto the shape, so their "
    f"density is that of the {points}-point input (~3,000/unit^2), below the ground truth's "
    "10,000/unit^2: surface F1 of even a perfect surface set is capped near 0.8 here "
    "(shared/notes/peers-and-data.md §6).",
    "Normals: points.ply carries the sampled surface normals, which nvd-ransac uses as given; for the "
    "noisy set the positions are perturbed and the normals are not.",
    f"RANSAC runs are seeded (`--seed {ransac_seed}`, CGAL::get_default_random()) and repeatable.",
]
unprojected = []
for s in sets:
    for method in methods:
        kept = total = 0
        folder = os.path.join(work, "pred", method, s)
        for part in sorted(os.listdir(folder)) if os.path.isdir(folder) else []:
            path = os.path.join(folder, part, "shapes.json")
            if os.path.exists(path):
                info = json.load(open(path))
                kept += info.get("unprojected_points", 0)
                total += info.get("points", 0)
        if kept:
            unprojected.append(f"{method} on {s}: {kept} of {total} points ({100.0 * kept / total:.1f}%)")
if unprojected:
    notes.append("Points written unprojected because CGAL assigned them to a numerically degenerate cone "
                 "(zero angle, apex ~1e15 away; bench/ransac/README.md), still labelled as that shape: "
                 + "; ".join(unprojected) + ".")
if have_nvd == "0":
    notes.append("nvd rows are absent: `nvd --help` lists no `reconstruct` sub-command yet; they appear "
                 "automatically once it exists.")

machine = f"{nproc} cores, {cpu}, load average at start {load_average}"
doc = [f"# nvd vs CGAL Efficient RANSAC (paper Tables 1 and 3, our data)", "",
       f"Date: {now}. Machine: {machine}. Commit: {rev}. Total run time: {float(total_seconds):.0f} s.", "",
       "Commands (`$BUILD` = build folder, `$WORK` = $BUILD/compare):", "", "```", commands, "```", "",
       markdown(header, rows), "", legend, ""]
# The paper's own rows (split-and-fit.tex Tables 1, 2 and 3: ABC test set, the authors'
# evaluation), for orientation only; they are not produced by this run.
published_header = ["published (ABC)", "CD V", "CD C", "CD S", "F1 V", "F1 C", "F1 S", "P V", "P C", "P S",
                    "R V", "R C", "R S", "FE", "EV", "# V", "# C", "# S"]
published = [
    ["RANSAC Default", "-", "-", "0.0205", "-", "-", "0.485", "-", "-", "0.612", "-", "-", "0.462", "-", "-",
     "-", "-", "4.6/10"],
    ["RANSAC Tuned", "-", "-", "0.0162", "-", "-", "0.722", "-", "-", "0.836", "-", "-", "0.681", "-", "-",
     "-", "-", "10.4/12.6"],
    ["NVD-Net (Ours)", "0.0327", "0.0144", "0.0093", "0.785", "0.790", "0.821", "0.810", "0.850", "0.902",
     "0.802", "0.766", "0.781", "0.778", "0.753", "29.6/38.5", "33.8/41.6", "14.2/15.8"],
]
doc += ["For orientation, the paper's published rows (ABC test set, the authors' evaluation; not produced "
        "by this run, and on different data):", "", markdown(published_header, published), ""]
doc += ["Notes:", ""] + [f"- {n}" for n in notes] + [""]
if failures:
    doc += ["Runs that failed (scored as empty predictions):", ""] + [f"- {f}" for f in failures] + [""]
if skipped:
    doc += ["Inputs left out:", "", "```", skipped, "```", ""]
doc += ["## Per part (surfaces)", "", markdown(["set", "part", "method", "CD S", "F1 S", "# S good/total",
                                                "GT # S", "s", "status"], per_part), ""]
open(result_path, "w").write("\n".join(doc))

print("Commands:")
print(commands)
print()
print(plain(header, rows))
print()
print(legend)
for n in notes:
    print("- " + n)
if failures:
    print("Failed runs: " + ", ".join(failures))
if skipped:
    print("Inputs left out:\n" + skipped)
print(f"\nWritten to {result_path} ({machine}, {now}, {float(total_seconds):.0f} s)")
EOF
