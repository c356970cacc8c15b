#version 450
// Per-cell candidate lists (tiled, as in clustered shading): for a cell near the surface,
// every primitive that can be the closest one (or the closest disk) for some node of the
// cell. With c the cell centre, h its half diagonal, d_c the distance to the cell's seed and
// r_max the largest disk radius, a node x in the cell has d(x) <= d_c + h, and a primitive
// at distance D from c is at least D - h - r_max from x; so the primitives with D <= d_c +
// 2h + r_max are all that matter. d_c is the best of the 27 surrounding cells' seeds at c,
// an upper bound that the jump flood makes close to d(c); a cell is near when
// d_c - 2h <= exactLimit (h for the nodes' spread, h of slack for seed error), otherwise no
// node in it needs the exact answer. Only nodes within exactLimit must be exact, so the
// radius is min(d_c + 2h, exactLimit + h) + r_max. Counting pass (fillPass = false), then
// filling.
#extension GL_GOOGLE_include_directive : require
layout(local_size_x_id = 0) in;
layout(constant_id = 1) const int kind = 0;
layout(constant_id = 2) const bool fillPass = false;
#include "cells_dispatch.glsl"
#include "udf_geometry.glsl"

layout(std430, binding = 0) readonly buffer Prims { vec4 prims[]; };
layout(std430, binding = 1) readonly buffer Offsets { uint offsets[]; };
layout(std430, binding = 2) readonly buffer Entries { uint entries[]; };
layout(std430, binding = 3) readonly buffer Seeds { uint seeds[]; };
layout(std430, binding = 4) buffer ListCounts { uint listCounts[]; };  // counts, then offsets
layout(std430, binding = 5) writeonly buffer Lists { uint lists[]; };
layout(std430, binding = 6) writeonly buffer Near { uint nearCell[]; };  // counting pass: 1 = near
layout(push_constant) uniform Push { int cells; float cellSize; float exactLimit; float maxRadius; } pc;
#define UDF_SEED_DISTANCE
#include "udf_primitive.glsl"

void main() {
  uint cell = linearInvocationIndex();
  uint total = uint(pc.cells * pc.cells * pc.cells);
  if (cell >= total) return;
  uint count = 0;
  uint base = fillPass ? listCounts[cell] : 0u;
  ivec3 cc = gridCoordinates(cell, uint(pc.cells));
  vec3 c = cellCentre(cc, pc.cellSize);
  float h = 0.8660254 * pc.cellSize;
  float dc = seedDistance(cc, c);
  bool near = dc - 2.0 * h <= pc.exactLimit;
  if (!fillPass) nearCell[cell] = near ? 1u : 0u;
  if (near) {
    // Nodes beyond exactLimit need no exact answer (they also get the seeds, see
    // udf_nodes.comp), so the radius can stop at what nodes within exactLimit need.
    float r = min(dc + 2.0 * h, pc.exactLimit + h) + pc.maxRadius;
    r = r * 1.00001 + 1e-6;
    ivec3 lo = ivec3(cellOfCoordinate(c.x - r, pc.cellSize, pc.cells), cellOfCoordinate(c.y - r, pc.cellSize, pc.cells),
                     cellOfCoordinate(c.z - r, pc.cellSize, pc.cells));
    ivec3 hi = ivec3(cellOfCoordinate(c.x + r, pc.cellSize, pc.cells), cellOfCoordinate(c.y + r, pc.cellSize, pc.cells),
                     cellOfCoordinate(c.z + r, pc.cellSize, pc.cells));
    for (int bx = lo.x; bx <= hi.x; ++bx) {
      float gx = axisGap(c.x, bx, pc.cellSize, pc.cells);
      for (int by = lo.y; by <= hi.y; ++by) {
        float gy = axisGap(c.y, by, pc.cellSize, pc.cells);
        if (gx * gx + gy * gy > r * r) continue;
        for (int bz = lo.z; bz <= hi.z; ++bz) {
          float gz = axisGap(c.z, bz, pc.cellSize, pc.cells);
          if (gx * gx + gy * gy + gz * gz > r * r) continue;
          uint bin = uint((bx * pc.cells + by) * pc.cells + bz);
          uint e1 = offsets[bin + 1];
          for (uint e = offsets[bin]; e < e1; ++e) {
            uint i = entries[e];
            // Taken from the bin holding its reference point only: that bin is always
            // scanned (the point is within r) and holds the primitive, so no duplicates.
            vec3 q = referencePoint(i, c);
            if (length(q - c) > r) continue;
            if (ivec3(cellOfCoordinate(q.x, pc.cellSize, pc.cells), cellOfCoordinate(q.y, pc.cellSize, pc.cells),
                      cellOfCoordinate(q.z, pc.cellSize, pc.cells)) != ivec3(bx, by, bz)) continue;
            if (fillPass) lists[base + count] = i;
            ++count;
          }
        }
      }
    }
  }
  if (!fillPass) listCounts[cell] = count;
}
