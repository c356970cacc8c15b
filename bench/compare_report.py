#!/usr/bin/env python3
"""Renders bench/compare.sh's tables from its work folder.

    python3 bench/compare_report.py WORK RESULT.md

WORK is NVD_COMPARE_WORK of a finished bench/compare.sh run: run.json (the run's settings),
times.tsv (method, set, part, wall seconds, status), phases.tsv, commands.txt, skipped.txt,
method_notes.txt, scores/<method>_<set>.json (`nvd eval --json`) and, for the nvd methods,
pred/<method>/<set>/<part>/model.json (`nvd reconstruct`'s stage times and counts).
Writes RESULT.md and prints the tables on stdout. Standard library only.
"""
import datetime
import json
import os
import sys

GOAL_SECONDS = 10.0      # the goal: fitting + topology <= 10 s per part at R = 256
GOAL_RESOLUTION = 256
WORST = 5                # parts listed per (set, nvd method)
NP = "n/p"


def read_lines(path):
    return open(path).read().rstrip() if os.path.exists(path) else ""


def fmt(v, digits=4):
    return "-" if v is None else f"{v:.{digits}f}"


def mean(values):
    values = [v for v in values if v is not None]
    return sum(values) / len(values) if values else None


def markdown(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    out += ["| " + " | ".join(str(x) for x in r) + " |" for r in rows]
    return "\n".join(out)


def plain(header, rows, left=2):
    widths = [max(len(str(x)) for x in col) for col in zip(header, *rows)]
    line = lambda r: "  ".join(str(x).ljust(w) if i < left else str(x).rjust(w)
                               for i, (x, w) in enumerate(zip(r, widths)))
    return "\n".join([line(header), line(["-" * w for w in widths])] + [line(r) for r in rows])


def is_nvd(method):
    return method == "nvd" or method.startswith("nvd-")


def main(work, result_path):
    run = json.load(open(os.path.join(work, "run.json")))
    sets, methods, noise, points = run["sets"], run["methods"], run["noise"], run["points"]
    resolution = run["resolution"]
    set_titles = {"synth": "synthetic test parts", "synth_noise": f"synthetic, noise {noise}",
                  "occt": "occt-misc analytic parts"}
    title = lambda s: set_titles.get(s, s)

    times = {}
    for line in open(os.path.join(work, "times.tsv")):
        m, s, p, t, status = line.rstrip("\n").split("\t")
        times[(m, s, p)] = (None if t == "-" else float(t), status)
    phases = [line.rstrip("\n").split("\t") for line in open(os.path.join(work, "phases.tsv")) if line.strip()] \
        if os.path.exists(os.path.join(work, "phases.tsv")) else []

    def pred_folder(method, s):
        if method == "gt-resampled":
            return os.path.join(work, "resampled", "synth" if s in ("synth", "synth_noise") else s)
        return os.path.join(work, "pred", method, s)

    def load_score(method, s):
        path = os.path.join(work, "scores", f"{method}_{s}.json")
        return json.load(open(path)) if os.path.exists(path) else None

    def load_model(method, s, part):
        path = os.path.join(work, "pred", method, s, part, "model.json")
        try:
            return json.load(open(path))
        except (OSError, ValueError):
            return None

    scores = {(m, s): load_score(m, s) for s in sets for m in methods}

    # --- table 1: scores ---------------------------------------------------------------------
    def row_values(score, method, s):
        shapes, avg = score["shapes"], score["mean"]
        predicted = {c: sum(sh.get(f"n_pred_{c}") or 0 for sh in shapes) for c in "vcs"}
        cat = lambda key, c: NP if predicted[c] == 0 else fmt(avg.get(f"{key}_{c}"))
        part_times = [times[(method, s, sh["name"])][0] for sh in shapes
                      if times.get((method, s, sh["name"]), (None,))[0] is not None]
        failed = [sh["name"] for sh in shapes if times.get((method, s, sh["name"]), (0, "ok"))[1] == "failed"]
        empty = sum(1 for sh in shapes if not sh.get("n_pred_s"))
        notes = [f"{empty} empty"] if empty else []
        notes += [f"{len(failed)} failed"] if failed else []
        return {
            "cd": [cat("cd", c) for c in "vcs"], "f1": [cat("f1", c) for c in "vcs"],
            "p": [cat("p", c) for c in "vcs"], "r": [cat("r", c) for c in "vcs"],
            "fe": NP if predicted["c"] == 0 or predicted["s"] == 0 else fmt(avg.get("fe_f1")),
            "ev": NP if predicted["c"] == 0 or predicted["v"] == 0 else fmt(avg.get("ev_f1")),
            "count": [NP if predicted[c] == 0 else f"{avg.get(f'n_good_{c}') or 0:.1f}/{avg.get(f'n_pred_{c}') or 0:.1f}"
                      for c in "vcs"],
            "gt": "/".join(f"{avg.get(f'n_gt_{c}') or 0:.1f}" for c in "vcs"),
            "time": fmt(mean(part_times), 2) if part_times else "-",
            "parts": str(len(shapes)) + (f" ({', '.join(notes)})" if notes else ""),
            "failed": failed,
        }

    header = ["set", "method", "parts", "CD V", "CD C", "CD S", "F1 V", "F1 C", "F1 S", "P V", "P C", "P S",
              "R V", "R C", "R S", "FE", "EV", "# V good/total", "# C good/total", "# S good/total",
              "GT # V/C/S", "s/part"]
    rows, per_part, failures = [], [], []
    for s in sets:
        for method in methods:
            score = scores[(method, s)]
            if score is None:
                continue
            v = row_values(score, method, s)
            rows.append([title(s), method, v["parts"], *v["cd"], *v["f1"], *v["p"], *v["r"],
                         v["fe"], v["ev"], *v["count"], v["gt"], v["time"]])
            failures += [f"{method} {s} {p} (logs/{method}_{s}_{p}.log)" for p in v["failed"]]
            for sh in score["shapes"]:
                t = times.get((method, s, sh["name"]), (None, "?"))
                per_part.append([s, sh["name"], method, fmt(sh.get("cd_s")), fmt(sh.get("f1_s")), fmt(sh.get("f1_c")),
                                 f"{sh.get('n_good_s', 0)}/{sh.get('n_pred_s', 0)}", str(sh.get("n_gt_s", 0)),
                                 fmt(t[0], 2), t[1]])

    # --- table 2: per-stage times of the nvd methods --------------------------------------------
    nvd_methods = [m for m in methods if is_nvd(m)]
    stage_order, stage_data = [], {}
    for s in sets:
        for method in nvd_methods:
            score = scores[(method, s)]
            if score is None:
                continue
            models = {}
            for sh in score["shapes"]:
                model = load_model(method, s, sh["name"])
                if model is not None:
                    models[sh["name"]] = model
                    for entry in model.get("times", []):
                        if entry["stage"] not in stage_order:
                            stage_order.append(entry["stage"])
            stage_data[(method, s)] = models

    def stage_seconds(model):
        return {e["stage"]: float(e["seconds"]) for e in model.get("times", [])}

    def fit_topology_seconds(model):  # every stage after "cells"
        stages = [e["stage"] for e in model.get("times", [])]
        if "cells" not in stages:
            return None
        secs = stage_seconds(model)
        return sum(secs[st] for st in stages[stages.index("cells") + 1:])

    after_cells = stage_order[stage_order.index("cells") + 1:] if "cells" in stage_order else []
    stage_header = ["set", "method", "parts"] + stage_order + ["fit+topology", "max", f"<= {GOAL_SECONDS:g} s",
                                                               "stages", "wall s/part"]
    stage_rows = []
    for s in sets:
        for method in nvd_methods:
            models = stage_data.get((method, s))
            if not models:
                continue
            per_stage = [fmt(mean([stage_seconds(m).get(st) for m in models.values()]), 2) for st in stage_order]
            fits = [f for f in (fit_topology_seconds(m) for m in models.values()) if f is not None]
            totals = [sum(stage_seconds(m).values()) for m in models.values()]
            walls = [times[(method, s, p)][0] for p in models if times.get((method, s, p), (None,))[0] is not None]
            stage_rows.append([title(s), method, str(len(models)), *per_stage, fmt(mean(fits), 2),
                               fmt(max(fits), 2) if fits else "-",
                               f"{sum(1 for f in fits if f <= GOAL_SECONDS)}/{len(fits)}",
                               fmt(mean(totals), 2), fmt(mean(walls), 2)])

    # --- table 3: worst parts of the nvd methods ------------------------------------------------
    worst_header = ["set", "method", "part", "F1 S", "F1 C", "F1 V", "CD S", "FE", "# S pred/gt", "# C pred/gt",
                    "# V pred/gt", "model S/C/V", "model FE/EV/FF", "cells surf/curve/unfit", "merged/residue",
                    "fit+topology s"]
    worst_rows, empty_primitives = [], []
    for s in sets:
        for method in nvd_methods:
            score = scores[(method, s)]
            if score is None:
                continue
            models = stage_data.get((method, s), {})
            for sh in score["shapes"]:
                model = models.get(sh["name"])
                if model is None:
                    continue
                counts = model.get("counts", {})
                for c, key in (("s", "surfaces"), ("c", "curves"), ("v", "vertices")):
                    if counts.get(key) is not None and counts[key] != sh.get(f"n_pred_{c}"):
                        empty_primitives.append(f"{method} {s} {sh['name']}: model.json {key} {counts[key]}, "
                                                f"evaluated {sh.get(f'n_pred_{c}')}")
            ranked = sorted(score["shapes"], key=lambda sh: (sh.get("f1_s") or 0.0, sh["name"]))[:WORST]
            for sh in ranked:
                model = models.get(sh["name"])
                pg = lambda c: f"{sh.get(f'n_pred_{c}', 0)}/{sh.get(f'n_gt_{c}', 0)}"
                if model is not None:
                    counts, cells = model.get("counts", {}), model.get("cells", {})
                    cnt = lambda k: str(counts.get(k, "-"))
                    mcounts = "/".join(cnt(k) for k in ("surfaces", "curves", "vertices"))
                    mtopo = "/".join(cnt(k) for k in ("fe", "ev", "ff"))
                    mcells = "/".join(str(cells.get(k, "-")) for k in ("surface", "curve", "unfit"))
                    mextra = f"{model.get('merged_surfaces', '-')}/{model.get('residue_surfaces', '-')}"
                    ft = fmt(fit_topology_seconds(model), 2)
                else:
                    status = times.get((method, s, sh["name"]), (None, "?"))[1]
                    mcounts = mtopo = mcells = mextra = ft = "failed" if status == "failed" else "no model.json"
                worst_rows.append([title(s), method, sh["name"], fmt(sh.get("f1_s")), fmt(sh.get("f1_c")),
                                   fmt(sh.get("f1_v")), fmt(sh.get("cd_s")), fmt(sh.get("fe_f1")),
                                   pg("s"), pg("c"), pg("v"), mcounts, mtopo, mcells, mextra, ft])

    # --- table 4: the B-Rep solids of the nvd methods (issue 11) ------------------------------------
    def cad_volume(s, part):  # the CAD part's volume from a gt.json that records it
        for d in (os.path.join(work, "gt", s, part), os.path.join(work, "resampled", "occt" if s == "occt" else "synth", part)):
            try:
                v = json.load(open(os.path.join(d, "gt.json"))).get("volume")
            except (OSError, ValueError):
                continue
            if v:
                return float(v), len(json.load(open(os.path.join(d, "gt.json")))["surfaces"])
        return None, None

    def percentile(values, q):
        if not values:
            return None
        v = sorted(values)
        return v[min(len(v) - 1, int(round(q * (len(v) - 1))))]

    brep_header = ["set", "method", "parts", "valid solids", "closed", "median |dV|/V", "p95 |dV|/V",
                   "within 2 %", "faces = CAD faces", "solid s/part", "failure classes"]
    brep_rows = []
    for s in sets:
        for method in nvd_methods:
            models = stage_data.get((method, s))
            if not models:
                continue
            with_brep = {p: m["brep"] for p, m in models.items() if "brep" in m}
            if not with_brep:
                continue
            valid = [p for p, b in with_brep.items() if b.get("valid")]
            errors, same_faces = [], 0
            for p in valid:
                vol, faces = cad_volume(s, p)
                if vol:
                    errors.append(abs(with_brep[p]["volume"] / vol - 1.0))
                if faces is not None and faces == with_brep[p].get("faces"):
                    same_faces += 1
            classes = {}
            for p, b in with_brep.items():
                if not b.get("valid"):
                    key = b.get("status", "?").split(":")[0][:60]
                    classes[key] = classes.get(key, 0) + 1
            brep_rows.append([title(s), method, str(len(with_brep)), f"{len(valid)}/{len(with_brep)}",
                              f"{sum(1 for b in with_brep.values() if b.get('closed'))}/{len(with_brep)}",
                              fmt(percentile(errors, 0.5)), fmt(percentile(errors, 0.95)),
                              f"{sum(1 for e in errors if e <= 0.02)}/{len(errors)}", f"{same_faces}/{len(valid)}",
                              fmt(mean([float(b.get("seconds", 0)) for b in with_brep.values()]), 2),
                              "; ".join(f"{k} ({n})" for k, n in sorted(classes.items(), key=lambda x: -x[1])) or "-"])
    brep_legend = ("model.json \"brep\" of every part: valid = one closed, BRepCheck-valid solid of positive volume; "
                   "|dV|/V = relative volume error against the CAD part (GProp, recorded in gt.json), over the valid "
                   "solids; faces = CAD faces: the solid has as many faces as the CAD part; failure classes: the "
                   "status of the parts without a valid solid.")

    # --- text -------------------------------------------------------------------------------------
    commands = read_lines(os.path.join(work, "commands.txt"))
    skipped = read_lines(os.path.join(work, "skipped.txt"))
    method_notes = [n for n in read_lines(os.path.join(work, "method_notes.txt")).splitlines() if n]
    now = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    legend = (f"`{NP}`: the method predicts no primitive of that category (RANSAC has no curves, vertices "
              "or topology; `nvd eval` still scores such a category as CD 1, F1 0). \"(k empty, j failed)\" after the part "
              "count: k parts got no surface at all (j of them because the method's run failed, listed below), and each enters the means with CD S = 1, F1 S = 0 (the "
              "reference evaluation's convention). CD is the sum of the two "
              "one-way mean distances on pooled samples (lower is better); F1/P/R are averaged over the "
              "thresholds 0.005..0.1; good = predicted primitives matched with cost < 0.01; counts are means "
              "per part. Canonical frame (bbox diagonal 1.6). s/part = wall time of the method's process "
              "per part (reading, normal handling, detection, writing; for nvd also the UDF and the "
              "boundary). gt-resampled is the ground truth scored against an independent resampling of "
              f"itself (`nvd gt --seed {run['resample_seed']}`): the best any method can score on this "
              "metric; nvd-gt is `nvd reconstruct` on the ground-truth boundary (labels.npy), the ceiling "
              "of the fitting and topology stages.")
    goal_note = (f"goal: fitting + topology (every stage after `cells`) <= {GOAL_SECONDS:g} s per part at "
                 f"R = {GOAL_RESOLUTION}")
    if resolution != GOAL_RESOLUTION:
        goal_note += f"; this run is at R = {resolution}, so the column does not measure the goal"
    stage_legend = (f"Mean seconds per part of each stage, from `model.json` \"times\" (parts with a model.json; "
                    f"R = {resolution}). fit+topology = the sum of the stages after `cells` "
                    f"({', '.join(after_cells) or '-'}), max = its worst part, <= {GOAL_SECONDS:g} s = the parts "
                    f"within the goal (fitting + topology <= {GOAL_SECONDS:g} s per part at R = {GOAL_RESOLUTION}). stages = the sum of all stages; wall s/part minus stages is process "
                    "start, reading, the frame and writing the layout."
                    + (f" Measured with {run['jobs']} runs at once on {run['nproc']} cores: each part's times include "
                       "the others' contention." if run["jobs"] > 1 else ""))
    worst_legend = (f"The {WORST} parts with the lowest surface F1 per set and nvd method (ties by name). "
                    "# pred/gt: the counts `nvd eval` scored (empty primitives removed); model S/C/V and "
                    "FE/EV/FF: model.json \"counts\"; cells: model.json \"cells\" (surface, curve, unfit); "
                    "merged/residue: merged_surfaces / residue_surfaces. Each part's output is "
                    "$WORK/pred/<method>/<set>/<part>/ (model.json, segmentation.ply, the layout), its log "
                    "$WORK/logs/<method>_<set>_<part>.log and its ground truth $WORK/gt/<set>/<part>/.")
    notes = []
    if any(m.startswith("ransac") for m in methods):
        notes += [
            "RANSAC surfaces are each shape's assigned input points projected onto the shape, so their "
            f"density is that of the {points}-point input (~3,000/unit^2), below the ground truth's "
            "10,000/unit^2: surface F1 of even a perfect surface set is capped near 0.8 here "
            "(shared/notes/peers-and-data.md §6).",
            "Normals: points.ply carries the sampled surface normals, which nvd-ransac uses as given; for the "
            "noisy set the positions are perturbed and the normals are not.",
            f"RANSAC runs are seeded (`--seed {run['ransac_seed']}`, CGAL::get_default_random()) and repeatable.",
        ]
    unprojected = []
    for s in sets:
        for method in methods:
            if not method.startswith("ransac"):
                continue
            kept = total = 0
            folder = pred_folder(method, s)
            for part in sorted(os.listdir(folder)) if os.path.isdir(folder) else []:
                path = os.path.join(folder, part, "shapes.json")
                if os.path.exists(path):
                    info = json.load(open(path))
                    kept += info.get("unprojected_points", 0)
                    total += info.get("points", 0)
            if kept:
                unprojected.append(f"{method} on {s}: {kept} of {total} points ({100.0 * kept / total:.1f}%)")
    if unprojected:
        notes.append("Points written unprojected because CGAL assigned them to a numerically degenerate cone "
                     "(zero angle, apex ~1e15 away; bench/ransac/README.md), still labelled as that shape: "
                     + "; ".join(unprojected) + ".")
    if empty_primitives:
        shown = empty_primitives[:12]
        more = f" (and {len(empty_primitives) - len(shown)} more)" if len(empty_primitives) > len(shown) else ""
        notes.append("nvd model.json counts that differ from what `nvd eval` scored (primitives with no "
                     "samples, removed by the evaluation): " + "; ".join(shown) + more + ".")
    resampled_scores = [scores[("gt-resampled", s)] for s in sets if scores.get(("gt-resampled", s))]
    if resampled_scores and all((sc["mean"].get("cd_c") or 0) == 0 and (sc["mean"].get("cd_v") or 0) == 0
                                for sc in resampled_scores):
        notes.append("gt-resampled: `nvd gt`'s curve samples and corners do not depend on --seed (only the "
                     "surface samples do), so its V and C columns and EV are exact by construction (FE is not: it also needs the surface matches); its "
                     "S columns are the metric's real ceiling (surface samples ~0.005 apart against the 0.005 "
                     "threshold, eval/README.md).")
    notes += method_notes

    dirty = " (with uncommitted changes)" if run.get("dirty") else ""
    machine = f"{run['nproc']} cores, {run['cpu']}, load average at start {run['load_average']}"
    phase_text = ", ".join(f"{name} {float(sec):.0f} s" for name, sec in phases)
    doc = ["# nvd vs CGAL Efficient RANSAC (paper Tables 1 and 3, our data)", "",
           f"Date: {now}. Machine: {machine}. Commit: {run['rev']}{dirty}; build/nvd built {run.get('nvd_built', '?')}. "
           f"Grid resolution R = {resolution}; {run['jobs']} job(s) at once. "
           f"Total run time: {run['total_seconds']:.0f} s ({phase_text}).", "",
           "Commands (`$BUILD` = build folder, `$WORK` = the work folder, by default $BUILD/compare; `nvd` and `nvd-ransac` are copies of "
           "$BUILD's taken at the start of the run, in $WORK/bin):", "", "```", commands, "```", "",
           markdown(header, rows), "", legend, ""]
    if stage_rows:
        doc += [f"## Per-stage times of the nvd methods (seconds per part; {goal_note})", "",
                markdown(stage_header, stage_rows), "", stage_legend, ""]
    if brep_rows:
        doc += ["## B-Rep solids (model.step) of the nvd methods", "", markdown(brep_header, brep_rows), "",
                brep_legend, ""]
    if worst_rows:
        doc += [f"## Worst {WORST} parts per set and nvd method (by surface F1)", "",
                markdown(worst_header, worst_rows), "", worst_legend, ""]
    # The paper's own rows (split-and-fit.tex Tables 1, 2 and 3: ABC test set, the authors'
    # evaluation), for orientation only; they are not produced by this run.
    published_header = ["published (ABC)", "CD V", "CD C", "CD S", "F1 V", "F1 C", "F1 S", "P V", "P C", "P S",
                        "R V", "R C", "R S", "FE", "EV", "# V", "# C", "# S"]
    published = [
        ["RANSAC Default", "-", "-", "0.0205", "-", "-", "0.485", "-", "-", "0.612", "-", "-", "0.462", "-", "-",
         "-", "-", "4.6/10"],
        ["RANSAC Tuned", "-", "-", "0.0162", "-", "-", "0.722", "-", "-", "0.836", "-", "-", "0.681", "-", "-",
         "-", "-", "10.4/12.6"],
        ["NVD-Net (Ours)", "0.0327", "0.0144", "0.0093", "0.785", "0.790", "0.821", "0.810", "0.850", "0.902",
         "0.802", "0.766", "0.781", "0.778", "0.753", "29.6/38.5", "33.8/41.6", "14.2/15.8"],
    ]
    doc += ["For orientation, the paper's published rows (ABC test set, the authors' evaluation; not produced "
            "by this run, and on different data):", "", markdown(published_header, published), ""]
    doc += ["Notes:", ""] + [f"- {n}" for n in notes] + [""]
    if failures:
        doc += ["Runs that failed (scored as empty predictions):", ""] + [f"- {f}" for f in failures] + [""]
    if skipped:
        doc += ["Inputs left out:", "", "```", skipped, "```", ""]
    doc += ["## Per part (surfaces)", "", markdown(["set", "part", "method", "CD S", "F1 S", "F1 C", "# S good/total",
                                                    "GT # S", "s", "status"], per_part), ""]
    os.makedirs(os.path.dirname(os.path.abspath(result_path)), exist_ok=True)
    open(result_path, "w").write("\n".join(doc))

    print("Commands:")
    print(commands)
    print()
    print(plain(header, rows))
    print()
    print(legend)
    if stage_rows:
        print(f"\nPer-stage times of the nvd methods (seconds per part; {goal_note}):")
        print(plain(stage_header, stage_rows))
    if brep_rows:
        print("\nB-Rep solids (model.step) of the nvd methods:")
        print(plain(brep_header, brep_rows))
    if worst_rows:
        print(f"\nWorst {WORST} parts per set and nvd method (by surface F1):")
        print(plain(worst_header, worst_rows, left=3))
    print()
    for n in notes:
        print("- " + n)
    if failures:
        print("Failed runs: " + ", ".join(failures))
    if skipped:
        print("Inputs left out:\n" + skipped)
    print(f"\nWritten to {result_path} ({machine}, {now}, {run['total_seconds']:.0f} s: {phase_text})")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
