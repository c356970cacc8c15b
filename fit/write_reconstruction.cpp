#include "fit/write_reconstruction.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <filesystem>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <random>

#include "core/error.h"
#include "eval/evaluation_layout.h"
#include "fit/brep_layout.h"
#include "fit/fit_cell.h"
#include "fit/grow_surfaces.h"
#include "fit/projected_points.h"
#include "fit/sample_curve_points.h"
#include "fit/sample_trimmed_surface.h"
#include "fit/write_brep_mesh.h"
#include "fit/write_step.h"
#include "io/npy.h"
#include "io/output_file.h"
#include "io/ply.h"

namespace nvd::fit {

namespace fs = std::filesystem;

namespace {

constexpr double kSurfaceDensity = 10000;  // per unit area, canonical (the ground truth's)
constexpr double kCurveDensity = 1000;     // per unit length

nlohmann::json vec(const Vec3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json surfaceJson(const ReconstructedSurface& rs, const CanonicalFrame& f) {
  const Surface& s = rs.surface;
  nlohmann::json j{{"type", surfaceTypeName(s.type)}};
  const Vec3d L = f.toUser(s.location);
  switch (s.type) {
    case SurfaceType::Plane: j["point"] = vec(L); j["normal"] = vec(s.axis); break;
    case SurfaceType::Cylinder: j["axis_point"] = vec(L); j["axis"] = vec(s.axis); j["radius"] = f.lengthToUser(s.radius); break;
    case SurfaceType::Cone: j["apex"] = vec(L); j["axis"] = vec(s.axis); j["semi_angle"] = s.semi_angle; break;
    case SurfaceType::Sphere: j["center"] = vec(L); j["radius"] = f.lengthToUser(s.radius); break;
    case SurfaceType::Torus:
      j["center"] = vec(L);
      j["axis"] = vec(s.axis);
      j["major_radius"] = f.lengthToUser(s.radius);
      j["minor_radius"] = f.lengthToUser(s.minor_radius);
      break;
    case SurfaceType::Other: break;
  }
  j["x_direction"] = vec(s.x_direction);
  j["fit_error"] = f.lengthToUser(rs.error);
  j["support_nodes"] = rs.nodes.size();
  j["cells"] = rs.cells;
  j["from_residue"] = rs.from_residue;
  return j;
}

nlohmann::json curveJson(const ReconstructedCurve& rc, const CanonicalFrame& f) {
  const Curve& c = rc.curve;
  nlohmann::json j{{"type", curveTypeName(c.type)}};
  switch (c.type) {
    case CurveType::Line:
      j["point"] = vec(f.toUser(c.location));
      j["direction"] = vec(c.direction);
      j["first"] = f.lengthToUser(c.first);
      j["last"] = f.lengthToUser(c.last);
      break;
    case CurveType::Circle:
    case CurveType::Ellipse:
      j["center"] = vec(f.toUser(c.location));
      j["normal"] = vec(c.direction);
      j["x_direction"] = vec(c.x_direction);
      j[c.type == CurveType::Circle ? "radius" : "major_radius"] = f.lengthToUser(c.radius);
      if (c.type == CurveType::Ellipse) j["minor_radius"] = f.lengthToUser(c.minor_radius);
      j["first"] = c.first;
      j["last"] = c.last;
      break;
    case CurveType::Other: {
      auto& pts = j["polyline"] = nlohmann::json::array();
      for (const auto& p : c.samples) pts.push_back(vec(f.toUser(p)));
      break;
    }
  }
  j["closed"] = c.closed();
  j["length"] = f.lengthToUser(curveLength(c));
  j["source"] = curveSourceName(rc.source);
  j["fit_error"] = f.lengthToUser(rc.error);
  j["inliers"] = rc.inliers;
  j["surfaces"] = rc.surfaces;
  j["vertices"] = rc.vertices;
  return j;
}

// Owner grid of the final surfaces (what segmentation reads).
std::vector<int32_t> ownerGrid(const Reconstruction& r, size_t nodes) {
  std::vector<int32_t> owner(nodes, -1);
  for (size_t s = 0; s < r.surfaces.size(); ++s)
    for (size_t v : r.surfaces[s].nodes) owner[v] = int32_t(s);
  return owner;
}

// The surface of the grid node nearest to p; failing that, the closest surface among those
// owning a node within two voxels; -1 when none.
int segmentPoint(const Reconstruction& r, const std::vector<int32_t>& owner, int R, const Vec3d& p) {
  int idx[3];
  for (int a = 0; a < 3; ++a) {
    idx[a] = int(std::lround((p[a] + 1.0) * 0.5 * (R - 1)));
    if (idx[a] < 0 || idx[a] >= R) return -1;
  }
  const size_t v = (size_t(idx[0]) * R + idx[1]) * R + idx[2];
  if (owner[v] >= 0) return owner[v];
  int best = -1;
  double best_distance = 1e30;
  for (int dx = -2; dx <= 2; ++dx)
    for (int dy = -2; dy <= 2; ++dy)
      for (int dz = -2; dz <= 2; ++dz) {
        const int x = idx[0] + dx, y = idx[1] + dy, z = idx[2] + dz;
        if (x < 0 || y < 0 || z < 0 || x >= R || y >= R || z >= R) continue;
        const int32_t s = owner[(size_t(x) * R + y) * R + z];
        if (s < 0) continue;
        const double d = surfaceDistance(r.surfaces[s].surface, p);
        if (d < best_distance) best_distance = d, best = s;
      }
  return best;
}

// SIGINT / SIGTERM / SIGHUP while the folder is being written. Their default action would
// kill the process between two files and leave the temporary folder behind, so for the
// length of the write they only set a flag; the writer looks at it between steps, and when
// it is set removes the temporary folder, puts the previous dispositions back and raises the
// signal again: the process then ends as the signal says (exit 128 + signal, the older
// OUTDIR untouched), or, under a caller with its own handler (Python), that handler runs and
// the write fails. The delay is at most one step (one file, or the previews). A signal that
// was being ignored (nohup, a background job) stays ignored.
volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" void rememberStopSignal(int signal_number) { g_stop_signal = signal_number; }

// Writers in several threads share one set of handlers: the first installs them, the last
// puts the previous ones back (under the mutex, which the handler itself never takes).
class DeferStopSignals {
 public:
  DeferStopSignals() {
    std::lock_guard<std::mutex> lock(mutex());
    if (state().depth++ > 0) return;
    g_stop_signal = 0;
    State& st = state();
    for (size_t i = 0; i < kCount; ++i) {
      struct sigaction action {};
      action.sa_handler = rememberStopSignal;
      sigemptyset(&action.sa_mask);
      action.sa_flags = SA_RESTART;  // file writes in progress carry on rather than fail with EINTR
      st.installed[i] = sigaction(kSignals[i], nullptr, &st.previous[i]) == 0 &&
                        st.previous[i].sa_handler != SIG_IGN && sigaction(kSignals[i], &action, nullptr) == 0;
    }
  }
  ~DeferStopSignals() {
    int pending = 0;
    {
      std::lock_guard<std::mutex> lock(mutex());
      if (--state().depth > 0) return;
      restore();
      pending = g_stop_signal;
      g_stop_signal = 0;
    }
    if (pending) std::raise(pending);  // one that came after the last check
  }
  DeferStopSignals(const DeferStopSignals&) = delete;
  DeferStopSignals& operator=(const DeferStopSignals&) = delete;

  // When a stop signal came: removes `temp`, delivers the signal as the caller had it, and
  // (if that did not end the process) throws.
  void stopIfSignalled(const fs::path& temp, const std::string& dir) {
    const int signal_number = g_stop_signal;
    if (!signal_number) return;
    std::error_code ec;
    fs::remove_all(temp, ec);
    {
      std::lock_guard<std::mutex> lock(mutex());
      restore();
      g_stop_signal = 0;
    }
    std::raise(signal_number);
    throw Error(dir + ": interrupted by signal " + std::to_string(signal_number) +
                " while writing; the older output (if any) is untouched");
  }

 private:
  static constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};
  static constexpr size_t kCount = sizeof kSignals / sizeof kSignals[0];
  struct State {
    int depth = 0;
    struct sigaction previous[kCount] {};
    bool installed[kCount] = {};
  };
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  static State& state() {
    static State s;
    return s;
  }
  static void restore() {  // with the mutex held
    State& st = state();
    for (size_t i = 0; i < kCount; ++i)
      if (st.installed[i]) sigaction(kSignals[i], &st.previous[i], nullptr), st.installed[i] = false;
  }
};

// Temporary folders beside OUTDIR (OUTDIR.partial-PID, OUTDIR.partial-old-PID) of runs that no
// longer exist (SIGKILL, a crash, power loss): removed, so they do not pile up. Only folders
// with exactly these names (the writer's own) are touched; a live process's is left alone (two
// runs may write the same OUTDIR; the last rename wins). Best effort: a failure here must not
// cost the new result.
void removeStaleTemporaries(const fs::path& parent, const std::string& name) {
  try {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(parent, ec)) {
      const std::string f = entry.path().filename().string();
      for (const std::string tag : {".partial-", ".partial-old-"}) {
        const std::string prefix = name + tag;
        if (f.size() <= prefix.size() || f.compare(0, prefix.size(), prefix) != 0) continue;
        const std::string digits = f.substr(prefix.size());
        if (digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
        if (!entry.is_directory(ec) || entry.is_symlink(ec)) continue;
        const pid_t pid = pid_t(std::stol(digits));
        if (pid > 0 && ::kill(pid, 0) != 0 && errno == ESRCH) fs::remove_all(entry.path(), ec);
      }
    }
  } catch (const fs::filesystem_error&) {
  }
}

// Puts the finished `temp` at `final_path`. With an older folder there, the two are swapped
// in one step (renameat2 RENAME_EXCHANGE), so at every instant OUTDIR is either the old
// complete result or the new one, even under SIGKILL; the old one, now under the temporary
// name, is then removed. Filesystems without the exchange get old -> OUTDIR.partial-old-PID,
// temp -> OUTDIR: a moment without OUTDIR, but never a half-written one.
void moveIntoPlace(const fs::path& temp, const fs::path& final_path) {
  std::error_code ec;
  const bool old_exists = fs::exists(fs::symlink_status(final_path, ec));
  if (old_exists) {
#ifdef RENAME_EXCHANGE
    if (::renameat2(AT_FDCWD, temp.c_str(), AT_FDCWD, final_path.c_str(), RENAME_EXCHANGE) == 0) {
      fs::remove_all(temp, ec);
      return;
    }
    if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP)
      throw Error(final_path.string() + ": cannot move the finished output into place: " + std::strerror(errno));
#endif
    const fs::path old = final_path.parent_path() / (final_path.filename().string() + ".partial-old-" + std::to_string(::getpid()));
    fs::remove_all(old, ec);
    fs::rename(final_path, old, ec);
    if (ec) throw Error(final_path.string() + ": cannot replace the old output folder: " + ec.message());
    fs::rename(temp, final_path, ec);
    if (ec) {
      std::error_code back;
      fs::rename(old, final_path, back);  // keep the older result rather than none
      throw Error(final_path.string() + ": cannot move the finished output into place: " + ec.message());
    }
    fs::remove_all(old, ec);
    return;
  }
  fs::rename(temp, final_path, ec);
  if (ec) throw Error(final_path.string() + ": cannot move the finished output into place: " + ec.message());
}

}  // namespace

eval::EvaluationLayout reconstructionLayout(const Reconstruction& r, const UdfGrid& udf, const CanonicalFrame& f,
                                            uint64_t seed) {
  const double h = gridSpacing(udf.resolution);
  eval::EvaluationLayout layout;
  auto user = [&](const Vec3d& p) -> Vec3f { return f.toUser(p).cast<float>(); };
  for (const auto& v : r.vertices) layout.vertices.push_back(user(v.position));
  std::mt19937 rng(uint32_t(seed) + 17u);
  for (const auto& c : r.curves) {
    layout.curves.emplace_back();
    for (const auto& p : sampleCurve(c.curve, kCurveDensity, rng)) layout.curves.back().push_back(user(p));
  }
  std::vector<std::vector<const Curve*>> surface_curves(r.surfaces.size());
  for (const auto& c : r.curves)
    for (int s : c.surfaces) surface_curves[s].push_back(&c.curve);
  for (size_t s = 0; s < r.surfaces.size(); ++s) {
    const FitPoints support = projectedPoints(udf, r.surfaces[s].nodes, 0.25 * h);
    layout.surfaces.emplace_back();
    for (const auto& p : sampleTrimmedSurface(r.surfaces[s].surface, support.points, surface_curves[s], h,
                                              kSurfaceDensity, seed * 7919 + s))
      layout.surfaces.back().push_back(user(p));
  }
  for (size_t c = 0; c < r.curves.size(); ++c) {
    for (int s : r.curves[c].surfaces) layout.fe.push_back({s, int(c)});
    for (int v : r.curves[c].vertices) layout.ev.push_back({int(c), v});
  }
  std::sort(layout.fe.begin(), layout.fe.end());
  std::sort(layout.ev.begin(), layout.ev.end());
  return layout;
}

nlohmann::json reconstructionJson(const Reconstruction& r, const ReconstructionInfo& info, const SolidResult* solid) {
  const CanonicalFrame& f = info.frame;
  nlohmann::json j;
  j["input"] = info.input;
  j["input_kind"] = info.input_kind;
  if (!info.device.empty()) j["device"] = {{"name", info.device}, {"memory_peak_bytes", info.device_memory_peak}};
  j["boundary"] = info.boundary;
  if (!info.boundary_candidates.empty()) {
    nlohmann::json candidates = nlohmann::json::array();
    for (const auto& c : info.boundary_candidates)
      candidates.push_back({{"boundary", c.boundary},
                            {"fit_error", info.frame.lengthToUser(c.fit_error)},
                            {"surfaces", c.surfaces},
                            {"kept", c.boundary == info.boundary}});
    j["boundary_candidates"] = candidates;
  }
  j["frame"] = {{"center", vec(f.center)}, {"scale", f.scale}, {"source", info.frame_source},
                {"rule", "canonical = (user - center) * scale; every value here is in user units"}};
  j["normals"] = {{"source", info.normals}};
  if (info.normals == "estimated") {
    const normals::NormalEstimate& e = info.normal_estimate;
    j["normals"].update({{"neighbours", e.neighbours},
                         {"spacing", f.lengthToUser(e.spacing)},
                         {"oriented_by_outside", e.oriented_by_outside},
                         {"oriented_by_wall", e.oriented_by_wall},
                         {"oriented_by_neighbours", e.oriented_by_neighbours},
                         {"encloses_volume", e.encloses_volume},
                         {"seconds", e.seconds}});
  }
  j["noise_estimate"] = f.lengthToUser(r.noise);
  j["seed"] = info.seed;
  j["cells"] = {{"total", r.cells},          {"surface", r.surface_cells}, {"curve", r.curve_cells},
                {"vertex", r.vertex_cells},  {"unfit", r.unfit_cells},     {"ransac_split", r.ransac_cells}};
  j["merged_surfaces"] = r.merged_surfaces;
  j["residue_surfaces"] = r.residue_surfaces;
  j["residue_points"] = r.residue_points;
  j["simpler_types"] = r.simpler_types;
  j["snapped_axes"] = r.snapped_axes;
  std::vector<std::vector<int>> fe(r.surfaces.size()), fv(r.surfaces.size());
  for (size_t c = 0; c < r.curves.size(); ++c)
    for (int s : r.curves[c].surfaces) fe[s].push_back(int(c));
  for (size_t v = 0; v < r.vertices.size(); ++v)
    for (int s : r.vertices[v].surfaces) fv[s].push_back(int(v));
  auto& surfaces = j["surfaces"] = nlohmann::json::array();
  for (size_t s = 0; s < r.surfaces.size(); ++s) {
    nlohmann::json sj = surfaceJson(r.surfaces[s], f);
    sj["index"] = s;
    sj["curves"] = fe[s];
    sj["vertices"] = fv[s];
    surfaces.push_back(std::move(sj));
  }
  auto& curves = j["curves"] = nlohmann::json::array();
  for (size_t c = 0; c < r.curves.size(); ++c) {
    nlohmann::json cj = curveJson(r.curves[c], f);
    cj["index"] = c;
    curves.push_back(std::move(cj));
  }
  auto& vertices = j["vertices"] = nlohmann::json::array();
  for (size_t v = 0; v < r.vertices.size(); ++v)
    vertices.push_back({{"index", v},
                        {"position", vec(f.toUser(r.vertices[v].position))},
                        {"curves", r.vertices[v].curves},
                        {"surfaces", r.vertices[v].surfaces}});
  auto& ff = j["ff"] = nlohmann::json::array();
  for (const auto& [a, b] : r.ff) ff.push_back({a, b});
  size_t fe_count = 0, ev_count = 0;
  for (const auto& c : r.curves) fe_count += c.surfaces.size(), ev_count += c.vertices.size();
  j["counts"] = {{"surfaces", r.surfaces.size()}, {"curves", r.curves.size()}, {"vertices", r.vertices.size()},
                 {"ff", r.ff.size()},             {"fe", fe_count},          {"ev", ev_count}};
  auto& times = j["times"] = nlohmann::json::array();
  for (const auto& t : info.times) times.push_back({{"stage", t.stage}, {"seconds", t.seconds}});
  for (const auto& t : r.times) times.push_back({{"stage", t.stage}, {"seconds", t.seconds}});
  if (solid) {
    const double scale3 = f.scale * f.scale * f.scale;
    j["brep"] = {{"valid", solid->valid},
                 {"closed", solid->closed},
                 {"is_solid", solid->is_solid},
                 {"solids", solid->solids},
                 {"reaches_box", solid->reaches_box},
                 {"volume", solid->volume / scale3},
                 {"points_on_faces", solid->points_on_faces},
                 {"faces", solid->faces},
                 {"edges", solid->edges},
                 {"vertices", solid->vertices},
                 {"construction", solid->construction},
                 {"whole_faces", solid->whole_faces},
                 {"cells", solid->cells},
                 {"inside_cells", solid->inside_cells},
                 {"snapped_surfaces", solid->snapped},
                 {"unified", solid->unified},
                 {"merged_surfaces", solid->merged_surfaces},
                 {"status", solid->status},
                 {"seconds", solid->seconds}};
    // Where the solid's seconds went (a retry's stages follow the first try's).
    auto& steps = j["brep"]["stage_seconds"] = nlohmann::json::array();
    for (const auto& [name, seconds] : solid->stage_seconds) steps.push_back({{"stage", name}, {"seconds", seconds}});
    times.push_back({{"stage", "solid"}, {"seconds", solid->seconds}});
  }
  j["finished"] = true;
  return j;
}

void writeReconstruction(const std::string& dir, const Reconstruction& r, const UdfGrid& udf, const PointCloud& points,
                         const ReconstructionInfo& info, const SolidResult* solid,
                         const std::function<void(const std::string& tmp_dir)>& write_extra) {
  const CanonicalFrame& f = info.frame;
  fs::path final_path = fs::path(dir).lexically_normal();
  // "-o out/" names the folder out: without this its filename is empty, the temporary folder
  // lands inside the old output and the swap cannot work.
  while (!final_path.has_filename() && final_path.has_parent_path() && final_path.parent_path() != final_path)
    final_path = final_path.parent_path();
  const fs::path parent = final_path.has_parent_path() ? final_path.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw Error(parent.string() + ": cannot create the output folder's parent: " + ec.message());
  const fs::path temp = parent / (final_path.filename().string() + ".partial-" + std::to_string(::getpid()));
  DeferStopSignals stop_signals;  // before the temporary folder exists
  fs::remove_all(temp, ec);
  removeStaleTemporaries(parent, final_path.filename().string());
  const auto checkpoint = [&] { stop_signals.stopIfSignalled(temp, dir); };
  try {
    fs::create_directories(temp, ec);
    if (ec) throw Error(temp.string() + ": cannot create: " + ec.message());
    const bool from_brep = info.layout == LayoutSource::Brep && solid && solid->valid;
    if (info.layout == LayoutSource::Brep && !from_brep)
      throw Error(dir + ": --layout brep needs a valid solid, and none was built" +
                  (solid ? " (" + solid->status + ")" : std::string(" (--no-solid)")));
    eval::writeEvaluationLayout(temp.string(), from_brep ? brepLayout(*solid, f, info.seed)
                                                         : reconstructionLayout(r, udf, f, info.seed));
    checkpoint();

    io::PlyPoints segmentation;
    const auto owner = ownerGrid(r, udf.nodeCount());
    auto& index = segmentation.int_props["primitive_index"];
    for (size_t i = 0; i < points.size(); ++i) {
      const Vec3d p = points.points[i].cast<double>();
      segmentation.points.push_back(f.toUser(p).cast<float>());
      index.push_back(segmentPoint(r, owner, udf.resolution, p));
    }
    if (points.hasNormals()) segmentation.normals = points.normals;
    io::writePlyPoints((temp / "segmentation.ply").string(), segmentation);
    checkpoint();

    // Developers' view of which surface owns each node (64 MB at 256^3, so not by default).
    if (const char* debug = std::getenv("NVD_WRITE_OWNER_GRID"); debug && std::string(debug) == "1") {
      const size_t R = size_t(udf.resolution);
      io::writeNpy((temp / "owner.npy").string(), {R, R, R}, owner.data());
    }

    if (solid && !solid->shape.IsNull()) {
      writeStep((temp / "model.step").string(), solid->shape, f);
      checkpoint();
      writeBRepMeshPly((temp / "model_mesh.ply").string(), solid->shape, f, solid->face_surfaces);
      checkpoint();
    }

    io::OutputFile json((temp / "model.json").string());
    nlohmann::json model = reconstructionJson(r, info, solid);
    model["layout"] = from_brep ? "brep" : "cells";
    json.text(model.dump(1));
    json.text("\n");
    json.close();

    checkpoint();
    if (write_extra) write_extra(temp.string());
    checkpoint();

    moveIntoPlace(temp, final_path);
  } catch (...) {
    fs::remove_all(temp, ec);
    throw;
  }
}

}  // namespace nvd::fit
