// Lock-free union-find over a `coherent` r32ui texel buffer `labels` (needs it declared first;
// a texel buffer so grids beyond maxStorageBufferRange bind: the limit counts texels).
// Invariant: label[x] <= x, so every root is the smallest voxel index of its set and the
// trees only ever point downwards (Playne & Hawick 2018, after Oliveira & Lotufo 2010).
// No spin locks: a lane retries only when another lane's atomicMin changed the root it read.
uint labelOf(uint x) { return imageLoad(labels, int(x)).x; }

uint findRoot(uint x) {
  uint p = labelOf(x);
  while (p != x) {
    x = p;
    p = labelOf(x);
  }
  return x;
}

void unite(uint a, uint b) {
  for (;;) {
    a = findRoot(a);
    b = findRoot(b);
    if (a == b) return;
    if (a > b) {
      uint t = a;
      a = b;
      b = t;
    }
    uint old = imageAtomicMin(labels, int(b), a);
    if (old == b) return;  // b was still a root: linked under a
    b = old;               // b had been linked meanwhile: merge a with b's new parent
  }
}

bool voxelSet(uint v) { return ((mask[v >> 2] >> ((v & 3u) * 8u)) & 0xffu) != 0u; }
