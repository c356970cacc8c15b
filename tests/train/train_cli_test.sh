# nvd-train as a user runs it (called as: bash train_cli_test.sh NVD_TRAIN SOURCE_DIR): usage
# errors and missing inputs give one error line and a non-zero exit; a tiny fit stopped by
# SIGINT writes its checkpoint, exits 130 and resumes; export and evaluate work on the result.
source "$(dirname "$0")/../cli/harness.sh" "$@"
TRAIN=$NVD

expect_error() {  # name, expected exit code ("usage": 100-127), pattern of the single stderr line, command...
  local name=$1 code=$2 pattern=$3
  shift 3
  "$@" >"$WORK/out" 2>"$WORK/err"
  local rc=$?
  local lines
  lines=$(wc -l <"$WORK/err")
  local code_ok=0
  if [[ $code == usage ]]; then ((rc >= 100 && rc <= 127)) && code_ok=1; else [[ $rc -eq $code ]] && code_ok=1; fi
  if [[ $code_ok -eq 1 && $lines -eq 1 ]] && grep -q -- "$pattern" "$WORK/err"; then
    ok "$name"
  else
    bad "$name (exit $rc, $lines stderr lines: $(head -c 300 "$WORK/err"))"
  fi
}

expect_error "no sub-command" usage "usage error: A subcommand is required" "$TRAIN"
expect_error "unknown option" usage "usage error: .*--bogus" "$TRAIN" fit --data "$WORK/d" --run "$WORK/r" --bogus
expect_error "missing --run" usage "usage error: .*--run" "$TRAIN" fit --data "$WORK/d"
expect_error "non-numeric --width" usage "usage error: .*--width" "$TRAIN" fit --data "$WORK/d" --run "$WORK/r" --width eight
expect_error "--which other" usage "usage error: .*--which" "$TRAIN" export --run "$WORK/r" --out "$WORK/w" --which first
expect_error "missing data folder" 1 "nvd-train: error: data folder $WORK/nowhere does not exist" \
  "$TRAIN" fit --data "$WORK/nowhere" --run "$WORK/r"
mkdir -p "$WORK/empty/train" "$WORK/empty/val"
expect_error "empty train folder" 1 "train/ holds no .nvdp patch" "$TRAIN" fit --data "$WORK/empty" --run "$WORK/r0"
expect_error "export without run" 1 "run folder $WORK/none does not exist" \
  "$TRAIN" export --run "$WORK/none" --out "$WORK/w.nvdw"
expect_error "evaluate missing weights" 1 "nvd-train: error: " \
  "$TRAIN" evaluate --weights "$WORK/none.nvdw" --data "$WORK/empty/train"

"$TRAIN" toy-data --out "$WORK/d" --train-files 2 --val-files 1 --patches 2 >/dev/null && ok "toy-data" || bad "toy-data"
expect_error "unknown --device" 1 "nvd-train: error: --device must be auto, cpu or cuda, got tpu" \
  "$TRAIN" fit --data "$WORK/d" --run "$WORK/r1" --device tpu

# A fit that would run long, stopped by SIGINT once it has taken a few steps.
"$TRAIN" fit --data "$WORK/d" --run "$WORK/run" --width 2 --batch 1 --threads 1 --steps 100000 --val-every 3 \
  --checkpoint-every 1000 >"$WORK/fit.log" 2>&1 &
pid=$!
for _ in $(seq 1 600); do
  [[ -f "$WORK/run/train.csv" && $(wc -l <"$WORK/run/train.csv") -ge 5 ]] && break
  sleep 0.1
done
kill -INT $pid
wait $pid
rc=$?
[[ $rc -eq 130 && -f "$WORK/run/checkpoint.pt" ]] && grep -q "stopped by SIGINT" "$WORK/fit.log" &&
  ok "SIGINT writes the checkpoint, exit 130" || bad "SIGINT: exit $rc, $(tail -2 "$WORK/fit.log")"
[[ ! -e "$WORK/run/checkpoint.pt.tmp" ]] && ok "no temporary checkpoint left" || bad "checkpoint.pt.tmp left"
stopped=$(grep -o "stopped by SIGINT at step [0-9]*" "$WORK/fit.log" | grep -o "[0-9]*$")

"$TRAIN" fit --data "$WORK/d" --run "$WORK/run" --threads 1 --steps $((stopped + 3)) >"$WORK/resume.log" 2>&1
rc=$?
[[ $rc -eq 0 ]] && grep -q "resuming $WORK/run at step $stopped " "$WORK/resume.log" &&
  ok "resumes at step $stopped" || bad "resume: exit $rc, $(head -3 "$WORK/resume.log")"
rows=$(($(wc -l <"$WORK/run/train.csv") - 1))
[[ $rows -eq $((stopped + 3)) ]] && ok "train.csv has one row per step" || bad "train.csv has $rows rows"
expect_error "resume with another width" 1 "was started with --width 2, --width 8 disagrees" \
  "$TRAIN" fit --data "$WORK/d" --run "$WORK/run" --width 8 --steps 1

"$TRAIN" export --run "$WORK/run" --which last --out "$WORK/w.nvdw" --parity "$WORK/parity" --threads 1 >"$WORK/export.log" 2>&1 &&
  [[ -f "$WORK/w.nvdw" && -f "$WORK/parity/inputs.npy" && -f "$WORK/parity/probabilities.npy" ]] &&
  ok "export" || bad "export: $(cat "$WORK/export.log")"
"$TRAIN" evaluate --weights "$WORK/w.nvdw" --data "$WORK/d/val" --threads 1 >"$WORK/eval.log" 2>&1 &&
  grep -q "^val loss .* | net P .* F1 .* | analytic P .* | all-boundary F1 .* band voxels in 2 patches$" "$WORK/eval.log" &&
  ok "evaluate" || bad "evaluate: $(cat "$WORK/eval.log")"
expect_error "export --parity x.npz" 1 "give a folder" \
  "$TRAIN" export --run "$WORK/run" --which last --out "$WORK/w2.nvdw" --parity "$WORK/p.npz"

echo "$passed passed, $failed failed"
[[ $failed -eq 0 ]]
