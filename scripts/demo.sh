#!/usr/bin/env bash
# `make demo`: the main job on a shipped sample, for real. A user-style scan of the flange
# (10k points) goes through `nvd reconstruct` (UDF, boundary, cells, fitting, topology,
# B-Rep solid) and the result is scored against the part's ground truth with
# `nvd eval`; once with the default boundary (both: the shipped network's cells and the
# analytic rule's, the closer-fitting model kept), once with the ground-truth Voronoi boundary
# (the fitting stage's ceiling), and the
# CGAL RANSAC baseline for comparison.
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

step "ground truth of $sample: evaluation layout, 10k Poisson points, Voronoi labels at R=$R"
"$nvd" gt "$sample" -o "$out/gt" --points 10000 --labels --resolution "$R"

step "nvd reconstruct with the default boundary"
"$nvd" reconstruct "$out/gt/points.ply" -o "$out/reconstruct" --resolution "$R"
step "its score against the ground truth"
"$nvd" eval "$out/reconstruct" "$out/gt"

step "nvd reconstruct with the ground-truth boundary (what fitting reaches with a perfect boundary)"
"$nvd" reconstruct "$out/gt/points.ply" -o "$out/reconstruct-gt-boundary" --boundary "$out/gt/labels.npy"
"$nvd" eval "$out/reconstruct-gt-boundary" "$out/gt"

if [ -x "$build/nvd-ransac" ]; then
  step "CGAL Efficient RANSAC baseline (tuned) and its score"
  "$build/nvd-ransac" "$out/gt/points.ply" -o "$out/ransac-tuned" --params tuned --seed 1
  "$nvd" eval "$out/ransac-tuned" "$out/gt"
fi

cat <<MSG

Results are under $out/:
  reconstruct/                 the reconstruction of gt/points.ply (default boundary: the
                               network's or the rule's model, model.json's "boundary" says which):
      model.json               every surface, curve and vertex with type, parameters, trims and
                               fit error; FF/FE/EV/FV; stage times
      surfaces.ply curves.ply vertices.ply adj_matrix.txt
                               samples of the trimmed primitives (the evaluation layout)
      segmentation.ply         the input points with the surface each belongs to
      model.step               the B-Rep (AP214): a closed solid when model.json's brep.valid
                               is true, else the shells/faces that could be bounded (it says why)
      model_mesh.ply           the B-Rep's faces triangulated, coloured by surface
      preview.png input.png    pictures of the model and of the input cloud: $out/reconstruct/preview.png
  reconstruct-gt-boundary/     the same with the ground-truth Voronoi boundary
  gt/                          ground truth: layout, gt.json, points.ply, labels.npy
  ransac-tuned/                CGAL RANSAC surfaces (baseline)
Open any .ply in a point viewer (MeshLab, CloudCompare), or check it with: $nvd info FILE
Open model.step in FreeCAD or any CAD system.
MSG
