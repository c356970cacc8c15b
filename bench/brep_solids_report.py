#!/usr/bin/env python3
"""Summary table of bench/brep_solids.sh lines.

Usage: brep_solids_report.py NAME=LINES.txt[:GT_ROOT] ...
With GT_ROOT (the folder holding each part's gt.json), parts whose CAD model is not closed
(an edge with one face: a face or an open shell, where no solid is the right answer) are
counted apart.
"""
import json
import os
import re
import statistics
import sys


def read(path):
    rows = []
    for line in open(path):
        head, _, status = line.partition("|")
        f = head.split()
        if len(f) < 2:
            continue
        if f[1] == "ERR":
            rows.append(dict(part=f[0], error=True, status=line.strip()))
            continue
        rows.append(dict(part=f[0], valid=f[1] == "VALID", faces=int(f[3]) if f[3] != "None" else 0, gt_faces=int(f[5]),
                         dv=None if f[9] == "None" else float(f[9]), seconds=float(f[11]), solid_seconds=float(f[13]),
                         pof=float(f[15]) if len(f) > 15 and f[15] != "None" else None, status=status.strip()))
    return rows


def closed_cad(root, part):
    try:
        counts = json.load(open(os.path.join(root, part, "gt.json")))["counts"]
    except (OSError, KeyError, ValueError):
        return True
    return counts["fe"] == 2 * counts["curves"]


def pof_text(valid):
    measured = [r for r in valid if r.get("pof") is not None]
    return f"{sum(r['pof'] >= 0.9 for r in measured)}/{len(valid)}" if measured else "-"


def main():
    print("| set | parts | valid solids | median dV/V | p95 dV/V | within 2 % | faces = CAD faces | reaching the box | >= 90 % of the points on its faces | solid s mean / max | part s mean |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    notes = []
    for spec in sys.argv[1:]:
        name, _, rest = spec.partition("=")
        path, _, root = rest.partition(":")
        rows = read(path)
        open_parts = [r["part"] for r in rows if root and not closed_cad(root, r["part"])]
        rows = [r for r in rows if r["part"] not in open_parts]
        valid = [r for r in rows if r.get("valid")]
        dvs = sorted(r["dv"] for r in valid if r["dv"] is not None)
        pct = lambda q: dvs[min(len(dvs) - 1, int(q * len(dvs)))] if dvs else float("nan")
        timed = [r for r in rows if not r.get("error")]
        print(f"| {name} | {len(rows)} | {len(valid)}/{len(rows)} ({100 * len(valid) / max(1, len(rows)):.0f} %) | "
              f"{statistics.median(dvs) if dvs else float('nan'):.4f} | {pct(0.95):.4f} | {sum(v <= 0.02 for v in dvs)}/{len(valid)} | "
              f"{sum(r['faces'] == r['gt_faces'] for r in valid)}/{len(valid)} | {sum('padded box' in r['status'] for r in valid)}/{len(valid)} | "
              f"{pof_text(valid)} | "
              f"{statistics.mean(r['solid_seconds'] for r in timed):.1f} / {max(r['solid_seconds'] for r in timed):.1f} | "
              f"{statistics.mean(r['seconds'] for r in timed):.1f} |")
        failures = {}
        for r in rows:
            if r.get("valid"):
                continue
            kind = "reconstruct failed" if r.get("error") else re.sub(r"[0-9.]+", "N", r["status"].split(";")[0])
            failures.setdefault(kind, []).append(r["part"])
        for kind, parts in failures.items():
            notes.append(f"- {name}: {kind}: {len(parts)} ({', '.join(parts[:5])})")
        if open_parts:
            notes.append(f"- {name}: not counted, the CAD model is not a closed solid: {', '.join(open_parts)}")
    print()
    print("\n".join(notes))


if __name__ == "__main__":
    main()
