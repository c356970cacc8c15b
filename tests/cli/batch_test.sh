#!/usr/bin/env bash
# `nvd batch` as a user runs it (docs/batch.md): a list with good, missing and garbage inputs
# (the bad ones fail, the others finish), a resumed run that skips what is done and redoes a
# half-finished one, a per-input timeout, SIGTERM stopping the children, shards through
# deploy/shard_env.sh with simulated Slurm and Kubernetes variables (their union is the whole
# list, no input twice), and bad arguments giving one-line errors.
#   bash batch_test.sh NVD_EXECUTABLE SOURCE_DIR
source "$(dirname "$0")/../cli/harness.sh" "$@"
SHARD_ENV="$SRC/deploy/shard_env.sh"
# Two children at once on a 2-core machine: one lavapipe thread each.
export LP_NUM_THREADS=1
# A tiny grid without the B-Rep solid keeps each reconstruction to a couple of seconds.
RECONSTRUCT=(--resolution 48 --boundary analytic --no-solid)

# Inputs: two scans of the shipped flange, a renamed copy, a garbage PLY and a missing file.
"$NVD" gt "$SRC/samples/flange-110004.step" -o "$WORK/gt2000" --points 2000 > /dev/null || { echo "FAILED: nvd gt"; exit 1; }
"$NVD" gt "$SRC/samples/flange-110004.step" -o "$WORK/gt1500" --points 1500 --seed 7 > /dev/null || { echo "FAILED: nvd gt"; exit 1; }
mkdir -p "$WORK/data/d1" "$WORK/data/d2" "$WORK/data/d3" "$WORK/data/d4" "$WORK/lists"
cp "$WORK/gt2000/points.ply" "$WORK/data/d1/points.ply"
cp "$WORK/gt1500/points.ply" "$WORK/data/d2/points.ply"
cp "$WORK/gt2000/points.ply" "$WORK/data/d3/part.ply"
printf 'ply\nformat ascii 1.0\nthis is not a header\n' > "$WORK/data/d4/garbage.ply"
cat > "$WORK/lists/all.txt" <<'EOF'
# relative paths are relative to this file's folder
../data/d1/points.ply

../data/d2/points.ply
../data/d3/part.ply
../data/d4/garbage.ply
../data/d5/missing.ply
EOF
OUT="$WORK/out"

# check_summary CSV EXPECTED: the summary's name:status pairs, in list order.
check_summary() {
  local got
  got=$(python3 - "$1" <<'PY'
import csv, sys
print(" ".join(f"{r['name']}:{r['status']}" for r in csv.DictReader(open(sys.argv[1]))))
PY
)
  [[ $got == "$2" ]] || { echo "summary $1: got '$got', expected '$2'"; return 1; }
}

# 1. A first run: three finish, the garbage and the missing input fail, exit 2.
"$NVD" batch "$WORK/lists/all.txt" -o "$OUT" --jobs 2 -- "${RECONSTRUCT[@]}" > "$WORK/run1.stdout" 2> "$WORK/run1.stderr"
rc=$?
if [[ $rc -eq 2 ]]; then ok "first run: exit 2 (some failed)"; else bad "first run: exit $rc: $(tail -3 "$WORK/run1.stderr")"; fi
check_summary "$OUT/summary.csv" "d1-points:ok d2-points:ok d3-part:ok d4-garbage:failed d5-missing:failed" &&
  ok "first run: summary statuses and names" || bad "first run summary"
python3 - "$OUT" <<'PY' && ok "first run: counts from model.json, reasons, logs, no partial folders" || bad "first run: summary content"
import csv, json, os, sys
out = sys.argv[1]
rows = list(csv.DictReader(open(f"{out}/summary.csv")))
for r in rows:
    assert os.path.getsize(f"{out}/logs/{r['name']}.log") > 0, r["name"]
    if r["status"] == "ok":
        m = json.load(open(f"{out}/{r['name']}/model.json"))
        assert m["finished"] and m["input"] == r["input"], r
        assert int(r["surfaces"]) == m["counts"]["surfaces"] > 0, r
        assert int(r["curves"]) == m["counts"]["curves"] and int(r["vertices"]) == m["counts"]["vertices"], r
        assert r["exit_code"] == "0" and float(r["seconds"]) > 0 and r["solid_valid"] == "", r
    else:
        assert int(r["exit_code"]) == 1 and not os.path.exists(f"{out}/{r['name']}"), r
assert "file not found" in rows[4]["message"], rows[4]
assert "garbage.ply" in rows[3]["message"], rows[3]
assert not [f for f in os.listdir(out) if ".partial-" in f], os.listdir(out)
PY
grep -q "d5-missing  *failed" "$WORK/run1.stdout" && ok "summary table printed" || bad "no summary table: $(cat "$WORK/run1.stdout")"

# 2. Resumed: finished inputs are skipped (their folders untouched), the failed ones redone.
stamp=$(stat -c %Y.%s "$OUT/d1-points/model.json")
"$NVD" batch "$WORK/lists/all.txt" -o "$OUT" --quiet --json -- "${RECONSTRUCT[@]}" > "$WORK/run2.stdout" 2> "$WORK/run2.stderr"
rc=$?
check_summary "$OUT/summary.csv" "d1-points:skipped d2-points:skipped d3-part:skipped d4-garbage:failed d5-missing:failed" &&
  [[ $rc -eq 2 && $(stat -c %Y.%s "$OUT/d1-points/model.json") == "$stamp" && ! -s "$WORK/run2.stderr" ]] &&
  ok "resumed run skips the finished inputs" || bad "resumed run: exit $rc, $(cat "$WORK/run2.stderr")"
python3 - "$WORK/run2.stdout" <<'PY' && ok "--json: one line with counts and rows" || bad "--json output: $(cat "$WORK/run2.stdout")"
import json, sys
j = json.loads(open(sys.argv[1]).read())
assert j["counts"]["skipped"] == 3 and j["counts"]["failed"] == 2, j["counts"]
assert j["inputs"][0]["surfaces"] > 0 and j["inputs"][4]["exit_code"] == 1
PY
grep -v -e garbage -e missing "$WORK/lists/all.txt" > "$WORK/lists/good.txt"
# Half-finished: an unfinished model.json and a killed run's temp folder are redone / removed.
python3 - "$OUT/d2-points/model.json" <<'PY'
import json, sys
m = json.load(open(sys.argv[1])); m["finished"] = False; json.dump(m, open(sys.argv[1], "w"))
PY
mkdir -p "$OUT/d2-points.partial-999999"
"$NVD" batch "$WORK/lists/good.txt" -o "$OUT" --quiet -- "${RECONSTRUCT[@]}" > /dev/null 2> "$WORK/run3.stderr"
rc=$?
check_summary "$OUT/summary.csv" "d1-points:skipped d2-points:ok d3-part:skipped" && [[ $rc -eq 0 ]] &&
  [[ ! -e "$OUT/d2-points.partial-999999" ]] && grep -q '"finished": true' "$OUT/d2-points/model.json" &&
  ok "half-finished input redone, exit 0 when all ok or skipped" || bad "half-finished redo: exit $rc $(cat "$WORK/run3.stderr")"

# 3. Timeout: the child's process group is killed, the input recorded as timeout, no folder left.
head -2 "$WORK/lists/all.txt" > "$WORK/lists/one.txt"
start=$SECONDS
"$NVD" batch "$WORK/lists/one.txt" -o "$WORK/out-timeout" --timeout 0.3 --quiet -- "${RECONSTRUCT[@]}" > /dev/null 2>&1
rc=$?
check_summary "$WORK/out-timeout/summary.csv" "d1-points:timeout" && [[ $rc -eq 2 && $((SECONDS - start)) -lt 20 ]] &&
  [[ -z $(ls "$WORK/out-timeout" | grep -v -e logs -e summary.csv) ]] &&
  ok "timeout recorded, nothing left behind" || bad "timeout: exit $rc, $(ls "$WORK/out-timeout")"

# 4. SIGTERM to the batch stops its children (no reconstruct of this OUTDIR survives), exit 143.
"$NVD" batch "$WORK/lists/good.txt" -o "$WORK/out-signal" --jobs 2 --quiet -- "${RECONSTRUCT[@]}" > /dev/null 2>&1 &
batch_pid=$!
children() { ps -eo args | grep -c "[r]econstruct .*$WORK/out-signal/"; }
for _ in $(seq 100); do [[ $(children) -ge 1 ]] && break; sleep 0.1; done
seen=$(children)
kill -TERM $batch_pid
wait $batch_pid
rc=$?
sleep 0.2
if [[ $seen -ge 1 && $rc -eq 143 && $(children) -eq 0 ]] &&
  grep -q ",interrupted," "$WORK/out-signal/summary.csv"; then
  ok "SIGTERM stops the children, exit 143, summary says interrupted"
else
  bad "SIGTERM: children before $seen, after $(children), exit $rc"
fi

# 5. Shards through deploy/shard_env.sh, on one machine with simulated scheduler variables,
#    over the finished OUTDIR (a shared file system) and inputs whose names need more folders.
mkdir -p "$WORK/data/x/a" "$WORK/data/y/a" "$WORK/data/odd name"
cp "$WORK/lists/good.txt" "$WORK/lists/shards.txt"
printf '../data/x/a/points.ply\n../data/y/a/points.ply\n../data/odd name/b#1.ply\n../data/d5/missing.ply\n' >> "$WORK/lists/shards.txt"
# check_shards N: the shards' rows together are the list, each once, each in its index % N shard;
# the concatenation documented in docs/batch.md gives them back in list order.
check_shards() {
  local n=$1
  (head -n 1 "$OUT/summary-0-of-$n.csv"; tail -q -n +2 "$OUT"/summary-*-of-$n.csv | sort -t, -k1,1n) > "$WORK/merged-$n.csv"
  python3 - "$OUT" "$n" "$WORK/lists/shards.txt" "$WORK/merged-$n.csv" <<'PY'
import csv, os, sys
out, n, listfile, merged = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4]
base = os.path.dirname(listfile)
expected = [os.path.normpath(os.path.join(base, l.strip())) for l in open(listfile) if l.strip() and not l.startswith("#")]
seen = []
for i in range(n):
    for r in csv.DictReader(open(f"{out}/summary-{i}-of-{n}.csv")):
        assert int(r["index"]) % n == i, (i, r)
        seen.append(r)
assert sorted(r["input"] for r in seen) == sorted(expected), (seen, expected)
assert len({r["input"] for r in seen}) == len(seen) == len(expected)
names = {r["input"]: r["name"] for r in seen}
assert len(set(names.values())) == len(names), names
assert names[expected[3]] == "x-a-points" and names[expected[4]] == "y-a-points", names
assert names[expected[5]] == "odd_name-b_1", names
assert [r["input"] for r in csv.DictReader(open(merged))] == expected
assert all(r["status"] == ("skipped" if int(r["index"]) < 3 else "failed") for r in seen), seen
PY
}
all_ran=1
for id in 1 2 3; do  # Slurm: --array=1-3
  SLURM_ARRAY_TASK_ID=$id SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_COUNT=3 \
    bash "$SHARD_ENV" "$NVD" batch "$WORK/lists/shards.txt" -o "$OUT" --quiet -- "${RECONSTRUCT[@]}" > /dev/null 2>&1
  [[ $? -eq 2 ]] || all_ran=0
done
[[ $all_ran -eq 1 ]] && check_shards 3 && ok "Slurm array of 3: union of shards is the list, no input twice" ||
  bad "Slurm shards"
# The documented sbatch script, run as Slurm would run array task 1 of 3 (deploy/ found through
# the submit folder), gives shard 1/3 again.
names_of() { cut -d, -f1,2,4 "$1"; }
names_of "$OUT/summary-1-of-3.csv" > "$WORK/shard1.expected"
(cd "$WORK" && SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_COUNT=3 SLURM_SUBMIT_DIR="$SRC" NVD="$NVD" \
  bash "$SRC/deploy/slurm/nvd_batch.sbatch" "$WORK/lists/shards.txt" "$OUT" "${RECONSTRUCT[@]}" > /dev/null 2>&1)
rc=$?
[[ $rc -eq 2 ]] && diff <(names_of "$OUT/summary-1-of-3.csv") "$WORK/shard1.expected" > /dev/null &&
  ok "deploy/slurm/nvd_batch.sbatch runs its task's shard" || bad "nvd_batch.sbatch: exit $rc"
all_ran=1
for index in 0 1; do  # Kubernetes Indexed Job, completions: 2
  JOB_COMPLETION_INDEX=$index NVD_SHARD_COUNT=2 \
    bash "$SHARD_ENV" "$NVD" batch "$WORK/lists/shards.txt" -o "$OUT" --quiet -- "${RECONSTRUCT[@]}" > /dev/null 2>&1
  [[ $? -eq 2 ]] || all_ran=0
done
[[ $all_ran -eq 1 ]] && check_shards 2 && ok "Kubernetes Indexed Job of 2: union of shards is the list, no input twice" ||
  bad "Kubernetes shards"
msg=$(bash "$SHARD_ENV" --print 2>&1)
[[ $? -eq 1 && $(echo "$msg" | wc -l) -eq 1 && $msg == *"no shard variables"* ]] && ok "shard_env.sh without variables: $msg" ||
  bad "shard_env.sh without variables: $msg"
msg=$(JOB_COMPLETION_INDEX=2 NVD_SHARD_COUNT=2 bash "$SHARD_ENV" --print 2>&1)
[[ $? -eq 1 && $msg == *"not in 0..1"* ]] && ok "shard_env.sh index out of range: $msg" || bad "shard_env.sh range: $msg"

# 6. Bad arguments: exit 1, one line "nvd: error: ..." matching PATTERN.
expect_error() {
  local name=$1 pattern=$2
  shift 2
  "$NVD" batch "$@" > /dev/null 2> "$WORK/$name.stderr"
  local rc=$?
  if [[ $rc -ne 1 ]]; then bad "$name: exit code $rc, expected 1"; return; fi
  if [[ $(grep -c . "$WORK/$name.stderr") -ne 1 ]] || ! grep -qE "^nvd: error: .*($pattern)" "$WORK/$name.stderr"; then
    bad "$name: expected one error line matching '$pattern', got: $(cat "$WORK/$name.stderr")"
    return
  fi
  ok "$name ($(cat "$WORK/$name.stderr"))"
}
expect_error shard_index "0-based" "$WORK/lists/good.txt" -o "$WORK/bad" --shard 3/2
expect_error shard_count "at least 1" "$WORK/lists/good.txt" -o "$WORK/bad" --shard 0/0
expect_error shard_text "i/n" "$WORK/lists/good.txt" -o "$WORK/bad" --shard half
expect_error missing_list "nope.txt: file not found" "$WORK/lists/nope.txt" -o "$WORK/bad"
{ cat "$WORK/lists/good.txt"; echo "../data/d3/../d1/points.ply"; } > "$WORK/lists/dup.txt"
expect_error duplicate_line "dup.txt:6: duplicate .*line 2" "$WORK/lists/dup.txt" -o "$WORK/bad"
printf '# nothing\n\n' > "$WORK/lists/empty.txt"
expect_error empty_list "no inputs" "$WORK/lists/empty.txt" -o "$WORK/bad"
expect_error jobs "--jobs 0" "$WORK/lists/good.txt" -o "$WORK/bad" --jobs 0
expect_error output_after_dashes "chooses each input's output" "$WORK/lists/good.txt" -o "$WORK/bad" -- -o x
expect_error bad_reconstruct_option "rejected the options.*--bogus" "$WORK/lists/good.txt" -o "$WORK/bad-option" --quiet -- --bogus
[[ $(grep -c ",failed,109," "$WORK/bad-option/summary.csv") -eq 1 && $(grep -c ",not run," "$WORK/bad-option/summary.csv") -eq 2 ]] &&
  ok "a rejected reconstruct option stops the batch after the first input" || bad "bad option: $(cat "$WORK/bad-option/summary.csv")"

"$NVD" --help | grep -q "Exit codes" && "$NVD" batch --help | grep -q "2 the batch ran but some inputs failed" &&
  ok "nvd --help and nvd batch --help document the exit codes" || bad "exit codes not in --help"

echo "$passed passed, $failed failed"
[[ $failed -eq 0 ]]
