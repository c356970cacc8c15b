// Unit vectors stored in one uint: octahedral map, two snorm16 (grid/octahedral.h mirrors it).
vec3 decodeOctahedral(uint packed) {
  vec2 e = unpackSnorm2x16(packed);
  vec3 v = vec3(e.x, e.y, 1.0 - abs(e.x) - abs(e.y));
  if (v.z < 0.0) {
    vec2 folded = (1.0 - abs(v.yx)) * vec2(v.x >= 0.0 ? 1.0 : -1.0, v.y >= 0.0 ? 1.0 : -1.0);
    v.x = folded.x;
    v.y = folded.y;
  }
  float len = length(v);
  return len > 0.0 ? v / len : vec3(0.0, 0.0, 1.0);
}
