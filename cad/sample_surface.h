#pragma once
// Uniform random samples on every ground-truth surface, `points_per_unit_area` per unit of
// (canonical) area: ceil(density * area) points per B-Rep face, at least one (a merged
// surface gets the points of each of its faces). Points lie on the
// exact surface: they are drawn in the parameter plane of the face's triangulation
// (triangles chosen by 3D area, barycentric uniform inside) and evaluated with the
// surface equation, so they are on the surface to machine precision and uniform up to
// the area distortion inside one fine triangle. Near a curved trimming edge a sample can
// fall just outside the face, by at most the triangulation deflection (measured on the
// occt-misc bottle.brep: 2.7e-4 from its face; 1e-14 on Motor-c, screw, Pump_Nut, bearing). Faces BRepMesh could not mesh fall back
// to rejection sampling in their UV bounds (area element |Su x Sv|, inside test by
// BRepClass_FaceClassifier). Deterministic for a given seed. The shape must have been
// triangulated (triangulateShape) or faces take the slow fallback.
#include <cstdint>

#include "cad/ground_truth.h"
#include "cad/primitive_samples.h"

namespace nvd::cad {

PrimitiveSamples sampleSurfaces(const GroundTruth& gt, double points_per_unit_area = 10000.0, uint64_t seed = 0);

// Same rule for one face; `count` points exactly (tagged `primitive`).
PrimitiveSamples sampleFace(const TopoDS_Face& face, size_t count, int primitive, uint64_t seed);

}  // namespace nvd::cad
