#!/usr/bin/env bash
# `make demo`: runs every stage that exists today on a shipped sample, for real, and says where
# the results are. The full `nvd reconstruct` (fitting, topology, STEP output) is a later stage;
# until then the demo stops at the cell graph and scores the CGAL RANSAC baseline instead.
set -euo pipefail
build="${1:-build}"
nvd="$build/nvd"
sample="samples/flange-110004.step"
out="out/demo"
R="${NVD_DEMO_RESOLUTION:-256}"
rm -rf "$out"
mkdir -p "$out"

step() { printf '\n== %s\n' "$*"; }

step "devices Vulkan sees"
"$nvd" devices

step "ground truth of $sample, 10k Poisson points, Voronoi labels at R=$R"
"$nvd" gt "$sample" -o "$out/gt" --points 10000 --labels --resolution "$R"

step "UDF + direction field of the point cloud on the GPU"
"$nvd" udf "$out/gt/points.ply" -o "$out/udf.npy" --resolution "$R"

step "analytic Voronoi boundary (no weights needed)"
"$nvd" boundary "$out/udf.npy" --boundary analytic -o "$out/boundary-analytic.npy"

step "cells from the analytic boundary, and from the ground-truth labels"
"$nvd" cells "$out/udf.npy" --boundary "$out/boundary-analytic.npy" -o "$out/cells-analytic"
"$nvd" cells "$out/udf.npy" --boundary "$out/gt/labels.npy" -o "$out/cells-gt"

if [ -x "$build/nvd-ransac" ]; then
  step "CGAL Efficient RANSAC baseline (tuned) and its score against the ground truth"
  "$build/nvd-ransac" "$out/gt/points.ply" -o "$out/ransac-tuned" --params tuned --seed 1
  "$nvd" eval "$out/ransac-tuned" "$out/gt"
fi

cat <<MSG

Results are under $out/:
  gt/                   ground truth: vertices/curves/surfaces.ply, adj_matrix.txt, gt.json, points.ply, labels.npy
  udf.npy               (R,R,R,4) float32 distance + direction field
  boundary-analytic.npy (R,R,R) uint8 boundary mask
  cells-*/              labels.npy (cell id per node) and graph.json (cell contacts)
  ransac-tuned/         RANSAC baseline surfaces in the evaluation layout
Inspect any .ply/.npy with: $nvd info FILE
MSG
