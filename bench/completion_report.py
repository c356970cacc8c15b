#!/usr/bin/env python3
"""Table of a bench/completion.sh run: WORK -> markdown on stdout.

Per set (synthetic / occt-misc), input and variant: parts, mean F1 S / C / V, FE, EV, valid
solids, parts whose status is "ok" (no unexplained cluster), surfaces added, median completion
seconds; then, per part, what the completion changed."""
import json
import os
import statistics
import sys


def load(path):
    try:
        return json.load(open(path))
    except (OSError, ValueError):
        return None


def mean(values):
    values = [v for v in values if v is not None]
    return sum(values) / len(values) if values else None


def fmt(x):
    return "-" if x is None else f"{x:.3f}"


def part_set(name):
    return "synth" if name.isdigit() else "occt"


def volume_error(work, part, model):
    """|solid volume / CAD volume - 1| for a valid solid (gt.json's volume), else None."""
    gt = load(os.path.join(work, "gt", part, "gt.json"))
    brep = model.get("brep", {})
    if not gt or not gt.get("volume") or not brep.get("valid"):
        return None
    return abs(brep.get("volume", 0) / gt["volume"] - 1)


def rows(work):
    out = {}
    for variant in sorted(os.listdir(work)):
        vdir = os.path.join(work, variant)
        if variant in ("cad", "gt", "logs", "noisy", "noisy05") or not os.path.isdir(vdir):
            continue
        for inp in sorted(os.listdir(vdir)):
            idir = os.path.join(vdir, inp)
            for part in sorted(os.listdir(idir)):
                if part.endswith(".json"):
                    continue
                model = load(os.path.join(idir, part, "model.json"))
                score = load(os.path.join(idir, part + ".eval.json"))
                if model and score:
                    out[(variant, inp, part)] = (model, score)
    return out


def main():
    work = sys.argv[1]
    data = rows(work)
    keys = sorted({(v, i) for v, i, _ in data})
    parts = sorted({p for _, _, p in data})
    print("| set | input | variant | parts | F1 S | F1 C | F1 V | FE | EV | valid | volume error (median, valid) | status ok | surfaces added | completion s (median) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for s in ("synth", "occt"):
        for inp in sorted({i for _, i in keys}):
            variants = [v for v, i in keys if i == inp]
            common = [p for p in parts if part_set(p) == s and all((v, inp, p) in data for v in variants)]
            for v in variants:
                got = [data[(v, inp, p)] for p in common]
                if not got:
                    continue
                brep = [m.get("brep", {}) for m, _ in got]
                comp = [m.get("completion", {}) for m, _ in got]
                secs = [c.get("seconds", 0) for c in comp]
                verr = [e for e in (volume_error(work, p, data[(v, inp, p)][0]) for p in common) if e is not None]
                verr_text = f"{100 * statistics.median(verr):.1f} %" if verr else "-"
                print(f"| {s} | {inp} | {v} | {len(got)} | " +
                      " | ".join(fmt(mean([sc.get(k) for _, sc in got])) for k in ("f1_s", "f1_c", "f1_v", "fe_f1", "ev_f1")) +
                      f" | {sum(bool(b.get('valid')) for b in brep)} | {verr_text} | {sum(str(b.get('status', '')).startswith('ok') for b in brep)}"
                      f" | {sum(c.get('added_surfaces', 0) for c in comp)} | {statistics.median(secs) if secs else 0:.2f} |")
    print()
    print("| input | boundary | part | F1 S before -> on | FE before -> on | valid before -> on | added | clusters left (points) |")
    print("|---|---|---|---|---|---|---|---|")
    for inp, base in sorted({(i, v.split("_")[0]) for v, i in keys}):
        for p in parts:
            off = data.get((base + "_before", inp, p)) or data.get((base + "_off", inp, p))
            on = data.get((base + "_on", inp, p))
            if not off or not on:
                continue
            c = on[0].get("completion", {})
            left = c.get("unexplained_clusters", [])
            print(f"| {inp} | {base} | {p} | {fmt(off[1].get('f1_s'))} -> {fmt(on[1].get('f1_s'))} | "
                  f"{fmt(off[1].get('fe_f1'))} -> {fmt(on[1].get('fe_f1'))} | "
                  f"{off[0].get('brep', {}).get('valid')} -> {on[0].get('brep', {}).get('valid')} | "
                  f"{c.get('added_surfaces', 0)} | {len(left)} ({sum(x['points'] for x in left)}) |")


if __name__ == "__main__":
    main()
