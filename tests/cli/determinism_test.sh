#!/usr/bin/env bash
# Determinism: `nvd reconstruct` on the same input with the same options writes the same bytes,
# run after run and whatever the CPU thread count (NVD_THREADS, the TBB cap). Every file of the
# output folder is compared byte for byte (model.step, the layout PLYs, adj_matrix.txt,
# segmentation.ply, model_mesh.ply, preview.png, input.png); model.json after dropping its
# wall-clock fields ("times", "seconds"). Two parts: the shipped flange with its ground-truth
# boundary (many cells, curves, vertices), and a synthetic part with the analytic boundary
# (few cells, so the residue RANSAC finds most faces: the seeded random path), and that part's
# points without normals (the estimated normals).
# The solid stage has wall-clock budgets (OCC booleans, UnifySameDomain); these parts finish
# far inside them, and a run that hit one could differ with machine load.
#   bash determinism_test.sh NVD_EXECUTABLE SOURCE_DIR
source "$(dirname "$0")/../cli/harness.sh" "$@"
export LP_NUM_THREADS=2
unset NVD_WRITE_OWNER_GRID

# model.json without the timing fields, keys sorted, so that two runs compare as text.
normalize() { python3 "$SRC/scripts/model_json_untimed.py" --finished "$1"; }

# same_outputs A B: every file of A is in B with the same bytes, and B has no others.
same_outputs() {
  local a=$1 b=$2 diffs=""
  if [[ "$(cd "$a" && ls -A)" != "$(cd "$b" && ls -A)" ]]; then
    echo "file lists differ: [$(cd "$a" && ls -A | tr '\n' ' ')] vs [$(cd "$b" && ls -A | tr '\n' ' ')]"
    return 1
  fi
  for f in "$a"/*; do
    local n
    n=$(basename "$f")
    if [[ $n == model.json ]]; then
      cmp -s <(normalize "$f") <(normalize "$b/$n") || diffs="$diffs $n"
    else
      cmp -s "$f" "$b/$n" || diffs="$diffs $n"
    fi
  done
  [[ -z $diffs ]] || { echo "differ:$diffs"; return 1; }
}

# check NAME INPUT ARGS...: three runs (1 thread, 1 thread again, 2 threads) compared with the first.
check() {
  local name=$1
  shift
  local runs=("1:a" "1:b" "2:a") run
  for run in "${runs[@]}"; do
    local t=${run%%:*} out="$WORK/$name-t${run/:/}"
    if ! NVD_THREADS=$t "$NVD" reconstruct "$@" -o "$out" --quiet > /dev/null 2> "$out.stderr"; then
      bad "$name: NVD_THREADS=$t run failed: $(tail -1 "$out.stderr")"
      return
    fi
  done
  local must=""
  for f in model.json model.step model_mesh.ply segmentation.ply adj_matrix.txt surfaces.ply curves.ply \
    vertices.ply preview.png; do
    [[ -s "$WORK/$name-t1a/$f" ]] || must="$must $f"
  done
  if [[ -n $must ]]; then bad "$name: the first run lacks$must (the comparison would not cover them)"; return; fi
  local why
  if why=$(same_outputs "$WORK/$name-t1a" "$WORK/$name-t1b"); then ok "$name: two runs with 1 thread are identical"
  else bad "$name: two runs with 1 thread: $why"; fi
  if why=$(same_outputs "$WORK/$name-t1a" "$WORK/$name-t2a"); then ok "$name: 1 thread and 2 threads are identical"
  else bad "$name: 1 thread vs 2 threads: $why"; fi
}

# The normalizer itself must see a change outside the timing fields (else the model.json
# comparison could not fail).
mkdir -p "$WORK/n1" "$WORK/n2"
echo '{"finished": true, "times": [{"stage": "udf", "seconds": 1}], "brep": {"seconds": 2, "faces": 3}}' > "$WORK/n1/model.json"
echo '{"finished": true, "times": [{"stage": "udf", "seconds": 9}], "brep": {"seconds": 8, "faces": 3}}' > "$WORK/n2/model.json"
if same_outputs "$WORK/n1" "$WORK/n2" > /dev/null; then ok "the comparison ignores timing fields"; else bad "timing fields are compared"; fi
echo '{"finished": true, "times": [], "brep": {"seconds": 2, "faces": 4}}' > "$WORK/n2/model.json"
if same_outputs "$WORK/n1" "$WORK/n2" > /dev/null; then bad "a changed face count compares equal"; else ok "the comparison sees other fields"; fi

"$NVD" gt "$SRC/samples/flange-110004.step" -o "$WORK/flange" --points 4000 --labels --resolution 72 > /dev/null ||
  { echo "FAILED: nvd gt flange"; exit 1; }
"$NVD" gen --seed 110007 -o "$WORK/gen" > /dev/null || { echo "FAILED: nvd gen"; exit 1; }
"$NVD" gt "$WORK/gen/110007.step" -o "$WORK/part" --points 3000 > /dev/null || { echo "FAILED: nvd gt part"; exit 1; }

check flange "$WORK/flange/points.ply" --boundary "$WORK/flange/labels.npy" --resolution 72
check part "$WORK/part/points.ply" --boundary analytic --resolution 64
# The same points without normals: nvd estimates them (normals/), in parallel, the same way.
python3 "$SRC/bench/strip_normals.py" "$WORK/part/points.ply" "$WORK/part.xyz"
check bare "$WORK/part.xyz" --boundary analytic --resolution 64

echo "$passed passed, $failed failed"
[[ $failed -eq 0 ]]
