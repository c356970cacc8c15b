#include "fit/brep/build_solid.h"

#include <BOPAlgo_CellsBuilder.hxx>
#include <BOPAlgo_MakerVolume.hxx>
#include <BOPTools_AlgoTools3D.hxx>
#include <BRepAlgoAPI_Common.hxx>
#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRep_Builder.hxx>
#include <IntTools_Context.hxx>
#include <Message_ProgressIndicator.hxx>
#include <Message_ProgressScope.hxx>
#include <Precision.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <optional>
#include <utility>

#include "core/number_text.h"
#include "fit/brep/boundary_solid.h"
#include "fit/topology/occ_geometry.h"
#include "fit/brep/points_on_faces.h"
#include "fit/brep/shape_measures.h"
#include "fit/brep/solid_arrangement.h"
#include "fit/brep/solid_labels.h"
#include "fit/brep/solid_snap.h"
#include "fit/brep/unify_solid.h"

namespace nvd::fit {

std::string solidSummary(const SolidResult& r) {
  const std::string solids = r.solids > 1 ? std::to_string(r.solids) + " valid closed solids, " : "valid closed solid, ";
  std::string text = solids + std::to_string(r.faces) + " faces";
  if (r.points_on_faces >= 0) text += ", " + percentText(r.points_on_faces) + " of the points on them";
  return text + (r.reaches_box ? ", but it reaches the padded box (a surface is missing)" : "");
}

namespace {

using Clock = std::chrono::steady_clock;

// A cell's sample point is looked for this deep inside it (voxels): shallower points sit on
// a face within OCC's classification tolerance.
constexpr double kInteriorProbeVoxels = 0.3;
// Two input surfaces this close (voxels, over their supports) are one face of the arrangement.
constexpr double kDuplicateSurfaceVoxels = 0.05;
// The merged solid may differ from its inside cells' volume by this share: more means cells
// were lost or a solid turned inside out in the merge.
constexpr double kMaxMergeVolumeChange = 0.01;
// The fuzzy value (voxels) of the retry after BOPAlgo_MakerVolume failed on almost coincident faces.
constexpr double kRetryFuzzyVoxels = 0.02;
// Whole faces replace supported faces only when they put this much larger a share of the
// points on the solid, so a tie keeps the tighter faces.
constexpr double kMinWholeFacesGain = 0.05;

gp_Pnt pnt(const Vec3d& v) { return gp_Pnt(v.x(), v.y(), v.z()); }
Vec3d vec(const gp_Pnt& p) { return Vec3d(p.X(), p.Y(), p.Z()); }

// Stops OCC's booleans at a deadline (they poll UserBreak as they go).
class DeadlineProgress : public Message_ProgressIndicator {
 public:
  explicit DeadlineProgress(Clock::time_point deadline) : deadline_(deadline) {}
  Standard_Boolean UserBreak() override { return Clock::now() > deadline_; }
  void Show(const Message_ProgressScope&, const Standard_Boolean) override {}

 private:
  Clock::time_point deadline_;
};

// One attempt's result with its clock: the stage times, the OCC deadline, the finishing status.
struct Attempt {
  explicit Attempt(double max_seconds)
      : t0(Clock::now()),
        stage_start(t0),
        deadline(t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(max_seconds))) {}
  void stage(const char* name) {
    const auto now = Clock::now();
    result.stage_seconds.push_back({name, std::chrono::duration<double>(now - stage_start).count()});
    stage_start = now;
  }
  SolidResult finish(const std::string& status) {
    result.status = status;
    result.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return result;
  }
  Clock::time_point t0, stage_start, deadline;
  SolidResult result;
};

// Step 0: the box around the non-outside nodes and the input points, padded; nullopt when
// there is nothing to put in it.
std::optional<std::pair<Vec3d, Vec3d>> paddedBox(const Grid3<int8_t>& occupancy, const PointCloud& points, double pad) {
  const int R = occupancy.resolution;
  BoundingBox extent;
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < R; ++j)
      for (int k = 0; k < R; ++k)
        if (occupancy.at(i, j, k) >= 0) extent.extend(occupancy.position(i, j, k));
  for (const Vec3f& p : points.points) extent.extend(p.cast<double>());
  if (extent.empty()) return std::nullopt;
  return std::make_pair(Vec3d(extent.min - Vec3d::Constant(pad)), Vec3d(extent.max + Vec3d::Constant(pad)));
}

// Step 2's input: every surface as a face (bounded to its support with local faces), cut
// to the box; the box itself is the first argument of the arrangement.
struct BoxedFaces {
  TopTools_ListOfShape arguments;
  TopoDS_Compound faces;  // what the attempt hands out when no solid comes of them
  int surfaces = 0;       // surfaces that gave a face inside the box
};
BoxedFaces boxedFaces(const DistinctSurfaces& d, const Vec3d& lo, const Vec3d& hi, const SolidOptions& o, double h) {
  BoxedFaces out;
  const TopoDS_Shape box = BRepPrimAPI_MakeBox(pnt(lo), pnt(hi)).Shape();
  out.arguments.Append(box);
  BRep_Builder builder;
  builder.MakeCompound(out.faces);
  for (size_t i = 0; i < d.surfaces.size(); ++i) {
    try {
      Handle(Geom_Surface) g = o.local_faces ? toLocalOccSurface(d.surfaces[i], d.support[i], o.local_margin_voxels * h)
                                             : toBoundedOccSurface(d.surfaces[i]);
      if (g.IsNull()) continue;
      BRepBuilderAPI_MakeFace mf(g, Precision::Confusion());
      if (!mf.IsDone()) continue;
      BRepAlgoAPI_Common common(mf.Face(), box);
      if (common.HasErrors()) continue;
      bool any = false;
      for (TopExp_Explorer ex(common.Shape(), TopAbs_FACE); ex.More(); ex.Next()) {
        out.arguments.Append(ex.Current());
        builder.Add(out.faces, ex.Current());
        any = true;
      }
      if (any) ++out.surfaces;
    } catch (const Standard_Failure&) {
    }
  }
  return out;
}

// Step 2: BOPAlgo_MakerVolume splits the box by the faces into closed cells; `failure` says
// why when it returns nothing.
std::optional<TopoDS_Shape> arrangeFaces(const BoxedFaces& faces, const SolidOptions& o, Clock::time_point deadline,
                                         std::string& failure) {
  BOPAlgo_MakerVolume maker;
  maker.SetArguments(faces.arguments);
  maker.SetIntersect(true);
  maker.SetAvoidInternalShapes(true);
  maker.SetRunParallel(o.parallel);
  if (o.fuzzy > 0) maker.SetFuzzyValue(o.fuzzy);
  Handle(DeadlineProgress) progress = new DeadlineProgress(deadline);
  try {
    maker.Perform(progress->Start());
  } catch (const Standard_Failure& e) {
    return failure = std::string("BOPAlgo_MakerVolume raised ") + e.GetMessageString(), std::nullopt;
  }
  if (Clock::now() > deadline)
    return failure = "the arrangement of " + std::to_string(faces.surfaces) + " faces ran past the " +
                     numberText(o.max_seconds) + " s budget: no solid",
           std::nullopt;
  if (maker.HasErrors())
    return failure = "BOPAlgo_MakerVolume failed on " + std::to_string(faces.surfaces) + " faces", std::nullopt;
  return maker.Shape();
}

// Step 2's cells, each on its own (an IntTools_Context per thread: it caches), keyed in order
// after. Past the deadline cells get no interior point (out_of_budget).
void prepareCells(Arrangement& a, const std::vector<Surface>& surfaces, double h, bool parallel,
                  Clock::time_point deadline) {
  const int nc = a.cell_map.Extent();
  a.cells.resize(nc);
  tbb::enumerable_thread_specific<Handle(IntTools_Context)> contexts([] { return new IntTools_Context(); });
  std::atomic<bool> late{false};
  auto prepareCell = [&](int c) {
    ArrangementCell& cell = a.cells[c];
    cell.solid = TopoDS::Solid(a.cell_map(c + 1));
    BRepBndLib::Add(cell.solid, cell.box);
    cell.box.Enlarge(1e-7);
    cell.volume = volumeOf(cell.solid);
    Vec3d p;
    if (Clock::now() > deadline) {
      late = true;
      return;
    }
    if (interiorPoint(cell, contexts.local(), kInteriorProbeVoxels * h, p)) {
      cell.has_point = true;
      cell.key = signKey(surfaces, p);
    }
  };
  if (parallel) tbb::parallel_for(0, nc, prepareCell);
  else for (int c = 0; c < nc; ++c) prepareCell(c);
  if (late) a.out_of_budget = true;
  for (int c = 0; c < nc; ++c)
    if (a.cells[c].has_point) a.by_key[a.cells[c].key].push_back(c);
}

// Step 5: the inside cells as one shape. Fast path: the boundary faces of the inside cells, as
// oriented in their cell, already share their edges (one arrangement), so their edge-connected
// groups are closed shells: the outer shell of each component and its cavities (boundarySolid).
// A non-manifold edge or a shell that fails the check sends the merge to BOPAlgo_CellsBuilder.
struct MergedCells {
  TopoDS_Shape shape;
  std::string shell_problem, shell_repair;  // why the fast path failed; the repair it made
};
std::optional<MergedCells> mergeInsideCells(const Arrangement& a, const std::vector<bool>& inside,
                                            const TopTools_ListOfShape& kept, const SolidOptions& o, double h,
                                            Clock::time_point deadline, SolidResult& result, std::string& failure) {
  MergedCells m;
  if (result.inside_cells > 1) {
    std::vector<TopoDS_Shape> faces;
    for (size_t c = 0; c < a.cells.size(); ++c) {
      if (!inside[c]) continue;
      for (TopExp_Explorer ex(a.cells[c].solid, TopAbs_FACE); ex.More(); ex.Next()) {
        const int f = a.face_cells.FindIndex(ex.Current()) - 1;
        if (f >= 0 && isBoundaryFace(a, f, inside)) faces.push_back(ex.Current());
      }
    }
    int components = 0;
    if (const std::optional<TopoDS_Shape> direct = boundarySolid(faces, h, components, m.shell_problem, m.shell_repair)) {
      m.shape = *direct;
      result.construction = "arrangement (boundary shell)";
      return m;
    }
  }
  if (result.inside_cells == 1) {
    m.shape = kept.First();
    return m;
  }
  result.construction = "arrangement (cells builder)";
  BOPAlgo_CellsBuilder cells;
  cells.SetArguments(kept);
  cells.SetRunParallel(o.parallel);
  try {
    Handle(DeadlineProgress) merge_progress = new DeadlineProgress(deadline);
    cells.Perform(merge_progress->Start());
    if (Clock::now() > deadline)
      return failure = "merging " + std::to_string(result.inside_cells) + " cells ran past the " +
                       numberText(o.max_seconds) + " s budget: no solid (boundary shell: " + m.shell_problem + ")",
             std::nullopt;
    if (cells.HasErrors())
      return failure = "BOPAlgo_CellsBuilder failed on " + std::to_string(result.inside_cells) + " cells", std::nullopt;
    cells.AddAllToResult(1, Standard_False);
    cells.RemoveInternalBoundaries();
    m.shape = cells.Shape();
  } catch (const Standard_Failure& e) {
    return failure = std::string("BOPAlgo_CellsBuilder raised ") + e.GetMessageString(), std::nullopt;
  }
  return m;
}

// Its shells in a compound: what an attempt hands out for a shape that is not a valid solid.
TopoDS_Compound shellsOf(const TopoDS_Shape& shape) {
  BRep_Builder builder;
  TopoDS_Compound shells;
  builder.MakeCompound(shells);
  for (TopExp_Explorer ex(shape, TopAbs_SHELL); ex.More(); ex.Next()) builder.Add(shells, ex.Current());
  return shells;
}

// The share of a body's boundary (by area) that input points cover, the way faces are covered
// in the labelling.
double bodyCoverage(const TopoDS_Shape& body, const Arrangement& a, const CellPairMap& cover_share) {
  double area = 0, covered_area = 0;
  for (TopExp_Explorer ex(body, TopAbs_FACE); ex.More(); ex.Next()) {
    const double fa = areaOf(ex.Current());
    area += fa;
    const int f = a.face_cells.FindIndex(ex.Current());
    if (f == 0) continue;  // not an arrangement face (one a STEP round trip rebuilt): uncovered
    std::vector<int> cs;
    for (TopTools_ListIteratorOfListOfShape it(a.face_cells(f)); it.More(); it.Next()) cs.push_back(a.cell_map.FindIndex(it.Value()) - 1);
    if (cs.size() < 2) continue;
    const auto it = cover_share.find({std::min(cs[0], cs[1]), std::max(cs[0], cs[1])});
    if (it != cover_share.end()) covered_area += fa * it->second;
  }
  return area > 0 ? covered_area / area : 0.0;
}

// Step 5's bodies: the largest, and the others of at least min_component_share of its volume
// whose boundary input points cover (a part of several bodies); inside cells apart from the part
// (the tube of a fillet's full torus, a pocket between extended planes) are not covered.
// `solids` sorted by volume, largest first.
TopoDS_Shape keptBodies(const std::vector<std::pair<double, TopoDS_Shape>>& solids, const Arrangement& a,
                        const CellPairMap& cover_share, const SolidOptions& o, int& kept, std::string& note) {
  BRep_Builder builder;
  TopoDS_Compound several;
  builder.MakeCompound(several);
  int dropped = 0;
  double dropped_volume = 0, dropped_coverage = 0;
  kept = 0;
  for (size_t i = 0; i < solids.size(); ++i) {
    const auto& [volume, shape] = solids[i];
    const double covered = i == 0 ? 1.0 : bodyCoverage(shape, a, cover_share);
    if (i == 0 || (volume >= o.min_component_share * solids[0].first && covered >= o.min_component_coverage))
      builder.Add(several, shape), ++kept;
    else ++dropped, dropped_volume += volume, dropped_coverage = std::max(dropped_coverage, covered);
  }
  if (dropped > 0)
    note += "; dropped " + std::to_string(dropped) + " separate solids too small or not covered by the input (volume " +
            numberText(dropped_volume) + ", at most " + numberText(100.0 * dropped_coverage) + " % of a boundary covered)";
  return kept > 1 ? TopoDS_Shape(several) : solids[0].second;
}

// Step 7: the surface of every face of `solid` (TopExp::MapShapes order), the nearest one at a
// point inside it, as an index into the input (-1: none, the face lies on the box).
std::vector<int> faceSurfaces(const TopoDS_Shape& solid, const DistinctSurfaces& d) {
  std::vector<int> out;
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(solid, TopAbs_FACE, faces);
  Handle(IntTools_Context) context = new IntTools_Context();
  for (int f = 1; f <= faces.Extent(); ++f) {
    gp_Pnt P;
    gp_Pnt2d uv;
    int best = -1;
    try {
      if (BOPTools_AlgoTools3D::PointInFace(TopoDS::Face(faces(f)), P, uv, context) == 0) {
        double best_d = 1e-5;
        for (size_t s = 0; s < d.surfaces.size(); ++s) {
          const double dist = surfaceDistance(d.surfaces[s], vec(P));
          if (dist < best_d) best_d = dist, best = d.input_index[s];
        }
      }
    } catch (const Standard_Failure&) {
    }
    out.push_back(best);
  }
  return out;
}

// Step 7: the checked solid as the attempt's shape, its measures and each face's surface; the
// status (an invalid solid is handed out as its shells, never as a solid).
std::string handOut(TopoDS_Shape solid, const SolidCheck& check, const DistinctSurfaces& d, SolidResult& result,
                    std::string note) {
  // A single solid shape, not a compound around it.
  TopExp_Explorer first(solid, TopAbs_SOLID);
  if (first.More() && check.solids == 1) solid = first.Current();
  result.shape = solid;
  result.is_solid = check.solids >= 1;
  result.closed = check.closed;
  result.valid = check.valid;
  result.volume = check.volume;
  result.faces = check.faces;
  result.edges = check.edges;
  result.vertices = check.vertices;
  if (result.repairs > 0) note += "; flipped " + std::to_string(result.repairs) + " cells at non-manifold edges";

  result.face_surfaces = faceSurfaces(solid, d);
  for (int s : result.face_surfaces)
    if (s < 0) {
      result.reaches_box = true;
      note += "; the solid touches the padded box (a surface is missing)";
      break;
    }
  if (!check.valid) {
    // Never hand out an invalid solid as a solid.
    result.shape = shellsOf(solid);
    result.is_solid = false;
    result.volume = 0;
    return "the merged cells are not a valid solid: " + check.problem + note;
  }
  return "ok" + note;
}

// One attempt of the whole construction (fit/brep/build_solid.h, steps 0 to 7).
SolidResult buildSolidOnce(const std::vector<Surface>& input, const Grid3<int8_t>& occupancy, const PointCloud& points,
                           const SolidOptions& o, const std::vector<std::vector<Vec3d>>& supports) {
  Attempt at(o.max_seconds);
  SolidResult& result = at.result;
  result.whole_faces = !o.local_faces || supports.empty();
  const int R = occupancy.resolution;
  if (R < 2 || occupancy.data.size() < occupancy.nodeCount()) return at.finish("no occupancy grid");
  if (int(input.size()) > o.max_surfaces)
    return at.finish("too many surfaces for the arrangement (" + std::to_string(input.size()) + " > " +
                     std::to_string(o.max_surfaces) + "): no solid tried");
  const double h = gridSpacing(R);
  const auto box = paddedBox(occupancy, points, o.pad_voxels * h);
  if (!box) return at.finish("the occupancy grid has no inside or unknown node");
  const auto& [lo, hi] = *box;

  DistinctSurfaces d = distinctSurfaces(input, supports, kDuplicateSurfaceVoxels * h);
  result.duplicates = d.duplicates;
  if (o.snap_voxels > 0) result.snapped = snapTangencies(d.surfaces, o.snap_voxels * h, o.snap_angle);
  result.snapped_surfaces = input;
  for (size_t i = 0; i < d.surfaces.size(); ++i) result.snapped_surfaces[d.input_index[i]] = d.surfaces[i];

  const BoxedFaces faces = boxedFaces(d, lo, hi, o, h);
  result.input_faces = faces.surfaces;
  result.shape = faces.faces;
  if (result.input_faces == 0) return at.finish("no surface crosses the part's box");
  at.stage("faces");
  std::string failure;
  const std::optional<TopoDS_Shape> arrangement = arrangeFaces(faces, o, at.deadline, failure);
  if (!arrangement) return at.finish(failure);
  at.stage("arrangement");

  Arrangement a;
  a.max_classifications = o.max_classifications;
  TopExp::MapShapes(*arrangement, TopAbs_SOLID, a.cell_map);
  const int nc = a.cell_map.Extent();
  if (nc > o.max_cells)
    return at.finish("the arrangement has " + std::to_string(nc) + " cells (> " + std::to_string(o.max_cells) +
                     "): too large to label, no solid");
  result.cells = nc;
  if (nc == 0) return at.finish("the arrangement has no cell");
  prepareCells(a, d.surfaces, h, o.parallel_votes, at.deadline);
  at.stage("cells");
  const CellPairMap shared = cellAdjacency(a, *arrangement, h);
  castNodeVotes(a, d.surfaces, occupancy, lo, hi, o);
  const FaceCosts costs = castPointVotes(a, d.surfaces, points, shared, h, o);
  at.stage("votes");
  std::vector<bool> inside = minimumCutLabels(a, costs, o.area_weight, result.unlabelled_cells);
  result.repairs = repairNonManifoldEdges(*arrangement, a, inside, o.area_weight, o.max_repairs);
  TopTools_ListOfShape kept;
  for (int c = 0; c < nc; ++c)
    if (inside[c]) kept.Append(a.cells[c].solid), ++result.inside_cells;
  if (result.inside_cells == 0) return at.finish("no cell of " + std::to_string(nc) + " is inside");
  at.stage("cut");

  const std::optional<MergedCells> merge = mergeInsideCells(a, inside, kept, o, h, at.deadline, result, failure);
  if (!merge) return at.finish(failure);
  const TopoDS_Shape& merged = merge->shape;
  at.stage("merge");
  std::vector<std::pair<double, TopoDS_Shape>> solids;
  for (TopExp_Explorer ex(merged, TopAbs_SOLID); ex.More(); ex.Next())
    solids.push_back({volumeOf(ex.Current()), ex.Current()});
  std::string note;
  if (!merge->shell_problem.empty()) note += "; boundary shell: " + merge->shell_problem + ", merged by BOPAlgo_CellsBuilder";
  if (!merged.IsNull() && !merge->shell_repair.empty() && merge->shell_problem.empty())
    note += "; boundary shell repaired by " + merge->shell_repair;
  if (a.out_of_budget)
    note += "; point classification stopped after " + std::to_string(a.classifications) + " points tested (some votes lost)";
  if (solids.empty()) {
    result.shape = merged;
    return at.finish("merging " + std::to_string(result.inside_cells) + " inside cells gave no solid");
  }
  // The merge must keep the inside cells' volume: a solid turned inside out by the booleans
  // (negative volume) or cells lost in the merge would otherwise pass as a smaller valid solid.
  double merged_volume = 0, cells_volume = 0;
  for (const auto& [volume, shape] : solids) merged_volume += volume;
  for (int c = 0; c < nc; ++c)
    if (inside[c]) cells_volume += a.cells[c].volume;
  if (std::abs(merged_volume - cells_volume) > kMaxMergeVolumeChange * cells_volume) {
    result.shape = shellsOf(merged);  // never handed out as solids
    return at.finish("the merged cells are not a valid solid: their volume " + numberText(merged_volume) +
                     " is not the inside cells' " + numberText(cells_volume) + note);
  }
  std::stable_sort(solids.begin(), solids.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
  TopoDS_Shape solid = keptBodies(solids, a, costs.cover_share, o, result.solids, note);
  std::string repaired;
  SolidCheck check = checkRepaired(solid, h, &repaired);
  if (!repaired.empty()) note += "; repaired by " + repaired;

  if (o.unify && check.valid) {
    const bool group_stalled = unifyEachSurface(solid, check, o, result, note);
    if (check.valid) unifyWholeSolid(solid, check, o, group_stalled, result, note);
  }
  at.stage("unify");
  return at.finish(handOut(solid, check, d, result, note));
}

SolidResult buildSolidRetried(const std::vector<Surface>& input, const Grid3<int8_t>& occupancy, const PointCloud& points,
                              const SolidOptions& o, const std::vector<std::vector<Vec3d>>& supports) {
  SolidResult first = buildSolidOnce(input, occupancy, points, o, supports);
  if (first.valid || !o.local_faces || supports.empty() || first.seconds > o.max_retry_seconds) return first;
  // Faces bounded to supports that stop short (a part thinner than the margin, a support
  // that misses a face's far end) can leave nothing enclosed: the whole surfaces again.
  SolidOptions whole = o;
  whole.local_faces = false;
  SolidResult second = buildSolidOnce(input, occupancy, points, whole, supports);
  // The general fuse fails on near-coincident geometry (surfaces a hair apart): a fuzzy
  // tolerance of a fiftieth of a voxel lets it merge them.
  if (!second.valid && o.fuzzy <= 0 && second.status.rfind("BOPAlgo_MakerVolume failed", 0) == 0 &&
      first.seconds + second.seconds <= o.max_retry_seconds + o.max_seconds) {
    whole.fuzzy = kRetryFuzzyVoxels * gridSpacing(occupancy.resolution);
    SolidResult fuzzy = buildSolidOnce(input, occupancy, points, whole, supports);
    fuzzy.seconds += second.seconds;
    if (fuzzy.valid) fuzzy.status += "; with a fuzzy tolerance of " + numberText(whole.fuzzy);
    second = fuzzy;
  }
  second.seconds += first.seconds;
  if (!second.valid) {
    first.seconds = second.seconds;
    first.status += "; with whole faces too: " + second.status;
    return first;
  }
  second.status += "; whole faces (faces bounded to their supports gave: " + first.status + ")";
  return second;
}

// points_on_faces of `input_points`, timed as a stage of the solid.
void measurePointsOnFaces(SolidResult& solid, const std::vector<Vec3f>& input_points, double within) {
  if (within <= 0 || solid.faces == 0 || input_points.empty()) return;
  const auto t0 = Clock::now();
  solid.on_faces = pointsOnFaces(solid.shape, input_points, within);
  solid.points_on_faces =
      double(std::count(solid.on_faces.begin(), solid.on_faces.end(), 1)) / double(input_points.size());
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  solid.stage_seconds.push_back({"points on faces", seconds});
  solid.seconds += seconds;
}

}  // namespace

SolidResult buildSolid(const std::vector<Surface>& input, const Grid3<int8_t>& occupancy, const PointCloud& points,
                       const SolidOptions& o, const std::vector<std::vector<Vec3d>>& supports,
                       const std::vector<Vec3f>& input_points) {
  SolidResult solid = buildSolidRetried(input, occupancy, points, o, supports);
  measurePointsOnFaces(solid, input_points, o.points_within);
  // A valid solid can still be wrong: a support that stops short (a face the cells split, an
  // axis snapped a little) can leave a gap the labelling closes wrongly, and then few input
  // points lie on its faces. The whole faces are the slower second try, under the same bound
  // on retries as for an invalid solid.
  if (solid.valid && !solid.whole_faces && solid.points_on_faces >= 0 && solid.points_on_faces < o.min_points_on_faces &&
      solid.seconds <= o.max_retry_seconds) {
    SolidOptions whole = o;
    whole.local_faces = false;
    SolidResult second = buildSolidOnce(input, occupancy, points, whole, supports);
    measurePointsOnFaces(second, input_points, o.points_within);
    const double seconds = solid.seconds + second.seconds;
    if (second.valid && second.points_on_faces > solid.points_on_faces + kMinWholeFacesGain) {
      second.status += "; whole faces (" + percentText(solid.points_on_faces) +
                       " of the points on the faces bounded to their supports)";
      solid = std::move(second);
    } else {
      solid.status += "; whole faces did no better";
    }
    solid.seconds = seconds;
  }
  if (solid.valid && solid.points_on_faces >= 0 && solid.points_on_faces < o.min_points_on_faces)
    solid.status += "; only " + percentText(solid.points_on_faces) +
                    " of the input points lie on its faces (a surface is missing, or cells were labelled wrongly)";
  return solid;
}

}  // namespace nvd::fit
