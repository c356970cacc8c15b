// Closest points and the uniform cell grid shared by the UDF shaders. grid/udf_kernels.h
// holds the same formulas for the CPU reference; keep the two in step.

// Closest point of triangle abc to p (Ericson, Real-Time Collision Detection 5.1.5): the
// Voronoi regions of the vertices, then of the edges, else the face.
vec3 closestOnTriangle(vec3 p, vec3 a, vec3 b, vec3 c) {
  vec3 ab = b - a, ac = c - a, ap = p - a;
  float d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  vec3 bp = p - b;
  float d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  float vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + ab * (d1 / (d1 - d3));
  vec3 cp = p - c;
  float d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  float vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + ac * (d2 / (d2 - d6));
  float va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  float denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

// Closest point of the disk (centre c, unit normal n, radius r) to p: the in-plane offset
// clamped to the radius.
vec3 closestOnDisk(vec3 p, vec3 c, vec3 n, float r) {
  vec3 v = p - c;
  vec3 t = v - dot(v, n) * n;
  float len = length(t);
  if (len > r) t *= r / len;
  return c + t;
}

// The cell grid: cubes of `cellSize` starting at -1; cell c spans [-1 + c*s, -1 + (c+1)*s].
// Border cells extend to infinity so nothing outside [-1,1]^3 is ever pruned away.
int cellOfCoordinate(float x, float cellSize, int cells) {
  return clamp(int(floor((x + 1.0) / cellSize)), 0, cells - 1);
}
float axisGap(float x, int c, float cellSize, int cells) {
  float lo = (c == 0) ? -1e30 : -1.0 + float(c) * cellSize;
  float hi = (c == cells - 1) ? 1e30 : -1.0 + float(c + 1) * cellSize;
  return max(max(lo - x, x - hi), 0.0);
}
vec3 cellCentre(ivec3 c, float cellSize) { return vec3(-1.0) + (vec3(c) + 0.5) * cellSize; }
