// Linear invocation index of a 1-D workload spread over a 2-D grid of workgroups: the host
// splits large counts over y because each dimension is capped at 65535 workgroups.
uint linearInvocationIndex() {
  return gl_GlobalInvocationID.x + gl_GlobalInvocationID.y * (gl_NumWorkGroups.x * gl_WorkGroupSize.x);
}

// a / b for any uint: a float estimate corrected with integer multiplies. (Written while
// chasing a 256^3 failure that turned out to be lavapipe's 65535-iteration loop limit, see
// cells_scan_top.comp; kept because it is exact either way.)
uint divExact(uint a, uint b) {
  uint q = uint(max(floor(float(a) / float(b)), 0.0));
  while (q > 0u && q * b > a) --q;
  while ((q + 1u) * b <= a) ++q;
  return q;
}
// Grid coordinates (i, j, k) of C-order index v in an R^3 grid.
ivec3 gridCoordinates(uint v, uint R) {
  uint ij = divExact(v, R);
  uint i = divExact(ij, R);
  return ivec3(int(i), int(ij - i * R), int(v - ij * R));
}
