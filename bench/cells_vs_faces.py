#!/usr/bin/env python3
"""How well a boundary's cells match the part's true faces (the training issue's downstream
figure): each cell (`nvd cells` labels.npy, int32 R^3, -1 = no cell) takes the surface that most
of its voxels are nearest to in the ground truth (`nvd gt --labels` nearest.npy: curves
[0,Nc), surfaces [Nc,Nc+Ns), corners after; cells whose majority is a curve or corner count as
no face). Per part: cells, faces, share of faces that get exactly one cell, share of faces
that get at least one, and voxel purity (share of cell voxels whose nearest surface is their
cell's surface).

  bench/cells_vs_faces.py NAME=CELLS_ROOT ... --gt GT_ROOT PART ...

CELLS_ROOT/PART/labels.npy against GT_ROOT/PART/{nearest.npy,gt.json}; prints one line per
part and method and a mean per method as a Markdown table.
"""
import argparse
import json
import os

import numpy as np


def score(cells_path, gt_dir):
    labels = np.load(cells_path).ravel()
    nearest = np.load(os.path.join(gt_dir, "nearest.npy")).ravel()
    counts = json.load(open(os.path.join(gt_dir, "gt.json")))["counts"]
    nc, ns = counts["curves"], counts["surfaces"]
    if labels.shape != nearest.shape:
        raise SystemExit(f"{cells_path}: {labels.size} nodes, ground truth has {nearest.size}")
    inside = labels >= 0
    cell_ids, cell_index = np.unique(labels[inside], return_inverse=True)
    near = nearest[inside]
    is_surface = (near >= nc) & (near < nc + ns)
    surface = np.where(is_surface, near - nc, ns)  # ns = "not a surface"
    table = np.zeros((cell_ids.size, ns + 1), dtype=np.int64)
    np.add.at(table, (cell_index, surface), 1)
    majority = table.argmax(axis=1)
    pure = table[np.arange(cell_ids.size), majority].sum() / max(1, inside.sum())
    per_face = np.bincount(majority[majority < ns], minlength=ns)
    return {"cells": int(cell_ids.size), "faces": ns, "one": float(np.mean(per_face == 1)) if ns else 0.0,
            "any": float(np.mean(per_face >= 1)) if ns else 0.0, "purity": float(pure)}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("methods", nargs="+", help="NAME=CELLS_ROOT")
    ap.add_argument("--gt", required=True)
    ap.add_argument("--parts", nargs="+", required=True)
    a = ap.parse_args()
    rows, means = [], []
    for m in a.methods:
        name, root = m.split("=", 1)
        scores = []
        for part in a.parts:
            path = os.path.join(root, part, "labels.npy")
            if not os.path.exists(path):
                rows.append(f"| {name} | {part} | missing | | | | |")
                continue
            s = score(path, os.path.join(a.gt, part))
            scores.append(s)
            rows.append(f"| {name} | {part} | {s['cells']} | {s['faces']} | {s['one']:.2f} | {s['any']:.2f} | {s['purity']:.3f} |")
        if scores:
            means.append(f"| {name} | mean of {len(scores)} | {np.mean([s['cells'] for s in scores]):.1f} | "
                         f"{np.mean([s['faces'] for s in scores]):.1f} | {np.mean([s['one'] for s in scores]):.3f} | "
                         f"{np.mean([s['any'] for s in scores]):.3f} | {np.mean([s['purity'] for s in scores]):.3f} |")
    head = "| boundary | part | cells | true faces | faces with exactly one cell | faces with a cell | voxel purity |\n|---|---|---|---|---|---|---|"
    print(head)
    print("\n".join(rows + means))


if __name__ == "__main__":
    main()
