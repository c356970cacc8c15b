#!/usr/bin/env bash
# The B-Rep solids of `nvd reconstruct` over ground-truth folders made by `nvd gt`
# (`make compare` writes them under $WORK/gt/<set>/<part>/), one line per part:
#   PART VALID|invalid faces F gtfaces G solids S dV E t SECONDS solid_s SECONDS pof P | status
# (pof: the share of the input points on the solid's faces, model.json brep.points_on_faces)
# dV is |V - V_cad| / V_cad against the volume gt.json records (GProp of the CAD part).
# Usage: bench/brep_solids.sh NVD OUT_DIR GT_PART_DIR... > lines.txt
#   BOUNDARY=analytic uses the analytic rule instead of each part's labels.npy.
# Summarize with bench/brep_solids_report.py.
set -uo pipefail
nvd=$1; out=$2; shift 2
mkdir -p "$out"
for g in "$@"; do
  p=$(basename "$g")
  s=$(date +%s.%N)
  "$nvd" reconstruct "$g/points.ply" --boundary "${BOUNDARY:-$g/labels.npy}" --no-preview -o "$out/$p" > "$out/$p.log" 2>&1
  e=$(date +%s.%N)
  python3 - "$out/$p" "$g" "$p" "$s" "$e" <<'PY'
import json, os, sys
out, g, p, s, e = sys.argv[1:]
def gt_json(d):
    # A synthetic part's CAD facts are in the resampled ground truth when the scan's has none.
    j = json.load(open(os.path.join(d, "gt.json")))
    alt = d.replace("/gt/", "/resampled/")
    if not j.get("volume") and os.path.exists(os.path.join(alt, "gt.json")):
        j = json.load(open(os.path.join(alt, "gt.json")))
    return j
try:
    b = json.load(open(os.path.join(out, "model.json"))).get("brep", {})
    gj = gt_json(g)
    v, gv = b.get("volume"), gj.get("volume")
    dv = abs(v - gv) / gv if (v and gv) else None
    print(p, "VALID" if b.get("valid") else "invalid", "faces", b.get("faces"), "gtfaces", len(gj["surfaces"]),
          "solids", b.get("solids"), "dV", None if dv is None else round(dv, 4), "t", round(float(e) - float(s), 1),
          "solid_s", round(b.get("seconds", 0), 1), "pof", b.get("points_on_faces"), "|", b.get("status"))
except Exception as ex:
    print(p, "ERR", ex)
PY
done
