#include "core/reuse_freed_memory.h"

#include <cstdlib>  // defines __GLIBC__ on glibc

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace nvd {

bool keepFreedMemoryForReuse() {
#if defined(__GLIBC__)
  // Blocks up to 1 GB come from the heap (a 1024^3 grid channel is 4 GB and still gets its own
  // mapping); free memory at the top of the heap is never handed back (-1: the largest size).
  return mallopt(M_MMAP_THRESHOLD, 1 << 30) == 1 && mallopt(M_TRIM_THRESHOLD, -1) == 1;
#else
  return false;
#endif
}

}  // namespace nvd
