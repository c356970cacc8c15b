#pragma once
// Everything `nvd reconstruct` writes, in the user's units and coordinates (frame.toUser):
//   vertices.ply, curves.ply, surfaces.ply, adj_matrix.txt   the evaluation layout
//       (eval/evaluation_layout.h), surfaces sampled inside their trims and curves along their
//       trim ranges at the ground truth's densities (10000 per unit area, 1000 per unit length,
//       in canonical units), so `nvd eval OUTDIR GT_DIR` scores it directly;
//   model.json        every primitive with type, parameters, trims, error and support,
//       FF/FE/EV/FV, the boundary source, the stage times, and "finished": true;
//   segmentation.ply  the input points with int primitive_index (surface, -1 for none);
//   model.step, model_mesh.ply  when a B-Rep was built (fit/brep/model_solid.h): the solid (or,
//       when no valid solid came out, the shells or faces it got, and model.json says so) as
//       STEP AP214, and its faces triangulated and coloured by surface.
// The folder is written under a temporary name beside OUTDIR and renamed when complete, so
// a failure leaves no half-written OUTDIR (an older complete one is replaced only then:
// io/atomic_output_folder.h).
#include <functional>
#include <string>
#include <vector>

#include "core/grid.h"
#include "eval/evaluation_layout.h"
#include "fit/output/model_json.h"

namespace nvd::fit {

// The evaluation layout of the reconstruction in user units (what the writer puts in
// vertices/curves/surfaces.ply and adj_matrix.txt).
eval::EvaluationLayout reconstructionLayout(const Reconstruction& r, const UdfGrid& udf, const CanonicalFrame& frame,
                                            uint64_t seed);

// Writes the folder (see above). `points`: the input in the canonical frame (may be empty).
// `write_extra`, when given, is called with the temporary folder just before it is renamed
// into place, so what it writes (e.g. preview pictures) is part of the atomic output.
void writeReconstruction(const std::string& dir, const Reconstruction& r, const UdfGrid& udf, const PointCloud& points,
                         const ReconstructionInfo& info, const SolidResult* solid = nullptr,
                         const std::function<void(const std::string& tmp_dir)>& write_extra = {});

}  // namespace nvd::fit
