#!/usr/bin/env bash
# Existing reconstructions scored against two ground truths of the same parts, without
# reconstructing again: `nvd gt` per primitive (its default: faces on one surface and edges on
# one curve merged) and `nvd gt --keep-faces` (one surface per B-Rep face, as before). Prints
# the face/edge -> surface/curve counts and a per-part table of F1 S / C / V and FE.
#
#   bash bench/rescore_per_primitive.sh NVD OUT INPUT=PRED_SET_DIR...
#
# PRED_SET_DIR holds one reconstruction folder per part (e.g. raw_inputs.sh's
# WORK/TAG/pred/normals/occt); the parts are NVD_RESCORE_OCCT (the six occt-misc parts of
# bench/results/raw-inputs.md by default), 10k points as raw_inputs.sh samples them.
set -euo pipefail
NVD=$1 OUT=$2
shift 2
OCCT=${NVD_RESCORE_OCCT:-"occ/mal_ecrou.brep occ/mal_tige.brep occ/mal_vis.brep occ/wedge_ok.brep occ/fuse.brep step/screw.step"}
mkdir -p "$OUT"
for p in $OCCT; do
  name=$(basename "${p%.*}")
  "$NVD" gt "/usr/share/opencascade/data/$p" -o "$OUT/gt-merged/$name" --points 10000 > "$OUT/gt-merged-$name.txt"
  "$NVD" gt "/usr/share/opencascade/data/$p" -o "$OUT/gt-faces/$name" --points 10000 --keep-faces > "$OUT/gt-faces-$name.txt"
  echo "$name: $(grep '^merged:' "$OUT/gt-merged-$name.txt")"
done
inputs=()
for pair in "$@"; do
  input=${pair%%=*} dir=${pair#*=}
  for gt in faces merged; do "$NVD" eval "$dir" "$OUT/gt-$gt" --json > "$OUT/scores_${gt}_$input.json"; done
  inputs+=("$input")
done
python3 - "$OUT" "${inputs[@]}" <<'PY'
import json, sys
out, inputs = sys.argv[1], sys.argv[2:]
keys = ("f1_s", "f1_c", "f1_v", "fe_f1")
fmt = lambda x: "-" if x is None else f"{x:.3f}"
def mean(values):
    values = [v for v in values if v is not None]
    return sum(values) / len(values) if values else None
print("| input | part | keep-faces: F1 S / C / V / FE | per primitive: F1 S / C / V / FE |")
print("|---|---|---|---|")
for i in inputs:
    faces, merged = ({s["name"]: s for s in json.load(open(f"{out}/scores_{g}_{i}.json"))["shapes"]} for g in ("faces", "merged"))
    parts = list(faces)
    for p in parts:
        print(f"| {i} | {p} | " + " / ".join(fmt(faces[p][k]) for k in keys) + " | " + " / ".join(fmt(merged[p][k]) for k in keys) + " |")
    print(f"| {i} | mean | " + " / ".join(fmt(mean(faces[p][k] for p in parts)) for k in keys) + " | **" +
          " / ".join(fmt(mean(merged[p][k] for p in parts)) for k in keys) + "** |")
PY
