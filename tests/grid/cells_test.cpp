#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "grid/analytic_shapes.h"
#include "grid/boundary.h"
#include "grid/cells.h"
#include "grid/hole_filling.h"
#include "grid/udf.h"
#include "tests/support/gpu_test.h"

using namespace nvd;
using namespace nvd::grid;

namespace {

class GridCells : public nvd::testing::GpuTest {};

// Which box face (0..5 = -x,+x,-y,+y,-z,+z) a voxel's closest surface point lies on, by the
// face it is nearest to.
int faceOf(const AnalyticShape& box, const Vec3d& x) {
  const Vec3d q = box.closestPoint(x), h = box.halfExtent();
  int best = 0;
  double best_gap = 1e9;
  for (int a = 0; a < 3; ++a)
    for (int s = 0; s < 2; ++s) {
      const double gap = std::abs(q[a] - (s ? h[a] : -h[a]));
      if (gap < best_gap) { best_gap = gap; best = 2 * a + s; }
    }
  return best;
}

}  // namespace

TEST_F(GridCells, HoleFillingMatchesReference) {
  const auto box = AnalyticShape::make(ShapeKind::Box);
  const int R = 48;
  const UdfGrid udf = computeMeshUdf(context(), box.boxMesh(), R);
  // A sparse random boundary so that votes go both ways.
  BoundaryMask noisy(R, 1, 0);
  uint32_t state = 12345;
  for (auto& m : noisy.data) {
    state = state * 1664525u + 1013904223u;
    m = (state >> 24) < 100 ? 1 : 0;
  }
  const BoundaryMask marked = markBandAndBorder(udf, noisy);
  const BoundaryMask gpu_mask = fillHolesAlongRays(context(), udf, marked);
  const BoundaryMask cpu_mask = fillHolesAlongRaysReference(udf, marked);
  size_t differ = 0, added = 0;
  for (size_t v = 0; v < gpu_mask.data.size(); ++v) {
    differ += (gpu_mask.data[v] != 0) != (cpu_mask.data[v] != 0);
    added += cpu_mask.data[v] && !marked.data[v];
    EXPECT_TRUE(!marked.data[v] || gpu_mask.data[v]) << "hole filling only adds boundary";
  }
  EXPECT_GT(added, 100u);
  EXPECT_EQ(differ, 0u);
}

// The distance and direction grids bind as 32-bit texels, so hole filling runs on a grid past
// maxStorageBufferRange (R = 323 on lavapipe). The field is a plane's near the grid's far end,
// so the rays reach the voxels past the 32-bit binding's end.
TEST_F(GridCells, HoleFillingBeyondTheStorageBufferRange) {
  const int R = resolutionPastStorageRange();
  if (R == 0) GTEST_SKIP() << "this device's limits leave no grid between the two ranges";
  const double plane = gridNodeCoordinate(R - 8, R) + 0.3 * gridSpacing(R);
  UdfGrid udf(R, 4);
  BoundaryMask noisy(R, 1, 0);
  uint32_t state = 777;
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < R; ++j)
      for (int k = 0; k < R; ++k) {
        const double x = gridNodeCoordinate(i, R) - plane;
        udf.at(i, j, k, 0) = float(std::abs(x));
        udf.at(i, j, k, 1) = x < 0 ? -1.f : 1.f;
        state = state * 1664525u + 1013904223u;
        noisy.at(i, j, k) = (state >> 24) < 100 ? 1 : 0;
      }
  const BoundaryMask marked = markBandAndBorder(udf, noisy, 0.07f, 0);  // no border: the last planes vote
  const BoundaryMask gpu_mask = fillHolesAlongRays(context(), udf, marked);
  const BoundaryMask cpu_mask = fillHolesAlongRaysReference(udf, marked);
  const size_t past_the_range = context().info().max_storage_buffer_range / 4;
  size_t differ = 0, added_past = 0;
  for (size_t v = 0; v < gpu_mask.data.size(); ++v) {
    differ += (gpu_mask.data[v] != 0) != (cpu_mask.data[v] != 0);
    if (v >= past_the_range) added_past += gpu_mask.data[v] && !marked.data[v];
  }
  EXPECT_EQ(differ, 0u);
  EXPECT_GT(added_past, 0u) << "voxels past a 32-bit storage binding's end must take part";
}

// A clean box: the analytic boundary must give 6 face cells (plus, possibly, tiny wedge
// cells) and link exactly the 12 face pairs that share an edge.
TEST_F(GridCells, AnalyticBoundaryOnCleanBox) {
  const auto box = AnalyticShape::make(ShapeKind::Box);
  const int R = 96;
  const UdfGrid udf = computeMeshUdf(context(), box.boxMesh(), R);
  const BoundaryMask boundary = analyticBoundary(udf);
  const CellsResult cells = extractCells(context(), udf, boundary);
  // Map every big cell to the face its voxels lie on; each face exactly one big cell.
  const int K = int(cells.graph.cell_voxels.size());
  std::vector<std::vector<int64_t>> votes(K, std::vector<int64_t>(6, 0));
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < R; ++j)
      for (int k = 0; k < R; ++k) {
        const int l = cells.labels.at(i, j, k);
        if (l >= 0) ++votes[l][faceOf(box, udf.position(i, j, k))];
      }
  std::vector<int> face_of_cell(K, -1);
  std::set<int> faces_seen;
  int face_cells = 0;
  for (int c = 0; c < K; ++c) {
    int64_t total = 0, best = 0;
    int face = 0;
    for (int f = 0; f < 6; ++f) {
      total += votes[c][f];
      if (votes[c][f] > best) { best = votes[c][f]; face = f; }
    }
    EXPECT_GE(double(best), 0.99 * double(total)) << "cell " << c << " mixes faces";
    if (total < 1000) continue;  // wedge/corner remnants
    ++face_cells;
    face_of_cell[c] = face;
    EXPECT_TRUE(faces_seen.insert(face).second) << "face " << face << " split into several cells";
  }
  EXPECT_EQ(face_cells, 6);
  std::set<std::pair<int, int>> linked;
  for (const auto& e : cells.graph.edges) {
    const int fa = face_of_cell[e.a], fb = face_of_cell[e.b];
    if (fa < 0 || fb < 0) continue;
    EXPECT_NE(fa / 2, fb / 2) << "opposite faces " << fa << " and " << fb << " are linked";
    linked.insert({std::min(fa, fb), std::max(fa, fb)});
  }
  EXPECT_EQ(linked.size(), 12u) << "every pair of faces sharing an edge is linked";
}

TEST_F(GridCells, CellGraphDropsTinyCellsAndCountsContacts) {
  // Two slabs separated by a one-voxel boundary layer, plus a 3-voxel speck.
  const int R = 12;
  UdfGrid udf(R, 4, 0.f);  // d = 0 everywhere: all band
  LabelGrid labels(R, 1, -1);
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < R; ++j)
      for (int k = 0; k < R; ++k) {
        if (k < 5) labels.at(i, j, k) = 0;
        if (k > 5) labels.at(i, j, k) = 1;
      }
  labels.at(0, 0, 0) = 2;
  labels.at(0, 0, 1) = 2;
  labels.at(0, 1, 0) = 2;
  CellGraph g = buildCellGraph(udf, labels, 3);
  ASSERT_EQ(g.cell_voxels.size(), 2u);
  ASSERT_EQ(g.dropped.size(), 1u);
  EXPECT_EQ(g.dropped[0].original_id, 2);
  EXPECT_EQ(g.dropped[0].voxels, 3);
  EXPECT_EQ(labels.at(0, 0, 0), -1);
  ASSERT_EQ(g.edges.size(), 1u);
  // The k = 5 layer goes to cell 0 (smaller id wins ties); contacts are the 26-neighbour
  // pairs between layer k = 5 and k = 6: each of the 12x12 voxels has up to 9 partners.
  const int64_t per_row = 12 + 2 * 11;  // along one axis: 3 partners inside, 2 at the ends
  EXPECT_EQ(g.edges[0].contacts, per_row * per_row);
}
