#!/usr/bin/env bash
# `nvd render` as a user runs it, under the Vulkan validation layer: real pictures of the
# shipped flange (STEP), a mesh and a point cloud at small sizes, and every bad input giving
# one "nvd: error:" line, exit 1, and no picture.
#   bash render_cli_test.sh NVD_EXECUTABLE SOURCE_DIR
source "$(dirname "$0")/../cli/harness.sh" "$@"
export NVD_VALIDATION=1 LP_NUM_THREADS=2

# expect_picture NAME SIZE PIXELS ARGS...: exit 0, a PNG (signature and IHDR size checked),
# nothing on stderr but the summary line, and pixels that show the model (PIXELS, see
# check_pixels below).
expect_picture() {
  local name=$1 size=$2 pixels=$3
  shift 3
  local out="$WORK/$name.png"
  if ! "$NVD" render "$@" -o "$out" --size "$size" 2> "$WORK/$name.stderr"; then
    bad "$name: failed: $(cat "$WORK/$name.stderr")"
    return
  fi
  if [[ $(grep -c . "$WORK/$name.stderr") -ne 1 ]] || ! grep -q "^nvd render: " "$WORK/$name.stderr"; then
    bad "$name: unexpected stderr: $(cat "$WORK/$name.stderr")"
    return
  fi
  python3 - "$out" "$size" <<'PY' || { bad "$name: not a ${size} PNG"; return; }
import struct, sys
data = open(sys.argv[1], "rb").read()
w, h = (int(v) for v in sys.argv[2].split("x"))
assert data[:8] == b"\x89PNG\r\n\x1a\n" and data[12:16] == b"IHDR"
assert struct.unpack(">II", data[16:24]) == (w, h)
assert data[-8:-4] == b"IEND"
PY
  local report
  if report=$(check_pixels "$out" "$pixels" 2>&1); then ok "$name ($(cat "$WORK/$name.stderr")); $report"; else bad "$name: $report"; fi
}

# check_pixels PNG "drawn=LO-HI [CLASS=MIN ...] [shades=N]": decodes the PNG (8-bit RGB, any
# filter) and checks that the picture shows the model: the four corners are background
# (white), the share of drawn pixels is within LO-HI, each CLASS (the base colours of
# render/scene.cpp: plane, cylinder, cone, sphere, torus, other, mesh, cloud; lit, so matched
# by chromaticity) covers at least MIN of the drawn pixels, and the drawn pixels hold at
# least N distinct colours (shading, a depth ramp). Dark pixels (edges, max channel < 80)
# count as drawn but belong to no class.
check_pixels() {
  python3 - "$1" "$2" <<'PY'
import struct, sys, zlib
data = open(sys.argv[1], "rb").read()
pos, idat = 8, b""
while pos < len(data):
    n, kind = struct.unpack(">I4s", data[pos:pos + 8])
    body = data[pos + 8:pos + 8 + n]
    if kind == b"IHDR":
        w, h, depth, colour_type = struct.unpack(">IIBB", body[:10])
        if (depth, colour_type) != (8, 2): sys.exit(f"not 8-bit RGB (depth {depth}, colour type {colour_type})")
    elif kind == b"IDAT":
        idat += body
    pos += 12 + n
raw, stride, previous, pixels = zlib.decompress(idat), 3 * w, bytearray(3 * w), []
for y in range(h):
    f, row = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
    for i in range(stride):
        a, b, c = (row[i - 3] if i >= 3 else 0), previous[i], (previous[i - 3] if i >= 3 else 0)
        if f == 1: row[i] = (row[i] + a) & 255
        elif f == 2: row[i] = (row[i] + b) & 255
        elif f == 3: row[i] = (row[i] + (a + b) // 2) & 255
        elif f == 4:
            p = a + b - c
            pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
            row[i] = (row[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
    pixels.append([tuple(row[3 * x:3 * x + 3]) for x in range(w)])
    previous = row
base = {"plane": (0.55, 0.68, 0.88), "cylinder": (0.96, 0.62, 0.30), "cone": (0.50, 0.82, 0.42),
        "sphere": (0.78, 0.52, 0.88), "torus": (0.95, 0.84, 0.35), "other": (0.72, 0.72, 0.72),
        "mesh": (0.74, 0.76, 0.80), "cloud": (0.45, 0.62, 0.90)}
chroma = lambda c: tuple(v / sum(c) for v in c) if sum(c) else (1 / 3,) * 3
white = (255, 255, 255)
corners = [pixels[0][0], pixels[0][w - 1], pixels[h - 1][0], pixels[h - 1][w - 1]]
if any(c != white for c in corners): sys.exit(f"corners {corners} are not the white background")
drawn = [p for row in pixels for p in row if p != white]
classes = {}
for p in drawn:
    if max(p) < 80: continue
    best = min(base, key=lambda k: sum((x - y) ** 2 for x, y in zip(chroma(p), chroma(base[k]))))
    classes[best] = classes.get(best, 0) + 1
share = len(drawn) / (w * h)
report = f"drawn {share:.3f}, " + " ".join(f"{k} {v / max(1, len(drawn)):.3f}" for k, v in sorted(classes.items()))
report += f", {len(set(drawn))} colours"
for want in sys.argv[2].split():
    key, value = want.split("=")
    if key == "drawn":
        lo, hi = (float(v) for v in value.split("-"))
        if not lo <= share <= hi: sys.exit(f"{report}: drawn share outside {lo}-{hi}")
    elif key == "shades":
        if len(set(drawn)) < int(value): sys.exit(f"{report}: fewer than {value} colours")
    elif classes.get(key, 0) < float(value) * len(drawn):
        sys.exit(f"{report}: {key} below {value} of the drawn pixels")
print(report)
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

# Measured (lavapipe): the flange iso 0.49 drawn (plane 0.47, cylinder 0.18, cone 0.14 of
# it, 285 colours), top 0.61 (plane 0.60, cone 0.14, cylinder 0.04, 177 colours), the
# tetrahedron 0.32 (0.79 mesh grey, the rest its dark edges), the ring cloud 0.51 (depth ramp,
# 222 colours).
expect_picture flange 96x80 "drawn=0.40-0.60 plane=0.35 cylinder=0.12 cone=0.08 shades=100" "$SRC/samples/flange-110004.step" --view iso
expect_picture flange-top 64x64 "drawn=0.50-0.72 plane=0.45 cone=0.08 cylinder=0.02 shades=80" "$SRC/samples/flange-110004.step" --view top
expect_picture mesh 64x48 "drawn=0.25-0.40 mesh=0.6 shades=2" "$WORK/tetra.off" --view front
expect_picture cloud 64x64 "drawn=0.40-0.60 cloud=0.9 shades=100" "$WORK/ring.xyz"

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
