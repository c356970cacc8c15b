#!/usr/bin/env bash
# The progress display (cli/progress_display.h) as a user sees it: piped, `nvd reconstruct`
# writes exactly one plain line per finished stage; on a terminal (a pseudo-terminal from
# util-linux `script`) a stage longer than a second is also redrawn in place ("\r ... \e[K")
# and the finished lines are the same as piped; TERM=dumb and --quiet draw no live line. Then
# `nvd batch` on a terminal: its "k/n done" line, and the same per-input lines as piped.
#   bash progress_test.sh NVD_EXECUTABLE SOURCE_DIR
source "$(dirname "$0")/../cli/harness.sh" "$@"
command -v script > /dev/null || { echo "FAILED: util-linux 'script' is not installed (apt-get install util-linux)"; exit 1; }
# One lavapipe thread: the UDF stage of this cloud then takes a few seconds on any CPU, the
# "longer than a second" the live line needs.
export LP_NUM_THREADS=1
"$NVD" gt "$SRC/samples/flange-110004.step" -o "$WORK/gt" --points 4000 > /dev/null || { echo "FAILED: nvd gt"; exit 1; }
ARGS=(reconstruct "$WORK/gt/points.ply" --resolution 96 --boundary analytic --no-preview)
# The live line appears at once instead of after a second, so the redraw check does not depend
# on how fast this machine runs a stage.
export NVD_PROGRESS_SHOW_AFTER_MS=0

# Runs nvd with ARGS under a pseudo-terminal; its stderr (stdout goes to /dev/null) into $1.
on_terminal() {
  local out=$1
  shift
  local cmd
  printf -v cmd '%q ' "$@"
  script -qec "$cmd > /dev/null" /dev/null < /dev/null > "$out"
}
# The finished lines of a terminal capture: the live lines and their erasures removed, and the
# terminal's "\r\n" back to "\n".
finished_lines() {
  python3 -c '
import re, sys
text = open(sys.argv[1], "rb").read().decode()
text = text.replace("\r\n", "\n")
text = re.sub(r"\r[^\r\n]*\x1b\[K", "", text)  # a live line drawn, or "\r\e[K" erasing one
sys.stdout.write(text)' "$1"
}
# Stage names of "nvd reconstruct: STAGE  SECONDS s  DETAIL" lines (the seconds differ run to run).
stage_names() { sed -E 's/^(nvd reconstruct: [a-z ]*[a-z]) +[0-9]+\.[0-9]{2} s  .*$/\1/' "$1"; }

# (a) Piped: plain lines only, one per stage, as before the display existed.
"$NVD" "${ARGS[@]}" -o "$WORK/piped" 2> "$WORK/piped.err" > /dev/null || bad "piped reconstruct exit code"
if grep -q $'\r' "$WORK/piped.err" || grep -q $'\e' "$WORK/piped.err"; then bad "piped stderr has \\r or escapes"
else ok "piped stderr has no \\r and no escapes"; fi
for stage in udf boundary cells "fit cells" vertices solid write; do
  grep -Eq "^nvd reconstruct: $stage +[0-9]+\.[0-9]{2} s  " "$WORK/piped.err" || bad "piped: no '$stage' line"
done
[ "$(grep -c . "$WORK/piped.err")" = "$(grep -Ec '^nvd reconstruct: [a-z ]+ +[0-9]+\.[0-9]{2} s  ' "$WORK/piped.err")" ] \
  && ok "piped: every stderr line is a stage line" || bad "piped: a stderr line that is not a stage line"

# (b) On a terminal: redraws of a running stage, then the same finished lines.
on_terminal "$WORK/tty.err" "$NVD" "${ARGS[@]}" -o "$WORK/tty"
redraws=$(grep -aoE $'\rnvd reconstruct: [a-z ]+ +[0-9]+\\.[0-9] s  [-|/\\\\]\e\\[K' "$WORK/tty.err" | wc -l)
if [ "$redraws" -ge 2 ]; then ok "terminal: the running stage is redrawn in place ($redraws redraws)"
else bad "terminal: $redraws redraws of a running stage"; cat -A "$WORK/tty.err" | head -5; fi
finished_lines "$WORK/tty.err" > "$WORK/tty.lines"
if grep -q $'[\r\e]' "$WORK/tty.lines"; then bad "terminal: a \\r or escape outside the live lines"; cat -A "$WORK/tty.lines"
elif diff <(stage_names "$WORK/piped.err") <(stage_names "$WORK/tty.lines") > /dev/null; then
  ok "terminal: the finished stage lines are the piped ones"
else bad "terminal: finished lines differ from piped"; diff <(stage_names "$WORK/piped.err") <(stage_names "$WORK/tty.lines"); fi
[ -f "$WORK/tty/model.json" ] && ok "terminal: the result is written" || bad "terminal: no model.json"

# (c) TERM=dumb and --quiet on a terminal: no live line (no "\r" but the terminal's line ends,
# no escape); --quiet: nothing at all.
on_terminal "$WORK/dumb.err" env TERM=dumb "$NVD" "${ARGS[@]}" --no-solid -o "$WORK/dumb"
if sed 's/\r$//' "$WORK/dumb.err" | grep -q $'[\r\e]'; then bad "TERM=dumb: a live line was drawn"; cat -A "$WORK/dumb.err" | head -3
elif grep -q "^nvd reconstruct: udf " "$WORK/dumb.err"; then ok "TERM=dumb: plain lines only"
else bad "TERM=dumb: no stage lines"; fi
on_terminal "$WORK/quiet.err" "$NVD" reconstruct "$WORK/gt/points.ply" --resolution 64 --boundary analytic --no-preview --no-solid --quiet -o "$WORK/quiet"
[ ! -s "$WORK/quiet.err" ] && ok "--quiet on a terminal: no stderr" || { bad "--quiet on a terminal wrote stderr"; cat -A "$WORK/quiet.err"; }

# (d) nvd batch on a terminal: the whole batch's "k/n done" line, and the piped per-input lines.
mkdir -p "$WORK/list"
cp "$WORK/gt/points.ply" "$WORK/list/a.ply"
printf 'a.ply\nmissing.ply\n' > "$WORK/list/list.txt"
CHILD=(-- --resolution 48 --no-solid --no-preview)
"$NVD" batch "$WORK/list/list.txt" -o "$WORK/bpiped" "${CHILD[@]}" 2> "$WORK/bpiped.err" > /dev/null
grep -q $'[\r\e]' "$WORK/bpiped.err" && bad "piped batch: \\r or escapes" || ok "piped batch: no \\r and no escapes"
on_terminal "$WORK/btty.err" "$NVD" batch "$WORK/list/list.txt" -o "$WORK/btty" "${CHILD[@]}"
grep -aqE $'\rnvd batch: [0-2]/2 done, [0-2] ok, [0-2] failed +[0-9]+\\.[0-9] s  [-|/\\\\]\e\\[K' "$WORK/btty.err" \
  && ok "terminal batch: the k/n done line is redrawn" || { bad "terminal batch: no k/n done line"; cat -A "$WORK/btty.err"; }
# The per-input lines without their seconds, which differ run to run.
no_seconds() { sed -E 's/ [0-9.]+ s  / /'; }
if diff <(no_seconds < "$WORK/bpiped.err") <(finished_lines "$WORK/btty.err" | no_seconds) > /dev/null &&
  grep -q "^nvd batch: \[2/2\]" "$WORK/bpiped.err"; then ok "terminal batch: the finished lines are the piped ones"
else bad "terminal batch: finished lines differ"; diff <(no_seconds < "$WORK/bpiped.err") <(finished_lines "$WORK/btty.err" | no_seconds); fi

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
