#!/usr/bin/env bash
# `nvd render` as a user runs it, under the Vulkan validation layer: real pictures of the
# shipped flange (STEP), a mesh and a point cloud at small sizes, and every bad input giving
# one "nvd: error:" line, exit 1, and no picture.
#   bash render_cli_test.sh NVD_EXECUTABLE SOURCE_DIR
source "$(dirname "$0")/../cli/harness.sh" "$@"
export NVD_VALIDATION=1 LP_NUM_THREADS=2

# expect_picture NAME ARGS...: exit 0, a PNG (signature and IHDR size checked), nothing on
# stderr but the summary line.
expect_picture() {
  local name=$1 size=$2
  shift 2
  local out="$WORK/$name.png"
  if ! "$NVD" render "$@" -o "$out" --size "$size" 2> "$WORK/$name.stderr"; then
    bad "$name: failed: $(cat "$WORK/$name.stderr")"
    return
  fi
  if [[ $(grep -c . "$WORK/$name.stderr") -ne 1 ]] || ! grep -q "^nvd render: " "$WORK/$name.stderr"; then
    bad "$name: unexpected stderr: $(cat "$WORK/$name.stderr")"
    return
  fi
  python3 - "$out" "$size" <<'PY' && ok "$name ($(cat "$WORK/$name.stderr"))" || bad "$name: not a ${size} PNG"
import struct, sys
data = open(sys.argv[1], "rb").read()
w, h = (int(v) for v in sys.argv[2].split("x"))
assert data[:8] == b"\x89PNG\r\n\x1a\n" and data[12:16] == b"IHDR"
assert struct.unpack(">II", data[16:24]) == (w, h)
assert data[-8:-4] == b"IEND"
PY
}

# expect_error NAME PATTERN ARGS...: exit 1, one stderr line "nvd: error: ..." matching
# PATTERN, and no picture written.
expect_error() {
  local name=$1 pattern=$2
  shift 2
  local out="$WORK/bad-$name${EXT:-.png}"
  "$NVD" render "$@" -o "$out" > "$WORK/$name.stdout" 2> "$WORK/$name.stderr"
  local rc=$?
  if [[ $rc -ne 1 ]]; then bad "$name: exit code $rc, expected 1 ($(cat "$WORK/$name.stderr"))"; return; fi
  if [[ $(grep -c . "$WORK/$name.stderr") -ne 1 ]] || ! grep -qE "^nvd: error: .*($pattern)" "$WORK/$name.stderr"; then
    bad "$name: expected one error line matching '$pattern', got: $(cat "$WORK/$name.stderr")"
    return
  fi
  if [[ -e "$out" ]]; then bad "$name: wrote $out"; return; fi
  ok "$name ($(cat "$WORK/$name.stderr"))"
}

printf 'OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n' > "$WORK/tetra.off"
python3 - "$WORK/ring.xyz" <<'PY'
import math, sys
with open(sys.argv[1], "w") as f:
    for i in range(2000):
        a, b = 2 * math.pi * i / 2000, 2 * math.pi * ((i * 37) % 2000) / 2000
        f.write(f"{(2 + math.cos(b)) * math.cos(a)} {(2 + math.cos(b)) * math.sin(a)} {math.sin(b)}\n")
PY
: > "$WORK/empty.xyz"
printf 'ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\nend_header\n' > "$WORK/empty.ply"
echo "not a step file" > "$WORK/broken.step"

printf '1 1 1\n1 1 1\n1 1 1\n' > "$WORK/same.xyz"
"$NVD" udf "$WORK/ring.xyz" -o "$WORK/ring.npy" --resolution 8 2> /dev/null || bad "nvd udf for the .npy case"

expect_picture flange 96x80 "$SRC/samples/flange-110004.step" --view iso
expect_picture flange-top 64x64 "$SRC/samples/flange-110004.step" --view top
expect_picture mesh 64x48 "$WORK/tetra.off" --view front
expect_picture cloud 64x64 "$WORK/ring.xyz"

expect_error missing "no such file" "$WORK/nope.step"
expect_error empty-xyz "empty" "$WORK/empty.xyz"
expect_error empty-ply "empty|no points|0 " "$WORK/empty.ply"
expect_error broken-step "not a readable" "$WORK/broken.step"
expect_error coincident "same.xyz: render: the scene has no extent" "$WORK/same.xyz"
expect_error grid "distance fields cannot be rendered" "$WORK/ring.npy"
expect_error size-zero "between 1 and 8192" "$WORK/tetra.off" --size 0x64
expect_error size-huge "between 1 and 8192" "$WORK/tetra.off" --size 9000x64
expect_error size-text "expected WxH" "$WORK/tetra.off" --size big
expect_error view "unknown view" "$WORK/tetra.off" --view sideways
EXT=.jpg expect_error not-png "must be a .png" "$WORK/tetra.off"

# nvd reconstruct writes preview.png and input.png into its output (and says how long they
# took), and --no-preview leaves them out.
if "$NVD" gt "$SRC/samples/flange-110004.step" -o "$WORK/gt" --points 2000 --resolution 32 > /dev/null 2>&1; then
  if "$NVD" reconstruct "$WORK/gt/points.ply" -o "$WORK/rec" --resolution 32 --boundary analytic > /dev/null 2> "$WORK/rec.stderr"; then
    if [[ -s "$WORK/rec/preview.png" && -s "$WORK/rec/input.png" ]] && grep -qE "^nvd reconstruct: preview +[0-9.]+ s" "$WORK/rec.stderr"; then
      ok "reconstruct wrote preview.png and input.png ($(grep preview "$WORK/rec.stderr"))"
    else
      bad "reconstruct: no preview.png/input.png or no preview progress line: $(cat "$WORK/rec.stderr")"
    fi
  else
    bad "reconstruct failed: $(cat "$WORK/rec.stderr")"
  fi
  # Without a solid the preview shows the fitted surfaces' samples.
  if "$NVD" reconstruct "$WORK/gt/points.ply" -o "$WORK/rec-ns" --resolution 32 --boundary analytic --no-solid > /dev/null 2> "$WORK/rec-ns.stderr" &&
    [[ -s "$WORK/rec-ns/preview.png" ]] && grep -q "preview.png (surface samples)" "$WORK/rec-ns.stderr"; then
    ok "reconstruct --no-solid previews the surface samples"
  else
    bad "reconstruct --no-solid: $(grep preview "$WORK/rec-ns.stderr")"
  fi
  if "$NVD" reconstruct "$WORK/gt/points.ply" -o "$WORK/rec-np" --resolution 32 --boundary analytic --no-preview --quiet > /dev/null 2>&1 &&
    [[ -s "$WORK/rec-np/model.json" && ! -e "$WORK/rec-np/preview.png" && ! -e "$WORK/rec-np/input.png" ]]; then
    ok "reconstruct --no-preview wrote no pictures"
  else
    bad "reconstruct --no-preview"
  fi
else
  bad "nvd gt for the reconstruct check"
fi

echo "render cli: $passed passed, $failed failed"
[[ $failed -eq 0 ]]
