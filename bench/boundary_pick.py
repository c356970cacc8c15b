#!/usr/bin/env python3
"""Scores `--boundary both`'s choice without rerunning it (bench/results/network.md, "Both
boundaries"): for each part, the analytic run's and the network run's `nvd eval` scores, and the
model `both` keeps, the one with the lower support-weighted fit error (fit/support_fit_error.h),
read off each run's model.json.

    bench/boundary_pick.py NVD ANALYTIC_RUNS NETWORK_RUNS GT [--gt-runs GT_RUNS] PART...

ANALYTIC_RUNS/<part> and NETWORK_RUNS/<part> are `nvd reconstruct --boundary analytic|nvd`
outputs, GT/<part> the ground truth `nvd gt` wrote. Prints one row per part, then the means of
F1 S and FE and the valid solids for the rule, the network, the pick, and "better of two": per
part the model that scores higher in F1 S + FE, the most any pick between the two could reach.
With --gt-runs, GT_RUNS/<part> are runs on the ground-truth boundary (`--boundary
GT/<part>/labels.npy`), the ceiling of the stages after the boundary, scored as a last row."""
import json
import math
import subprocess
import sys


def scored(nvd, run, gt):
    """F1 S, FE, the support-weighted fit error and validity of one run; None if it failed."""
    try:
        model = json.load(open(f"{run}/model.json"))
        out = subprocess.run([nvd, "eval", run, gt, "--json"], capture_output=True, text=True, check=True).stdout
        scores = json.loads(out)
    except (OSError, ValueError, subprocess.CalledProcessError):
        return None
    nodes = sum(s["support_nodes"] for s in model["surfaces"])
    error = sum(s["fit_error"] * s["support_nodes"] for s in model["surfaces"]) / nodes if nodes else math.inf
    return {"S": scores["f1_s"], "FE": scores["fe_f1"], "error": error,
            "valid": bool(model.get("brep", {}).get("valid"))}


def main():
    if len(sys.argv) < 6:
        sys.exit(__doc__)
    nvd, analytic_dir, network_dir, gt_dir, parts = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5:]
    gt_runs = None
    if parts[:1] == ["--gt-runs"]:
        if len(parts) < 3:
            sys.exit(__doc__)
        gt_runs, parts = parts[1], parts[2:]
    failed = {"S": 0.0, "FE": 0.0, "error": math.inf, "valid": False}  # a failed run scores nothing
    names = ["analytic", "network", "picked", "better of two"] + (["ground truth"] if gt_runs else [])
    totals = {name: {"S": 0.0, "FE": 0.0, "valid": 0} for name in names}
    network_kept = 0
    for part in parts:
        a = scored(nvd, f"{analytic_dir}/{part}", f"{gt_dir}/{part}") or failed
        n = scored(nvd, f"{network_dir}/{part}", f"{gt_dir}/{part}") or failed
        picked = n if n["error"] < a["error"] else a  # a tie keeps the rule's, as `both` does
        better = n if n["S"] + n["FE"] > a["S"] + a["FE"] else a
        network_kept += picked is n
        rows = [("analytic", a), ("network", n), ("picked", picked), ("better of two", better)]
        if gt_runs:
            rows.append(("ground truth", scored(nvd, f"{gt_runs}/{part}", f"{gt_dir}/{part}") or failed))
        for name, r in rows:
            totals[name]["S"] += r["S"]
            totals[name]["FE"] += r["FE"]
            totals[name]["valid"] += r["valid"]
        print(f"{part:24s} analytic S {a['S']:.3f} FE {a['FE']:.3f} error {a['error']:.3e} | "
              f"network S {n['S']:.3f} FE {n['FE']:.3f} error {n['error']:.3e} | kept {'network' if picked is n else 'analytic'}")
    for name, t in totals.items():
        print(f"{name:13s} F1 S {t['S'] / len(parts):.3f}  FE {t['FE'] / len(parts):.3f}  valid {t['valid']}/{len(parts)}")
    print(f"the network's model kept on {network_kept} of {len(parts)}")


if __name__ == "__main__":
    main()
