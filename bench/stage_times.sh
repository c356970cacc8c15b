#!/usr/bin/env bash
# Where a user's wait goes in `nvd reconstruct` (issue 13): for each build and each cloud, the
# wall time (previews on, as a user runs it), the peak RSS and every stage of model.json's
# `times`, one Markdown row per run. Builds alternate per part, so slow drift of the machine
# falls on both alike.
#   bench/stage_times.sh BOUNDARY OUT NVD[,NVD2...] POINTS.ply... > rows.md
# BOUNDARY: nvd or analytic. NVD_WEIGHTS (optional) is passed as --weights to every build, so
# builds that find different shipped files still run the same network.
# NVD_FIRST_RUN=1: every run starts from an empty Mesa shader cache (MESA_SHADER_CACHE_DIR), so
# it pays lavapipe's JIT of every shader as a machine's first run does; otherwise the cache in
# the home folder serves the code compiled by earlier runs.
set -uo pipefail
boundary=$1; out=$2; IFS=, read -r -a builds <<< "$3"; shift 3
[[ -x /usr/bin/time ]] || { echo "stage_times.sh: /usr/bin/time is needed (apt-get install time)" >&2; exit 1; }
mkdir -p "$out"
weights=()
[[ -n "${NVD_WEIGHTS:-}" ]] && weights=(--weights "$NVD_WEIGHTS")
echo "| part | build | wall s | peak RSS MB | stages (s) | solid |"
echo "|---|---|---|---|---|---|"
for ply in "$@"; do
  part=$(basename "$(dirname "$ply")")
  for b in "${builds[@]}"; do
    run="$out/$part-$(basename "$b")"
    cache=()
    if [[ "${NVD_FIRST_RUN:-0}" == 1 ]]; then
      rm -rf "$run.shader-cache"
      cache=(env "MESA_SHADER_CACHE_DIR=$run.shader-cache")
    fi
    /usr/bin/time -f "wall %e rss %M" "${cache[@]}" "$b" reconstruct "$ply" -o "$run" --boundary "$boundary" "${weights[@]}" \
      --json > "$run.json" 2> "$run.log"
    python3 - "$run" "$part" "$b" <<'PY'
import json, re, sys
run, part, build = sys.argv[1:]
log = open(run + ".log").read()
m = re.search(r"wall (\S+) rss (\d+)", log)
try:
    d = json.loads(open(run + ".json").read().strip().splitlines()[-1])
except (ValueError, IndexError):
    print(f"| {part} | {build} | - | - | failed: {log.strip().splitlines()[-2] if log.strip() else '?'} | - |")
    sys.exit()
stages = ", ".join(f"{t['stage']} {t['seconds']:.2f}" for t in d["times"])
b = d.get("brep", {})
solid = f"{b.get('faces')} faces, {'valid' if b.get('valid') else 'invalid'}" if b else "-"
print(f"| {part} | {build} | {m.group(1)} | {int(m.group(2)) // 1024} | {stages} | {solid} |")
PY
  done
done
