// GPU UDF: counting-sort binning, kNN tangent disks, jump-flooded cell seeds, per-node scan.
// See grid/udf.h for the definitions and shaders/udf_*.comp for the passes.
#include "grid/udf.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "grid/gpu_util.h"

namespace nvd::grid {

// Cells of about 0.047 (6 nodes at R = 256) and at least 4 nodes, but never over 0.065 nor
// 8 nodes, unless the caller fixes the size. Small cells multiply the per-cell passes (the
// jump flood, and candidate lists whose radius d_c + 2h + r_max hardly shrinks with the cell:
// at R = 96 cells of 1 node made the UDF 15x slower than 3), large ones lengthen every node's
// candidate list, and far nodes keep a seed distance that can exceed the exact one by up to a
// cell diagonal, so the size is capped in canonical units too. Measured on
// lavapipe with `nvd-bench udf --cell-nodes C` (box, sphere, cylinder, 10k points): best at
// C = 3-4 for R = 96, 4-5 for 128, 6 for 256 (2.9 s against 5.2 s with the former 0.03 cells).
int defaultUdfCellNodes(int resolution) {
  const double spacing = gridSpacing(resolution);
  const int preferred = std::max(4, int(std::lround(0.047 / spacing)));
  const int largest = std::max(1, int(std::floor(0.065 / spacing)));
  return std::min({preferred, largest, 8});
}

namespace {

using gpu::Access;

struct CellGrid {
  int cells = 0;
  int cell_nodes = 0;
  float cell_size = 0.f;
  float spacing = 0.f;
};

CellGrid cellGrid(int resolution, int cell_nodes) {
  CellGrid g;
  if (cell_nodes <= 0) cell_nodes = defaultUdfCellNodes(resolution);
  g.cell_nodes = std::max(1, cell_nodes);
  g.cells = (resolution - 1) / g.cell_nodes + 1;
  g.spacing = float(gridSpacing(resolution));
  g.cell_size = float(g.cell_nodes) * g.spacing;
  return g;
}

void checkResolution(int resolution) {
  if (resolution < 2 || resolution > 1024)
    throw Error("udf: resolution " + std::to_string(resolution) + " is outside 2..1024");
}

// The R^3 x 16-byte grid is downloaded into host memory; on a CPU device its device copy is
// host memory too. Refuse before allocating what the host does not have (an OOM kill else).
void checkUdfHostMemory(const gpu::Context& ctx, int resolution, int grids = 1) {
  const uint64_t grid = uint64_t(grids) * resolution * resolution * resolution * 16;
  const bool cpu = ctx.info().type == "cpu";
  const uint64_t need = cpu ? 2 * grid : grid;
  const uint64_t avail = gpu::hostMemoryAvailable();
  if (avail && need > avail)
    throw Error("host memory: the " + std::to_string(resolution) + "^3 UDF needs " + gpu::formatBytes(need) +
                (grids > 1 ? " for " + std::to_string(grids) + " grids" : "") +
                (cpu ? " (" + gpu::formatBytes(grid) + " on the host + " + gpu::formatBytes(grid) + " on " +
                           ctx.info().name + ", a CPU device)"
                     : "") +
                ", over the " + gpu::formatBytes(avail) + " available (" + gpu::hostMemoryLimitName() +
                "); use a lower --resolution");
}

// Primitives of one kind sorted into cells: offsets (cells^3 + 1) and entries.
struct Binned {
  const gpu::Buffer* offsets = nullptr;
  const gpu::Buffer* entries = nullptr;
  uint32_t entry_count = 0;
};

Binned binPrimitives(gpu::Context& ctx, gpu::Arena& arena, const gpu::Buffer& prims, uint32_t count, int kind,
                     const CellGrid& cg) {
  const uint64_t cells = uint64_t(cg.cells) * cg.cells * cg.cells;
  const gpu::Buffer& counts = arena.allocate(checkedBindingBytes(ctx, cells, 4, "udf cell grid"));
  const gpu::Buffer& cursor = arena.allocate(cells * 4);
  Binned b;
  b.offsets = &arena.allocate((cells + 1) * 4);
  struct Push {
    uint32_t primitives;
    int32_t cells;
    float cell_size;
  } push{count, cg.cells, cg.cell_size};
  gpu::Recorder rec(ctx);
  rec.fill(counts, 0);
  rec.fill(cursor, 0);
  dispatchLinear(rec, storagePipeline(ctx, "udf_bin_count", {kWorkgroupSize, uint32_t(kind)}, 2, sizeof push),
                 {{prims, Access::Read}, {counts, Access::ReadWrite}}, &push, sizeof push, count, "udf_bin_count");
  recordExclusiveScan(ctx, rec, arena, counts, *b.offsets, uint32_t(cells));
  submitAndReport(rec, ctx);
  gpu::download(ctx, *b.offsets, &b.entry_count, 4, cells * 4);
  b.entries = &arena.allocate(checkedBindingBytes(ctx, b.entry_count, 4, "udf cell entries"));
  dispatchLinear(rec, storagePipeline(ctx, "udf_bin_fill", {kWorkgroupSize, uint32_t(kind)}, 4, sizeof push),
                 {{prims, Access::Read}, {*b.offsets, Access::Read}, {cursor, Access::ReadWrite},
                  {*b.entries, Access::Write}},
                 &push, sizeof push, count, "udf_bin_fill");
  submitAndReport(rec, ctx);
  return b;
}

std::vector<float> packPointsAsDisks(const PointCloud& cloud) {
  std::vector<float> v(cloud.size() * 8, 0.f);
  for (size_t i = 0; i < cloud.size(); ++i)
    for (int a = 0; a < 3; ++a) v[8 * i + a] = cloud.points[i][a];
  return v;
}

void checkFinite(const std::vector<Vec3f>& points, const char* what) {
  for (const auto& p : points)
    if (!p.allFinite()) throw Error(std::string("udf: the ") + what + " has a non-finite coordinate");
}

// The checks of every point UDF, then the points on the device in the disk layout.
const gpu::Buffer& uploadPointCentres(gpu::Context& ctx, gpu::Arena& arena, const PointCloud& cloud) {
  if (cloud.size() == 0) throw Error("udf: the point cloud is empty");
  checkFinite(cloud.points, "point cloud");
  const auto packed = packPointsAsDisks(cloud);
  const gpu::Buffer& centres = arena.allocate(checkedBindingBytes(
      ctx, cloud.size(), 32,
      "udf: the point cloud of " + std::to_string(cloud.size()) + " points (at most " +
          std::to_string(ctx.info().max_storage_buffer_range / 32) + " on this device)"));
  gpu::upload(ctx, centres, packed.data(), packed.size() * 4);
  return centres;
}

// Runs the kNN disk pass; returns the disk buffer (2 vec4 per point). With pca_disks, also
// the same disks with PCA normals from the same neighbours, in *pca_disks.
const gpu::Buffer& pointDisksOnDevice(gpu::Context& ctx, gpu::Arena& arena, const PointCloud& cloud,
                                      const CellGrid& cg, const UdfOptions& o, const gpu::Buffer& centres,
                                      const gpu::Buffer** pca_disks = nullptr) {
  const uint32_t n = uint32_t(cloud.size());
  Binned centre_bins = binPrimitives(ctx, arena, centres, n, 0, cg);
  const bool with_normals = o.use_input_normals && cloud.hasNormals();
  const bool paired = pca_disks != nullptr;
  const gpu::Buffer& normals = arena.allocate(with_normals ? uint64_t(n) * 16 : 16);
  if (with_normals) {
    std::vector<float> nv(size_t(n) * 4, 0.f);
    for (size_t i = 0; i < n; ++i)
      for (int a = 0; a < 3; ++a) nv[4 * i + a] = cloud.normals[i][a];
    gpu::upload(ctx, normals, nv.data(), nv.size() * 4);
  }
  const gpu::Buffer& disks = arena.allocate(uint64_t(n) * 32);
  const gpu::Buffer& second = arena.allocate(paired ? uint64_t(n) * 32 : 16);
  const int k = std::clamp(o.neighbours, 1, 32);
  struct Push {
    uint32_t count;
    int32_t cells;
    float cell_size;
    float radius_scale;
    int32_t max_ring;
  } push{n, cg.cells, cg.cell_size, o.disk_radius_scale, std::min(cg.cells, 8)};
  gpu::Recorder rec(ctx);
  if (!with_normals) rec.fill(normals, 0);
  dispatchLinear(rec,
                 storagePipeline(ctx, "udf_point_frames",
                                 {kWorkgroupSize, uint32_t(k), with_normals ? 1u : 0u, paired ? 1u : 0u}, 6, sizeof push),
                 {{centres, Access::Read}, {*centre_bins.offsets, Access::Read}, {*centre_bins.entries, Access::Read},
                  {normals, Access::Read}, {disks, Access::Write}, {second, Access::Write}},
                 &push, sizeof push, n, "udf_point_frames");
  submitAndReport(rec, ctx);
  if (paired) *pca_disks = &second;
  return disks;
}

// Seeds, then every node in slabs of x-slices. With second_disks (the same disks with other
// normals), *second gets their grid from the same pass (udf_nodes.comp, `paired`).
UdfGrid evaluateNodes(gpu::Context& ctx, gpu::Arena& arena, const gpu::Buffer& prims, uint32_t count, int kind,
                      const CellGrid& cg, int resolution, float band, float blend_end, float exact_limit,
                      float max_radius, const gpu::Buffer* second_disks = nullptr, UdfGrid* second = nullptr) {
  const bool paired = second_disks != nullptr;
  Binned bins = binPrimitives(ctx, arena, prims, count, kind, cg);
  const uint64_t cells = uint64_t(cg.cells) * cg.cells * cg.cells;
  const gpu::Buffer* seeds[2] = {&arena.allocate(cells * 4), &arena.allocate(cells * 4)};
  struct SeedPush {
    int32_t cells;
    float cell_size;
    int32_t step;
  } sp{cg.cells, cg.cell_size, 0};
  gpu::Recorder rec(ctx);
  dispatchLinear(rec, storagePipeline(ctx, "udf_seed_init", {kWorkgroupSize, uint32_t(kind)}, 4, 8),
                 {{prims, Access::Read}, {*bins.offsets, Access::Read}, {*bins.entries, Access::Read},
                  {*seeds[0], Access::Write}},
                 &sp, 8, cells, "udf_seed_init");
  std::vector<int> steps;
  int step = 1;
  while (step * 2 < cg.cells) step *= 2;
  for (; step >= 1; step /= 2) steps.push_back(step);
  steps.push_back(1);
  const auto& jump = storagePipeline(ctx, "udf_seed_jump", {kWorkgroupSize, uint32_t(kind)}, 3, sizeof sp);
  int current = 0;
  for (int s : steps) {
    sp.step = s;
    dispatchLinear(rec, jump, {{prims, Access::Read}, {*seeds[current], Access::Read}, {*seeds[1 - current], Access::Write}},
                   &sp, sizeof sp, cells, "udf_seed_jump");
    current = 1 - current;
  }

  // Candidate lists of the near cells (count, scan, fill). If they would not fit one binding
  // the nodes fall back to scanning the cells around them (slower, same result).
  struct ListPush {
    int32_t cells;
    float cell_size, exact_limit, max_radius;
  } lp{cg.cells, cg.cell_size, exact_limit, max_radius};
  const gpu::Buffer& list_counts = arena.allocate(cells * 4);
  const gpu::Buffer& list_offsets = arena.allocate((cells + 1) * 4);
  const std::vector<gpu::Binding> list_inputs = {{prims, Access::Read}, {*bins.offsets, Access::Read},
                                                 {*bins.entries, Access::Read}, {*seeds[current], Access::Read}};
  const gpu::Buffer& dummy = arena.allocate(16);
  const gpu::Buffer& dummy_near = arena.allocate(16);
  const gpu::Buffer& near_cells = arena.allocate(cells * 4);
  {
    auto b = list_inputs;
    b.push_back({list_counts, Access::Write});
    b.push_back({dummy, Access::Write});
    b.push_back({near_cells, Access::Write});
    dispatchLinear(rec, storagePipeline(ctx, "udf_cell_lists", {kWorkgroupSize, uint32_t(kind), 0u}, 7, sizeof lp), b,
                   &lp, sizeof lp, cells, "udf_cell_lists_count");
  }
  recordExclusiveScan(ctx, rec, arena, list_counts, list_offsets, uint32_t(cells));
  submitAndReport(rec, ctx);
  uint32_t list_total = 0;
  gpu::download(ctx, list_offsets, &list_total, 4, cells * 4);
  const bool use_lists = uint64_t(list_total) * 4 <= ctx.info().max_storage_buffer_range;
  const gpu::Buffer& lists = use_lists ? arena.allocate(std::max<uint64_t>(16, uint64_t(list_total) * 4)) : dummy;
  if (use_lists) {
    auto b = list_inputs;
    b.push_back({list_offsets, Access::Read});
    b.push_back({lists, Access::Write});
    b.push_back({dummy_near, Access::Write});
    dispatchLinear(rec, storagePipeline(ctx, "udf_cell_lists", {kWorkgroupSize, uint32_t(kind), 1u}, 7, sizeof lp), b,
                   &lp, sizeof lp, cells, "udf_cell_lists_fill");
  }

  const gpu::Buffer& far_seeds = arena.allocate(checkedBindingBytes(ctx, cells, 28 * 4, "udf far-field seeds"));
  dispatchLinear(rec, storagePipeline(ctx, "udf_far_seeds", {kWorkgroupSize}, 2, 4),
                 {{*seeds[current], Access::Read}, {far_seeds, Access::Write}}, &cg.cells, 4, cells, "udf_far_seeds");

  const uint64_t R = uint64_t(resolution);
  const uint64_t slice_bytes = R * R * 16;
  const uint64_t limit = ctx.info().max_storage_buffer_range;
  const uint64_t align = std::max<uint64_t>(ctx.info().min_storage_buffer_offset_alignment, 1);
  if (slice_bytes > limit) throw Error("udf: one grid slice exceeds the device's maxStorageBufferRange");
  // Slab offsets must stay aligned: a multiple of `quantum` slices always is.
  uint64_t quantum = 1;
  while ((quantum * slice_bytes) % align != 0) ++quantum;
  uint64_t slab = std::max<uint64_t>(quantum, (limit / slice_bytes) / quantum * quantum);
  if (slab * slice_bytes > limit) throw Error("udf: no aligned slab fits the device's maxStorageBufferRange");
  slab = std::min<uint64_t>(slab, std::max<uint64_t>(quantum, (R / 4 + quantum - 1) / quantum * quantum));
  const gpu::Buffer& out = arena.allocate(R * slice_bytes, "the " + std::to_string(R) + "^3 UDF");
  const gpu::Buffer& second_out =
      arena.allocate(paired ? R * slice_bytes : 16, "the second " + std::to_string(R) + "^3 UDF");
  const gpu::Buffer& no_second_disks = arena.allocate(16);
  struct NodePush {
    int32_t resolution, first_x, count_x, cells;
    float cell_size;
    int32_t cell_nodes;
    float spacing, band, blend_end, exact_limit;
  } np{int32_t(R), 0, 0, cg.cells, cg.cell_size, cg.cell_nodes, cg.spacing, band, blend_end, exact_limit};
  // The primitives and the second disks are bound as vec4 texel buffers (udf_nodes.comp).
  checkTexelBinding(ctx, uint64_t(count) * (kind == 0 ? 2 : 3),
                    "udf: " + std::to_string(count) + (kind == 0 ? " points" : " triangles"));
  std::vector<GridBinding> bindings(11, GridBinding::Storage);
  bindings[0] = bindings[9] = GridBinding::Vec4Texels;
  const auto& nodes = gridPipeline(
      ctx, "udf_nodes", {kWorkgroupSize, uint32_t(kind), use_lists ? 1u : 0u, paired ? 1u : 0u}, bindings, sizeof np);
  for (uint64_t first = 0; first < R; first += slab) {
    const uint64_t n = std::min<uint64_t>(slab, R - first);
    np.first_x = int32_t(first);
    np.count_x = int32_t(n);
    dispatchLinear(rec, nodes,
                   {{prims, Access::Read}, {*bins.offsets, Access::Read}, {*bins.entries, Access::Read},
                    {*seeds[current], Access::Read}, {gpu::BufferRange(out, first * slice_bytes, n * slice_bytes), Access::Write},
                    {list_offsets, Access::Read}, {lists, Access::Read}, {far_seeds, Access::Read},
                    {near_cells, Access::Read}, {paired ? *second_disks : no_second_disks, Access::Read},
                    {paired ? gpu::BufferRange(second_out, first * slice_bytes, n * slice_bytes) : second_out,
                     Access::Write}},
                   &np, sizeof np, n * R * R, "udf_nodes");
  }
  submitAndReport(rec, ctx);
  UdfGrid grid(resolution, 4);
  gpu::download(ctx, out, grid.data.data(), grid.data.size() * 4);
  if (paired) {
    *second = UdfGrid(resolution, 4);
    gpu::download(ctx, second_out, second->data.data(), second->data.size() * 4);
  }
  return grid;
}

// The tangent-disk UDF of uploaded centres; with pca_normals, also the grid of the same disks
// with PCA normals, from the same pass. The radius comes from the k-th neighbour alone, so
// the two disk sets differ only in their normals.
UdfGrid tangentDiskUdf(gpu::Context& ctx, gpu::Arena& arena, const PointCloud& cloud, const CellGrid& cg,
                       int resolution, const UdfOptions& o, const gpu::Buffer& centres, UdfGrid* pca_normals) {
  const uint32_t n = uint32_t(cloud.size());
  const gpu::Buffer* pca_disks = nullptr;
  const gpu::Buffer& disks = pointDisksOnDevice(ctx, arena, cloud, cg, o, centres, pca_normals ? &pca_disks : nullptr);
  const float blend_end = std::max(o.blend_end, o.band);
  std::vector<float> raw(size_t(n) * 8);
  gpu::download(ctx, disks, raw.data(), raw.size() * 4);
  float max_radius = 0.f;
  for (size_t i = 0; i < n; ++i) max_radius = std::max(max_radius, raw[8 * i + 3]);
  return evaluateNodes(ctx, arena, disks, n, 0, cg, resolution, o.band, blend_end, std::max(o.far_field, blend_end),
                       max_radius, pca_disks, pca_normals);
}

}  // namespace

std::vector<PointDisk> computePointDisks(gpu::Context& context, const PointCloud& canonical, int resolution,
                                         const UdfOptions& options) {
  checkResolution(resolution);
  if (canonical.size() == 0) throw Error("udf: the point cloud is empty");
  checkFinite(canonical.points, "point cloud");
  const CellGrid cg = cellGrid(resolution, options.cell_nodes);
  gpu::Arena arena(context, gpu::MemoryClass::Activations);
  const auto packed = packPointsAsDisks(canonical);
  const gpu::Buffer& centres = arena.allocate(packed.size() * 4);
  gpu::upload(context, centres, packed.data(), packed.size() * 4);
  const gpu::Buffer& disks = pointDisksOnDevice(context, arena, canonical, cg, options, centres);
  std::vector<float> raw(canonical.size() * 8);
  gpu::download(context, disks, raw.data(), raw.size() * 4);
  std::vector<PointDisk> out(canonical.size());
  for (size_t i = 0; i < out.size(); ++i) {
    out[i].centre = Vec3f(raw[8 * i], raw[8 * i + 1], raw[8 * i + 2]);
    out[i].radius = raw[8 * i + 3];
    out[i].normal = Vec3f(raw[8 * i + 4], raw[8 * i + 5], raw[8 * i + 6]);
  }
  return out;
}

UdfGrid computePointUdf(gpu::Context& context, const PointCloud& canonical, int resolution, const UdfOptions& options) {
  checkResolution(resolution);
  checkUdfHostMemory(context, resolution);
  const CellGrid cg = cellGrid(resolution, options.cell_nodes);
  gpu::Arena arena(context, gpu::MemoryClass::Activations);
  const gpu::Buffer& centres = uploadPointCentres(context, arena, canonical);
  if (!options.surface_aware)  // raw nearest-point distance: exact up to far_field
    return evaluateNodes(context, arena, centres, uint32_t(canonical.size()), 0, cg, resolution, -1.f, -1.f,
                         std::max(options.far_field, options.band), 0.f);
  return tangentDiskUdf(context, arena, canonical, cg, resolution, options, centres, nullptr);
}

PointUdfPair computePointUdfPair(gpu::Context& context, const PointCloud& canonical, int resolution,
                                 const UdfOptions& options) {
  checkResolution(resolution);
  checkUdfHostMemory(context, resolution, 2);
  if (canonical.size() > 0 && (!canonical.hasNormals() || !options.surface_aware))
    throw Error("udf: the pair of UDFs needs a point cloud with normals and tangent disks");
  const CellGrid cg = cellGrid(resolution, options.cell_nodes);
  gpu::Arena arena(context, gpu::MemoryClass::Activations);
  const gpu::Buffer& centres = uploadPointCentres(context, arena, canonical);
  UdfOptions with = options;
  with.use_input_normals = true;
  PointUdfPair pair;
  pair.with_normals = tangentDiskUdf(context, arena, canonical, cg, resolution, with, centres, &pair.pca_normals);
  return pair;
}

UdfGrid computeMeshUdf(gpu::Context& context, const TriangleMesh& canonical, int resolution, const UdfOptions& options) {
  checkResolution(resolution);
  checkUdfHostMemory(context, resolution);
  if (canonical.triangles.empty()) throw Error("udf: the mesh has no triangles");
  checkFinite(canonical.vertices, "mesh");
  std::vector<float> packed(canonical.triangles.size() * 12, 0.f);
  for (size_t t = 0; t < canonical.triangles.size(); ++t)
    for (int c = 0; c < 3; ++c) {
      const int v = canonical.triangles[t][c];
      if (v < 0 || size_t(v) >= canonical.vertices.size())
        throw Error("udf: triangle " + std::to_string(t) + " has a vertex index out of range");
      for (int a = 0; a < 3; ++a) packed[12 * t + 4 * c + a] = canonical.vertices[v][a];
    }
  const CellGrid cg = cellGrid(resolution, options.cell_nodes);
  gpu::Arena arena(context, gpu::MemoryClass::Activations);
  const gpu::Buffer& tris = arena.allocate(checkedBindingBytes(context, canonical.triangles.size(), 48, "udf mesh"));
  gpu::upload(context, tris, packed.data(), packed.size() * 4);
  return evaluateNodes(context, arena, tris, uint32_t(canonical.triangles.size()), 1, cg, resolution, -1.f, -1.f,
                       options.far_field, 0.f);
}

}  // namespace nvd::grid
