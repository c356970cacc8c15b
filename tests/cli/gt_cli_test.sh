# `nvd gt` as a user runs it on a part whose sphere is stored as 4 faces (occt-misc fuse.brep):
# by default one surface per primitive, the same ids in every file it writes (surfaces.ply,
# curves.ply, vertices.ply, points.ply, labels, gt.json, adj_matrix.txt) and the merge said
# in the summary; --keep-faces keeps the file's 10 faces and writes gt.json without the merge
# fields; the points are the same in both, only their surface ids differ.
source "$(dirname "$0")/../cli/harness.sh" "$@"

CAD=/usr/share/opencascade/data/occ/fuse.brep
[[ -f $CAD ]] || { echo "FAILED: $CAD missing (occt-misc, scripts/setup.sh base)"; exit 1; }
"$NVD" gt "$CAD" -o "$WORK/merged" --points 3000 --labels --resolution 40 > "$WORK/merged.txt" 2>&1 ||
  { cat "$WORK/merged.txt"; echo "FAILED: nvd gt"; exit 1; }
"$NVD" gt "$CAD" -o "$WORK/faces" --points 3000 --keep-faces > "$WORK/faces.txt" 2>&1 ||
  { cat "$WORK/faces.txt"; echo "FAILED: nvd gt --keep-faces"; exit 1; }

if grep -q "^merged: 7 surfaces from 10 faces, 15 curves from 17 edges (1 inside one surface dropped)$" "$WORK/merged.txt"; then
  ok "the summary says 7 surfaces from 10 faces"
else
  cat "$WORK/merged.txt"; bad "summary line of the merge"
fi
if grep -q "^merged:" "$WORK/faces.txt" || ! grep -q ": 10 surfaces (plane=6 sphere=4)" "$WORK/faces.txt"; then
  cat "$WORK/faces.txt"; bad "--keep-faces: 10 surfaces and no merge line"
else
  ok "--keep-faces keeps the 10 faces"
fi

python3 - "$WORK" <<'PY' && ok "ids agree across the files; points relabelled only" || bad "ids across the files"
import array, json, struct, sys
work = sys.argv[1]

def ply(path):  # binary little-endian PLY of floats and ints -> {property: list}
    with open(path, "rb") as f:
        props, n = [], 0
        while (line := f.readline().decode().strip()) != "end_header":
            w = line.split()
            if w[0] == "element": n = int(w[2])
            if w[0] == "property": props.append((w[1], w[2]))
        fmt = "<" + "".join("f" if t == "float" else "i" for t, _ in props)
        rows = list(struct.iter_unpack(fmt, f.read(n * struct.calcsize(fmt))))
        return {name: [r[i] for r in rows] for i, (_, name) in enumerate(props)} | {"n": n}

for name, want in (("merged", (7, 15, 8)), ("faces", (10, 17, 10))):
    d = f"{work}/{name}"
    gt = json.load(open(f"{d}/gt.json"))
    c = gt["counts"]
    assert (c["surfaces"], c["curves"], c["corners"]) == want, (name, c)
    s, k, v = ply(f"{d}/surfaces.ply"), ply(f"{d}/curves.ply"), ply(f"{d}/vertices.ply")
    assert sorted(set(s["primitive_index"])) == list(range(c["surfaces"])), name
    assert sorted(set(k["primitive_index"])) == list(range(c["curves"])), name
    assert v["n"] == c["corners"], name
    p = ply(f"{d}/points.ply")
    assert set(p["surface_index"]) <= set(range(c["surfaces"])), name
    fe = sum(len(x["curves"]) for x in gt["surfaces"])
    assert fe == c["fe"], name
    adj = open(f"{d}/adj_matrix.txt").read().split("EV\n")[0].splitlines()[1:]
    assert len(adj) == c["surfaces"] and sum(len(l.split()) - 1 for l in adj) == c["fe"], name
    assert ("primitives" in gt) == (name == "merged"), name
merged = json.load(open(f"{work}/merged/gt.json"))
assert merged["counts"]["faces"] == 10 and merged["counts"]["edges"] + merged["counts"]["inner_edges"] == 17
assert sorted(s.get("faces", 1) for s in merged["surfaces"]) == [1, 1, 1, 1, 1, 1, 4]
a, b = ply(f"{work}/merged/points.ply"), ply(f"{work}/faces/points.ply")
assert a["x"] == b["x"] and a["y"] == b["y"] and a["z"] == b["z"]
# Each file face's points get one merged surface: the face -> surface map is a function.
pairs = set(zip(b["surface_index"], a["surface_index"]))
assert len(pairs) == 10 and len({f for f, _ in pairs}) == 10 and len({s for _, s in pairs}) == 7, pairs
with open(f"{work}/merged/nearest.npy", "rb") as f:  # int32 (R,R,R) after the npy header
    raw = f.read()
    header_end = raw.index(b"\n", 8) + 1
    nearest = array.array("i", raw[header_end:])
n = merged["counts"]
assert len(nearest) == 40 ** 3 and min(nearest) >= 0 and max(nearest) < n["curves"] + n["surfaces"] + n["corners"]
assert n["curves"] + n["surfaces"] - 1 in set(nearest), "the merged sphere's id labels no node"
PY

echo "$passed passed, $failed failed"
((failed == 0))
