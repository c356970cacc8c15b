// What a primitive index means to the UDF shaders (needs `kind` and the Prims buffer, or a
// PRIM(k) of its own that reads the k-th vec4, defined before this file is included).
//   kind 0: disk i = prims[2i] (centre, radius), prims[2i+1] (normal, 0). Its reference
//           point, used for seeds and the far field, is the centre (point distance).
//   kind 1: triangle i = prims[3i..3i+2]; reference point = exact closest point.
#ifndef PRIM
#define PRIM(k) prims[k]
#endif
vec3 referencePoint(uint i, vec3 x) {
  if (kind == 0) return PRIM(2 * i).xyz;
  return closestOnTriangle(x, PRIM(3 * i).xyz, PRIM(3 * i + 1).xyz, PRIM(3 * i + 2).xyz);
}

// Keeps the closer candidate; equal distances go to the lower index so atomics-ordered
// cell entries give the same answer every run.
void keepCloser(inout float bestD2, inout uint bestI, inout vec3 bestQ, float d2, uint i, vec3 q) {
  if (d2 < bestD2 || (d2 == bestD2 && i < bestI)) {
    bestD2 = d2;
    bestI = i;
    bestQ = q;
  }
}

#ifdef UDF_SEED_DISTANCE
// Distance from x to the best seed of the 27 cells around cell `home` (needs Seeds, Push
// with cells): the upper bound the near/far decisions of the UDF passes share.
float seedDistance(ivec3 home, vec3 x) {
  float best = 1e30;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        ivec3 c = home + ivec3(dx, dy, dz);
        if (any(lessThan(c, ivec3(0))) || any(greaterThanEqual(c, ivec3(pc.cells)))) continue;
        uint s = seeds[(c.x * pc.cells + c.y) * pc.cells + c.z];
        if (s == 0xffffffffu) continue;
        best = min(best, length(referencePoint(s, x) - x));
      }
  return best;
}
#endif
