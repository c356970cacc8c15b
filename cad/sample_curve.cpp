#include "cad/sample_curve.h"

#include <BRepAdaptor_Curve.hxx>
#include <GCPnts_AbscissaPoint.hxx>
#include <Standard_Failure.hxx>
#include <algorithm>
#include <cmath>
#include <tbb/parallel_for.h>

namespace nvd::cad {

PrimitiveSamples sampleEdge(const TopoDS_Edge& edge, size_t count, int primitive) {
  PrimitiveSamples out;
  try {
    BRepAdaptor_Curve curve(edge);
    const double first = curve.FirstParameter(), last = curve.LastParameter();
    const double length = GCPnts_AbscissaPoint::Length(curve, first, last);
    if (!(length > 0.0) || count == 0) return out;
    const double step = length / double(count);
    const double tolerance = 1e-9 * std::max(1.0, length);
    // March along the curve, each abscissa measured from the previous sample, so every
    // solve is local and the cost stays linear in the number of samples.
    double u = first;
    double travelled = 0.0;
    for (size_t i = 0; i < count; ++i) {
      const double target = (double(i) + 0.5) * step;
      const double delta = target - travelled;
      const double guess = u + (last - first) * delta / length;
      GCPnts_AbscissaPoint abscissa(curve, delta, u, guess, tolerance);
      if (!abscissa.IsDone()) break;
      u = abscissa.Parameter();
      travelled = target;
      gp_Pnt p;
      gp_Vec d;
      curve.D1(u, p, d);
      const double m = d.Magnitude();
      out.points.push_back({p.X(), p.Y(), p.Z()});
      out.normals.push_back(m > 0 ? Vec3d(Vec3d(d.X(), d.Y(), d.Z()) / m) : Vec3d(Vec3d::Zero()));
      out.primitive.push_back(primitive);
    }
  } catch (const Standard_Failure&) {
    // An unevaluable edge contributes the samples obtained so far.
  }
  return out;
}

PrimitiveSamples sampleCurves(const GroundTruth& gt, double points_per_unit_length) {
  // Each B-Rep edge on its own: a merged curve's samples are the union of its edges'.
  std::vector<std::pair<int, const GtEdge*>> edges;
  for (size_t c = 0; c < gt.curves.size(); ++c)
    for (const GtEdge& edge : gt.curves[c].edges) edges.push_back({int(c), &edge});
  std::vector<PrimitiveSamples> per_edge(edges.size());
  tbb::parallel_for(size_t(0), edges.size(), [&](size_t e) {
    const auto [curve, edge] = edges[e];
    const size_t count = std::max<size_t>(1, size_t(std::ceil(points_per_unit_length * edge->length)));
    per_edge[e] = sampleEdge(edge->edge, count, curve);
  });
  return concatenateSamples(per_edge);
}

}  // namespace nvd::cad
