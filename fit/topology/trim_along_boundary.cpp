#include "fit/topology/trim_along_boundary.h"

#include <cmath>

namespace nvd::fit {

namespace {

Curve subPolyline(const Curve& c, int begin, int end) {  // samples [begin, end]
  Curve out = c;
  out.samples.assign(c.samples.begin() + begin, c.samples.begin() + end + 1);
  out.first = 0;
  out.last = double(end - begin);
  return out;
}

}  // namespace

namespace {

// Turns runs of 0 shorter than max_gap that lie between two 1s into 1s (cyclic when
// `periodic`).
void bridgeGaps(std::vector<char>& on, int max_gap, bool periodic) {
  const int n = int(on.size());
  int count = 0;
  for (char c : on) count += c;
  if (count == 0 || count == n) return;
  int start = 0;
  if (periodic)
    while (!on[start]) ++start;  // begin on a 1 so every gap is bounded on both sides
  std::vector<char> out = on;
  int gap_begin = -1;
  for (int s = 0; s < n + (periodic ? 1 : 0); ++s) {
    const int i = periodic ? (start + s) % n : s;
    if (!on[i] && gap_begin < 0) gap_begin = s;
    if (on[i] && gap_begin >= 0) {
      const bool bounded = periodic || gap_begin > 0;
      if (bounded && s - gap_begin <= max_gap)
        for (int g = gap_begin; g < s; ++g) out[periodic ? (start + g) % n : g] = 1;
      gap_begin = -1;
    }
  }
  on.swap(out);
}

}  // namespace

std::vector<Curve> trimAlongBoundary(const Curve& c, const KdTree& boundary, double reach, double step,
                                     double min_length, double bridge) {
  std::vector<Curve> out;
  if (boundary.empty()) return out;
  const float reach2 = float(reach * reach);
  auto near = [&](const Vec3d& p) { return boundary.nearest(p.cast<float>()).first <= reach2; };

  if (c.type == CurveType::Other) {
    const int n = int(c.samples.size());
    std::vector<char> on_sample(n);
    for (int i = 0; i < n; ++i) on_sample[i] = near(c.samples[i]);
    bridgeGaps(on_sample, int(bridge / std::max(step, 1e-12)), false);
    int begin = -1;
    for (int i = 0; i <= n; ++i) {
      const bool on = i < n && on_sample[i];
      if (on && begin < 0) begin = i;
      if (!on && begin >= 0) {
        Curve piece = subPolyline(c, begin, i - 1);
        if (piece.samples.size() >= 2 && curveLength(piece) >= min_length) out.push_back(std::move(piece));
        begin = -1;
      }
    }
    return out;
  }

  const bool periodic = c.type != CurveType::Line;
  const double a = periodic ? 0.0 : c.first, b = periodic ? 2 * M_PI : c.last;
  const double speed = periodic ? std::max(c.radius, 1e-9) : 1.0;  // |dC/dt| (ellipse: at most)
  const int n = int(std::min(4e7, std::max(8.0, std::ceil((b - a) * speed / step))));
  const double dt = (b - a) / n;
  std::vector<char> on(n);
  int on_count = 0;
  // A near-degenerate intersection can be a conic of huge radius: most of it lies far
  // outside the grid cube, where no boundary point can be, so only samples inside it are
  // looked up.
  for (int i = 0; i < n; ++i) {
    const Vec3d p = curvePoint(c, a + (i + 0.5) * dt);
    on[i] = p.cwiseAbs().maxCoeff() <= 1.5 && near(p);
  }
  bridgeGaps(on, int(bridge / (dt * speed)), periodic);
  for (char x : on) on_count += x;
  if (on_count == 0) return out;
  if (periodic && on_count == n) {
    Curve closed = c;
    closed.first = 0;
    closed.last = 2 * M_PI;
    out.push_back(closed);
    return out;
  }
  // Start scanning at an "off" sample so that a run across t = 0 is one run.
  int start = 0;
  if (periodic)
    while (on[start]) ++start;
  int run_begin = -1;
  for (int s = 0; s <= n; ++s) {
    const int i = start + s;  // unwrapped index
    const bool here = s < n && on[i % n];
    if (here && run_begin < 0) run_begin = i;
    if (!here && run_begin >= 0) {
      Curve piece = c;
      piece.first = a + run_begin * dt;
      piece.last = a + i * dt;
      if (curveLength(piece) >= min_length) out.push_back(piece);
      run_begin = -1;
    }
  }
  return out;
}

}  // namespace nvd::fit
