#!/usr/bin/env bash
# Generates a slice of the synthetic corpus with `nvd gen` and prints the mean generation time
# and the face-count / face-type / family statistics from its index.json.
# Usage: bench/synth_stats.sh [first_seed=0] [count=300] [nvd binary=build/nvd] [jobs=1]
set -euo pipefail
first=${1:-0}
count=${2:-300}
nvd=${3:-build/nvd}
jobs=${4:-1}
out=$(mktemp -d /tmp/nvd_synth_stats.XXXXXX)
trap 'rm -rf "$out"' EXIT
"$nvd" gen --seed "$first" --count "$count" -o "$out" --no-step -j "$jobs"
python3 - "$out/index.json" <<'PY'
import json, sys, collections
parts = json.load(open(sys.argv[1]))["parts"]
ok = [p for p in parts if p.get("valid")]
print(f"parts {len(parts)}, valid {len(ok)}, failed {len(parts) - len(ok)}")
faces = sorted(p["faces"] for p in ok)
q = lambda f: faces[min(len(faces) - 1, int(f * len(faces)))]
print(f"faces min {faces[0]} p10 {q(0.1)} median {q(0.5)} p90 {q(0.9)} max {faces[-1]} mean {sum(faces)/len(faces):.1f}")
hist = collections.Counter()
for lo in range(0, 90, 10):
    hist[lo] = sum(lo <= f < lo + 10 for f in faces)
print("faces histogram:", " ".join(f"{lo}-{lo+9}:{n}" for lo, n in sorted(hist.items())))
kinds = collections.Counter()
with_kind = collections.Counter()
for p in ok:
    for k, n in p["face_types"].items():
        kinds[k] += n
        with_kind[k] += n > 0
total = sum(kinds.values())
print("face types:", ", ".join(f"{k} {n} ({100*n/total:.1f}%, in {with_kind[k]} parts)" for k, n in kinds.items()))
fam = collections.Counter(p["family"] for p in parts)
for f, n in sorted(fam.items()):
    sel = [p for p in ok if p["family"] == f]
    print(f"  {f:8s} {n:4d} parts, mean faces {sum(p['faces'] for p in sel)/max(1,len(sel)):.1f}")
att = collections.Counter(p["attempts"] for p in ok)
print("attempts:", dict(sorted(att.items())), " features dropped:", sum(p["features_dropped"] for p in ok),
      "kept:", sum(p["features_kept"] for p in ok))
PY
