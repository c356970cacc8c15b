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


def scores_table(work, tags):
    rows = ["| run | set | input | parts | F1 S | F1 C | F1 V | FE | EV | valid solids | s/part (median) |",
            "|---|---|---|---|---|---|---|---|---|---|---|"]
    for tag in tags:
        for s in ("synth", "occt"):
            for inp in INPUT_NAMES:
                path = os.path.join(work, tag, f"scores_{s}_{inp}.json")
                if not os.path.exists(path):
                    continue
                score = json.load(open(path))
                mean, shapes = score["mean"], score["shapes"]
                valid = 0
                for sh in shapes:
                    mj = os.path.join(work, tag, "pred", inp, s, sh["name"], "model.json")
                    if os.path.exists(mj) and json.load(open(mj)).get("brep", {}).get("valid"):
                        valid += 1
                times = []
                tpath = os.path.join(work, tag, f"times_{inp}.tsv")
                if os.path.exists(tpath):
                    for line in open(tpath):
                        i, sp, t = line.rstrip("\n").split("\t")
                        if sp.startswith(s + "/"):
                            times.append(float(t))
                rows.append(f"| {tag} | {s} | {INPUT_NAMES[inp]} | {len(shapes)} | {fmt(mean.get('f1_s'))} | "
                            f"{fmt(mean.get('f1_c'))} | {fmt(mean.get('f1_v'))} | {fmt(mean.get('fe_f1'))} | "
                            f"{fmt(mean.get('ev_f1'))} | {valid}/{len(shapes)} | "
                            f"{statistics.median(times) if times else '-'} |")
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
