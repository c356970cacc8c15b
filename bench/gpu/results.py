#!/usr/bin/env python3
"""The results of bench/gpu/run.sh: one JSON row per step in gpu-results.jsonl, and the
gpu-results.md tables made from them.

  results.py add JSONL --name N --status S [--rc N] [--seconds X] [--stdout F] [--stderr F] [--note T]
                    [--md FILE --mode gpu|local]   (the tables rewritten after the row)
  results.py md JSONL --mode gpu|local        the Markdown tables on stdout
  results.py check JSONL                      exit 1 unless every step ran and passed
"""
import argparse
import json
import os
import re
import sys

TEST_STEPS = ["test_engine_core", "test_engine_memory_budget", "test_grid_udf", "test_grid_ccl", "test_grid_cells",
              "test_vkunet_ops", "test_vkunet_winograd", "test_vkunet_network", "test_vkunet_shipped_weights"]
# Steps every run must have (the stages' names carry their resolution, checked apart).
REQUIRED = ["devices"] + TEST_STEPS + ["unet-vulkan", "unet-torch"]
# A step allowed to be skipped, with the reason that allows it.
SKIPPABLE = {"unet-torch": ("train/gpu/build.sh not present", "local mode (NVD_GPU_LOCAL_TORCH=1 builds and runs it)")}


def read_text(path, limit=200000):
    if not path:
        return ""
    with open(path, errors="replace") as f:
        return f.read(limit)


def parse_json_output(text):
    """The step's JSON: one object, or one object per line (the libtorch bench); else None."""
    text = text.strip()
    if not text:
        return None
    try:
        return json.loads(text)
    except ValueError:
        pass
    rows = []
    for line in text.splitlines():
        line = line.strip()
        if line.startswith("{"):
            try:
                rows.append(json.loads(line))
            except ValueError:
                return None
    return rows or None


def add(args):
    row = {"name": args.name, "status": args.status}
    if args.rc is not None:
        row["rc"] = args.rc
    if args.seconds is not None:
        row["seconds"] = args.seconds
    if args.note:
        row["note"] = args.note
    stdout = read_text(args.stdout)
    if args.stdout:
        parsed = parse_json_output(stdout)
        row["json"] = parsed
        if parsed is None:
            row["stdout"] = stdout[-20000:]
    if args.stderr:
        # The last lines say why a step failed; the log has all of it.
        row["stderr_tail"] = "\n".join(read_text(args.stderr).splitlines()[-15:])
    with open(args.jsonl, "a") as f:
        f.write(json.dumps(row) + "\n")
    if args.md:
        # Written whole, then renamed: a run cut off mid-write leaves the last complete tables.
        with open(args.md + ".tmp", "w") as f:
            f.write(markdown(load(args.jsonl), args.mode) + "\n")
        os.replace(args.md + ".tmp", args.md)


def load(path):
    with open(path) as f:
        return [json.loads(line) for line in f if line.strip()]


def fmt(v, digits=2):
    if v is None:
        return "—"
    if isinstance(v, float):
        return f"{v:.{digits}f}" if abs(v) >= 0.01 or v == 0 else f"{v:.2e}"
    return str(v)


def gtest_counts(row):
    text = row.get("stdout", "")
    passed = re.search(r"\[  PASSED  \] (\d+) test", text)
    failed = re.search(r"\[  FAILED  \] (\d+) test", text)
    names = re.findall(r"^\[  FAILED  \] (\S+)", text, re.M)
    return (int(passed.group(1)) if passed else 0, int(failed.group(1)) if failed else 0,
            [n for n in names if "." in n])


def status_cell(row):
    s = row["status"]
    if s == "skipped":
        return "skipped: " + row.get("note", "")
    if s != "ok":
        return f"**{s}** (exit {row.get('rc')})"
    return "ok"


def md_tests(rows, lines):
    lines += ["## GPU tests against their CPU references", "",
              "| binary | status | passed | failed | seconds |", "|---|---|---|---|---|"]
    for r in rows:
        if r["name"] not in TEST_STEPS:
            continue
        p, f, names = gtest_counts(r)
        lines.append(f"| {r['name']} | {status_cell(r)} | {p} | {f}{(': ' + ', '.join(names)) if names else ''} | "
                     f"{fmt(r.get('seconds'))} |")
    lines.append("")


def md_unet(rows, lines):
    lines += ["## U-Net patches/s (same weights, same patches)", "",
              "| runner | mode | device | patches/s | max abs err vs CPU ref | status |", "|---|---|---|---|---|---|"]
    notes = []
    for r in rows:
        if r["name"] == "unet-vulkan":
            j = r.get("json") if isinstance(r.get("json"), dict) else {}
            for key, mode in (("vulkan", "fp32, Winograd (the default)"), ("vulkan_direct", "fp32, direct convs")):
                lines.append(f"| {key} | {mode} | {j.get(key + '_device') or '—'} | {fmt(j.get(key + '_patches_per_s'), 1)} | "
                             f"{fmt(j.get('max_abs_err_' + key + '_vs_cpu_ref'))} | {status_cell(r)} |")
            if j:
                lines.append(f"| cpu_ref | fp32 | {j.get('device')} | {fmt(j.get('cpu_ref_patches_per_s'), 2)} | — | "
                             f"{j.get('cpu_ref_patches')} patches |")
                notes += [f"{j.get('patches')} patches of 32^3, batch {j.get('batch')}, best of {j.get('repeats')} rounds; "
                          f"{j.get('architecture')}, {fmt(j.get('gflop_per_patch'))} GFLOP/patch; the engine has no fp16 "
                          "mode, so fp32 Winograd is its fastest."]
        elif r["name"] == "unet-torch":
            j = r.get("json")
            modes = j if isinstance(j, list) else [j] if isinstance(j, dict) else []
            for m in modes:
                # The libtorch bench's own field names (train/gpu/): the first of each kind.
                rate = next((v for k, v in m.items() if k.endswith("patches_per_s")), None)
                err = next((v for k, v in m.items() if k.startswith(("max_abs_err", "max_abs_diff"))), None)
                mode = m.get("mode") or m.get("dtype") or m.get("precision") or "?"
                lines.append(f"| torch | {mode} | {m.get('device', '—')} | {fmt(rate, 1)} | {fmt(err)} | {status_cell(r)} |")
            if not modes:
                lines.append(f"| torch | — | — | — | — | {status_cell(r)} |")
    lines += [""] + notes + [""]


def md_stages(rows, lines):
    lines += ["## Stages of the demo cloud (10k points of samples/flange-110004.step)", "",
              "| R | boundary | round | UDF s | boundary s | cells s (fill, components, graph) | total s | cells | "
              "peak MiB |", "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        if not r["name"].startswith("stages-"):
            continue
        j = r.get("json") if isinstance(r.get("json"), dict) else None
        if not j:
            lines.append(f"| {r['name'][7:]} | — | — | — | — | — | — | — | {status_cell(r)} |")
            continue
        for s in j.get("runs", []):
            lines.append(f"| {j['resolution']} | {s['boundary']} | {s['round']} | {fmt(s['udf_wall_seconds'])} | "
                         f"{fmt(s['boundary_seconds'])} | {fmt(s['cells_seconds'])} ({fmt(s['fill_holes_seconds'])}, "
                         f"{fmt(s['components_seconds'])}, {fmt(s['graph_seconds'])}) | {fmt(s['total_seconds'])} | "
                         f"{s['cells']} | {fmt(s['device_memory_peak_mib'], 0)} |")
    lines += ["", "Round 0 pays for pipeline creation; the analytic rule runs on the CPU, the network on the GPU.", ""]


def markdown(rows, mode):
    lines = [f"# nvd GPU check ({mode} mode)", "", "## Environment", ""]
    lines += [f"- {r['note']}" for r in rows if r["name"] == "env"]
    lines.append("")
    for r in rows:
        if r["name"] == "devices":
            lines += ["## Vulkan devices (`nvd-bench devices`, as `nvd devices`)", "", "```",
                      r.get("stdout", "").rstrip() or "(no output)", "```", f"status: {status_cell(r)}", ""]
    for section in (md_tests, md_unet, md_stages):
        # A step's JSON without the fields a table reads must not cost the other tables (the
        # rows keep it all).
        part = []
        try:
            section(rows, part)
        except (KeyError, TypeError, ValueError, AttributeError) as e:
            part.append(f"({section.__name__}: the rows lack {e!r}; see gpu-results.jsonl)\n")
        lines += part
    lines += ["## Steps", "", "| step | status | seconds | last error lines |", "|---|---|---|---|"]
    for r in rows:
        if r["name"] == "env":
            continue
        tail = r.get("stderr_tail", "") if r["status"] not in ("ok", "skipped") else ""
        tail = " / ".join(t.strip() for t in tail.splitlines()[-3:]).replace("|", "\\|")
        lines.append(f"| {r['name']} | {status_cell(r)} | {fmt(r.get('seconds'))} | {tail} |")
    return "\n".join(lines)


def md(args):
    print(markdown(load(args.jsonl), args.mode))


def check(args):
    rows = load(args.jsonl)
    by_name = {r["name"]: r for r in rows}
    problems = []
    for name in REQUIRED:
        r = by_name.get(name)
        if r is None:
            problems.append(f"{name}: no row")
        elif r["status"] == "skipped" and r.get("note") in SKIPPABLE.get(name, ()):
            continue
        elif r["status"] != "ok":
            problems.append(f"{name}: {r['status']}")
        elif name in TEST_STEPS and gtest_counts(r)[0] == 0:
            problems.append(f"{name}: no test passed (none ran?)")
    stages = [r for r in rows if r["name"].startswith("stages-")]
    if len(stages) < 2:
        problems.append(f"stages: {len(stages)} resolutions, expected 2")
    for r in stages:
        runs = (r.get("json") or {}).get("runs", []) if isinstance(r.get("json"), dict) else []
        if r["status"] != "ok" or {s["boundary"] for s in runs} != {"analytic", "nvd"}:
            problems.append(f"{r['name']}: {r['status']}, boundaries {sorted({s['boundary'] for s in runs})}")
    unet = by_name.get("unet-vulkan", {}).get("json") or {}
    for key in ("vulkan", "vulkan_direct"):
        if isinstance(unet, dict) and unet.get(key + "_patches_per_s") is None and "unet-vulkan" in by_name:
            problems.append(f"unet-vulkan: no {key}_patches_per_s")
    for p in problems:
        print("check: " + p, file=sys.stderr)
    return 1 if problems else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    a = sub.add_parser("add")
    a.add_argument("jsonl")
    a.add_argument("--name", required=True)
    a.add_argument("--status", required=True, choices=["ok", "failed", "timeout", "skipped"])
    a.add_argument("--rc", type=int)
    a.add_argument("--seconds", type=float)
    a.add_argument("--stdout")
    a.add_argument("--stderr")
    a.add_argument("--note")
    a.add_argument("--md")
    a.add_argument("--mode", default="gpu")
    m = sub.add_parser("md")
    m.add_argument("jsonl")
    m.add_argument("--mode", default="gpu")
    c = sub.add_parser("check")
    c.add_argument("jsonl")
    args = parser.parse_args()
    if args.command == "add":
        add(args)
    elif args.command == "md":
        md(args)
    else:
        sys.exit(check(args))


if __name__ == "__main__":
    main()
