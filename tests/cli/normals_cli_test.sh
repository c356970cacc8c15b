# `nvd normals` as a user runs it: a bare cloud of a box gets unit normals that point outward
# (written beside the points in the input's units), --score against the normals the file
# carries, an open sheet still gets consistent normals and says it encloses no volume, and bad
# input gets one line and exit 1. A noisy box is denoised (says so, and its points come closer
# to the faces) unless --no-denoise.
source "$(dirname "$0")/../cli/harness.sh" "$@"

# A 2 x 1 x 0.5 box in millimetres, 4000 points on its faces with their outward normals.
python3 - "$WORK" <<'PY'
import math, random, sys
random.seed(7)
size = (2.0, 1.0, 0.5)
areas = [size[1] * size[2], size[0] * size[2], size[0] * size[1]]
with open(sys.argv[1] + "/box.xyz", "w") as bare, open(sys.argv[1] + "/box_normals.xyz", "w") as given, \
        open(sys.argv[1] + "/sheet.xyz", "w") as sheet, open(sys.argv[1] + "/noisy_box.xyz", "w") as noisy:
    for _ in range(4000):
        axis = random.choices(range(3), weights=areas)[0]
        side = random.choice((0.0, 1.0))
        p = [random.uniform(0, s) for s in size]
        p[axis] = side * size[axis]
        n = [0.0, 0.0, 0.0]
        n[axis] = 1.0 if side else -1.0
        bare.write("%.6f %.6f %.6f\n" % tuple(p))
        given.write("%.6f %.6f %.6f %g %g %g\n" % (*p, *n))
        # Gaussian noise of 1 % of the diagonal (2.3 mm): 2 voxels at R = 256.
        noisy.write("%.6f %.6f %.6f\n" % tuple(c + random.gauss(0, 0.0229) for c in p))
    for _ in range(2000):
        x, y = random.uniform(0, 3), random.uniform(0, 2)
        sheet.write("%.6f %.6f %.6f\n" % (x, y, 0.2 * math.sin(x)))
PY

# The (x, y, z, nx, ny, nz) rows of a PLY that nvd normals writes (binary float32).
cat > "$WORK/ply_rows.py" <<'PY'
import struct
def rows_of(path):
    with open(path, "rb") as f:
        count = 0
        while True:
            words = f.readline().decode().split()
            if words[:2] == ["element", "vertex"]: count = int(words[2])
            if words == ["end_header"]: break
        return list(struct.iter_unpack("<6f", f.read(24 * count)))
PY

if "$NVD" normals "$WORK/box.xyz" -o "$WORK/box.ply" 2> "$WORK/box.err" && grep -q "signs from the outside" "$WORK/box.err"; then
  ok "a bare box gets normals"
else
  bad "nvd normals on a bare box: $(cat "$WORK/box.err")"
fi
# Every written normal is unit length and points away from the box's centre, and the points
# are the input's (millimetres, not the canonical frame).
if python3 - "$WORK/box.ply" <<'PY'
import sys
sys.path.insert(0, sys.argv[1].rsplit("/", 1)[0])
from ply_rows import rows_of
rows = rows_of(sys.argv[1])
assert len(rows) == 4000, len(rows)
outward = sum((x - 1.0) * nx + (y - 0.5) * ny + (z - 0.25) * nz > 0 for x, y, z, nx, ny, nz in rows)
unit = all(abs(nx * nx + ny * ny + nz * nz - 1) < 1e-4 for *_, nx, ny, nz in rows)
inside = all(-1e-4 <= x <= 2.0001 and -1e-4 <= y <= 1.0001 and -1e-4 <= z <= 0.5001 for x, y, z, *_ in rows)
print(outward, unit, inside)
sys.exit(0 if outward == 4000 and unit and inside else 1)
PY
then ok "every normal unit, outward, at the input's points"; else bad "the written normals are not all unit and outward"; fi

score=$("$NVD" normals "$WORK/box_normals.xyz" --score 2>/dev/null)
if [[ "$score" =~ median\ 0\.0[0-9],\ p95\ [0-9.]+.*flipped\ 0\.0000 ]]; then ok "--score: $score"; else bad "--score printed: $score"; fi

if "$NVD" normals "$WORK/sheet.xyz" 2> "$WORK/sheet.err" && grep -q "encloses no volume" "$WORK/sheet.err"; then
  ok "an open sheet says its signs are only consistent"
else
  bad "open sheet: $(cat "$WORK/sheet.err")"
fi

# The RMS distance of a PLY's points to the nearest face of the box (inside or out).
face_rms() {
  python3 - "$1" <<'PY'
import math, sys
sys.path.insert(0, sys.argv[1].rsplit("/", 1)[0])
from ply_rows import rows_of
size = (2.0, 1.0, 0.5)
rows = rows_of(sys.argv[1])
total = 0.0
for x, y, z, *_ in rows:
    p = (x, y, z)
    inside = all(0 <= p[a] <= size[a] for a in range(3))
    if inside:
        d = min(min(p[a], size[a] - p[a]) for a in range(3))
    else:
        d = math.sqrt(sum(max(0.0, -p[a], p[a] - size[a]) ** 2 for a in range(3)))
    total += d * d
print("%.5f" % math.sqrt(total / len(rows)))
PY
}
if "$NVD" normals "$WORK/noisy_box.xyz" -o "$WORK/denoised.ply" 2> "$WORK/noisy.err" && grep -q "moved onto their surfaces" "$WORK/noisy.err" &&
  "$NVD" normals "$WORK/noisy_box.xyz" -o "$WORK/kept.ply" --no-denoise 2> "$WORK/kept.err" && ! grep -q "moved onto" "$WORK/kept.err"; then
  denoised=$(face_rms "$WORK/denoised.ply") kept=$(face_rms "$WORK/kept.ply")
  if python3 -c "import sys; sys.exit(0 if $denoised < 0.5 * $kept else 1)"; then
    ok "a noisy box is denoised: RMS distance to its faces $kept -> $denoised mm ($(grep moved "$WORK/noisy.err" | cut -c14-))"
  else
    bad "denoising did not bring the points closer: $kept -> $denoised"
  fi
else
  bad "noisy box: $(cat "$WORK/noisy.err" "$WORK/kept.err")"
fi

expect_one_line_error() {  # NAME PATTERN COMMAND...
  local name=$1 pattern=$2; shift 2
  "$@" > "$WORK/err.out" 2> "$WORK/err.txt"
  local rc=$?
  if [[ $rc == 1 && $(wc -l < "$WORK/err.txt") == 1 ]] && grep -q "$pattern" "$WORK/err.txt"; then
    ok "$name: $(cat "$WORK/err.txt")"
  else
    bad "$name: exit $rc, $(cat "$WORK/err.txt")"
  fi
}
expect_one_line_error "missing file" "no-such.xyz" "$NVD" normals "$WORK/no-such.xyz"
expect_one_line_error "--score without normals" "needs a file with normals" "$NVD" normals "$WORK/box.xyz" --score
printf '1 2 3\n4 5 nan\n' > "$WORK/nan.xyz"
expect_one_line_error "NaN coordinate" "nan.xyz" "$NVD" normals "$WORK/nan.xyz"

echo "$passed passed, $failed failed"
[[ $failed == 0 ]]
