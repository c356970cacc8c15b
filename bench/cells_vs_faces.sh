#!/usr/bin/env bash
# Cells against true faces for several boundaries on ground-truth folders of `nvd gt --points N
# --labels --resolution R` (e.g. those `make compare` caches):
#   bench/cells_vs_faces.sh NVD OUT GT_DIR...        (BOUNDARIES="gt analytic nvd" by default;
#                                                     NVD_CELLS_OPTIONS: extra `nvd cells` options)
# runs `nvd cells` per part and boundary into OUT/<boundary>/<part> (skipped when there) in the
# ground truth's frame and prints bench/cells_vs_faces.py's table.
set -euo pipefail
NVD=$1 OUT=$2
mkdir -p "$OUT"
shift 2
BOUNDARIES=${BOUNDARIES:-gt analytic nvd}
parts=()
gt_root=""
for dir in "$@"; do
  part=$(basename "$dir")
  gt_root=$(dirname "$dir")
  parts+=("$part")
  R=$(python3 -c "import sys; print(open(sys.argv[1],'rb').read(128).decode('latin1').split('shape')[1].split('(')[1].split(',')[0])" "$dir/labels.npy")
  for b in $BOUNDARIES; do
    [[ -s "$OUT/$b/$part/labels.npy" ]] && continue
    flag=$b
    [[ $b == gt ]] && flag="$dir/labels.npy"
    "$NVD" cells "$dir/points.ply" -o "$OUT/$b/$part" --boundary "$flag" --resolution "$R" --frame "$dir/gt.json" \
      ${NVD_CELLS_OPTIONS:-} 2> "$OUT/$b-$part.log" || echo "$b $part: nvd cells failed: $(tail -1 "$OUT/$b-$part.log")" >&2
  done
done
methods=()
for b in $BOUNDARIES; do methods+=("$b=$OUT/$b"); done
/usr/bin/python3 "$(dirname "$0")/cells_vs_faces.py" "${methods[@]}" --gt "$gt_root" --parts "${parts[@]}"
