#version 450
// Per-point tangent disk from the k nearest neighbours: normal = PCA normal of the point and
// its neighbours (or the input normal), radius = radiusScale * distance to the k-th
// neighbour. Neighbours come from the centre-binned cell grid, scanned ring by ring until
// the k-th distance is closer than any unscanned cell (exact kNN unless maxRing is hit).
// paired: also the same disks with PCA normals (binding 5), from the same
// neighbours, for the network's bare-cloud field (udf_nodes.comp `paired`): the kNN search
// is the cost (6 s for 250k points on lavapipe), so it runs once for both.
#extension GL_GOOGLE_include_directive : require
layout(local_size_x_id = 0) in;
layout(constant_id = 1) const int K = 10;
layout(constant_id = 2) const bool hasNormals = false;
layout(constant_id = 3) const bool paired = false;
#include "cells_dispatch.glsl"
#include "udf_geometry.glsl"
#include "udf_pca.glsl"

layout(std430, binding = 0) readonly buffer Points { vec4 points[]; };  // disk layout, radius 0
layout(std430, binding = 1) readonly buffer Offsets { uint offsets[]; };
layout(std430, binding = 2) readonly buffer Entries { uint entries[]; };
layout(std430, binding = 3) readonly buffer Normals { vec4 normals[]; };
layout(std430, binding = 4) writeonly buffer Disks { vec4 disks[]; };
layout(std430, binding = 5) writeonly buffer PcaDisks { vec4 pcaDisks[]; };  // paired only
layout(push_constant) uniform Push { uint count; int cells; float cellSize; float radiusScale; int maxRing; } pc;

void main() {
  uint i = linearInvocationIndex();
  if (i >= pc.count) return;
  vec3 p = points[2 * i].xyz;
  float bestD[K];
  uint bestI[K];
  int found = 0;
  ivec3 home = ivec3(cellOfCoordinate(p.x, pc.cellSize, pc.cells), cellOfCoordinate(p.y, pc.cellSize, pc.cells),
                     cellOfCoordinate(p.z, pc.cellSize, pc.cells));
  for (int r = 0; r <= pc.maxRing; ++r) {
    for (int dx = -r; dx <= r; ++dx)
      for (int dy = -r; dy <= r; ++dy)
        for (int dz = -r; dz <= r; ++dz) {
          if (max(abs(dx), max(abs(dy), abs(dz))) != r) continue;
          ivec3 c = home + ivec3(dx, dy, dz);
          if (any(lessThan(c, ivec3(0))) || any(greaterThanEqual(c, ivec3(pc.cells)))) continue;
          uint cell = uint((c.x * pc.cells + c.y) * pc.cells + c.z);
          uint e1 = offsets[cell + 1];
          for (uint e = offsets[cell]; e < e1; ++e) {
            uint j = entries[e];
            if (j == i) continue;
            vec3 v = points[2 * j].xyz - p;
            float d2 = dot(v, v);
            if (found == K && !(d2 < bestD[K - 1] || (d2 == bestD[K - 1] && j < bestI[K - 1]))) continue;
            int slot = (found < K) ? found++ : K - 1;
            while (slot > 0 && (bestD[slot - 1] > d2 || (bestD[slot - 1] == d2 && bestI[slot - 1] > j))) {
              bestD[slot] = bestD[slot - 1];
              bestI[slot] = bestI[slot - 1];
              --slot;
            }
            bestD[slot] = d2;
            bestI[slot] = j;
          }
        }
    if (found == K && sqrt(bestD[K - 1]) <= float(r) * pc.cellSize) break;
  }
  vec3 pca = vec3(0.0, 0.0, 1.0);
  if (!hasNormals || paired) {
    vec3 mean = p;
    for (int m = 0; m < found; ++m) mean += points[2 * bestI[m]].xyz;
    mean /= float(found + 1);
    vec3 v = p - mean;
    float c00 = v.x * v.x, c01 = v.x * v.y, c02 = v.x * v.z, c11 = v.y * v.y, c12 = v.y * v.z, c22 = v.z * v.z;
    for (int m = 0; m < found; ++m) {
      v = points[2 * bestI[m]].xyz - mean;
      c00 += v.x * v.x; c01 += v.x * v.y; c02 += v.x * v.z; c11 += v.y * v.y; c12 += v.y * v.z; c22 += v.z * v.z;
    }
    pca = smallestEigenvector(c00, c01, c02, c11, c12, c22);
  }
  vec3 n = pca;
  if (hasNormals) {
    n = normals[i].xyz;
    float len = length(n);
    n = len > 0.0 ? n / len : vec3(0.0, 0.0, 1.0);
  }
  float radius = found > 0 ? pc.radiusScale * sqrt(bestD[found - 1]) : 0.0;
  disks[2 * i] = vec4(p, radius);
  disks[2 * i + 1] = vec4(n, 0.0);
  if (paired) {
    pcaDisks[2 * i] = vec4(p, radius);
    pcaDisks[2 * i + 1] = vec4(pca, 0.0);
  }
}
