// What a primitive index means to the UDF shaders (needs `kind` and the Prims buffer).
//   kind 0: disk i = prims[2i] (centre, radius), prims[2i+1] (normal, 0). Its reference
//           point, used for seeds and the far field, is the centre (point distance).
//   kind 1: triangle i = prims[3i..3i+2]; reference point = exact closest point.
vec3 referencePoint(uint i, vec3 x) {
  if (kind == 0) return prims[2 * i].xyz;
  return closestOnTriangle(x, prims[3 * i].xyz, prims[3 * i + 1].xyz, prims[3 * i + 2].xyz);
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
