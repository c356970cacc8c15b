// Unit eigenvector of the smallest eigenvalue of a symmetric 3x3 matrix (the PCA normal of a
// neighbourhood). Eigenvalues by the trigonometric closed form (Smith 1961); the vector is
// the longest cross product of two rows of A - lambda I. Mirrored in grid/udf_kernels.h.
vec3 smallestEigenvector(float a00, float a01, float a02, float a11, float a12, float a22) {
  float scale = max(max(max(abs(a00), abs(a01)), max(abs(a02), abs(a11))), max(abs(a12), abs(a22)));
  if (!(scale > 0.0)) return vec3(0.0, 0.0, 1.0);
  a00 /= scale; a01 /= scale; a02 /= scale; a11 /= scale; a12 /= scale; a22 /= scale;
  float q = (a00 + a11 + a22) / 3.0;
  float p1 = a01 * a01 + a02 * a02 + a12 * a12;
  float p2 = (a00 - q) * (a00 - q) + (a11 - q) * (a11 - q) + (a22 - q) * (a22 - q) + 2.0 * p1;
  float p = sqrt(p2 / 6.0);
  if (!(p > 1e-12)) return vec3(0.0, 0.0, 1.0);
  float b00 = (a00 - q) / p, b11 = (a11 - q) / p, b22 = (a22 - q) / p;
  float b01 = a01 / p, b02 = a02 / p, b12 = a12 / p;
  float det = b00 * (b11 * b22 - b12 * b12) - b01 * (b01 * b22 - b12 * b02) + b02 * (b01 * b12 - b11 * b02);
  float phi = acos(clamp(det * 0.5, -1.0, 1.0)) / 3.0;
  float lambda = q + 2.0 * p * cos(phi + 2.0943951);
  vec3 r0 = vec3(a00 - lambda, a01, a02), r1 = vec3(a01, a11 - lambda, a12), r2 = vec3(a02, a12, a22 - lambda);
  vec3 c01 = cross(r0, r1), c02 = cross(r0, r2), c12 = cross(r1, r2);
  float l01 = dot(c01, c01), l02 = dot(c02, c02), l12 = dot(c12, c12);
  vec3 best = c01;
  float bestLen = l01;
  if (l02 > bestLen) { best = c02; bestLen = l02; }
  if (l12 > bestLen) { best = c12; bestLen = l12; }
  if (!(bestLen > 1e-20)) return vec3(0.0, 0.0, 1.0);
  return best * inversesqrt(bestLen);
}
