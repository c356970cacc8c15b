"""Smoke test of the nvd Python module from the build tree, under the Vulkan validation layer.

    python3 smoke_test.py MODULE_DIR

A box sampled here (2 x 1.5 x 1, user units): udf/boundary shapes and values, reconstruct
finds its six faces where they are, a valid solid of its volume and a STEP file; the GIL is
released during the work; bad input raises ValueError with one line. No pytest: plain
asserts, exit 1 on the first failure.
"""
import os
import sys
import threading
import time

sys.path.insert(0, sys.argv[1])
os.environ.setdefault("NVD_VALIDATION", "1")
import numpy as np  # noqa: E402
import nvd  # noqa: E402

BOX = np.array([2.0, 1.5, 1.0])
RESOLUTION = 64
checks = 0


def check(condition, what):
    global checks
    if not condition:
        print("FAILED:", what)
        sys.exit(1)
    checks += 1
    print("ok:", what)


def box_surface_points(count, seed=7):
    """Uniform samples on the six faces of [0, BOX], each face by its area."""
    rng = np.random.default_rng(seed)
    areas = np.array([BOX[1] * BOX[2], BOX[0] * BOX[2], BOX[0] * BOX[1]])
    parts = []
    for axis in range(3):
        per_face = int(count * areas[axis] / (2 * areas.sum()))
        for side in (0.0, 1.0):
            p = rng.random((per_face, 3)) * BOX
            p[:, axis] = side * BOX[axis]
            parts.append(p)
    return np.concatenate(parts)


def expect_value_error(what, fn):
    try:
        fn()
    except ValueError as e:
        message = str(e)
        check(message and "\n" not in message, f"{what} raises ValueError with one line ({message})")
        return
    except Exception as e:  # the wrong kind of error is a failure too
        check(False, f"{what} raised {type(e).__name__}: {e}")
    check(False, f"{what} raised nothing")


points = box_surface_points(20000)

# --- udf
udf = nvd.udf(points, RESOLUTION)
check(udf.shape == (RESOLUTION,) * 3 + (4,) and udf.dtype == np.float32, f"udf shape {udf.shape} {udf.dtype}")
check(np.isfinite(udf).all() and (udf[..., 0] >= 0).all(), "udf values finite, distances >= 0")
frame = nvd.frame(points)
# The grid node nearest a face centre lies within a voxel of the surface (canonical units).
voxel = 2.0 / (RESOLUTION - 1)
face_centre = (np.array([0.0, BOX[1] / 2, BOX[2] / 2]) - np.array(frame["center"])) * frame["scale"]
node = np.rint((face_centre + 1) / voxel).astype(int)
check(udf[tuple(node)][0] <= voxel, f"udf near a face: {udf[tuple(node)][0]:.4f} <= one voxel {voxel:.4f}")
g = udf[tuple(node)][1:]
check(abs(np.linalg.norm(g) - 1) < 1e-3, "direction field is unit length")

# --- boundary
mask = nvd.boundary(udf)
check(mask.shape == (RESOLUTION,) * 3 and mask.dtype == np.uint8, f"boundary shape {mask.shape} {mask.dtype}")
check(set(np.unique(mask)) <= {0, 1} and 0 < mask.sum() < mask.size, f"boundary has {int(mask.sum())} voxels")

# --- reconstruct, with a Python thread counting while nvd works: it runs only if the GIL is free
ticks = 0
done = threading.Event()


def count_ticks():
    global ticks
    while not done.is_set():
        ticks += 1
        time.sleep(0.001)


counter = threading.Thread(target=count_ticks)
counter.start()
t0 = time.time()
model = nvd.reconstruct(points, resolution=RESOLUTION, boundary="analytic")
seconds = time.time() - t0
done.set()
counter.join()
check(ticks > 10 * seconds, f"GIL released during reconstruct ({ticks} ticks in {seconds:.1f} s)")

types = [s["type"] for s in model["surfaces"]]
check(types == ["plane"] * 6, f"six planes: {types}")
# Every face of the box is one plane: |normal . x| = its offset, in user units.
found = set()
for s in model["surfaces"]:
    n, p = np.array(s["normal"]), np.array(s["point"])
    axis = int(np.argmax(np.abs(n)))
    side = int(round(p[axis] / BOX[axis]))
    check(abs(abs(n[axis]) - 1) < 1e-3 and abs(p[axis] - side * BOX[axis]) < 0.01 * BOX.max(),
          f"plane {s['index']} lies on a box face (axis {axis}, side {side})")
    found.add((axis, side))
check(len(found) == 6, "the six planes are the six faces")
check(len(model["ff"]) == 12 and model["counts"]["curves"] == 12 and model["counts"]["vertices"] == 8,
      f"box topology: FF {len(model['ff'])}, curves {model['counts']['curves']}, vertices {model['counts']['vertices']}")
check(all(len(c["surfaces"]) == 2 and len(c["vertices"]) == 2 for c in model["curves"]), "every edge: 2 faces, 2 vertices")
brep = model["brep"]
check(brep["valid"] and abs(brep["volume"] - BOX.prod()) < 0.02 * BOX.prod(),
      f"valid solid, volume {brep['volume']:.4f} ~ {BOX.prod()}")
check(isinstance(model["step"], bytes) and model["step"].startswith(b"ISO-10303-21;"), "STEP bytes")
check("step" not in nvd.reconstruct(points, resolution=32, boundary="analytic", solid=False), "solid=False: no STEP")

# --- bad input
expect_value_error("empty array", lambda: nvd.udf(np.array([]), RESOLUTION))
expect_value_error("no points", lambda: nvd.udf(np.zeros((0, 3)), RESOLUTION))
expect_value_error("wrong shape", lambda: nvd.udf(np.zeros((500, 2)), RESOLUTION))
expect_value_error("not numbers", lambda: nvd.udf("points", RESOLUTION))
nan_points = points.copy()
nan_points[17, 1] = np.nan
expect_value_error("a NaN point", lambda: nvd.reconstruct(nan_points, resolution=RESOLUTION))
expect_value_error("normals of another length", lambda: nvd.udf(points, RESOLUTION, normals=points[:10]))
expect_value_error("resolution out of range", lambda: nvd.udf(points, 4))
expect_value_error("udf of the wrong shape", lambda: nvd.boundary(np.zeros((8, 8, 4), np.float32)))
bad_udf = udf.copy()
bad_udf[1, 2, 3, 0] = np.inf
expect_value_error("udf with Inf", lambda: nvd.boundary(bad_udf))
try:
    nvd.boundary(udf, source="/nonexistent/mask.npy")
    check(False, "a missing boundary file raised nothing")
except RuntimeError as e:
    check("\n" not in str(e) and "/nonexistent/mask.npy" in str(e), f"missing boundary file: RuntimeError ({e})")

check(nvd.validation_error_count() == 0, "no Vulkan validation errors")
print(f"all {checks} checks passed")
