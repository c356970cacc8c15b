#!/usr/bin/env bash
# Interrupted runs never lie: `nvd reconstruct -o OUTDIR` over an older complete result is
# stopped by SIGINT, SIGTERM and SIGKILL at several points (during the UDF, during fitting,
# during the solid stage, while the output is being written; the progress lines on stderr
# time the signal). Each time OUTDIR must still be exactly the older result, byte for byte.
# SIGINT/SIGTERM must leave no temporary folder beside it and exit 128 + signal; SIGKILL may
# leave one, and the next complete run must clear it and put a finished result in place.
#   bash interrupt_test.sh NVD_EXECUTABLE SOURCE_DIR
source "$(dirname "$0")/../cli/harness.sh" "$@"
export LP_NUM_THREADS=2

R=48  # the runs' grid: about 4 s to the end here, so each point falls in its stage
"$NVD" gt "$SRC/samples/flange-110004.step" -o "$WORK/gt" --points 3000 > /dev/null || { echo "FAILED: nvd gt"; exit 1; }
OUT="$WORK/out/result"
mkdir -p "$WORK/out"
# The older result: another resolution, so a new result in its place could not pass for it.
"$NVD" reconstruct "$WORK/gt/points.ply" -o "$OUT" --resolution 32 --boundary analytic --quiet > /dev/null 2> "$WORK/old.stderr" ||
  { echo "FAILED: the older run: $(cat "$WORK/old.stderr")"; exit 1; }
cp -a "$OUT" "$WORK/reference"
python3 -c 'import json,sys; assert json.load(open(sys.argv[1]))["finished"] is True' "$OUT/model.json" ||
  { echo "FAILED: the older result is not finished"; exit 1; }

# What lies beside OUTDIR other than OUTDIR itself (temporary folders of the runs).
leftovers() { (cd "$WORK/out" && ls -A | grep -vx result); }

# interrupt SIGNAL WHEN: start a run, send SIGNAL once stderr shows the progress line WHEN
# (or after WHEN seconds if it is a number, or once the run's temporary folder exists if WHEN is
# "writing"), then check OUTDIR and its siblings.
interrupt() {
  local sig=$1 when=$2 name="$1 at '$2'"
  local err="$WORK/run.stderr"
  : > "$err"
  # bash starts background commands with SIGINT ignored (no job control in a script); a user's
  # Ctrl-C reaches a foreground nvd with the default action, which `env` puts back.
  env --default-signal=INT,TERM "$NVD" reconstruct "$WORK/gt/points.ply" -o "$OUT" --resolution $R --boundary analytic > /dev/null 2> "$err" &
  local pid=$!
  if [[ $when =~ ^[0-9.]+$ ]]; then
    sleep "$when"
  elif [[ $when == writing ]]; then
    until [[ -d "$OUT.partial-$pid" ]]; do
      kill -0 "$pid" 2> /dev/null || break
      sleep 0.005
    done
  else
    until grep -q "^nvd reconstruct: $when " "$err"; do
      kill -0 "$pid" 2> /dev/null || break
      sleep 0.01
    done
  fi
  kill "-$sig" "$pid" 2> /dev/null
  { wait "$pid"; } 2> /dev/null  # no "Killed" line from bash
  local rc=$? expected
  case $sig in INT) expected=130 ;; TERM) expected=143 ;; KILL) expected=137 ;; esac
  if [[ $rc -ne $expected ]]; then
    bad "$name: exit code $rc, expected $expected (did the run end before the signal? $(tail -1 "$err"))"
  elif ! diff -r "$WORK/reference" "$OUT" > /dev/null; then
    bad "$name: OUTDIR is no longer the older result: $(diff -rq "$WORK/reference" "$OUT" | head -3 | tr '\n' ' ')"
  elif [[ $sig != KILL && -n "$(leftovers)" ]]; then
    bad "$name: left $(leftovers | tr '\n' ' ')beside OUTDIR"
  else
    ok "$name: OUTDIR is still the older result$([[ $sig != KILL ]] && echo ", nothing left beside it")"
  fi
  # Each case starts clean of the last one's failures (SIGKILL's are kept for the final run).
  if [[ $sig != KILL ]]; then
    local l
    while read -r l; do [[ -n $l ]] && rm -rf "${WORK:?}/out/$l"; done < <(leftovers)
  fi
}

# Points: 0.5 s in (the UDF); "cells" (printed as fitting starts); "vertices" (the last fit
# line, printed as the solid stage starts); "solid" (printed just before writing starts: on a
# loaded machine the signal can still land before the temporary folder exists); "writing" (the
# temporary folder exists: the layout, segmentation, STEP, mesh, model.json and the previews
# take a few tenths of a second).
for sig in INT TERM KILL; do
  for when in 0.5 cells vertices solid writing; do
    interrupt "$sig" "$when"
  done
done

# After the SIGKILLs: a complete run replaces OUTDIR with a finished result and clears the
# temporary folders the killed runs left (OUTDIR given as "DIR/", the way a shell completes it).
stale=$(leftovers | wc -l)
# SIGKILL while writing (at "writing", once its temporary folder exists) leaves that folder;
# without one the cleanup below would go untested.
[[ $stale -gt 0 ]] || bad "no SIGKILL left a temporary folder beside OUTDIR"
if "$NVD" reconstruct "$WORK/gt/points.ply" -o "$OUT/" --resolution $R --boundary analytic --quiet > /dev/null 2> "$WORK/final.stderr"; then
  if diff -r "$WORK/reference" "$OUT" > /dev/null; then
    bad "the complete run left the older result in place"
  elif ! python3 -c 'import json,sys; assert json.load(open(sys.argv[1]))["finished"] is True' "$OUT/model.json"; then
    bad "the complete run's model.json is not finished"
  elif [[ -n "$(leftovers)" ]]; then
    bad "the complete run left $(leftovers | tr '\n' ' ')beside OUTDIR ($stale before it)"
  else
    ok "a complete run after the SIGKILLs put a finished result in place and cleared $stale stale folder(s)"
  fi
else
  bad "the complete run failed: $(tail -1 "$WORK/final.stderr")"
fi

echo "$passed passed, $failed failed"
[[ $failed -eq 0 ]]
