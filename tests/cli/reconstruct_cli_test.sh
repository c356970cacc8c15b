#!/usr/bin/env bash
# `nvd reconstruct` as a user runs it, under the Vulkan validation layer (synchronization
# validation on): a real run on the shipped flange at a small grid, the ground-truth frame
# and labels lining up, and every bad input giving a one-line error, exit 1, and no
# half-written output folder (an older complete result stays untouched).
#   bash reconstruct_cli_test.sh NVD_EXECUTABLE SOURCE_DIR
source "$(dirname "$0")/../cli/harness.sh" "$@"
export NVD_VALIDATION=1 LP_NUM_THREADS=2

# expect_error NAME PATTERN ARGS...: exit 1, one stderr line starting "nvd: error:" that
# matches PATTERN, no validation message, and no OUTDIR ($WORK/out-NAME) left behind.
expect_error() {
  local name=$1 pattern=$2
  shift 2
  local out="$WORK/out-$name"
  "$NVD" reconstruct "$@" -o "$out" --quiet > "$WORK/$name.stdout" 2> "$WORK/$name.stderr"
  local rc=$?
  local lines
  lines=$(grep -c . "$WORK/$name.stderr")
  if [[ $rc -ne 1 ]]; then bad "$name: exit code $rc, expected 1"; return; fi
  if [[ $lines -ne 1 ]] || ! grep -qE "^nvd: error: .*($pattern)" "$WORK/$name.stderr"; then
    bad "$name: expected one error line matching '$pattern', got: $(cat "$WORK/$name.stderr")"
    return
  fi
  if compgen -G "$out*" > /dev/null; then bad "$name: left $(ls -d "$out"*) behind"; return; fi
  ok "$name ($(cat "$WORK/$name.stderr"))"
}

# A ground truth with labels at R = 48 and 3000 points.
"$NVD" gt "$SRC/samples/flange-110004.step" -o "$WORK/gt" --points 3000 --labels --resolution 48 > /dev/null ||
  { echo "FAILED: nvd gt"; exit 1; }

# 1. A real run with the ground-truth boundary; the frame comes from gt.json.
if "$NVD" reconstruct "$WORK/gt/points.ply" -o "$WORK/rec" --boundary "$WORK/gt/labels.npy" --json \
  > "$WORK/rec.stdout" 2> "$WORK/rec.stderr"; then
  missing=""
  for f in vertices.ply curves.ply surfaces.ply adj_matrix.txt model.json segmentation.ply model.step model_mesh.ply; do
    [[ -s "$WORK/rec/$f" ]] || missing="$missing $f"
  done
  if [[ -n "$missing" ]]; then bad "run: missing$missing"; else ok "run wrote the layout, model.json and segmentation.ply"; fi
  python3 - "$WORK/rec/model.json" "$WORK/rec.stdout" <<'PY' && ok "model.json: finished, gt.json frame, surfaces found, --json line" || bad "model.json content"
import json, sys
m = json.load(open(sys.argv[1]))
assert m["finished"] is True
assert m["frame"]["source"].endswith("gt.json"), m["frame"]["source"]
assert m["frame"]["scale"] == 1.0 and m["frame"]["center"] == [0.0, 0.0, 0.0]
# Known gap at this small size (R = 48, 3000 points; goal: the part's 19 surfaces and a solid
# of one body that explains every point): measured 9 surfaces (three from the completion, two
# fitted ones absorbed by their neighbours, fit/absorb_fragments.cpp) and a valid closed solid
# of one body and 6 faces whose status names one cluster of points off its faces (51 % of the
# points on them; before the absorption two bodies, 13 faces, two clusters, 94 %). Pinned, so
# that a change either way shows; when it reaches the goal, assert it.
print(f"KNOWN GAP flange R=48: {len(m['surfaces'])} surfaces (goal 19), brep {m['brep']['faces']} faces, status: {m['brep']['status']}")
assert len(m["surfaces"]) == 9, len(m["surfaces"])
assert m["absorbed_fragments"] == 2, m["absorbed_fragments"]
assert m["brep"]["valid"] is True and m["brep"]["closed"] is True and m["brep"]["solids"] == 1, m["brep"]
assert m["brep"]["faces"] == 6, m["brep"]["faces"]
assert m["brep"]["status"].startswith("features missing: 1 cluster"), m["brep"]["status"]
assert m["completion"]["added_surfaces"] == 3 and len(m["completion"]["unexplained_clusters"]) == 1, m["completion"]
stages = [t["stage"] for t in m["times"]]
for s in ["udf", "boundary", "cells", "fit cells", "grow and merge", "residue ransac", "retype and merge", "curves", "vertices"]:
    assert s in stages, s
assert "brep" in m and m["layout"] == "cells"
steps = m["brep"]["stage_seconds"]
assert [t["stage"] for t in steps[:2]] == ["occupancy", "faces"] and all(t["seconds"] >= 0 for t in steps), steps
line = json.loads(open(sys.argv[2]).read().strip().splitlines()[-1])
assert line["counts"]["surfaces"] == len(m["surfaces"])
PY
  if grep -q "vulkan validation" "$WORK/rec.stderr"; then bad "validation messages: $(grep -m3 'vulkan validation' "$WORK/rec.stderr")"; else ok "no validation message"; fi
  # The scores, not the exit code. Known gap (goal: surface F1 >= 0.6, what R = 128 reaches in
  # docs/guide.md): measured at this size surface F1 0.386, curve F1 0.286, FE F1 0.429 (0.255
  # and 0.447 before the absorption), each asserted within 0.02.
  if "$NVD" eval "$WORK/rec" "$WORK/gt" --json > "$WORK/eval.json" 2> "$WORK/eval.stderr" &&
    python3 - "$WORK/eval.json" > "$WORK/eval.txt" 2>&1 <<'PY'
import json, sys
e = json.load(open(sys.argv[1]))
print(f"KNOWN GAP flange R=48: surface F1 {e['f1_s']:.3f} (goal >= 0.6), curve F1 {e['f1_c']:.3f}, FE F1 {e['fe_f1']:.3f}")
assert (e["n_gt_s"], e["n_pred_s"]) == (19, 9), (e["n_gt_s"], e["n_pred_s"])
for key, measured in (("f1_s", 0.386), ("f1_c", 0.286), ("fe_f1", 0.429)):
    assert abs(e[key] - measured) <= 0.02, f"{key} {e[key]:.3f}, measured before {measured}"
PY
  then
    ok "nvd eval: $(cat "$WORK/eval.txt")"
  else
    bad "nvd eval: $(cat "$WORK/eval.stderr" "$WORK/eval.txt")"
  fi
  # --matches lists every predicted surface once, with the truth it matched or "-".
  if "$NVD" eval "$WORK/rec" "$WORK/gt" --matches > "$WORK/matches.txt" 2>&1 &&
    python3 - "$WORK/matches.txt" "$WORK/eval.json" <<'PY'
import json, sys
rows = [l.split() for l in open(sys.argv[1]) if l.startswith("surface ")]
e = json.load(open(sys.argv[2]))
assert [int(r[1]) for r in rows] == list(range(e["n_pred_s"])), rows
matched = [r for r in rows if r[2] != "-"]
assert all(0 <= int(r[2]) < e["n_gt_s"] and float(r[3]) >= 0 for r in matched), matched
assert sum(float(r[3]) < 0.01 for r in matched) == e["n_good_s"], (matched, e["n_good_s"])
PY
  then ok "nvd eval --matches: one row per predicted surface, its good matches n_good_s"; else bad "nvd eval --matches: $(head -5 "$WORK/matches.txt")"; fi
  "$NVD" eval "$WORK/rec" "$WORK/gt" --matches --json > /dev/null 2>&1 && bad "--matches --json accepted" || ok "--matches excludes --json"
else
  bad "run: $(cat "$WORK/rec.stderr")"
fi

# The STEP file reads back through OCC (nvd gt reads STEP) with the solid's face count
# (--keep-faces: one surface per face, not per primitive).
if "$NVD" gt "$WORK/rec/model.step" -o "$WORK/readback" --keep-faces > "$WORK/readback.txt" 2>&1; then
  python3 - "$WORK/rec/model.json" "$WORK/readback/gt.json" <<'PY' && ok "model.step reads back with the solid's faces" || bad "model.step read back differs"
import json, sys
m, g = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
assert m["brep"]["valid"] is True, m["brep"]["status"]
assert len(g["surfaces"]) == m["brep"]["faces"], (len(g["surfaces"]), m["brep"]["faces"])
PY
else
  bad "model.step does not read back: $(tail -1 "$WORK/readback.txt")"
fi

# 2. Bad inputs.
expect_error missing "file not found" "$WORK/nope.ply" --resolution 32
: > "$WORK/empty.ply"
expect_error empty "empty" "$WORK/empty.ply" --resolution 32
ascii_cloud() {  # ascii_cloud FILE N ROW_COMMAND: an N-point ascii PLY whose rows python prints
  { printf 'ply\nformat ascii 1.0\nelement vertex %d\nproperty float x\nproperty float y\nproperty float z\nend_header\n' "$2"
    python3 -c "$3"; } > "$1"
}
ascii_cloud "$WORK/nan.ply" 200 'import math
for i in range(200): print("nan 0 0" if i == 57 else f"{math.cos(i)} {math.sin(i)} {i / 200}")'
expect_error nan "not finite|NaN|nan" "$WORK/nan.ply" --resolution 32
head -c 400 "$WORK/gt/points.ply" > "$WORK/truncated.ply"
expect_error truncated "truncated.ply: truncated: the header declares 3000 vertex records but the data ends" "$WORK/truncated.ply" --resolution 32
ascii_cloud "$WORK/degenerate.ply" 200 'for i in range(200): print("0.5 0.5 0.5")'
expect_error degenerate "coincident|degenerate" "$WORK/degenerate.ply" --resolution 32
expect_error wrong_labels "resolution" "$WORK/gt/points.ply" --boundary "$WORK/gt/labels.npy" --resolution 32
# --boundary nvd without --weights finds the shipped network (weights/nvdnet.nvdw).
if "$NVD" boundary "$WORK/gt/points.ply" --boundary nvd --resolution 32 -o "$WORK/shipped.npy" 2> "$WORK/shipped.stderr" &&
  [[ -s "$WORK/shipped.npy" ]] && grep -q "^nvd boundary: nvd, 32^3" "$WORK/shipped.stderr"; then
  ok "--boundary nvd uses the shipped weights"
else
  bad "--boundary nvd without --weights: $(cat "$WORK/shipped.stderr")"
fi
NVD_WEIGHTS="$WORK/no-such.nvdw" expect_error shipped_weights_missing "NVD_WEIGHTS: .*no-such.nvdw is not a file" \
  "$WORK/gt/points.ply" --boundary nvd --resolution 32
expect_error network_resolution "resolution 40: the network boundary needs a multiple of 16 from 32 \\(e.g. 32 or 48\\)" \
  "$WORK/gt/points.ply" --boundary nvd --resolution 40
head -c 100 "$WORK/gt/points.ply" > "$WORK/bad.nvdw"
expect_error bad_weights "bad.nvdw" "$WORK/gt/points.ply" --boundary nvd --weights "$WORK/bad.nvdw" --resolution 32
echo '{"center": [0, 0], "scale": 1}' > "$WORK/frame.json"
expect_error bad_frame "frame" "$WORK/gt/points.ply" --frame "$WORK/frame.json" --resolution 32

# 3. A failing run leaves an older complete result as it was.
cp -r "$WORK/rec" "$WORK/keep"
"$NVD" reconstruct "$WORK/nope.ply" -o "$WORK/keep" --quiet 2> /dev/null
if [[ $? -eq 1 ]] && diff -rq "$WORK/rec" "$WORK/keep" > /dev/null; then ok "old result kept after a failed run"; else bad "old result changed by a failed run"; fi
if compgen -G "$WORK/keep.partial-*" > /dev/null; then bad "partial folder left"; fi

echo "$passed passed, $failed failed"
[[ $failed -eq 0 ]]
