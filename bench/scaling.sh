#!/usr/bin/env bash
# How the cost of `nvd reconstruct` grows (issue 13): wall time, every stage's time and the peak
# resident memory at several grid resolutions (10k points) and several cloud sizes (R = 256),
# on one CAD part. Prints a Markdown table; the per-run folders and logs stay under OUT.
#   bench/scaling.sh NVD CAD_FILE OUT [BOUNDARY]     (BOUNDARY: analytic (default) or nvd)
# Environment: NVD_SCALING_RESOLUTIONS ("128 256 320 384"), NVD_SCALING_POINTS
# ("10000 100000 1000000"). The clouds are `nvd gt CAD --points N` Poisson samples (made once,
# kept in OUT/clouds). A resolution the device cannot hold is refused by nvd before any work;
# the table then shows nvd's one-line reason.
set -uo pipefail
nvd=$1; cad=$2; out=$3; boundary=${4:-analytic}
resolutions=${NVD_SCALING_RESOLUTIONS:-"128 256 320 384"}
clouds=${NVD_SCALING_POINTS:-"10000 100000 1000000"}
[[ -x "$nvd" ]] || { echo "scaling.sh: $nvd is not an executable" >&2; exit 1; }
[[ -f "$cad" ]] || { echo "scaling.sh: $cad not found" >&2; exit 1; }
[[ -x /usr/bin/time ]] || { echo "scaling.sh: /usr/bin/time is needed (apt-get install time)" >&2; exit 1; }
mkdir -p "$out/clouds" "$out/runs"

cloud() {  # N -> the points.ply of an N-point scan of CAD, made once
  local dir="$out/clouds/$1"
  [[ -s "$dir/points.ply" ]] || "$nvd" gt "$cad" -o "$dir" --points "$1" > "$dir.log" 2>&1 ||
    { echo "scaling.sh: nvd gt --points $1 failed: $(tail -1 "$dir.log")" >&2; return 1; }
  echo "$dir/points.ply"
}

echo "| points | R | wall s | peak RSS MB | stages (s) | slowest stage | result |"
echo "|---|---|---|---|---|---|---|"
run() {  # POINTS R
  local ply name="p$1-r$2"
  ply=$(cloud "$1") || return
  /usr/bin/time -v "$nvd" reconstruct "$ply" -o "$out/runs/$name" --resolution "$2" --boundary "$boundary" \
    --no-preview --quiet > "$out/runs/$name.stdout" 2> "$out/runs/$name.log"
  python3 - "$out/runs/$name" "$1" "$2" <<'PY'
import json, os, re, sys
run, points, res = sys.argv[1:]
log = open(run + ".log").read()
wall = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): (\S+)", log)
rss = re.search(r"Maximum resident set size \(kbytes\): (\d+)", log)
def seconds(t):
    s = 0.0
    for part in t.split(":"):
        s = 60 * s + float(part)
    return s
wall_s = f"{seconds(wall.group(1)):.1f}" if wall else "-"
rss_mb = f"{int(rss.group(1)) / 1024:.0f}" if rss else "-"
try:
    m = json.load(open(os.path.join(run, "model.json")))
    times = [(t["stage"], t["seconds"]) for t in m.get("times", [])]
    stages = ", ".join(f"{s} {v:.1f}" for s, v in times)
    slow = max(times, key=lambda x: x[1])[0] if times else "-"
    b = m.get("brep", {})
    result = f"{len(m['surfaces'])} surfaces, " + ("valid solid" if b.get("valid") else "no valid solid")
except (OSError, ValueError, KeyError):
    stages, slow = "-", "-"
    lines = [l for l in log.splitlines() if l.startswith("nvd")]
    result = "failed: " + (lines[-1] if lines else "no output")
print(f"| {points} | {res} | {wall_s} | {rss_mb} | {stages} | {slow} | {result} |")
PY
}
first_cloud=${clouds%% *}
for r in $resolutions; do run "$first_cloud" "$r"; done
for n in $clouds; do [[ $n == "$first_cloud" ]] || run "$n" 256; done
