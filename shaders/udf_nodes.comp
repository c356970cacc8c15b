#version 450
// The UDF and direction of every node of one slab of x-slices (the output binding covers
// only the slab, so a 256^3 x 4 float grid never needs a binding over the device limit).
//   1. d0 = distance to the best seed of the 27 cells around the node: an upper bound on the
//      reference-point distance, exact in practice far from the surface.
//   2. Nodes that may lie within exactLimit get exact answers: with useLists, from their
//      cell's candidate list (udf_cell_lists.comp, which also decides which cells are near);
//      otherwise every cell within d0 is scanned. Exact: the reference distance d_ref and
//      (disks) the distance d_disk to the union of the tangent disks.
//   3. Disks: d = d_disk up to `band`, d_ref beyond `blendEnd`, linear blend between (the
//      disks are only trusted near the samples). Triangles: d = exact triangle distance.
// g = unit vector from the node to the closest point (the disk normal, or the triangle normal,
// when the node lies on the surface).
// paired (disks only): the same disks with a second set of normals (binding 9, in the disk
// layout) give a second grid (binding 10) in the same pass. Only the disk distance depends on
// the normals, so both grids equal what two passes would write, for the cost of one candidate
// walk (the pipeline's UDF with the cloud's normals and the network's with PCA normals).
#extension GL_GOOGLE_include_directive : require
layout(local_size_x_id = 0) in;
layout(constant_id = 1) const int kind = 0;
layout(constant_id = 2) const bool useLists = false;
layout(constant_id = 3) const bool paired = false;
#include "cells_dispatch.glsl"
#include "udf_geometry.glsl"

// The primitives and the second disks are read as texel buffers: they are most of the
// candidate walk's loads, and on llvmpipe a vec4 imageLoad costs a third of a storage-buffer
// vec4 load (`nvd-bench loads`: 0.32 against 1.04 ns per lane).
layout(binding = 0, rgba32f) uniform readonly imageBuffer primTexels;
#define PRIM(k) imageLoad(primTexels, int(k))
layout(std430, binding = 1) readonly buffer Offsets { uint offsets[]; };
layout(std430, binding = 2) readonly buffer Entries { uint entries[]; };
layout(std430, binding = 3) readonly buffer Seeds { uint seeds[]; };
layout(std430, binding = 4) writeonly buffer Out { vec4 udf[]; };
layout(std430, binding = 5) readonly buffer ListOffsets { uint listOffsets[]; };  // cells + 1
layout(std430, binding = 6) readonly buffer Lists { uint lists[]; };
layout(std430, binding = 7) readonly buffer FarSeeds { uint farSeeds[]; };  // udf_far_seeds.comp
layout(std430, binding = 8) readonly buffer Near { uint nearCell[]; };        // udf_cell_lists.comp
layout(binding = 9, rgba32f) uniform readonly imageBuffer secondDisks;  // paired: 2 vec4 per disk
layout(std430, binding = 10) writeonly buffer SecondOut { vec4 secondUdf[]; };   // paired: the slab's second grid
layout(push_constant) uniform Push {
  int resolution;
  int firstX;
  int countX;
  int cells;
  float cellSize;
  int cellNodes;
  float spacing;
  float band;
  float blendEnd;
  float exactLimit;
} pc;
#include "udf_primitive.glsl"

vec3 surfaceNormal(uint i) {
  if (kind == 0) return PRIM(2 * i + 1).xyz;
  vec3 a = PRIM(3 * i).xyz, b = PRIM(3 * i + 1).xyz, c = PRIM(3 * i + 2).xyz;
  vec3 n = cross(b - a, c - a);
  float len = length(n);
  return len > 0.0 ? n / len : vec3(0.0, 0.0, 1.0);
}

vec3 towards(vec3 q, vec3 x, float d, uint i) { return d > 0.0 ? (q - x) / d : -surfaceNormal(i); }

// The closest disk of a set so far: squared distance, index, closest point.
struct DiskBest {
  float d2;
  uint i;
  vec3 q;
};

// Disk i with normal n against the set's best, skipped when its centre minus its radius is
// already too far (`lower`: distance to the centre minus the radius).
void evaluateDisk(uint i, vec3 x, vec3 centre, vec3 n, float radius, float lower, inout DiskBest best) {
  if (lower > 0.0 && lower * lower > best.d2) return;
  vec3 qd = closestOnDisk(x, centre, n, radius);
  vec3 w = qd - x;
  keepCloser(best.d2, best.i, best.q, dot(w, w), i, qd);
}

// One candidate: the reference point (exact point or triangle distance) and, for disks, the
// disk itself under each set of normals.
void evaluate(uint i, vec3 x, inout float refD2, inout uint refI, inout vec3 refQ, inout DiskBest disk,
              inout DiskBest second) {
  vec3 q = referencePoint(i, x);
  vec3 v = q - x;
  float v2 = dot(v, v);
  keepCloser(refD2, refI, refQ, v2, i, q);
  if (kind != 0) return;
  float radius = PRIM(2 * i).w;
  float lower = sqrt(v2) - radius;
  evaluateDisk(i, x, q, PRIM(2 * i + 1).xyz, radius, lower, disk);
  if (paired) evaluateDisk(i, x, q, imageLoad(secondDisks, int(2 * i + 1)).xyz, radius, lower, second);
}

// The blend of the disk distance into the reference distance (header, 3.); the disk's normal
// is read only for a node on it.
vec4 blended(vec3 x, float dRef, vec3 gRef, DiskBest disk, bool fromSecond) {
  float dDisk = sqrt(disk.d2);
  vec3 gDisk = dDisk > 0.0 ? (disk.q - x) / dDisk
                           : -(fromSecond ? imageLoad(secondDisks, int(2 * disk.i + 1)).xyz : surfaceNormal(disk.i));
  float w = clamp((dRef - pc.band) / max(pc.blendEnd - pc.band, 1e-12), 0.0, 1.0);
  vec3 g = mix(gDisk, gRef, w);
  float len = length(g);
  return vec4(mix(dDisk, dRef, w), len > 0.0 ? g / len : gRef);
}

void main() {
  uint n = linearInvocationIndex();
  uint R = uint(pc.resolution);
  if (n >= uint(pc.countX) * R * R) return;
  ivec3 node = gridCoordinates(n, R) + ivec3(pc.firstX, 0, 0);
  vec3 x = vec3(-1.0) + vec3(node) * pc.spacing;
  ivec3 home = node / pc.cellNodes;

  float refD2 = 1e30;
  uint refI = 0xffffffffu;
  vec3 refQ = x;
  DiskBest disk = DiskBest(1e30, 0xffffffffu, x);
  DiskBest second = disk;
  bool exact = false;
  if (useLists) {
    uint homeCell = uint((home.x * pc.cells + home.y) * pc.cells + home.z);
    exact = nearCell[homeCell] != 0u;
    if (exact) {
      uint e1 = listOffsets[homeCell + 1];
      for (uint e = listOffsets[homeCell]; e < e1; ++e) evaluate(lists[e], x, refD2, refI, refQ, disk, second);
      // Lists only cover what nodes within exactLimit need; the seeds keep the others sane.
      if (refD2 > pc.exactLimit * pc.exactLimit) {
        uint far = 28u * homeCell;
        uint farCount = farSeeds[far];
        for (uint m = 1; m <= farCount; ++m) evaluate(farSeeds[far + m], x, refD2, refI, refQ, disk, second);
      }
    }
  }
  if (!exact) {
    uint far = 28u * uint((home.x * pc.cells + home.y) * pc.cells + home.z);
    uint farCount = farSeeds[far];
    for (uint m = 1; m <= farCount; ++m) {
      uint s = farSeeds[far + m];
      vec3 q = referencePoint(s, x);
      vec3 v = q - x;
      keepCloser(refD2, refI, refQ, dot(v, v), s, q);
    }
    if (refI == 0xffffffffu) {  // no primitive at all: the host never dispatches this
      udf[n] = vec4(0.0);
      if (paired) secondUdf[n] = vec4(0.0);
      return;
    }
    // The seed of a cell is the nearest primitive to its centre, so d0 <= d + cell diagonal:
    // only nodes that cannot be within exactLimit skip the exact scan.
    float d0 = sqrt(refD2);
    if (useLists || d0 - 1.7320508 * pc.cellSize > pc.exactLimit) {
      vec4 seedOnly = vec4(d0, towards(refQ, x, d0, refI));
      udf[n] = seedOnly;
      if (paired) secondUdf[n] = seedOnly;
      return;
    }
    float r = d0 * 1.00001 + 1e-6;
    ivec3 lo = ivec3(cellOfCoordinate(x.x - r, pc.cellSize, pc.cells), cellOfCoordinate(x.y - r, pc.cellSize, pc.cells),
                     cellOfCoordinate(x.z - r, pc.cellSize, pc.cells));
    ivec3 hi = ivec3(cellOfCoordinate(x.x + r, pc.cellSize, pc.cells), cellOfCoordinate(x.y + r, pc.cellSize, pc.cells),
                     cellOfCoordinate(x.z + r, pc.cellSize, pc.cells));
    for (int cx = lo.x; cx <= hi.x; ++cx) {
      float gx = axisGap(x.x, cx, pc.cellSize, pc.cells);
      for (int cy = lo.y; cy <= hi.y; ++cy) {
        float gy = axisGap(x.y, cy, pc.cellSize, pc.cells);
        if (gx * gx + gy * gy > r * r) continue;
        for (int cz = lo.z; cz <= hi.z; ++cz) {
          float gz = axisGap(x.z, cz, pc.cellSize, pc.cells);
          if (gx * gx + gy * gy + gz * gz > r * r) continue;
          uint cell = uint((cx * pc.cells + cy) * pc.cells + cz);
          uint e1 = offsets[cell + 1];
          for (uint e = offsets[cell]; e < e1; ++e) evaluate(entries[e], x, refD2, refI, refQ, disk, second);
        }
      }
    }
  }
  float dRef = sqrt(refD2);
  vec3 gRef = towards(refQ, x, dRef, refI);
  if (kind != 0) {
    udf[n] = vec4(dRef, gRef);
    return;
  }
  udf[n] = blended(x, dRef, gRef, disk, false);
  if (paired) secondUdf[n] = blended(x, dRef, gRef, second, true);
}
