#!/usr/bin/env bash
# Runs every command of docs/guide.md, in the order the guide gives them, as a user would.
#   bash guide_test.sh NVD_EXECUTABLE SOURCE_DIR
#
# The convention docs/guide.md follows:
#   ```sh       a runnable block: this test runs it. Only commands that work on a plain build
#               go there, with options small enough for CI (e.g. --resolution 96).
#   ```text     output, or commands this test must not run: make, apt-get, cmake builds,
#               FreeCAD, Slurm/Kubernetes, anything needing trained network weights.
#   ```bash, ```python, any other tag or none: shown, never run.
# Every sh block runs in its own `bash -e -o pipefail`, in one temporary working folder that
# holds a link to the repository's samples/ and whatever earlier blocks wrote (files carry over
# from block to block, shell variables do not). `nvd` is a shell function calling the
# executable under test. The first block that exits non-zero fails the test, naming its number
# and its line in docs/guide.md, with the end of its output.
# The guide's links to pictures and documents are checked too, and a sh block may not hold a
# command of the kinds kept out above.
# A ```text block right after a sh block (blank lines between at most) is that block's output
# as the guide quotes it, and the run must print it: every quoted line must be a line of the
# block's output, numbers included, except timings (a number followed by "s", and a column
# headed "seconds"), the scratch folder's path, and lines holding "..." (elided). Lines naming
# llvmpipe are compared only where the run's device is llvmpipe too.
# NVD_GUIDE_KEEP=DIR keeps the scratch folder there (DIR/run: the files, DIR/NNN.out: each
# block's output), to refresh the output the guide quotes.
set -uo pipefail
NVD=$1
SRC=$2
GUIDE="$SRC/docs/guide.md"
if [[ -n "${NVD_GUIDE_KEEP:-}" ]]; then
  rm -rf "$NVD_GUIDE_KEEP" && mkdir -p "$NVD_GUIDE_KEEP" && WORK=$(cd "$NVD_GUIDE_KEEP" && pwd) || exit 1
else
  WORK=$(mktemp -d)
  trap 'rm -rf "$WORK"' EXIT
fi
export LP_NUM_THREADS=${LP_NUM_THREADS:-2}

fail() { echo "FAILED: $*"; exit 1; }
[[ -x "$NVD" ]] || fail "$NVD is not an executable"
[[ -f "$GUIDE" ]] || fail "$GUIDE not found"

# Split the sh blocks into $WORK/blocks/NNN.sh; NNN.line holds the block's first line number,
# NNN.quoted the text block that quotes its output (if one follows it).
mkdir -p "$WORK/blocks" "$WORK/run"
awk -v dir="$WORK/blocks" '
  /^```/ {
    if (!inside) {
      inside = 1
      tag = substr($0, 4)
      sub(/[ \t]+$/, "", tag)
      if (tag == "sh") { n++; file = sprintf("%s/%03d.sh", dir, n); printf "%d\n", NR + 1 > sprintf("%s/%03d.line", dir, n) }
      else if (tag == "text" && after_sh) { file = sprintf("%s/%03d.quoted", dir, n); printf "" > file }
      else file = ""
      after_sh = 0
      next
    }
    if ($0 ~ /^```[ \t]*$/) { inside = 0; after_sh = (file ~ /\.sh$/); file = ""; next }
  }
  !inside && $0 !~ /^[ \t]*$/ { after_sh = 0 }
  inside && file != "" { print > file }
  END { if (inside) { print "unclosed code block at the end of the guide" > "/dev/stderr"; exit 3 } }
' "$GUIDE" || fail "docs/guide.md: a code block is not closed"
blocks=( "$WORK"/blocks/*.sh )
[[ -e "${blocks[0]}" ]] || fail "docs/guide.md has no \`\`\`sh block"
echo "docs/guide.md: ${#blocks[@]} sh blocks"

# The kept-out kinds of command must not be in a sh block.
for b in "${blocks[@]}"; do
  if grep -nE '^[[:space:]]*(sudo[[:space:]]+)?(make|apt-get|apt|cmake|freecad|freecadcmd|FreeCAD|sbatch|srun|kubectl)([[:space:]]|$)' "$b" > "$WORK/kept-out"; then
    fail "sh block $(basename "$b" .sh) (docs/guide.md line $(cat "${b%.sh}.line")) runs a command kept out of sh blocks: $(head -1 "$WORK/kept-out")"
  fi
done

# Every relative link (pictures, documents) names a file of the repository.
grep -oE '\]\([^)#[:space:]]+' "$GUIDE" | sed 's/^](//' | sort -u > "$WORK/links" || true
while read -r link; do
  [[ $link =~ ^[a-z]+: ]] && continue
  [[ -e "$SRC/docs/$link" ]] || fail "docs/guide.md links to $link, which does not exist"
done < "$WORK/links"

ln -s "$SRC/samples" "$WORK/run/samples"
total_start=$EPOCHREALTIME
for b in "${blocks[@]}"; do
  n=$(basename "$b" .sh)
  line=$(cat "${b%.sh}.line")
  start=$EPOCHREALTIME
  (
    cd "$WORK/run" || exit 1
    nvd() { "$NVD" "$@"; }
    export NVD
    export -f nvd
    bash -e -o pipefail "$b"
  ) > "$WORK/$n.out" 2>&1
  rc=$?
  seconds=$(awk -v a="$start" -v b="$EPOCHREALTIME" 'BEGIN { print b - a }')
  if [[ $rc -ne 0 ]]; then
    echo "--- block $n (docs/guide.md line $line):"
    cat "$b"
    echo "--- its last output:"
    tail -n 20 "$WORK/$n.out"
    fail "sh block $n (docs/guide.md line $line) exited $rc"
  fi
  printf 'ok: block %s (line %s) %.1f s: %s\n' "$n" "$line" "$seconds" "$(grep -m1 -vE '^[[:space:]]*(#|$)' "$b")"
  if [[ -f "${b%.sh}.quoted" ]]; then
    if ! python3 - "${b%.sh}.quoted" "$WORK/$n.out" "$WORK" > "$WORK/$n.compare" 2>&1 <<'PY'
import re, sys
quoted = open(sys.argv[1]).read().splitlines()
output = open(sys.argv[2]).read().splitlines()
work = sys.argv[3]
timing = re.compile(r"\b\d+(\.\d+)? ?s\b")
def normal(line, seconds_column=None):
    line = line.replace(work + "/", "WORK/")
    line = re.sub(r"/\S*/run/", "WORK/run/", line)
    tokens = timing.sub("<time>", line).split()
    if seconds_column is not None and seconds_column < len(tokens):
        tokens[seconds_column] = "<time>"
    return " ".join(tokens)
on_llvmpipe = any("llvmpipe" in l for l in output)
header_columns, seconds_column = None, None
compared, missing = 0, []
for q in quoted:
    if "..." in q or not q.strip() or ("llvmpipe" in q and not on_llvmpipe):
        continue
    tokens = q.split()
    if "seconds" in tokens:
        header_columns, seconds_column = len(tokens), tokens.index("seconds")
    # A table row under a "seconds" header: its value in that column is a timing (the last
    # column, a message, may be empty, so rows can be a token short of the header).
    row = header_columns is not None and len(tokens) in (header_columns - 1, header_columns)
    column = seconds_column if row and re.fullmatch(r"[-\d.]+", tokens[seconds_column]) else None
    want = normal(q, column)
    if not any(normal(o, column) == want for o in output):
        missing.append(q)
    compared += 1
for q in missing:
    print("quoted, not printed: " + q)
print(f"{compared - len(missing)} of {compared} quoted lines printed")
sys.exit(1 if missing else 0)
PY
    then
      echo "--- block $n (docs/guide.md line $line) prints:"
      tail -n 20 "$WORK/$n.out"
      cat "$WORK/$n.compare"
      fail "the text block after sh block $n (docs/guide.md line $line) quotes output the run does not print"
    fi
    echo "    quoted output: $(tail -1 "$WORK/$n.compare")"
  fi
done
printf 'all %d sh blocks of docs/guide.md ran, %.1f s\n' "${#blocks[@]}" "$(awk -v a="$total_start" -v b="$EPOCHREALTIME" 'BEGIN { print b - a }')"
