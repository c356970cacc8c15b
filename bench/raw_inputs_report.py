#!/usr/bin/env python3
"""Tables of a bench/raw_inputs.sh run: WORK TAG [TAG...] -> markdown on stdout.

Per set and input: parts, mean F1 S / C / V, FE, EV (nvd eval), valid solids (model.json's
brep.valid), median seconds per part; then the normals' angle errors (nvd normals --score)."""
import json
import os
import re
import statistics
import sys

INPUT_NAMES = {"normals": "true normals", "bare": "no normals (.xyz)", "noise05": "no normals, 0.5 % noise",
               "noise1": "no normals, 1 % noise"}


def fmt(x):
    return "-" if x is None else f"{x:.3f}"


def mean(values):
    values = [v for v in values if v is not None]
    return sum(values) / len(values) if values else None


def scores_table(work, tags):
    """Means over the parts every row of a set has a model for (a run cut short scores fewer)."""
    rows = ["| run | set | input | parts | F1 S | F1 C | F1 V | FE | EV | valid solids | s/part (median) |",
            "|---|---|---|---|---|---|---|---|---|---|---|"]
    for s in ("synth", "occt"):
        runs = [(tag, inp) for tag in tags for inp in INPUT_NAMES
                if os.path.exists(os.path.join(work, tag, f"scores_{s}_{inp}.json"))]
        done = lambda tag, inp, name: os.path.exists(os.path.join(work, tag, "pred", inp, s, name, "model.json"))
        scores = {r: json.load(open(os.path.join(work, r[0], f"scores_{s}_{r[1]}.json")))["shapes"] for r in runs}
        common = None
        for (tag, inp), shapes in scores.items():
            names = {sh["name"] for sh in shapes if done(tag, inp, sh["name"])}
            common = names if common is None else common & names
        for tag, inp in runs:
            shapes = [sh for sh in scores[(tag, inp)] if sh["name"] in (common or set())]
            if not shapes:
                continue
            valid = sum(bool(json.load(open(os.path.join(work, tag, "pred", inp, s, sh["name"], "model.json")))
                             .get("brep", {}).get("valid")) for sh in shapes)
            times = []
            tpath = os.path.join(work, tag, f"times_{inp}.tsv")
            if os.path.exists(tpath):
                for line in open(tpath):
                    _, sp, t = line.rstrip("\n").split("\t")
                    if sp.split("/", 1) == [s, sp.split("/", 1)[-1]] and sp.split("/", 1)[-1] in common:
                        times.append(float(t))
            m = {k: mean(sh.get(k) for sh in shapes) for k in ("f1_s", "f1_c", "f1_v", "fe_f1", "ev_f1")}
            rows.append(f"| {tag} | {s} | {INPUT_NAMES[inp]} | {len(shapes)} | {fmt(m['f1_s'])} | {fmt(m['f1_c'])} | "
                        f"{fmt(m['f1_v'])} | {fmt(m['fe_f1'])} | {fmt(m['ev_f1'])} | {valid}/{len(shapes)} | "
                        f"{f'{statistics.median(times):.1f}' if times else '-'} |")
    return "\n".join(rows)


NUMBERS = re.compile(r"median ([\d.]+), p95 ([\d.]+); within [\d.]+ voxels of an edge \((\d+) points\): "
                     r"median ([\d.]+), p95 ([\d.]+); flipped ([\d.]+)")


def normals_table(work, tag):
    path = os.path.join(work, tag, "normals.tsv")
    if not os.path.exists(path):
        return ""
    groups = {}
    for line in open(path):
        sp, noise, text = line.rstrip("\n").split("\t", 2)
        m = NUMBERS.search(text)
        if m:
            groups.setdefault((sp.split("/")[0], noise), []).append([float(g) for g in m.groups()])
    rows = ["| set | noise | parts | median angle (deg) | p95 | near edges: median | p95 | flipped share |",
            "|---|---|---|---|---|---|---|---|"]
    for (s, noise), vals in sorted(groups.items()):
        col = lambda i: statistics.median(v[i] for v in vals)
        rows.append(f"| {s} | {float(noise) * 100:g} % | {len(vals)} | {col(0):.2f} | {col(1):.2f} | {col(3):.2f} | "
                    f"{col(4):.2f} | {max(v[5] for v in vals):.4f} (max) |")
    return "\n".join(rows)


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    print(scores_table(sys.argv[1], sys.argv[2:]))
    print()
    for tag in sys.argv[2:]:
        table = normals_table(sys.argv[1], tag)
        if table:
            print(f"Normals estimated by {tag}'s tools against the true ones:\n\n{table}\n")
